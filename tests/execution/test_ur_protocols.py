"""The protocols the UR backend speaks, against the loopback servers: RTDE (version, recipes,
start/pause, data at the requested rate), the Hand-E URCap socket (calibration, activation, motion
at the commanded speed, object detection), a tracking error and a lost connection mid-trajectory."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from semkin.core.errors import ConfigError
from semkin.execution.config import UrBackendConfig
from semkin.execution.hande import GripperError, HandECalibration, HandEGripper
from semkin.execution.rtde import RtdeClient, RtdeError
from semkin.execution.ur import SERVO_SCRIPT, UrBackend
from semkin.execution.ur_sim import HandEServer, LoopbackController
from semkin.motion import CollisionObject, MoveTo, PlanningScene, Solution, State, Task
from semkin.motion.stages import CurrentState
from semkin.robot import DEFAULT_ROBOT
from semkin.sim import SimWorld, parse_scene

HOME = DEFAULT_ROBOT.named_pose("home")


@pytest.fixture(scope="module")
def world() -> SimWorld:
    return SimWorld(parse_scene({"name": "ur_protocols", "objects": []}))


def _to_observe() -> Solution:
    task = Task("observe", [])
    task.add(CurrentState("current"), MoveTo("observe", goal="observe"))
    scene = PlanningScene.from_objects([CollisionObject.table()])
    return task.plan(State(HOME, DEFAULT_ROBOT.gripper.max_opening_m, scene), timeout_s=5.0)[0]


def _config(ctrl: LoopbackController, **kw: object) -> UrBackendConfig:
    p = ctrl.ports
    return UrBackendConfig(rtde_port=p["rtde"], script_port=p["script"], gripper_port=p["gripper"],
                           **{"speed_scale": 1.0, **kw})  # type: ignore[arg-type]


def test_rtde_handshake_recipes_and_data_rate(world: SimWorld) -> None:
    world.reset()
    with LoopbackController(world, time_factor=4.0) as ctrl:
        a, b = RtdeClient("127.0.0.1", ctrl.ports["rtde"]), RtdeClient("127.0.0.1", ctrl.ports["rtde"])
        a.connect()
        b.connect()
        assert a.controller_version == (5, 15, 0, 0)
        with pytest.raises(RtdeError, match="not available: joint_temperatures_typo"):
            a.setup_outputs(["timestamp", "joint_temperatures_typo"], 125.0)
        a.setup_outputs(["timestamp", "actual_q", "safety_mode", "input_int_register_30"], 100.0)
        assert a.output_types == ["DOUBLE", "VECTOR6D", "INT32", "INT32"]
        a.setup_inputs(["input_int_register_30", "input_double_register_30"])
        with pytest.raises(RtdeError, match="input_int_register_30 \\(IN_USE\\)"):
            b.setup_inputs(["input_int_register_30"])
        a.text_message("hello from the test")
        a.start()
        first = a.receive()
        a.send({"input_int_register_30": 42, "input_double_register_30": 0.5})
        stamps = [a.receive()["timestamp"] for _ in range(20)]
        assert np.allclose(np.diff(stamps), 0.01, atol=1e-6)  # 100 Hz on the controller's clock
        assert np.allclose(first["actual_q"], HOME, atol=1e-3) and first["safety_mode"] == 1
        assert a.receive()["input_int_register_30"] == 42
        a.pause()
        a.close()
        b.close()
        assert "hello from the test" in ctrl.messages


def test_only_the_servo_program_runs(world: SimWorld) -> None:
    world.reset()
    with LoopbackController(world) as ctrl:
        ctrl.run_script("def prog():\n  movej([0,0,0,0,0,0])\nend\n")
        assert ctrl.program is None and "program refused" in ctrl.messages[-1]
        ctrl.run_script(SERVO_SCRIPT)
        assert ctrl.program is not None and ctrl.program.dt_s == pytest.approx(0.008)


def test_hande_calibration() -> None:
    cal = HandECalibration()
    assert cal.width_to_pos(0.050) == 0 and cal.width_to_pos(0.0) == 255 and cal.width_to_pos(0.025) == 128
    assert cal.pos_to_width(255) == 0.0 and cal.pos_to_width(0) == 0.050
    measured = HandECalibration(open_m=0.0505, closed_m=0.0008, open_pos=3, closed_pos=228)
    for w in (0.001, 0.02, 0.05):
        assert abs(measured.pos_to_width(measured.width_to_pos(w)) - w) < 0.0002
    assert cal.force_to_reg(20.0) == 0 and cal.force_to_reg(185.0) == 255 and cal.force_to_reg(500.0) == 255
    with pytest.raises(ConfigError, match="width 0.06 m out of range"):
        cal.width_to_pos(0.06)
    with pytest.raises(ConfigError, match="open_pos < closed_pos"):
        HandECalibration(open_pos=200, closed_pos=100)


def test_hande_socket_follows_at_its_speed_and_detects_an_object() -> None:
    with HandEServer(port=0, object_width_m=0.030) as server:
        g = HandEGripper("127.0.0.1", server.port)
        g.connect()
        g.activate()
        assert g.get("STA") == 3 and server.log[:3] == ["GET STA", "SET ACT 0", "SET ACT 1"]
        t = time.monotonic()
        g.move(0.040, 50.0, 0.150)
        assert g.wait() == 3 and abs(g.width_m() - 0.040) < 0.0005
        assert not g.object_detected()
        assert time.monotonic() - t > 0.010 / 0.150 * 0.9  # 10 mm at 150 mm/s
        g.move(0.0, 100.0)
        assert g.wait() == 2 and g.object_detected() and abs(g.width_m() - 0.030) < 0.0005
        assert any(line.startswith("SET POS 255 SPE 255 FOR ") for line in server.log)
        with pytest.raises(GripperError, match="answered '\\?'"):
            g.set(pos=300)
        g.close()


def test_tracking_error_beyond_tolerance_sends_stopj(world: SimWorld) -> None:
    world.reset()
    sol = _to_observe()
    with LoopbackController(world, time_factor=3.0) as ctrl:
        with UrBackend(_config(ctrl, tracking_tolerance_rad=0.002)) as robot:
            report = robot.execute(sol)
            assert "stopJ(3.0)" in robot.commands
            time.sleep(0.5)
            assert np.abs(robot.ur_state().qd).max() < 0.05  # it stopped
    assert not report.success and "tracking error" in report.message and "stopJ sent" in report.message


def test_a_lost_connection_ends_the_run_with_its_report(world: SimWorld) -> None:
    world.reset()
    sol = _to_observe()
    ctrl = LoopbackController(world, time_factor=1.0).start()
    robot = UrBackend(_config(ctrl, timeout_s=0.5, tracking_tolerance_rad=0.5))
    robot.connect()

    def cut_when_streaming() -> None:  # the controller goes away 0.2 s into the first motion
        while ctrl.in_int[24] != 1:
            time.sleep(0.005)
        time.sleep(0.2)
        ctrl.close()

    threading.Thread(target=cut_when_streaming, daemon=True).start()
    report = robot.execute(sol)
    robot.disconnect()
    assert not report.success and "connection lost" in report.message


def _urrtde_script(offset: int) -> str:
    """The parts of ur_rtde's rtde_control script the loopback reads, with the offset injected the way
    ur_rtde's ScriptClient injects it (after the marker comment)."""
    return ("def rtde_control():\n    global reg_offset_float = # float register offset\n"
            f"{offset}    global reg_offset_int = # int register offset\n{offset}\n    textmsg(\"...\")\nend\n")


