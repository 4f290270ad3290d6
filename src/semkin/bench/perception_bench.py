"""`semkin bench perception`: perception against the simulator's ground truth.

Scenes: the example scenes plus ``n_random`` seeded random scenes (``semkin.bench.random_scenes``).
For each, the wrist camera renders the observe view after a short settle (longer where objects were
dropped onto or into others, ``settle_s``); ``perceive`` sees only
that observation. Ground truth (``SimWorld.segmentation()``, ``world_state()``, the scene spec,
``hole_world_xy``) is read here and nowhere in the pipeline.

Metrics (gates in ``GATES``):
- detection: a visible object (>= ``MIN_VISIBLE_PX`` pixels) is found when some non-hole mark has
  mask IoU >= 0.5 with it; ``mean_iou`` is the mean over visible objects of the best IoU (0 if none);
  an object is *cut* when its true mask comes within 3 px of the image border (with a scan: in
  every view that sees it); a mark flagged ``partial`` counts as found, not in the measurement
  figures, and ``partial_wrong_shape`` (a gate: 0) counts cut objects whose mark claims a wrong shape;
- for found objects: position error = distance from the mark origin to the true centre of the
  object's top surface (bottom centre + height; a button's top is its cap); size error = the largest
  of |long - L|, |short - W|, |height - H| with the true extents sorted the same way; colour and
  shape-class accuracy (pegboard -> board, seated pegs are pegs). An object resting on another (a
  pen on a plate, a cube in a bowl: ``_placements``, from the settled world state) has its own
  extents and its own top as truth; ``per_kind`` lists these also as "<kind> on <kind>" /
  "<kind> in <kind>", and ``stacked`` sums them up;
- holes: every hole of every board gets a hole mark of that board at the right grid (row, col) or
  clock index (nearest hole mark within half a hole of the true centre), with the right ``filled``;
  the right index is the image-frame one (``image_hole_indices``: a board turned by more than 45 deg
  is re-indexed in the image frame); within ``INDEX_TIE_DEG`` of a tie (a grid at 45 deg) either
  labeling counts, the one explaining more holes is scored. Also per board colour and 45-deg yaw bucket;
- time per frame: CPU time of the one thread running ``perceive`` (pinned to one core; OpenCV and
  BLAS limited to one thread by the CLI), i.e. what one core spends on segmentation, marks, frames,
  label placement and drawing; the wall time is reported next to it (on a shared machine it also
  counts other processes' turns). ``timings_ms_median`` splits the wall time by stage.
"""

from __future__ import annotations

import logging
import os
import statistics
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

from semkin.bench.random_scenes import (  # noqa: E402
    STACK_SETTLE_S,
    random_board_scenes,
    random_mesh_scenes,
    random_scenes,
    random_workspace_scenes,
)
from semkin.examples import scene_files  # noqa: E402
from semkin.perception import PerceptionConfig, perceive  # noqa: E402
from semkin.perception.types import PerceivedScene  # noqa: E402
from semkin.sim.builder import BOARD_BASE_M, BUTTON_CAP_H_M, hole_world_xy, image_hole_indices  # noqa: E402
from semkin.sim.scene_file import CircleLayout, GridLayout, SceneSpec, footprint, load_scene  # noqa: E402
from semkin.sim.sensor import SensorConfig, sensor_config  # noqa: E402
from semkin.sim.world import SimWorld  # noqa: E402

log = logging.getLogger(__name__)

MIN_VISIBLE_PX = 30
SETTLE_S = 0.2
GATES = {
    "detected_frac": (">=", 0.98),
    "mean_iou": (">=", 0.85),
    "position_error_median_mm": ("<=", 5.0),
    "size_error_median_mm": ("<=", 5.0),
    "color_accuracy": (">=", 0.98),
    "shape_accuracy": (">=", 0.95),
    "hole_index_accuracy": (">=", 1.0),
    "time_per_frame_median_ms": ("<=", 80.0),
    "first_call_ratio": ("<=", 2.0),
}
#: The issue's budgets under the realistic sensor (issue 11).
GATES_REALISTIC = {
    "detected_frac": (">=", 0.97),
    "mean_iou": (">=", 0.85),
    "position_error_median_mm": ("<=", 5.0),
    "position_error_p90_mm": ("<=", 10.0),
    "color_accuracy": (">=", 0.95),
    "shape_accuracy": (">=", 0.95),
    "hole_index_accuracy": (">=", 0.99),
    "time_per_frame_median_ms": ("<=", 33.0),
    "first_call_ratio": ("<=", 2.0),
}


