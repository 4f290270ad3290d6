"""The MuJoCo backend: runs a motion Solution on a SimWorld.

The arm's position actuators track each timed trajectory (position + velocity feed-forward);
gripper stages command the physical fingers and wait; attach/detach are planning-only (a grasp
holds by friction). The report gives what a real robot would report: tracking errors and the
gripper opening after each gripper command. The simulator's own event log (ground truth) stays
in the SimWorld, for evaluation only.
"""

from __future__ import annotations

import logging
from types import TracebackType

import numpy as np

from semkin.core.observation import Observation
from semkin.execution.base import ExecutionError, ExecutionReport, RobotState, SegmentReport
from semkin.motion.solution import Solution
from semkin.sim.world import SimWorld

log = logging.getLogger(__name__)

#: A gripper that stops this much wider than commanded is holding something.
OBJECT_DETECT_M = 0.002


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
        segments: list[SegmentReport] = []
        ok = True
        message = ""
        for part in solution.parts:
            if part.trajectory is not None and part.trajectory.duration > 0:
                tr = part.trajectory
                err = w.follow(tr.times, tr.q, tr.qd, settle_s=0.0)
                segments.append(SegmentReport(part.stage, part.kind, tr.duration, err, end_time_s=w.time,
                                              gripper_opening_m=w.gripper_opening(),
                                              q_end=tuple(float(v) for v in w.arm_q())))
                if err > self.tracking_tolerance_rad and ok:
                    ok = False
                    message = f"{part.stage}: tracking error {err:.3f} rad > {self.tracking_tolerance_rad} rad"
            elif part.gripper is not None:
                g = part.gripper
                w.set_arm_target(part.end.q)
                w.set_gripper(g.width_m, g.force_n)
                w.run_for(g.duration_s)
                opening = w.gripper_opening()
                note = f"opening {opening * 1000:.1f} mm"
                if g.width_m < opening - OBJECT_DETECT_M:
                    note += " (stopped on an object)"
                segments.append(SegmentReport(part.stage, part.kind, g.duration_s, 0.0, note, end_time_s=w.time,
                                              gripper_opening_m=opening, q_end=tuple(float(v) for v in w.arm_q())))
        w.set_arm_target(solution.end.q)
        w.run_for(self.settle_s)
        log.info("executed %d parts, max tracking error %.4f rad", len(solution.parts),
                 max((s.max_tracking_error_rad for s in segments), default=0.0))
        return ExecutionReport(ok, segments, self.state(), message or "ok")

    def observe(self) -> Observation:
        """The wrist camera's RGB-D frame with the robot state (the Camera seam)."""
        self._require()
        return self.world.observation("wrist")
