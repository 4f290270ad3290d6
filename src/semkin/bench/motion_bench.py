"""`semkin bench motion`: (a) joint-space queries in a cluttered scene, (b) pick-and-place planned
as one task and executed in physics, (c) time parameterization of multi-waypoint paths, (d) ``tasks``:
whole runs in physics (45 mm cubes picked and placed, three objects into one bowl, pushes of boxes,
cylinders and bowls in the 8 image directions, ``place_at`` at named locations and offsets from a
mark), judged from the simulator's final state.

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

from semkin.core.errors import ConfigError, choices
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


# --- (c) time parameterization ------------------------------------------------------------------
def _rest_to_rest_optimum(path: Array, vel: Array, acc: Array) -> float:
    """Time-optimal duration (s) of a polyline that stops at every waypoint (bang-bang per segment)."""
    total = 0.0
    for dq in np.abs(np.diff(path, axis=0)):
        nz = dq > 1e-12
        if not nz.any():
            continue
        v, a = float(np.min(vel[nz] / dq[nz])), float(np.min(acc[nz] / dq[nz]))
        total += 2.0 * math.sqrt(1.0 / a) if v * v >= a else 1.0 / v + v / a
    return total


def run_time_parameterization(rng: np.random.Generator, n_paths: int, queries_per_scene: int = 10,
                              n_track: int = 10) -> dict[str, Any]:
    """Multi-waypoint OMPL paths (random queries in cluttered scenes, direct lines skipped, paths that
    simplify to one segment dropped) timed two ways on the same path: today's rest-to-rest ruckig
    segments (``time_linear``) and what the planner now executes (``time_waypoints``: TOPP-RA on a
    smoothed path, or rest-to-rest when every smoothing collides). The optimum is TOPP-RA (1000
    grid points, exact limits) on the path actually executed: the chosen spline, or for a fallback
    the bang-bang optimum of the polyline. Every executed trajectory is checked for collisions
    twice as densely as the planner accepts it (0.0025 rad between its samples; the planner checks
    the polyline at 0.01 and the smoothed samples at 0.005) and its samples and
    finite differences for the velocity and acceleration limits. The first ``n_track`` smoothed
    trajectories and their rest-to-rest timings are tracked in physics (the arm alone on the table:
    the boxes are planning-scene only) and their largest joint tracking errors compared.
    """
    from semkin.motion.solvers import smoothed_timing
    from semkin.motion.trajectory import toppra_duration

    planner = SamplingPlanner(timeout_s=2.0, try_direct=False)
    vs_rest: list[float] = []
    vs_opt: list[float] = []
    time_ms: list[float] = []
    fallbacks = collisions = violations = attempts = 0
    fallback_reasons: list[str] = []
    track: dict[str, list[float]] = {"toppra": [], "rest_to_rest": []}
    world = None
    scene = cluttered_scene(rng)
    while len(vs_rest) < n_paths and attempts < 20 * n_paths:
        if attempts and attempts % queries_per_scene == 0:
            scene = cluttered_scene(rng)
        attempts += 1
        start = State(random_free_q(rng, scene), OPEN_M, scene)
        path, _ = planner.plan_path(start, random_free_q(rng, scene))
        if path is None or len(path) < 3:
            continue
        limits = limits_for(start, 1.0)
        rest = time_linear(path, limits).duration
        t0 = time.perf_counter()
        smooth, spline, how = smoothed_timing(start, path, limits)
        traj = smooth if smooth is not None else time_linear(path, limits)  # what time_waypoints returns
        time_ms.append((time.perf_counter() - t0) * 1000)
        if spline is not None:
            opt = toppra_duration(spline, limits, gridpoints=1000)
        else:
            fallbacks += 1
            fallback_reasons.append(how)
            opt = _rest_to_rest_optimum(path, limits.velocity, limits.acceleration)
        vs_rest.append(traj.duration / rest)
        vs_opt.append(traj.duration / opt)
        collisions += first_collision(checker_for(scene), traj.q, OPEN_M, 0.0025) is not None
        if smooth is not None and len(track["toppra"]) < n_track:
            from semkin.sim import SimWorld, parse_scene

            world = world or SimWorld(parse_scene({"name": "time_parameterization", "objects": []}))
            for key, tr in (("toppra", smooth), ("rest_to_rest", time_linear(path, limits))):
                world.reset(q=tr.q[0])
                track[key].append(world.follow(tr.times, tr.q, tr.qd, settle_s=0.0))
        fd = np.abs(np.diff(traj.q, axis=0)) / np.diff(traj.times)[:, None]
        tol = 1 + 1e-6
        violations += bool((np.abs(traj.qd) > limits.velocity * tol).any() or (fd > limits.velocity * tol).any()
                           or (np.abs(traj.qdd) > limits.acceleration * tol).any())
    if world is not None:
        world.close()
    return {
        "paths": len(vs_rest), "queries": attempts,
        "duration_vs_rest_to_rest": _stats(vs_rest, 4), "duration_vs_toppra_optimum": _stats(vs_opt, 4),
        "timing_ms": _stats(time_ms, 1), "fallbacks_rest_to_rest": fallbacks,
        "dense_check_failures": collisions, "limit_violations": violations,
        "fallback_reasons": fallback_reasons[:5],
        "tracking_error_rad": {k: _stats(v, 5) for k, v in track.items()}, "tracked": len(track["toppra"]),
        "budget": {"vs_rest_to_rest_median_max": 0.8, "vs_optimum_median_max": 1.1},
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


def run_motion_bench(seed: int = 0, queries: int = 200, trials: int = 50, execute: bool = True,
                     paths: int = 40, task_trials: int = 10, task_families: tuple[str, ...] = (),
                     views: int | str = "auto") -> dict[str, Any]:
    seed_ompl(seed)
    t0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    a = run_queries(rng, queries)
    t_a = time.perf_counter() - t0
    b = run_pick_place(np.random.default_rng(seed + 1), trials, execute)
    t_b = time.perf_counter() - t0
    c = run_time_parameterization(np.random.default_rng(seed + 2), paths)
    total = time.perf_counter() - t0
    passed = (a["success_rate"] >= 0.99 and a["plan_ms"]["median"] <= 50 and a["dense_check_failures"] == 0
              and a["speed_limit_violations"] == 0 and b["planning_success_rate_reachable"] >= 0.98
              and b["plan_ms"]["median"] <= 300 and b["dense_check_failures"] == 0 and b["speed_limit_violations"] == 0
              and (not execute or (b["execution_success_rate"] or 0) >= 0.95)
              and c["duration_vs_rest_to_rest"]["median"] <= 0.8 and c["duration_vs_toppra_optimum"]["median"] <= 1.1
              and c["dense_check_failures"] == 0 and c["limit_violations"] == 0)
    d = run_tasks(seed, task_trials, only=task_families, views=views) if task_trials > 0 else None
    passed = passed and (d is None or d["passed"])
    return {"bench": "motion", "seed": seed, "passed": passed, "joint_queries": a, "pick_place": b,
            "time_parameterization": c, "tasks": d,
            "time_s": {"joint_queries": round(t_a, 2), "pick_place": round(t_b - t_a, 2),
                       "time_parameterization": round(total - t_b, 2), "total": round(total, 2),
                       "tasks": d["time_s"] if d else 0.0}}


# --- (d) tasks: the capabilities of issue 12, end to end in physics --------------------------------
#: Where generated objects stand: inside the wrist camera's view from ``observe`` and the arm's reach.
TASK_X_M = (0.36, 0.62)
TASK_Y_M = (-0.22, 0.22)
#: Where pushed objects start and end: the wrist camera's view from ``observe`` (verification sees it).
PUSH_AREA_X_M = (0.30, 0.66)
PUSH_AREA_Y_M = (-0.25, 0.25)
#: A push lands within this of where it should (m), judged from the simulator's final state.
PUSH_SUCCESS_M = 0.01


class _AttrRouter:
    """A router that knows the steps: it names objects by (shape, colour), which it looks up among the
    perceived marks. The bench measures the tasks, not language."""

    name = "bench-attributes"

    def __init__(self, steps: list[dict[str, Any]]) -> None:
        self.steps = steps

    def route(self, command: str, scene: PerceivedScene) -> Any:
        from semkin.semantics import TaskInstance

        def mark(ref: tuple[str, str]) -> int:
            found = [m.id for m in scene.marks if (m.shape, m.color) == ref]
            if len(found) != 1:
                return -1  # the schema refuses it, the run fails at translation: counted as a failure
            return found[0]

        steps = [{k: (mark(v) if isinstance(v, tuple) else v) for k, v in s.items()} for s in self.steps]
        return TaskInstance.model_validate({"status": "ok", "steps": steps})


def _free_xy(rng: np.random.Generator, taken: list[tuple[float, float, float]], r: float,
             x: tuple[float, float] = TASK_X_M, y: tuple[float, float] = TASK_Y_M) -> tuple[float, float]:
    for _ in range(2000):
        px, py = rng.uniform(x[0] + r, x[1] - r), rng.uniform(y[0] + r, y[1] - r)
        if all(math.hypot(px - qx, py - qy) > r + qr + 0.03 for qx, qy, qr in taken):
            taken.append((px, py, r))
            return px, py
    raise RuntimeError("no free spot for a generated object")  # pragma: no cover


def _tilt_ok(q: list[float], deg: float = 10.0) -> bool:
    w, x, y, _z = q
    return 1 - 2 * (x * x + y * y) > math.cos(math.radians(deg))


def case_cube45(rng: np.random.Generator) -> dict[str, Any]:
    """A 44-46 mm cube (random yaw) and a plate, somewhere in the workspace: put the cube on the plate."""
    taken: list[tuple[float, float, float]] = []
    s = float(rng.uniform(0.044, 0.046))
    px, py = _free_xy(rng, taken, 0.10)
    cx, cy = _free_xy(rng, taken, 0.035)
    objs = [{"id": "plate", "kind": "plate", "color": "white", "size": [0.16, 0.12, 0.006], "pose": [px, py, 0.0, 0.0]},
            {"id": "cube", "kind": "box", "color": "blue", "size": [s, s, s],
             "pose": [cx, cy, 0.0, float(rng.uniform(-0.7, 0.7))]}]
    return {"objects": objs, "steps": [{"primitive": "pick_and_place", "pick_frame": ("box", "blue"),
                                        "place_frame": ("plate", "white")}]}


def judge_cube45(case: dict[str, Any], after: dict[str, Any]) -> tuple[bool, float]:
    plate = case["objects"][0]["pose"]
    c = after["objects"]["cube"]
    err = math.hypot(c["position"][0] - plate[0], c["position"][1] - plate[1])
    on = abs(c["position"][0] - plate[0]) < 0.08 and abs(c["position"][1] - plate[1]) < 0.06 and c["position"][2] < 0.012
    return bool(on and _tilt_ok(c["quaternion"])), err


_BOWL_ITEMS = (("red", "box"), ("yellow", "cylinder"), ("green", "box"))


def case_bowl3(rng: np.random.Generator) -> dict[str, Any]:
    """A bowl of 16-19 cm and three objects of 3-4 cm (two boxes, a cylinder): put all three in it."""
    taken: list[tuple[float, float, float]] = []
    d = float(rng.uniform(0.16, 0.19))
    bx, by = _free_xy(rng, taken, d / 2)
    objs: list[dict[str, Any]] = [{"id": "bowl", "kind": "bowl", "color": "white", "size": [d, d, float(rng.uniform(0.04, 0.055))],
                                   "pose": [bx, by, 0.0, 0.0]}]
    steps = []
    for k, (color, kind) in enumerate(_BOWL_ITEMS):
        w = float(rng.uniform(0.03, 0.04))
        x, y = _free_xy(rng, taken, w * 0.75)
        size = [w, w, float(rng.uniform(0.03, 0.045))]
        objs.append({"id": f"item{k}", "kind": kind, "color": color, "size": size,
                     "pose": [x, y, 0.0, float(rng.uniform(-0.7, 0.7)) if kind == "box" else 0.0]})
        steps.append({"primitive": "pick_and_place", "pick_frame": (kind, color), "place_frame": ("bowl", "white")})
    return {"objects": objs, "steps": steps}


def judge_bowl3(case: dict[str, Any], after: dict[str, Any]) -> tuple[bool, float]:
    bowl = case["objects"][0]
    r_in = bowl["size"][0] / 2 - 0.006
    worst = 0.0
    ok = True
    for k in range(len(_BOWL_ITEMS)):
        p = after["objects"][f"item{k}"]["position"]
        dist = math.hypot(p[0] - bowl["pose"][0], p[1] - bowl["pose"][1])
        worst = max(worst, dist)
        ok = ok and dist < r_in and p[2] < 0.5 * bowl["size"][2]
    return ok, worst


def case_push(rng: np.random.Generator, kind: str) -> dict[str, Any]:
    """One object the fingers reach below the palm (a box of 3-6 cm at any yaw, 2-4.5 cm tall, a cylinder
    of 3-6 cm, 3-4.5 cm tall, or a bowl of 10-16 cm, 4-6 cm tall, pushed by its wall)
    pushed 2-15 cm (less where the camera's view is too small for the object and the push) in one of
    the 8 image directions, start and end inside the view."""
    from semkin.core.directions import DIRECTIONS, direction_xy

    direction = str(rng.choice(list(DIRECTIONS)))
    dist = float(rng.uniform(0.02, 0.15))
    u = direction_xy(direction)
    if kind == "box":
        size = [float(rng.uniform(0.03, 0.06)), float(rng.uniform(0.03, 0.06)), float(rng.uniform(0.02, 0.045))]
        yaw = float(rng.uniform(-math.pi / 2, math.pi / 2))
    elif kind == "cylinder":
        dd = float(rng.uniform(0.03, 0.06))
        size, yaw = [dd, dd, float(rng.uniform(0.03, 0.045))], 0.0
    else:
        dd = float(rng.uniform(0.10, 0.16))
        size, yaw = [dd, dd, float(rng.uniform(0.04, 0.06))], 0.0
    r = 0.5 * size[0] if kind != "box" else 0.5 * math.hypot(size[0], size[1])
    # The start and the end both in the camera's view: the distance at most what the area allows, the
    # start drawn where the end stays inside.
    (x0, x1), (y0, y1) = PUSH_AREA_X_M, PUSH_AREA_Y_M
    room = min((x1 - x0 - 2 * r) / max(abs(u[0]), 1e-9), (y1 - y0 - 2 * r) / max(abs(u[1]), 1e-9))
    dist = min(dist, room)
    lo = [x0 + r - min(u[0], 0.0) * dist, y0 + r - min(u[1], 0.0) * dist]
    hi = [x1 - r - max(u[0], 0.0) * dist, y1 - r - max(u[1], 0.0) * dist]
    x, y = float(rng.uniform(lo[0], hi[0])), float(rng.uniform(lo[1], hi[1]))
    color = {"box": "blue", "cylinder": "red", "bowl": "white"}[kind]
    obj = {"id": "pushed", "kind": kind, "color": color, "size": size, "pose": [x, y, 0.0, yaw]}
    return {"objects": [obj], "direction": direction, "distance_m": dist,
            "steps": [{"primitive": "push", "object": (kind, color), "direction": direction, "distance": dist}]}


def judge_push(case: dict[str, Any], before: dict[str, Any], after: dict[str, Any]) -> tuple[bool, float]:
    from semkin.core.directions import direction_xy

    b, a = before["objects"]["pushed"], after["objects"]["pushed"]
    expect = np.asarray(b["position"][:2]) + direction_xy(case["direction"]) * case["distance_m"]
    err = float(np.linalg.norm(np.asarray(a["position"][:2]) - expect))
    return bool(err < PUSH_SUCCESS_M and _tilt_ok(a["quaternion"])), err


#: A place_at lands within this of the point it names (m), when that point is free.
PLACE_AT_SUCCESS_M = 0.015


def case_place_at(rng: np.random.Generator) -> dict[str, Any]:
    """A box of 3-4.5 cm and a red cylinder, and a position: a named workspace location (half the
    trials) or 8-15 cm in one of the 8 image directions from the cylinder, the point kept free."""
    from semkin.core.directions import DIRECTIONS, direction_xy
    from semkin.library.positions import NAMED_LOCATIONS

    for _ in range(1000):
        taken: list[tuple[float, float, float]] = []
        w = float(rng.uniform(0.03, 0.045))
        cx, cy = _free_xy(rng, taken, 0.03)
        if rng.random() < 0.5:
            name = str(rng.choice(list(NAMED_LOCATIONS)))
            want, position = np.array(NAMED_LOCATIONS[name]), name
        else:
            d, dist = str(rng.choice(list(DIRECTIONS))), float(rng.uniform(0.08, 0.15))
            want, position = np.array([cx, cy]) + direction_xy(d) * dist, f"{d} {dist:.3f} of CYL"
            if not (TASK_X_M[0] <= want[0] <= TASK_X_M[1] and TASK_Y_M[0] <= want[1] <= TASK_Y_M[1]):
                continue
        if math.hypot(want[0] - cx, want[1] - cy) < 0.08:
            continue
        taken.append((float(want[0]), float(want[1]), 0.05))
        try:
            bx, by = _free_xy(rng, taken, 0.03)
        except RuntimeError:
            continue
        objs = [{"id": "cyl", "kind": "cylinder", "color": "red", "size": [0.04, 0.04, 0.05], "pose": [cx, cy, 0.0, 0.0]},
                {"id": "moved", "kind": "box", "color": "blue", "size": [w, w, float(rng.uniform(0.03, 0.045))],
                 "pose": [bx, by, 0.0, float(rng.uniform(-0.7, 0.7))]}]
        return {"objects": objs, "want": want.tolist(), "position": position,
                "steps": [{"primitive": "place_at", "object": ("box", "blue"), "position": position}]}
    raise RuntimeError("no place_at case")  # pragma: no cover


def judge_place_at(case: dict[str, Any], after: dict[str, Any]) -> tuple[bool, float]:
    p = after["objects"]["moved"]
    err = math.hypot(p["position"][0] - case["want"][0], p["position"][1] - case["want"][1])
    return bool(err <= PLACE_AT_SUCCESS_M and p["position"][2] < 0.005 and _tilt_ok(p["quaternion"])), err


#: Tower cubes (bottom first; each stack picks the next onto the one below), 3-4.5 cm each.
_TOWER_COLORS = ("red", "blue", "yellow", "green")
#: A tower stands when every cube is upright, within half its smaller side (xy) of the one below and at
#: its stacked height (within this, m); "placement" is the xy offset of a cube from the one below.
TOWER_HEIGHT_TOL_M = 0.005
TOWER_PLACEMENT_M = 0.003


def case_tower(rng: np.random.Generator, n: int) -> dict[str, Any]:
    """``n`` cubes of 3-4.5 cm (random order of sizes, random yaw) apart on the table: stack each on the
    one before (``n - 1`` pick-and-place steps onto a box)."""
    taken: list[tuple[float, float, float]] = []
    objs, steps = [], []
    for k in range(n):
        w = float(rng.uniform(0.03, 0.045))
        x, y = _free_xy(rng, taken, w * 0.75)
        objs.append({"id": f"cube{k}", "kind": "box", "color": _TOWER_COLORS[k], "size": [w, w, w],
                     "pose": [x, y, 0.0, float(rng.uniform(-0.7, 0.7))]})
        if k:
            steps.append({"primitive": "pick_and_place", "pick_frame": ("box", _TOWER_COLORS[k]),
                          "place_frame": ("box", _TOWER_COLORS[k - 1])})
    return {"objects": objs, "steps": steps}


def judge_tower(case: dict[str, Any], after: dict[str, Any], upto: int | None = None) -> tuple[bool, float]:
    """Whether the tower (its first ``upto`` cubes) stands; the worst placement offset (m)."""
    cubes = case["objects"][:upto]
    z = 0.0
    worst = 0.0
    ok = True
    for k, c in enumerate(cubes):
        a = after["objects"][c["id"]]
        z += c["size"][2]
        ok = ok and _tilt_ok(a["quaternion"], 5.0) and abs(a["position"][2] + c["size"][2] - z) < TOWER_HEIGHT_TOL_M
        if k:
            b = after["objects"][cubes[k - 1]["id"]]
            off = math.hypot(a["position"][0] - b["position"][0], a["position"][1] - b["position"][1])
            worst = max(worst, off)
            ok = ok and off < 0.5 * min(c["size"][0], cubes[k - 1]["size"][0])
    return bool(ok), worst


def _clear(report: Any) -> bool:
    """A stop with a clear report: the run failed at a named gate with a message saying why."""
    return bool(report.status == "failed" and report.failure is not None and report.failure.gate != "internal"
                and len(report.failure.message) > 20)


def case_nudge(rng: np.random.Generator) -> dict[str, Any]:
    """A tower of 3; after step 1 the cube step 2 picks slides 3 cm in one of the 8 image directions
    (the one leaving the most room)."""
    from semkin.core.directions import DIRECTIONS, direction_xy

    case = case_tower(rng, 3)
    o = case["objects"][2]
    others = [np.asarray(c["pose"][:2]) for c in case["objects"][:2]]
    dirs = list(DIRECTIONS)
    rng.shuffle(dirs)

    def room(d: str) -> float:
        p = np.asarray(o["pose"][:2]) + 0.03 * direction_xy(d)
        inside = TASK_X_M[0] <= p[0] <= TASK_X_M[1] and TASK_Y_M[0] <= p[1] <= TASK_Y_M[1]
        return min(float(np.linalg.norm(p - q)) for q in others) - (0.0 if inside else 1.0)

    d = max(dirs, key=room)
    case["fault"] = ("nudge", o["id"], (0.03 * direction_xy(d)).tolist())
    case["direction"], case["distance_m"] = d, 0.03
    return case


def case_drop(rng: np.random.Generator) -> dict[str, Any]:
    """A tower of 2 whose one pick-and-place drops the cube right after the lift."""
    case = case_tower(rng, 2)
    case["fault"] = ("drop",)
    return case


def case_press_miss(rng: np.random.Generator) -> dict[str, Any]:
    """A button (and a cube beside it); the first press stops above the cap."""
    taken: list[tuple[float, float, float]] = []
    bx, by = _free_xy(rng, taken, 0.035)
    cx, cy = _free_xy(rng, taken, 0.03)
    objs = [{"id": "button", "kind": "button", "color": "red", "size": [0.05, 0.05, 0.03], "pose": [bx, by, 0.0, 0.0]},
            {"id": "cube", "kind": "box", "color": "blue", "size": [0.04, 0.04, 0.04], "pose": [cx, cy, 0.0, 0.0]}]
    return {"objects": objs, "fault": ("press_miss",),
            "steps": [{"primitive": "button_press", "press": ("button", "red")}]}


def judge_recovery(case: dict[str, Any], after: dict[str, Any], report: Any) -> tuple[bool, float, str]:
    """``recovered`` (the task's effect is in the final state and the pipeline says so), ``stopped``
    (a clear report, and no false success) or ``failed``; and the family's error (m)."""
    if case["fault"][0] == "press_miss":
        presses = after["buttons"]["button"]["presses"]
        done, err = presses == 1, 0.0
    else:
        done, err = judge_tower(case, after)
    if done and report.status == "succeeded":
        return True, err, "recovered"
    if report.status != "succeeded" and _clear(report):
        return True, err, "stopped"
    return False, err, "false success" if report.status == "succeeded" else "unclear stop"


def _make_backend(case: dict[str, Any], log: Any) -> Any:
    from semkin.bench.faults import Drop, Fault, FaultySimBackend, Nudge, PressMiss

    f = case.get("fault")
    fault: Fault | None = None
    if f is not None and f[0] == "nudge":
        fault = Nudge(f[1], after_step=1, offset_m=tuple(f[2]))
    elif f is not None and f[0] == "drop":
        fault = Drop()
    elif f is not None and f[0] == "press_miss":
        fault = PressMiss()
    return lambda world: FaultySimBackend(world, fault, log)


#: Colours of generated buttons (distinct within a scene) and of the distractor boxes beside them.
PRESS_COLORS = ("red", "blue", "green", "yellow", "orange", "purple")


def case_press_realistic(rng: np.random.Generator) -> dict[str, Any]:
    """A press with the realistic D435 model (``sim/sensor.py``) on a sensor seed drawn here: every
    third trial the shipped ``open_world`` scene (its red or blue button), else 1-3 buttons of random
    size (the random scenes' law: 4.5-7 cm square, 2-3.5 cm high) among 0-2 boxes, one of them pressed.
    Judged from the simulator's press counter: the pressed button once, the others never."""
    import yaml

    from semkin.examples import scene_path

    sensor_seed = int(rng.integers(1000, 2**31))
    if rng.random() < 1 / 3:
        objs = yaml.safe_load(scene_path("open_world").read_text())["objects"]
        target = str(rng.choice(["red_button", "blue_button"]))
    else:
        taken: list[tuple[float, float, float]] = []
        colors = [str(c) for c in rng.permutation(PRESS_COLORS)]
        objs = []
        for k in range(int(rng.integers(1, 4))):
            w = float(rng.uniform(0.045, 0.07))
            x, y = _free_xy(rng, taken, w * 0.75)
            objs.append({"id": f"button{k}", "kind": "button", "color": colors[k],
                         "size": [w, w * float(rng.uniform(0.9, 1.1)), float(rng.uniform(0.02, 0.035))],
                         "pose": [x, y, 0.0, float(rng.uniform(-0.7, 0.7))]})
        for k in range(int(rng.integers(0, 3))):
            x, y = _free_xy(rng, taken, 0.03)
            objs.append({"id": f"box{k}", "kind": "box", "color": colors[-1 - k], "size": [0.035, 0.035, 0.035],
                         "pose": [x, y, 0.0, float(rng.uniform(-0.7, 0.7))]})
        target = str(objs[int(rng.integers(sum(o["kind"] == "button" for o in objs)))]["id"])
    color = next(o["color"] for o in objs if o["id"] == target)
    return {"objects": objs, "target": target, "sensor": "realistic", "sensor_seed": sensor_seed,
            "steps": [{"primitive": "button_press", "press": ("button", color)}]}


def judge_press(case: dict[str, Any], after: dict[str, Any]) -> tuple[bool, float]:
    """Pressed once and no other button pressed; the metric is the target's presses."""
    presses = {k: int(v["presses"]) for k, v in after["buttons"].items()}
    return presses[case["target"]] == 1 and sum(presses.values()) == 1, float(presses[case["target"]])


def _what(case: dict[str, Any]) -> str:
    if "sensor_seed" in case:
        return f" ({case['target']}, sensor seed {case['sensor_seed']})"
    return f" ({case['position']})" if "position" in case else (f" ({case['direction']} {case['distance_m']:.3f} m)"
                                                                 if "direction" in case else "")


class _PlaceAtRouter(_AttrRouter):
    """``CYL`` in a position stands for the red cylinder's mark id."""

    def route(self, command: str, scene: PerceivedScene) -> Any:
        cyl = [m.id for m in scene.marks if (m.shape, m.color) == ("cylinder", "red")]
        self.steps = [{**s, "position": str(s["position"]).replace("CYL", str(cyl[0] if cyl else -1))}
                      for s in self.steps]
        return super().route(command, scene)


def run_tasks(seed: int, trials: int, only: tuple[str, ...] = (), views: int | str = "auto") -> dict[str, Any]:
    """``trials`` runs per family, each the whole pipeline (``run_in_sim``: perception, the steps bound to
    the perceived marks, whole-task planning, physics, verification), judged from the simulator's
    final state (not from the pipeline's own verdict, which is reported beside it). ``only`` keeps
    those families (each keeps its own seeded generator). ``views``: the workspace scan's views
    (``semkin.app.scan``; 1: the observe view alone)."""
    import tempfile
    from pathlib import Path

    import yaml

    from semkin.app.orchestrator import RunOptions
    from semkin.app.scan import ScanConfig
    from semkin.app.session import run_in_sim
    from semkin.bench.faults import FaultLog

    options = RunOptions(scan=ScanConfig(views=views))  # type: ignore[arg-type]
    families: dict[str, Any] = {
        "cube45_pick_place": (case_cube45, lambda c, b, a: judge_cube45(c, a), "placement_error_mm"),
        "bowl_three_objects": (case_bowl3, lambda c, b, a: judge_bowl3(c, a), "farthest_from_bowl_centre_mm"),
        "push_box": (lambda r: case_push(r, "box"), judge_push, "push_error_mm"),
        "push_cylinder": (lambda r: case_push(r, "cylinder"), judge_push, "push_error_mm"),
        "push_bowl": (lambda r: case_push(r, "bowl"), judge_push, "push_error_mm"),
        "place_at": (case_place_at, lambda c, b, a: judge_place_at(c, a), "place_at_error_mm"),
        "tower_3": (lambda r: case_tower(r, 3), lambda c, b, a: judge_tower(c, a), "placement_error_mm"),
        "tower_4": (lambda r: case_tower(r, 4), lambda c, b, a: judge_tower(c, a), "placement_error_mm"),
        "recover_nudge": (case_nudge, None, "placement_error_mm"),
        "recover_drop": (case_drop, None, "placement_error_mm"),
        "recover_press_miss": (case_press_miss, None, "error_mm"),
        "press_realistic": (case_press_realistic, lambda c, b, a: judge_press(c, a), "presses"),
    }
    unknown = [f for f in only if f not in families]
    if unknown:
        raise ConfigError(f"task family {unknown[0]!r} is unknown; families: {choices(families)}")
    out: dict[str, Any] = {"seed": seed, "trials_per_family": trials, "views": views}
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="semkin_tasks_") as tmp:
        for fi, (name, (make, judge, metric)) in enumerate(families.items()):
            if only and name not in only:
                continue
            rng = np.random.default_rng([seed, fi])
            ok = pipeline_ok = false_success = 0
            errs: list[float] = []
            fails: list[str] = []
            outcomes: dict[str, int] = {}
            stale: list[str] = []
            retries = replans = 0
            for trial in range(trials):
                case = make(rng)
                path = Path(tmp) / f"{name}_{trial}.yaml"
                path.write_text(yaml.safe_dump({"name": f"{name}_{trial}", "objects": case["objects"]}))
                router = (_PlaceAtRouter if name == "place_at" else _AttrRouter)(case["steps"])
                flog = FaultLog()
                report = run_in_sim(path, name, router, make_backend=_make_backend(case, flog), options=options,
                                    sensor=case.get("sensor"), sensor_seed=case.get("sensor_seed"))
                if judge is None:
                    good, err, outcome = judge_recovery(case, report.evaluation["after"], report)
                    outcomes[outcome] = outcomes.get(outcome, 0) + 1
                else:
                    good, err = judge(case, report.evaluation["before"], report.evaluation["after"])
                stale += [f"trial {trial}, step call {c}: {o} {d * 1000:.0f} mm from the plan" for c, o, d in flog.stale]
                retries += len(report.loop.get("retries", []))
                replans += len(report.loop.get("replans", []))
                ok += good
                pipeline_ok += report.status == "succeeded"
                false_success += report.status == "succeeded" and not good
                errs.append(err)
                if not good or report.status != "succeeded":
                    why = report.failure.message[:200] if report.failure else "pipeline succeeded"
                    fails.append(f"trial {trial}: judged {'ok' if good else 'failed'}{_what(case)}, {metric} "
                                 f"{err * (1 if metric == 'presses' else 1000):.1f}; {report.status}: {why}")
            scale = 1.0 if metric == "presses" else 1000.0
            out[name] = {"success_rate": round(ok / max(trials, 1), 4),
                         "pipeline_succeeded_rate": round(pipeline_ok / max(trials, 1), 4),
                         "false_successes": false_success,
                         metric: _stats([e * scale for e in errs], 2), "failures": fails[:5],
                         "stale_plans": len(stale), "retries": retries, "replans": replans}
            if stale:
                out[name]["stale_examples"] = stale[:3]
            if judge is None:
                out[name]["outcomes"] = outcomes
            if name.startswith("tower"):
                out[name]["placement_within_3mm_rate"] = round(sum(e <= TOWER_PLACEMENT_M for e in errs) / max(trials, 1), 4)
    out["time_s"] = round(time.perf_counter() - t0, 2)
    out["budget"] = {"success_min": 0.95, "false_successes_max": 0, "push_success_within_m": PUSH_SUCCESS_M,
                     "place_at_success_within_m": PLACE_AT_SUCCESS_M}
    out["budget"]["tower_placement_within_m"] = TOWER_PLACEMENT_M
    out["passed"] = all(out[n]["success_rate"] >= 0.95 and out[n]["stale_plans"] == 0 and out[n]["false_successes"] == 0
                        for n in families if n in out)
    return out
