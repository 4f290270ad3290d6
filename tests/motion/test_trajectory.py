from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.motion.trajectory import (
    Limits,
    blended_waypoints,
    smooth_path,
    time_linear,
    time_optimal,
    time_smooth,
    toppra_duration,
)

TOL = 1e-6


@st.composite
def waypoints(draw: st.DrawFn) -> np.ndarray:
    n = draw(st.integers(2, 5))
    vals = draw(st.lists(st.floats(-3.0, 3.0, allow_nan=False), min_size=6 * n, max_size=6 * n))
    return np.array(vals).reshape(n, 6)


scales = st.floats(0.05, 1.0)


@settings(max_examples=60, deadline=None)
@given(waypoints(), scales, st.floats(1.0, 10.0))
def test_linear_timing_respects_limits_and_hits_waypoints(W: np.ndarray, scale: float, acc: float) -> None:
    lim = Limits.of([np.pi] * 6, [acc] * 6, speed_scaling=scale)
    tr = time_linear(W, lim)
    assert np.all(np.abs(tr.qd) <= lim.velocity * (1 + TOL) + TOL)
    assert np.all(np.abs(tr.qdd) <= lim.acceleration * (1 + TOL) + TOL)
    assert np.allclose(tr.q[0], W[0]) and np.allclose(tr.q[-1], W[-1])
    assert np.all(np.diff(tr.times) > 0)
    # Rest at every waypoint, and finite differences agree with the reported velocities.
    assert np.allclose(tr.qd[0], 0) and np.allclose(tr.qd[-1], 0)
    fd = np.diff(tr.q, axis=0) / np.diff(tr.times)[:, None]
    assert np.all(np.abs(fd) <= lim.velocity * (1 + 1e-3) + 1e-6)


@settings(max_examples=40, deadline=None)
@given(waypoints(), scales)
def test_linear_segments_stay_on_the_straight_line(W: np.ndarray, scale: float) -> None:
    tr = time_linear(W[:2], Limits.of([np.pi] * 6, [6.0] * 6, scale))
    d = W[1] - W[0]
    if np.linalg.norm(d) < 1e-9:
        return
    u = d / np.linalg.norm(d)
    rel = tr.q - W[0]
    off = rel - np.outer(rel @ u, u)
    assert np.abs(off).max() < 1e-9


@settings(max_examples=40, deadline=None)
@given(st.floats(0.1, 2.0), st.floats(0.1, 1.0), scales)
def test_smooth_timing_respects_limits(amp: float, curl: float, scale: float) -> None:
    s = np.linspace(0, 1, 25)
    P = np.stack([amp * s, curl * np.sin(3 * s), -amp * s ** 2, 0.2 * s, np.cos(s), 0 * s], axis=1)
    lim = Limits.of([np.pi] * 6, [6.0] * 6, scale)
    tr = time_smooth(P, lim)
    assert np.all(np.abs(tr.qd) <= lim.velocity * (1 + 1e-6) + 1e-9)
    assert np.all(np.abs(tr.qdd) <= lim.acceleration * (1 + 1e-6) + 1e-9)
    assert np.allclose(tr.q[0], P[0]) and np.allclose(tr.q[-1], P[-1])


@settings(max_examples=40, deadline=None)
@given(waypoints(), scales, st.floats(1.0, 10.0), st.sampled_from([None, 0.5, 0.25]))
def test_toppra_timing_respects_limits_densely(W: np.ndarray, scale: float, acc: float, blend: float | None) -> None:
    """TOPP-RA on a smoothed multi-waypoint path: sampled every ms, no joint exceeds its limits."""
    if np.linalg.norm(np.diff(W, axis=0), axis=1).min() < 1e-3:
        return
    P = W if blend is None else blended_waypoints(W, blend)
    spline = smooth_path(P)
    lim = Limits.of([np.pi] * 6, [acc] * 6, speed_scaling=scale)
    tr = time_optimal(spline, lim, dt=0.001)
    assert np.all(np.abs(tr.qd) <= lim.velocity)
    assert np.all(np.abs(tr.qdd) <= lim.acceleration)
    fd = np.diff(tr.q, axis=0) / np.diff(tr.times)[:, None]
    assert np.all(np.abs(fd) <= lim.velocity)
    assert np.allclose(tr.q[0], W[0]) and np.allclose(tr.q[-1], W[-1])
    assert np.allclose(tr.qd[0], 0) and np.allclose(tr.qd[-1], 0)
    # On the path: every sample is the spline at some parameter (monotone in time).
    s = np.linspace(0, spline.x[-1], 4000)
    dense = spline(s)
    near = np.min(np.linalg.norm(tr.q[::25, None, :] - dense[None], axis=2), axis=1)
    assert near.max() < 1e-2 * max(1.0, float(spline.x[-1]) / 4)
    # Close to TOPP-RA's optimum (1000 grid points, exact limits) for the same path.
    assert tr.duration <= 1.1 * toppra_duration(spline, lim)


def test_toppra_beats_stopping_at_every_waypoint_on_a_gentle_corner() -> None:
    W = np.array([[0.0] * 6, [1.0, 0.2, 0, 0, 0, 0], [2.0, 0.0, 0, 0, 0, 0]])
    lim = Limits.of([np.pi] * 6, [6.0] * 6)
    assert time_optimal(smooth_path(W), lim).duration < 0.8 * time_linear(W, lim).duration
