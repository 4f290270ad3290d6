"""Universal Robots' RTDE protocol (Real-Time Data Exchange, TCP port 30004), version 2: the
package codec and a small client. Pure Python (sockets + ``struct``), no third-party driver.

Wire format (big-endian): every package is ``uint16 size`` (header included) + ``uint8 type`` +
payload. The handshake, as the RTDE guide documents it:

====================================  ====  =====================================================
package                               type  payload (request -> reply)
====================================  ====  =====================================================
REQUEST_PROTOCOL_VERSION              86 V  uint16 version -> uint8 accepted
GET_URCONTROL_VERSION                 118 v -> uint32 major, minor, bugfix, build
TEXT_MESSAGE                          77 M  client: uint8 len, msg, uint8 len, source, uint8 level;
                                            controller: uint8 level, msg (the rest)
CONTROL_PACKAGE_SETUP_OUTPUTS         79 O  double frequency, names "a,b,c" -> uint8 recipe id,
                                            types "VECTOR6D,INT32,..." (NOT_FOUND for unknown)
CONTROL_PACKAGE_SETUP_INPUTS          73 I  names -> uint8 recipe id, types (IN_USE, NOT_FOUND)
CONTROL_PACKAGE_START                 83 S  -> uint8 accepted
CONTROL_PACKAGE_PAUSE                 80 P  -> uint8 accepted
DATA_PACKAGE                          85 U  uint8 recipe id + the recipe's fields, packed
====================================  ====  =====================================================

A recipe id of 0 in a setup reply means the recipe was refused. :class:`RtdeClient` speaks the
client side (what ur_rtde's ``RTDEReceiveInterface`` and its control interface's register writes
do); :mod:`semkin.execution.ur_sim` speaks the controller side on loopback.
"""

from __future__ import annotations

import socket
import struct
from collections.abc import Mapping, Sequence
from typing import Any

from semkin.execution.base import ExecutionError

RTDE_PORT = 30004
PROTOCOL_VERSION = 2

REQUEST_PROTOCOL_VERSION = 86
GET_URCONTROL_VERSION = 118
TEXT_MESSAGE = 77
DATA_PACKAGE = 85
SETUP_OUTPUTS = 79
SETUP_INPUTS = 73
START = 83
PAUSE = 80

HEADER = struct.Struct(">HB")

#: RTDE data types and their struct codes.
TYPE_CODES: dict[str, str] = {
    "BOOL": "?", "UINT8": "B", "UINT32": "I", "UINT64": "Q", "INT32": "i", "DOUBLE": "d",
    "VECTOR3D": "3d", "VECTOR6D": "6d", "VECTOR6INT32": "6i", "VECTOR6UINT32": "6I",
}

#: Robot modes (``robot_mode``) and safety modes (``safety_mode``) from the RTDE guide.
ROBOT_MODE_RUNNING = 7
ROBOT_MODES = {-1: "NO_CONTROLLER", 0: "DISCONNECTED", 1: "CONFIRM_SAFETY", 2: "BOOTING", 3: "POWER_OFF",
               4: "POWER_ON", 5: "IDLE", 6: "BACKDRIVE", 7: "RUNNING", 8: "UPDATING_FIRMWARE"}
SAFETY_NORMAL = 1
SAFETY_PROTECTIVE_STOP = 3
SAFETY_MODES = {1: "NORMAL", 2: "REDUCED", 3: "PROTECTIVE_STOP", 4: "RECOVERY", 5: "SAFEGUARD_STOP",
                6: "SYSTEM_EMERGENCY_STOP", 7: "ROBOT_EMERGENCY_STOP", 8: "VIOLATION", 9: "FAULT",
                10: "VALIDATE_JOINT_ID", 11: "UNDEFINED_SAFETY_MODE"}
RUNTIME_STATES = {0: "STOPPING", 1: "STOPPED", 2: "PLAYING", 3: "PAUSING", 4: "PAUSED", 5: "RESUMING"}


class RtdeError(ExecutionError):
    """The RTDE connection failed or the controller refused a request (the message says which)."""


def pack(ptype: int, payload: bytes = b"") -> bytes:
    return HEADER.pack(HEADER.size + len(payload), ptype) + payload


def field_struct(types: Sequence[str]) -> struct.Struct:
    """The packed layout of a recipe's fields (after the recipe id byte)."""
    try:
        return struct.Struct(">" + "".join(TYPE_CODES[t] for t in types))
    except KeyError as e:
        raise RtdeError(f"RTDE: unknown data type {e.args[0]!r}; types: {', '.join(TYPE_CODES)}") from None


def pack_fields(types: Sequence[str], values: Sequence[Any]) -> bytes:
    flat: list[Any] = []
    for t, v in zip(types, values, strict=True):
        if t.startswith("VECTOR"):
            flat.extend(v)
        else:
            flat.append(v)
    return field_struct(types).pack(*flat)


def unpack_fields(types: Sequence[str], data: bytes) -> list[Any]:
    flat = list(field_struct(types).unpack(data))
    out: list[Any] = []
    for t in types:
        n = 3 if t == "VECTOR3D" else 6 if t.startswith("VECTOR6") else 1
        out.append(flat[:n] if n > 1 else flat[0])
        del flat[:n]
    return out


def read_package(sock: socket.socket) -> tuple[int, bytes]:
    """One package from ``sock``: (type, payload). A closed socket raises :class:`RtdeError`."""
    head = _recv_exact(sock, HEADER.size)
    size, ptype = HEADER.unpack(head)
    if size < HEADER.size:
        raise RtdeError(f"RTDE: package size {size} shorter than its header")
    return ptype, _recv_exact(sock, size - HEADER.size)


