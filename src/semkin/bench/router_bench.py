"""``semkin bench router``: routers scored on generated commands over random symbolic scenes.

Each family draws commands whose meaning the generator knows (it built the scene): the intended
goal (a press, a placement, a push, pegs in exactly these holes, in this order) or the intended
refusal (``clarify`` with these candidates, ``infeasible``). A router's plan is applied to the
symbolic world (:mod:`semkin.library.symbolic`); it scores when it reaches the goal with no step
nobody asked for. Expected pegboard holes are computed here from the hole indices, independently
of the rules router's region code.

Metrics per family: ``accuracy`` (goal reached, or the right refusal with the right candidates),
``refused`` (how often a goal family was refused), ``latency_ms`` (median, p95). Overall:
``translation_accuracy`` (goal families), ``refusal_accuracy`` (ambiguous and impossible).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from semkin.core.palette import PALETTE
from semkin.library import (
    AtHome,
    FilledHoles,
    Goal,
    InOrder,
    PlacedOn,
    Pressed,
    Pushed,
    SymbolicWorld,
    reaches,
)
from semkin.perception.types import Mark, PerceivedScene
from semkin.semantics.instance import TaskInstance
from semkin.semantics.router import Router, make_router
from semkin.semantics.rules.lexicon import NOUNS
from semkin.semantics.synthetic import ObjectSpec, TopDownCamera, build_scene

log = logging.getLogger(__name__)

GOAL_FAMILIES = ("pick_place_attribute", "press", "superlative", "position", "push", "sequence", "pegboard")
REFUSAL_FAMILIES = ("ambiguous", "impossible")
FAMILIES = GOAL_FAMILIES + REFUSAL_FAMILIES

PICK_NOUNS = {"box": ["cube", "block"], "sphere": ["ball", "sphere"], "cylinder": ["cylinder", "can"],
              "rod": ["pen", "pencil", "marker", "stylus", "rod"]}
PLACE_NOUNS = {"plate": ["plate", "pad", "board"], "bowl": ["bowl", "basin"], "tray": ["tray", "bin", "box", "dustpan"]}
PREPS = {"plate": ["on", "onto"], "bowl": ["in", "into"], "tray": ["in", "into"]}
COLORS = [c for c in PALETTE if c not in ("gray",)]
X_RANGE, Y_RANGE = (0.27, 0.78), (-0.42, 0.42)


@dataclass(frozen=True)
class Case:
    family: str
    command: str
    goal: Goal | None = None  # None: a refusal is expected
    status: str = "ok"  # ok | clarify | infeasible
    candidates: frozenset[int] | None = None  # for clarify: exactly these


# --- random scenes ------------------------------------------------------------------------------------
def _size(rng: np.random.Generator, shape: str) -> tuple[float, float, float]:
    u = rng.uniform
    if shape == "box":
        s = u(0.025, 0.06)
        return (s, s, s)
    if shape == "sphere":
        d = u(0.03, 0.06)
        return (d, d, d)
    if shape == "cylinder":
        d = u(0.03, 0.05)
        return (d, d, u(0.04, 0.10))
    if shape == "rod":
        d = u(0.008, 0.015)
        return (u(0.10, 0.18), d, d)
    if shape == "plate":
        s = u(0.10, 0.15)
        return (s, s, 0.01)
    if shape == "bowl":
        d = u(0.10, 0.13)
        return (d, d, 0.05)
    if shape == "tray":
        return (u(0.16, 0.20), u(0.11, 0.14), 0.05)
    if shape == "button":
        return (0.05, 0.05, 0.03)
    return (0.015, 0.015, 0.04)  # peg


class _Placer:
    """Non-overlapping footprints (circles of the half diagonal plus a margin) on the table."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.placed: list[tuple[float, float, float]] = []

    def place(self, radius: float, x_range: tuple[float, float] = X_RANGE,
              y_range: tuple[float, float] = Y_RANGE) -> tuple[float, float] | None:
        for _ in range(200):
            x = float(self.rng.uniform(x_range[0] + radius, x_range[1] - radius))
            y = float(self.rng.uniform(y_range[0] + radius, y_range[1] - radius))
            if all((x - a) ** 2 + (y - b) ** 2 > (radius + r + 0.01) ** 2 for a, b, r in self.placed):
                self.placed.append((x, y, radius))
                return x, y
        return None


