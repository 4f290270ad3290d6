"""A real UR5e + Robotiq Hand-E: :class:`UrBackend` (``--backend ur``).

How it drives the arm: this backend speaks RTDE itself (:mod:`semkin.execution.rtde`) and sends
the controller one small URScript program of its own, :data:`SERVO_SCRIPT`, on the script port
(30002); not ur_rtde's ``RTDEControlInterface`` (its ports are fixed, its constructor holds the GIL
while it connects, and it would send the same servoj / stopj through the same kind of registers;
README "A real UR5e"). The program reads RTDE input registers every cycle (the scheme of ur_rtde's
script, in the upper register range 24..47 that fieldbus adapters leave free):

=========================  ============================================================
register                   meaning
=========================  ============================================================
input_int_register_24      mode: 0 hold (sync), 1 servoJ to the target, 2 stopJ, 3 end the program
input_int_register_25      command counter (echoed on output_int_register_24)
input_double_register_24+  the six joint targets, rad
input_double_register_30   stopJ deceleration, rad/s^2
=========================  ============================================================

Execution: every timed trajectory is streamed as servoJ targets at ``frequency_hz`` on the
controller's clock (the RTDE ``timestamp``), stretched by ``1 / speed_scale``; each data package is
checked for a protective stop, the program still running, and the tracking error (actual against
the planned position at that time). Any of these, or a lost connection, sends stopJ (when the
connection is still up) and ends the solution with ``success=False`` and the reason; the
orchestrator writes its report. Gripper stages go to the Hand-E over the URCap socket while the
arm holds. Before anything moves the whole solution is checked: the joint limits, the velocities
after scaling, the robot RUNNING with safety mode NORMAL, the arm at the solution's start.

``dry_run``: the state is read and every check runs, the commands that would be sent are written
to :attr:`UrBackend.commands` and to the report's segment notes, and nothing is sent.
"""

from __future__ import annotations

import logging
import socket
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.execution.base import Backend, ExecutionError, ExecutionReport, RobotState, SegmentReport
from semkin.execution.config import UrBackendConfig
from semkin.execution.hande import OBJ_CONTACT_CLOSING, OBJ_CONTACT_OPENING, HandECalibration, HandEGripper
from semkin.execution.rtde import (
    ROBOT_MODE_RUNNING,
    ROBOT_MODES,
    SAFETY_MODES,
    SAFETY_NORMAL,
    SAFETY_PROTECTIVE_STOP,
    RtdeClient,
    RtdeError,
)
from semkin.motion.solution import Solution, SubSolution
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription

log = logging.getLogger(__name__)

REG = 24  # first register of the upper range
MODE_HOLD, MODE_SERVO, MODE_STOP, MODE_EXIT = 0, 1, 2, 3
PROGRAM_NAME = "semkin_servo"
RUNTIME_PLAYING = 2

OUTPUTS = ["timestamp", "actual_q", "actual_qd", "target_q", "actual_TCP_pose", "robot_mode", "safety_mode",
           "runtime_state", f"output_int_register_{REG}"]
INPUTS = [f"input_int_register_{REG}", f"input_int_register_{REG + 1}"] + \
         [f"input_double_register_{REG + i}" for i in range(7)]


def servo_script(frequency_hz: float = 125.0, lookahead_s: float = 0.1, gain: float = 300.0) -> str:
    """The URScript program the backend sends to the controller (and the loopback controller runs)."""
    dt = 1.0 / frequency_hz
    q = ", ".join(f"read_input_float_register({REG + i})" for i in range(6))
    return f"""def {PROGRAM_NAME}():
  textmsg("semkin: register servo started")
  write_output_integer_register({REG}, -1)
  while True:
    mode = read_input_integer_register({REG})
    if mode == {MODE_SERVO}:
      servoj([{q}], 0, 0, {dt:.6f}, {lookahead_s:.3f}, {gain:.1f})
    elif mode == {MODE_STOP}:
      stopj(read_input_float_register({REG + 6}))
      sync()
    elif mode == {MODE_EXIT}:
      break
    else:
      sync()
    end
    write_output_integer_register({REG}, read_input_integer_register({REG + 1}))
  end
end
{PROGRAM_NAME}()
"""


#: The program with the default rate, lookahead and gain.
SERVO_SCRIPT = servo_script()


