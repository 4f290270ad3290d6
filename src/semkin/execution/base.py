"""The backend seam: ``connect``, ``state``, ``execute``, ``disconnect`` (and a context manager)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from semkin.core.errors import SemkinError
from semkin.core.observation import Observation, RobotState
from semkin.motion.solution import Solution


class ExecutionError(SemkinError):
    """A backend could not execute a solution (not connected, wrong start state, controller fault)."""


@dataclass(frozen=True)
class SegmentReport:
    """One executed sub-solution: ``max_tracking_error_rad`` is the largest joint error while tracking."""

    stage: str
    kind: str
    duration_s: float
    max_tracking_error_rad: float = 0.0
    note: str = ""
    #: Backend time when the segment ended (s) and the gripper opening then (m): what a real robot
    #: reports (a Hand-E reports its finger position; an opening left after closing means an object).
    end_time_s: float = 0.0
    gripper_opening_m: float = 0.0
    #: The arm's joint positions when the segment ended (rad), as the controller reports them: what
    #: verification reads the depth a motion really reached from (forward kinematics). Empty if unknown.
    q_end: tuple[float, ...] = ()


@dataclass
class ExecutionReport:
    """What happened, as the robot reports it: per-segment tracking and gripper state, the final state.

    Nothing here comes from simulator ground truth: a real robot's backend can fill every field.
    """

    success: bool
    segments: list[SegmentReport] = field(default_factory=list)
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
                          "max_tracking_error_rad": round(s.max_tracking_error_rad, 5), "note": s.note,
                          "end_time_s": round(s.end_time_s, 4), "gripper_opening_m": round(s.gripper_opening_m, 5),
                          "q_end": [round(float(v), 5) for v in s.q_end]}
                         for s in self.segments],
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


@runtime_checkable
class Camera(Protocol):
    """The wrist camera with the robot state at the moment of the frame."""

    def observe(self) -> Observation: ...
