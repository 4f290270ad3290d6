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
        def _stop(self) -> None: ...              # stop the arm now (called from a signal handler too)

``connect`` and ``disconnect`` are idempotent; ``state``, ``execute`` and ``observe`` raise
:class:`NotConnectedError` until ``connect`` succeeded. ``stop()`` latches: ``_stop`` stops the
arm (the sim holds it where it is, a real arm decelerates), a running ``execute`` returns early
with ``fault_kind="stopped"`` and what ran, and every later ``execute`` moves nothing until the
next ``connect``. A backend stops at the first fault (tracking error beyond tolerance, a
segment that does not start where the arm is, an exception), holds the arm and reports exactly
which segments ran (:class:`ExecutionReport`). The simulator provides both seams
(:mod:`semkin.execution.sim`); a real robot and a real camera are separate objects.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from types import TracebackType
from typing import TYPE_CHECKING, Any, ClassVar, Literal, Self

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
    #: The arm's joint positions when the segment ended (rad), as the controller reports them: what
    #: verification reads the depth a motion really reached from (forward kinematics). Empty if unknown.
    q_end: tuple[float, ...] = ()

    def as_dict(self) -> dict[str, Any]:
        return {"stage": self.stage, "kind": self.kind, "duration_s": round(self.duration_s, 4),
                "max_tracking_error_rad": round(self.max_tracking_error_rad, 5), "note": self.note,
                "end_time_s": round(self.end_time_s, 4), "gripper_opening_m": round(self.gripper_opening_m, 5),
                "q_end": [round(float(v), 5) for v in self.q_end]}


#: Why a backend stopped before the end of a solution.
FaultKind = Literal["tracking", "start_state", "exception", "stopped"]


@dataclass
class ExecutionReport:
    """What happened, as the robot reports it: per-segment tracking and gripper state, the final state.

    ``segments`` are the segments that ran in full, in order. On a fault the backend stops at once
    and holds the arm: ``fault_kind`` says why (``tracking``: error beyond tolerance, ``start_state``:
    a segment did not start where the arm was, ``exception``, ``stopped``: ``stop()`` was called),
    ``fault`` is the segment it hit, partly run (``duration_s``: how long it ran, with its tracking
    error; None when the stop came between segments), ``parts_done`` how many of the solution's
    parts ran in full (planning-only parts count; None: not reported) and ``skipped`` the stages
    that never started. Nothing here comes from simulator ground truth: a real robot's backend can
    fill every field.
    """

    success: bool
    segments: list[SegmentReport] = field(default_factory=list)
    final: RobotState | None = None
    message: str = ""
    fault: SegmentReport | None = None
    fault_kind: FaultKind | None = None
    parts_done: int | None = None
    skipped: list[str] = field(default_factory=list)

    @property
    def stopped(self) -> bool:
        """True when ``stop()`` ended the execution."""
        return self.fault_kind == "stopped"

    @property
    def max_tracking_error_rad(self) -> float:
        segs = [*self.segments, *([self.fault] if self.fault is not None else [])]
        return max((s.max_tracking_error_rad for s in segs), default=0.0)

    def as_dict(self) -> dict[str, Any]:
        return {
            "success": self.success, "message": self.message,
            "max_tracking_error_rad": round(self.max_tracking_error_rad, 5),
            "segments": [s.as_dict() for s in self.segments],
            "fault_kind": self.fault_kind, "fault": None if self.fault is None else self.fault.as_dict(),
            "parts_done": self.parts_done, "skipped": list(self.skipped),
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
    """The robot: reports its state, executes planned solutions and stops. Subclasses implement
    ``_connect``, ``_disconnect``, ``_state``, ``_execute`` and ``_stop``; the public verbs guard them.

    ``_execute`` polls :attr:`stop_requested` while the arm moves and returns early when it is set."""

    kind = "backend"
    _stop_requested: bool = False

    @property
    def stop_requested(self) -> bool:
        """True from ``stop()`` until the next fresh ``connect()``."""
        return self._stop_requested

    def connect(self) -> None:
        """Open the device (a fresh connection clears a latched ``stop()``)."""
        if not self._connected:
            self._stop_requested = False
        super().connect()

    def stop(self) -> None:
        """Stop the arm now, and move nothing more until the next ``connect()``.

        Safe at any time, from a signal handler too: a running ``execute`` returns early (its report
        says what ran, ``fault_kind="stopped"``); a backend that is not connected has nothing to stop."""
        self._stop_requested = True
        if self._connected:
            self._stop()

    def state(self) -> RobotState:
        """Arm joints, gripper opening and backend time, as the robot reports them."""
        self._require_connected("state")
        return self._state()

    def execute(self, solution: Solution) -> ExecutionReport:
        """Run ``solution`` (it must start where the arm is) and report what the robot saw; after
        ``stop()`` nothing moves and the report says so."""
        self._require_connected("execute")
        if self._stop_requested:
            return ExecutionReport(False, [], self._state(), "stopped: stop() was called; nothing executed",
                                   fault_kind="stopped", parts_done=0, skipped=[p.stage for p in solution.parts])
        return self._execute(solution)

    @abstractmethod
    def _state(self) -> RobotState: ...

    @abstractmethod
    def _execute(self, solution: Solution) -> ExecutionReport: ...

    @abstractmethod
    def _stop(self) -> None:
        """Stop the arm now (hold or decelerate); it may run inside a signal handler, so it must
        only command the controller, never wait on it."""


class Camera(_Device):
    """The wrist RGB-D camera: each frame comes with intrinsics, camera pose and the robot state at
    the moment of the frame (an :class:`~semkin.core.observation.Observation`). Subclasses implement
    ``_connect``, ``_disconnect`` and ``_observe``."""

    kind = "camera"
    #: Whether each frame shows the world as it is now, from where the arm now holds the camera. A
    #: replay of recorded frames is not live: it cannot scan the workspace from other poses.
    live: bool = True

    def observe(self) -> Observation:
        self._require_connected("observe")
        return self._observe()

    @abstractmethod
    def _observe(self) -> Observation: ...