def gt_extents(kind: str, ext: tuple[float, float, float]) -> tuple[float, float, float]:
    """True (long, short, height) as perception reports them."""
    ex, ey, ez = ext
    if kind == "rod":
        return (ex, ey, ey)
    if kind == "button":
        return (max(ex, ey), min(ex, ey), ez + BUTTON_CAP_H_M)
    return (max(ex, ey), min(ex, ey), ez)


def settle_s(spec: SceneSpec) -> float:
    """How long to let physics run before the observation: longer when objects start above the
    table (dropped onto their support, or into a bowl or a tray)."""
    return STACK_SETTLE_S if any(o.pose[2] > 0 for o in spec.objects) else SETTLE_S


def _inside(poly: np.ndarray, xy: np.ndarray) -> bool:
    """Whether a point lies inside a convex polygon (corners in order)."""
    d = np.roll(poly, -1, axis=0) - poly
    cross = d[:, 0] * (xy[1] - poly[:, 1]) - d[:, 1] * (xy[0] - poly[:, 0])
    return bool((cross >= 0).all() or (cross <= 0).all())


def _placements(spec: SceneSpec, positions: dict[str, np.ndarray]) -> dict[str, str]:
    """Object id -> "on <kind>" / "in <kind>" for objects that came to rest on another object (its
    bottom above the table, its centre over that object's footprint); pegs in boards excluded."""
    out: dict[str, str] = {}
    for o in spec.objects:
        p = positions.get(o.id)
        if p is None or p[2] < 0.002 or o.kind == "pegboard":
            continue
        below = [s for s in spec.objects if s.id != o.id and s.kind != "pegboard"
                 and positions.get(s.id, np.array(s.pose[:3]))[2] < p[2] - 0.001 and _inside(footprint(s), p[:2])]
        if below:
            s = max(below, key=lambda s: positions.get(s.id, np.array(s.pose[:3]))[2])
            out[o.id] = f"{'in' if s.kind in ('bowl', 'tray') else 'on'} {s.kind}"
    return out


def _shape_of(kind: str) -> str:
    return "board" if kind == "pegboard" else "object" if kind.startswith("mesh") else kind


def _scene_truth(spec: SceneSpec, world: SimWorld) -> dict[str, dict[str, Any]]:
    """Per object id: kind, colour name (None for [r, g, b]), true extents, true top centre, yaw."""
    state = world.world_state()["objects"]
    truth: dict[str, dict[str, Any]] = {}
    for o in spec.objects:
        st = state.get(o.id)
        pos = np.array(st["position"]) if st else np.array(o.pose[:3])
        q = st["quaternion"] if st else [1, 0, 0, 0]
        yaw = 2 * np.arctan2(q[3], q[0])
        ext = gt_extents(o.kind, o.extents)
        if o.kind == "button" and o.id in world.buttons:
            # The cap's true height: the spring holds it against (slightly past) the top of its travel.
            travel = float(world.data.qpos[world.buttons[o.id].qpos_adr])
            ext = (ext[0], ext[1], ext[2] + travel)
        kind = f"mesh {o.shape}" if o.kind == "mesh" else o.kind
        truth[o.id] = {"kind": kind, "color": o.color if isinstance(o.color, str) else None, "extents": ext,
                       "top": pos + np.array([0, 0, ext[2]]), "yaw": float(yaw), "raw": o.extents, "placement": None}
        if o.kind == "pegboard":
            pd, _, ph = o.peg.size
            for idx in spec.filled_holes(o):
                pid = f"{o.id}_peg_" + "_".join(str(i) for i in idx)
                pst = state.get(pid)
                ppos = np.array(pst["position"]) if pst else np.array([*hole_world_xy(o)[idx], o.pose[2] + BOARD_BASE_M])
                truth[pid] = {"kind": "peg", "color": o.peg.color if isinstance(o.peg.color, str) else None,
                              "extents": (pd, pd, ph), "top": ppos + np.array([0, 0, ph]), "yaw": 0.0, "raw": (pd, pd, ph),
                              "placement": None}
    positions = {oid: np.array(st["position"]) for oid, st in state.items()}
    for oid, where in _placements(spec, positions).items():
        if oid in truth:
            truth[oid]["placement"] = where
    return truth