def _recv_exact(sock: socket.socket, n: int) -> bytes:
    buf = bytearray()
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            raise RtdeError("RTDE: the connection was closed by the other side")
        buf += chunk
    return bytes(buf)


class RtdeClient:
    """The client side: negotiate version 2, set up one output and one input recipe, start, then
    read data packages (:meth:`receive`) and write the input recipe (:meth:`send`)."""

    def __init__(self, host: str, port: int = RTDE_PORT, timeout_s: float = 2.0) -> None:
        self.host, self.port, self.timeout_s = host, port, timeout_s
        self.sock: socket.socket | None = None
        self.controller_version: tuple[int, int, int, int] | None = None
        self.output_names: list[str] = []
        self.output_types: list[str] = []
        self.output_id = 0
        self.input_names: list[str] = []
        self.input_types: list[str] = []
        self.input_id = 0

    # --- connection -----------------------------------------------------------------------------
    def connect(self) -> None:
        try:
            self.sock = socket.create_connection((self.host, self.port), timeout=self.timeout_s)
        except OSError as e:
            raise RtdeError(f"RTDE: cannot connect to {self.host}:{self.port}: {e} "
                            "(is the controller on, the address right, port 30004 reachable?)") from None
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        ok = self._request(REQUEST_PROTOCOL_VERSION, struct.pack(">H", PROTOCOL_VERSION))
        if not ok or not ok[0]:
            raise RtdeError(f"RTDE: {self.host}:{self.port} refused protocol version {PROTOCOL_VERSION}")
        v = self._request(GET_URCONTROL_VERSION)
        self.controller_version = struct.unpack(">IIII", v[:16])

    def close(self) -> None:
        if self.sock is not None:
            try:
                self.sock.close()
            finally:
                self.sock = None

    def _sock(self) -> socket.socket:
        if self.sock is None:
            raise RtdeError("RTDE: not connected")
        return self.sock

    def _request(self, ptype: int, payload: bytes = b"") -> bytes:
        s = self._sock()
        try:
            s.sendall(pack(ptype, payload))
            while True:
                t, data = read_package(s)
                if t == ptype:
                    return data
                # data packages or text messages may arrive before the reply; skip them
        except OSError as e:
            raise RtdeError(f"RTDE: request {chr(ptype)!r} to {self.host}:{self.port} failed: {e}") from None

    # --- recipes ---------------------------------------------------------------------------------
    def setup_outputs(self, names: Sequence[str], frequency_hz: float) -> None:
        data = self._request(SETUP_OUTPUTS, struct.pack(">d", frequency_hz) + ",".join(names).encode())
        rid, types = data[0], data[1:].decode().split(",")
        bad = [n for n, t in zip(names, types, strict=False) if t in ("NOT_FOUND", "IN_USE")]
        if rid == 0 or bad:
            raise RtdeError(f"RTDE: output recipe refused; fields not available: {', '.join(bad) or '?'}")
        self.output_names, self.output_types, self.output_id = list(names), types, rid

    def setup_inputs(self, names: Sequence[str]) -> None:
        data = self._request(SETUP_INPUTS, ",".join(names).encode())
        rid, types = data[0], data[1:].decode().split(",")
        bad = [f"{n} ({t})" for n, t in zip(names, types, strict=False) if t in ("NOT_FOUND", "IN_USE")]
        if rid == 0 or bad:
            raise RtdeError(f"RTDE: input recipe refused: {', '.join(bad) or '?'} (another RTDE client or "
                            "fieldbus adapter may hold these registers)")
        self.input_names, self.input_types, self.input_id = list(names), types, rid

    def start(self) -> None:
        if not self._request(START)[0]:
            raise RtdeError("RTDE: the controller refused to start synchronisation")

    def pause(self) -> None:
        if not self._request(PAUSE)[0]:
            raise RtdeError("RTDE: the controller refused to pause synchronisation")

    def text_message(self, message: str, source: str = "semkin", level: int = 1) -> None:
        m, s = message.encode()[:255], source.encode()[:255]
        self._sock().sendall(pack(TEXT_MESSAGE, bytes([len(m)]) + m + bytes([len(s)]) + s + bytes([level])))

    # --- synchronisation loop -------------------------------------------------------------------
    def receive(self) -> dict[str, Any]:
        """The next data package of the output recipe, by field name (blocks up to the timeout)."""
        s = self._sock()
        try:
            while True:
                t, data = read_package(s)
                if t == DATA_PACKAGE and data and data[0] == self.output_id:
                    return dict(zip(self.output_names, unpack_fields(self.output_types, data[1:]), strict=True))
        except TimeoutError:
            raise RtdeError(f"RTDE: no data from {self.host}:{self.port} for {self.timeout_s} s "
                            "(connection lost?)") from None
        except OSError as e:
            raise RtdeError(f"RTDE: connection to {self.host}:{self.port} lost: {e}") from None

    def send(self, values: Mapping[str, Any]) -> None:
        """Write the whole input recipe (every field must be given)."""
        missing = [n for n in self.input_names if n not in values]
        if missing:
            raise RtdeError(f"RTDE: input recipe fields missing: {', '.join(missing)}")
        payload = bytes([self.input_id]) + pack_fields(self.input_types, [values[n] for n in self.input_names])
        try:
            self._sock().sendall(pack(DATA_PACKAGE, payload))
        except OSError as e:
            raise RtdeError(f"RTDE: connection to {self.host}:{self.port} lost: {e}") from None


__all__ = ["RTDE_PORT", "RtdeClient", "RtdeError", "SAFETY_MODES", "ROBOT_MODES", "pack", "read_package"]
