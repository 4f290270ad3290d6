"""The task instance: what a router emits (DESIGN.md, "Task instance").

``TaskInstance`` is scene-independent: it says which primitives to run and which mark ids fill
their slots. Whether those ids exist, fit the slot and so on is checked against the live scene
by :class:`semkin.semantics.schema.InstanceSchema`.

A step serialises flat, as in DESIGN.md: ``{primitive: pick_and_place, pick_frame: 2, place_frame: 7}``.
"""

from __future__ import annotations

import json
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, model_serializer, model_validator

from semkin.core.safe_yaml import load_yaml

Status = Literal["ok", "clarify", "infeasible"]
STATUSES: tuple[str, ...] = ("ok", "clarify", "infeasible")
SlotValue = int | float | str


class Step(BaseModel):
    """One primitive of the library with its slots filled (mark ids, enum values, numbers in SI units)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    primitive: str
    slots: dict[str, SlotValue] = Field(default_factory=dict)

    @model_validator(mode="before")
    @classmethod
    def _flat(cls, data: Any) -> Any:
        # Accept the flat form of DESIGN.md as well as {primitive, slots}.
        if isinstance(data, dict) and "slots" not in data:
            return {"primitive": data.get("primitive"), "slots": {k: v for k, v in data.items() if k != "primitive"}}
        return data

    @model_serializer
    def _dump(self) -> dict[str, Any]:
        return {"primitive": self.primitive, **self.slots}

    def __getitem__(self, slot: str) -> SlotValue:
        return self.slots[slot]

    def __str__(self) -> str:
        args = ", ".join(f"{k}={v}" for k, v in self.slots.items())
        return f"{self.primitive}({args})"


class TaskInstance(BaseModel):
    """A router's answer: ``status``, why (``reason``, unless ok), its ``reasoning`` and the ``steps``.

    ``candidates`` lists the mark ids a ``clarify`` hesitates between (also named in ``reason``).
    An ``ok`` instance has at least one step; ``clarify`` and ``infeasible`` have none.
    """

    model_config = ConfigDict(extra="forbid")

    status: Status = "ok"
    reason: str = ""
    reasoning: str = ""
    candidates: list[int] = Field(default_factory=list)
    steps: list[Step] = Field(default_factory=list)

    @model_validator(mode="after")
    def _consistent(self) -> TaskInstance:
        if self.status != "ok" and not self.reason.strip():
            raise ValueError(f"status {self.status!r} needs a reason (what is ambiguous or impossible)")
        if self.status == "ok" and not self.steps:
            raise ValueError("status 'ok' needs at least one step")
        if self.status != "ok" and self.steps:
            raise ValueError(f"status {self.status!r} must have no steps (got {len(self.steps)})")
        return self

    # --- constructors for the refusals ---------------------------------------------------------
    @classmethod
    def clarify(cls, reason: str, candidates: list[int] | None = None, reasoning: str = "") -> TaskInstance:
        return cls(status="clarify", reason=reason, candidates=list(candidates or []), reasoning=reasoning)

    @classmethod
    def infeasible(cls, reason: str, reasoning: str = "") -> TaskInstance:
        return cls(status="infeasible", reason=reason, reasoning=reasoning)

    # --- round trips --------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        d = self.model_dump()
        if not d["candidates"]:
            del d["candidates"]
        return d

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    def to_yaml(self) -> str:
        # Steps in flow style, one per line, as in DESIGN.md.
        d = self.to_dict()
        steps = d.pop("steps")
        head = yaml.safe_dump(d, sort_keys=False, width=1000)  # non-ASCII escaped: NEL, LS, PS survive
        if not steps:
            return head + "steps: []\n"
        body = "".join("  - " + yaml.safe_dump(s, default_flow_style=True, sort_keys=False, width=1000).strip() + "\n"
                       for s in steps)
        return head + "steps:\n" + body

    @classmethod
    def from_json(cls, text: str) -> TaskInstance:
        return cls.model_validate(json.loads(text))

    @classmethod
    def from_yaml(cls, text: str) -> TaskInstance:
        return cls.model_validate(load_yaml(text, where="task instance"))

    def __str__(self) -> str:
        if self.status != "ok":
            return f"{self.status}: {self.reason}"
        return " -> ".join(str(s) for s in self.steps)
