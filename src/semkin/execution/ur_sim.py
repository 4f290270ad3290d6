"""A loopback UR controller: the real protocols on 127.0.0.1, the robot from the MuJoCo arm.

For tests and for trying the ``ur`` backend without an arm. :class:`LoopbackController` serves

* **RTDE** (protocol version 2, :mod:`semkin.execution.rtde`): version negotiation, URControl
  version, text messages, output recipes at a requested rate (actual_q, actual_qd, target_q,
  actual_TCP_pose, timestamp, robot_mode, safety_mode, runtime_state, robot_status_bits,
  safety_status_bits, speed_scaling, output_int/double_register_N, input_*_register_N), input
  recipes (input_int/double_register_N and external_force_torque; several per connection,
  numbered 1.. in setup order; a register another connection holds answers ``IN_USE``), start and
  pause;
* the **script port** (secondary interface, 30002 on a robot): it accepts the backend's
  register-servo program (:func:`semkin.execution.ur.servo_script`) and runs what that program
  does each cycle (servoj to the register targets, stopj with the register deceleration, sync,
  the counter echo), and ur_rtde's ``rtde_control`` script (its command / ready / done register handshake for
  moveJ, servoJ, servoStop, stopJ and stopScript; any other command ends the program); any other
  program is refused with a text message, as it cannot interpret URScript in general;
* optionally the **dashboard server** (``dashboard_port``, 29999 on a robot): what ur_rtde's
  ``RTDEControlInterface`` asks while it connects (PolyscopeVersion, get serial number, ...);
* the **Hand-E** URCap socket (:class:`HandEServer`): SET/GET ACT, GTO, POS, SPE, FOR, OBJ, STA.

The controller steps the SimWorld every ``period_s`` of controller time (2 ms, the e-series
500 Hz), ``time_factor`` times faster than the wall clock (1.0: real time). ``protective_stop()``
injects a protective stop: the arm holds where it is, the program stops, safety mode becomes
PROTECTIVE_STOP until ``unlock_protective_stop()``.
"""

from __future__ import annotations

import logging
import re
import socket
import struct
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from semkin.core.se3 import log_so3
from semkin.execution import rtde
from semkin.execution.hande import (
    HANDE_PORT,
    OBJ_AT_POSITION,
    OBJ_CONTACT_CLOSING,
    OBJ_CONTACT_OPENING,
    OBJ_MOVING,
    STA_ACTIVE,
    HandECalibration,
)
from semkin.execution.ur import MODE_EXIT, MODE_SERVO, MODE_STOP, PROGRAM_NAME, REG
from semkin.sim.world import SimWorld

log = logging.getLogger(__name__)

CONTROLLER_VERSION = (5, 15, 0, 0)  # a PolyScope 5 e-series controller
N_REGISTERS = 48
#: Inputs other than registers that a client may set up (ur_rtde's control interface sets up
#: external_force_torque); accepted and recorded, the arm does not act on them.
OTHER_INPUTS = {"external_force_torque": "VECTOR6D", "speed_slider_mask": "UINT32", "speed_slider_fraction": "DOUBLE"}
_REG_RE = re.compile(r"^(input|output)_(int|double)_register_(\d+)$")


def _listen(port: int) -> socket.socket:
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(("127.0.0.1", port))
    s.listen(4)
    s.settimeout(0.2)
    return s


@dataclass
class _RtdeConn:
    sock: socket.socket
    out_names: list[str] = field(default_factory=list)
    out_types: list[str] = field(default_factory=list)
    out_period_s: float = 0.002
    next_send_s: float = 0.0
    in_names: list[str] = field(default_factory=list)
    in_types: list[str] = field(default_factory=list)
    #: every input recipe by id (ur_rtde's control interface sets up several over the same registers)
    in_recipes: dict[int, tuple[list[str], list[str]]] = field(default_factory=dict)
    running: bool = False
    alive: bool = True
    wlock: threading.Lock = field(default_factory=threading.Lock)


@dataclass
class _Program:
    dt_s: float
    lookahead_s: float
    gain: float


#: ur_rtde's rtde_control.script: command ids on input_int_register_<offset> (its process_cmd),
#: the real-time ones (answered every cycle), and its states on output_int_register_<offset>.
URRTDE_MOVEJ, URRTDE_SERVOJ, URRTDE_SERVO_STOP, URRTDE_STOPJ, URRTDE_STOP_SCRIPT = 1, 11, 16, 34, 255
URRTDE_REALTIME = frozenset({24, 11, 9, 10, 6, 25, 26, 27, 38, 58, 66, 67, 68, 69, 70, 71})
URRTDE_READY, URRTDE_DONE = 1, 2


