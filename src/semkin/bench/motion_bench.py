"""`semkin bench motion`: (a) joint-space queries in a cluttered scene, (b) pick-and-place planned
as one task and executed in physics.

The bench is the caller: it knows the ground truth and hands the planner the objects it would
otherwise get from perception (exact marks). The pick-and-place task is the one ``semkin run``
executes: the library's ``pick_and_place`` template, bound to those marks and interpreted. Every trajectory it plans is re-checked densely for collisions
(in the scene of its own stage) and for the joint speed limit.
"""

from __future__ import annotations

import logging
import math
import time
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.core.se3 import SE3
from semkin.library import default_library
from semkin.motion import (
    CollisionObject,
    PlanningFailure,
    PlanningScene,
    SamplingPlanner,
    Solution,
    State,
    checker_for,
    seed_ompl,
    time_linear,
)
from semkin.motion.solvers import first_collision, limits_for
from semkin.perception.types import PerceivedScene
from semkin.robot import DEFAULT_ROBOT
from semkin.robot.kinematics import fk_all
from semkin.tasks.binding import planning_scene
from semkin.tasks.interpreter import BoundStep, interpret

log = logging.getLogger(__name__)
Array = NDArray[np.float64]
OPEN_M = DEFAULT_ROBOT.gripper.max_opening_m


# --- shared checks ----------------------------------------------------------------------------
def dense_ok(sol: Solution, step_rad: float = 0.01) -> tuple[bool, bool]:
    """(collision free, within the joint speed limit) for every trajectory of ``sol``, densely."""
    vmax = np.asarray(DEFAULT_ROBOT.max_velocity_rps)
    free, speed = True, True
    for p in sol.trajectories():
        assert p.trajectory is not None
        chk = checker_for(p.start.scene)
        if first_collision(chk, p.trajectory.q, p.start.gripper_m, step_rad) is not None:
            free = False
        fd = np.abs(np.diff(p.trajectory.q, axis=0)) / np.maximum(np.diff(p.trajectory.times), 1e-9)[:, None]
        if np.abs(p.trajectory.qd).max() > vmax.max() * (1 + 1e-6) or (fd > vmax * (1 + 1e-3)).any():
            speed = False
    return free, speed


def _stats(xs: list[float], digits: int = 4) -> dict[str, float]:
    if not xs:
        return {"median": float("nan"), "p95": float("nan")}
    return {"median": round(float(np.median(xs)), digits), "p95": round(float(np.percentile(xs, 95)), digits)}


# --- (a) joint-space queries --------------------------------------------------------------------
def cluttered_scene(rng: np.random.Generator, n_boxes: int = 8) -> PlanningScene:
    """Table, boxes of 4-12 cm footprint and 5-30 cm height, and a two-level shelf at +y."""
    objs = [CollisionObject.table()]
    shelf = [
        CollisionObject.box("shelf_left", (0.30, 0.02, 0.45), SE3.from_translation([0.55, 0.26, 0.0])),
        CollisionObject.box("shelf_right", (0.30, 0.02, 0.45), SE3.from_translation([0.55, 0.56, 0.0])),
        CollisionObject.box("shelf_board", (0.30, 0.32, 0.02), SE3.from_translation([0.55, 0.41, 0.22])),
        CollisionObject.box("shelf_top", (0.30, 0.32, 0.02), SE3.from_translation([0.55, 0.41, 0.45])),
    ]
    objs += shelf
    placed: list[tuple[float, float, float]] = [(0.55, 0.41, 0.25), (0.0, 0.0, 0.2)]
    k = 0
    while k < n_boxes:
        r, a = rng.uniform(0.3, 0.75), rng.uniform(-1.6, 1.2)
        x, y = r * math.cos(a), r * math.sin(a)
        sx, sy = rng.uniform(0.04, 0.12, 2)
        rad = 0.5 * math.hypot(sx, sy)
        if any(math.hypot(x - px, y - py) < rad + pr + 0.03 for px, py, pr in placed):
            continue
        placed.append((x, y, rad))
        objs.append(CollisionObject.box(f"box_{k}", (sx, sy, rng.uniform(0.05, 0.30)),
                                        SE3.from_xyz_yaw(x, y, 0.0, rng.uniform(0, math.pi))))
        k += 1
    return PlanningScene.from_objects(objs)


def random_free_q(rng: np.random.Generator, scene: PlanningScene, gripper_m: float = OPEN_M) -> Array:
    """A collision-free configuration with every link frame above the table (the arm's working
    region: shoulder lift in [-pi, 0]; below it the arm cannot get back without passing the table)."""
    chk = checker_for(scene)
    while True:
        q = rng.uniform(-math.pi, math.pi, 6)
        q[1] = rng.uniform(-math.pi, 0.0)
        if min(T[2, 3] for T in fk_all(q)[2:]) < 0.05:
            continue
        if chk.is_free(q, gripper_m):
            return q


