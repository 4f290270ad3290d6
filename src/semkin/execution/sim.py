"""The MuJoCo backend and camera: :class:`SimBackend` runs a motion Solution on a SimWorld,
:class:`SimCamera` renders its wrist camera. Both drive the same world::

    with SimBackend(world) as robot, SimCamera(world) as camera:
        report = robot.execute(solution)
        observation = camera.observe()

The arm's position actuators track each timed trajectory (position + velocity feed-forward);
gripper stages command the physical fingers and wait; attach/detach are planning-only (a grasp
holds by friction). The report gives what a real robot would report: tracking errors and the
gripper opening after each gripper command. The simulator's own event log (ground truth) stays
in the SimWorld, for evaluation only.
"""

from __future__ import annotations

import logging

import numpy as np

from semkin.core.observation import Observation
from semkin.execution.base import Backend, Camera, ExecutionError, ExecutionReport, RobotState, SegmentReport
from semkin.execution.config import SimBackendConfig
from semkin.motion.solution import Solution
from semkin.sim.world import SimWorld

log = logging.getLogger(__name__)

#: A gripper that stops this much wider than commanded is holding something.
OBJECT_DETECT_M = 0.002


class SimBackend(Backend):
    """Executes solutions on ``world`` (the ``sim`` backend; options in :class:`SimBackendConfig`)."""

    name = "sim"

    def __init__(self, world: SimWorld, config: SimBackendConfig | None = None) -> None:
        self.world = world
        self.config = config or SimBackendConfig()

    # --- the seam -----------------------------------------------------------------------------
    def _connect(self) -> None:
        """Nothing to open: the world runs in this process."""

    def _disconnect(self) -> None:
        """Nothing to release: the world's owner closes it."""

    def _state(self) -> RobotState:
        w = self.world
        return RobotState(w.arm_q(), w.gripper_opening(), w.time)

    def _execute(self, solution: Solution) -> ExecutionReport:
        w = self.world
        tol = self.config
        q0 = w.arm_q()
        dev = float(np.abs(q0 - solution.start.q).max())
        if dev > tol.start_tolerance_rad:
            raise ExecutionError(f"sim backend: the arm is {dev:.3f} rad from the solution's start "
                                 f"(tolerance {tol.start_tolerance_rad} rad); plan from the current state")
        segments: list[SegmentReport] = []
        ok = True
        message = ""
        for part in solution.parts:
            if part.trajectory is not None and part.trajectory.duration > 0:
                tr = part.trajectory
                err = w.follow(tr.times, tr.q, tr.qd, settle_s=0.0)
                segments.append(SegmentReport(part.stage, part.kind, tr.duration, err, end_time_s=w.time,
                                              gripper_opening_m=w.gripper_opening()))
                if err > tol.tracking_tolerance_rad and ok:
                    ok = False
                    message = f"{part.stage}: tracking error {err:.3f} rad > {tol.tracking_tolerance_rad} rad"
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
                                              gripper_opening_m=opening))
        w.set_arm_target(solution.end.q)
        w.run_for(tol.settle_s)
        log.info("executed %d parts, max tracking error %.4f rad", len(solution.parts),
                 max((s.max_tracking_error_rad for s in segments), default=0.0))
        return ExecutionReport(ok, segments, self._state(), message or "ok")


class SimCamera(Camera):
    """A camera of ``world`` (the wrist camera by default): its RGB-D frame with the robot state.

    The same SimWorld drives the :class:`SimBackend`; the simulator provides both seams."""

    name = "sim"

    def __init__(self, world: SimWorld, camera: str = "wrist") -> None:
        self.world = world
        self.camera = camera

    def _connect(self) -> None:
        """Nothing to open: the renderer belongs to the world."""

    def _disconnect(self) -> None:
        """Nothing to release."""

    def _observe(self) -> Observation:
        return self.world.observation(self.camera)
