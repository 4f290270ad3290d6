"""Test helpers: a small numeric IK on the DH model, to script the arm without the motion layer."""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from semkin.core.se3 import SE3
from semkin.robot import DEFAULT_ROBOT, fk

#: tcp pointing straight down, fingers closing along world x (tool y = -x).
DOWN = np.column_stack([[0, -1, 0], [-1, 0, 0], [0, 0, -1]]).astype(float)


def ik_tcp(position, seed=None, R=DOWN) -> np.ndarray:  # noqa: ANN001
    """Joint positions putting the tcp at ``position`` with orientation ``R`` (least squares)."""
    tool0_T_tcp = DEFAULT_ROBOT.tool0_T_tcp
    target = SE3(R, position) @ tool0_T_tcp.inverse()
    q0 = DEFAULT_ROBOT.named_pose("home") if seed is None else np.asarray(seed, float)

    def res(q: np.ndarray) -> np.ndarray:
        T = fk(q)
        return np.concatenate([T.t - target.t, 0.3 * (T.R - target.R).ravel()])

    sol = least_squares(res, q0)
    assert np.abs(res(sol.x)).max() < 1e-5, "IK did not converge"
    return sol.x


def move_linear(world, q_from, q_to, duration: float) -> float:  # noqa: ANN001
    """Joint-space move, smooth (cosine) profile; returns tracking error."""
    t = np.linspace(0, duration, max(2, int(duration / 0.01)))
    s = (1 - np.cos(np.pi * t / duration)) / 2
    sd = np.pi / duration * np.sin(np.pi * t / duration) / 2
    q = q_from + s[:, None] * (q_to - q_from)
    qd = sd[:, None] * (q_to - q_from)
    return world.follow(t, q, qd)
