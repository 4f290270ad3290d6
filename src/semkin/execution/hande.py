"""The Robotiq Hand-E over the Robotiq Grippers URCap's ASCII socket (TCP port 63352 on the controller).

The URCap relays one-line ASCII commands to the gripper and answers each ``SET`` with ``ack`` and
each ``GET VAR`` with ``VAR n``::

    SET ACT 1          activate (after a reset: SET ACT 0 first)   -> ack
    SET GTO 1          go to the requested position                -> ack
    SET POS 0..255     requested position: 0 open, 255 closed       -> ack
    SET SPE 0..255     speed (Hand-E: 20..150 mm/s)                 -> ack
    SET FOR 0..255     grip force (Hand-E: 20..185 N)               -> ack
    GET POS            the fingers' position                        -> POS 123
    GET OBJ            0 moving, 1 stopped opening on contact, 2 stopped closing on contact (an object),
                       3 at the requested position (no object)      -> OBJ 2
    GET STA            0 reset, 1 activating, 3 active              -> STA 3

Several variables may go in one ``SET`` (``SET POS 100 SPE 255 FOR 50``), as the URCap's own
driver sends them. Widths are mapped linearly between the two measured ends of a
:class:`HandECalibration` (default: position 0 = 50 mm open, 255 = 0 mm closed); measure both ends
on your gripper (open, read ``GET POS``; close on nothing, read ``GET POS``) and set them.
"""

from __future__ import annotations

import socket
import time
from dataclasses import dataclass

from semkin.core.errors import ConfigError
from semkin.execution.base import ExecutionError

HANDE_PORT = 63352

#: OBJ values: the gripper's object-detection status.
OBJ_MOVING, OBJ_CONTACT_OPENING, OBJ_CONTACT_CLOSING, OBJ_AT_POSITION = 0, 1, 2, 3
STA_ACTIVE = 3


class GripperError(ExecutionError):
    """The gripper did not answer, refused a command or did not activate."""


@dataclass(frozen=True)
class HandECalibration:
    """Linear map between width (m, between the finger pads) and the 0..255 position register.

    ``open_pos`` is the register value read with the fingers fully open (width ``open_m``),
    ``closed_pos`` with them closed on nothing (width ``closed_m``). Force and speed map linearly
    onto the Hand-E's documented ranges."""

    open_m: float = 0.050
    closed_m: float = 0.0
    open_pos: int = 0
    closed_pos: int = 255
    min_force_n: float = 20.0
    max_force_n: float = 185.0
    min_speed_mps: float = 0.020
    max_speed_mps: float = 0.150

    def __post_init__(self) -> None:
        if not self.open_m > self.closed_m >= 0:
            raise ConfigError(f"Hand-E calibration: need open_m > closed_m >= 0, got {self.open_m}, {self.closed_m}")
        if not (0 <= self.open_pos < self.closed_pos <= 255):
            raise ConfigError(f"Hand-E calibration: need 0 <= open_pos < closed_pos <= 255, "
                              f"got {self.open_pos}, {self.closed_pos}")

    def width_to_pos(self, width_m: float) -> int:
        if not self.closed_m - 1e-9 <= width_m <= self.open_m + 1e-9:
            raise ConfigError(f"Hand-E: width {width_m} m out of range {self.closed_m}..{self.open_m} m")
        frac = (self.open_m - width_m) / (self.open_m - self.closed_m)
        return int(round(self.open_pos + frac * (self.closed_pos - self.open_pos)))

    def pos_to_width(self, pos: int) -> float:
        frac = (pos - self.open_pos) / (self.closed_pos - self.open_pos)
        return float(min(self.open_m, max(self.closed_m, self.open_m - frac * (self.open_m - self.closed_m))))

    def force_to_reg(self, force_n: float) -> int:
        lo, hi = self.min_force_n, self.max_force_n
        return int(round(255 * (min(hi, max(lo, force_n)) - lo) / (hi - lo)))

    def reg_to_force(self, reg: int) -> float:
        return self.min_force_n + reg / 255 * (self.max_force_n - self.min_force_n)

    def speed_to_reg(self, speed_mps: float) -> int:
        lo, hi = self.min_speed_mps, self.max_speed_mps
        return int(round(255 * (min(hi, max(lo, speed_mps)) - lo) / (hi - lo)))

    def reg_to_speed(self, reg: int) -> float:
        return self.min_speed_mps + reg / 255 * (self.max_speed_mps - self.min_speed_mps)


