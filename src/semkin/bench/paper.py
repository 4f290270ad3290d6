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
import multiprocessing as mp
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

import numpy as np

from semkin.bench.scenarios import (
    FAMILIES,
    SimView,
    Trial,
    generate,
    goal_holds,
    gt_holes,
    initial_filled,
)
from semkin.core.errors import ConfigError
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


def run_trial(trial: Trial, router_spec: dict[str, Any], sensor: str = "ideal",
              record_dir: Path | None = None) -> dict[str, Any]:
    """Run one trial end to end (the wrist camera through ``sensor``, seeded per trial); return its
    JSON record (gates, failure category, timings). With ``record_dir``, a trial that does not pass
    end to end also leaves its ROS 2 record there (``<family>_<index>.mcap``)."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    from semkin.app.orchestrator import Orchestrator, RunOptions
    from semkin.app.scan import ScanConfig
    from semkin.execution.sim import SimBackend, SimCamera
    from semkin.motion import seed_ompl
    from semkin.sim.world import SimWorld

    seed_ompl(trial.seed * 1000 + trial.index * 10 + (1 if trial.family == "open_world" else 2))
    t0 = time.perf_counter()
    spec = trial.spec()
    from semkin.sim.sensor import sensor_config

    sensor_seed = trial.seed * 1000 + trial.index * 10 + (1 if trial.family == "open_world" else 2)
    world = SimWorld(spec, sensor=sensor_config(sensor, seed=sensor_seed))
    report = orch = None  # set once the pipeline has run (a crash before leaves no record to write)
    rec: dict[str, Any] = {"family": trial.family, "index": trial.index, "seed": trial.seed, "command": trial.command,
                           "tags": trial.tags, "referred": trial.referred, "goal": trial.goal}
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(0.5)  # let objects settle before the robot looks
        seg, ids = world.segmentation()  # ground truth of the frame the pipeline is about to see
        before = world.world_state()
        joints = None
        if record_dir is not None:
            from semkin.app.records import JOINT_LOG_DT_S, JointLog

            log_ = joints = JointLog()
            world.add_step_hook(lambda w: log_.add(w.time, w.arm_q(), w.arm_qd(), w.gripper_opening()), JOINT_LOG_DT_S)
        backend, camera = SimBackend(world), SimCamera(world)
        # The study's scenes lie in the observe view and its perception gate scores that frame: one view.
        orch = Orchestrator(backend, camera, _router(router_spec), options=RunOptions(scan=ScanConfig(views=1)))
        with backend, camera:
            report = orch.run(trial.command)
        world.flush_events()
        after = world.world_state()
        scene = orch.artifacts.first
        rec["status"] = report.status
        rec["pipeline_failure"] = report.failure.model_dump() if report.failure else None
        rec["plan"] = report.plan
        rec["timings_ms"] = report.timings_ms
        # Gate 1: perception.
        mapping, why = _perception_gate(trial, spec, before, scene, seg, ids)
        rec["perception"] = why is None
        rec["perception_why"] = why
        # Gate 2: translation (symbolic, on ground truth).
        if rec["perception"]:
            why = _translation_gate(trial, spec, before, report, scene, mapping)
            rec["translation"] = why is None
            rec["translation_why"] = why
        # Gate 3: execution (physics).
        if rec.get("translation"):
            why = goal_holds(trial.goal, initial_filled(spec), SimView(spec, before, after, world.events))
            rec["execution"] = why is None
            rec["execution_why"] = why
            if why is not None and report.failure is not None:
                rec["execution_why"] = f"{why} (pipeline: {report.failure.gate}: {report.failure.message})"
    except Exception as e:  # a crash is a failure of the trial, recorded with its category
        log.exception("trial crashed")
        rec["crash"] = f"{type(e).__name__}: {e}"
    finally:
        world.close()
    rec["end_to_end"] = bool(rec.get("perception") and rec.get("translation") and rec.get("execution"))
    rec["category"] = _category(rec)
    if record_dir is not None and not rec["end_to_end"] and report is not None and orch is not None:
        from semkin.app.records import write_record

        try:
            path = write_record(Path(record_dir) / f"{trial.family}_{trial.index}.mcap", report, orch.artifacts,
                                orch.robot, joints)
            rec["record"] = path.name
        except Exception as e:  # the trial's figures stand even when its record cannot be written
            log.exception("writing the trial's record failed")
            rec["record_error"] = f"{type(e).__name__}: {e}"
    rec["wall_s"] = round(time.perf_counter() - t0, 2)
    return rec


def _category(rec: dict[str, Any]) -> str:
    if rec.get("crash"):
        return "crash"
    for gate in ("perception", "translation", "execution"):
        if not rec.get(gate):
            return gate
    return "passed"


def _perception_gate(trial: Trial, spec: Any, before: dict[str, Any], scene: Any, seg: np.ndarray,
                     ids: list[str]) -> tuple[dict[int, str], str | None]:
    """Marks matched to ground truth (mark id -> object id, or '<board>#<index>' for holes), from the
    state the pipeline observed (``before``)."""
    from semkin.core.se3 import SE3

    before_pose = {k: SE3.from_quat(v["position"], v["quaternion"]) for k, v in before["objects"].items()}
    if scene is None:
        return {}, "no perception result"
    mapping: dict[int, str] = {}
    best_iou: dict[str, tuple[float, int]] = {}
    for m in scene.marks:
        if m.shape == "hole":
            continue
        labels, counts = np.unique(seg[m.mask], return_counts=True)
        for k, c in zip(labels, counts, strict=True):
            if k == 0:
                continue
            oid = ids[k - 1]
            inter = int(c)
            union = int(m.mask.sum() + (seg == k).sum() - inter)
            iou = inter / max(union, 1)
            if iou > best_iou.get(oid, (0.0, -1))[0]:
                best_iou[oid] = (iou, m.id)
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


#: Scene kinds -> the shape names the symbolic world (and the primitives' effects) use.
KIND_SHAPE = {"pegboard": "board"}


class GroundTruthWorld:
    """The ground-truth world as a symbolic world: each mark the perception gate matched stands for
    the object (or hole) it covers, with that object's true kind, size, position and filled state.
    A plan is applied with the primitives' own effects (the registry), so the check is the same
    one routers are scored with; this class then answers the goal conditions (``WorldView``)."""

    def __init__(self, spec: Any, before: dict[str, Any], mapping: dict[int, str], library: Any = None) -> None:
        from semkin.bench.scenarios import all_objects, gt_holes
        from semkin.library import SymbolicWorld, SymObject

        self.mapping = mapping
        self.library = library
        self.by_key = {v: k for k, v in mapping.items()}
        self.initial_filled = {b: {tuple(h) if isinstance(h, list) else (h,) for h in v["filled"]}
                               for b, v in before["pegboards"].items()}
        self.initial_presses = {b: int(v["presses"]) for b, v in before["buttons"].items()}
        objs = {o.id: o for o in all_objects(spec)}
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

    # --- WorldView ------------------------------------------------------------------------------
    def presses(self, button: str) -> int:
        mid = self.by_key.get(button)
        return self.initial_presses.get(button, 0) + (self.world.presses.get(mid, 0) if mid is not None else 0)

    def on(self, obj: str, target: str) -> bool:
        o, t = self.by_key.get(obj), self.by_key.get(target)
        return o is not None and t is not None and self.world.support.get(o) == t

    def displacement(self, obj: str) -> np.ndarray:
        mid = self.by_key.get(obj)
        if mid is None:
            return np.zeros(2)
        return (self.world.objects[mid].position - self.world.start[mid])[:2]

    def filled(self, board: str) -> set[tuple[int, ...]]:
        out = set(self.initial_filled.get(board, set()))
        for key, mid in self.by_key.items():
            h = self.world.objects.get(mid)
            if h is not None and h.shape == "hole" and key.split("#")[0] == board:
                idx = tuple(h.index or ())
                (out.add if h.filled else out.discard)(idx)
        return out

    def insert_order(self, board: str) -> list[tuple[int, ...]]:
        order = []
        for e in self.world.events:
            t = self.world.objects.get(e.target) if e.kind == "place" and e.target is not None else None
            if t is not None and t.shape == "hole" and self.mapping[t.id].split("#")[0] == board:
                order.append(tuple(t.index or ()))
        return order

    def at_home(self) -> bool:
        return self.world.at_home

    # --- positions and supports (the corpus bench's conditions) ----------------------------------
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
    why = goal_holds(trial.goal, initial_filled(spec), world)
    return None if why is None else f"the plan, applied to ground truth, misses the goal: {why}"


# --- the study ---------------------------------------------------------------------------------


def run_paper(seed: int = 0, trials: int = 30, workers: int = 2, router: str = "rules", router_config: dict[str, Any] | None = None,
              marks: bool = True, out: Path | None = None, families: tuple[str, ...] = FAMILIES,
              progress: Any = None, sensor: str = "ideal", record: bool = False) -> dict[str, Any]:
    """Generate ``trials`` per family, run them in ``workers`` processes, score, and write the outputs.
    ``record``: failed trials also write a ROS 2 record (MCAP) under ``out/records/``."""
    t0 = time.perf_counter()
    all_trials = [generate(f, i, seed) for f in families for i in range(trials)]
    spec = {"name": router, "config": router_config or {}, "marks": marks}
    if not marks and router != "openai":
        raise ConfigError("--no-marks is an ablation of the VLM router: use it with --router openai")
    records: list[dict[str, Any]] = [None] * len(all_trials)  # type: ignore[list-item]
    if record and out is None:
        raise ConfigError("bench paper --record needs --out (the records go to OUT/records/)")
    record_dir = None
    if record and out is not None:
        record_dir = out / "records"
        record_dir.mkdir(parents=True, exist_ok=True)
    ctx = mp.get_context("spawn")
    with ProcessPoolExecutor(max_workers=max(1, workers), mp_context=ctx, max_tasks_per_child=1) as pool:
        futures = {pool.submit(run_trial, t, spec, sensor, record_dir): k for k, t in enumerate(all_trials)}
        for n_done, fut in enumerate(as_completed(futures), 1):
            k = futures[fut]
            records[k] = fut.result()
            if progress:
                progress(n_done, len(all_trials), records[k])
    summary = summarize(records, families)
    result = {"bench": "paper", "seed": seed, "trials_per_family": trials, "workers": workers, "router": router,
              "marks": marks, "sensor": sensor, "wall_s": round(time.perf_counter() - t0, 1), **summary}
    if out is not None:
        write_outputs(out, result, records)
        result["out"] = str(out)
    return result


def summarize(records: list[dict[str, Any]], families: tuple[str, ...] = FAMILIES) -> dict[str, Any]:
    table: dict[str, Any] = {}
    groups = {f: [r for r in records if r["family"] == f] for f in families}
    groups["overall"] = list(records)
    for name, rs in groups.items():
        n = len(rs)
        p = [r for r in rs if r.get("perception")]
        t = [r for r in p if r.get("translation")]
        e = [r for r in t if r.get("execution")]
        cats: dict[str, int] = {}
        for r in rs:
            cats[r["category"]] = cats.get(r["category"], 0) + 1
        table[name] = {
            "trials": n,
            "end_to_end": _rate(len(e), n), "end_to_end_count": f"{len(e)}/{n}",
            "perception": _rate(len(p), n), "perception_count": f"{len(p)}/{n}",
            "translation": _rate(len(t), len(p)), "translation_count": f"{len(t)}/{len(p)}",
            "execution": _rate(len(e), len(t)), "execution_count": f"{len(e)}/{len(t)}",
            "failures": cats,
            "median_trial_s": round(float(np.median([r["wall_s"] for r in rs])), 2) if rs else None,
        }
    return {"table": table, "paper": PAPER}


def _rate(a: int, b: int) -> float | None:
    return round(a / b, 4) if b else None


def write_outputs(out: Path, result: dict[str, Any], records: list[dict[str, Any]]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with (out / "trials.jsonl").open("w") as f:
        for r in records:
            f.write(json.dumps(r, default=_default) + "\n")
    (out / "summary.json").write_text(json.dumps(result, indent=2, default=_default))
    (out / "report.md").write_text(markdown_report(result, records))
    chart(out / "gates.png", result)


def _default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray | set | tuple):
        return list(o.tolist() if isinstance(o, np.ndarray) else o)
    raise TypeError(type(o).__name__)


def _pct(v: float | None) -> str:
    return "n/a" if v is None else f"{100 * v:.1f}%"


def markdown_report(result: dict[str, Any], records: list[dict[str, Any]]) -> str:
    lines = [f"# semkin paper study (seed {result['seed']}, {result['trials_per_family']} trials per scenario, "
             f"router {result['router']}{'' if result['marks'] else ', no marks'})", "",
             "| scenario | end to end | perception | translation (of perception passes) | execution (of translation passes) |",
             "|---|---|---|---|---|"]
    names = {"open_world": "open-world sequential manipulation", "pegboard": "dense spatial reasoning (pegboards)",
             "overall": "overall"}
    for k, row in result["table"].items():
        lines.append(f"| {names.get(k, k)} | {_pct(row['end_to_end'])} ({row['end_to_end_count']}) | "
                     f"{_pct(row['perception'])} ({row['perception_count']}) | {_pct(row['translation'])} "
                     f"({row['translation_count']}) | {_pct(row['execution'])} ({row['execution_count']}) |")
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
        why = r.get("crash") or r.get(f"{r['category']}_why") or ""
        lines.append(f"- **{r['family']} {r['index']}** ({r['category']}): `{r['command']}`: {why}")
    return "\n".join(lines) + "\n"


def chart(path: Path, result: dict[str, Any]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gates = ["end_to_end", "perception", "translation", "execution"]
    scen = [k for k in ("open_world", "pegboard", "overall") if k in result["table"]]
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
