"""`semkin bench paper`: the source paper's study, reproduced in simulation with gated metrics.

For each trial (see :mod:`semkin.bench.scenarios`) the whole pipeline runs for real (perception
of the rendered RGB-D frame, the router, whole-task planning, physics, per-step verification),
and three sequential gates are scored against ground truth, which only this module reads:

- **perception**: every object the command refers to got a mark with IoU >= 0.5 against the
  simulator's segmentation and a frame within 1 cm of the true top centre (a hole: a hole mark
  within 1 cm of the true hole centre, with the right index);
- **translation** (of perception passes): the router's task instance is valid and, applied
  symbolically to the ground-truth world (each mark stands for the object it covers), reaches
  the goal;
- **execution** (of translation passes): the goal holds in the final physics state.

End to end = all three. Each trial runs in a fresh worker process seeded from (seed, family,
index), so the result does not depend on the number of workers (OMPL's random generator can be
seeded only once per process). Planning has time limits; on a heavily loaded machine a plan
can differ, which is the one source of run-to-run variation.
"""

from __future__ import annotations

import json
import logging
import math
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

from semkin.bench import goals as G
from semkin.bench.executor import Executor, LocalExecutor, run_jobs
from semkin.bench.scenarios import (
    FAMILIES,
    PAPER_FAMILIES,
    WORKSPACE_FAMILIES,
    SimView,
    Trial,
    generate,
    gt_holes,
)
from semkin.bench.stream import TrialStream
from semkin.core.errors import ConfigError, choices
from semkin.sim.builder import BUTTON_CAP_H_M

log = logging.getLogger(__name__)

PAPER: dict[str, dict[str, Any]] = {
    "open_world": {"end_to_end": (21, 30), "perception": 0.767, "translation": 0.913, "execution": 1.0},
    "pegboard": {"end_to_end": (16, 30), "perception": 0.533, "translation": 1.0, "execution": 1.0},
    "overall": {"end_to_end": (37, 60), "perception": 0.650, "translation": 0.948, "execution": 1.0},
}
IOU_MIN = 0.5
FRAME_TOL_M = 0.01


def _router(spec: dict[str, Any]) -> Any:
    from semkin.semantics import make_router

    cfg = dict(spec.get("config") or {})
    if not spec.get("marks", True):
        if spec["name"] != "openai":
            raise ConfigError("--no-marks is an ablation of the VLM router: use it with --router openai")
        cfg["marks"] = False
    return make_router(spec["name"], **cfg)


def _seed_of(trial: Trial) -> int:
    """The trial's OMPL and sensor seed (the paper's two families keep their seeds of old)."""
    fam = {"open_world": 1, "pegboard": 2}.get(trial.family)
    if fam is None:
        from semkin.bench.scenarios import FAMILY_SEED

        fam = 100 + FAMILY_SEED.get(trial.family, 0)
    return trial.seed * 1000 + trial.index * 10 + fam


class _Trace:
    """A step hook recording, during the run, which objects moved more than 5 mm at some time and
    whether the arm was at home before anything changed (the ``Home("first")`` condition)."""

    MOVED_M = 0.005

    def __init__(self, world: Any, before: dict[str, Any]) -> None:
        self.start = {k: np.asarray(v["position"], float) for k, v in before["objects"].items()}
        self.presses = {k: int(v["presses"]) for k, v in before["buttons"].items()}
        self.home_q = world.robot.named_pose("home")
        self.moved: set[str] = set()
        self.changed = False
        self.home_first = False

    def __call__(self, w: Any) -> None:
        from semkin.sim.world import AT_HOME_TOL_RAD

        for oid, p0 in self.start.items():
            if oid not in self.moved and float(np.linalg.norm(w.object_pose(oid).t - p0)) > self.MOVED_M:
                self.moved.add(oid)
        if not self.changed:
            if not self.home_first and float(np.abs(w.arm_q() - self.home_q).max()) < AT_HOME_TOL_RAD:
                self.home_first = True
            self.changed = bool(self.moved) or any(b.presses != self.presses.get(b.id, 0) for b in w.buttons.values())


#: ``--views``: ``family`` (the workspace scan for :data:`WORKSPACE_FAMILIES`, the observe view for
#: the others), or one setting for every trial (``1``, ``auto``, a grid size: ``semkin.app.scan``).
VIEWS_DEFAULT = "family"


def views_for(family: str, views: int | str = VIEWS_DEFAULT) -> int | str:
    """The scan setting a trial of ``family`` observes with (see :data:`VIEWS_DEFAULT`)."""
    if views == VIEWS_DEFAULT:
        return "auto" if family in WORKSPACE_FAMILIES else 1
    from semkin.app.scan import parse_views

    return parse_views(views)


