from __future__ import annotations

import math

import numpy as np
import pytest

from semkin.core.se3 import SE3
from semkin.execution import Backend, ExecutionError, SimBackend
from semkin.motion import CollisionObject, PlanningScene, State
from semkin.robot import DEFAULT_ROBOT
from semkin.sim import SimWorld, parse_scene
from tests.motion.recipes import pick_and_place_task

HOME = DEFAULT_ROBOT.named_pose("home")
OPEN = DEFAULT_ROBOT.gripper.max_opening_m

OBJECTS = [
    {"id": "cube", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04], "pose": [0.5, 0.05, 0.0, 0.4]},
    {"id": "can", "kind": "cylinder", "color": "blue", "size": [0.035, 0.035, 0.07], "pose": [0.42, -0.25, 0.0, 0.0]},
    {"id": "crate", "kind": "box", "color": "green", "size": [0.08, 0.06, 0.10], "pose": [0.55, -0.1, 0.0, 0.2]},
]


def _planning_scene() -> PlanningScene:
    objs = [CollisionObject.table()]
    for o in OBJECTS:
        shape = "box" if o["kind"] == "box" else "cylinder"
        objs.append(CollisionObject(o["id"], shape, tuple(o["size"]), SE3.from_xyz_yaw(*o["pose"])))
    return PlanningScene.from_objects(objs)


@pytest.fixture(scope="module")
def world() -> SimWorld:
    return SimWorld(parse_scene({"name": "exec_test", "objects": OBJECTS}))


@pytest.mark.parametrize(("obj", "target"), [("cube", (0.38, 0.22)), ("can", (0.62, 0.15))])
def test_planned_pick_and_place_ends_at_the_target(world: SimWorld, obj: str, target: tuple[float, float]) -> None:
    world.reset()
    task = pick_and_place_task(obj, SE3.from_xyz_yaw(target[0], target[1], 0.0, 0.0), home=True)
    sol = task.plan(State(world.arm_q(), OPEN, _planning_scene()), timeout_s=10.0)[0]
    with SimBackend(world) as robot:
        assert isinstance(robot, Backend)
        report = robot.execute(sol)
    assert report.success, report.message
    assert report.max_tracking_error_rad < 0.05
    pose = world.object_pose(obj)
    assert np.hypot(pose.t[0] - target[0], pose.t[1] - target[1]) < 0.01
    assert abs(pose.t[2]) < 0.005 and pose.R[2, 2] > math.cos(math.radians(10))
    world.flush_events()
    kinds = [(e["type"], e["object"]) for e in world.events]  # the simulator's log (ground truth)
    assert ("grasp", obj) in kinds and ("release", obj) in kinds
    segs = {s.stage: s for s in report.segments}
    assert "stopped on an object" in segs["close"].note and segs["close"].gripper_opening_m > 0.02
    assert segs["release"].gripper_opening_m > 0.045
    assert np.abs(world.arm_q() - HOME).max() < 0.02
    assert report.as_dict()["segments"]


def test_guards(world: SimWorld) -> None:
    world.reset()
    task = pick_and_place_task("cube", SE3.from_xyz_yaw(0.38, 0.22, 0.0, 0.0))
    sol = task.plan(State(HOME, OPEN, _planning_scene()))[0]
    backend = SimBackend(world)
    with pytest.raises(ExecutionError, match="call connect\\(\\) first"):
        backend.execute(sol)
    world.reset(q=HOME + 0.2)
    with backend, pytest.raises(ExecutionError, match="rad from the solution's start"):
        backend.execute(sol)


def _weaken(world: SimWorld, joint: str, factor: float) -> None:
    """Real physics fault: scale one position actuator's stiffness and damping (its PD gains)."""
    a = world.model.actuator(joint).id
    world.model.actuator_gainprm[a, 0] *= factor
    world.model.actuator_biasprm[a, 1:3] *= factor


