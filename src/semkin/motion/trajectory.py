"""Timed joint trajectories and their time parameterization: ruckig (rest to rest) and TOPP-RA.

Every path is timed along its own geometry: a one-dimensional rest-to-rest ruckig profile for
the path parameter ``s`` (ruckig's waypoint mode needs a cloud service, so it is never used),
with limits on ``s`` derived from the joint limits so that every joint respects its velocity
and acceleration limit exactly:

* ``linear``: a polyline in joint space (joint interpolation, sampling-based plans) stops at each
  waypoint; ``q(t) = q_k + s(t) (q_{k+1} - q_k)``, so ``|q'| = |dq| s'`` and ``|q''| = |dq| s''``.
* ``smooth``: a dense path (a Cartesian line solved by IK) is a cubic spline ``q(s)``; with
  ``|q'(s)| <= D1`` and ``|q''(s)| <= D2`` per joint, ``s' <= v/D1`` and ``D2 s'^2 + D1 s'' <= a``.
* ``optimal`` (multi-waypoint paths, e.g. OMPL's): a cubic spline through the waypoints
  (``smooth_path``), timed by TOPP-RA (``toppra``) without stopping at the waypoints. TOPP-RA
  enforces the limits at its grid points only, so it runs with a small margin and the sampled
  trajectory is then slowed uniformly (``t -> k t``) until every sample is within the limits.
  The caller checks the spline for collisions (it leaves the checked polyline) and falls back to
  ``linear`` when it collides. No jerk limit: the acceleration is piecewise constant in ``s''``.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ruckig import InputParameter, Result, Ruckig, Trajectory
from scipy.interpolate import CubicSpline

from semkin.motion.errors import PlanningError

Array = NDArray[np.float64]
SAMPLE_DT_S = 0.005
#: Jerk limit of the path parameter relative to its acceleration limit (1/s): a short S-curve.
JERK_RATIO = 40.0
#: TOPP-RA runs on limits scaled by this; the sampled result is then slowed until exactly within.
TOPPRA_MARGIN = 0.995


@dataclass(frozen=True, eq=False)
class JointTrajectory:
    """Samples of a timed joint trajectory: ``times`` (N,) from 0 in s, ``q``/``qd``/``qdd`` (N, dof)."""

    times: Array
    q: Array
    qd: Array
    qdd: Array

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    @property
    def start(self) -> Array:
        return self.q[0].copy()

    @property
    def end(self) -> Array:
        return self.q[-1].copy()

    def path_length(self) -> float:
        """Joint-space length (sum of per-sample Euclidean steps), rad."""
        return float(np.linalg.norm(np.diff(self.q, axis=0), axis=1).sum())

    def at(self, t: float) -> Array:
        return np.array([np.interp(t, self.times, self.q[:, j]) for j in range(self.q.shape[1])])

    def reversed(self) -> JointTrajectory:
        T = self.duration
        return JointTrajectory(T - self.times[::-1], self.q[::-1].copy(), -self.qd[::-1].copy(), self.qdd[::-1].copy())

    @staticmethod
    def hold(q: ArrayLike, duration_s: float) -> JointTrajectory:
        qa = np.asarray(q, dtype=float)
        if duration_s <= 0:
            z1 = np.zeros((1, qa.size))
            return JointTrajectory(np.zeros(1), qa[None].copy(), z1, z1.copy())
        z = np.zeros((2, qa.size))
        return JointTrajectory(np.array([0.0, duration_s]), np.stack([qa, qa]), z, z.copy())

    @staticmethod
    def concatenate(parts: Sequence[JointTrajectory]) -> JointTrajectory:
        if not parts:
            raise PlanningError("cannot concatenate an empty list of trajectories")
        ts, qs, qds, qdds = [], [], [], []
        t0 = 0.0
        for k, p in enumerate(parts):
            sl = slice(0 if k == 0 else 1, None)
            ts.append(p.times[sl] + t0)
            qs.append(p.q[sl])
            qds.append(p.qd[sl])
            qdds.append(p.qdd[sl])
            t0 += p.duration
        return JointTrajectory(np.concatenate(ts), np.concatenate(qs), np.concatenate(qds), np.concatenate(qdds))

    def as_dict(self, max_samples: int = 200) -> dict[str, Any]:
        idx = np.unique(np.linspace(0, len(self.times) - 1, min(max_samples, len(self.times))).round().astype(int))
        return {"duration_s": round(self.duration, 4), "samples": len(self.times),
                "times": [round(float(t), 4) for t in self.times[idx]],
                "q": [[round(float(v), 5) for v in row] for row in self.q[idx]]}


@dataclass(frozen=True)
class Limits:
    """Per-joint limits: ``velocity`` rad/s, ``acceleration`` rad/s^2 (already scaled)."""

    velocity: Array
    acceleration: Array

    @staticmethod
    def of(max_velocity: ArrayLike, max_acceleration: ArrayLike, speed_scaling: float = 1.0,
           acceleration_scaling: float | None = None) -> Limits:
        if not 0 < speed_scaling <= 1:
            raise PlanningError(f"speed scaling {speed_scaling} must be in (0, 1]")
        acc = speed_scaling if acceleration_scaling is None else acceleration_scaling
        if not 0 < acc <= 1:
            raise PlanningError(f"acceleration scaling {acc} must be in (0, 1]")
        return Limits(np.asarray(max_velocity, float) * speed_scaling, np.asarray(max_acceleration, float) * acc)


def _profile_1d(length: float, v: float, a: float) -> Trajectory:
    otg = Ruckig(1)
    inp = InputParameter(1)
    inp.current_position = [0.0]
    inp.current_velocity = [0.0]
    inp.current_acceleration = [0.0]
    inp.target_position = [length]
    inp.target_velocity = [0.0]
    inp.target_acceleration = [0.0]
    inp.max_velocity = [v]
    inp.max_acceleration = [a]
    inp.max_jerk = [a * JERK_RATIO]
    traj = Trajectory(1)
    res = otg.calculate(inp, traj)
    if res not in (Result.Working, Result.Finished):
        raise PlanningError(f"time parameterization: ruckig failed ({res}) for a path of length {length:.4g}")
    return traj


def _sample_profile(traj: Trajectory, dt: float) -> tuple[Array, Array, Array, Array]:
    T = float(traj.duration)
    n = max(2, int(np.ceil(T / dt)) + 1)
    ts = np.linspace(0.0, T, n)
    s = np.empty(n)
    sd = np.empty(n)
    sdd = np.empty(n)
    for k, t in enumerate(ts):
        p, v, a = traj.at_time(float(t))
        s[k], sd[k], sdd[k] = p[0], v[0], a[0]
    return ts, s, sd, sdd


def time_linear(waypoints: ArrayLike, limits: Limits, dt: float = SAMPLE_DT_S) -> JointTrajectory:
    """Rest-to-rest straight segments through ``waypoints`` (M, dof), stopping at each waypoint."""
    W = np.asarray(waypoints, dtype=float)
    if W.ndim != 2 or len(W) < 1:
        raise PlanningError(f"time parameterization: waypoints must be (M, dof), got shape {W.shape}")
    parts = []
    for k in range(len(W) - 1):
        dq = W[k + 1] - W[k]
        adq = np.abs(dq)
        nz = adq > 1e-12
        if not nz.any():  # the same waypoint twice (to rounding): nothing to time
            continue
        v = float(np.min(limits.velocity[nz] / adq[nz]))
        a = float(np.min(limits.acceleration[nz] / adq[nz]))
        ts, s, sd, sdd = _sample_profile(_profile_1d(1.0, v, a), dt)
        s = np.clip(s, 0.0, 1.0)
        s[-1] = 1.0
        parts.append(JointTrajectory(ts, W[k] + s[:, None] * dq, sd[:, None] * dq, sdd[:, None] * dq))
    if not parts:
        return JointTrajectory.hold(W[0], 0.0)
    return JointTrajectory.concatenate(parts)


def time_smooth(path: ArrayLike, limits: Limits, dt: float = SAMPLE_DT_S,
                tcp_positions: ArrayLike | None = None, tcp_speed_mps: float | None = None) -> JointTrajectory:
    """A dense joint path (M, dof) through a cubic spline, timed so no joint exceeds its limits.

    With ``tcp_positions`` (M, 3) and ``tcp_speed_mps``, the tcp's speed is limited too.
    """
    P = np.asarray(path, dtype=float)
    if len(P) < 2:
        return JointTrajectory.hold(P[0], 0.0)
    steps = np.linalg.norm(np.diff(P, axis=0), axis=1)
    keep = np.concatenate([[True], steps > 1e-9])
    P = P[keep]
    if len(P) < 2:
        return JointTrajectory.hold(P[0], 0.0)
    if len(P) == 2:
        return time_linear(P, limits, dt)
    s_knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    L = float(s_knots[-1])
    spline = CubicSpline(s_knots, P, axis=0)
    grid = np.linspace(0.0, L, max(50, 10 * len(P)))
    d1 = np.abs(spline(grid, 1)).max(axis=0) + 1e-9
    d2 = np.abs(spline(grid, 2)).max(axis=0) + 1e-9
    vel, acc = limits.velocity, limits.acceleration
    v = float(np.min(vel / d1))
    v = min(v, float(np.min(np.sqrt(0.5 * acc / d2))))
    if tcp_positions is not None and tcp_speed_mps is not None:
        X = np.asarray(tcp_positions, dtype=float)[keep]
        dx = np.linalg.norm(np.diff(X, axis=0), axis=1) / np.maximum(np.diff(s_knots), 1e-12)
        v = min(v, tcp_speed_mps / max(float(dx.max()), 1e-9))
    a = float(np.min((acc - d2 * v * v) / d1))
    ts, s, sd, sdd = _sample_profile(_profile_1d(L, v, a), dt)
    s = np.clip(s, 0.0, L)
    s[-1] = L
    q = spline(s)
    q[0], q[-1] = P[0], P[-1]
    qd = spline(s, 1) * sd[:, None]
    qdd = spline(s, 2) * (sd * sd)[:, None] + spline(s, 1) * sdd[:, None]
    return JointTrajectory(ts, q, qd, qdd)


def smooth_path(waypoints: ArrayLike) -> CubicSpline:
    """A cubic spline ``q(s)`` through ``waypoints`` (M, dof), ``s`` the cumulative chord length (rad).

    Repeated waypoints are dropped; ``not-a-knot`` ends (two waypoints give the straight line,
    three one parabola).
    """
    W = np.asarray(waypoints, dtype=float)
    if W.ndim != 2 or len(W) < 2:
        raise PlanningError(f"smooth path: waypoints must be (M >= 2, dof), got shape {W.shape}")
    keep = np.concatenate([[True], np.linalg.norm(np.diff(W, axis=0), axis=1) > 1e-9])
    W = W[keep]
    if len(W) < 2:
        raise PlanningError("smooth path: all waypoints coincide")
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(W, axis=0), axis=1))])
    return CubicSpline(s, W, axis=0, bc_type="not-a-knot")


def blended_waypoints(waypoints: ArrayLike, blend: float, step_rad: float = 0.25, blend_points: int = 6) -> Array:
    """The polyline ``waypoints`` (M, dof) with each corner cut by a quadratic blend, densely sampled.

    The blend at waypoint k starts and ends ``blend`` (in (0, 0.5]) of the shorter adjacent segment
    away from it, tangent to both segments; straight parts are sampled every ``step_rad`` so a
    spline through the result hugs the lines (shortcut + blend).
    """
    W = np.asarray(waypoints, dtype=float)
    if not 0 < blend <= 0.5:
        raise PlanningError(f"blended waypoints: blend {blend} must be in (0, 0.5]")
    keep = np.concatenate([[True], np.linalg.norm(np.diff(W, axis=0), axis=1) > 1e-9])
    W = W[keep]
    if len(W) < 3:
        return W
    seg = np.diff(W, axis=0)
    lens = np.linalg.norm(seg, axis=1)
    u = seg / lens[:, None]
    pts = [W[0]]

    def line_to(p: Array) -> None:
        d = float(np.linalg.norm(p - pts[-1]))
        if d <= 1e-9:
            return
        n = int(np.ceil(d / step_rad))
        start = pts[-1]
        pts.extend(start + (p - start) * (i / n) for i in range(1, n + 1))

    for k in range(1, len(W) - 1):
        r = blend * min(lens[k - 1], lens[k])
        a, b = W[k] - r * u[k - 1], W[k] + r * u[k]
        line_to(a)
        for i in range(1, blend_points + 1):
            v = i / blend_points
            pts.append((1 - v) ** 2 * a + 2 * v * (1 - v) * W[k] + v * v * b)
    line_to(W[-1])
    return np.asarray(pts)


def spline_samples(spline: CubicSpline, step_rad: float) -> Array:
    """Points of ``spline`` with at most ``step_rad`` per joint between neighbours (for a dense check)."""
    L = float(spline.x[-1])
    grid = np.linspace(0.0, L, max(2, int(np.ceil(L / step_rad)) * 2 + 1))
    q = spline(grid)
    dmax = float(np.abs(np.diff(q, axis=0)).max()) if len(q) > 1 else 0.0
    if dmax > step_rad:
        grid = np.linspace(0.0, L, int(np.ceil((len(grid) - 1) * dmax / step_rad)) + 1)
        q = spline(grid)
    return np.asarray(q, dtype=float)


def _toppra(spline: CubicSpline, velocity: Array, acceleration: Array, gridpoints: int, knots_per_span: int = 1
            ) -> Any:
    import toppra
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    # Its failures are ours to report (as PlanningError), not warnings on the terminal.
    logging.getLogger("toppra").setLevel(logging.ERROR)
    path = toppra.SplineInterpolator(spline.x, spline(spline.x), bc_type="not-a-knot")
    pc_v = constraint.JointVelocityConstraint(np.stack([-velocity, velocity], axis=1))
    pc_a = constraint.JointAccelerationConstraint(np.stack([-acceleration, acceleration], axis=1),
                                                  discretization_scheme=constraint.DiscretizationType.Interpolation)
    # An even grid plus every knot and (``knots_per_span`` > 1) points between: the limits hold at
    # grid points only, and a blend between close knots is where they bind.
    x = np.asarray(spline.x, dtype=float)
    inner = [x[:-1] + (x[1:] - x[:-1]) * (i / knots_per_span) for i in range(1, knots_per_span)]
    grid = np.unique(np.concatenate([np.linspace(0.0, float(x[-1]), max(gridpoints, 2)), x, *inner]))
    grid = grid[np.concatenate([[True], np.diff(grid) > 1e-9 * max(1.0, float(x[-1]))])]
    grid[-1] = x[-1]
    inst = algo.TOPPRA([pc_v, pc_a], path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    traj = inst.compute_trajectory(0.0, 0.0)
    if traj is None:
        raise PlanningError(f"time parameterization: TOPP-RA found no parameterization of a path through "
                            f"{len(spline.x)} waypoints")
    return traj


def toppra_duration(spline: CubicSpline, limits: Limits, gridpoints: int = 1000, knots_per_span: int = 4) -> float:
    """TOPP-RA's time-optimal duration (s) of ``spline`` under the exact limits (the reference optimum)."""
    return float(_toppra(spline, limits.velocity, limits.acceleration, gridpoints, knots_per_span).duration)


