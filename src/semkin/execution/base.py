"""The hardware seams, as lerobot shapes them: a :class:`Backend` (the arm and gripper: ``connect``,
``state``, ``execute``, ``disconnect``) and a :class:`Camera` (``connect``, ``observe``,
``disconnect``). Both are small base classes that own the connection state, the context manager
and the "call connect() first" guard; a subclass writes only the verbs that talk to its device::

    class MyBackend(Backend):
        name = "mine"
        def _connect(self) -> None: ...           # open the controller connection
        def _disconnect(self) -> None: ...
        def _state(self) -> RobotState: ...
        def _execute(self, solution: Solution) -> ExecutionReport: ...

``connect`` and ``disconnect`` are idempotent; ``state``, ``execute`` and ``observe`` raise
:class:`NotConnectedError` until ``connect`` succeeded. The simulator provides both seams
(:mod:`semkin.execution.sim`); a real robot and a real camera are separate objects.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from types import TracebackType
from typing import TYPE_CHECKING, Any, ClassVar, Self

from semkin.core.errors import SemkinError
from semkin.core.observation import Observation, RobotState

if TYPE_CHECKING:  # the motion layer is heavy to import; the seam only names its Solution
    from semkin.motion.solution import Solution


class ExecutionError(SemkinError):
    """A backend could not execute a solution (not connected, wrong start state, controller fault)."""


class NotConnectedError(ExecutionError):
    """A backend or camera was used before ``connect()`` (or after ``disconnect()``)."""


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
                          "end_time_s": round(s.end_time_s, 4), "gripper_opening_m": round(s.gripper_opening_m, 5)}
                         for s in self.segments],
            "final": None if self.final is None else {"q": [round(float(v), 5) for v in self.final.q],
                                                      "gripper_m": round(self.final.gripper_m, 5),
                                                      "time_s": round(self.final.time_s, 4)},
        }


class _Device(ABC):
    """Connection state, context manager and guard shared by the seams (``kind`` names it in errors)."""

    #: The registry name of the implementation ("sim", "ur", ...), used in messages (default: the class name).
    name: ClassVar[str] = ""
    kind: ClassVar[str] = "device"

    _connected: bool = False

    @property
    def is_connected(self) -> bool:
        return self._connected

    def connect(self) -> None:
        """Open the device; a second call is a no-op. A failure leaves it disconnected."""
        if self._connected:
            return
        self._connect()
        self._connected = True

    def disconnect(self) -> None:
        """Close the device; a no-op when not connected. It counts as closed even if closing fails."""
        if not self._connected:
            return
        try:
            self._disconnect()
        finally:
            self._connected = False

    def __enter__(self) -> Self:
        self.connect()
        return self

    def __exit__(self, et: type[BaseException] | None, ev: BaseException | None, tb: TracebackType | None) -> None:
        self.disconnect()

    def _require_connected(self, verb: str) -> None:
        if not self._connected:
            raise NotConnectedError(f"{self.name or type(self).__name__} {self.kind}: {verb}() while not connected; "
                                    "call connect() first "
                                    "(or use it as a context manager: with ... as device:)")

    @abstractmethod
    def _connect(self) -> None:
        """Open the connection to the device (raise a SemkinError naming what failed)."""

    @abstractmethod
    def _disconnect(self) -> None:
        """Release the device."""


class Backend(_Device):
    """The robot: reports its state and executes planned solutions. Subclasses implement
    ``_connect``, ``_disconnect``, ``_state`` and ``_execute``; the public verbs guard them."""

    kind = "backend"

    def state(self) -> RobotState:
        """Arm joints, gripper opening and backend time, as the robot reports them."""
        self._require_connected("state")
        return self._state()

    def execute(self, solution: Solution) -> ExecutionReport:
        """Run ``solution`` (it must start where the arm is) and report what the robot saw."""
        self._require_connected("execute")
        return self._execute(solution)

    @abstractmethod
    def _state(self) -> RobotState: ...

    @abstractmethod
    def _execute(self, solution: Solution) -> ExecutionReport: ...


class Camera(_Device):
    """The wrist RGB-D camera: each frame comes with intrinsics, camera pose and the robot state at
    the moment of the frame (an :class:`~semkin.core.observation.Observation`). Subclasses implement
    ``_connect``, ``_disconnect`` and ``_observe``."""

    kind = "camera"

    def observe(self) -> Observation:
        self._require_connected("observe")
        return self._observe()

    @abstractmethod
    def _observe(self) -> Observation: ...
