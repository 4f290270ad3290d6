"""SDU's ur_rtde (the ``ur`` extra) reads the loopback controller. Its RTDEReceiveInterface has no
port option (this needs port 30004 free on 127.0.0.1) and holds the GIL while it connects, so the
controller runs in a child process. Skipped without ur_rtde or the port."""

from __future__ import annotations

import socket
import subprocess
import sys
import time

import numpy as np
import pytest

from semkin.robot import DEFAULT_ROBOT

SERVE = """
import time
from semkin.sim import SimWorld, parse_scene
from semkin.execution.ur_sim import LoopbackController
world = SimWorld(parse_scene({"name": "ur_rtde", "objects": []}))
with LoopbackController(world, rtde_port=30004):
    print("ready", flush=True)
    time.sleep(30)
"""


def _port_free(port: int) -> bool:
    with socket.socket() as s:
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


def test_ur_rtde_receive_interface_reads_the_loopback_controller() -> None:
    rtde_receive = pytest.importorskip("rtde_receive")
    if not _port_free(30004):
        pytest.skip("port 30004 is in use")
    proc = subprocess.Popen([sys.executable, "-c", SERVE], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "ready"
        r = rtde_receive.RTDEReceiveInterface("127.0.0.1", 125.0, ["timestamp", "actual_q", "actual_qd",
                                                                   "robot_mode", "safety_mode", "runtime_state"])
        assert r.isConnected()
        time.sleep(0.2)
        assert np.allclose(r.getActualQ(), DEFAULT_ROBOT.named_pose("home"), atol=1e-3)
        assert r.getRobotMode() == 7 and r.getSafetyMode() == 1 and r.getTimestamp() > 0
        r.disconnect()
    finally:
        proc.kill()
        proc.wait()