def random_objects(rng: np.random.Generator, kind: str = "table") -> list[ObjectSpec]:
    """A random scene: ``table`` (objects only) or ``board`` (a pegboard, loose pegs, a few objects)."""
    placer = _Placer(rng)
    objs: list[ObjectSpec] = []
    if kind == "board":
        if rng.random() < 0.7:
            rows, cols = int(rng.integers(3, 6)), int(rng.integers(3, 6))
            if rng.random() < 0.5:
                cols = rows
            layout: dict[str, Any] = {"type": "grid", "rows": rows, "cols": cols, "pitch": 0.04}
            cells: list[tuple[int, ...]] = [(r, c) for r in range(rows) for c in range(cols)]
            n_holes = rows * cols
        else:
            n = int(rng.choice([8, 12]))
            layout = {"type": "circle", "holes": n, "radius": 0.08}
            cells = [(k,) for k in range(n)]
            n_holes = n
        n_filled = int(rng.choice([0, 1, 1, 1, 2, 3]))
        filled = [cells[i] for i in rng.choice(len(cells), size=n_filled, replace=False)]
        xy = placer.place(0.16, (0.45, 0.78), (-0.25, 0.25))
        assert xy is not None
        objs.append(ObjectSpec("board", str(rng.choice(["brown", "white", "gray"])), xy, (), layout=layout,
                               filled=tuple(filled)))
        n_pegs = int(rng.integers(3, n_holes + 2))
        peg_colors = list(rng.choice(["red", "blue", "yellow", "green"], size=2, replace=False))
        for _ in range(n_pegs):
            p = placer.place(0.012, (0.25, 0.45), Y_RANGE)
            if p is None:
                break
            objs.append(ObjectSpec("peg", str(rng.choice(peg_colors)), p, _size(rng, "peg")))
        n_other = int(rng.integers(0, 3))
    else:
        n_other = int(rng.integers(5, 10))
    shapes = ["box", "box", "sphere", "cylinder", "rod", "plate", "bowl", "tray", "button"]
    for _ in range(n_other):
        shape = str(rng.choice(shapes))
        size = _size(rng, shape)
        p = placer.place(float(np.hypot(size[0], size[1]) / 2))
        if p is None:
            continue
        yaw = float(rng.uniform(-0.6, 0.6)) if shape in ("rod", "tray", "box") else 0.0
        objs.append(ObjectSpec(shape, str(rng.choice(COLORS)), p, size, yaw=yaw))
    return objs


def random_scene(rng: np.random.Generator, kind: str = "table", camera: TopDownCamera | None = None) -> PerceivedScene:
    return build_scene(random_objects(rng, kind), camera=camera)


# --- command generators ------------------------------------------------------------------------------
def _marks(scene: PerceivedScene, *shapes: str) -> list[Mark]:
    return [m for m in scene.marks if m.shape in shapes]


def _unique_color(scene: PerceivedScene, m: Mark, noun: str) -> bool:
    """Whether '<colour> <noun>' names only ``m`` among the marks the noun can mean."""
    shapes = NOUNS[noun]
    return [o.id for o in scene.marks if o.shape in shapes and o.color == m.color] == [m.id]


def _loose_pegs(scene: PerceivedScene) -> list[Mark]:
    w = SymbolicWorld.from_scene(scene)
    return [scene.mark(i) for i in w.loose_pegs()]


def _pick_target(scene: PerceivedScene, rng: np.random.Generator, exclude: int) -> tuple[Mark, str, str] | None:
    opts = []
    for shape, nouns in PLACE_NOUNS.items():
        for m in _marks(scene, shape):
            for n in nouns:
                if m.id != exclude and _unique_color(scene, m, n if not (n == "box") else "tray"):
                    if n == "box" and _marks(scene, "box") and not _marks(scene, "tray"):
                        continue
                    opts.append((m, n, str(rng.choice(PREPS[shape]))))
    if not opts:
        return None
    return opts[int(rng.integers(len(opts)))]


