"""Scenario generators of the paper study (seeded, documented), and their goals.

Two families, as in the source paper:

- ``open_world`` (open-world sequential manipulation): a random table from
  :mod:`semkin.bench.random_scenes` (every kind of object, random colours, sizes and yaws), in
  about a third of the trials with a *twin*: a second object of the same kind and colour that only
  size or position tells apart. The command chains 2-4 clauses drawn from: go home first, press a
  button, pick-and-place an object onto a plate or into a bowl or tray, push an object 4-8 cm in an
  image direction, return home. Objects are named by colour and a noun from the router's
  documented lexicon, or, when that is ambiguous, by a size superlative or a position word that
  singles them out in ground truth; phrasings vary.
- ``pegboard`` (dense spatial reasoning): a 3x3, 5x5 or circle-12 board with a random initial fill
  and loose pegs; the command names a region: a row or column (top / middle / bottom, left /
  middle / right, "row 2"), a half, a diagonal, the corners, the empty holes, the holes next to
  the only filled one, or (circle) the next N holes clockwise or counter-clockwise from 12 o'clock.
  Pegs are added so that there are enough for the region.

The wider families (quantified, arrangements, positions, return, repetition, conditionals,
containers, spread scenes, boards of any kind, meshes) are in :mod:`semkin.bench.wide_families`;
:func:`corpus_trial` draws a family's wording, scene and goal from the dev corpus instead.

A trial's goal is a list of typed conditions (:mod:`semkin.bench.goals`), checked on the
simulator's final state for the execution gate and on the symbolically updated ground truth for
the translation gate; the strict gate adds the bystanders (objects the command does not name). Every goal is false at the start and achievable (reachable, graspable).
Trial ``i`` of family ``f`` depends only on ``(seed, f, i)``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from semkin.bench import goals as G
from semkin.bench.goals import hole as _hole
from semkin.bench.goals import hole_key
from semkin.bench.random_scenes import random_scene
from semkin.core.errors import SceneError
from semkin.core.polygons import penetration as _penetration
from semkin.core.polygons import rectangle as _rect
from semkin.sim.builder import hole_world_xy
from semkin.sim.scene_file import SceneObject, SceneSpec, footprint, hole_centres, parse_scene

#: The paper's two scenarios (``semkin bench paper``'s default, comparable with the paper's table).
PAPER_FAMILIES = ("open_world", "pegboard")
#: Every family: the paper's two and the wider ones of :mod:`semkin.bench.wide_families`.
FAMILIES = (*PAPER_FAMILIES, "quantified", "colour_match", "towers", "rows", "corners", "positions", "offsets", "return",
            "repetition", "conditionals", "containers", "spread", "boards_any", "mesh")
FAMILY_SEED = {f: k for k, f in enumerate(FAMILIES, start=1)}
#: Families whose objects or targets lie anywhere in the workspace, outside the observe view too
#: (named cells, offsets, scenes spread over the table): the bench observes them with the
#: workspace scan (``--views auto``), the others with the observe view alone (see ``semkin.bench.paper``).
WORKSPACE_FAMILIES = ("corners", "positions", "offsets", "spread")
GRIPPER_FIT_M = 0.042
VIEW_X = (0.29, 0.67)
VIEW_Y = (-0.26, 0.26)

NOUNS = {
    "box": ("cube", "block"), "cylinder": ("cylinder", "can"), "sphere": ("ball",), "rod": ("pen", "stylus", "marker"),
    "peg": ("peg",), "plate": ("plate", "board", "pad"), "bowl": ("bowl",), "tray": ("tray", "bin"), "button": ("button",),
    "pegboard": ("pegboard",),
}
PICK_KINDS = ("box", "cylinder", "rod", "peg")
TARGET_KINDS = ("plate", "bowl", "tray")
PUSH_KINDS = ("box", "cylinder")
PUSH_MAX_HEIGHT_M = 0.045
DIRECTION_XY = {"left": (0.0, 1.0), "right": (0.0, -1.0), "forward": (1.0, 0.0), "back": (-1.0, 0.0)}


@dataclass
class Trial:
    """One generated trial: the scene (a scene-file mapping), the command, the ground-truth objects
    the command refers to (holes as ``"<board>#<index>"``) and the goal conditions (typed,
    :mod:`semkin.bench.goals`; the strict gate adds the bystanders when it scores)."""

    family: str
    index: int
    seed: int
    scene: dict[str, Any]
    command: str
    referred: list[str]
    goal: list[G.Goal]
    notes: str = ""
    tags: list[str] = field(default_factory=list)
    #: Where the wording came from: ``template`` (the generator's) or ``corpus:<entry id>`` (the dev corpus).
    source: str = "template"

    def spec(self) -> SceneSpec:
        return parse_scene(self.scene, source=f"trial {self.family}/{self.index}")

    def goal_dicts(self) -> list[dict[str, Any]]:
        return [g.as_dict() for g in self.goal]

    def as_dict(self) -> dict[str, Any]:
        return {**{k: v for k, v in asdict(self).items() if k != "goal"}, "goal": self.goal_dicts()}


def trial_rng(seed: int, family: str, index: int) -> np.random.Generator:
    return np.random.default_rng([seed, FAMILY_SEED[family], index])


def generate(family: str, index: int, seed: int, max_tries: int = 40) -> Trial:
    """Trial ``index`` of ``family``: deterministic for (seed, family, index)."""
    if family not in FAMILIES:
        raise SceneError(f"unknown scenario family {family!r}; families: {', '.join(FAMILIES)}")
    rng = trial_rng(seed, family, index)
    if family in PAPER_FAMILIES:
        gen = _open_world if family == "open_world" else _pegboard
    else:
        from semkin.bench.wide_families import GENERATORS

        gen = GENERATORS[family]
    # A mesh scene has a mesh the graspability test passes (by its bounding box: mostly screwdrivers)
    # in about one draw in ten: more draws.
    tries = max_tries * (5 if family == "mesh" else 1)
    for _ in range(tries):
        t = gen(rng, index, seed)
        if t is not None:
            return t
    raise SceneError(f"could not generate a {family} trial {index} for seed {seed} in {tries} tries")


def generate_trials(seed: int, per_family: int, families: tuple[str, ...] = FAMILIES) -> list[Trial]:
    return [generate(f, i, seed) for f in families for i in range(per_family)]


# --- scene helpers --------------------------------------------------------------------------------


def _objects(data: dict[str, Any]) -> list[dict[str, Any]]:
    return data["objects"]


def _try_add(data: dict[str, Any], obj: dict[str, Any], rng: np.random.Generator, clearance: float = 0.015,
             tries: int = 60, region: tuple[tuple[float, float], tuple[float, float]] = (VIEW_X, VIEW_Y)) -> dict[str, Any] | None:
    """Place ``obj`` at a random free spot in ``region`` (x, y ranges, m; default: the observe view;
    its pose x, y drawn here); None if none found."""
    spec = parse_scene(data)
    others = [footprint(o) for o in spec.objects]
    (x0, x1), (y0, y1) = region
    for _ in range(tries):
        x, y = float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1))
        cand = dict(obj, pose=[round(x, 4), round(y, 4), 0.0, obj["pose"][3]])
        so = SceneObject.model_validate(cand)
        fp = footprint(so)
        if not (x0 <= fp[:, 0].min() and fp[:, 0].max() <= x1 and y0 <= fp[:, 1].min() and fp[:, 1].max() <= y1):
            continue
        grown = _grow(fp, clearance)
        if all(_penetration(grown, o) <= 0 for o in others):
            new = {**data, "objects": [*_objects(data), cand]}
            try:
                parse_scene(new)
            except SceneError:
                continue
            return new
    return None


def _grow(poly: np.ndarray, d: float) -> np.ndarray:
    c = poly.mean(axis=0)
    v = poly - c
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return c + v * (1 + d / np.maximum(n, 1e-9))


def _volume(o: SceneObject) -> float:
    ex, ey, ez = o.extents
    return ex * ey * ez


def _fits_gripper(o: SceneObject) -> bool:
    ex, ey, _ = o.extents
    return (min(ex, ey) if o.kind in ("box", "rod", "mesh") else ex) <= GRIPPER_FIT_M and o.extents[2] >= 0.012


def graspable(o: SceneObject, spec: SceneSpec) -> bool:
    """A top-down grasp exists: some closing direction across a side that fits the gripper with room
    for both fingers (2.6 cm beyond each face, 2.2 cm wide, plus the planner's 5 mm padding), and
    for the palm (7 x 9 cm) and the wrist camera (7 cm to one side) above the objects around."""
    if not _fits_gripper(o):
        return False
    ex, ey, h = o.extents
    x, y, z, yaw = o.pose
    tcp_z = z + max(h - min(h / 2, 0.03), 0.014)
    others = [(footprint(p), p.pose[2] + p.extents[2]) for p in spec.objects if p.id != o.id]

    def free(zone: np.ndarray, above_z: float = -1.0) -> bool:
        return all(_penetration(zone, fp) <= 0 for fp, top in others if top > above_z)

    if o.kind in ("box", "rod", "mesh"):  # a mesh by its bounding box
        options = [(yaw + math.pi / 2, ey), (yaw, ex)]  # (closing direction, width across it)
    else:
        options = [(yaw + k * math.pi / 4, ex) for k in range(4)]
    for direction, width in options:
        if width > GRIPPER_FIT_M:
            continue
        c, s = math.cos(direction), math.sin(direction)
        fingers = [_rect(x + c * d, y + s * d, direction, 0.036, 0.032) for d in (width / 2 + 0.013, -width / 2 - 0.013)]
        if not all(free(f) for f in fingers):
            continue
        if _room_above(x, y, direction, tcp_z, others):
            return True
    return False


def _room_above(x: float, y: float, direction: float, tcp_z: float, others: list[tuple[np.ndarray, float]]) -> bool:
    """Room for the palm (7 x 9 cm, from 3 cm above the tcp) and the wrist camera (7 cm to one side of
    the closing ``direction``, from 9 cm above the tcp) over the objects around (footprint, top z)."""
    def free(zone: np.ndarray, above_z: float) -> bool:
        return all(_penetration(zone, fp) <= 0 for fp, top in others if top > above_z)

    if not free(_rect(x, y, direction, 0.10, 0.08), tcp_z + 0.03):
        return False
    c, s = math.cos(direction), math.sin(direction)
    return any(free(_rect(x - s * side * 0.07, y + c * side * 0.07, direction, 0.10, 0.035), tcp_z + 0.09)
               for side in (1, -1))


def fits_on(o: SceneObject, t: SceneObject, spec: SceneSpec) -> bool:
    """Whether ``o`` can go on or into ``t``: nothing else rests on or across ``t``, and ``o`` fits (a
    container's inside; a plate with at most 2 cm of overhang)."""
    tfp = footprint(t)
    for p in spec.objects:
        if p.id in (o.id, t.id) or p.pose[2] <= 0.001:
            continue
        if _penetration(footprint(p), tfp) > 0:
            return False
    a, b = sorted(o.extents[:2], reverse=True)
    ta, tb = sorted(t.extents[:2], reverse=True)
    if t.kind == "plate":
        return a <= ta + 0.02 and b <= tb
    inner_a, inner_b = ta - 0.012 - 0.01, tb - 0.012 - 0.01
    if t.kind == "bowl":
        return a <= inner_a * 0.9 and o.extents[2] <= t.extents[2] + 0.03
    return a <= inner_a and b <= inner_b and o.extents[2] <= t.extents[2] + 0.03


def all_objects(spec: SceneSpec) -> list[SceneObject]:
    """The scene's objects plus the pegs its boards' ``filled`` holes seat (they are objects too)."""
    from semkin.sim.builder import seated_peg_id

    out = list(spec.objects)
    for b in spec.objects:
        if b.kind == "pegboard":
            holes = hole_world_xy(b)
            for idx in spec.filled_holes(b):
                x, y = holes[idx]
                out.append(SceneObject.model_validate({"id": seated_peg_id(b.id, idx), "kind": "peg", "color": b.peg.color,
                                                       "size": list(b.peg.size), "pose": [x, y, b.pose[2], 0.0]}))
    return out


def _refer(o: SceneObject, spec: SceneSpec, rng: np.random.Generator, noun: str | None = None) -> str | None:
    """A phrase naming ``o`` uniquely among the objects of its kind, from ground truth; None if none."""
    if noun is None and o.kind not in NOUNS:
        return None  # a kind the templates have no noun for (a mesh object's noun is its shape's)
    noun = noun or str(rng.choice(NOUNS[o.kind]))
    same = [p for p in all_objects(spec) if p.kind == o.kind and p.shape == o.shape]
    same_color = [p for p in same if p.color == o.color]
    color = o.color if isinstance(o.color, str) else None
    if len(same) == 1 and rng.random() < 0.3:
        return f"the {noun}"
    if color and len(same_color) == 1:
        return f"the {color} {noun}"
    pool = same_color if color else same
    # Size: the extreme by volume, clearly (25 %) apart from the next.
    vols = sorted((_volume(p), p.id) for p in pool)
    if len(vols) >= 2:
        if vols[-1][1] == o.id and vols[-1][0] > 1.25 * vols[-2][0]:
            return f"the {'biggest' if rng.random() < 0.5 else 'largest'} {color + ' ' if color else ''}{noun}"
        if vols[0][1] == o.id and vols[0][0] * 1.25 < vols[1][0]:
            return f"the smallest {color + ' ' if color else ''}{noun}"
    # Position: leftmost / rightmost (y), clearly apart (3 cm).
    ys = sorted((p.pose[1], p.id) for p in pool)
    if len(ys) >= 2:
        if ys[-1][1] == o.id and ys[-1][0] - ys[-2][0] > 0.03:
            return f"the leftmost {color + ' ' if color else ''}{noun}"
        if ys[0][1] == o.id and ys[1][0] - ys[0][0] > 0.03:
            return f"the rightmost {color + ' ' if color else ''}{noun}"
    return None


# --- open world --------------------------------------------------------------------------------


def _with_twin(data: dict[str, Any], rng: np.random.Generator) -> tuple[dict[str, Any], bool]:
    spec = parse_scene(data)
    cands = [o for o in spec.objects if o.kind in PICK_KINDS and graspable(o, spec) and isinstance(o.color, str)]
    if not cands:
        return data, False
    o = cands[int(rng.integers(len(cands)))]
    scale = float(rng.choice([0.7, 1.0, 1.4]))
    ex, ey, ez = o.extents
    if o.kind in ("cylinder", "peg"):
        d = min(ex * scale, GRIPPER_FIT_M)
        size = [d, d, ez * max(scale, 0.8)]
    elif o.kind == "rod":
        size = [ex * scale, ey, ez]
    else:
        size = [min(ex * scale, GRIPPER_FIT_M), min(ey * scale, GRIPPER_FIT_M), ez * scale]
    twin = {"id": f"{o.id}_twin", "kind": o.kind, "color": o.color, "size": [round(v, 4) for v in size],
            "pose": [0.0, 0.0, 0.0, round(float(rng.uniform(-1.5, 1.5)), 3)]}
    new = _try_add(data, twin, rng)
    return (new, True) if new is not None else (data, False)


def _push_clear(o: SceneObject, spec: SceneSpec, d: tuple[float, float], dist: float) -> bool:
    """The swept footprint (plus the fingers' start 4 cm behind) stays in view and free of others."""
    fp = footprint(o)
    back = fp - np.array(d) * 0.065
    ahead = fp + np.array(d) * (dist + 0.015)
    swept = np.vstack([back, ahead])
    from scipy.spatial import ConvexHull

    hull = swept[ConvexHull(swept).vertices]
    if not (VIEW_X[0] <= ahead[:, 0].min() and ahead[:, 0].max() <= VIEW_X[1]
            and VIEW_Y[0] <= ahead[:, 1].min() and ahead[:, 1].max() <= VIEW_Y[1]):
        return False
    r = math.hypot(*(np.asarray(o.pose[:2]) + np.array(d) * dist))
    if not 0.3 <= r <= 0.72:
        return False
    # The closed fingers start behind the object, fingertips 6 mm up: room for the palm and camera there.
    ex, ey, _ = o.extents
    half = 0.5 * (abs(math.cos(o.pose[3]) * d[0] + math.sin(o.pose[3]) * d[1]) * ex
                  + abs(-math.sin(o.pose[3]) * d[0] + math.cos(o.pose[3]) * d[1]) * ey)
    sx, sy = o.pose[0] - d[0] * (half + 0.042), o.pose[1] - d[1] * (half + 0.042)
    others = [(footprint(p), p.pose[2] + p.extents[2]) for p in spec.objects if p.id != o.id]
    if not any(_room_above(sx, sy, math.atan2(d[1], d[0]) + k * math.pi / 2, 0.016, others) for k in range(4)):
        return False
    return all(_penetration(_grow(hull, 0.01), footprint(p)) <= 0 for p in spec.objects if p.id != o.id)


def _open_world(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    spec0 = random_scene(rng, "open_world", name=f"open_world_{seed}_{index}")
    data = spec0.model_dump(mode="json", exclude_none=True)
    twin = False
    if rng.random() < 0.35:
        data, twin = _with_twin(data, rng)
    spec = parse_scene(data)
    buttons = [o for o in spec.objects if o.kind == "button"]
    picks = [o for o in spec.objects if o.kind in PICK_KINDS and graspable(o, spec)]
    targets = [o for o in spec.objects if o.kind in TARGET_KINDS]
    # The closed fingers push from 6 mm up; the palm starts 5 cm up: taller objects would meet the
    # palm and tip over, so they are not pushed (the planner refuses such a push).
    pushes = [o for o in spec.objects if o.kind in PUSH_KINDS and o.extents[2] <= PUSH_MAX_HEIGHT_M and o.pose[2] == 0]
    if twin:  # make the twin matter: refer to one of the pair
        twins = [o for o in picks if o.id.endswith("_twin")]
        pair = [o for o in picks if twins and o.id == twins[0].id.removesuffix("_twin")] + twins[:1]
        picks = pair or picks
    clauses: list[tuple[str, list[str], list[G.Goal]]] = []
    used: set[str] = set()
    kinds = ["press", "place", "push"]
    rng.shuffle(kinds)
    n_actions = int(rng.integers(1, 4))
    for kind in kinds:
        if len(clauses) >= n_actions:
            break
        if kind == "press" and buttons:
            b = buttons[int(rng.integers(len(buttons)))]
            ref = _refer(b, spec, rng)
            if ref:
                verb = str(rng.choice(["press", "push", "hit"]))
                clauses.append((f"{verb} {ref}", [b.id], [G.Pressed(b.id, 1)]))
                used.add(b.id)
        elif kind == "place" and picks and targets:
            o = picks[int(rng.integers(len(picks)))]
            t = targets[int(rng.integers(len(targets)))]
            if o.id in used or o.pose[2] > 0 or not fits_on(o, t, spec):
                continue
            ro, rt = _refer(o, spec, rng), _refer(t, spec, rng)
            if not (ro and rt):
                continue
            prep = "on" if t.kind == "plate" else "in"
            form = int(rng.integers(4))
            phrase = [f"put {ro} {prep} {rt}", f"pick {ro} and place it {prep}{'to' if prep == 'in' else ''} {rt}",
                      f"move {ro} {'onto' if prep == 'on' else 'into'} {rt}",
                      f"pick up {ro} and drop it {'onto' if prep == 'on' else 'into'} {rt}"][form]
            clauses.append((phrase, [o.id, t.id], [G.OnTop(o.id, t.id)]))
            used.update({o.id, t.id})
        elif kind == "push" and pushes:
            o = pushes[int(rng.integers(len(pushes)))]
            if o.id in used:
                continue
            dname = str(rng.choice(list(DIRECTION_XY)))
            dist = float(rng.choice([0.04, 0.05, 0.06, 0.08]))
            if not _push_clear(o, spec, DIRECTION_XY[dname], dist):
                continue
            ro = _refer(o, spec, rng)
            if not ro:
                continue
            verb = str(rng.choice(["push", "slide"]))
            clauses.append((f"{verb} {ro} {dname} {round(dist * 100)} cm", [o.id], [G.PushedBy(o.id, dname, dist)]))
            used.add(o.id)
    if not clauses:
        return None
    goal = [g for _, _, gs in clauses for g in gs]
    # Buttons not pressed by the command stay unpressed: the strict gate's bystanders.
    texts = [c[0] for c in clauses]
    start_home = rng.random() < 0.4
    end_home = rng.random() < 0.6
    if start_home:
        texts.insert(0, str(rng.choice(["start from home", "first go home", "go home"])))
        goal.insert(0, G.Home("first"))
    if end_home:
        texts.append(str(rng.choice(["return home", "go back home", "finally go home"])))
        goal.append(G.Home("last"))
    command = _join(texts, rng)
    referred = sorted({oid for c in clauses for oid in c[1]})
    tags = ["twin"] if twin else []
    return Trial("open_world", index, seed, data, command, referred, goal, tags=tags)


def _join(texts: list[str], rng: np.random.Generator) -> str:
    if len(texts) == 1:
        return texts[0]
    style = int(rng.integers(3))
    if style == 0:
        return ", then ".join(texts)
    if style == 1:
        return ", ".join(texts[:-1]) + " and then " + texts[-1]
    return "; then ".join(texts)


# --- pegboards ---------------------------------------------------------------------------------


def _grid_regions(rows: int, cols: int) -> list[tuple[str, set[tuple[int, int]]]]:
    cells = {(r, c) for r in range(rows) for c in range(cols)}
    out = [
        ("the top row", {(0, c) for c in range(cols)}),
        ("the bottom row", {(rows - 1, c) for c in range(cols)}),
        ("the left column", {(r, 0) for r in range(rows)}),
        ("the right column", {(r, cols - 1) for r in range(rows)}),
        ("the four corners", {(0, 0), (0, cols - 1), (rows - 1, 0), (rows - 1, cols - 1)}),
        ("the upper half", {(r, c) for r, c in cells if r < rows // 2}),
        ("the lower half", {(r, c) for r, c in cells if r >= rows - rows // 2}),
        ("the left half", {(r, c) for r, c in cells if c < cols // 2}),
        ("the right half", {(r, c) for r, c in cells if c >= cols - cols // 2}),
    ]
    if rows == cols:  # a non-square board has no diagonal (its corner-to-corner line misses holes)
        out[4:4] = [("the diagonal from the top left to the bottom right", {(i, i) for i in range(rows)}),
                    ("the other diagonal, from the top right to the bottom left", {(i, cols - 1 - i) for i in range(rows)})]
    if rows % 2:
        out.append(("the middle row", {(rows // 2, c) for c in range(cols)}))
    if cols % 2:
        out.append(("the middle column", {(r, cols // 2) for r in range(rows)}))
    k = 1 + (rows // 2 if rows > 2 else 0)
    # People count rows from 1 (DESIGN.md: "row 1" is the top row, index 0).
    out.append((f"row {k + 1}", {(k, c) for c in range(cols)}) if k < rows else ("the top row", {(0, c) for c in range(cols)}))
    return out


def _pegboard(rng: np.random.Generator, index: int, seed: int, spec: SceneSpec | None = None,
              family: str = "pegboard") -> Trial | None:
    """A board-region trial on a ``pegboard_3x3|5x5|circle12`` scene (the paper's family), or on
    ``spec`` (``boards_any``: any colour, yaw, fill, layout). Region words are the image's (DESIGN.md:
    row 0 is the image's top row whatever the board's yaw); the goal names the board's own holes."""
    from semkin.sim.builder import image_hole_indices

    fam = family
    if spec is None:
        fam = str(rng.choice(["pegboard_3x3", "pegboard_5x5", "pegboard_circle12"]))
        spec = random_scene(rng, fam, name=f"{fam}_{seed}_{index}")
    boards = [o for o in spec.objects if o.kind == "pegboard"]
    if not boards:
        return None
    board = boards[0]
    data = spec.model_dump(mode="json", exclude_none=True)
    filled = set(spec.filled_holes(board))
    lay = board.layout
    assert lay is not None
    all_holes = [idx for idx, _, _ in hole_centres(board)]
    empty = [h for h in all_holes if h not in filled]
    own = {img: h for h, img in image_hole_indices(board).items()}
    options: list[tuple[str, list[tuple[int, ...]], bool]] = []  # (phrase, target holes in order, ordered)
    if lay.type == "grid":
        quarter = int(round(board.pose[3] / (math.pi / 2)))
        rows, cols = (lay.rows, lay.cols) if quarter % 2 == 0 else (lay.cols, lay.rows)
        for phrase, region in _grid_regions(rows, cols):
            options.append((f"fill {phrase}", sorted(own[h] for h in region if own[h] not in filled), False))
        if len(filled) == 1:
            (f0,) = filled
            inv = image_hole_indices(board)
            r0, c0 = inv[f0]
            adj = {(r0 + dr, c0 + dc) for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))} & set(own)
            options.append(("fill the holes next to the filled one", sorted(own[h] for h in adj), False))
    else:
        # Clock words mean the image (12 o'clock = image-up): count from the hole nearest image-up, as
        # perception numbers a turned circle, and name the goal's holes by the board's own indices.
        n = lay.holes
        for k in (2, 3, 4):
            for direction, step in (("clockwise", 1), ("counter-clockwise", -1)):
                seq: list[tuple[int, ...]] = [own[(i * step % n,)] for i in range(n)]
                seq = [h for h in seq if h not in filled][:k]
                options.append((f"fill the first {k} empty holes {direction} from 12 o'clock", seq, True))
        if n % 4 == 0:
            clock: list[tuple[int, ...]] = [own[(n // 4,)], own[(n // 2,)], own[(3 * n // 4,)]]
            options.append(("fill the holes at 3, 6 and 9 o'clock", [h for h in clock if h not in filled], False))
    if len(empty) <= 6:
        options.append(("fill all the empty holes", sorted(empty), False))
    options = [o for o in options if 1 <= len(o[1]) <= 6]
    if not options:
        return None
    phrase, target, ordered = options[int(rng.integers(len(options)))]
    # The paper's family: every loose peg graspable (the router may take any). boards_any keeps them all.
    if family == "pegboard" and not all(graspable(o, spec) for o in spec.objects if o.kind == "peg"):
        return None
    # Enough graspable loose pegs: add some beside the board if needed.
    peg_size = list(board.peg.size)
    peg_color = board.peg.color
    loose = [o for o in spec.objects if o.kind == "peg" and graspable(o, spec)]
    k = 0
    while len(loose) + k < len(target):
        peg = {"id": f"extra_peg_{k + 1}", "kind": "peg", "color": peg_color, "size": peg_size, "pose": [0, 0, 0, 0.0]}
        new = _try_add(data, peg, rng, clearance=0.02)
        if new is None:
            return None
        data = new
        k += 1
    if k == 0 and rng.random() < 0.2:
        phrase = phrase.replace("fill", str(rng.choice(["put pegs in", "insert pegs into", "fill up"])), 1)
    goal: list[G.Goal] = [G.Filled(board.id, tuple(target), ordered)]
    return Trial(family, index, seed, data, phrase, G.names(goal), goal, tags=[fam])


# --- the simulator's state as a goal view ------------------------------------------------------


class SimView:
    """Goal conditions (:mod:`semkin.bench.goals`) on the simulator's world state: the ``before`` and
    ``after`` exports, the event log, what each object rests on (contacts) before and after, and a
    trace of the run (``moved``: objects that moved more than 5 mm at some time; ``home_first``:
    whether the arm was at home before anything changed)."""

    def __init__(self, spec: SceneSpec, before: dict[str, Any], after: dict[str, Any], events: list[dict[str, Any]],
                 support_before: dict[str, str | None] | None = None, support_after: dict[str, str | None] | None = None,
                 moved: set[str] | None = None, home_first: bool | None = None) -> None:
        self.spec, self.before, self.after, self.events = spec, before, after, events
        self.support_before = support_before
        self.support_after = support_after
        self.moved = moved
        self._home_first = home_first
        self._kinds = {k: v["kind"] for k, v in after["objects"].items()}
        self._holes = gt_holes(spec)

    def objects(self) -> list[str]:
        return list(self.after["objects"])

    def kind(self, obj: str) -> str:
        return str(self._kinds[obj])

    def presses(self, button: str) -> int:
        return int(self.after["buttons"][button]["presses"])

    def presses_at_start(self, button: str) -> int:
        return int(self.before["buttons"][button]["presses"])

    def on(self, obj: str, target: str) -> bool:
        if "#" in target:
            b, idx = target.split("#")
            return self.occupant(b, _hole([int(i) for i in idx.split(",")])) == obj
        o = self.after["objects"][obj]
        t = self.after["objects"][target]
        tspec = next(x for x in all_objects(self.spec) if x.id == target)
        if self.after["robot"]["holding"] == obj:
            return False
        p, c = np.asarray(o["position"]), np.asarray(t["position"])
        from semkin.core.se3 import quat_to_matrix

        R = quat_to_matrix(t["quaternion"])
        local = R.T @ (p - c)
        ex, ey, ez = tspec.extents
        return bool(abs(local[0]) <= ex / 2 + 0.005 and abs(local[1]) <= ey / 2 + 0.005 and -0.01 <= local[2] <= ez + 0.03)

    def _support(self, obj: str, state: dict[str, Any], contacts: dict[str, str | None] | None) -> str | None:
        for key, (board, _idx, xy, top) in self._holes.items():  # a peg seated in a hole rests on the hole
            if self.kind(obj) == "peg" and self._in_hole(state, obj, board, xy, top):
                return key
        if contacts is not None:
            s = contacts.get(obj)
            return None if s in (None, "table") else s
        return None

    def resting_on(self, obj: str) -> str | None:
        if self.after["robot"]["holding"] == obj:
            return "the gripper"
        return self._support(obj, self.after, self.support_after)

    def initial_support(self, obj: str) -> str | None:
        return self._support(obj, self.before, self.support_before)

    def position(self, obj: str) -> np.ndarray:
        return np.asarray(self.after["objects"][obj]["position"], float)[:2]

    def start_position(self, obj: str) -> np.ndarray:
        return np.asarray(self.before["objects"][obj]["position"], float)[:2]

    def displacement(self, obj: str) -> np.ndarray:
        return self.position(obj) - self.start_position(obj)

    def tilt_rad(self, obj: str) -> float:
        from semkin.core.se3 import quat_to_matrix

        a = quat_to_matrix(self.before["objects"][obj]["quaternion"])[:, 2]
        b = quat_to_matrix(self.after["objects"][obj]["quaternion"])[:, 2]
        return float(math.acos(max(-1.0, min(1.0, float(a @ b)))))

    def moved_ever(self, obj: str) -> bool:
        if self.moved is not None:
            return obj in self.moved
        return any(e.get("object") == obj for e in self.events) or float(np.linalg.norm(self.displacement(obj))) > 0.005

    def filled(self, board: str) -> set[tuple[int, ...]]:
        return {_hole(h) for h in self.after["pegboards"][board]["filled"]}

    def filled_at_start(self, board: str) -> set[tuple[int, ...]]:
        return {_hole(h) for h in self.before["pegboards"][board]["filled"]}

    def insert_order(self, board: str) -> list[tuple[int, ...]]:
        return [_hole(e["hole"]) for e in self.events if e["type"] == "insert" and e.get("on") == board]

    def _in_hole(self, state: dict[str, Any], obj: str, board: str, xy: tuple[float, float], top: float) -> bool:
        p = np.asarray(state["objects"][obj]["position"], float)
        r = self.spec.object(board).hole_size / 2
        return bool(math.hypot(p[0] - xy[0], p[1] - xy[1]) <= r and p[2] < top)

    def occupant(self, board: str, hole: tuple[int, ...]) -> str | None:
        _b, _idx, xy, top = self._holes[hole_key(board, hole)]
        for oid, k in self._kinds.items():
            if k == "peg" and self._in_hole(self.after, oid, board, xy, top):
                return oid
        return None

    def at_home(self) -> bool:
        return bool(self.after["robot"]["at_home"])

    def home_first(self) -> bool:
        return bool(self._home_first)


def initial_filled(spec: SceneSpec) -> dict[str, set[tuple[int, ...]]]:
    return {o.id: set(spec.filled_holes(o)) for o in spec.objects if o.kind == "pegboard"}


def gt_holes(spec: SceneSpec) -> dict[str, tuple[str, tuple[int, ...], tuple[float, float], float]]:
    """Ground-truth holes by key ``"<board>#<index>"``: (board id, index, world xy, board top z)."""
    out = {}
    for o in spec.objects:
        if o.kind == "pegboard":
            top = o.pose[2] + o.extents[2]
            for idx, xy in hole_world_xy(o).items():
                out[f"{o.id}#{','.join(str(i) for i in idx)}"] = (o.id, idx, xy, top)
    return out


# --- the dev corpus's wording --------------------------------------------------------------------------------
#: Which dev-corpus entries (expect ok) match a family: by class, or by the kind of their conditions.
CORPUS_MATCH: dict[str, Any] = {
    "open_world": lambda e, k: e.cls == "basic",
    "pegboard": lambda e, k: e.cls == "pegboard",
    "boards_any": lambda e, k: e.cls == "pegboard",
    "quantified": lambda e, k: e.cls == "quantified",
    "colour_match": lambda e, k: e.cls == "filters",
    "towers": lambda e, k: "stacked" in k,
    "rows": lambda e, k: "between" in k,
    "corners": lambda e, k: "at_location" in k and any("_" in str(_arg(c).get("location", "")) and
                                                       "middle" not in str(_arg(c).get("location", ""))
                                                       for c in e.goal if isinstance(_arg(c), dict)),
    "positions": lambda e, k: "at_location" in k,
    "offsets": lambda e, k: "at_offset" in k,
    "return": lambda e, k: "returned" in k,
    "repetition": lambda e, k: e.cls == "repetition",
    "conditionals": lambda e, k: e.cls == "conditionals",
    "containers": lambda e, k: k.count("on") >= 2,
}


def _arg(cond: Any) -> Any:
    (_k, v), = cond.items()
    return v


def corpus_trial(family: str, index: int, seed: int) -> Trial | None:
    """Trial ``index`` of ``family`` worded by the dev corpus (``semkin/bench/corpus/dev``; the held
    part is never read): an expect-ok entry that matches the family, drawn for (seed, family), with
    its own scene file and its goal as typed conditions. None when no entry matches (spread scenes
    and meshes have none): the caller falls back to the generator's template."""
    from semkin.bench.corpus_bench import CORPUS_DIR, _condition, scene_path

    match = CORPUS_MATCH.get(family)
    if match is None:
        return None
    entries = [e for e in _dev_corpus() if e.expect == "ok" and match(e, [_condition(c)[0] for c in e.goal])]
    if not entries:
        return None
    order = np.random.default_rng([seed, FAMILY_SEED[family], 7]).permutation(len(entries))
    e = entries[int(order[index % len(entries)])]
    import yaml

    data = yaml.safe_load(scene_path(e.scene, CORPUS_DIR).read_text())
    goal = [G.from_corpus(c, e.ordered) for c in e.goal]
    return Trial(family, index, seed, data, e.command, G.names(goal), goal, tags=[e.cls], source=f"corpus:{e.id}")


_DEV: list[Any] = []


def _dev_corpus() -> list[Any]:
    from semkin.bench.corpus_bench import load_corpus

    if not _DEV:
        _DEV.extend(load_corpus("dev"))
    return _DEV