class _TruthCamera:
    """Ground truth of the frames the pipeline sees (evaluation only; the pipeline never reads it):
    wraps the wrist camera's ``_observe`` and keeps each frame's segmentation, by frame time, for
    the first ``frames`` frames (the first scan, which the perception gate scores)."""

    def __init__(self, camera: Any, frames: int) -> None:
        self.frames = frames
        self.segmentation: dict[float, tuple[np.ndarray, list[str]]] = {}
        inner = camera._observe

        def observe() -> Any:
            obs = inner()
            if len(self.segmentation) < self.frames:
                self.segmentation[float(obs.time_s)] = camera.world.segmentation(camera.camera)
            return obs

        camera._observe = observe


def run_trial(trial: Trial, router_spec: dict[str, Any], sensor: str | dict[str, Any] = "ideal",
              record_dir: Path | None = None, pictures_dir: Path | None = None,
              views: int | str = 1) -> dict[str, Any]:
    """Run one trial end to end (the wrist camera through ``sensor``, seeded per trial, observing
    with ``views``: 1, the observe view, or a workspace scan); return its JSON record (gates,
    failure category, timings). A pure function of its arguments: it runs the same in any
    executor. With ``record_dir``, a trial that does not pass end to end also leaves its ROS 2
    record there (``<family>_<index>.mcap``); with ``pictures_dir``, its pictures
    (``<family>_<index>/``: ``som.png``, ``after.png``, ``stage_tree.txt``, ``plan.yaml``)."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    from semkin.app.orchestrator import Orchestrator, RunOptions
    from semkin.app.scan import ScanConfig
    from semkin.execution.sim import SimBackend, SimCamera
    from semkin.motion import seed_ompl
    from semkin.sim.world import SimWorld

    seed_ompl(_seed_of(trial))
    t0 = time.perf_counter()
    spec = trial.spec()
    from semkin.sim.sensor import sensor_config

    world = SimWorld(spec, sensor=sensor_config(sensor, seed=_seed_of(trial)))
    report = orch = None  # set once the pipeline has run (a crash before leaves no record to write)
    after_rgb = None
    rec: dict[str, Any] = {"family": trial.family, "index": trial.index, "seed": trial.seed, "command": trial.command,
                           "source": trial.source, "tags": trial.tags, "referred": trial.referred,
                           "goal": trial.goal_dicts(), "views": views}
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(0.5)  # let objects settle before the robot looks
        seg, ids = world.segmentation()  # ground truth of the frame the pipeline is about to see
        before = world.world_state()
        support_before = {o: world.resting_on(o) for o in before["objects"]}
        trace = _Trace(world, before)
        world.add_step_hook(trace, 0.05)
        joints = None
        if record_dir is not None:
            from semkin.app.records import JOINT_LOG_DT_S, JointLog

            log_ = joints = JointLog()
            world.add_step_hook(lambda w: log_.add(w.time, w.arm_q(), w.arm_qd(), w.gripper_opening()), JOINT_LOG_DT_S)
        backend, camera = SimBackend(world), SimCamera(world)
        orch = Orchestrator(backend, camera, _router(router_spec),
                            options=RunOptions(scan=ScanConfig(views=views)))  # type: ignore[arg-type]
        plan = orch.scanner.plan
        truth = _TruthCamera(camera, frames=len(plan.views)) if not plan.single else None
        with backend, camera:
            report = orch.run(trial.command)
        world.flush_events()
        after = world.world_state()
        support_after = {o: world.resting_on(o) for o in after["objects"]}
        scene = orch.artifacts.first
        rec["status"] = report.status
        rec["pipeline_failure"] = report.failure.model_dump() if report.failure else None
        rec["plan"] = report.plan
        rec["timings_ms"] = report.timings_ms
        # Gate 1: perception.
        mapping, why = _perception_gate(trial, spec, before, scene, _sightings(scene, seg, ids, truth))
        rec["perception"] = why is None
        rec["perception_why"] = why
        # Gate 2: translation (symbolic, on ground truth).
        if rec["perception"]:
            why = _translation_gate(trial, spec, before, report, scene, mapping)
            rec["translation"] = why is None
            rec["translation_why"] = why
        # Gate 3: execution (physics): the goal, then the bystanders, on the final state.
        view = SimView(spec, before, after, world.events, support_before, support_after, trace.moved, trace.home_first)
        goal_why = G.check(trial.goal, view, strict=False)
        by_why = G.bystanders(trial.goal, view).why(view)
        rec["goal_met"] = goal_why is None  # in the final state, whatever the gates before said
        rec["bystander_why"] = by_why
        if rec.get("translation"):
            why = goal_why or by_why
            rec["execution"] = why is None
            rec["execution_why"] = why
            if why is not None and report.failure is not None:
                rec["execution_why"] = f"{why} (pipeline: {report.failure.gate}: {report.failure.message})"
        # Gate 4: the pipeline itself must report success (a goal met by chance does not count).
        rec["pipeline_ok"] = report.status == "succeeded"
        if pictures_dir is not None and not (rec.get("execution") and rec["pipeline_ok"]):
            after_rgb = world.render_rgb("overview")
    except Exception as e:  # a crash is a failure of the trial, recorded with its category
        log.exception("trial crashed")
        rec["crash"] = f"{type(e).__name__}: {e}"
    finally:
        world.close()
    _finish(rec)
    if record_dir is not None and not rec["end_to_end"] and report is not None and orch is not None:
        from semkin.app.records import write_record

        try:
            path = write_record(Path(record_dir) / f"{trial.family}_{trial.index}.mcap", report, orch.artifacts,
                                orch.robot, joints)
            rec["record"] = path.name
        except Exception as e:  # the trial's figures stand even when its record cannot be written
            log.exception("writing the trial's record failed")
            rec["record_error"] = f"{type(e).__name__}: {e}"
    if pictures_dir is not None and not rec["end_to_end"]:
        try:
            rec["pictures"] = _write_pictures(Path(pictures_dir) / f"{trial.family}_{trial.index}", report, orch, after_rgb)
        except Exception as e:  # the trial's figures stand even when its pictures cannot be written
            log.exception("writing the trial's pictures failed")
            rec["pictures_error"] = f"{type(e).__name__}: {e}"
    rec["wall_s"] = round(time.perf_counter() - t0, 2)
    return rec


def _write_pictures(out: Path, report: Any, orch: Any, after_rgb: np.ndarray | None) -> str:
    """A failed trial's pictures: the Set-of-Mark image the router saw, the last SoM image (after a
    re-observation) or the overview camera's final frame, the stage tree and the task instance."""
    import yaml

    from semkin.sim.render_files import write_png

    out.mkdir(parents=True, exist_ok=True)
    art = orch.artifacts if orch is not None else None
    if art is not None and art.first is not None:
        write_png(out / "som.png", art.first.som_image)
    if art is not None and art.last is not None:
        write_png(out / "after_som.png", art.last.som_image)
    if after_rgb is not None:
        write_png(out / "after.png", after_rgb)
    if report is not None:
        tree = (report.planning or {}).get("stage_tree")
        if tree:
            (out / "stage_tree.txt").write_text(tree + "\n")
        if report.plan is not None:
            (out / "plan.yaml").write_text(yaml.safe_dump(report.plan, sort_keys=False))
    return f"{out.parent.name}/{out.name}"