@dataclass
class _MoveJ:
    """URScript movej(q, a, v) from q0: a trapezoidal speed profile on the joint that moves
    furthest (v rad/s, a rad/s^2), the others in proportion, all arriving together."""

    q0: np.ndarray
    q1: np.ndarray
    v: float
    a: float
    duration_s: float
    t_s: float = 0.0

    @staticmethod
    def of(q0: np.ndarray, q1: np.ndarray, v: float, a: float) -> _MoveJ:
        dist = float(np.abs(q1 - q0).max())
        v, a = max(v, 1e-3), max(a, 1e-3)
        if dist < v * v / a:  # never reaches v: a triangle
            v = (dist * a) ** 0.5
        duration = 0.0 if dist == 0 else dist / v + v / a
        return _MoveJ(q0.copy(), q1.copy(), v, a, duration)

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        d = self.q1 - self.q0
        dist = float(np.abs(d).max())
        if dist == 0 or t >= self.duration_s:
            return self.q1.copy(), np.zeros_like(self.q1)
        ta, v, a, T = self.v / self.a, self.v, self.a, self.duration_s
        if t < ta:
            s, sd = 0.5 * a * t * t, a * t
        elif t < T - ta:
            s, sd = 0.5 * a * ta * ta + v * (t - ta), v
        else:
            r = T - t
            s, sd = dist - 0.5 * a * r * r, a * r
        return self.q0 + d * (s / dist), d * (sd / dist)


@dataclass
class _UrRtdeProgram:
    """The state of ur_rtde's control script: register offset (0, or 24 with
    FLAG_UPPER_RANGE_REGISTERS), the main loop's ``executing_cmd``, the servo thread's target."""

    off: int
    executing: bool = False
    servo: bool = False
    servo_target: np.ndarray = field(default_factory=lambda: np.zeros(6))
    servo_dt_s: float = 0.008
    target_at_s: float = 0.0
    motion: _MoveJ | None = None
    motion_async: bool = False
    stop_decel: float | None = None


