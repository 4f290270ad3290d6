"""Timed joint trajectories and their time parameterization with ruckig.

Every path is timed along its own geometry: a one-dimensional rest-to-rest ruckig profile for
the path parameter ``s`` (ruckig's waypoint mode needs a cloud service, so it is never used),
with limits on ``s`` derived from the joint limits so that every joint respects its velocity
and acceleration limit exactly:

* ``linear``: a polyline in joint space (joint interpolation, sampling-based plans) stops at each
  waypoint; ``q(t) = q_k + s(t) (q_{k+1} - q_k)``, so ``|q'| = |dq| s'`` and ``|q''| = |dq| s''``.
* ``smooth``: a dense path (a Cartesian line solved by IK) is a cubic spline ``q(s)``; with
  ``|q'(s)| <= D1`` and ``|q''(s)| <= D2`` per joint, ``s' <= v/D1`` and ``D2 s'^2 + D1 s'' <= a``.
"""

from __future__ import annotations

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