def _finish(rec: dict[str, Any]) -> None:
    """Score a trial's record: end to end needs every gate and the pipeline's own ``succeeded``."""
    rec["end_to_end"] = bool(rec.get("perception") and rec.get("translation") and rec.get("execution")
                             and rec.get("pipeline_ok"))
    rec["category"] = _category(rec)


def _category(rec: dict[str, Any]) -> str:
    """The first gate a trial failed: crash, perception, translation, execution (``bystander`` when
    the goal held but an object the command did not name moved or tipped), pipeline (every gate
    passed but the pipeline did not report ``succeeded``), or passed."""
    if rec.get("crash"):
        return "crash"
    for gate in ("perception", "translation", "execution"):
        if not rec.get(gate):
            if gate == "execution" and rec.get("goal_met") and rec.get("bystander_why"):
                return "bystander"
            return gate
    if not rec.get("pipeline_ok"):
        return "pipeline"
    return "passed"


Sighting = tuple[int, np.ndarray, np.ndarray, list[str]]


def _sightings(scene: Any, seg: np.ndarray, ids: list[str], truth: _TruthCamera | None) -> list[Sighting]:
    """Each object mark's masks with the ground truth of the frame each was seen in, as (mark id,
    mask, segmentation, segmentation ids): one view: the marks on the observed frame (``seg``); a
    fused scan: every sighting of each fused mark (``scene.sources``) on its view's frame."""
    if scene is None:
        return []
    if truth is None or not scene.views:
        return [(m.id, m.mask, seg, ids) for m in scene.marks if m.shape != "hole"]
    out: list[Sighting] = []
    for m in scene.marks:
        if m.shape == "hole":
            continue
        for v, vid in scene.sources.get(m.id, ()):
            view = scene.views[v]
            gt = truth.segmentation.get(float(view.observation.time_s))
            if gt is not None:
                out.append((m.id, view.mark(vid).mask, *gt))
    return out


