"""SDU's ur_rtde (the ``ur`` extra, in the test install) against the loopback controller: its
RTDEReceiveInterface reads it, and its RTDEControlInterface connects (dashboard 29999, RTDE 30004,
script upload to 30003, the script's ready signal), then moveJ, servoJ, servoStop, stopJ and
stopScript move the MuJoCo arm through the registers its rtde_control script reads.

ur_rtde has no port options (this needs 29999, 30003 and 30004 free on 127.0.0.1; a file lock
keeps the tests of this machine from sharing them) and holds the GIL while it connects, so the
controller runs in a child process. Skipped without ur_rtde or the ports."""

from __future__ import annotations

import fcntl
import json
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from semkin.robot import DEFAULT_ROBOT

PORTS = (29999, 30003, 30004)
SERVE = """
import json, sys, time
from semkin.sim import SimWorld, parse_scene
from semkin.execution.ur_sim import LoopbackController
world = SimWorld(parse_scene({"name": "ur_rtde", "objects": []}))
with LoopbackController(world, rtde_port=30004, script_port=30003, dashboard_port=29999) as c:
    print("ready", flush=True)
    for line in sys.stdin:  # each line asks for the arm's joints and the controller's log

        print(json.dumps({"q": world.arm_q().tolist(), "messages": c.messages}), flush=True)
"""


def _port_free(port: int) -> bool:
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


@pytest.fixture
def controller() -> Iterator[subprocess.Popen[str]]:
    with open(Path("/tmp") / "semkin-ur-rtde-ports.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not all(_port_free(p) for p in PORTS):
            pytest.skip(f"ports {PORTS} are in use")
        proc = subprocess.Popen([sys.executable, "-c", SERVE], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        try:
            assert proc.stdout is not None and proc.stdout.readline().strip() == "ready"
            yield proc
        finally:
            proc.kill()
            proc.wait()


def _ask(proc: subprocess.Popen[str]) -> dict[str, list]:  # type: ignore[type-arg]
    assert proc.stdin is not None and proc.stdout is not None
    proc.stdin.write("?\n")
    proc.stdin.flush()
    out: dict[str, list] = json.loads(proc.stdout.readline())  # type: ignore[type-arg]
    return out


def test_ur_rtde_receive_interface_reads_the_loopback_controller(controller: subprocess.Popen[str]) -> None:
    rtde_receive = pytest.importorskip("rtde_receive")
    r = rtde_receive.RTDEReceiveInterface("127.0.0.1", 125.0, ["timestamp", "actual_q", "actual_qd",
                                                               "robot_mode", "safety_mode", "runtime_state"])
    assert r.isConnected()
    time.sleep(0.2)
    assert np.allclose(r.getActualQ(), DEFAULT_ROBOT.named_pose("home"), atol=1e-3)
    assert r.getRobotMode() == 7 and r.getSafetyMode() == 1 and r.getTimestamp() > 0
    r.disconnect()


def test_ur_rtde_control_interface_moves_the_loopback_arm(controller: subprocess.Popen[str]) -> None:
    rtde_control = pytest.importorskip("rtde_control")
    home = np.array(DEFAULT_ROBOT.named_pose("home"))
    c = rtde_control.RTDEControlInterface("127.0.0.1", 500.0)
    try:
        assert c.isConnected() and c.isProgramRunning()
        # moveJ (regular command: done signal, then the clear command): rest to rest
        goal = home + np.array([0.2, 0.15, -0.15, 0.0, 0.1, 0.0])
        assert c.moveJ(goal.tolist(), 1.0, 2.0)
        assert np.abs(np.array(_ask(controller)["q"]) - goal).max() < 2e-3
        # servoJ (a real-time command) streamed at 500 Hz back home, then servoStop
        for k in range(1, 401):  # the last 150 targets hold home: the arm settles there
            t0 = c.initPeriod()
            assert c.servoJ((goal + (home - goal) * min(1.0, k / 250)).tolist(), 0.0, 0.0, 0.002, 0.1, 300.0)
            c.waitPeriod(t0)
        # the child's clock may run behind the wall clock on a loaded machine: wait for the last target
        deadline = time.monotonic() + 3.0
        while np.abs(np.array(_ask(controller)["q"]) - home).max() > 0.003 and time.monotonic() < deadline:
            c.servoJ(home.tolist(), 0.0, 0.0, 0.002, 0.1, 300.0)
            time.sleep(0.01)
        c.servoStop(4.0)
        assert np.abs(np.array(_ask(controller)["q"]) - home).max() < 0.003
        # stopJ while an async moveJ runs: the arm stops short of the goal
        assert c.moveJ(goal.tolist(), 0.5, 1.0, True)
        time.sleep(0.3)
        c.stopJ(2.0)
        q = np.array(_ask(controller)["q"])
        assert 0.01 < np.abs(q - home).max() and np.abs(q - goal).max() > 0.05
        c.stopScript()
        time.sleep(0.2)
        assert not c.isProgramRunning()
    finally:
        c.disconnect()
    log = _ask(controller)["messages"]
    assert "RTDE Control Script Loaded" in log and "movej" in log and "servo_stop" in log and "stopj" in log
    assert "Received stop script!" in log and "dashboard: PolyscopeVersion" in log