class LoopbackController:
    """RTDE + script port + Hand-E on 127.0.0.1 (port 0 = any free port; read ``.ports`` after
    ``start()``). Use as a context manager or call ``start()`` / ``close()``."""

    def __init__(self, world: SimWorld, rtde_port: int = 0, script_port: int = 0, gripper_port: int = 0,
                 time_factor: float = 1.0, period_s: float = 0.002, lockstep: bool = False,
                 dashboard_port: int | None = None) -> None:
        self.world = world
        self.time_factor = time_factor
        #: While the program servos, wait (up to 0.1 s of wall time) for the client's answer to each
        #: data package before the clock goes on: for tests on loaded machines, where the client
        #: shares this process; the protocol is the same, only the timing waits for the client.
        self.lockstep = lockstep
        self._answered = threading.Event()
        self.period_s = period_s
        self.lock = threading.RLock()
        self.in_int = [0] * N_REGISTERS
        self.in_double = [0.0] * N_REGISTERS
        self.out_int = [0] * N_REGISTERS
        self.out_double = [0.0] * N_REGISTERS
        self.robot_mode = rtde.ROBOT_MODE_RUNNING
        self.safety_mode = rtde.SAFETY_NORMAL
        self.program: _Program | None = None
        #: ur_rtde's rtde_control script, when that is the program the script port was sent
        self.urrtde: _UrRtdeProgram | None = None
        self.time_s = 0.0
        self.messages: list[str] = []
        self.other_inputs: dict[str, Any] = {}  # text messages received and sent (the controller's log)
        self._target = world.arm_q()
        self._target_prev = self._target.copy()
        self._stop_v: np.ndarray | None = None
        self._target_at_s = 0.0  # controller time the latest servo target arrived
        self._conns: list[_RtdeConn] = []
        self._in_owner: dict[str, _RtdeConn] = {}
        self._closing = False
        self._threads: list[threading.Thread] = []
        self._socks = {"rtde": _listen(rtde_port), "script": _listen(script_port)}
        if dashboard_port is not None:
            self._socks["dashboard"] = _listen(dashboard_port)
        self.hande = HandEServer(world=world, lock=self.lock, port=gripper_port, clock=lambda: self.time_s)
        self._stop_at_s: float | None = None

    @property
    def program_running(self) -> bool:
        """A program runs: the register-servo program or ur_rtde's control script."""
        return self.program is not None or self.urrtde is not None

    @property
    def ports(self) -> dict[str, int]:
        return {**{k: v.getsockname()[1] for k, v in self._socks.items()}, "gripper": self.hande.port}

    # --- life ---------------------------------------------------------------------------------
    def start(self) -> LoopbackController:
        self.hande.start()
        loops = [("ctrl", self._control_loop), ("rtde-accept", self._accept_rtde), ("script-accept", self._accept_script)]
        if "dashboard" in self._socks:
            loops.append(("dashboard-accept", lambda: self._accept("dashboard", self._serve_dashboard)))
        for name, fn in loops:
            t = threading.Thread(target=fn, name=f"loopback-{name}", daemon=True)
            t.start()
            self._threads.append(t)
        return self

    def close(self) -> None:
        self._closing = True
        for t in self._threads:
            t.join(timeout=2.0)
        for c in list(self._conns):
            self._drop(c)
        for s in self._socks.values():
            s.close()
        self.hande.close()

    def __enter__(self) -> LoopbackController:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- faults -------------------------------------------------------------------------------
    def protective_stop(self) -> None:
        """The arm holds where it is, the program stops, safety mode PROTECTIVE_STOP."""
        with self.lock:
            self.safety_mode = rtde.SAFETY_PROTECTIVE_STOP
            self.program = None
            self.urrtde = None
            self._target = self.world.arm_q()
            self._target_prev = self._target.copy()
            self.world.set_arm_target(self._target)
            self.messages.append("PROTECTIVE_STOP")

    def protective_stop_at(self, time_s: float) -> None:
        """Inject a protective stop when the controller clock reaches ``time_s``."""
        self._stop_at_s = time_s

    def unlock_protective_stop(self) -> None:
        with self.lock:
            self.safety_mode = rtde.SAFETY_NORMAL

    # --- the control loop -----------------------------------------------------------------------
    def _control_loop(self) -> None:
        wall0 = time.monotonic()
        sim0 = self.time_s
        steps = max(1, round(self.period_s / self.world.model.opt.timestep))
        while not self._closing:
            with self.lock:
                if self._stop_at_s is not None and self.time_s >= self._stop_at_s:
                    self._stop_at_s = None
                    self.protective_stop()
                self._program_cycle()
                self.world.step(steps)
                self.time_s += self.period_s
                self.hande.tick(self.time_s)
                due = [c for c in self._conns if c.running and c.alive and c.next_send_s <= self.time_s + 1e-9]
                packets = [(c, self._data_package(c)) for c in due]
                for c in due:
                    c.next_send_s += c.out_period_s
            for c, data in packets:
                self._send(c, data)
            if self.lockstep and packets and self.program is not None and self.in_int[REG] == MODE_SERVO \
                    and any(c.in_names for c, _ in packets):
                self._answered.wait(timeout=0.1)
            self._answered.clear()
            ahead = (self.time_s - sim0) / self.time_factor - (time.monotonic() - wall0)
            # always yield: the RTDE connection threads (and an in-process client) need the GIL
            # every cycle, as a real client gets its packages every cycle
            time.sleep(max(0.0, ahead))

    def _program_cycle(self) -> None:
        """One controller cycle of the register-servo program (what its URScript loop does)."""
        w = self.world
        if self.urrtde is not None:
            self._urrtde_cycle(self.urrtde)
            return
        if self.program is None:
            w.set_arm_target(self._target)
            return
        mode = self.in_int[REG]
        if mode == MODE_EXIT:  # break: the program ends, the arm holds where it is
            self._target = w.arm_q()
            w.set_arm_target(self._target)
            self.program = None
            self.messages.append(f"{PROGRAM_NAME} ended")
            return
        if mode == MODE_SERVO:
            q = np.array(self.in_double[REG:REG + 6])
            if np.abs(q - self._target).max() > 1e-12:
                self._target_prev, self._target = self._target, q
                self._target_at_s = self.time_s
            # servoj: position target; the lookahead's smoothing acts like a velocity feed-forward,
            # for the step's time t only (a target held longer is a rest: the arm does not drift past it)
            fresh = self.time_s - self._target_at_s < self.program.dt_s + 1e-9
            w.set_arm_target(self._target, (self._target - self._target_prev) / self.program.dt_s if fresh else None)
            self._stop_v = None
        elif mode == MODE_STOP:
            a = max(1e-3, self.in_double[REG + 6])
            if self._stop_v is None:
                self._stop_v = w.arm_qd()
            v = self._stop_v
            speed = float(np.abs(v).max())
            if speed > 0:
                v = v * max(0.0, speed - a * self.period_s) / speed
            self._stop_v = v
            self._target = w.arm_q() + v * self.period_s
            self._target_prev = self._target.copy()
            w.set_arm_target(self._target, v)
        else:  # sync(): hold
            self._target_prev = self._target.copy()
            w.set_arm_target(self._target)
            self._stop_v = None
        self.out_int[REG] = self.in_int[REG + 1]

    # --- RTDE ---------------------------------------------------------------------------------
    def _field(self, name: str) -> tuple[str, Any]:
        """(type, value) of an output field, or ('NOT_FOUND', None)."""
        w = self.world
        m = _REG_RE.match(name)
        if m:
            io, kind, idx = m.group(1), m.group(2), int(m.group(3))
            if idx >= N_REGISTERS:
                return "NOT_FOUND", None
            banks: dict[tuple[str, str], list[Any]] = {("input", "int"): self.in_int, ("input", "double"): self.in_double,
                                ("output", "int"): self.out_int,
                                ("output", "double"): self.out_double}
            bank = banks[(io, kind)]
            return ("INT32" if kind == "int" else "DOUBLE"), bank[idx]
        if name == "timestamp":
            return "DOUBLE", self.time_s
        if name == "actual_q":
            return "VECTOR6D", w.arm_q().tolist()
        if name == "actual_qd":
            return "VECTOR6D", w.arm_qd().tolist()
        if name == "target_q":
            return "VECTOR6D", self._target.tolist()
        if name == "actual_TCP_pose":
            p = w.tcp_pose()
            return "VECTOR6D", [*p.t.tolist(), *log_so3(p.R).tolist()]
        if name == "robot_mode":
            return "INT32", self.robot_mode
        if name == "safety_mode":
            return "INT32", self.safety_mode
        if name == "runtime_state":
            return "UINT32", 2 if self.program_running else 1
        if name == "robot_status_bits":  # bit 0 power on, bit 1 program running
            return "UINT32", 1 | (2 if self.program_running else 0)
        if name == "safety_status_bits":  # bit 0 normal, bit 2 protective stop
            return "UINT32", {rtde.SAFETY_NORMAL: 1, rtde.SAFETY_PROTECTIVE_STOP: 4}.get(self.safety_mode, 0)
        if name == "speed_scaling":
            return "DOUBLE", 1.0
        return "NOT_FOUND", None

    def _data_package(self, c: _RtdeConn) -> bytes:
        values = [self._field(n)[1] for n in c.out_names]
        return rtde.pack(rtde.DATA_PACKAGE, bytes([1]) + rtde.pack_fields(c.out_types, values))

    def _send(self, c: _RtdeConn, data: bytes) -> None:
        try:
            with c.wlock:
                c.sock.sendall(data)
        except OSError:
            self._drop(c)

    def _drop(self, c: _RtdeConn) -> None:
        c.alive = False
        with self.lock:
            if c in self._conns:
                self._conns.remove(c)
            for k in [k for k, v in self._in_owner.items() if v is c]:
                del self._in_owner[k]
        try:
            c.sock.close()
        except OSError:
            pass

    def _accept(self, name: str, handler: Any) -> None:
        s = self._socks[name]
        while not self._closing:
            try:
                conn, _ = s.accept()
            except (TimeoutError, OSError):
                continue
            t = threading.Thread(target=handler, args=(conn,), name=f"loopback-{name}-conn", daemon=True)
            t.start()

    def _accept_rtde(self) -> None:
        self._accept("rtde", self._serve_rtde)

    def _accept_script(self) -> None:
        self._accept("script", self._serve_script)

    def _serve_rtde(self, sock: socket.socket) -> None:
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        sock.settimeout(0.5)
        c = _RtdeConn(sock)
        with self.lock:
            self._conns.append(c)
        try:
            while c.alive and not self._closing:
                try:
                    ptype, data = rtde.read_package(sock)
                except TimeoutError:
                    continue
                reply = self._handle(c, ptype, data)
                if reply is not None:
                    self._send(c, rtde.pack(ptype, reply))
        except (rtde.RtdeError, OSError):
            pass
        finally:
            self._drop(c)

    def _handle(self, c: _RtdeConn, ptype: int, data: bytes) -> bytes | None:
        if ptype == rtde.REQUEST_PROTOCOL_VERSION:
            (v,) = struct.unpack(">H", data[:2])
            return bytes([1 if v == rtde.PROTOCOL_VERSION else 0])
        if ptype == rtde.GET_URCONTROL_VERSION:
            return struct.pack(">IIII", *CONTROLLER_VERSION)
        if ptype == rtde.TEXT_MESSAGE:
            length = data[0]
            self.messages.append(data[1:1 + length].decode(errors="replace"))
            return None
        if ptype == rtde.SETUP_OUTPUTS:
            (freq,) = struct.unpack(">d", data[:8])
            names = [n for n in data[8:].decode().split(",") if n]  # ur_rtde ends the list with a comma
            out_types = [self._field(n)[0] for n in names]
            ok = "NOT_FOUND" not in out_types and 0 < freq <= 500 and not c.running
            if ok:
                with self.lock:
                    c.out_names, c.out_types = names, out_types
                    c.out_period_s = 1.0 / freq
            return bytes([1 if ok else 0]) + ",".join(out_types).encode()
        if ptype == rtde.SETUP_INPUTS:
            names = [n for n in data.decode().split(",") if n]
            types: list[str] = []
            with self.lock:
                for n in names:
                    m = _REG_RE.match(n)
                    if n in OTHER_INPUTS:
                        types.append(OTHER_INPUTS[n])
                    elif not m or m.group(1) != "input" or int(m.group(3)) >= N_REGISTERS:
                        types.append("NOT_FOUND")
                    elif self._in_owner.get(n, c) is not c:
                        types.append("IN_USE")
                    else:
                        types.append("INT32" if m.group(2) == "int" else "DOUBLE")
                ok = "NOT_FOUND" not in types and "IN_USE" not in types and not c.running
                rid = 0
                if ok:
                    rid = len(c.in_recipes) + 1  # input recipes count from 1, in setup order (ur_rtde relies on it)
                    c.in_recipes[rid] = (names, types)
                    c.in_names, c.in_types = names, types
                    for n in names:
                        self._in_owner[n] = c
                else:
                    self.messages.append(f"RTDE: input recipe refused: {','.join(f'{n} {t}' for n, t in zip(names, types, strict=True) if t in ('NOT_FOUND', 'IN_USE'))}")
            return bytes([rid]) + ",".join(types).encode()
        if ptype == rtde.START:
            ok = bool(c.out_names)
            with self.lock:
                c.running = ok
                c.next_send_s = self.time_s
            return bytes([1 if ok else 0])
        if ptype == rtde.PAUSE:
            c.running = False
            return bytes([1])
        if ptype == rtde.DATA_PACKAGE:
            if data and data[0] in c.in_recipes:
                names, in_types = c.in_recipes[data[0]]
                values = rtde.unpack_fields(in_types, data[1:])
                with self.lock:
                    for n, v in zip(names, values, strict=True):
                        m = _REG_RE.match(n)
                        if m is None:  # an input this arm does not act on (kept for the record)
                            self.other_inputs[n] = v
                            continue
                        bank = self.in_int if m.group(2) == "int" else self.in_double
                        bank[int(m.group(3))] = v
                self._answered.set()
            return None
        return None

    # --- the dashboard server (29999 on a robot) ----------------------------------------------------
    def dashboard(self, line: str) -> str:
        """The answer of the dashboard server to one command line (the ones ur_rtde's
        DashboardClient sends on connect and stop; others answer as a robot does to an unknown one)."""
        cmd = line.strip()
        with self.lock:
            if cmd == "PolyscopeVersion":
                return "URSoftware {}.{}.{}.{} (loopback)".format(*CONTROLLER_VERSION)
            if cmd == "get serial number":
                return "20235500001"
            if cmd == "get robot model":
                return "UR5"
            if cmd == "is in remote control":
                return "true"
            if cmd == "programState":
                return "PLAYING rtde_control" if self.program_running else "STOPPED <unnamed>"
            if cmd == "running":
                return f"Program running: {'true' if self.program_running else 'false'}"
            if cmd == "robotmode":
                return f"Robotmode: {rtde.ROBOT_MODES.get(self.robot_mode, '?')}"
            if cmd == "safetystatus":
                return f"Safetystatus: {rtde.SAFETY_MODES.get(self.safety_mode, '?')}"
            if cmd == "stop":
                if self.program_running:
                    self.program = None
                    if self.urrtde is not None:
                        self._end_urrtde("dashboard: stop")
                    return "Stopped"
                return "Failed to execute: stop"
            if cmd == "unlock protective stop":
                self.unlock_protective_stop()
                return "Protective stop releasing"
        return f"could not understand: '{cmd}'"

    def _serve_dashboard(self, sock: socket.socket) -> None:
        sock.settimeout(0.5)
        buf = b""
        try:
            sock.sendall(b"Connected: Universal Robots Dashboard Server\n")
            while not self._closing:
                try:
                    chunk = sock.recv(256)
                except TimeoutError:
                    continue
                if not chunk:
                    return
                buf += chunk
                while b"\n" in buf:
                    line, _, buf = buf.partition(b"\n")
                    text = line.decode(errors="replace")
                    self.messages.append(f"dashboard: {text.strip()}")
                    if text.strip() == "quit":
                        sock.sendall(b"Disconnected\n")
                        return
                    sock.sendall(self.dashboard(text).encode() + b"\n")
        except OSError:
            pass
        finally:
            sock.close()

    # --- the script port ------------------------------------------------------------------------
    def _serve_script(self, sock: socket.socket) -> None:
        sock.settimeout(0.3)
        buf = b""
        try:
            while True:
                try:
                    chunk = sock.recv(65536)
                except TimeoutError:
                    break
                if not chunk:
                    break
                buf += chunk
        finally:
            sock.close()
        self.run_script(buf.decode(errors="replace"))

    def run_script(self, text: str) -> None:
        """Run a program sent to the script port: the register-servo program, or ur_rtde's
        ``rtde_control`` script (:meth:`_urrtde_cycle` does what its main loop does)."""
        if "def rtde_control():" in text:
            self._start_urrtde(text)
            return
        m = re.search(r"servoj\(\[[^\]]*\], 0, 0, ([0-9.]+), ([0-9.]+), ([0-9.]+)\)", text)
        if f"def {PROGRAM_NAME}():" not in text or m is None:
            self.messages.append("loopback controller: program refused (only the semkin register-servo program runs)")
            log.warning("loopback controller: refused a program it cannot interpret")
            return
        with self.lock:
            if self.safety_mode != rtde.SAFETY_NORMAL:
                self.messages.append("loopback controller: program refused in a protective stop")
                return
            self.out_int[REG] = -1
            self._target = self.world.arm_q()
            self._target_prev = self._target.copy()
            self.in_int[REG] = 0
            self.program = _Program(float(m.group(1)), float(m.group(2)), float(m.group(3)))
            self.messages.append("semkin: register servo started")

    # --- ur_rtde's control script -----------------------------------------------------------------
    def _start_urrtde(self, text: str) -> None:
        # ur_rtde injects the offset after the marker comment: "reg_offset_int = # int register offset\n24"
        m = re.search(r"reg_offset_int = (?:# int register offset\s*)?(\d+)", text)
        off = int(m.group(1)) if m else 0
        with self.lock:
            if self.safety_mode != rtde.SAFETY_NORMAL:
                self.messages.append("loopback controller: program refused in a protective stop")
                return
            self.program = None
            self._target = self.world.arm_q()
            self._target_prev = self._target.copy()
            self.urrtde = _UrRtdeProgram(off)
            self.out_int[off] = URRTDE_READY  # signal_ready()
            self.messages.append("RTDE Control Script Loaded")

    def _urrtde_cycle(self, p: _UrRtdeProgram) -> None:
        """One cycle of ur_rtde's control script: its main loop reads the command register
        (``input_int_register_<off>``), runs real-time commands at once (servoJ) and signals ready
        (1 on ``output_int_register_<off>``); a regular command (moveJ, stopJ, servoStop) runs to its
        end (the main thread blocks in movej / stopj), then signals done (2) and waits for the
        client's clear command (0) before it signals ready again. What the script's threads do
        (servo_thread's servoj to the latest target, move_thread for an async moveJ) runs here too."""
        w, off = self.world, p.off
        blocking = p.stop_decel is not None or (p.motion is not None and not p.motion_async)
        if blocking:
            if self._urrtde_motion_step(p):
                self.out_int[off] = URRTDE_DONE  # signal_done_with_cmd()
            return
        cmd = self.in_int[off]
        if cmd in URRTDE_REALTIME:
            if not self._urrtde_process(p, cmd):
                return
            self.out_int[off] = URRTDE_READY
        elif cmd == 0:
            p.executing = False
            self.out_int[off] = URRTDE_READY
        else:
            if not p.executing:
                if not self._urrtde_process(p, cmd):
                    return
                if p.stop_decel is None and (p.motion is None or p.motion_async):
                    self.out_int[off] = URRTDE_DONE
            p.executing = True
        if p.motion is not None:  # async moveJ (move_thread)
            if self._urrtde_motion_step(p):
                p.motion = None
        elif p.servo:
            q = p.servo_target
            if np.abs(q - self._target).max() > 1e-12:
                self._target_prev, self._target = self._target, q.copy()
                p.target_at_s = self.time_s
            # servoj(q, t): the step to a new target takes t; a target held longer is a rest
            fresh = self.time_s - p.target_at_s < p.servo_dt_s + 1e-9
            w.set_arm_target(self._target, (self._target - self._target_prev) / p.servo_dt_s if fresh else None)
        else:
            self._target_prev = self._target.copy()
            w.set_arm_target(self._target)

    def _urrtde_process(self, p: _UrRtdeProgram, cmd: int) -> bool:
        """process_cmd(cmd) for the commands emulated; False when the program ended."""
        off, d = p.off, self.in_double
        q = np.array(d[off:off + 6])
        if cmd == URRTDE_MOVEJ:
            p.servo = False
            p.motion = _MoveJ.of(self.world.arm_q(), q, d[off + 6], d[off + 7])
            p.motion_async = self.in_int[off + 1] == 1
            self.messages.append("movej")
        elif cmd == URRTDE_SERVOJ:
            p.servo_target = q
            p.servo_dt_s = max(1e-3, d[off + 8])
            p.servo = True
        elif cmd in (URRTDE_SERVO_STOP, URRTDE_STOPJ):
            p.servo = False
            p.motion = None
            p.stop_decel = max(1e-3, d[off])
            self._stop_v = None
            self.messages.append("servo_stop" if cmd == URRTDE_SERVO_STOP else "stopj")
        elif cmd == URRTDE_STOP_SCRIPT:
            self._end_urrtde("Received stop script!")
            return False
        else:  # a command this controller cannot do: the program ends, the client sees it stop
            self._end_urrtde(f"loopback controller: ur_rtde command {cmd} is not emulated; the program stopped")
            return False
        return True

    def _urrtde_motion_step(self, p: _UrRtdeProgram) -> bool:
        """One cycle of a blocking stop or a moveJ; True when it has ended."""
        w = self.world
        if p.stop_decel is not None:
            if self._stop_v is None:
                self._stop_v = w.arm_qd()
            v = self._stop_v
            speed = float(np.abs(v).max())
            if speed > 0:
                v = v * max(0.0, speed - p.stop_decel * self.period_s) / speed
            self._stop_v = v
            self._target = w.arm_q() + v * self.period_s
            self._target_prev = self._target.copy()
            w.set_arm_target(self._target, v)
            if float(np.abs(v).max()) == 0.0:
                p.stop_decel, self._stop_v = None, None
                return True
            return False
        assert p.motion is not None
        m = p.motion
        m.t_s += self.period_s
        q, qd = m.at(m.t_s)
        self._target, self._target_prev = q, q.copy()
        w.set_arm_target(q, qd)
        if m.t_s >= m.duration_s and (float(np.abs(w.arm_q() - m.q1).max()) < 1e-3 or m.t_s > m.duration_s + 1.0):
            if not p.motion_async:
                p.motion = None
            return True
        return False

    def _end_urrtde(self, why: str) -> None:
        self._target = self.world.arm_q()
        self._target_prev = self._target.copy()
        self.world.set_arm_target(self._target)
        self.urrtde = None
        self.messages.append(why)