class HandEGripper:
    """A client of the URCap's gripper socket: activate, move to a width, read the position and the
    object-detected flag. Every command waits for its answer (``timeout_s``)."""

    def __init__(self, host: str, port: int = HANDE_PORT, calibration: HandECalibration | None = None,
                 timeout_s: float = 2.0) -> None:
        self.host, self.port, self.timeout_s = host, port, timeout_s
        self.cal = calibration or HandECalibration()
        self.sock: socket.socket | None = None
        self._buf = b""

    def connect(self) -> None:
        try:
            self.sock = socket.create_connection((self.host, self.port), timeout=self.timeout_s)
        except OSError as e:
            raise GripperError(f"Hand-E: cannot connect to {self.host}:{self.port}: {e} (is the Robotiq "
                               "Grippers URCap installed and the gripper listed in its toolbar?)") from None
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def close(self) -> None:
        if self.sock is not None:
            self.sock.close()
            self.sock = None

    def _ask(self, line: str) -> str:
        if self.sock is None:
            raise GripperError("Hand-E: not connected")
        try:
            self.sock.sendall(line.encode() + b"\n")
            while b"\n" not in self._buf:
                chunk = self.sock.recv(256)
                if not chunk:
                    raise GripperError(f"Hand-E: {self.host}:{self.port} closed the connection after {line!r}")
                self._buf += chunk
        except OSError as e:
            raise GripperError(f"Hand-E: {line!r} to {self.host}:{self.port} failed: {e}") from None
        answer, _, self._buf = self._buf.partition(b"\n")
        return answer.decode().strip()

    def set(self, **values: int) -> None:
        """``SET K v ...``: the URCap answers ``ack``."""
        cmd = "SET " + " ".join(f"{k.upper()} {int(v)}" for k, v in values.items())
        answer = self._ask(cmd)
        if answer != "ack":
            raise GripperError(f"Hand-E: {cmd!r} answered {answer!r}, expected 'ack'")

    def get(self, var: str) -> int:
        var = var.upper()
        answer = self._ask(f"GET {var}")
        parts = answer.split()
        if len(parts) != 2 or parts[0] != var or not parts[1].lstrip("-").isdigit():
            raise GripperError(f"Hand-E: 'GET {var}' answered {answer!r}, expected '{var} <n>'")
        return int(parts[1])

    def activate(self, wait_s: float = 5.0) -> None:
        """Reset and activate unless active already; waits for ``STA 3``."""
        if self.get("STA") == STA_ACTIVE:
            return
        self.set(act=0)
        self.set(act=1)
        deadline = time.monotonic() + wait_s
        while self.get("STA") != STA_ACTIVE:
            if time.monotonic() > deadline:
                raise GripperError(f"Hand-E: not active after {wait_s} s (STA {self.get('STA')})")
            time.sleep(0.05)

    def move(self, width_m: float, force_n: float, speed_mps: float = 0.150) -> tuple[int, int, int]:
        """Request a width with a force and a speed (returns the POS, FOR and SPE registers sent)."""
        pos, fr, sp = self.cal.width_to_pos(width_m), self.cal.force_to_reg(force_n), self.cal.speed_to_reg(speed_mps)
        self.set(pos=pos, spe=sp, **{"for": fr})
        self.set(gto=1)
        return pos, fr, sp

    def wait(self, timeout_s: float = 3.0, poll_s: float = 0.02) -> int:
        """Wait until the fingers stop (OBJ not 0); returns the OBJ value."""
        deadline = time.monotonic() + timeout_s
        while True:
            obj = self.get("OBJ")
            if obj != OBJ_MOVING:
                return obj
            if time.monotonic() > deadline:
                raise GripperError(f"Hand-E: still moving after {timeout_s} s")
            time.sleep(poll_s)

    def width_m(self) -> float:
        return self.cal.pos_to_width(self.get("POS"))

    def object_detected(self) -> bool:
        return self.get("OBJ") in (OBJ_CONTACT_OPENING, OBJ_CONTACT_CLOSING)


__all__ = ["HANDE_PORT", "GripperError", "HandECalibration", "HandEGripper"]