def time_optimal(spline: CubicSpline, limits: Limits, dt: float = SAMPLE_DT_S, gridpoints: int = 200
                 ) -> JointTrajectory:
    """``spline`` (from ``smooth_path``) timed by TOPP-RA, rest to rest, never exceeding ``limits``.

    Samples every ``dt`` s; every sample's velocity and acceleration are within the limits exactly
    (after a uniform slow-down of the few percent TOPP-RA's grid leaves between its points).
    """
    vel, acc = limits.velocity, limits.acceleration
    traj = _toppra(spline, vel * TOPPRA_MARGIN, acc * TOPPRA_MARGIN, gridpoints, knots_per_span=3)
    T0 = float(traj.duration)
    k = 1.0
    for _ in range(6):
        n = max(2, int(np.ceil(k * T0 / dt)) + 1)
        ts = np.linspace(0.0, k * T0, n)
        tau = np.clip(ts / k, 0.0, T0)
        q = np.asarray(traj(tau), dtype=float)
        qd = np.asarray(traj(tau, 1), dtype=float) / k
        qdd = np.asarray(traj(tau, 2), dtype=float) / (k * k)
        qd[0] = qd[-1] = 0.0
        fd = np.abs(np.diff(q, axis=0)) / np.diff(ts)[:, None]
        ratio = max(float((np.abs(qd) / vel).max()), float((fd / vel).max()),
                    float(np.sqrt((np.abs(qdd) / acc).max())))
        if ratio <= 1.0:
            q[0], q[-1] = spline(spline.x[0]), spline(spline.x[-1])
            return JointTrajectory(ts, q, qd, qdd)
        k *= ratio * (1 + 1e-9)
    raise PlanningError(f"time parameterization: TOPP-RA's samples stay above the limits (ratio {ratio:.4f})")