def _perception_gate(trial: Trial, spec: Any, before: dict[str, Any], scene: Any,
                     sightings: list[Sighting]) -> tuple[dict[int, str], str | None]:
    """Marks matched to ground truth (mark id -> object id, or '<board>#<index>' for holes), from the
    state the pipeline observed (``before``): an object's mark is the one with the best IoU over
    its sightings (:func:`_sightings`), at least ``IOU_MIN``."""
    from semkin.core.se3 import SE3

    before_pose = {k: SE3.from_quat(v["position"], v["quaternion"]) for k, v in before["objects"].items()}
    if scene is None:
        return {}, "no perception result"
    mapping: dict[int, str] = {}
    best_iou: dict[str, tuple[float, int]] = {}
    for mid, mask, seg, ids in sightings:
        labels, counts = np.unique(seg[mask], return_counts=True)
        for k, c in zip(labels, counts, strict=True):
            if k == 0:
                continue
            oid = ids[k - 1]
            inter = int(c)
            union = int(mask.sum() + (seg == k).sum() - inter)
            iou = inter / max(union, 1)
            if iou > best_iou.get(oid, (0.0, -1))[0]:
                best_iou[oid] = (iou, mid)
    for oid, (iou, mid) in best_iou.items():
        if iou >= IOU_MIN:
            mapping[mid] = oid
    holes = gt_holes(spec)
    # Perception numbers holes in the image frame (a circle from the hole nearest image-up): a hole
    # mark matches the true hole at its place whose image-frame index it gives.
    from semkin.sim.builder import image_hole_indices

    in_image = {o.id: image_hole_indices(o) for o in spec.objects if o.kind == "pegboard"}
    for m in scene.marks:
        if m.shape != "hole":
            continue
        key, d = min(((k, math.hypot(m.position[0] - v[2][0], m.position[1] - v[2][1])) for k, v in holes.items()),
                     key=lambda kv: kv[1], default=(None, 1.0))
        if key is not None and d <= FRAME_TOL_M and in_image[holes[key][0]].get(holes[key][1]) == tuple(m.index or ()):
            mapping[m.id] = key
    by_object = {v: k for k, v in mapping.items()}
    for ref in trial.referred:
        if "#" in ref:
            if ref not in by_object:
                _b, idx, xy, _top = holes[ref]
                return mapping, f"hole {list(idx)} of {_b!r} got no mark within {FRAME_TOL_M * 100:.0f} cm with its index"
            continue
        if ref not in by_object:
            iou = best_iou.get(ref, (0.0, -1))[0]
            return mapping, f"{ref!r} ({spec.object(ref).kind}) got no mark with IoU >= {IOU_MIN} (best {iou:.2f})"
        m = scene.mark(by_object[ref])
        o = spec.object(ref)
        # A button's mark sits on its cap, which stands BUTTON_CAP_H_M above the base.
        cap = BUTTON_CAP_H_M if o.kind == "button" else 0.0
        top = before_pose[ref].apply([0.0, 0.0, o.extents[2] + cap])
        err = float(np.linalg.norm(m.position - top))
        if err > FRAME_TOL_M:
            return mapping, f"{ref!r}: mark {m.id}'s frame is {err * 100:.1f} cm from the true top centre"
    return mapping, None


#: Scene kinds -> the shape names the symbolic world (and the primitives' effects) use: the shape
#: class perception is to give them (a mesh object is the generic ``object``).
KIND_SHAPE = {"pegboard": "board", "mesh": "object"}