def _layout_name(o: Any) -> str:
    lay = o.layout
    if isinstance(lay, GridLayout):
        return f"grid_{lay.rows}x{lay.cols}"
    assert isinstance(lay, CircleLayout)
    return f"circle_{lay.holes}"


def evaluate_scene(spec: SceneSpec, config: PerceptionConfig | None = None, pin_core: bool = True,
                   sensor: SensorConfig | None = None) -> tuple[dict[str, Any], PerceivedScene]:
    """Render the observe view of ``spec`` through ``sensor`` (default: ideal), perceive it and score
    it against the ground truth."""
    world = SimWorld(spec, sensor=sensor or SensorConfig())
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(settle_s(spec))
        obs = world.observation()
        seg, ids = world.segmentation()
        truth = _scene_truth(spec, world)
        board_state = world.world_state().get("pegboards", {})
    finally:
        world.close()
    affinity = os.sched_getaffinity(0) if pin_core and hasattr(os, "sched_setaffinity") else None
    if affinity:
        os.sched_setaffinity(0, {min(affinity)})
    try:
        t0, c0 = time.perf_counter(), time.thread_time()
        scene = perceive(obs, config)
        dt, cpu = time.perf_counter() - t0, time.thread_time() - c0
    finally:
        if affinity:
            os.sched_setaffinity(0, affinity)
    objects = [m for m in scene.marks if m.shape != "hole"]
    n_ids = len(ids) + 1
    gt_area = np.bincount(seg.ravel(), minlength=n_ids)
    # inter[k, j]: pixels of mark k on object j
    inter = np.stack([np.bincount(seg[m.mask], minlength=n_ids) for m in objects]) if objects else np.zeros((0, n_ids))
    mark_area = np.array([int(m.mask.sum()) for m in objects])
    # Objects cut by the image border (truth): the view cannot see all of them.
    b = 3
    cut = np.zeros(n_ids, bool)
    cut[np.unique(np.concatenate([seg[:b].ravel(), seg[-b:].ravel(), seg[:, :b].ravel(), seg[:, -b:].ravel()]))] = True
    rows = []
    matched_marks: dict[int, str] = {}
    for j, oid in enumerate(ids, start=1):
        if gt_area[j] < MIN_VISIBLE_PX or oid not in truth:
            continue
        t = truth[oid]
        row: dict[str, Any] = {"scene": spec.name, "object": oid, "kind": t["kind"], "iou": 0.0, "found": False,
                               "cut": bool(cut[j])}
        if t["placement"]:
            row["placement"] = t["placement"]
        if len(objects):
            iou = inter[:, j] / (mark_area + gt_area[j] - inter[:, j])
            k = int(np.argmax(iou))
            row["iou"] = float(iou[k])
            if iou[k] >= 0.5 and objects[k].partial:
                # Marked partial (cut by the border, no shape claimed): found, not measured.
                matched_marks[objects[k].id] = oid
                row.update(found=True, mark=objects[k].id, shape=objects[k].shape, partial_mark=True)
            elif iou[k] >= 0.5:
                m = objects[k]
                matched_marks[m.id] = oid
                row["partial_wrong_shape"] = bool(cut[j]) and m.shape != _shape_of(t["kind"])
                ext_err = np.abs(np.array(m.extents_m) - np.array(t["extents"]))
                row.update(found=True, mark=m.id, position_error_m=float(np.linalg.norm(m.world_T_mark.t - t["top"])),
                           size_error_m=float(ext_err.max()), shape=m.shape, shape_ok=m.shape == _shape_of(t["kind"]),
                           color=m.color, color_ok=None if t["color"] is None else m.color == t["color"])
                ex, ey, _ = t["extents"]
                if ex > 1.25 * ey and t["kind"] not in ("pegboard",):
                    x = m.world_T_mark.R[:, 0]
                    d = abs((np.arctan2(x[1], x[0]) - t["yaw"] - (0 if t["raw"][0] >= t["raw"][1] else np.pi / 2)
                             + np.pi / 2) % np.pi - np.pi / 2)
                    row["yaw_error_rad"] = float(d)
        rows.append(row)
    holes = _score_holes(spec, scene, matched_marks, board_state)
    extra = [m.id for m in objects if m.id not in matched_marks]
    return {"scene": spec.name, "objects": rows, "holes": holes, "extra_marks": len(extra), "time_s": dt, "cpu_s": cpu,
            "timings_s": dict(scene.timings_s), "n_marks": len(scene.marks), "n_truth": len(truth)}, scene