def test_a_tracking_fault_stops_at_once_and_holds_the_arm() -> None:
    """A weak shoulder (1/200 of its gains) sags under gravity: the first arm motion faults, nothing
    after it runs (the gripper never closes, nothing is grasped), and the arm is held at rest."""
    world = SimWorld(parse_scene({"name": "exec_fault", "objects": OBJECTS}))
    try:
        task = pick_and_place_task("cube", SE3.from_xyz_yaw(0.38, 0.22, 0.0, 0.0), home=True)
        sol = task.plan(State(world.arm_q(), OPEN, _planning_scene()), timeout_s=10.0)[0]
        _weaken(world, "shoulder_lift_joint", 0.005)
        with SimBackend(world) as robot:
            report = robot.execute(sol)
        assert not report.success and report.fault_kind == "tracking"
        assert report.fault is not None and report.fault.max_tracking_error_rad > 0.05
        assert report.fault.duration_s < sol.parts[report.parts_done].duration  # cut inside the segment
        assert report.max_tracking_error_rad == report.fault.max_tracking_error_rad
        assert "tracking error" in report.message and report.fault.stage in report.message
        # exactly what ran: the parts before the fault; the rest never started
        ran = [p.stage for p in sol.parts[:report.parts_done] if p.trajectory is not None or p.gripper is not None]
        assert [s.stage for s in report.segments] == ran
        assert report.skipped == [p.stage for p in sol.parts[report.parts_done + 1:]]
        assert "close" in report.skipped and "release" in report.skipped
        world.flush_events()
        assert not [e for e in world.events if e["type"] == "grasp"]  # ground truth: nothing was picked
        assert world.gripper_opening() > OPEN - 0.005  # the gripper was never closed
        assert float(np.abs(world.arm_qd()).max()) < 0.05  # held, at rest
        assert world.time < sol.duration / 2
        d = report.as_dict()
        assert d["fault_kind"] == "tracking" and d["fault"]["stage"] == report.fault.stage and d["skipped"]
    finally:
        world.close()


def test_stop_holds_the_arm_where_it_is_and_latches(world: SimWorld) -> None:
    """stop() in the middle of a motion (as a signal handler calls it): the segment is cut, the arm
    holds near where it was, the rest never runs, and nothing moves until the next connect()."""
    world.reset()
    task = pick_and_place_task("cube", SE3.from_xyz_yaw(0.38, 0.22, 0.0, 0.0), home=True)
    sol = task.plan(State(world.arm_q(), OPEN, _planning_scene()), timeout_s=10.0)[0]
    backend = SimBackend(world)
    at_stop: list[np.ndarray] = []

    def stop_once(w: SimWorld) -> None:
        if not at_stop and w.time > 0.3:
            at_stop.append(w.arm_q())
            backend.stop()

    world.add_step_hook(stop_once, 0.01)
    try:
        with backend:
            report = backend.execute(sol)
            assert not report.success and report.stopped and report.fault is not None
            assert "stopped" in report.fault.note and report.skipped
            assert float(np.abs(world.arm_q() - at_stop[0]).max()) < 0.02  # held where it was
            assert float(np.abs(world.arm_qd()).max()) < 0.05
            t = world.time
            again = backend.execute(sol)  # latched: nothing moves
            assert again.stopped and again.parts_done == 0 and not again.segments and world.time == t
        with backend:  # a fresh connection clears the stop
            assert not backend.stop_requested
    finally:
        world.step_hooks.clear()


def test_a_segment_off_the_arm_or_a_raising_command_stops_there(world: SimWorld) -> None:
    """The other faults: a segment that does not start where the arm is (a stale plan, 0.1 rad off)
    does not start; a gripper command the hardware refuses (1 m opening) is an exception fault."""
    from dataclasses import replace

    from semkin.motion.solution import GripperCommand, Solution
    from semkin.motion.trajectory import JointTrajectory

    world.reset()
    task = pick_and_place_task("cube", SE3.from_xyz_yaw(0.38, 0.22, 0.0, 0.0), home=True)
    sol = task.plan(State(world.arm_q(), OPEN, _planning_scene()), timeout_s=10.0)[0]
    moves = [i for i, p in enumerate(sol.parts) if p.trajectory is not None and p.trajectory.duration > 0]
    k = moves[1]
    tr = sol.parts[k].trajectory
    assert tr is not None
    stale = replace(sol.parts[k], trajectory=JointTrajectory(tr.times, tr.q + 0.1, tr.qd, tr.qdd))
    with SimBackend(world) as robot:
        report = robot.execute(Solution.of([*sol.parts[:k], stale, *sol.parts[k + 1:]]))
    assert report.fault_kind == "start_state" and report.parts_done == k and report.fault is not None
    assert report.fault.stage == sol.parts[k].stage and report.fault.duration_s == 0.0
    assert report.skipped == [p.stage for p in sol.parts[k + 1:]]

    world.reset()
    g = next(i for i, p in enumerate(sol.parts) if p.gripper is not None)
    bad = replace(sol.parts[g], gripper=GripperCommand(1.0, 60.0, 0.5))
    with SimBackend(world) as robot:
        report = robot.execute(Solution.of([*sol.parts[:g], bad, *sol.parts[g + 1:]]))
    assert report.fault_kind == "exception" and report.parts_done == g and report.fault is not None
    assert "ConfigError" in report.fault.note and "out of range" in report.message
    assert float(np.abs(world.arm_qd()).max()) < 0.05