class GroundTruthWorld:
    """The ground-truth world as a symbolic world: each mark the perception gate matched stands for
    the object (or hole) it covers, with that object's true kind, size, position and filled state.
    A plan is applied with the primitives' own effects (the registry), so the check is the same
    one routers are scored with; this class then answers the goal conditions
    (:class:`semkin.bench.goals.GoalView`)."""

    def __init__(self, spec: Any, before: dict[str, Any], mapping: dict[int, str], library: Any = None) -> None:
        from semkin.bench.scenarios import all_objects, gt_holes
        from semkin.library import SymbolicWorld, SymObject
        from semkin.sim.scene_file import seated_peg_id

        self.mapping = mapping
        self.library = library
        self.by_key = {v: k for k, v in mapping.items()}
        self.initial_filled = {b: {tuple(h) if isinstance(h, list) else (h,) for h in v["filled"]}
                               for b, v in before["pegboards"].items()}
        self.initial_presses = {b: int(v["presses"]) for b, v in before["buttons"].items()}
        objs = {o.id: o for o in all_objects(spec)}
        self._kinds = {k: o.kind for k, o in objs.items()}
        #: Seated pegs (their scene ids) -> (board, hole): picking one empties its hole, even when
        #: perception gave the hole no mark of its own.
        self._seated = {seated_peg_id(b, idx): (b, idx) for b, filled in self.initial_filled.items() for idx in filled}
        holes = gt_holes(spec)
        sym: dict[int, SymObject] = {}
        for mid, key in mapping.items():
            if key in holes:
                board, idx, xy, top = holes[key]
                size = spec.object(board).hole_size
                sym[mid] = SymObject(mid, "hole", "black", np.array([xy[0], xy[1], top]), (size, size, 0.0),
                                     board=self.by_key.get(board), index=idx, filled=idx in self.initial_filled[board])
                continue
            o = objs[key]
            pos = np.asarray(before["objects"][key]["position"], float) + [0.0, 0.0, o.extents[2]]
            color = o.color if isinstance(o.color, str) else "rgb"
            sym[mid] = SymObject(mid, KIND_SHAPE.get(o.kind, o.kind), color, pos, o.extents)
        self.world = SymbolicWorld.of(sym)
        self.world.at_home = bool(before["robot"]["at_home"])
        self._initial_support = dict(self.world.support)

    def apply(self, steps: list[dict[str, Any]]) -> str | None:
        """Apply the plan's steps; the reason when one cannot be applied."""
        from semkin.library import SymbolicError
        from semkin.semantics import TaskInstance

        try:
            self.world = self.world.apply(TaskInstance.model_validate({"status": "ok", "steps": steps}).steps, self.library)
        except SymbolicError as e:
            return str(e)
        return None

    # --- GoalView ----------------------------------------------------------------------------------
    def objects(self) -> list[str]:
        return [k for k in self.by_key if "#" not in k]

    def kind(self, obj: str) -> str:
        return self._kinds[obj]

    def presses(self, button: str) -> int:
        mid = self.by_key.get(button)
        return self.initial_presses.get(button, 0) + (self.world.presses.get(mid, 0) if mid is not None else 0)

    def presses_at_start(self, button: str) -> int:
        return self.initial_presses.get(button, 0)

    def on(self, obj: str, target: str) -> bool:
        o, t = self.by_key.get(obj), self.by_key.get(target)
        return o is not None and t is not None and self.world.support.get(o) == t

    def displacement(self, obj: str) -> np.ndarray:
        mid = self.by_key.get(obj)
        if mid is None:
            return np.zeros(2)
        return (self.world.objects[mid].position - self.world.start[mid])[:2]

    def tilt_rad(self, obj: str) -> float:
        return 0.0  # the symbolic world does not tip things over

    def moved_ever(self, obj: str) -> bool:
        mid = self.by_key.get(obj)
        return mid is not None and any(e.object == mid for e in self.world.events)

    def filled(self, board: str) -> set[tuple[int, ...]]:
        out = set(self.initial_filled.get(board, set()))
        for key, mid in self.by_key.items():
            h = self.world.objects.get(mid)
            if h is not None and h.shape == "hole" and key.split("#")[0] == board:
                idx = tuple(h.index or ())
                (out.add if h.filled else out.discard)(idx)
            elif key in self._seated and self._seated[key][0] == board and self.moved_ever(key):
                out.discard(self._seated[key][1])  # a seated peg taken out empties its hole
        return out

    def filled_at_start(self, board: str) -> set[tuple[int, ...]]:
        return set(self.initial_filled.get(board, set()))

    def insert_order(self, board: str) -> list[tuple[int, ...]]:
        order = []
        for e in self.world.events:
            t = self.world.objects.get(e.target) if e.kind == "place" and e.target is not None else None
            if t is not None and t.shape == "hole" and self.mapping[t.id].split("#")[0] == board:
                order.append(tuple(t.index or ()))
        return order

    def occupant(self, board: str, hole: tuple[int, ...]) -> str | None:
        h = self.by_key.get(G.hole_key(board, hole))
        if h is None:
            return None
        return next((self.mapping[o] for o, s in self.world.support.items() if s == h), None)

    def at_home(self) -> bool:
        return self.world.at_home

    def home_first(self) -> bool:
        return bool(self.world.events) and self.world.events[0].kind == "home"

    # --- positions and supports ----------------------------------------------------------------------
    def position(self, obj: str) -> np.ndarray:
        """Where ``obj`` is now (world xy of its top centre, m)."""
        return np.asarray(self.world.objects[self.by_key[obj]].position[:2], float)

    def start_position(self, obj: str) -> np.ndarray:
        """Where ``obj`` was before the plan (world xy, m)."""
        return np.asarray(self.world.start[self.by_key[obj]][:2], float)

    def resting_on(self, obj: str) -> str | None:
        """What ``obj`` rests on now (an object id, ``'<board>#<index>'`` for a hole; None: the table)."""
        s = self.world.support.get(self.by_key[obj])
        return None if s is None else self.mapping.get(s)

    def initial_support(self, obj: str) -> str | None:
        """What ``obj`` rested on before the plan."""
        s = self._initial_support.get(self.by_key[obj])
        return None if s is None else self.mapping.get(s)