def evaluate_scan(spec: SceneSpec, plan: Any, config: PerceptionConfig | None = None, pin_core: bool = True,
                  sensor: SensorConfig | None = None) -> tuple[dict[str, Any], PerceivedScene]:
    """A workspace scan of ``spec``: the scene settles with the arm at ``observe``, then the arm is put
    at each view of ``plan`` (``semkin.app.scan.ScanPlan``; ``SimWorld.place_arm``: motion is not
    under test here) and each view is observed through ``sensor``; the views are perceived and
    fused (``semkin.perception.fusion``) and the fused marks scored against the ground truth.

    A fused mark is matched to objects through its sightings: its mask in each view it was seen in
    against that view's true segmentation; its IoU with an object is the best over its sightings.
    An object is *cut* (truth) when its true mask touches the image border in every view that sees
    it (>= ``MIN_VISIBLE_PX`` pixels). Marks flagged ``partial`` count as found but not in the
    measurement figures; ``partial_wrong_shape`` counts found objects whose mark claims a shape
    class other than the truth's while the object is cut everywhere (the gate: 0)."""
    world = SimWorld(spec, sensor=sensor or SensorConfig())
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(settle_s(spec))
        truth = _scene_truth(spec, world)
        board_state = world.world_state().get("pegboards", {})
        frames, segs = [], []
        for v in plan.views:
            world.place_arm(v.q)
            frames.append(world.observation())
            segs.append(world.segmentation())
    finally:
        world.close()
    from semkin.perception.fusion import fuse

    affinity = os.sched_getaffinity(0) if pin_core and hasattr(os, "sched_setaffinity") else None
    if affinity:
        os.sched_setaffinity(0, {min(affinity)})
    try:
        t0, c0 = time.perf_counter(), time.thread_time()
        pairs = [(o, perceive(o, config)) for o in frames]
        c1 = time.thread_time()
        scene = fuse(pairs, plan.config.fusion(), config) if len(pairs) > 1 else pairs[0][1]
        dt, cpu, fuse_cpu = time.perf_counter() - t0, time.thread_time() - c0, time.thread_time() - c1
    finally:
        if affinity:
            os.sched_setaffinity(0, affinity)
    views = scene.views or (scene,)
    names = sorted({oid for _, ids in segs for oid in ids})
    index = {oid: k + 1 for k, oid in enumerate(names)}
    lab = []
    for seg, ids in segs:  # one label image per view in the common numbering
        lut = np.array([0] + [index[oid] for oid in ids], np.int64)
        lab.append(lut[seg])
    n_ids = len(names) + 1
    areas = np.stack([np.bincount(lb.ravel(), minlength=n_ids) for lb in lab])  # (views, ids)
    border = np.zeros_like(areas, dtype=bool)
    for v, lb in enumerate(lab):
        b = 3
        edge = np.concatenate([lb[:b].ravel(), lb[-b:].ravel(), lb[:, :b].ravel(), lb[:, -b:].ravel()])
        border[v, np.unique(edge)] = True
    seen = areas >= MIN_VISIBLE_PX
    cut_all = seen.any(axis=0) & ~(seen & ~border).any(axis=0)
    objects = [m for m in scene.marks if m.shape != "hole"]
    iou = np.zeros((len(objects), n_ids))
    for k, m in enumerate(objects):
        for vi, vid in (scene.sources.get(m.id) or ((0, m.id),)):
            vm = views[vi].mark(vid)
            inter = np.bincount(lab[vi][vm.mask], minlength=n_ids)
            area = int(vm.mask.sum())
            iou[k] = np.maximum(iou[k], inter / np.maximum(area + areas[vi] - inter, 1))
    rows = []
    matched_marks: dict[int, str] = {}
    for oid, j in index.items():
        if oid not in truth or not seen[:, j].any():
            continue
        t = truth[oid]
        row: dict[str, Any] = {"scene": spec.name, "object": oid, "kind": t["kind"], "iou": 0.0, "found": False,
                               "cut": bool(cut_all[j])}
        if t["placement"]:
            row["placement"] = t["placement"]
        if len(objects):
            k = int(np.argmax(iou[:, j]))
            row["iou"] = float(iou[k, j])
            row["marks_over_half"] = int((iou[:, j] >= 0.5).sum())
            if iou[k, j] >= 0.5:
                m = objects[k]
                matched_marks[m.id] = oid
                shape_ok = m.shape == _shape_of(t["kind"])
                row.update(found=True, mark=m.id, shape=m.shape, partial_mark=m.partial,
                           partial_wrong_shape=bool(cut_all[j]) and not m.partial and not shape_ok)
                if not m.partial:
                    ext_err = np.abs(np.array(m.extents_m) - np.array(t["extents"]))
                    row.update(position_error_m=float(np.linalg.norm(m.world_T_mark.t - t["top"])),
                               size_error_m=float(ext_err.max()), shape_ok=shape_ok, color=m.color,
                               color_ok=None if t["color"] is None else m.color == t["color"])
        rows.append(row)
    holes = _score_holes(spec, scene, matched_marks, board_state)
    extra = [m.id for m in objects if m.id not in matched_marks]
    return {"scene": spec.name, "objects": rows, "holes": holes, "extra_marks": len(extra), "time_s": dt / len(frames),
            "scan_wall_s": dt, "cpu_s": cpu / len(frames), "scan_cpu_s": cpu, "fusion_cpu_s": fuse_cpu if len(pairs) > 1 else 0.0,
            "timings_s": dict(views[0].timings_s), "n_marks": len(scene.marks), "n_truth": len(truth),
            "n_views": len(frames)}, scene


