"""Planners (MTC's "solvers"): joint interpolation, a Cartesian straight line solved by IK at each
step, and sampling-based planning through OMPL. Each returns a timed trajectory or a reason.

All three check collisions densely: every joint-space step of at most ``check_step_rad`` between
consecutive waypoints is checked, so a returned trajectory never skips through an obstacle
thinner than that step at the arm's reach.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.interpolate import CubicSpline

from semkin.core.errors import choices
from semkin.core.se3 import SE3, exp_so3, log_so3
from semkin.motion.collision import CollisionChecker, checker_for
from semkin.motion.errors import PlanningError
from semkin.motion.ik import IKSolver, nearest_equivalent, ur_ik
from semkin.motion.solution import State
from semkin.motion.trajectory import (
    JointTrajectory,
    Limits,
    blended_waypoints,
    smooth_path,
    spline_samples,
    time_linear,
    time_optimal,
    time_smooth,
    toppra_duration,
)

log = logging.getLogger(__name__)
Array = NDArray[np.float64]

#: Default dense-check step in joint space (rad): about 1 cm at the arm's full reach.
CHECK_STEP_RAD = 0.01

PLANNERS = ("RRTConnect", "RRT", "RRTstar", "PRM", "PRMstar", "KPIECE1", "BKPIECE1", "LBKPIECE1", "BITstar",
            "FMT", "BFMT", "AORRTC", "InformedRRTstar", "SORRTstar")


@dataclass(frozen=True)
class SolverResult:
    """A trajectory (None on failure), why it failed or what it did, and the fraction achieved."""

    trajectory: JointTrajectory | None
    comment: str
    fraction: float = 1.0
    end_q: Array | None = None

    @property
    def ok(self) -> bool:
        return self.trajectory is not None


def limits_for(state: State, speed_scaling: float, acceleration_scaling: float | None = None) -> Limits:
    r = state.scene.robot
    return Limits.of(r.max_velocity_rps, r.max_acceleration_rps2, speed_scaling, acceleration_scaling)


def first_collision(chk: CollisionChecker, path: Array, gripper_m: float, step_rad: float = CHECK_STEP_RAD
                    ) -> tuple[int, Array] | None:
    """Index of the first segment of ``path`` (M, dof) whose dense samples collide, and the sample."""
    P = np.asarray(path, dtype=float)
    if not chk.is_free(P[0], gripper_m):
        return 0, P[0]
    for k in range(len(P) - 1):
        dq = P[k + 1] - P[k]
        n = max(1, math.ceil(float(np.abs(dq).max()) / step_rad))
        for i in range(1, n + 1):
            q = P[k] + dq * (i / n)
            if not chk.is_free(q, gripper_m):
                return k, q
    return None


def collision_text(chk: CollisionChecker, q: Array, gripper_m: float) -> str:
    cs = chk.contacts(q, gripper_m)
    if not cs:
        return "in collision"
    names = list(dict.fromkeys(str(c) for c in cs))
    return "collision " + ", ".join(names[:3])


#: Corner blends tried besides the plain spline (fraction of the shorter adjacent segment).
BLENDS = (0.5, 0.25)


def smoothed_timing(start: State, path: Array, limits: Limits, check_step_rad: float = CHECK_STEP_RAD
                    ) -> tuple[JointTrajectory | None, CubicSpline | None, str]:
    """The fastest collision-free time-optimal timing of a smoothed joint path (M >= 3, dof).

    Candidates: a cubic spline through the waypoints and the polyline with its corners blended
    (``BLENDS``), ranked by their TOPP-RA duration. The first whose spline stays within the joint
    limits and whose timed samples are densely collision free (the samples as executed, with
    ``check_step_rad / 2`` between checks) wins: (trajectory, spline, its name), or (None, None, why not).
    """
    P = np.asarray(path, dtype=float)
    g = start.gripper_m
    robot = start.scene.robot
    candidates = [("a cubic spline", smooth_path(P))]
    candidates += [(f"blended corners ({b:.0%})", smooth_path(blended_waypoints(P, b))) for b in BLENDS]
    ranked = []
    for name, spline in candidates:
        try:
            ranked.append((toppra_duration(spline, limits, gridpoints=40, knots_per_span=1), name, spline))
        except PlanningError as e:
            log.debug("%s: %s", name, e)
    ranked.sort(key=lambda c: c[0])
    why = "has no TOPP-RA parameterization"
    chk = checker_for(start.scene)
    for _, name, spline in ranked:
        dense = spline_samples(spline, check_step_rad)
        if np.any(dense < robot.lower - 1e-9) or np.any(dense > robot.upper + 1e-9):
            why = "leaves the joint limits"
            continue
        try:
            traj = time_optimal(spline, limits)
        except PlanningError as e:
            why = str(e)
            continue
        # Twice as dense as the polyline was checked: the smoothed path is new geometry.
        hit = first_collision(chk, traj.q, g, check_step_rad / 2)
        if hit is not None:
            why = f"is in {collision_text(chk, hit[1], g)}"
            continue
        return traj, spline, name
    return None, None, why


def time_waypoints(start: State, path: Array, limits: Limits, check_step_rad: float = CHECK_STEP_RAD
                   ) -> tuple[JointTrajectory, str]:
    """Time a collision-free joint path (M, dof) and say how (a comment to append).

    Two waypoints: a rest-to-rest ruckig profile. More: TOPP-RA on a smoothed path
    (``smoothed_timing``), without stopping at the waypoints; when no smoothing is collision free,
    rest-to-rest ruckig segments that stop at every waypoint (and the comment says why).
    """
    P = np.asarray(path, dtype=float)
    if len(P) <= 2:
        return time_linear(P, limits), ""
    traj, _, how = smoothed_timing(start, P, limits, check_step_rad)
    if traj is not None:
        return traj, f"; TOPP-RA on {how} through {len(P)} waypoints"
    log.debug("smoothed paths through %d waypoints: %s; stopping at every waypoint", len(P), how)
    return time_linear(P, limits), f"; rest-to-rest at {len(P)} waypoints (the smoothed path {how})"


# --- joint interpolation ----------------------------------------------------------------------
@dataclass(frozen=True)
class JointInterpolation:
    """A straight line in joint space, checked densely."""

    check_step_rad: float = CHECK_STEP_RAD

    def plan(self, start: State, goal_q: Array, limits: Limits, timeout_s: float = 1.0) -> SolverResult:
        chk = checker_for(start.scene)
        path = np.stack([start.q, np.asarray(goal_q, float)])
        hit = first_collision(chk, path, start.gripper_m, self.check_step_rad)
        if hit is not None:
            return SolverResult(None, f"joint interpolation: {collision_text(chk, hit[1], start.gripper_m)}")
        return SolverResult(time_linear(path, limits), "joint interpolation", end_q=path[-1])


# --- Cartesian path -----------------------------------------------------------------------------
@dataclass(frozen=True)
class CartesianPath:
    """The ik frame moves on a straight line (orientation slerped), IK solved at each step.

    ``step_m``/``step_rad``: Cartesian step; ``max_joint_jump_rad``: largest allowed joint change
    between steps (more means a branch switch or singularity); ``min_fraction``: the part of the
    line that must be achieved for success; ``tcp_speed_mps``: optional speed limit of the frame.
    """

    step_m: float = 0.005
    step_rad: float = 0.05
    max_joint_jump_rad: float = 0.25
    min_fraction: float = 1.0
    tcp_speed_mps: float | None = None
    check_step_rad: float = CHECK_STEP_RAD

    def waypoints(self, start: State, world_T_goal: SE3, ik: IKSolver
                  ) -> tuple[Array, Array, float, str]:
        """Joint waypoints, tcp positions, fraction achieved and the reason it stopped (or 'ok')."""
        chk = checker_for(start.scene)
        frame_T_tool0 = ik.frame_T_tool0
        world_T_start = SE3(start.world_T_tcp.R, start.world_T_tcp.t) if ik.ik_frame == "tcp" else \
            start.world_T_tcp @ start.scene.robot.tool0_T_tcp.inverse()
        dist, ang = world_T_start.distance(world_T_goal)
        n = max(1, math.ceil(max(dist / self.step_m, ang / self.step_rad)))
        dR = log_so3(world_T_start.R.T @ world_T_goal.R)
        qs = [np.asarray(start.q, float)]
        xs = [world_T_start.t.copy()]
        lower, upper = ik.lower, ik.upper
        reason = "ok"
        for i in range(1, n + 1):
            f = i / n
            T = SE3(world_T_start.R @ exp_so3(dR * f), world_T_start.t + (world_T_goal.t - world_T_start.t) * f)
            prev = qs[-1]
            best: Array | None = None
            for q in ur_ik(T @ frame_T_tool0, q6_default=float(prev[5])):
                qq = nearest_equivalent(q, prev, lower, upper)
                if qq is not None and (best is None or np.abs(qq - prev).max() < np.abs(best - prev).max()):
                    best = qq
            if best is None:
                reason = f"no IK at {f:.0%} of the line (tcp {np.round(T.t, 3).tolist()})"
                break
            jump = float(np.abs(best - prev).max())
            if jump > self.max_joint_jump_rad:
                reason = f"joint jump {jump:.2f} rad > {self.max_joint_jump_rad} rad at {f:.0%} of the line"
                break
            hit = first_collision(chk, np.stack([prev, best]), start.gripper_m, self.check_step_rad)
            if hit is not None:
                reason = f"{collision_text(chk, hit[1], start.gripper_m)} at {f:.0%} of the line"
                break
            qs.append(best)
            xs.append(T.t.copy())
        fraction = (len(qs) - 1) / n
        return np.array(qs), np.array(xs), fraction, reason

    def plan(self, start: State, world_T_goal: SE3, limits: Limits, ik: IKSolver) -> SolverResult:
        chk = checker_for(start.scene)
        if not chk.is_free(start.q, start.gripper_m):
            return SolverResult(None, f"Cartesian path: start {collision_text(chk, start.q, start.gripper_m)}", 0.0)
        qs, xs, fraction, reason = self.waypoints(start, world_T_goal, ik)
        if fraction + 1e-9 < self.min_fraction or len(qs) < 2:
            return SolverResult(None, f"Cartesian path: {fraction:.0%} of the line < {self.min_fraction:.0%}: {reason}",
                                fraction)
        traj = time_smooth(qs, limits, tcp_positions=xs, tcp_speed_mps=self.tcp_speed_mps)
        comment = "Cartesian path" + ("" if reason == "ok" else f" ({fraction:.0%}: {reason})")
        return SolverResult(traj, comment, fraction, end_q=qs[-1])


# --- OMPL ---------------------------------------------------------------------------------------
_seeded = [False]


def seed_ompl(seed: int) -> bool:
    """Seed OMPL's process-wide RNG; only possible before its first use (returns whether it was set)."""
    if _seeded[0]:
        return False
    _, _, ou = _ompl()
    ou.RNG.setSeed(int(seed) + 1)  # type: ignore[attr-defined]  # OMPL refuses seed 0
    _seeded[0] = True
    return True


