"""The backend seam: ``connect``, ``state``, ``execute``, ``disconnect`` (and a context manager)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import SemkinError
from semkin.motion.solution import Solution


class ExecutionError(SemkinError):
    """A backend could not execute a solution (not connected, wrong start state, controller fault)."""


@dataclass(frozen=True)
class RobotState:
    """What the robot reports: arm joints (rad), gripper opening (m), backend time (s)."""

    q: NDArray[np.float64]
    gripper_m: float
    time_s: float


@dataclass(frozen=True)
class SegmentReport:
    """One executed sub-solution: ``max_tracking_error_rad`` is the largest joint error while tracking."""

    stage: str
    kind: str
    duration_s: float
    max_tracking_error_rad: float = 0.0
    note: str = ""


@dataclass
class ExecutionReport:
    """What happened: per segment reports, backend events (grasp, release, ...), the final state."""

    success: bool
    segments: list[SegmentReport] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    final: RobotState | None = None
    message: str = ""

    @property
    def max_tracking_error_rad(self) -> float:
        return max((s.max_tracking_error_rad for s in self.segments), default=0.0)

    def as_dict(self) -> dict[str, Any]:
        return {
            "success": self.success, "message": self.message,
            "max_tracking_error_rad": round(self.max_tracking_error_rad, 5),
            "segments": [{"stage": s.stage, "kind": s.kind, "duration_s": round(s.duration_s, 4),
                          "max_tracking_error_rad": round(s.max_tracking_error_rad, 5), "note": s.note}
                         for s in self.segments],
            "events": self.events,
            "final": None if self.final is None else {"q": [round(float(v), 5) for v in self.final.q],
                                                      "gripper_m": round(self.final.gripper_m, 5),
                                                      "time_s": round(self.final.time_s, 4)},
        }


@runtime_checkable
class Backend(Protocol):
    def connect(self) -> None: ...

    def state(self) -> RobotState: ...

    def execute(self, solution: Solution) -> ExecutionReport: ...

    def disconnect(self) -> None: ...