#: A board this close (deg) to a tie of the image-frame indexing (a grid at 45 deg, a circle with two
#: holes equally near image-up) may be indexed either way: both labelings are geometric and valid.
INDEX_TIE_DEG = 2.0


def _labelings(o: Any) -> list[dict[tuple[int, ...], tuple[int, ...]]]:
    """The image-frame labelings valid for this board: one, or two near a tie."""
    tie = np.radians(INDEX_TIE_DEG)
    out = [image_hole_indices(o)]
    for d in (-tie, tie):
        lab = image_hole_indices(o, o.pose[3] + d)
        if lab not in out:
            out.append(lab)
    return out


def _yaw_bucket(yaw: float) -> str:
    d = float(np.degrees(yaw)) % 360
    lo = int(d // 45) * 45
    return f"yaw_{lo:03d}_{lo + 45:03d}"


def _score_holes(spec: SceneSpec, scene: PerceivedScene, matched: dict[int, str], board_state: dict[str, Any]) -> list[dict[str, Any]]:
    """Per hole of every board: the perceived hole nearest its true centre carries its image-frame
    index (``image_hole_indices``; near a tie, the labeling that explains most of the board's holes)."""
    out = []
    hole_marks = [m for m in scene.marks if m.shape == "hole"]
    for o in spec.objects:
        if o.kind != "pegboard":
            continue
        board_mark = next((mid for mid, oid in matched.items() if oid == o.id), None)
        filled = {tuple(f) if isinstance(f, list) else (f,) for f in board_state.get(o.id, {}).get("filled", [])}
        top = o.pose[2] + o.extents[2]
        cands = [m for m in hole_marks if board_mark is not None and m.board == board_mark]
        nearest: dict[tuple[int, ...], tuple[Any, float]] = {}
        for idx, (hx, hy) in hole_world_xy(o).items():
            if cands:
                d = [float(np.linalg.norm(m.world_T_mark.t[:2] - [hx, hy])) for m in cands]
                k = int(np.argmin(d))
                nearest[idx] = (cands[k], d[k])
        labelings = _labelings(o)
        lab = max(labelings, key=lambda lb: sum(1 for idx, (m, d) in nearest.items()
                                                   if d < o.hole_size / 2 and tuple(m.index or ()) == lb[idx]))
        color = o.color if isinstance(o.color, str) else "rgb"
        for idx, (hx, hy) in hole_world_xy(o).items():
            row: dict[str, Any] = {"scene": spec.name, "board": o.id, "layout": _layout_name(o), "index": list(lab[idx]),
                                   "own_index": list(idx), "board_color": color, "yaw_bucket": _yaw_bucket(o.pose[3]),
                                   "tie": len(labelings) > 1, "ok": False, "filled_ok": False}
            if idx in nearest:
                m, dist = nearest[idx]
                if dist < o.hole_size / 2:
                    row["ok"] = tuple(m.index or ()) == lab[idx]
                    row["filled_ok"] = bool(m.filled) == (tuple(idx) in filled)
                    row["position_error_m"] = float(np.linalg.norm(m.world_T_mark.t - [hx, hy, top]))
                row["got_index"] = list(m.index or ())
            out.append(row)
    return out


_FIRST_CALL = """
import json, sys, time
t0 = time.perf_counter()
import cv2
import numpy as np
cv2.setNumThreads(1)
from semkin.core.observation import CameraInfo, Observation
from semkin.core.se3 import SE3
from semkin.perception import perceive
t1 = time.perf_counter()
z = np.load(sys.argv[1])
obs = Observation(z["rgb"], z["depth"], CameraInfo(int(z["wh"][0]), int(z["wh"][1]), z["K"]), SE3(z["R"], z["t"]),
                  z["q"], float(z["g"]))
c = time.thread_time(); perceive(obs); first = time.thread_time() - c
warm = []
for _ in range(5):
    c = time.thread_time(); perceive(obs); warm.append(time.thread_time() - c)
print(json.dumps({"import_ms": 1000 * (t1 - t0), "first_ms": 1000 * first, "warm_ms": 1000 * sorted(warm)[2]}))
"""


def first_call(obs: Any) -> dict[str, float]:
    """A fresh Python process's first ``perceive`` of ``obs`` against the median of the next five
    in that process (CPU time of the calling thread, ms), and the process's import time (wall)."""
    import json
    import subprocess
    import sys
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "obs.npz"
        np.savez(path, rgb=obs.rgb, depth=obs.depth, K=obs.camera.K, wh=[obs.camera.width, obs.camera.height],
                 R=obs.world_T_camera.R, t=obs.world_T_camera.t, q=obs.joint_positions, g=obs.gripper_opening_m)
        env = {**os.environ, "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        out = subprocess.run([sys.executable, "-c", _FIRST_CALL, str(path)], capture_output=True, text=True,
                             env=env, check=True, timeout=120)
    r = json.loads(out.stdout.strip().splitlines()[-1])
    return {"first_call_ms": round(r["first_ms"], 2), "warm_call_median_ms": round(r["warm_ms"], 2),
            "first_call_ratio": round(r["first_ms"] / max(r["warm_ms"], 1e-6), 2),
            "import_s": round(r["import_ms"] / 1000, 2)}


def _time_by_family(results: list[dict[str, Any]]) -> dict[str, float]:
    fam: dict[str, list[float]] = defaultdict(list)
    for res in results:
        name = res["scene"]
        key = next((f for f in ("open_world", "pegboard_3x3", "pegboard_5x5", "pegboard_circle12") if name.startswith(f)), "other")
        fam[key].append(1000 * res["cpu_s"])
    return {k: round(statistics.median(v), 2) for k, v in sorted(fam.items())}


def _median(v: list[float]) -> float | None:
    return float(statistics.median(v)) if v else None


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    detected = [r for r in rows if r["found"]]
    found = [r for r in detected if not r.get("partial_mark")]  # partial marks: found, not measured
    colored = [r for r in found if r["color_ok"] is not None]
    yaw = [r["yaw_error_rad"] for r in found if "yaw_error_rad" in r]
    pe = [r["position_error_m"] * 1000 for r in found]
    se = [r["size_error_m"] * 1000 for r in found]
    return {
        "objects": len(rows),
        "detected_frac": round(len(detected) / len(rows), 4) if rows else None,
        "mean_iou": round(float(np.mean([r["iou"] for r in rows])), 4) if rows else None,
        "position_error_median_mm": _round(_median(pe)),
        "position_error_p90_mm": _round(float(np.percentile(pe, 90))) if pe else None,
        "size_error_median_mm": _round(_median(se)),
        "size_error_p90_mm": _round(float(np.percentile(se, 90))) if se else None,
        "color_accuracy": round(sum(r["color_ok"] for r in colored) / len(colored), 4) if colored else None,
        "shape_accuracy": round(sum(r["shape_ok"] for r in found) / len(found), 4) if found else None,
        "yaw_error_median_deg": _round(float(np.degrees(statistics.median(yaw)))) if yaw else None,
    }


def _hole_summary(v: list[dict[str, Any]]) -> dict[str, Any]:
    return {"holes": len(v), "index_accuracy": round(sum(h["ok"] for h in v) / len(v), 4),
            "filled_accuracy": round(sum(h["filled_ok"] for h in v) / len(v), 4),
            "position_error_median_mm": _round(_median([1000 * h["position_error_m"] for h in v if "position_error_m" in h]))}


def _round(v: float | None, nd: int = 2) -> float | None:
    return None if v is None else round(v, nd)


def _family(name: str, seed: int) -> str:
    """A scene's family: its name less ``_<seed>_<k>`` (``examples`` for the shipped scenes)."""
    tail = f"_{seed}_"
    return name[:name.rindex(tail)] if tail in name else "examples"


def run_perception_bench(seed: int = 0, n_random: int = 50, config: PerceptionConfig | None = None,
                         include_examples: bool = True, sensor: str = "ideal", n_boards: int = 30,
                         n_meshes: int = 10, views: int | str = 1, n_workspace: int = 20) -> dict[str, Any]:
    """``sensor``: the wrist camera's model (``semkin.sim.sensor``); scene ``i`` gets its own sensor
    seed (``seed * 1000 + i``): its own lights, calibration errors and noise. ``n_boards`` more
    scenes of the ``pegboard_any`` family (any board colour, yaw 0-360 deg, grids 2x2..8x8, circles
    6..16) come after the ``n_random`` ones, then ``n_meshes`` scenes of the ``mesh`` family
    (irregular objects among primitives); ``per_kind`` lists them as "mesh <shape>"; then
    ``n_workspace`` scenes of the ``workspace`` family (objects over the whole workspace rectangle,
    at both y edges and the far and near x edges, and partial objects beyond the scan).

    ``views``: 1 perceives the observe view alone (as before); any other ``--views`` value scans
    the workspace with that many wrist views and fuses them (:func:`evaluate_scan`); then
    ``time_per_frame`` is the CPU time per view (its share of the fusion included)."""
    t_start = time.perf_counter()
    specs: list[SceneSpec] = [load_scene(f) for f in scene_files()] if include_examples else []
    specs += random_scenes(seed, n_random)
    specs += random_board_scenes(seed, n_boards)
    specs += random_mesh_scenes(seed, n_meshes)
    specs += random_workspace_scenes(seed, n_workspace)
    plan = None
    if views != 1:
        from semkin.app.scan import ScanConfig, ScanPlan

        plan = ScanPlan.build(ScanConfig(views=views))  # type: ignore[arg-type]
    results = []
    first: dict[str, float] = {}
    for i, spec in enumerate(specs):
        cfg_i = sensor_config(sensor, seed=seed * 1000 + i)
        if plan is None:
            res, scene = evaluate_scene(spec, config, sensor=cfg_i)
        else:
            res, scene = evaluate_scan(spec, plan, config, sensor=cfg_i)
        if i == 0:
            first = first_call((scene.views or (scene,))[0].observation)
        results.append(res)
        log.info("%s: %d objects, %d marks, %.1f ms", spec.name, len(res["objects"]), res["n_marks"], 1000 * res["time_s"])
    rows = [r for res in results for r in res["objects"]]
    holes = [h for res in results for h in res["holes"]]
    times = [1000 * res["cpu_s"] for res in results]
    walls = [1000 * res["time_s"] for res in results]
    by_kind: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        by_kind[r["kind"]].append(r)
        if r.get("placement"):  # stacked and contained objects also by what they rest on / in
            by_kind[f"{r['kind']} {r['placement']}"].append(r)
    hole_by_layout: dict[str, list[dict[str, Any]]] = defaultdict(list)
    hole_by_color: dict[str, list[dict[str, Any]]] = defaultdict(list)
    hole_by_yaw: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for h in holes:
        hole_by_layout[h["layout"]].append(h)
        hole_by_color[h["board_color"]].append(h)
        hole_by_yaw[h["yaw_bucket"]].append(h)
    overall = _summary(rows)
    stage = {k: round(1000 * statistics.median(res["timings_s"][k] for res in results), 2)
             for k in results[0]["timings_s"]} if results else {}
    by_family: dict[str, list[dict[str, Any]]] = defaultdict(list)
    truth_by_family: dict[str, int] = defaultdict(int)
    for res in results:
        fam = _family(res["scene"], seed)
        by_family[fam] += res["objects"]
        truth_by_family[fam] += res["n_truth"]
    n_truth = sum(res["n_truth"] for res in results)
    cut = [r for r in rows if r.get("cut")]
    out: dict[str, Any] = {
        "bench": "perception",
        "seed": seed,
        "sensor": sensor,
        "views": plan.describe() if plan is not None else {"views": 1, "grid": [1, 1]},
        "scenes": len(specs),
        "random_scenes": n_random,
        **overall,
        # of every object in the scenes, seen or not (the single view misses the workspace's edges)
        "detected_of_all_frac": round(sum(r["found"] for r in rows) / n_truth, 4) if n_truth else None,
        "duplicate_marks": sum(max(r.get("marks_over_half", 0) - 1, 0) for r in rows),
        "partial": {"objects_cut_in_every_view": len(cut),
                    "found": sum(r["found"] for r in cut),
                    "marked_partial": sum(bool(r.get("partial_mark")) for r in cut),
                    "partial_marks_of_objects_seen_whole": sum(bool(r.get("partial_mark")) for r in rows if not r.get("cut"))},
        "partial_wrong_shape": sum(bool(r.get("partial_wrong_shape")) for r in rows),
        "per_family": {k: {**_summary(v), "detected_of_all_frac": round(sum(r["found"] for r in v) / truth_by_family[k], 4)
                           if truth_by_family[k] else None} for k, v in sorted(by_family.items())},
        "hole_index_accuracy": round(sum(h["ok"] for h in holes) / len(holes), 4) if holes else None,
        "hole_filled_accuracy": round(sum(h["filled_ok"] for h in holes) / len(holes), 4) if holes else None,
        "holes": len(holes),
        "extra_marks": sum(res["extra_marks"] for res in results),
        "time_per_frame_median_ms": round(statistics.median(times), 2) if times else None,
        "time_per_frame_p90_ms": round(float(np.percentile(times, 90)), 2) if times else None,
        "wall_time_per_frame_median_ms": round(statistics.median(walls), 2) if walls else None,
        **({"scan_cpu_median_ms": round(1000 * statistics.median(r["scan_cpu_s"] for r in results), 2),
            "fusion_cpu_median_ms": round(1000 * statistics.median(r["fusion_cpu_s"] for r in results), 2)}
           if plan is not None else {}),
        **first,
        "time_per_frame_kind_median_ms": _time_by_family(results),
        "timings_ms_median": stage,
        "per_kind": {k: _summary(v) for k, v in sorted(by_kind.items())},
        "stacked": _summary([r for r in rows if r.get("placement")]),
        "holes_per_layout": {k: _hole_summary(v) for k, v in sorted(hole_by_layout.items())},
        "holes_per_board_color": {k: _hole_summary(v) for k, v in sorted(hole_by_color.items())},
        "holes_per_yaw_bucket": {k: _hole_summary(v) for k, v in sorted(hole_by_yaw.items())},
        "boards": len({(h["scene"], h["board"]) for h in holes}),
        "boards_missed": sorted({f"{h['scene']}:{h['board']}" for h in holes if "got_index" not in h}),
        "boards_at_index_tie": len({(h["scene"], h["board"]) for h in holes if h["tie"]}),
        "failures": {
            "missed": [f"{r['scene']}:{r['object']} ({r['kind']}{' ' + r['placement'] if r.get('placement') else ''}, "
                       f"iou {r['iou']:.2f})" for r in rows if not r["found"]],
            "shape": [f"{r['scene']}:{r['object']} {r['kind']} -> {r['shape']}" for r in rows if r["found"] and r.get("shape_ok") is False],
            "color": [f"{r['scene']}:{r['object']} -> {r['color']}" for r in rows if r["found"] and r.get("color_ok") is False],
            "holes": [f"{h['scene']}:{h['board']} {h['index']} -> {h.get('got_index')}" for h in holes if not h["ok"]],
            "duplicate": [f"{r['scene']}:{r['object']} ({r['kind']}): {r['marks_over_half']} marks" for r in rows
                          if r.get("marks_over_half", 0) > 1],
            "partial_wrong_shape": [f"{r['scene']}:{r['object']} {r['kind']} -> {r['shape']}" for r in rows
                                    if r.get("partial_wrong_shape")],
            "partial_of_whole": [f"{r['scene']}:{r['object']} ({r['kind']})" for r in rows
                                 if r.get("partial_mark") and not r.get("cut")],
        },
    }
    # No object cut by the border (in every view) given a shape it was not seen to have.
    gates = {"partial_wrong_shape": out["partial_wrong_shape"] == 0}
    for k, (op, lim) in (GATES_REALISTIC if sensor == "realistic" else GATES).items():
        v = out.get(k)
        gates[k] = v is not None and (v >= lim if op == ">=" else v <= lim)
    # Budget: hole indices on every layout and every board colour.
    for group in ("holes_per_layout", "holes_per_board_color"):
        for k, v in out[group].items():
            gates[f"hole_index_accuracy_{k}"] = v["index_accuracy"] >= (0.99 if sensor == "realistic" else 1.0)
    out["gates"] = gates
    out["pass"] = all(gates.values())
    out["bench_wall_s"] = round(time.perf_counter() - t_start, 1)
    return out