def _translation_gate(trial: Trial, spec: Any, before: dict[str, Any], report: Any, scene: Any,
                      mapping: dict[int, str]) -> str | None:
    if report.plan is None:
        f = report.failure
        return f"no task instance ({f.gate}: {f.message})" if f else "no task instance"
    if report.failure is not None and report.failure.gate == "translation":
        return report.failure.message
    if report.plan.get("status") != "ok":
        return f"router answered {report.plan.get('status')}: {report.plan.get('reason')}"
    world = GroundTruthWorld(spec, before, mapping)
    why = world.apply(report.plan["steps"])
    if why:
        return why
    for g in trial.goal:  # a condition naming an object perception did not match cannot hold
        missing = [n for n in g.names() if n not in world.by_key]
        if missing:
            return f"the goal names {missing}, which no mark stands for"
    why = G.check(trial.goal, world)
    return None if why is None else f"the plan, applied to ground truth, misses the goal: {why}"


# --- the study ---------------------------------------------------------------------------------


def trial_id(trial: Trial) -> str:
    """A trial's key in trials.jsonl (and for ``--resume``): ``family/seed/index``."""
    return f"{trial.family}/{trial.seed}/{trial.index}"


COMMANDS = ("template", "corpus")


def parse_families(text: str) -> tuple[str, ...]:
    """``paper`` (the paper's two), ``all``, ``wide`` (all but the paper's two) or a comma list."""
    if text == "paper":
        return PAPER_FAMILIES
    if text == "all":
        return FAMILIES
    if text == "wide":
        return tuple(f for f in FAMILIES if f not in PAPER_FAMILIES)
    names = tuple(f.strip() for f in text.split(",") if f.strip())
    bad = [f for f in names if f not in FAMILIES]
    if bad or not names:
        raise ConfigError(f"--families: unknown families {bad or [text]}; valid: paper, all, wide, or a comma list "
                          f"of {choices(FAMILIES)}")
    return names


def make_trials(seed: int, trials: int, families: tuple[str, ...], commands: str = "template") -> list[Trial]:
    """``trials`` per family; with ``commands='corpus'`` the wording (and its scene and goal) comes
    from the dev corpus where an entry matches the family (:func:`semkin.bench.scenarios.corpus_trial`)."""
    bad = [f for f in families if f not in FAMILIES]
    if bad:
        raise ConfigError(f"unknown scenario families {bad}; families: {choices(FAMILIES)}")
    if commands not in COMMANDS:
        raise ConfigError(f"unknown --commands {commands!r}; valid: {choices(COMMANDS)}")
    if commands == "corpus":
        from semkin.bench.scenarios import corpus_trial

        return [corpus_trial(f, i, seed) or generate(f, i, seed) for f in families for i in range(trials)]
    return [generate(f, i, seed) for f in families for i in range(trials)]


def run_paper(seed: int = 0, trials: int = 30, workers: int = 2, router: str = "rules", router_config: dict[str, Any] | None = None,
              marks: bool = True, out: Path | None = None, families: tuple[str, ...] = PAPER_FAMILIES,
              progress: Any = None, sensor: str = "ideal", record: bool = False, executor: Executor | None = None,
              resume: bool = False, commands: str = "template", views: int | str = VIEWS_DEFAULT) -> dict[str, Any]:
    """Generate ``trials`` per family, run them on ``executor`` (default: ``workers`` local processes),
    score, and write the outputs (trials.jsonl streamed as trials finish; ``resume``: skip the trials
    already in it). ``views``: how each trial observes (:func:`views_for`). ``record``: failed trials also write a ROS 2 record (MCAP) under ``out/records/``;
    with ``out``, failed trials keep their pictures under ``out/failed/``."""
    t0 = time.perf_counter()
    all_trials = make_trials(seed, trials, families, commands)
    trial_views = {f: views_for(f, views) for f in families}  # a bad --views fails before any trial runs
    spec = {"name": router, "config": router_config or {}, "marks": marks}
    if not marks and router != "openai":
        raise ConfigError("--no-marks is an ablation of the VLM router: use it with --router openai")
    if record and out is None:
        raise ConfigError("bench paper --record needs --out (the records go to OUT/records/)")
    if resume and out is None:
        raise ConfigError("bench paper --resume needs --out (it reads OUT/trials.jsonl)")
    record_dir = pictures_dir = None
    if out is not None:
        pictures_dir = out / "failed"
        if record:
            record_dir = out / "records"
            record_dir.mkdir(parents=True, exist_ok=True)
    executor = executor or LocalExecutor(max(1, workers))
    # The options that change a record: resuming with others is refused (see semkin.bench.stream).
    options = {"bench": "paper", "seed": seed, "router": spec, "sensor": sensor, "record": record,
               "commands": commands, "families": list(families), "trials_per_family": trials, "views": str(views)}
    jobs = [(trial_id(t), (t, spec, sensor, record_dir, pictures_dir, trial_views[t.family])) for t in all_trials]
    stream = TrialStream(out, options, resume=resume, default=_default) if out is not None else None
    try:
        by_id = run_jobs(run_trial, jobs, executor, stream, progress)
    finally:
        if stream is not None:
            stream.close()
    records = [by_id[k] for k, _ in jobs]
    summary = summarize(records, families)
    result = {"bench": "paper", "seed": seed, "trials_per_family": trials, "workers": executor.workers, "router": router,
              "marks": marks, "sensor": sensor, "commands": commands, "families": list(families), "views": str(views),
              **executor.info(),
              "resumed": stream.resumed if stream else 0, "wall_s": round(time.perf_counter() - t0, 1), **summary}
    if out is not None and stream is not None:
        stream.finish([k for k, _ in jobs])
        write_outputs(out, result, records, trials_file=False)
        result["out"] = str(out)
    return result


