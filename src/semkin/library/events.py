"""Pipeline events: what the robot did, as the pipeline saw it (its own commands and the robot's
joint and gripper state, never the simulator's log).

A template stage declares the event its execution stands for (``emits: grasp``); when that stage's
segment has run, the orchestrator records one :class:`PipelineEvent`. A primitive's module may
refine the record (``event(kind, segment, context)``: a grasp whose fingers closed on nothing is a
``grasp_missed``; an insert names its hole).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, SerializerFunctionWrapHandler, model_serializer

from semkin.perception.types import PerceivedScene


class PipelineEvent(BaseModel):
    """One event: ``t`` (backend seconds since the run began), ``type``, the 1-based ``step``, and the
    marks and values involved (None when they do not apply)."""

    model_config = ConfigDict(extra="forbid")
    t: float
    type: str
    step: int
    mark: int | None = None
    on: int | None = None
    hole: list[int] | None = None
    opening_m: float | None = None
    direction: str | None = None
    distance_m: float | None = None
    #: A primitive's own values (for primitives added outside the package).
    details: dict[str, Any] = Field(default_factory=dict)

    @model_serializer(mode="wrap")
    def _compact(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        """In reports, only the fields that apply: no nulls, no empty ``details``."""
        data: dict[str, Any] = handler(self)
        return {k: v for k, v in data.items() if v is not None and not (k == "details" and not v)}


@dataclass(frozen=True)
class EventContext:
    """What refining an event may read: the step (1-based), its slot values and the scene it was
    planned on."""

    step: int
    slots: Mapping[str, Any]
    scene: PerceivedScene


def mark_slots(slots: Mapping[str, Any], mark_slot_names: tuple[str, ...]) -> tuple[int | None, int | None]:
    """The first two mark slots' values: the event's ``mark`` and ``on``."""
    vals = [int(slots[n]) for n in mark_slot_names if n in slots]
    return (vals[0] if vals else None), (vals[1] if len(vals) > 1 else None)
