from __future__ import annotations

import numpy as np
import pytest

from semkin.core.se3 import SE3
from semkin.motion import (
    CartesianPath,
    CollisionObject,
    IKSolver,
    PlanningError,
    PlanningScene,
    SamplingPlanner,
    State,
)
from semkin.motion.solvers import first_collision, limits_for
from semkin.motion.stages import top_down
from semkin.robot import fk

from .conftest import HOME, OPEN


def test_cartesian_path_stays_on_its_line(home_state: State) -> None:
    ik = IKSolver()
    start_pose = home_state.world_T_tcp
    goal = SE3(start_pose.R, start_pose.t + np.array([0.12, -0.08, -0.15]))
    res = CartesianPath().plan(home_state, goal, limits_for(home_state, 0.5), ik)
    assert res.ok and res.fraction == 1.0
    tr = res.trajectory
    assert tr is not None
    a, b = start_pose.t, goal.t
    u = (b - a) / np.linalg.norm(b - a)
    for q in tr.q[:: max(1, len(tr.q) // 60)]:
        p = (fk(q) @ home_state.scene.robot.tool0_T_tcp)
        rel = p.t - a
        assert np.linalg.norm(rel - (rel @ u) * u) < 1e-3
        assert p.distance(start_pose)[1] < 1e-3  # orientation held
    assert np.allclose((fk(tr.q[-1]) @ home_state.scene.robot.tool0_T_tcp).t, b, atol=1e-6)


def test_cartesian_path_into_the_table_stops_with_a_reason(home_state: State) -> None:
    start_pose = home_state.world_T_tcp
    goal = SE3(start_pose.R, start_pose.t - np.array([0, 0, 0.40]))
    res = CartesianPath(min_fraction=1.0).plan(home_state, goal, limits_for(home_state, 1.0), IKSolver())
    assert not res.ok
    assert "table" in res.comment and "of the line" in res.comment
    partial = CartesianPath(min_fraction=0.5).plan(home_state, goal, limits_for(home_state, 1.0), IKSolver())
    assert partial.ok and 0.5 <= partial.fraction < 1.0


@pytest.mark.flaky(reruns=2)  # a 5 s planner timeout: wall-clock time under load
def test_ompl_plans_around_a_wall_and_the_path_is_dense_free() -> None:
    wall = CollisionObject.box("wall", (0.04, 0.8, 0.25), SE3.from_translation([0.47, -0.1, 0.0]))
    scene = PlanningScene.from_objects([CollisionObject.table(), wall])
    ik = IKSolver()
    a = ik.nearest(SE3(top_down(0.0), [0.3, -0.1, 0.15]), HOME)
    b = ik.nearest(SE3(top_down(0.0), [0.62, -0.1, 0.12]), HOME)
    assert a is not None and b is not None
    start = State(a, OPEN, scene)
    from semkin.motion import checker_for

    chk = checker_for(scene)
    assert chk.is_free(a, OPEN) and chk.is_free(b, OPEN)
    assert first_collision(chk, np.stack([a, b]), OPEN) is not None  # the straight line hits the wall
    res = SamplingPlanner(timeout_s=5.0).plan(start, b, limits_for(start, 1.0))
    assert res.ok, res.comment
    assert res.trajectory is not None
    assert first_collision(chk, res.trajectory.q, OPEN, 0.005) is None
    assert np.allclose(res.trajectory.q[-1], b)


def test_unknown_planner_lists_the_valid_ones() -> None:
    with pytest.raises(PlanningError, match="unknown OMPL planner 'RRT\\*'.*'RRTConnect'"):
        SamplingPlanner(planner="RRT*")


def test_multi_waypoint_paths_are_smoothed_or_fall_back_to_stopping(monkeypatch: pytest.MonkeyPatch) -> None:
    """The spline through these waypoints overshoots the base joint's 2 pi limit: a blended path is
    timed by TOPP-RA instead; with no blends to try, it stops at every waypoint and says why."""
    import semkin.motion.solvers as solvers
    from semkin.motion import PlanningScene
    from semkin.motion.solvers import time_waypoints
    from semkin.motion.trajectory import smooth_path, spline_samples, time_linear

    W = np.tile(HOME, (4, 1))
    W[:, 0] = [0.5, 6.28, 6.28, 0.5]
    W[2:, 5] += 1.0
    assert spline_samples(smooth_path(W), 0.01)[:, 0].max() > 2 * np.pi
    start = State(W[0], OPEN, PlanningScene.from_objects([CollisionObject.table()]))
    lim = limits_for(start, 1.0)
    rest = time_linear(W, lim)
    tr, how = time_waypoints(start, W, lim)
    assert how.startswith("; TOPP-RA on blended corners") and tr.duration < 0.9 * rest.duration
    assert tr.q[:, 0].max() <= 2 * np.pi and np.all(np.abs(tr.qd) <= lim.velocity)
    monkeypatch.setattr(solvers, "BLENDS", ())
    tr, how = time_waypoints(start, W, lim)
    assert how == "; rest-to-rest at 4 waypoints (the smoothed path leaves the joint limits)"
    assert tr.duration == pytest.approx(rest.duration)