@dataclass(frozen=True)
class UrState:
    """Everything the controller reports in one RTDE package (SI units; the TCP pose is
    x, y, z in m and a rotation vector in rad, in the robot's base frame)."""

    time_s: float
    q: NDArray[np.float64]
    qd: NDArray[np.float64]
    target_q: NDArray[np.float64]
    tcp_pose: NDArray[np.float64]
    robot_mode: int
    safety_mode: int
    runtime_state: int
    echo: int

    @property
    def protective_stop(self) -> bool:
        return self.safety_mode == SAFETY_PROTECTIVE_STOP

    def describe(self) -> str:
        return (f"robot mode {ROBOT_MODES.get(self.robot_mode, self.robot_mode)}, "
                f"safety mode {SAFETY_MODES.get(self.safety_mode, self.safety_mode)}")

    @staticmethod
    def of(p: dict[str, Any]) -> UrState:
        return UrState(float(p["timestamp"]), np.array(p["actual_q"]), np.array(p["actual_qd"]),
                       np.array(p["target_q"]), np.array(p["actual_TCP_pose"]), int(p["robot_mode"]),
                       int(p["safety_mode"]), int(p["runtime_state"]), int(p[f"output_int_register_{REG}"]))


class _Receiver:
    """Reads RTDE data packages on a thread and keeps the latest (as ur_rtde's receive interface does)."""

    def __init__(self, client: RtdeClient) -> None:
        self.client = client
        self.cond = threading.Condition()
        self.latest: UrState | None = None
        self.count = 0
        self.error: Exception | None = None
        self._stop = False
        self.thread = threading.Thread(target=self._run, name="rtde-receive", daemon=True)
        self.thread.start()

    def _run(self) -> None:
        while not self._stop:
            try:
                s = UrState.of(self.client.receive())
            except Exception as e:  # a lost connection is reported to whoever waits next
                with self.cond:
                    self.error = e if not self._stop else None
                    self.cond.notify_all()
                return
            with self.cond:
                self.latest, self.count = s, self.count + 1
                self.cond.notify_all()

    def next(self, after: int, timeout_s: float) -> tuple[UrState, int]:
        """The first package newer than number ``after``."""
        with self.cond:
            ok = self.cond.wait_for(lambda: self.count > after or self.error is not None, timeout=timeout_s)
            if self.error is not None:
                raise RtdeError(f"RTDE: connection lost: {self.error}")
            if not ok or self.latest is None:
                raise RtdeError(f"RTDE: no data package for {timeout_s} s (connection lost?)")
            return self.latest, self.count

    def stop(self) -> None:
        self._stop = True