def test_urrtde_script_register_handshake_without_urrtde(world: SimWorld) -> None:
    """What ur_rtde's RTDEControlInterface does with the registers (here with our own RTDE client, in
    the upper range: FLAG_UPPER_RANGE_REGISTERS): wait for ready (1), write moveJ (1) with its
    arguments, wait for done (2) while the arm moves, write clear (0), ready again; an unknown
    command ends the program."""
    world.reset()
    off = 24
    with LoopbackController(world, time_factor=4.0) as ctrl:
        ctrl.run_script(_urrtde_script(off))
        assert ctrl.urrtde is not None and ctrl.urrtde.off == off and ctrl.program_running
        c = RtdeClient("127.0.0.1", ctrl.ports["rtde"])
        c.connect()
        c.setup_outputs(["timestamp", "actual_q", "robot_status_bits", f"output_int_register_{off}"], 125.0)
        names = [f"input_int_register_{off}", f"input_int_register_{off + 1}",
                 *(f"input_double_register_{off + i}" for i in range(8))]
        c.setup_inputs(names)
        c.start()

        def wait(state: int, timeout_s: float = 5.0) -> dict[str, object]:
            deadline = time.monotonic() + timeout_s
            while True:
                p = c.receive()
                if p[f"output_int_register_{off}"] == state or time.monotonic() > deadline:
                    return p

        def send(cmd: int, q: np.ndarray, v: float = 0.0, a: float = 0.0, flag: int = 0) -> None:
            c.send({names[0]: cmd, names[1]: flag, **{names[2 + i]: float(q[i]) for i in range(6)},
                    names[8]: v, names[9]: a})

        assert wait(1)[f"output_int_register_{off}"] == 1 and int(c.receive()["robot_status_bits"]) & 2
        goal = HOME + np.array([0.3, 0.0, 0.0, 0.0, 0.0, 0.0])
        send(1, goal, v=1.0, a=2.0)
        moving = c.receive()
        assert moving[f"output_int_register_{off}"] != 2  # the main thread is in movej
        done = wait(2)
        assert done[f"output_int_register_{off}"] == 2
        assert np.abs(np.array(done["actual_q"]) - goal).max() < 2e-3
        send(0, goal)
        assert wait(1)[f"output_int_register_{off}"] == 1
        send(99, goal)  # not emulated: the program ends and says why
        deadline = time.monotonic() + 2.0
        while ctrl.urrtde is not None and time.monotonic() < deadline:
            c.receive()
        assert ctrl.urrtde is None and "command 99 is not emulated" in ctrl.messages[-1]
        assert not int(c.receive()["robot_status_bits"]) & 2
        c.close()
