"""The run report (``report.json``): what the pipeline decided and did, and, kept apart, what only
the simulator knows.

Schema (all times in ms unless named ``t``, which is simulated seconds since the run began):

- ``command`` (str), ``router`` (str), ``scene`` (str | null: the scene file, simulation only)
- ``status``: ``succeeded`` | ``refused`` (the router answered clarify/infeasible) | ``failed``
- ``failure``: null, or ``{"gate": perception | translation | planning | execution | verification,
  "message": str}``
- ``plan``: the task instance (status, reason, reasoning, steps) or null
- ``marks``: {id: {shape, color, size_cm, position_m, quaternion, board, index, filled}}
- ``timings_ms``: {phase: ms} for observe, perceive, route, bind, plan, execute, verify
- ``events``: time-ordered grasp / release / press / insert / home as the pipeline saw them
  (from its own commands and the robot's joint and gripper state), each ``{"t", "type", ...}``
- ``steps``: per primitive: {"primitive", "slots", "executed", "verified", "message"}
- ``planning``: {"solutions", "cost", "stage_tree"} (the stage tree as text)
- ``files``: names of the pictures written next to the report
- ``evaluation``: simulation only, never read by the pipeline: {"before", "after"} world states
  and ``events`` (the simulator's own log)
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from semkin.library.events import PipelineEvent

Gate = Literal["perception", "translation", "planning", "execution", "verification"]
Status = Literal["succeeded", "refused", "failed"]


class Failure(BaseModel):
    model_config = ConfigDict(extra="forbid")
    gate: Gate
    message: str


class StepRecord(BaseModel):
    model_config = ConfigDict(extra="forbid")
    primitive: str
    slots: dict[str, Any] = Field(default_factory=dict)
    executed: bool = False
    verified: bool | None = None
    message: str = ""


#: The process exit code per run status. 2 is the CLI framework's usage error (a bad option), so a
#: refusal (the router asked to clarify or declared the command infeasible) is 3.
EXIT_CODES = {"succeeded": 0, "failed": 1, "refused": 3}


class RunReport(BaseModel):
    model_config = ConfigDict(extra="forbid")
    command: str
    router: str
    scene: str | None = None
    status: Status = "failed"
    failure: Failure | None = None
    plan: dict[str, Any] | None = None
    marks: dict[str, Any] = Field(default_factory=dict)
    timings_ms: dict[str, float] = Field(default_factory=dict)
    events: list[PipelineEvent] = Field(default_factory=list)
    steps: list[StepRecord] = Field(default_factory=list)
    planning: dict[str, Any] = Field(default_factory=dict)
    files: list[str] = Field(default_factory=list)
    evaluation: dict[str, Any] = Field(default_factory=dict)

    def fail(self, gate: Gate, message: str) -> RunReport:
        self.status = "failed"
        self.failure = Failure(gate=gate, message=message)
        return self

    @property
    def exit_code(self) -> int:
        return EXIT_CODES[self.status]