class HandEServer:
    """The Robotiq URCap's gripper socket on 127.0.0.1. With a ``world`` the MuJoCo fingers move
    (the controller's lock and clock are shared); without one the fingers follow the requested
    position at the SPE speed (150 mm/s at 255) and stop on an object ``object_width_m`` wide."""

    def __init__(self, world: SimWorld | None = None, lock: threading.RLock | None = None, port: int = HANDE_PORT,
                 clock: Any = None, calibration: HandECalibration | None = None,
                 object_width_m: float | None = None) -> None:
        self.world = world
        self.lock = lock or threading.RLock()
        self.cal = calibration or HandECalibration()
        self.object_width_m = object_width_m
        self.clock = clock or time.monotonic
        self.regs = {"ACT": 0, "GTO": 0, "POS": 0, "SPE": 255, "FOR": 128, "STA": 0}
        self._act_at: float | None = None
        self._moved_at = 0.0
        self._width = world.gripper_opening() if world is not None else self.cal.open_m
        self._t_last = self.clock()
        self._hist: deque[tuple[float, float]] = deque(maxlen=64)
        self.log: list[str] = []  # every line received
        self._sock = _listen(port)
        self.port: int = self._sock.getsockname()[1]
        self._closing = False
        self._thread: threading.Thread | None = None

    def start(self) -> HandEServer:
        self._thread = threading.Thread(target=self._accept, name="loopback-hande", daemon=True)
        self._thread.start()
        return self

    def close(self) -> None:
        self._closing = True
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        self._sock.close()

    def __enter__(self) -> HandEServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- the fingers ----------------------------------------------------------------------------
    def tick(self, t: float) -> None:
        """Record the opening (the controller calls this every cycle when MuJoCo drives the fingers)."""
        if self.world is not None:
            self._hist.append((t, self.world.gripper_opening()))

    def _advance(self) -> None:
        """Without a world: move the fingers toward the request at the SPE speed."""
        now = self.clock()
        dt, self._t_last = now - self._t_last, now
        if self.world is not None or not self.regs["GTO"] or self.regs["STA"] != STA_ACTIVE:
            return
        goal = self.cal.pos_to_width(self.regs["POS"])
        if self.object_width_m is not None and goal < self.object_width_m <= self._width:
            goal = self.object_width_m
        step = self.cal.reg_to_speed(self.regs["SPE"]) * dt
        self._width += float(np.clip(goal - self._width, -step, step))

    def opening_m(self) -> float:
        with self.lock:
            self._advance()
            return self.world.gripper_opening() if self.world is not None else self._width

    def obj(self) -> int:
        with self.lock:
            self._advance()
            if not self.regs["GTO"]:
                return OBJ_AT_POSITION
            goal = self.cal.pos_to_width(self.regs["POS"])
            closing = goal < self.opening_m()
            if self.world is None:
                if abs(self._width - goal) < 1e-4:
                    return OBJ_AT_POSITION
                if self.object_width_m is not None and abs(self._width - self.object_width_m) < 1e-4:
                    return OBJ_CONTACT_CLOSING
                return OBJ_MOVING
            w = self.world.gripper_opening()
            if abs(w - goal) < 0.0015:
                return OBJ_AT_POSITION
            now = self.clock()
            recent = [o for t, o in self._hist if t >= now - 0.06]
            # the MuJoCo fingers' command ramps at the gripper's speed from where it last was: a
            # stall counts only after a full stroke's time
            stroke_s = self.cal.open_m / self.world.robot.gripper.speed_mps + 0.02
            if now - self._moved_at < stroke_s or len(recent) < 2 or max(recent) - min(recent) > 0.0003:
                return OBJ_MOVING
            return OBJ_CONTACT_CLOSING if closing or w > goal else OBJ_CONTACT_OPENING

    def _apply(self) -> None:
        with self.lock:
            r = self.regs
            if r["ACT"] and r["STA"] == 0:
                r["STA"] = 1
                self._act_at = self.clock()
            if not r["ACT"]:
                r["STA"] = 0
                r["GTO"] = 0
            if r["GTO"] and r["STA"] == STA_ACTIVE:
                self._moved_at = self.clock()
                if self.world is not None:
                    force = min(self.world.robot.gripper.max_force_n, self.cal.reg_to_force(r["FOR"]))
                    self.world.set_gripper(self.cal.pos_to_width(r["POS"]), force)

    def _status(self) -> int:
        with self.lock:
            if self.regs["STA"] == 1 and self._act_at is not None and self.clock() - self._act_at > 0.05:
                self.regs["STA"] = STA_ACTIVE
            return self.regs["STA"]

    # --- the socket -----------------------------------------------------------------------------
    def answer(self, line: str) -> str:
        self.log.append(line)
        parts = line.strip().split()
        if len(parts) >= 3 and parts[0] == "SET" and len(parts) % 2 == 1:
            pairs = list(zip(parts[1::2], parts[2::2], strict=True))
            if not all(k in ("ACT", "GTO", "POS", "SPE", "FOR") and v.isdigit() and 0 <= int(v) <= 255
                       for k, v in pairs):
                return "?"
            with self.lock:
                self._advance()
                for k, v in pairs:
                    self.regs[k] = int(v)
                self._apply()
            return "ack"
        if len(parts) == 2 and parts[0] == "GET":
            var = parts[1]
            if var == "POS":
                return f"POS {self.cal.width_to_pos(min(self.cal.open_m, max(self.cal.closed_m, self.opening_m())))}"
            if var == "OBJ":
                return f"OBJ {self.obj()}"
            if var == "STA":
                return f"STA {self._status()}"
            if var in self.regs:
                return f"{var} {self.regs[var]}"
        return "?"

    def _accept(self) -> None:
        while not self._closing:
            try:
                conn, _ = self._sock.accept()
            except (TimeoutError, OSError):
                continue
            threading.Thread(target=self._serve, args=(conn,), name="loopback-hande-conn", daemon=True).start()

    def _serve(self, sock: socket.socket) -> None:
        sock.settimeout(0.5)
        buf = b""
        try:
            while not self._closing:
                try:
                    chunk = sock.recv(256)
                except TimeoutError:
                    continue
                if not chunk:
                    return
                buf += chunk
                while b"\n" in buf:
                    line, _, buf = buf.partition(b"\n")
                    sock.sendall(self.answer(line.decode(errors="replace")).encode() + b"\n")
        except OSError:
            pass
        finally:
            sock.close()


__all__ = ["HandEServer", "LoopbackController"]