def run_queries(rng: np.random.Generator, n: int) -> dict[str, Any]:
    scene = cluttered_scene(rng)
    planner = SamplingPlanner(timeout_s=2.0)
    times, lengths, direct = [], [], 0
    sampled: list[float] = []
    ok = dense_fail = speed_fail = 0
    failures: list[str] = []
    for _ in range(n):
        a, b = random_free_q(rng, scene), random_free_q(rng, scene)
        start = State(a, OPEN_M, scene)
        t0 = time.perf_counter()
        path, comment = planner.plan_path(start, b)
        traj = None if path is None else time_linear(path, limits_for(start, 1.0))
        dt = time.perf_counter() - t0
        times.append(dt * 1000)
        if traj is None:
            failures.append(comment)
            continue
        ok += 1
        direct += comment.startswith("direct")
        if not comment.startswith("direct"):
            sampled.append(dt * 1000)
        lengths.append(traj.path_length())
        from semkin.motion.solution import SubSolution

        sol = Solution.of([SubSolution("query", "motion", start, start.with_q(b), traj)])
        free, speed = dense_ok(sol)
        dense_fail += not free
        speed_fail += not speed
    return {
        "queries": n, "success_rate": round(ok / max(n, 1), 4), "plan_ms": _stats(times, 2),
        "path_length_rad": _stats(lengths, 3), "direct_fraction": round(direct / max(ok, 1), 3),
        "plan_ms_sampling_only": _stats(sampled, 2),
        "dense_check_failures": dense_fail, "speed_limit_violations": speed_fail,
        "objects": len(scene.objects), "failures": failures[:5],
        "budget": {"success_rate_min": 0.99, "median_ms_max": 50.0},
    }


# --- (b) pick and place -------------------------------------------------------------------------
def _footprint_r(size: tuple[float, float, float]) -> float:
    return 0.5 * math.hypot(size[0], size[1])


def _spot(rng: np.random.Generator, taken: list[tuple[float, float, float]], r: float) -> tuple[float, float]:
    for _ in range(1000):
        rad, a = rng.uniform(0.35, 0.65), rng.uniform(-1.0, 1.0)
        x, y = rad * math.cos(a), rad * math.sin(a)
        if all(math.hypot(x - px, y - py) > r + pr + 0.06 for px, py, pr in taken):
            return x, y
    raise RuntimeError("no free spot")  # pragma: no cover - the region is far from full


def random_pick_place(rng: np.random.Generator, n_distractors: int = 2) -> dict[str, Any]:
    """A scene with one object to move (a box or cylinder that fits the gripper: at most 42 mm wide
    for its 46 mm usable opening), distractor boxes and a free target spot."""
    objs: list[dict[str, Any]] = []
    taken: list[tuple[float, float, float]] = []
    kind = "box" if rng.random() < 0.6 else "cylinder"
    if kind == "box":
        size = (rng.uniform(0.03, 0.042), rng.uniform(0.03, 0.042), rng.uniform(0.03, 0.07))
    else:
        d = rng.uniform(0.03, 0.042)
        size = (d, d, rng.uniform(0.04, 0.08))
    x, y = _spot(rng, taken, _footprint_r(size))
    taken.append((x, y, _footprint_r(size)))
    objs.append({"id": "target_obj", "kind": kind, "color": "red", "size": list(size),
                 "pose": [x, y, 0.0, float(rng.uniform(-math.pi, math.pi))]})
    for k in range(n_distractors):
        s = (rng.uniform(0.04, 0.08), rng.uniform(0.04, 0.08), rng.uniform(0.03, 0.12))
        dx, dy = _spot(rng, taken, _footprint_r(s))
        taken.append((dx, dy, _footprint_r(s)))
        objs.append({"id": f"distractor_{k}", "kind": "box", "color": "blue", "size": list(s),
                     "pose": [dx, dy, 0.0, float(rng.uniform(0, math.pi))]})
    tx, ty = _spot(rng, taken, _footprint_r(PLATE_SIZE_M))
    objs.append({"id": "target_plate", "kind": "plate", "color": "white", "size": list(PLATE_SIZE_M),
                 "pose": [tx, ty, 0.0, 0.0]})
    return {"objects": objs, "target": (tx, ty)}


#: The place target: a thin plate (the template library places onto a perceived surface).
PLATE_SIZE_M = (0.12, 0.12, 0.008)


