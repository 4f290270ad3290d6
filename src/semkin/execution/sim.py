"""The MuJoCo backend and camera: :class:`SimBackend` runs a motion Solution on a SimWorld,
:class:`SimCamera` renders its wrist camera. Both drive the same world::

    with SimBackend(world) as robot, SimCamera(world) as camera:
        report = robot.execute(solution)
        observation = camera.observe()

The arm's position actuators track each timed trajectory (position + velocity feed-forward);
gripper stages command the physical fingers and wait; attach/detach are planning-only (a grasp
holds by friction). The backend checks after every physics step and stops at the first fault
(tracking error beyond ``tracking_tolerance_rad``, a segment that does not start where the arm is,
an exception) or ``stop()``: it holds the arm where it is and reports what ran. The report gives what a real robot would report: tracking errors and the
gripper opening after each gripper command. The simulator's own event log (ground truth) stays
in the SimWorld, for evaluation only.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from semkin.core.observation import Observation
from semkin.execution.base import (
    Backend,
    Camera,
    ExecutionError,
    ExecutionReport,
    FaultKind,
    RobotState,
    SegmentReport,
)
from semkin.execution.config import SimBackendConfig
from semkin.motion.solution import Solution, SubSolution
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

    def _stop(self) -> None:
        """Hold the arm where it is (the position target becomes the current joints; the gripper keeps
        its last command, so a held object stays held). Only sets the
        controller's target, so it is safe inside a signal handler; a running ``execute`` sees
        :attr:`stop_requested` after the current physics step, lets the arm settle and returns."""
        self.world.set_arm_target(self.world.arm_q())

    def _hold(self) -> None:
        """After a fault or a stop: hold the current joints and let the arm come to rest."""
        w = self.world
        w.set_arm_target(w.arm_q())
        w.run_for(self.config.settle_s)

    def _execute(self, solution: Solution) -> ExecutionReport:
        w = self.world
        cfg = self.config
        dev = float(np.abs(w.arm_q() - solution.start.q).max())
        if dev > cfg.start_tolerance_rad:
            raise ExecutionError(f"sim backend: the arm is {dev:.3f} rad from the solution's start "
                                 f"(tolerance {cfg.start_tolerance_rad} rad); plan from the current state")
        segments: list[SegmentReport] = []
        fault: SegmentReport | None = None
        kind: FaultKind | None = None
        message = ""
        done = 0
        try:
            for part in solution.parts:
                if self.stop_requested:
                    kind, message = "stopped", f"stopped before {part.stage!r}"
                    break
                try:
                    seg, kind, message = self._run_part(part)
                except Exception as e:  # a fault like any other: stop here and hold the arm
                    seg = SegmentReport(part.stage, part.kind, 0.0, note=f"{type(e).__name__}: {e}", end_time_s=w.time,
                                        gripper_opening_m=w.gripper_opening(), q_end=_q(w))
                    kind, message = "exception", f"{part.stage}: {type(e).__name__}: {e}"
                if kind is not None:
                    fault = seg
                    break
                if seg is not None:
                    segments.append(seg)
                done += 1
        except BaseException:  # interrupted from outside (KeyboardInterrupt): hold the arm, then let it go on
            w.set_arm_target(w.arm_q())
            raise
        if kind is None:
            w.set_arm_target(solution.end.q)
            w.run_for(cfg.settle_s)
        else:
            self._hold()
            log.warning("execution stopped at %r (%s): %s; %d of %d parts ran", fault.stage if fault else "-", kind,
                        message, done, len(solution.parts))
        log.info("executed %d parts, max tracking error %.4f rad", done,
                 max((s.max_tracking_error_rad for s in [*segments, *([fault] if fault else [])]), default=0.0))
        skipped = [p.stage for p in solution.parts[done + (fault is not None):]]
        return ExecutionReport(kind is None, segments, self._state(), message or "ok", fault=fault, fault_kind=kind,
                               parts_done=done, skipped=skipped)

    def _run_part(self, part: SubSolution) -> tuple[SegmentReport | None, FaultKind | None, str]:
        """Run one part; stop inside it at the first fault or stop request. Returns its segment
        report (None for a planning-only part), the fault (None when it ran in full) and the message."""
        w = self.world
        cfg = self.config
        dt = w.model.opt.timestep
        t0 = w.time
        if part.trajectory is not None and part.trajectory.duration > 0:
            tr = part.trajectory
            times, q, qd = np.asarray(tr.times, float), np.asarray(tr.q, float), np.asarray(tr.qd, float)
            dev = float(np.abs(w.arm_q() - q[0]).max())
            if dev > cfg.start_tolerance_rad:
                seg = SegmentReport(part.stage, part.kind, 0.0, dev, "did not start: the arm is off the segment's start",
                                    end_time_s=w.time, gripper_opening_m=w.gripper_opening(), q_end=_q(w))
                return seg, "start_state", (f"{part.stage}: the arm is {dev:.3f} rad from the segment's start "
                                            f"(tolerance {cfg.start_tolerance_rad} rad)")
            n = int(math.ceil(times[-1] / dt))
            err = 0.0
            for k in range(1, n + 1):  # what SimWorld.follow does, with a check after every physics step
                t = min(k * dt, times[-1])
                qt = np.array([np.interp(t, times, q[:, j]) for j in range(q.shape[1])])
                qdt = np.array([np.interp(t, times, qd[:, j]) for j in range(q.shape[1])])
                w.set_arm_target(qt, qdt)
                w.step()
                e = float(np.abs(w.arm_q() - qt).max())
                err = max(err, e) if math.isfinite(e) else math.inf
                if err > cfg.tracking_tolerance_rad:
                    seg = SegmentReport(part.stage, part.kind, w.time - t0, err, f"tracking fault at t={t:.3f} s of "
                                        f"{tr.duration:.3f} s", end_time_s=w.time, gripper_opening_m=w.gripper_opening(), q_end=_q(w))
                    return seg, "tracking", (f"{part.stage}: tracking error {err:.3f} rad > "
                                             f"{cfg.tracking_tolerance_rad} rad at t={t:.3f} s of {tr.duration:.3f} s")
                if self.stop_requested:
                    seg = SegmentReport(part.stage, part.kind, w.time - t0, err, f"stopped at t={t:.3f} s of "
                                        f"{tr.duration:.3f} s", end_time_s=w.time, gripper_opening_m=w.gripper_opening(), q_end=_q(w))
                    return seg, "stopped", f"{part.stage}: stopped at t={t:.3f} s of {tr.duration:.3f} s"
            w.set_arm_target(q[-1])
            w.step()
            return (SegmentReport(part.stage, part.kind, tr.duration, err, end_time_s=w.time,
                                  gripper_opening_m=w.gripper_opening(), q_end=_q(w)), None, "")
        if part.gripper is not None:
            g = part.gripper
            w.set_arm_target(part.end.q)
            w.set_gripper(g.width_m, g.force_n)
            err = 0.0
            for _ in range(max(1, round(g.duration_s / dt))):
                w.step()
                e = float(np.abs(w.arm_q() - part.end.q).max())
                err = max(err, e) if math.isfinite(e) else math.inf
                if err > cfg.tracking_tolerance_rad:
                    seg = SegmentReport(part.stage, part.kind, w.time - t0, err, "tracking fault while the gripper moved",
                                        end_time_s=w.time, gripper_opening_m=w.gripper_opening(), q_end=_q(w))
                    return seg, "tracking", (f"{part.stage}: tracking error {err:.3f} rad > "
                                             f"{cfg.tracking_tolerance_rad} rad while the gripper moved")
                if self.stop_requested:
                    seg = SegmentReport(part.stage, part.kind, w.time - t0, err, "stopped while the gripper moved",
                                        end_time_s=w.time, gripper_opening_m=w.gripper_opening(), q_end=_q(w))
                    return seg, "stopped", f"{part.stage}: stopped while the gripper moved"
            opening = w.gripper_opening()
            note = f"opening {opening * 1000:.1f} mm"
            if g.width_m < opening - OBJECT_DETECT_M:
                note += " (stopped on an object)"
            return (SegmentReport(part.stage, part.kind, g.duration_s, err, note, end_time_s=w.time,
                                  gripper_opening_m=opening, q_end=_q(w)), None, "")
        return None, None, ""  # planning only (attach / detach / scene changes)


def _q(w: SimWorld) -> tuple[float, ...]:
    """The arm's joints now, as the controller reports them."""
    return tuple(float(v) for v in w.arm_q())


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
