"""The run report (``report.json``): what the pipeline decided and did, and, kept apart, what only
the simulator knows.

Schema (all times in ms unless named ``t``, which is simulated seconds since the run began):

- ``command`` (str), ``router`` (str), ``scene`` (str | null: the scene file, simulation only)
- ``command_source``: ``argument`` (given) | ``screen`` (read from the designated display, ``--from-screen``;
  ``command`` is what the OCR read, empty until then)
- ``status``: ``running`` (the run is under way, or was killed past any handler) | ``succeeded`` |
  ``refused`` (the router answered clarify/infeasible) | ``failed``
- ``phase``: the phase under way or last begun (observe, perceive, read (the screen), route, bind, plan, execute,
  verify, write: the pictures are being written), null before the first
- ``failure``: null, or ``{"gate": perception | translation | planning | execution | verification |
  interrupted (SIGINT / SIGTERM; ``signal`` names it) | internal (an unexpected exception),
  "message": str, "signal": str | null}``
- ``plan``: the task instance (status, reason, reasoning, steps) or null
- ``marks``: {id: {shape, color, size_cm, position_m, quaternion, board, index, filled}} of the first
  perception: where every mark was when the command began (what ``start of MARK`` names)
- ``timings_ms``: {phase: ms} for observe, perceive, route, bind, plan, execute, verify
- ``events``: time-ordered grasp / release / press / insert / home as the pipeline saw them
  (from its own commands and the robot's joint and gripper state), each ``{"t", "type", ...}``
- ``steps``: per primitive: {"primitive", "slots", "executed" (every segment ran), "execution"
  (``none`` | ``partial`` | ``full``), "segments" (the stages that ran in full), "fault" (null, or
  the segment a fault or a stop cut: {"stage", "kind", "reason": tracking | start_state |
  exception | stopped, "duration_s", "max_tracking_error_rad", "note"}), "max_tracking_error_rad",
  "verified", "message", "attempts" (how often it was executed: 2 after a retry), "planned_on" (the
  observation its executed motion was bound and planned on: 0 the first, k the re-perception after
  the k-th executed attempt)}
- ``loop``: the closed loop's decisions: {"observations" (perceptions taken), "tracking" (per
  re-perception: {"observation", "after_step", "kept", "moved_m", "new", "gone", "renumbered"}),
  "replans" ({"observation", "steps", "reason", "ok", "plan_time_s"|"message"}), "retries" ({"step",
  "attempt", "reason"})}
- ``planning``: {"solutions", "cost", "stage_tree"} (the stage tree as text)
- ``files``: names of the pictures written next to the report
- ``evaluation``: simulation only, never read by the pipeline: {"before", "after"} world states
  and ``events`` (the simulator's own log)
"""

from __future__ import annotations

import os
import signal
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from semkin.library.events import PipelineEvent

Gate = Literal["perception", "translation", "planning", "execution", "verification", "interrupted", "internal"]
Status = Literal["running", "succeeded", "refused", "failed"]


class Failure(BaseModel):
    model_config = ConfigDict(extra="forbid")
    gate: Gate
    message: str
    #: The signal that ended the run (gate ``interrupted``): "SIGINT" or "SIGTERM".
    signal: str | None = None


class SegmentFault(BaseModel):
    """The segment a fault or a stop cut short (it ran ``duration_s`` of its length)."""

    model_config = ConfigDict(extra="forbid")
    stage: str
    kind: str
    reason: Literal["tracking", "start_state", "exception", "stopped"]
    duration_s: float
    max_tracking_error_rad: float | None
    note: str = ""


class StepRecord(BaseModel):
    model_config = ConfigDict(extra="forbid")
    primitive: str
    slots: dict[str, Any] = Field(default_factory=dict)
    #: True when every segment of the step ran.
    executed: bool = False
    execution: Literal["none", "partial", "full"] = "none"
    #: The stages that ran in full, in order.
    segments: list[str] = Field(default_factory=list)
    fault: SegmentFault | None = None
    max_tracking_error_rad: float | None = None
    verified: bool | None = None
    message: str = ""
    #: How often the step was executed (a failed verification is retried once: 2).
    attempts: int = 0
    #: The observation the executed motion was bound and planned on (0: the first perception).
    planned_on: int | None = None


#: The process exit code per run status. 2 is the CLI framework's usage error (a bad option), so a
#: refusal (the router asked to clarify or declared the command infeasible) is 3.
EXIT_CODES = {"succeeded": 0, "failed": 1, "refused": 3, "running": 1}


class RunReport(BaseModel):
    model_config = ConfigDict(extra="forbid")
    command: str
    router: str
    command_source: Literal["argument", "screen"] = "argument"
    scene: str | None = None
    status: Status = "failed"
    phase: str | None = None
    failure: Failure | None = None
    plan: dict[str, Any] | None = None
    marks: dict[str, Any] = Field(default_factory=dict)
    #: The workspace scan: its plan (views, grid, overlaps, camera targets) and per observation the
    #: views taken and the marks per view (``semkin.app.scan``).
    scan: dict[str, Any] = Field(default_factory=dict)
    timings_ms: dict[str, float] = Field(default_factory=dict)
    events: list[PipelineEvent] = Field(default_factory=list)
    steps: list[StepRecord] = Field(default_factory=list)
    planning: dict[str, Any] = Field(default_factory=dict)
    loop: dict[str, Any] = Field(default_factory=dict)
    files: list[str] = Field(default_factory=list)
    evaluation: dict[str, Any] = Field(default_factory=dict)

    def fail(self, gate: Gate, message: str) -> RunReport:
        self.status = "failed"
        self.failure = Failure(gate=gate, message=message)
        return self

    def interrupt(self, sig: signal.Signals, message: str) -> RunReport:
        """The run was ended by ``sig`` (the arm was stopped first)."""
        self.status = "failed"
        self.failure = Failure(gate="interrupted", message=message, signal=sig.name)
        return self

    @property
    def exit_code(self) -> int:
        """0 succeeded, 1 failed, 3 refused; 130 (SIGINT) or 143 (SIGTERM) when a signal ended the run."""
        if self.failure is not None and self.failure.gate == "interrupted" and self.failure.signal:
            try:
                return 128 + int(signal.Signals[self.failure.signal])
            except KeyError:
                return 1
        return EXIT_CODES[self.status]


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` so that a reader sees the old file or the new one, never a part:
    a temporary file in the same folder, flushed and fsynced, then renamed over ``path``."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    try:  # make the rename itself durable
        fd = os.open(path.parent, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


class ReportFile:
    """``report.json`` of a run folder, rewritten atomically at every update."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.writes = 0

    def write(self, report: RunReport) -> None:
        write_atomic(self.path, report.model_dump_json(indent=2))
        self.writes += 1
