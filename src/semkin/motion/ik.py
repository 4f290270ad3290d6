"""Inverse kinematics: every analytic UR solution from the DH parameters, a numeric fallback,
filtering by joint limits and collisions, and the choice nearest to a seed.

The closed form follows Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
Arms" (2013): shoulder pan from the wrist centre, wrist 2 from the tool position, wrist 3 from
the orientation, then a planar 2R problem for shoulder lift and elbow, and wrist 1 from the rest.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from semkin.core.se3 import SE3
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription
from semkin.robot.kinematics import DH_A, DH_ALPHA, DH_D, dh_transform, fk

log = logging.getLogger(__name__)
Array = NDArray[np.float64]

_TWO_PI = 2 * np.pi


def _wrap(a: Array | float) -> Array:
    return (np.asarray(a, dtype=float) + np.pi) % _TWO_PI - np.pi


def ur_ik(base_T_tool0: SE3, q6_default: float = 0.0) -> list[Array]:
    """All (up to 8) analytic solutions for a flange pose, each joint in (-pi, pi].

    ``q6_default`` is used for wrist 3 at the wrist singularity (wrist 2 = 0), where it is free.
    """
    d1, d4, d5, d6 = DH_D[0], DH_D[3], DH_D[4], DH_D[5]
    a2, a3 = DH_A[1], DH_A[2]
    T = base_T_tool0.matrix()
    R, p = T[:3, :3], T[:3, 3]
    p05 = p - d6 * R[:, 2]
    r = float(np.hypot(p05[0], p05[1]))
    if r < abs(d4) - 1e-12:
        return []
    psi = np.arctan2(p05[1], p05[0])
    phi = np.arccos(np.clip(d4 / r, -1.0, 1.0))
    out: list[Array] = []
    for q1 in (psi + phi + np.pi / 2, psi - phi + np.pi / 2):
        s1, c1 = np.sin(q1), np.cos(q1)
        c5 = (p[0] * s1 - p[1] * c1 - d4) / d6
        if abs(c5) > 1 + 1e-9:
            continue
        a5 = float(np.arccos(np.clip(c5, -1.0, 1.0)))
        for q5 in ((a5, -a5) if a5 > 1e-6 else (0.0,)):
            s5 = np.sin(q5)
            if abs(s5) < 1e-6:
                q6 = q6_default
            else:
                q6 = np.arctan2((-R[0, 1] * s1 + R[1, 1] * c1) / s5, (R[0, 0] * s1 - R[1, 0] * c1) / s5)
            T01 = dh_transform(q1, d1, DH_A[0], DH_ALPHA[0])
            T45 = dh_transform(q5, d5, DH_A[4], DH_ALPHA[4])
            T56 = dh_transform(q6, d6, DH_A[5], DH_ALPHA[5])
            T14 = np.linalg.inv(T01) @ T @ np.linalg.inv(T45 @ T56)
            x, y = T14[0, 3], T14[1, 3]
            c3 = (x * x + y * y - a2 * a2 - a3 * a3) / (2 * a2 * a3)
            if abs(c3) > 1 + 1e-9:
                continue
            a3c = float(np.arccos(np.clip(c3, -1.0, 1.0)))
            for q3 in ((a3c, -a3c) if a3c > 1e-12 else (0.0,)):
                q2 = np.arctan2(y, x) - np.arctan2(a3 * np.sin(q3), a2 + a3 * np.cos(q3))
                T12 = dh_transform(q2, DH_D[1], a2, DH_ALPHA[1])
                T23 = dh_transform(q3, DH_D[2], a3, DH_ALPHA[2])
                T34 = np.linalg.inv(T12 @ T23) @ T14
                q4 = np.arctan2(T34[1, 0], T34[0, 0])
                out.append(_wrap(np.array([q1, q2, q3, q4, q5, q6])))
    return out


def nearest_equivalent(q: Array, seed: Array, lower: Array, upper: Array) -> Array | None:
    """The 2π-equivalent of ``q`` within limits nearest to ``seed`` (per joint), or None if none fits."""
    k = np.round((seed - q) / _TWO_PI)
    cand = q + k * _TWO_PI
    for j in range(len(q)):
        if cand[j] < lower[j] - 1e-9 or cand[j] > upper[j] + 1e-9:
            options = [q[j] + m * _TWO_PI for m in range(-2, 3)]
            ok = [v for v in options if lower[j] - 1e-9 <= v <= upper[j] + 1e-9]
            if not ok:
                return None
            cand[j] = min(ok, key=lambda v: abs(v - seed[j]))
    return np.clip(cand, lower, upper)


def numeric_ik(base_T_tool0: SE3, seed: Array, lower: Array, upper: Array, tol: float = 1e-6) -> Array | None:
    """Damped least squares on the DH model from ``seed`` (fallback when the closed form fails)."""

    def res(q: Array) -> Array:
        T = fk(q)
        return np.concatenate([T.t - base_T_tool0.t, 0.3 * (T.R - base_T_tool0.R).ravel()])

    sol = least_squares(res, np.clip(seed, lower, upper), bounds=(lower, upper), xtol=1e-10, ftol=1e-12)
    if np.abs(res(sol.x)).max() > tol:
        return None
    return np.asarray(sol.x)


@dataclass(frozen=True)
class IKResult:
    """Solutions (nearest to the seed first) and how many candidates each filter removed."""

    solutions: list[Array]
    candidates: int
    out_of_limits: int
    in_collision: int
    collisions: tuple[str, ...] = ()

    @property
    def reason(self) -> str:
        if self.candidates == 0:
            return "out of reach"
        parts = []
        if self.out_of_limits:
            parts.append(f"{self.out_of_limits} outside joint limits")
        if self.in_collision:
            parts.append(f"{self.in_collision} in collision ({', '.join(self.collisions[:3])})")
        return "; ".join(parts) or "ok"


class IKSolver:
    """tcp (or tool0) pose -> joint solutions for one robot; analytic first, numeric fallback."""

    def __init__(self, robot: RobotDescription = DEFAULT_ROBOT, ik_frame: str = "tcp") -> None:
        self.robot = robot
        self.lower, self.upper = robot.lower, robot.upper
        if ik_frame == "tcp":
            self.frame_T_tool0 = robot.tool0_T_tcp.inverse()
        elif ik_frame == "tool0":
            self.frame_T_tool0 = SE3.identity()
        else:
            raise ValueError(f"unknown ik frame {ik_frame!r}; frames: 'tcp', 'tool0'")
        self.ik_frame = ik_frame

    def tool0(self, world_T_frame: SE3) -> SE3:
        return world_T_frame @ self.frame_T_tool0

    def solve(self, world_T_frame: SE3, seed: Array, is_free: Callable[[Array], bool] | None = None,
              numeric_fallback: bool = True, contacts: Callable[[Array], Sequence[object]] | None = None) -> IKResult:
        """All solutions within limits (and collision free, if ``is_free`` is given), nearest to ``seed`` first.

        ``is_free(q) -> bool``; ``contacts(q) -> list`` names the collisions for the report.
        """
        target = self.tool0(world_T_frame)
        seed = np.asarray(seed, dtype=float)
        raw = ur_ik(target, q6_default=float(_wrap(seed[5])))
        if not raw and numeric_fallback:
            q = numeric_ik(target, seed, self.lower, self.upper)
            if q is not None:
                raw = [q]
                log.debug("numeric IK fallback succeeded at %s", target)
        in_lim: list[Array] = []
        n_lim = 0
        for q in raw:
            qq = nearest_equivalent(q, seed, self.lower, self.upper)
            if qq is None:
                n_lim += 1
            else:
                in_lim.append(qq)
        in_lim.sort(key=lambda q: float(np.abs(q - seed).sum()))
        free: list[Array] = []
        n_col = 0
        names: list[str] = []
        for q in in_lim:
            if is_free is None or is_free(q):
                free.append(q)
            else:
                n_col += 1
                if contacts is not None and len(names) < 3:
                    names.extend(str(c) for c in contacts(q)[:1])
        return IKResult(free, len(raw), n_lim, n_col, tuple(dict.fromkeys(names)))

    def nearest(self, world_T_frame: SE3, seed: Array, is_free: Callable[[Array], bool] | None = None) -> Array | None:
        res = self.solve(world_T_frame, seed, is_free)
        return res.solutions[0] if res.solutions else None


def distinct(solutions: Iterable[Array], tol: float = 1e-4) -> list[Array]:
    out: list[Array] = []
    for q in solutions:
        if all(np.abs(q - o).max() > tol for o in out):
            out.append(q)
    return out