#: z for a two-sided 95 % interval.
Z95 = 1.959964


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float] | None:
    """The Wilson score interval of ``k`` successes in ``n`` trials (95 % by default)."""
    if n <= 0:
        return None
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return round(max(0.0, c - h), 4), round(min(1.0, c + h), 4)


def summarize(records: list[dict[str, Any]], families: tuple[str, ...] = PAPER_FAMILIES) -> dict[str, Any]:
    """Per family and overall: each gate's pass rate (of the gate before), end to end with its 95 %
    Wilson interval, and the failure categories."""
    table: dict[str, Any] = {}
    groups = {f: [r for r in records if r["family"] == f] for f in families}
    groups["overall"] = list(records)
    for name, rs in groups.items():
        n = len(rs)
        p = [r for r in rs if r.get("perception")]
        t = [r for r in p if r.get("translation")]
        e = [r for r in t if r.get("execution")]
        ok = [r for r in e if r.get("pipeline_ok")]
        cats: dict[str, int] = {}
        for r in rs:
            cats[r["category"]] = cats.get(r["category"], 0) + 1
        table[name] = {
            "trials": n,
            "end_to_end": _rate(len(ok), n), "end_to_end_count": f"{len(ok)}/{n}",
            "end_to_end_ci95": wilson(len(ok), n),
            "perception": _rate(len(p), n), "perception_count": f"{len(p)}/{n}",
            "translation": _rate(len(t), len(p)), "translation_count": f"{len(t)}/{len(p)}",
            "execution": _rate(len(e), len(t)), "execution_count": f"{len(e)}/{len(t)}",
            "pipeline_reported_success": _rate(len(ok), len(e)), "pipeline_count": f"{len(ok)}/{len(e)}",
            "goal_met_in_sim": _rate(sum(bool(r.get("goal_met")) for r in rs), n),
            "failures": cats,
            "median_trial_s": round(float(np.median([r["wall_s"] for r in rs])), 2) if rs else None,
        }
    return {"table": table, "paper": PAPER}


def _rate(a: int, b: int) -> float | None:
    return round(a / b, 4) if b else None


def write_outputs(out: Path, result: dict[str, Any], records: list[dict[str, Any]], trials_file: bool = True) -> None:
    """summary.json, report.md, gates.png and (``trials_file``; run_paper streams it instead) trials.jsonl."""
    out.mkdir(parents=True, exist_ok=True)
    if trials_file:
        with (out / "trials.jsonl").open("w") as f:
            for r in records:
                f.write(json.dumps(r, default=_default) + "\n")
    (out / "summary.json").write_text(json.dumps(result, indent=2, default=_default))
    (out / "report.md").write_text(markdown_report(result, records))
    chart(out / "gates.png", result)
    if set(result.get("families", PAPER_FAMILIES)) - set(PAPER_FAMILIES):
        _family_chart(out / "families.png", result)


def _default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray | set | tuple):
        return list(o.tolist() if isinstance(o, np.ndarray) else o)
    raise TypeError(type(o).__name__)


def _pct(v: float | None) -> str:
    return "n/a" if v is None else f"{100 * v:.1f}%"