class UrBackend(Backend):
    """The ``ur`` backend. ``confirm(summary)`` (optional) is asked before each solution runs;
    returning False ends it unmoved. Options: :class:`~semkin.execution.config.UrBackendConfig`."""

    name = "ur"

    def __init__(self, config: UrBackendConfig | None = None, robot: RobotDescription = DEFAULT_ROBOT,
                 calibration: HandECalibration | None = None, confirm: Callable[[str], bool] | None = None) -> None:
        self.config = config or UrBackendConfig()
        self.robot = robot
        self.confirm = confirm
        self.rtde = RtdeClient(self.config.host, self.config.rtde_port, self.config.timeout_s)
        self.gripper = HandEGripper(self.config.host, self.config.gripper_port, calibration, self.config.timeout_s)
        self.receiver: _Receiver | None = None
        #: Every command sent (or, in a dry run, that would have been sent), one line each.
        self.commands: list[str] = []
        self._seq = 0
        self._seen = 0
        self._virtual_q: NDArray[np.float64] | None = None  # dry run: where the arm would be
        self._virtual_gripper_m: float | None = None
        #: The report of every execute() call, in order.
        self.reports: list[ExecutionReport] = []

    # --- connection ---------------------------------------------------------------------------
    def _connect(self) -> None:
        c = self.config
        try:
            self.rtde.connect()
            self.rtde.setup_outputs(OUTPUTS, c.frequency_hz)
            if not c.dry_run:
                self.rtde.setup_inputs(INPUTS)
            self.rtde.start()
            self.receiver = _Receiver(self.rtde)
            s = self.ur_state()
            log.info("UR %s:%d: controller %s, %s", c.host, c.rtde_port, self.rtde.controller_version, s.describe())
            if not c.dry_run:
                self._send(MODE_HOLD, s.q)
                self._upload_script()
                self._wait_program()
                self.gripper.connect()
                self.gripper.activate()
        except Exception:
            self._close()
            raise

    def _upload_script(self) -> None:
        c = self.config
        script = servo_script(c.frequency_hz, c.lookahead_s, c.gain)
        try:
            with socket.create_connection((c.host, c.script_port), timeout=c.timeout_s) as s:
                s.sendall(script.encode())
        except OSError as e:
            raise ExecutionError(f"UR {c.host}:{c.script_port}: cannot send the servo program: {e} (the robot "
                                 "must be in Remote Control mode for the secondary interface to accept programs)") from None
        self.commands.append(f"upload {PROGRAM_NAME} ({len(script)} bytes) to port {c.script_port}")

    def _wait_program(self) -> None:
        """Wait until the program runs (it writes -1 or the counter to output_int_register_24)."""
        deadline = time.monotonic() + self.config.timeout_s
        while True:
            s = self._next()
            if s.runtime_state == RUNTIME_PLAYING and s.echo in (-1, self._seq):
                return
            if time.monotonic() > deadline:
                raise ExecutionError(f"UR: the servo program did not start within {self.config.timeout_s} s "
                                     f"(runtime state {s.runtime_state}, {s.describe()})")

    def _disconnect(self) -> None:
        try:
            if self.receiver is not None and not self.config.dry_run and self.receiver.error is None:
                self._send(MODE_EXIT, self.ur_state().q)  # the arm is at rest: the program ends
                self.commands.append(f"end {PROGRAM_NAME}")
        except RtdeError as e:  # the link is already gone: nothing more to tell the controller
            log.warning("ur backend: could not end the program on disconnect: %s", e)
        finally:
            self._close()

    def _close(self) -> None:
        if self.receiver is not None:
            self.receiver.stop()
        self.rtde.close()
        self.gripper.close()
        if self.receiver is not None:
            self.receiver.thread.join(timeout=1.0)
        self.receiver = None

    # --- state --------------------------------------------------------------------------------
    def _next(self) -> UrState:
        if self.receiver is None:
            raise RtdeError("RTDE: not connected")
        s, self._seen = self.receiver.next(self._seen, self.config.timeout_s)
        return s

    def ur_state(self) -> UrState:
        """The latest full controller state (actual q, qd, TCP pose, robot and safety mode)."""
        return self._next()

    def _state(self) -> RobotState:
        """In a dry run: where the arm and gripper would be after the commands not sent."""
        s = self._next()
        if self.config.dry_run:
            g = self._virtual_gripper_m if self._virtual_gripper_m is not None else self.robot.gripper.max_opening_m
            return RobotState(s.q if self._virtual_q is None else self._virtual_q.copy(), g, s.time_s)
        return RobotState(s.q, self.gripper.width_m(), s.time_s)

    # --- commands -----------------------------------------------------------------------------
    def _send(self, mode: int, q: NDArray[np.float64], decel: float = 0.0) -> None:
        self._seq += 1
        values: dict[str, Any] = {f"input_int_register_{REG}": mode, f"input_int_register_{REG + 1}": self._seq}
        for i in range(6):
            values[f"input_double_register_{REG + i}"] = float(q[i])
        values[f"input_double_register_{REG + 6}"] = float(decel)
        self.rtde.send(values)

    def _stop(self) -> None:
        """stopJ with the configured deceleration (a no-op in a dry run). ``Backend.stop()`` latches
        and calls this; a streaming ``_execute`` sees the latch and ends its segment."""
        if self.config.dry_run or self.receiver is None:
            return
        d = self.config.stop_deceleration_rps2
        self._send(MODE_STOP, np.zeros(6), d)
        self.commands.append(f"stopJ({d})")

    # --- checks -------------------------------------------------------------------------------
    def check(self, solution: Solution) -> None:
        """Everything that must hold before anything moves (raises ExecutionError naming it)."""
        r, c = self.robot, self.config
        lo, hi, vmax = r.lower, r.upper, np.array(r.max_velocity_rps)
        for p in solution.parts:
            tr = p.trajectory
            if tr is None:
                if p.gripper is not None:
                    self.gripper.cal.width_to_pos(p.gripper.width_m)  # a width out of range fails here
                continue
            q = np.asarray(tr.q)
            if (q < lo - 1e-6).any() or (q > hi + 1e-6).any():
                j = int(np.argwhere((q < lo - 1e-6) | (q > hi + 1e-6))[0][1])
                raise ExecutionError(f"UR: stage {p.stage!r} leaves joint {r.joint_names[j]}'s limits "
                                     f"[{lo[j]:.3f}, {hi[j]:.3f}] rad; nothing was sent")
            v = np.abs(np.asarray(tr.qd)).max(axis=0) * c.speed_scale
            if (v > vmax + 1e-6).any():
                j = int(np.argmax(v - vmax))
                raise ExecutionError(f"UR: stage {p.stage!r} needs {v[j]:.3f} rad/s on {r.joint_names[j]} at "
                                     f"speed scale {c.speed_scale} (limit {vmax[j]:.3f}); nothing was sent")
        s = self._next()
        if s.robot_mode != ROBOT_MODE_RUNNING or s.safety_mode != SAFETY_NORMAL:
            raise ExecutionError(f"UR: the robot is not ready ({s.describe()}; need RUNNING and NORMAL: release "
                                 "the brakes, clear any protective stop on the teach pendant); nothing was sent")
        if not c.dry_run and s.runtime_state != RUNTIME_PLAYING:
            raise ExecutionError(f"UR: the servo program is not running (runtime state {s.runtime_state}); "
                                 "reconnect to send it again; nothing was sent")
        q0 = self._virtual_q if c.dry_run and self._virtual_q is not None else s.q
        dev = float(np.abs(q0 - solution.start.q).max())
        if dev > c.start_tolerance_rad:
            raise ExecutionError(f"UR: the arm is {dev:.3f} rad from the solution's start (tolerance "
                                 f"{c.start_tolerance_rad} rad); plan from the current state; nothing was sent")

    def summary(self, solution: Solution) -> str:
        c = self.config
        moves = [p for p in solution.parts if p.trajectory is not None and p.trajectory.duration > 0]
        grips = [p for p in solution.parts if p.gripper is not None]
        t = sum(p.trajectory.duration for p in moves if p.trajectory is not None) / c.speed_scale
        return (f"{len(moves)} arm motions ({t:.1f} s at speed scale {c.speed_scale}), {len(grips)} gripper "
                f"commands: {', '.join(p.stage for p in solution.parts)}")

    # --- execution ----------------------------------------------------------------------------
    def _execute(self, solution: Solution) -> ExecutionReport:
        report = self._run(solution)
        self.reports.append(report)
        return report

    def _run(self, solution: Solution) -> ExecutionReport:
        self.check(solution)
        if self.confirm is not None and not self.confirm(self.summary(solution)):
            return ExecutionReport(False, [], self._state(), "declined by the operator; nothing was sent")
        segments: list[SegmentReport] = []
        try:
            for part in solution.parts:
                if part.trajectory is not None and part.trajectory.duration > 0:
                    seg, failure = self._stream(part)
                    segments.append(seg)
                    if failure:
                        return ExecutionReport(False, segments, self._final(), f"{part.stage}: {failure}")
                elif part.gripper is not None:
                    segments.append(self._grip(part))
        except (RtdeError, ExecutionError) as e:
            try:
                self._stop()
            except RtdeError:
                pass
            return ExecutionReport(False, segments, None, f"stopped: {e}")
        if self.config.dry_run:
            self._virtual_q = np.asarray(solution.end.q, float)
        return ExecutionReport(True, segments, self._final(), "dry run: nothing moved" if self.config.dry_run else "ok")

    def _final(self) -> RobotState | None:
        """The state after a motion, or None when the controller can no longer say (a lost link)."""
        try:
            return self._state()
        except (ExecutionError, RtdeError):
            return None

    def _stream(self, part: SubSolution) -> tuple[SegmentReport, str]:
        c = self.config
        tr = part.trajectory
        assert tr is not None
        times = np.asarray(tr.times) / c.speed_scale
        q = np.asarray(tr.q)
        duration = float(times[-1])
        dt = 1.0 / c.frequency_hz
        n = int(np.ceil(duration / dt))

        def at(t: float) -> NDArray[np.float64]:
            t = min(max(t, 0.0), duration)
            return np.array([np.interp(t, times, q[:, j]) for j in range(q.shape[1])])

        if c.dry_run:
            line = (f"{part.stage}: servoJ x{n + 1} at {c.frequency_hz:g} Hz over {duration:.2f} s "
                    f"(t={dt:.4f}, lookahead {c.lookahead_s}, gain {c.gain:g}) from "
                    f"{np.round(q[0], 4).tolist()} to {np.round(q[-1], 4).tolist()}")
            self.commands.append(line)
            return SegmentReport(part.stage, part.kind, duration, 0.0, "dry run: " + line), ""
        s = self._next()
        t0 = s.time_s
        err = 0.0
        self._send(MODE_SERVO, at(dt))
        while True:
            s = self._next()
            t = s.time_s - t0
            if s.protective_stop or s.safety_mode != SAFETY_NORMAL:
                return self._abort(part, t, err, f"{SAFETY_MODES.get(s.safety_mode, s.safety_mode)} at t={t:.2f} s "
                                                 "(the controller stopped the arm)")
            if s.runtime_state != RUNTIME_PLAYING:
                return self._abort(part, t, err, f"the servo program stopped at t={t:.2f} s "
                                                 f"(runtime state {s.runtime_state})")
            e = float(np.abs(s.q - at(t - dt)).max())  # the target sent one cycle ago is due now
            err = max(err, e)
            if self.stop_requested:  # Backend.stop() (a signal, the operator) already sent stopJ
                return self._abort(part, t, err, f"stopped at t={t:.2f} s (stop() was called)")
            if e > c.tracking_tolerance_rad:
                self._stop()
                return self._abort(part, t, err, f"tracking error {e:.3f} rad > {c.tracking_tolerance_rad} rad "
                                                 f"at t={t:.2f} s; stopJ sent")
            if t >= duration + dt:
                break
            self._send(MODE_SERVO, at(t + dt))
        # hold the end until the arm settles
        end = q[-1]
        deadline = s.time_s + c.settle_s
        while float(np.abs(s.q - end).max()) > c.settle_tolerance_rad and s.time_s < deadline:
            self._send(MODE_SERVO, end)
            s = self._next()
        self._send(MODE_HOLD, end)
        self.commands.append(f"{part.stage}: servoJ x{n + 1} at {c.frequency_hz:g} Hz over {duration:.2f} s")
        return SegmentReport(part.stage, part.kind, duration, err, end_time_s=s.time_s,
                             gripper_opening_m=self.gripper.width_m(), q_end=tuple(float(v) for v in s.q)), ""

    def _abort(self, part: SubSolution, t: float, err: float, why: str) -> tuple[SegmentReport, str]:
        log.error("UR: %s: %s", part.stage, why)
        self.commands.append(f"{part.stage}: aborted: {why}")
        return SegmentReport(part.stage, part.kind, t, err, why), why

    def _grip(self, part: SubSolution) -> SegmentReport:
        c = self.config
        g = part.gripper
        assert g is not None
        cal = self.gripper.cal
        pos, fr, sp = cal.width_to_pos(g.width_m), cal.force_to_reg(g.force_n), cal.speed_to_reg(c.gripper_speed_mps)
        line = f"{part.stage}: Hand-E SET POS {pos} SPE {sp} FOR {fr}; SET GTO 1 (width {g.width_m * 1000:.1f} mm, " \
               f"{g.force_n:g} N)"
        self.commands.append(line)
        if c.dry_run:
            self._virtual_gripper_m = g.width_m
            return SegmentReport(part.stage, part.kind, g.duration_s, 0.0, "dry run: " + line)
        t0 = self._next().time_s
        self.gripper.move(g.width_m, g.force_n, c.gripper_speed_mps)
        time.sleep(min(0.05, g.duration_s))  # the URCap reports OBJ 0 once the motion has begun
        obj = self.gripper.wait(c.gripper_timeout_s)
        opening = self.gripper.width_m()
        s = self._next()
        if s.protective_stop:
            raise ExecutionError(f"{part.stage}: protective stop during the gripper command")
        note = f"opening {opening * 1000:.1f} mm"
        if obj in (OBJ_CONTACT_CLOSING, OBJ_CONTACT_OPENING):
            note += " (stopped on an object)"
        return SegmentReport(part.stage, part.kind, s.time_s - t0, 0.0, note, end_time_s=s.time_s,
                             gripper_opening_m=opening, q_end=tuple(float(v) for v in s.q))


__all__ = ["SERVO_SCRIPT", "UrBackend", "UrState", "servo_script"]
