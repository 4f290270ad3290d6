"""The MuJoCo backend: runs a motion Solution on a SimWorld.

The arm's position actuators track each timed trajectory (position + velocity feed-forward);
gripper stages command the physical fingers and wait; attach/detach are planning-only (a grasp
holds by friction). The report gives tracking errors and the simulator's grasp/release events.
"""

from __future__ import annotations

import logging
from types import TracebackType

import numpy as np

from semkin.execution.base import ExecutionError, ExecutionReport, RobotState, SegmentReport
from semkin.motion.solution import Solution
from semkin.sim.world import SimWorld

log = logging.getLogger(__name__)


class SimBackend:
    """Executes solutions on ``world``. ``start_tolerance_rad``: how far the arm may be from a solution's
    start; ``tracking_tolerance_rad``: the largest tracking error still counted as success."""

    def __init__(self, world: SimWorld, start_tolerance_rad: float = 0.03, tracking_tolerance_rad: float = 0.05,
                 settle_s: float = 0.2) -> None:
        self.world = world
        self.start_tolerance_rad = start_tolerance_rad
        self.tracking_tolerance_rad = tracking_tolerance_rad
        self.settle_s = settle_s
        self._connected = False

    # --- the seam -----------------------------------------------------------------------------
    def connect(self) -> None:
        self._connected = True

    def disconnect(self) -> None:
        self._connected = False

    def __enter__(self) -> SimBackend:
        self.connect()
        return self

    def __exit__(self, et: type[BaseException] | None, ev: BaseException | None, tb: TracebackType | None) -> None:
        self.disconnect()

    def _require(self) -> None:
        if not self._connected:
            raise ExecutionError("sim backend: not connected; call connect() first (or use it as a context manager)")

    def state(self) -> RobotState:
        self._require()
        w = self.world
        return RobotState(w.arm_q(), w.gripper_opening(), w.time)

    def execute(self, solution: Solution) -> ExecutionReport:
        self._require()
        w = self.world
        q0 = w.arm_q()
        dev = float(np.abs(q0 - solution.start.q).max())
        if dev > self.start_tolerance_rad:
            raise ExecutionError(f"sim backend: the arm is {dev:.3f} rad from the solution's start "
                                 f"(tolerance {self.start_tolerance_rad} rad); plan from the current state")
        n_events = len(w.events)
        segments: list[SegmentReport] = []
        ok = True
        message = ""
        for part in solution.parts:
            if part.trajectory is not None and part.trajectory.duration > 0:
                tr = part.trajectory
                err = w.follow(tr.times, tr.q, tr.qd, settle_s=0.0)
                segments.append(SegmentReport(part.stage, part.kind, tr.duration, err))
                if err > self.tracking_tolerance_rad and ok:
                    ok = False
                    message = f"{part.stage}: tracking error {err:.3f} rad > {self.tracking_tolerance_rad} rad"
            elif part.gripper is not None:
                g = part.gripper
                before = w.holding
                w.set_arm_target(part.end.q)
                w.set_gripper(g.width_m, g.force_n)
                w.run_for(g.duration_s)
                after = w.holding
                note = ""
                if after != before:
                    note = f"grasped {after}" if after is not None else f"released {before}"
                segments.append(SegmentReport(part.stage, part.kind, g.duration_s, 0.0,
                                              note or f"opening {w.gripper_opening() * 1000:.1f} mm"))
        w.set_arm_target(solution.end.q)
        w.run_for(self.settle_s)
        w.flush_events()
        events = list(w.events[n_events:])
        log.info("executed %d parts, max tracking error %.4f rad", len(solution.parts),
                 max((s.max_tracking_error_rad for s in segments), default=0.0))
        return ExecutionReport(ok, segments, events, self.state(), message or "ok")