def _ci(row: dict[str, Any]) -> str:
    ci = row.get("end_to_end_ci95")
    return "" if not ci else f"[{100 * ci[0]:.0f}, {100 * ci[1]:.0f}]"


def markdown_report(result: dict[str, Any], records: list[dict[str, Any]]) -> str:
    lines = [f"# semkin paper study (seed {result['seed']}, {result['trials_per_family']} trials per scenario, "
             f"router {result['router']}{'' if result['marks'] else ', no marks'})", "",
             "| family | end to end [95% CI] | perception | translation (of perception passes) | "
             "execution (of translation passes) | pipeline reported success |",
             "|---|---|---|---|---|---|"]
    names = {"open_world": "open-world sequential manipulation", "pegboard": "dense spatial reasoning (pegboards)",
             "overall": "overall"}
    for k, row in result["table"].items():
        lines.append(f"| {names.get(k, k)} | {_pct(row['end_to_end'])} ({row['end_to_end_count']}) {_ci(row)} | "
                     f"{_pct(row['perception'])} ({row['perception_count']}) | {_pct(row['translation'])} "
                     f"({row['translation_count']}) | {_pct(row['execution'])} ({row['execution_count']}) | "
                     f"{_pct(row['pipeline_reported_success'])} ({row['pipeline_count']}) |")
    lines += ["", "The paper (60 real trials):", "",
              "| scenario | end to end | perception | translation | execution |", "|---|---|---|---|---|"]
    for k, row in PAPER.items():
        a, b = row["end_to_end"]
        lines.append(f"| {names[k]} | {100 * a / b:.1f}% ({a}/{b}) | {_pct(row['perception'])} | "
                     f"{_pct(row['translation'])} | {_pct(row['execution'])} |")
    lines += ["", f"Wall time {result['wall_s']} s with {result['workers']} workers.", "", "## Failures", ""]
    failed = [r for r in records if not r["end_to_end"]]
    if not failed:
        lines.append("None.")
    for r in failed:
        cat = r["category"]
        why = r.get("crash") or r.get(f"{'execution' if cat == 'bystander' else cat}_why") or ""
        if cat == "pipeline" and r.get("pipeline_failure"):
            f = r["pipeline_failure"]
            why = f"the pipeline reported {r.get('status')} ({f.get('gate')}: {f.get('message')}) though the goal holds"
        pics = f" (pictures: `failed/{r['pictures'].split('/')[-1]}/`)" if r.get("pictures") else ""
        lines.append(f"- **{r['family']} {r['index']}** ({cat}): `{r['command']}`: {why}{pics}")
    return "\n".join(lines) + "\n"


def chart(path: Path, result: dict[str, Any]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gates = ["end_to_end", "perception", "translation", "execution"]
    scen = [k for k in ("open_world", "pegboard", "overall") if k in result["table"]]
    if len(scen) < 2:  # the wider families: one panel of end to end per family
        _family_chart(path, result)
        return
    fig, axes = plt.subplots(1, len(scen), figsize=(4.2 * len(scen), 3.8), sharey=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    for ax, s in zip(axes, scen, strict=True):
        ours = [result["table"][s][g] or 0.0 for g in gates]
        p = PAPER[s]
        theirs = [p["end_to_end"][0] / p["end_to_end"][1], p["perception"], p["translation"], p["execution"]]
        x = np.arange(len(gates))
        ax.bar(x - 0.2, theirs, 0.4, label="paper", color="#b0b0b0")
        ax.bar(x + 0.2, ours, 0.4, label="semkin", color="#2a7ab9")
        for xi, v in zip(x, ours, strict=True):
            ax.text(xi + 0.2, v + 0.01, f"{100 * v:.0f}", ha="center", fontsize=8)
        ax.set_xticks(x, ["end to end", "perception", "translation", "execution"], rotation=20, fontsize=8)
        ax.set_title(s.replace("_", " "))
        ax.set_ylim(0, 1.1)
    axes[0].set_ylabel("pass rate")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _family_chart(path: Path, result: dict[str, Any]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(result["table"])
    v = [result["table"][k]["end_to_end"] or 0.0 for k in names]
    lo = [v[i] - (result["table"][k]["end_to_end_ci95"] or (0, 0))[0] for i, k in enumerate(names)]
    hi = [(result["table"][k]["end_to_end_ci95"] or (0, 0))[1] - v[i] for i, k in enumerate(names)]
    fig, ax = plt.subplots(figsize=(max(6.0, 0.55 * len(names)), 3.8), constrained_layout=True)
    ax.bar(range(len(names)), v, yerr=[lo, hi], color="#2a7ab9", capsize=3)
    ax.set_xticks(range(len(names)), names, rotation=45, ha="right", fontsize=8)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("end to end (95% Wilson)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
