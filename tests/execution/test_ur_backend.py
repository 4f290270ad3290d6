"""UrBackend against the loopback controller (RTDE + script port + Hand-E socket on 127.0.0.1,
the robot state from the MuJoCo arm): the same planned pick-and-place as SimBackend, a protective
stop mid-trajectory, the checks before anything moves, a dry run."""

from __future__ import annotations

import time

import numpy as np
import pytest

from semkin.core.se3 import SE3
from semkin.execution import BACKENDS, ExecutionError, SimBackend
from semkin.execution.config import UrBackendConfig
from semkin.execution.ur import UrBackend
from semkin.execution.ur_sim import LoopbackController
from semkin.motion import CollisionObject, PlanningScene, Solution, State
from semkin.robot import DEFAULT_ROBOT
from semkin.sim import SimWorld, parse_scene
from tests.motion.recipes import pick_and_place_task

HOME = DEFAULT_ROBOT.named_pose("home")
OPEN = DEFAULT_ROBOT.gripper.max_opening_m
CUBE = {"id": "cube", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04], "pose": [0.5, 0.05, 0.0, 0.4]}
TARGET = (0.38, 0.22)
FAST = 2.0  # the loopback controller runs 2x faster than the wall clock
#: The loopback controller shares this process (and the GIL, on loaded cores) with the client; in
#: lockstep it waits for each answer while streaming, so a target is late by at most a cycle.
LOOPBACK_TRACKING_RAD = 0.05


def _world() -> SimWorld:
    return SimWorld(parse_scene({"name": "ur_test", "objects": [CUBE]}))


def _scene() -> PlanningScene:
    return PlanningScene.from_objects([CollisionObject.table(), CollisionObject(
        "cube", "box", tuple(CUBE["size"]), SE3.from_xyz_yaw(*CUBE["pose"]))])


@pytest.fixture(scope="module")
def solution() -> Solution:
    task = pick_and_place_task("cube", SE3.from_xyz_yaw(TARGET[0], TARGET[1], 0.0, 0.0), home=True)
    return task.plan(State(HOME, OPEN, _scene()), timeout_s=10.0)[0]


def _config(ctrl: LoopbackController, **kw: object) -> UrBackendConfig:
    p = ctrl.ports
    return UrBackendConfig(rtde_port=p["rtde"], script_port=p["script"], gripper_port=p["gripper"],
                           **{"speed_scale": 1.0, **kw})  # type: ignore[arg-type]


def test_pick_and_place_ends_where_the_sim_backend_puts_it(solution: Solution) -> None:
    ref = _world()
    with SimBackend(ref) as sim:
        assert sim.execute(solution).success
    world = _world()
    with LoopbackController(world, time_factor=FAST, lockstep=True) as ctrl:
        robot = BACKENDS.create("ur", _config(ctrl, tracking_tolerance_rad=LOOPBACK_TRACKING_RAD))
        assert isinstance(robot, UrBackend)
        with robot:
            report = robot.execute(solution)
            state = robot.ur_state()
        deadline = time.monotonic() + 2.0
        while ctrl.program is not None and time.monotonic() < deadline:  # disconnect ends the program
            time.sleep(0.01)
    assert report.success, report.message
    assert report.max_tracking_error_rad < LOOPBACK_TRACKING_RAD
    assert np.abs(world.arm_q() - ref.arm_q()).max() < 0.01
    assert np.abs(state.q - HOME).max() < 0.01 and state.safety_mode == 1
    pose, ref_pose = world.object_pose("cube"), ref.object_pose("cube")
    assert np.hypot(pose.t[0] - TARGET[0], pose.t[1] - TARGET[1]) < 0.01
    assert np.linalg.norm(pose.t - ref_pose.t) < 0.01
    segs = {s.stage: s for s in report.segments}
    assert "stopped on an object" in segs["close"].note and segs["close"].gripper_opening_m > 0.02
    assert segs["release"].gripper_opening_m > 0.045
    hande = ctrl.hande.log
    assert "SET ACT 1" in hande and any(line.startswith("SET POS ") for line in hande) and "SET GTO 1" in hande
    assert "semkin: register servo started" in ctrl.messages and "semkin_servo ended" in ctrl.messages
    world.close()
    ref.close()


def test_protective_stop_mid_trajectory_stops_the_run(solution: Solution) -> None:
    world = _world()
    with LoopbackController(world, time_factor=FAST, lockstep=True) as ctrl:
        with UrBackend(_config(ctrl, tracking_tolerance_rad=LOOPBACK_TRACKING_RAD)) as robot:
            ctrl.protective_stop_at(ctrl.time_s + 0.5)
            report = robot.execute(solution)
            with pytest.raises(ExecutionError, match="PROTECTIVE_STOP"):
                robot.check(solution)  # nothing more moves until it is cleared
    assert not report.success
    assert "PROTECTIVE_STOP" in report.message
    stopped = report.segments[-1]
    assert "PROTECTIVE_STOP" in stopped.note and report.message.startswith(stopped.stage)
    part = next(p for p in solution.parts if p.stage == stopped.stage)
    assert report.final is not None  # stopped on the way: neither at the stage's start nor at its end
    assert np.abs(report.final.q - part.start.q).max() > 0.01 and np.abs(report.final.q - part.end.q).max() > 0.01
    assert report.as_dict()["message"] == report.message
    world.close()


def test_checks_before_anything_moves(solution: Solution) -> None:
    world = _world()
    with LoopbackController(world, time_factor=FAST, lockstep=True) as ctrl:
        with UrBackend(_config(ctrl, speed_scale=1.0)) as robot:
            fast = Solution.of([p if p.trajectory is None else
                                type(p)(p.stage, p.kind, p.start, p.end,
                                        type(p.trajectory)(p.trajectory.times / 20, p.trajectory.q,
                                                           p.trajectory.qd * 20, p.trajectory.qdd * 400),
                                        p.gripper) for p in solution.parts])
            with pytest.raises(ExecutionError, match="rad/s on .* at speed scale 1.0"):
                robot.execute(fast)
        world.reset(q=HOME + 0.2)
        with UrBackend(_config(ctrl)) as robot, pytest.raises(ExecutionError, match="from the solution's start"):
            robot.execute(solution)
    world.close()


def test_dry_run_moves_nothing_and_writes_the_commands(solution: Solution) -> None:
    world = _world()
    with LoopbackController(world, time_factor=FAST, lockstep=True) as ctrl:
        q0 = world.arm_q()
        with UrBackend(_config(ctrl, dry_run=True, speed_scale=0.25)) as robot:
            report = robot.execute(solution)
        assert ctrl.program is None and not ctrl.hande.log  # no program sent, the gripper untouched
    assert report.success and report.message.startswith("dry run")
    assert np.abs(world.arm_q() - q0).max() < 1e-3
    notes = [s.note for s in report.segments]
    assert all(n.startswith("dry run: ") for n in notes)
    assert any("servoJ x" in n and "125 Hz" in n for n in notes) and any("SET POS 255" in n for n in notes)
    world.close()


def test_unreachable_controller_is_a_clear_error() -> None:
    with pytest.raises(ExecutionError, match="cannot connect to 127.0.0.1:9"):
        UrBackend(UrBackendConfig(rtde_port=9, timeout_s=0.5)).connect()
    with pytest.raises(Exception, match="speed_scale"):
        BACKENDS.config("ur", speed_scale=2.0)