def _place_phrase(rng: np.random.Generator, obj: str, prep: str, target: str) -> str:
    forms = [f"put {obj} {prep} {target}", f"place {obj} {prep} {target}", f"pick up {obj} and put it {prep} {target}",
             f"grab {obj}, then drop it {prep} {target}", f"move {obj} {prep} {target}", f"take {obj} and place it {prep} {target}"]
    return forms[int(rng.integers(len(forms)))]


def gen_pick_place(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    opts = [(m, n) for shape, nouns in PICK_NOUNS.items() for m in _marks(scene, shape) for n in nouns
            if _unique_color(scene, m, n)]
    if not opts:
        return None
    m, n = opts[int(rng.integers(len(opts)))]
    t = _pick_target(scene, rng, m.id)
    if t is None:
        return None
    tm, tn, prep = t
    cmd = _place_phrase(rng, f"the {m.color} {n}", prep, f"the {tm.color} {tn}")
    return Case("pick_place_attribute", cmd, PlacedOn(m.id, tm.id))


def gen_press(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    opts = [m for m in _marks(scene, "button") if _unique_color(scene, m, "button")]
    if not opts:
        return None
    m = opts[int(rng.integers(len(opts)))]
    verb = str(rng.choice(["press", "hit", "push", "tap", "please press"]))
    return Case("press", f"{verb} the {m.color} button", Pressed(m.id))


def _volume(m: Mark) -> float:
    a, b, h = m.extents_m
    return a * b * h


def gen_superlative(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    words = [("biggest", _volume, 1), ("largest", _volume, 1), ("smallest", _volume, -1), ("tallest", lambda m: m.extents_m[2], 1),
             ("longest", lambda m: m.extents_m[0], 1)]
    opts = []
    for shape, nouns in PICK_NOUNS.items():
        group = _marks(scene, shape)
        if len(group) < 2:
            continue
        for word, key, sign in words:
            if word == "longest" and shape != "rod":
                continue
            vals = sorted((sign * key(m), m.id) for m in group)[::-1]
            if vals[0][0] - vals[1][0] > 0.25 * max(abs(vals[0][0]), abs(vals[1][0])):
                opts.append((word, str(rng.choice(nouns)), scene.mark(vals[0][1])))
    if not opts:
        return None
    word, noun, m = opts[int(rng.integers(len(opts)))]
    t = _pick_target(scene, rng, m.id)
    if t is None:
        return None
    tm, tn, prep = t
    return Case("superlative", _place_phrase(rng, f"the {word} {noun}", prep, f"the {tm.color} {tn}"), PlacedOn(m.id, tm.id))


def gen_position(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    opts: list[tuple[str, Mark]] = []
    for shape, nouns in PICK_NOUNS.items():
        group = _marks(scene, shape)
        noun = str(rng.choice(nouns))
        if len(group) >= 2:
            ys = sorted(group, key=lambda m: -m.position[1])  # left first
            if ys[0].position[1] - ys[1].position[1] > 0.03:
                opts.append((f"the leftmost {noun}", ys[0]))
            if ys[-2].position[1] - ys[-1].position[1] > 0.03:
                opts.append((f"the rightmost {noun}", ys[-1]))
            xs = sorted(group, key=lambda m: -m.position[0])
            if xs[0].position[0] - xs[1].position[0] > 0.03:
                opts.append((f"the topmost {noun}", xs[0]))
        if len(group) >= 3:
            ys = sorted(group, key=lambda m: m.position[1])  # right first
            if ys[1].position[1] - ys[0].position[1] > 0.03 and ys[2].position[1] - ys[1].position[1] > 0.03:
                opts.append((f"the second {noun} from the right", ys[1]))
        for land in scene.marks:
            if land.shape not in ("bowl", "tray", "plate", "button") or not _unique_color(scene, land, land.shape):
                continue
            if len(group) < 2:
                continue
            d = sorted((float(np.linalg.norm(m.position[:2] - land.position[:2])), m.id) for m in group)
            if d[1][0] - d[0][0] > 0.03:
                opts.append((f"the {noun} closest to the {land.color} {land.shape}", scene.mark(d[0][1])))
    if not opts:
        return None
    phrase, m = opts[int(rng.integers(len(opts)))]
    t = _pick_target(scene, rng, m.id)
    if t is None:
        return None
    tm, tn, prep = t
    return Case("position", _place_phrase(rng, phrase, prep, f"the {tm.color} {tn}"), PlacedOn(m.id, tm.id))


def _push_clause(scene: PerceivedScene, rng: np.random.Generator) -> tuple[str, Goal] | None:
    opts = [(m, n) for shape, nouns in PICK_NOUNS.items() for m in _marks(scene, shape) for n in nouns
            if _unique_color(scene, m, n)]
    if not opts:
        return None
    m, n = opts[int(rng.integers(len(opts)))]
    direction = str(rng.choice(["left", "right", "forward", "back"]))
    cm = int(rng.integers(2, 21))
    verb = str(rng.choice(["push", "slide", "nudge", "shift"]))
    form = int(rng.integers(3))
    cmd = (f"{verb} the {m.color} {n} {direction} {cm} cm", f"{verb} the {m.color} {n} {cm} centimeters {direction}",
           f"{verb} the {m.color} {n} {direction} by {cm} cm")[form]
    if direction in ("left", "right") and form == 1:
        cmd = f"{verb} the {m.color} {n} {cm} cm to the {direction}"
    return cmd, Pushed(m.id, direction, cm / 100)


def gen_push(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    got = _push_clause(scene, rng)
    return None if got is None else Case("push", got[0], got[1])


def gen_sequence(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    parts: list[tuple[str, Goal]] = []
    for _ in range(int(rng.integers(2, 4))):
        kind = str(rng.choice(["press", "place", "push"]))
        c: Case | None = {"press": gen_press, "place": gen_pick_place, "push": gen_push}[kind](scene, rng)
        if c is None or c.goal is None:
            continue
        if any(type(g) is type(c.goal) and g == c.goal for _, g in parts):
            continue
        parts.append((c.command, c.goal))
    if len(parts) < 2:
        return None
    # Each later clause sees the state after the earlier ones; keep objects distinct so the
    # generated references stay true (a pushed object may no longer be the leftmost, ...).
    touched = [getattr(g, "object", getattr(g, "button", None)) for _, g in parts]
    if len(set(touched)) < len(touched):
        return None
    goals: list[Goal] = [g for _, g in parts]
    cmds = [c for c, _ in parts]
    if rng.random() < 0.5:
        cmds.insert(0, str(rng.choice(["start from home", "go home", "first go to the home position"])))
        goals.insert(0, AtHome())
    if rng.random() < 0.6:
        cmds.append(str(rng.choice(["return home", "go back home", "finally go home"])))
        goals.append(AtHome())
    joiner = str(rng.choice([", then ", ". ", "; ", " and then ", ", after that "]))
    return Case("sequence", joiner.join(cmds), InOrder(tuple(goals)))


def _grid_regions(rows: int, cols: int, rng: np.random.Generator) -> list[tuple[str, Callable[[int, int], bool]]]:
    out: list[tuple[str, Callable[[int, int], bool]]] = [
        ("the top row", lambda r, c: r == 0), ("the bottom row", lambda r, c: r == rows - 1),
        ("the left column", lambda r, c: c == 0), ("the right column", lambda r, c: c == cols - 1),
        ("the upper half", lambda r, c: r < rows // 2), ("the lower half", lambda r, c: r >= rows - rows // 2),
        ("the left half", lambda r, c: c < cols // 2), ("the right half", lambda r, c: c >= cols - cols // 2),
        ("the corners", lambda r, c: r in (0, rows - 1) and c in (0, cols - 1)),
        ("the border", lambda r, c: r in (0, rows - 1) or c in (0, cols - 1)),
        ("the top left corner", lambda r, c: (r, c) == (0, 0)),
        ("the bottom right corner", lambda r, c: (r, c) == (rows - 1, cols - 1)),
        ("the second row from the bottom", lambda r, c: r == rows - 2),
        ("all the empty holes", lambda r, c: True),
    ]
    k = int(rng.integers(rows))
    out.append((f"row {k + 1}", lambda r, c: r == k))  # as people count: row 1 is the top row
    if rows % 2:
        out.append(("the middle row", lambda r, c: r == rows // 2))
    if cols % 2:
        out.append(("the middle column", lambda r, c: c == cols // 2))
    if rows == cols:
        out += [("the diagonal", lambda r, c: r == c), ("the anti-diagonal", lambda r, c: r + c == cols - 1),
                ("both diagonals", lambda r, c: r == c or r + c == cols - 1)]
    if rows >= 3 and cols >= 3:
        out.append(("the inner holes", lambda r, c: 0 < r < rows - 1 and 0 < c < cols - 1))
    return out


def gen_pegboard(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    boards = _marks(scene, "board")
    if len(boards) != 1:
        return None
    board = boards[0]
    holes = [m for m in scene.marks if m.shape == "hole" and m.board == board.id]
    loose = _loose_pegs(scene)
    verbs = ["fill {r}", "put pegs in {r}", "insert pegs into {r}", "fill {r} with pegs"]
    assert board.layout is not None
    if board.layout["type"] == "grid":
        rows, cols = int(board.layout["rows"]), int(board.layout["cols"])
        regions = _grid_regions(rows, cols, rng)
        filled = [h for h in holes if h.filled]
        if len(filled) == 1:
            fr, fc = filled[0].index  # type: ignore[misc]
            regions.append(("the holes adjacent to the filled one", lambda r, c: abs(r - fr) + abs(c - fc) == 1))
        name, pred = regions[int(rng.integers(len(regions)))]
        want = [h for h in sorted(holes, key=lambda h: h.index or ()) if pred(*h.index) and not h.filled]  # type: ignore[misc]
        if not want or len(want) > len(loose):
            return None
        if name.startswith("the top left") or name.startswith("the bottom right"):
            cmd = f"put a peg in {name}"
        elif rng.random() < 0.25 and len(want) > 2:
            n = int(rng.integers(1, len(want)))
            want = want[:n]  # reading order
            cmd = f"fill {n} holes in {name}" if not name.startswith("all") else f"fill {n} holes"
        else:
            cmd = str(rng.choice(verbs)).format(r=name)
        return Case("pegboard", cmd, FilledHoles(frozenset(h.id for h in want)))
    n = int(board.layout["holes"])
    by_k = {h.index[0]: h for h in holes}  # type: ignore[index]
    start = int(rng.choice([0, 3, 6, 9]))
    direction = str(rng.choice(["clockwise", "counterclockwise"]))
    seq = [(start * n // 12 + (i if direction == "clockwise" else -i)) % n for i in range(n)]
    empty_seq = [k for k in seq if not by_k[k].filled]
    count = int(rng.integers(1, max(2, min(len(empty_seq), len(loose)) + 1)))
    if not empty_seq or count > len(loose) or count > len(empty_seq):
        return None
    start_txt = "" if start == 0 and rng.random() < 0.5 else f" starting at {start or 12} o'clock"
    kinds = [("order", f"fill {count} holes {direction}{start_txt}", empty_seq[:count])]
    odd = [k for k in range(0, n, 2) if not by_k[k].filled]
    if odd and len(odd) <= len(loose):
        kinds.append(("every_other", "fill every other hole", odd))
    h = int(rng.choice([3, 6, 9, 12]))
    k = (h % 12) * n // 12
    if not by_k[k].filled:
        kinds.append(("clock", f"put a peg in the hole at {h} o'clock", [k]))
    _, cmd, ks = kinds[int(rng.integers(len(kinds)))]
    return Case("pegboard", cmd, FilledHoles(frozenset(by_k[k].id for k in ks)))


def gen_ambiguous(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    opts: list[tuple[str, frozenset[int], int]] = []
    for nouns in PICK_NOUNS.values():
        noun = str(rng.choice(nouns))
        same: dict[str, list[Mark]] = {}
        for m in scene.marks:
            if m.shape in NOUNS[noun]:
                same.setdefault(m.color, []).append(m)
        for color, ms in same.items():
            if len(ms) >= 2:
                opts.append((f"the {color} {noun}", frozenset(m.id for m in ms), ms[0].id))
    buttons = _marks(scene, "button")
    if len(buttons) >= 2:
        opts.append(("__press__", frozenset(m.id for m in buttons), -1))
    if not opts:
        return None
    phrase, cands, first = opts[int(rng.integers(len(opts)))]
    if phrase == "__press__":
        return Case("ambiguous", "press the button", None, "clarify", cands)
    t = _pick_target(scene, rng, first)
    if t is None or t[0].id in cands:
        return None
    tm, tn, prep = t
    return Case("ambiguous", _place_phrase(rng, phrase, prep, f"the {tm.color} {tn}"), None, "clarify", cands)


def gen_impossible(scene: PerceivedScene, rng: np.random.Generator) -> Case | None:
    opts: list[str] = []
    present = {(m.shape, m.color) for m in scene.marks}
    for shape, nouns in PICK_NOUNS.items():
        noun = str(rng.choice(nouns))
        # Every shape the noun can name must be missing in that colour ("the cylinder" also names pegs).
        named = set(NOUNS.get(noun, (shape,))) | {shape}
        missing = [c for c in COLORS if not any((s, c) in present for s in named)
                   and not (shape == "box" and ("tray", c) in present)
                   and not (noun == "cylinder" and ("peg", c) in present)]
        if missing:
            t = _pick_target(scene, rng, -1)
            if t is not None:
                opts.append(_place_phrase(rng, f"the {rng.choice(missing)} {noun}", t[2], f"the {t[0].color} {t[1]}"))
    got = _push_clause(scene, rng)
    if got is not None:
        cmd, goal = got
        assert isinstance(goal, Pushed)
        opts.append(cmd.replace(f"{round(goal.distance * 100)} c", f"{int(rng.integers(30, 80))} c"))
    boxes = [m for m in _marks(scene, "box") if _unique_color(scene, m, "cube")]
    if boxes:
        opts.append(f"press the {boxes[0].color} cube")
    boards = _marks(scene, "board")
    if len(boards) == 1 and boards[0].layout is not None:
        lay = boards[0].layout
        holes = [m for m in scene.marks if m.shape == "hole" and m.board == boards[0].id]
        loose = _loose_pegs(scene)
        if lay["type"] == "grid":
            opts.append(f"fill row {int(lay['rows']) + 1 + int(rng.integers(0, 3))}")  # 1-based: row rows+1 is off the board
            corner = next(h for h in holes if h.index == (0, 0))
            if corner.filled:
                opts.append("put a peg in the top left corner")
            empty = [h for h in holes if not h.filled]
            if len(empty) > len(loose):
                opts.append("fill all the empty holes")
        else:
            opts.append("fill the top row")
    if not opts:
        return None
    return Case("impossible", opts[int(rng.integers(len(opts)))], None, "infeasible")


GENERATORS: dict[str, tuple[Callable[[PerceivedScene, np.random.Generator], Case | None], str]] = {
    "pick_place_attribute": (gen_pick_place, "table"), "press": (gen_press, "table"),
    "superlative": (gen_superlative, "table"), "position": (gen_position, "table"), "push": (gen_push, "table"),
    "sequence": (gen_sequence, "table"), "pegboard": (gen_pegboard, "board"), "ambiguous": (gen_ambiguous, "table"),
    "impossible": (gen_impossible, "any"),
}


def generate_cases(seed: int, per_family: int = 20, n_scenes: int = 8, families: Sequence[str] = FAMILIES,
                   camera: TopDownCamera | None = None) -> list[tuple[Case, PerceivedScene]]:
    """``per_family`` cases per family over ``n_scenes`` random scenes of each kind (seeded)."""
    rng = np.random.default_rng(seed)
    scenes = {k: [random_scene(rng, k, camera) for _ in range(n_scenes)] for k in ("table", "board")}
    out: list[tuple[Case, PerceivedScene]] = []
    for fam in families:
        gen, kind = GENERATORS[fam]
        pool = scenes["table"] + scenes["board"] if kind == "any" else scenes[kind]
        got, tries = 0, 0
        while got < per_family and tries < per_family * 40:
            tries += 1
            scene = pool[int(rng.integers(len(pool)))]
            case = gen(scene, rng)
            if case is not None:
                out.append((case, scene))
                got += 1
        if got < per_family:
            log.warning("family %s: only %d of %d cases", fam, got, per_family)
    return out


def score(case: Case, inst: TaskInstance, scene: PerceivedScene) -> str | None:
    """None when ``inst`` is right for ``case``; otherwise why not."""
    if case.goal is not None:
        return reaches(inst, case.goal, SymbolicWorld.from_scene(scene))
    if inst.status != case.status:
        return f"expected {case.status}, got {inst.status}" + (f" ({inst.reason})" if inst.reason else f": {inst}")
    if case.candidates is not None and frozenset(inst.candidates) != case.candidates:
        return f"candidates {sorted(inst.candidates)}, expected {sorted(case.candidates)}"
    return None


def run_router_bench(seed: int = 0, per_family: int = 20, router: Router | None = None, n_scenes: int = 8,
                     max_failures: int = 10) -> dict[str, Any]:
    router = router or make_router("rules")
    t0 = time.perf_counter()
    cases = generate_cases(seed, per_family, n_scenes)
    gen_s = time.perf_counter() - t0
    per: dict[str, dict[str, Any]] = {f: {"n": 0, "correct": 0, "refused": 0, "lat": []} for f in FAMILIES}
    failures: list[dict[str, Any]] = []
    for case, scene in cases:
        t = time.perf_counter()
        try:
            inst = router.route(case.command, scene)
            err = score(case, inst, scene)
        except Exception as e:  # a router that raises scores as wrong; the bench goes on
            inst, err = None, f"{type(e).__name__}: {e}"
        dt = (time.perf_counter() - t) * 1000
        f = per[case.family]
        f["n"] += 1
        f["lat"].append(dt)
        f["correct"] += err is None
        f["refused"] += inst is not None and inst.status != "ok"
        if err is not None and len(failures) < max_failures:
            failures.append({"family": case.family, "command": case.command, "why": err[:300]})
    fams = {}
    for name, f in per.items():
        lat = np.array(f["lat"]) if f["lat"] else np.zeros(1)
        fams[name] = {"n": f["n"], "accuracy": round(f["correct"] / max(1, f["n"]), 4),
                      **({"refused": round(f["refused"] / max(1, f["n"]), 4)} if name in GOAL_FAMILIES else {}),
                      "latency_ms": {"median": round(float(np.median(lat)), 3), "p95": round(float(np.percentile(lat, 95)), 3)}}

    def acc(names: Sequence[str]) -> float:
        n = sum(per[x]["n"] for x in names)
        return round(sum(per[x]["correct"] for x in names) / max(1, n), 4)

    all_lat = np.array([v for f in per.values() for v in f["lat"]] or [0.0])
    return {"bench": "router", "router": router.name, "seed": seed, "cases": len(cases), "per_family": per_family,
            "translation_accuracy": acc(GOAL_FAMILIES), "refusal_accuracy": acc(REFUSAL_FAMILIES),
            "latency_ms": {"median": round(float(np.median(all_lat)), 3), "p95": round(float(np.percentile(all_lat, 95)), 3)},
            "generate_s": round(gen_s, 2), "families": fams, "failures": failures}