def marks_of(objects: list[dict[str, Any]]) -> PerceivedScene:
    """The marks perception would give for ``objects`` (drawn by a synthetic top-down camera): the
    benchmark measures motion, not perception, so it starts from exact marks."""
    from semkin.semantics.synthetic import ObjectSpec, build_scene

    specs = []
    for o in objects:
        x, y, _z, yaw = o["pose"]
        sx, sy, sz = o["size"]
        if sy > sx:
            sx, sy, yaw = sy, sx, yaw + math.pi / 2
        specs.append(ObjectSpec(o["kind"], o["color"], (x, y), (sx, sy, sz), yaw=yaw))
    return build_scene(specs)


def run_pick_place(rng: np.random.Generator, trials: int, execute: bool = True) -> dict[str, Any]:
    from semkin.execution.sim import SimBackend
    from semkin.sim import SimWorld, parse_scene

    plan_ms: list[float] = []
    planned = reachable = executed_ok = 0
    dense_fail = speed_fail = 0
    errors: list[float] = []
    failures: list[str] = []
    exec_failures: list[str] = []
    for trial in range(trials):
        case = random_pick_place(rng)
        marks = marks_of(case["objects"])
        home = DEFAULT_ROBOT.named_pose("home")
        start = State(home, OPEN_M, planning_scene(marks))
        tx, ty = case["target"]
        # The task `semkin run` executes: the pick_and_place template, bound to the marks.
        step = BoundStep(1, "pick_and_place", {"pick_frame": 1, "place_frame": len(case["objects"])})
        task = interpret([step], marks, default_library(), name=f"pick_place_{trial}")
        t0 = time.perf_counter()
        try:
            sol = task.plan(start, timeout_s=5.0)[0]
        except PlanningFailure as e:
            plan_ms.append((time.perf_counter() - t0) * 1000)
            msg = str(e)
            if "reachable" not in msg:
                reachable += 1
            failures.append(f"trial {trial}: {msg}")
            continue
        plan_ms.append((time.perf_counter() - t0) * 1000)
        planned += 1
        reachable += 1
        free, speed = dense_ok(sol)
        dense_fail += not free
        speed_fail += not speed
        if not execute:
            continue
        world = SimWorld(parse_scene({"name": f"pick_place_{trial}", "objects": case["objects"]}))
        world.reset(q=home)
        with SimBackend(world) as backend:
            report = backend.execute(sol)
        pose = world.object_pose("target_obj")
        err = float(np.hypot(pose.t[0] - tx, pose.t[1] - ty))
        upright = float(pose.R[2, 2]) > math.cos(math.radians(10))
        ok = report.success and err < 0.01 and abs(pose.t[2] - PLATE_SIZE_M[2]) < 0.01 and upright
        errors.append(err)
        executed_ok += ok
        if not ok:
            exec_failures.append(f"trial {trial}: error {err * 1000:.1f} mm, upright {upright}, "
                                 f"{report.message}, events {[e['type'] for e in world.events]}")
        world.close()
    n_exec = planned if execute else 0
    return {
        "trials": trials, "planning_success_rate": round(planned / max(trials, 1), 4),
        "planning_success_rate_reachable": round(planned / max(reachable, 1), 4), "reachable": reachable,
        "plan_ms": _stats(plan_ms, 1),
        "execution_success_rate": round(executed_ok / max(n_exec, 1), 4) if execute else None,
        "placement_error_mm": _stats([e * 1000 for e in errors], 2),
        "dense_check_failures": dense_fail, "speed_limit_violations": speed_fail,
        "failures": failures[:5], "execution_failures": exec_failures[:5],
        "budget": {"planning_success_min": 0.98, "median_ms_max": 300.0, "execution_success_min": 0.95},
    }


def run_motion_bench(seed: int = 0, queries: int = 200, trials: int = 50, execute: bool = True) -> dict[str, Any]:
    seed_ompl(seed)
    t0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    a = run_queries(rng, queries)
    t_a = time.perf_counter() - t0
    b = run_pick_place(np.random.default_rng(seed + 1), trials, execute)
    total = time.perf_counter() - t0
    passed = (a["success_rate"] >= 0.99 and a["plan_ms"]["median"] <= 50 and a["dense_check_failures"] == 0
              and a["speed_limit_violations"] == 0 and b["planning_success_rate_reachable"] >= 0.98
              and b["plan_ms"]["median"] <= 300 and b["dense_check_failures"] == 0 and b["speed_limit_violations"] == 0
              and (not execute or (b["execution_success_rate"] or 0) >= 0.95))
    return {"bench": "motion", "seed": seed, "passed": passed, "joint_queries": a, "pick_place": b,
            "time_s": {"joint_queries": round(t_a, 2), "pick_place": round(total - t_a, 2), "total": round(total, 2)}}