def _ompl() -> tuple[Any, Any, Any]:
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_WARN)
    return ob, og, ou


@dataclass(frozen=True)
class SamplingPlanner:
    """Sampling-based planning through OMPL in the arm's joint space.

    ``planner``: one of ``PLANNERS`` (RRTConnect by default); ``timeout_s`` per attempt;
    ``simplify_s``: time for OMPL's path simplifier (0 turns it off); ``attempts``: replans (at half
    the resolution each time) when the dense re-check of the simplified path fails; ``try_direct``:
    first try the straight joint line; ``resolution_rad``: the planner's motion-check step (the
    final path is re-checked at ``check_step_rad``); ``range_rad``: RRT step (0: OMPL's default).
    """

    planner: str = "RRTConnect"
    timeout_s: float = 1.0
    simplify_s: float = 0.05
    attempts: int = 3
    try_direct: bool = True
    resolution_rad: float = 0.03
    check_step_rad: float = CHECK_STEP_RAD
    range_rad: float = 0.0

    def __post_init__(self) -> None:
        if self.planner not in PLANNERS:
            raise PlanningError(f"unknown OMPL planner {self.planner!r}; planners: {choices(PLANNERS)}")

    def plan(self, start: State, goal_q: Array, limits: Limits, timeout_s: float | None = None) -> SolverResult:
        path, comment = self.plan_path(start, np.asarray(goal_q, float), timeout_s)
        if path is None:
            return SolverResult(None, comment)
        traj, how = time_waypoints(start, path, limits, self.check_step_rad)
        return SolverResult(traj, comment + how, end_q=path[-1])

    def plan_path(self, start: State, goal_q: Array, timeout_s: float | None = None) -> tuple[Array | None, str]:
        chk = checker_for(start.scene)
        g = start.gripper_m
        robot = start.scene.robot
        lo, hi = robot.lower, robot.upper
        for name, q in (("start", start.q), ("goal", goal_q)):
            if np.any(q < lo - 1e-9) or np.any(q > hi + 1e-9):
                return None, f"OMPL {self.planner}: {name} outside joint limits"
            if not chk.is_free(q, g):
                return None, f"OMPL {self.planner}: {name} {collision_text(chk, q, g)}"
        if self.try_direct and first_collision(chk, np.stack([start.q, goal_q]), g, self.check_step_rad) is None:
            return np.stack([start.q, goal_q]), "direct joint line"
        budget = self.timeout_s if timeout_s is None else timeout_s
        deadline = time.perf_counter() + budget
        last = "no attempt"
        for attempt in range(max(1, self.attempts)):
            left = deadline - time.perf_counter()
            if left <= 0:
                break
            path, last = self._solve_once(chk, start.q, goal_q, g, lo, hi, left, attempt)
            if path is None:
                continue
            hit = first_collision(chk, path, g, self.check_step_rad)
            if hit is None:
                return path, last
            last = f"OMPL {self.planner}: dense re-check failed ({collision_text(chk, hit[1], g)})"
            log.debug("%s; replanning", last)
        return None, last

    def _solve_once(self, chk: CollisionChecker, q0: Array, q1: Array, g: float, lo: Array, hi: Array,
                    timeout_s: float, attempt: int) -> tuple[Array | None, str]:
        ob, og, _ = _ompl()
        space = ob.RealVectorStateSpace(6)  # type: ignore[attr-defined]
        bounds = ob.RealVectorBounds(6)  # type: ignore[attr-defined]
        for j in range(6):
            bounds.setLow(j, float(lo[j]))
            bounds.setHigh(j, float(hi[j]))
        space.setBounds(bounds)
        ss = og.SimpleSetup(space)  # type: ignore[attr-defined]
        buf = np.empty(6)
        is_free = chk.is_free

        def valid(s: object) -> bool:
            for j in range(6):
                buf[j] = s[j]  # type: ignore[index]
            return is_free(buf, g)

        ss.setStateValidityChecker(valid)
        si = ss.getSpaceInformation()
        # Resolution is a fraction of the space's extent; tighter after a failed dense re-check.
        res = self.resolution_rad / (2 ** attempt)
        si.setStateValidityCheckingResolution(res / space.getMaximumExtent())
        planner = getattr(og, self.planner)(si)
        if self.range_rad > 0 and hasattr(planner, "setRange"):
            planner.setRange(self.range_rad)
        ss.setPlanner(planner)
        a, b = space.allocState(), space.allocState()
        for j in range(6):
            a[j] = float(q0[j])
            b[j] = float(q1[j])
        ss.setStartAndGoalStates(a, b)
        status = ss.solve(float(timeout_s))
        if not ss.haveExactSolutionPath():
            return None, f"OMPL {self.planner}: no path within {timeout_s:.2f} s ({status})"
        p = ss.getSolutionPath()
        if self.simplify_s > 0:
            # reduceVertices + rope shortcuts: most of simplifySolution's gain for a fraction of its
            # validity checks (its B-spline smoothing adds many states that all need checking).
            ps = og.PathSimplifier(si)
            ps.reduceVertices(p)
            ps.ropeShortcutPath(p)
            ps.reduceVertices(p)
        path = np.array([[p.getState(k)[j] for j in range(6)] for k in range(p.getStateCount())])
        path[0], path[-1] = q0, q1
        return path, f"OMPL {self.planner}"


IsFree = Callable[[Array], bool]
