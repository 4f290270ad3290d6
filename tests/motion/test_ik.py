from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.core.se3 import SE3
from semkin.motion.ik import IKSolver, numeric_ik, ur_ik
from semkin.robot import DEFAULT_ROBOT, fk

joint = st.floats(-np.pi, np.pi, allow_nan=False)
config = st.tuples(joint, joint, joint, joint, joint, joint).map(np.array)


def _same_angles(a: np.ndarray, b: np.ndarray) -> bool:
    # Near the elbow singularity (elbow at ±π) acos loses digits: 1e-4 rad is still the same branch.
    return bool(np.abs((a - b + np.pi) % (2 * np.pi) - np.pi).max() < 1e-4)


@settings(max_examples=150, deadline=None)
@given(config)
def test_analytic_ik_round_trip(q: np.ndarray) -> None:
    T = fk(q)
    sols = ur_ik(T)
    atol = 1e-7
    if abs(np.sin(q[4])) < 1e-3:
        # Wrist singularity: wrist 3 is redundant with the planar joints; the closed form picks it and
        # may miss, the numeric fallback of IKSolver covers it.
        res = IKSolver(DEFAULT_ROBOT, "tool0").solve(T, q)
        assert res.solutions, "a pose from FK must have IK solutions"
        sols = res.solutions
        # The numeric fallback converges to about 1e-7; at a double singularity (the elbow stretched
        # too: q = (0, 0, 0, 0.004, 1e-6, 0), found by hypothesis) its residual tolerance of 1e-6 shows.
        atol = 1e-5
    assert sols, "a pose from FK must have IK solutions"
    for s in sols:
        F = fk(s)
        assert np.allclose(F.matrix(), T.matrix(), atol=atol)
    # Away from singularities (wrist 2 near 0 leaves wrist 3 free) the original is among them.
    if abs(np.sin(q[4])) > 1e-3:
        assert any(_same_angles(s, q) for s in sols)


@settings(max_examples=60, deadline=None)
@given(config)
def test_solver_prefers_the_seed_and_respects_limits(q: np.ndarray) -> None:
    ik = IKSolver(DEFAULT_ROBOT, "tcp")
    world_T_tcp = fk(q) @ DEFAULT_ROBOT.tool0_T_tcp
    res = ik.solve(world_T_tcp, q)
    assert res.solutions
    best = res.solutions[0]
    assert np.all(best >= DEFAULT_ROBOT.lower - 1e-9) and np.all(best <= DEFAULT_ROBOT.upper + 1e-9)
    # 1e-5: at double singularities the numeric fallback answers (its residual tolerance is 1e-6).
    assert np.allclose((fk(best) @ DEFAULT_ROBOT.tool0_T_tcp).matrix(), world_T_tcp.matrix(), atol=1e-5)
    if abs(np.sin(q[4])) > 1e-3:
        assert np.abs(best - q).max() < 1e-4


def test_numeric_fallback_converges_from_a_nearby_seed() -> None:
    q = np.array([0.3, -1.2, 1.4, -1.7, -1.5, 0.2])
    T = fk(q)
    sol = numeric_ik(T, q + 0.1, DEFAULT_ROBOT.lower, DEFAULT_ROBOT.upper)
    assert sol is not None
    assert np.allclose(fk(sol).matrix(), T.matrix(), atol=1e-5)


def test_out_of_reach_pose_has_no_solution() -> None:
    res = IKSolver().solve(SE3.from_translation([2.0, 0.0, 0.3]), DEFAULT_ROBOT.named_pose("home"))
    assert res.solutions == [] and res.reason == "out of reach"
