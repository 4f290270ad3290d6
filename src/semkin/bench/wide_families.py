"""The paper study's wider families: commands and scenes beyond the paper's two scenarios.

Each family is a seeded generator ``(rng, index, seed) -> Trial | None`` (None: this draw does not
give a trial; the caller draws again). Scenes come from :mod:`semkin.bench.random_scenes`
(open-world tables, boards of any colour, yaw, fill and layout, mesh objects), with objects added
where a family needs them (a second plate of a colour, a third cube). Nothing is left out because
the pipeline cannot do it yet: a family whose primitive is being built elsewhere (``place_at`` at
``start of N`` for *return*, re-perception for *towers*) scores what it scores. Goals are typed
conditions (:mod:`semkin.bench.goals`) scored on the simulator's final state; every goal is false
at the start. Families:

==================  ================================================================================
``quantified``      "put all the red objects in the tray", "put every cube on the plate", "both ..."
``colour_match``    "put each block on the plate of the same colour" (plates of the blocks' colours)
``towers``          a tower of 2-3 blocks, bottom first ("stack A on B", "build a tower of A, B, C")
``rows``            "put A between B and C" (a row of three)
``corners``         "put A in the top left corner of the table" (the workspace's corner cells)
``positions``       "move A to the centre / the bottom middle of the table" (the workspace's cells)
``offsets``         "put A 10 cm to the left of B"
``return``          "put A in B, then put it back where it was"; "push A ..., then put it back"
``repetition``      "press the red button three times"; "push A left 3 cm twice"
``conditionals``    "if there is a red cube, put it in the bowl; otherwise press the button"
``containers``      several objects into one container ("put A and B in the tray")
``spread``          a pick-and-place or a press in a scene spread over the whole workspace (objects
                    outside the observe view too)
``boards_any``      the pegboard regions on a board of any colour, yaw (0-360 deg), fill and layout
``mesh``            a mesh object (mug, bottle, banana, ...) put on a plate or in a container
==================  ================================================================================
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from semkin.bench import goals as G
from semkin.bench.random_scenes import random_scene
from semkin.bench.scenarios import (
    DIRECTION_XY,
    NOUNS,
    PICK_KINDS,
    PUSH_KINDS,
    Trial,
    _join,
    _pegboard,
    _push_clear,
    _refer,
    _try_add,
    all_objects,
    fits_on,
    graspable,
)
from semkin.core.polygons import penetration, rectangle
from semkin.sim.scene_file import SceneObject, SceneSpec, footprint, parse_scene

WIDE_FAMILIES = ("quantified", "colour_match", "towers", "rows", "corners", "positions", "offsets", "return",
                 "repetition", "conditionals", "containers", "spread", "boards_any", "mesh")
MESH_NOUNS = {"mug": "mug", "bottle": "bottle", "banana": "banana", "l_block": "L-shaped block", "ring": "ring",
              "screwdriver": "screwdriver"}
TIMES = {2: "twice", 3: "three times"}
#: The whole workspace (the named-location rectangle) for ``spread`` scenes.
SPREAD_X = (0.27, 0.73)
SPREAD_Y = (-0.38, 0.38)


def _world(rng: np.random.Generator, name: str) -> dict[str, Any]:
    return random_scene(rng, "open_world", name=name).model_dump(mode="json", exclude_none=True)


def _picks(spec: SceneSpec) -> list[SceneObject]:
    return [o for o in spec.objects if o.kind in PICK_KINDS and o.pose[2] == 0 and graspable(o, spec)]


def _kind(objs: list[SceneObject], kinds: tuple[str, ...]) -> list[SceneObject]:
    return [o for o in objs if o.kind in kinds]


def _pick(rng: np.random.Generator, xs: list[Any]) -> Any:
    return xs[int(rng.integers(len(xs)))]


def _prep(t: SceneObject) -> str:
    return "on" if t.kind in ("plate", "box") else "in"


def _new_box(rng: np.random.Generator, color: str, oid: str) -> dict[str, Any]:
    s = [round(float(rng.uniform(0.025, 0.04)), 4) for _ in range(2)] + [round(float(rng.uniform(0.025, 0.04)), 4)]
    return {"id": oid, "kind": "box", "color": color, "size": s, "pose": [0.0, 0.0, 0.0, round(float(rng.uniform(-1.5, 1.5)), 3)]}


def _colors(spec: SceneSpec) -> set[str]:
    return {o.color for o in spec.objects if isinstance(o.color, str)}


def _trial(family: str, index: int, seed: int, data: dict[str, Any], command: str, goal: list[G.Goal],
           tags: list[str] | None = None) -> Trial:
    return Trial(family, index, seed, data, command, G.names(goal), goal, tags=tags or [])


# --- quantified, colour matching, containers ---------------------------------------------------------------
def quantified(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"quantified_{seed}_{index}")
    spec = parse_scene(data)
    targets = [o for o in spec.objects if o.kind in ("tray", "bowl", "plate")]
    if not targets:
        return None
    t = _pick(rng, targets)
    picks = _picks(spec)
    groups: list[tuple[str, list[SceneObject]]] = []
    # "All the red objects", "both pegs" name every one in the scene: pegs seated in a board too (a
    # group with one that cannot be picked is not offered).
    every = all_objects(spec)
    for c in sorted(_colors(spec)):
        members = [o for o in every if o.color == c and o.id != t.id and o.kind not in ("plate", "bowl", "tray", "pegboard")]
        if len(members) >= 2 and all(o in picks for o in members):
            groups.append((f"all the {c} objects", members))
    for kind in PICK_KINDS:
        members = [o for o in every if o.kind == kind]
        if len(members) >= 2 and all(o in picks for o in members):
            noun = NOUNS[kind][0]
            word = "both" if len(members) == 2 else str(rng.choice(["all the", "every"]))
            groups.append((f"{word} {noun}{'s' if word != 'every' else ''}".replace("boxs", "boxes"), members))
    if not groups:
        # Make one: a second object of a picked one's kind and colour.
        if not picks:
            return None
        o = _pick(rng, picks)
        if not isinstance(o.color, str):
            return None
        new = _try_add(data, _new_box(rng, o.color, "extra_1") if o.kind == "box" else
                       {"id": "extra_1", "kind": o.kind, "color": o.color, "size": list(o.size or o.extents),
                        "pose": [0.0, 0.0, 0.0, 0.0]}, rng)
        return None if new is None else quantified_from(rng, index, seed, new, t.id)
    phrase, members = _pick(rng, groups)
    return _all_into(rng, index, seed, "quantified", data, spec, phrase, members, t)


def quantified_from(rng: np.random.Generator, index: int, seed: int, data: dict[str, Any], tid: str) -> Trial | None:
    spec = parse_scene(data)
    t = spec.object(tid)
    picks = _picks(spec)
    for kind in PICK_KINDS:
        members = [o for o in all_objects(spec) if o.kind == kind]
        if len(members) >= 2 and all(o in picks for o in members):
            noun = NOUNS[kind][0]
            phrase = f"all the {noun}s".replace("boxs", "boxes") if len(members) > 2 else f"both {noun}s"
            return _all_into(rng, index, seed, "quantified", data, spec, phrase, members, t)
    return None


def _room_for(objs: list[SceneObject], t: SceneObject) -> bool:
    """Whether ``objs`` can all lie on / in ``t`` side by side: each fits (``fits_on``), and their
    footprints take at most half of its top (a container's floor, inside the walls)."""
    ex, ey = t.extents[0], t.extents[1]
    inner = (ex - 0.024) * (ey - 0.024) if t.kind in ("tray", "bowl") else ex * ey
    if t.kind == "bowl":
        inner *= math.pi / 4
    return sum(o.extents[0] * o.extents[1] for o in objs) <= 0.5 * inner


def _all_into(rng: np.random.Generator, index: int, seed: int, family: str, data: dict[str, Any], spec: SceneSpec,
              phrase: str, members: list[SceneObject], t: SceneObject) -> Trial | None:
    rt = _refer(t, spec, rng)
    if rt is None or len(members) > 4 or not all(fits_on(o, t, spec) for o in members) or not _room_for(members, t):
        return None
    verb = str(rng.choice(["put", "move", "place"]))
    prep = _prep(t) if verb != "move" else {"on": "onto", "in": "into"}[_prep(t)]
    cmd = f"{verb} {phrase} {prep} {rt}"
    return _trial(family, index, seed, data, cmd, [G.OnTop(o.id, t.id) for o in members])


def colour_match(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"colour_match_{seed}_{index}")
    # Two or three blocks in distinct colours, and a plate of each colour.
    colours = [str(c) for c in rng.choice(["red", "green", "blue", "yellow", "orange", "purple"], size=int(rng.integers(2, 4)),
                                          replace=False)]
    # "Each block" / "every cube" means every box: a box of another colour (no plate matches it)
    # would make the command impossible, so the scene keeps no other boxes.
    data["objects"] = [o for o in data["objects"] if o.get("color") not in colours and o.get("kind") != "box"]
    try:
        parse_scene(data)
    except Exception:  # removing a support can leave a floating object: draw again
        return None
    for c in colours:
        plate = {"id": f"{c}_plate", "kind": "plate", "color": c, "size": [0.11, 0.09, 0.006],
                 "pose": [0.0, 0.0, 0.0, round(float(rng.uniform(-1.5, 1.5)), 3)]}
        for obj in (plate, _new_box(rng, c, f"{c}_block")):
            new = _try_add(data, obj, rng)
            if new is None:
                return None
            data = new
    cmd = str(rng.choice(["put each block on the plate of the same colour", "put every cube on the plate that matches its colour",
                          "sort the blocks onto the plates by colour"]))
    return _trial("colour_match", index, seed, data, cmd, [G.OnTop(f"{c}_block", f"{c}_plate") for c in colours])


def containers(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"containers_{seed}_{index}")
    spec = parse_scene(data)
    boxes = [o for o in spec.objects if o.kind in ("tray", "bowl")]
    if not boxes:
        big = {"id": "big_tray", "kind": "tray", "color": str(rng.choice(["white", "gray", "blue", "brown"])),
               "size": [0.18, 0.14, 0.04], "pose": [0.0, 0.0, 0.0, round(float(rng.uniform(-0.5, 0.5)), 3)]}
        new = _try_add(data, big, rng)
        if new is None:
            return None
        data, spec = new, parse_scene(new)
        boxes = [spec.object("big_tray")]
    t = _pick(rng, boxes)
    picks = [o for o in _picks(spec) if fits_on(o, t, spec)]
    if len(picks) < 2:
        return None
    k = min(len(picks), int(rng.integers(2, 4)))
    chosen = [picks[int(i)] for i in rng.choice(len(picks), size=k, replace=False)]
    if not _room_for(chosen, t):
        return None
    refs = [_refer(o, spec, rng) for o in chosen]
    rt = _refer(t, spec, rng)
    if rt is None or any(r is None for r in refs):
        return None
    names = ", ".join(refs[:-1]) + " and " + str(refs[-1])  # type: ignore[arg-type]
    cmd = f"{rng.choice(['put', 'place', 'pack'])} {names} {_prep(t)} {rt}"
    return _trial("containers", index, seed, data, cmd, [G.OnTop(o.id, t.id) for o in chosen])


# --- arrangements -------------------------------------------------------------------------------------
def _boxes(rng: np.random.Generator, data: dict[str, Any], n: int) -> tuple[dict[str, Any], list[SceneObject]] | None:
    """``n`` graspable blocks on the table in distinct colours (added when the scene has too few)."""
    spec = parse_scene(data)
    have = [o for o in _picks(spec) if o.kind == "box" and isinstance(o.color, str)]
    by_c: dict[str, SceneObject] = {}
    for o in have:
        if sum(p.kind == "box" and p.color == o.color for p in spec.objects) == 1:
            by_c.setdefault(str(o.color), o)
    out = list(by_c.values())[:n]
    k = 0
    while len(out) < n:
        used = {str(o.color) for o in spec.objects if isinstance(o.color, str)}
        free = [c for c in ("red", "green", "blue", "yellow", "orange", "purple", "pink", "cyan") if c not in used]
        if not free:
            return None
        new = _try_add(data, _new_box(rng, free[0], f"block_{k + 1}"), rng)
        if new is None:
            return None
        data, spec = new, parse_scene(new)
        out.append(spec.object(f"block_{k + 1}"))
        k += 1
    return data, [spec.object(o.id) for o in out]


def towers(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"towers_{seed}_{index}")
    n = int(rng.integers(2, 4))
    got = _boxes(rng, data, n)
    if got is None:
        return None
    data, blocks = got
    spec = parse_scene(data)
    refs = [_refer(o, spec, rng, noun=str(rng.choice(["block", "cube"]))) for o in blocks]
    if any(r is None for r in refs):
        return None
    if n == 2:
        cmd = f"stack {refs[1]} on {refs[0]}"
    elif rng.random() < 0.5:
        cmd = f"build a tower with {refs[0]} at the bottom, then {refs[1]}, then {refs[2]} on top"
    else:
        cmd = f"put {refs[1]} on {refs[0]}, then put {refs[2]} on {refs[1]}"
    return _trial("towers", index, seed, data, cmd, [G.Stacked(tuple(o.id for o in blocks))], tags=[f"height_{n}"])


def rows(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"rows_{seed}_{index}")
    got = _boxes(rng, data, 3)
    if got is None:
        return None
    data, (o, a, b) = got
    spec = parse_scene(data)
    mid = (np.asarray(a.pose[:2]) + np.asarray(b.pose[:2])) / 2
    if float(np.linalg.norm(np.asarray(a.pose[:2]) - np.asarray(b.pose[:2]))) < 0.12:
        return None  # no room for a block between them
    if float(np.linalg.norm(np.asarray(o.pose[:2]) - mid)) <= G.PLACE_TOL_M:
        return None
    refs = [_refer(x, spec, rng) for x in (o, a, b)]
    if any(r is None for r in refs):
        return None
    cmd = str(rng.choice([f"put {refs[0]} between {refs[1]} and {refs[2]}",
                          f"line up {refs[1]}, {refs[0]} and {refs[2]} in a row, with {refs[0]} in the middle"]))
    return _trial("rows", index, seed, data, cmd, [G.Between(o.id, a.id, b.id)])


def _place_target(rng: np.random.Generator, family: str, index: int, seed: int,
                  locations: tuple[str, ...]) -> Trial | None:
    data = _world(rng, f"{family}_{seed}_{index}")
    spec = parse_scene(data)
    picks = _picks(spec)
    if not picks:
        return None
    o = _pick(rng, picks)
    loc = str(rng.choice([loc for loc in locations if G._cell(np.asarray(o.pose[:2])) != G.LOCATIONS[loc]]))
    ro = _refer(o, spec, rng)
    if ro is None:
        return None
    words = loc.replace("_", " ")
    if family == "corners":
        # With a pegboard in the scene a bare "corner" is the board's (the router's rule, README): say
        # "of the table" then, or the command means another place.
        bare = [] if any(x.kind == "pegboard" for x in spec.objects) else [f"move {ro} to the {words} corner"]
        cmd = str(rng.choice([f"put {ro} in the {words} corner of the table", *bare]))
    else:
        words = {"centre": "the centre", "left_middle": "the middle of the left side",
                 "right_middle": "the middle of the right side"}.get(loc, f"the {words}")
        cmd = str(rng.choice([f"move {ro} to {words} of the table", f"put {ro} at {words} of the table"]))
    return _trial(family, index, seed, data, cmd, [G.AtLocation(o.id, loc)])


def corners(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    return _place_target(rng, "corners", index, seed, ("top_left", "top_right", "bottom_left", "bottom_right"))


def positions(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    return _place_target(rng, "positions", index, seed,
                         ("centre", "top_middle", "bottom_middle", "left_middle", "right_middle"))


#: Room (m) an object put down at a point needs around its footprint: the fingers beside it.
PUT_DOWN_GAP_M = 0.015


def _free_at(spec: SceneSpec, point: np.ndarray, o: SceneObject) -> bool:
    """Whether ``o`` can stand at ``point`` (world xy) within ``goals.PLACE_TOL_M``: some spot that
    near keeps ``PUT_DOWN_GAP_M`` from every other object's footprint, in one of its two
    orientations. Where none does the goal cannot be met without moving a bystander."""
    others = [footprint(x) for x in all_objects(spec) if x.id != o.id and x.pose[2] == 0]
    ex, ey = o.extents[0] + 2 * PUT_DOWN_GAP_M, o.extents[1] + 2 * PUT_DOWN_GAP_M
    for dx, dy in [(0.0, 0.0)] + [(G.PLACE_TOL_M * 0.9 * math.cos(a), G.PLACE_TOL_M * 0.9 * math.sin(a))
                                  for a in np.linspace(0, 2 * math.pi, 8, endpoint=False)]:
        for sx, sy in ((ex, ey), (ey, ex)):
            mine = rectangle(point[0] + dx, point[1] + dy, 0.0, sx, sy)
            if all(penetration(mine, f) <= 0 for f in others):
                return True
    return False


def offsets(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"offsets_{seed}_{index}")
    spec = parse_scene(data)
    picks = _picks(spec)
    refs = [o for o in spec.objects if o.pose[2] == 0]
    if not picks or len(refs) < 2:
        return None
    o = _pick(rng, picks)
    r = _pick(rng, [x for x in refs if x.id != o.id])
    dname = str(rng.choice(list(DIRECTION_XY)))
    dist = float(rng.choice([0.08, 0.1, 0.12, 0.15]))
    point = np.asarray(r.pose[:2]) + np.asarray(DIRECTION_XY[dname]) * dist
    if not (0.3 <= math.hypot(*point) <= 0.72) or float(np.linalg.norm(point - np.asarray(o.pose[:2]))) <= G.PLACE_TOL_M:
        return None
    if not _free_at(spec, point, o):
        return None
    ro, rr = _refer(o, spec, rng), _refer(r, spec, rng)
    if ro is None or rr is None:
        return None
    side = {"left": "to the left of", "right": "to the right of", "forward": "behind", "back": "in front of"}[dname]
    cmd = f"put {ro} {round(dist * 100)} cm {side} {rr}"
    return _trial("offsets", index, seed, data, cmd, [G.AtOffset(o.id, r.id, dname, dist)])


# --- return, repetition, conditionals --------------------------------------------------------------------
def return_(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"return_{seed}_{index}")
    spec = parse_scene(data)
    picks = _picks(spec)
    targets = [o for o in spec.objects if o.kind in ("plate", "bowl", "tray")]
    if not picks:
        return None
    o = _pick(rng, picks)
    ro = _refer(o, spec, rng)
    if ro is None:
        return None
    back = str(rng.choice(["put it back where it was", "return it to where it started", "put it back"]))
    fits = [t for t in targets if fits_on(o, t, spec)]
    if fits and rng.random() < 0.6:
        t = _pick(rng, fits)
        rt = _refer(t, spec, rng)
        if rt is None:
            return None
        first = f"put {ro} {_prep(t)} {rt}"
    else:
        dname = str(rng.choice(list(DIRECTION_XY)))
        dist = float(rng.choice([0.05, 0.08, 0.1]))
        first = f"move {ro} {round(dist * 100)} cm {dname}"
    return _trial("return", index, seed, data, f"{first}, then {back}", [G.Returned(o.id)])


def repetition(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"repetition_{seed}_{index}")
    spec = parse_scene(data)
    buttons = [o for o in spec.objects if o.kind == "button"]
    if buttons and rng.random() < 0.6:
        b = _pick(rng, buttons)
        n = int(rng.integers(2, 4))
        rb = _refer(b, spec, rng)
        if rb is None:
            return None
        cmd = str(rng.choice([f"press {rb} {TIMES[n]}", f"push {rb} {n} times", f"hit {rb} {TIMES[n]}"]))
        return _trial("repetition", index, seed, data, cmd, [G.Pressed(b.id, n)], tags=["press"])
    pushes = [o for o in spec.objects if o.kind in PUSH_KINDS and o.pose[2] == 0]
    if not pushes:
        return None
    o = _pick(rng, pushes)
    dname = str(rng.choice(list(DIRECTION_XY)))
    step = float(rng.choice([0.03, 0.04]))
    if not _push_clear(o, spec, DIRECTION_XY[dname], 2 * step):
        return None
    ro = _refer(o, spec, rng)
    if ro is None:
        return None
    cmd = f"push {ro} {dname} {round(step * 100)} cm twice"
    return _trial("repetition", index, seed, data, cmd, [G.PushedBy(o.id, dname, step), G.PushedBy(o.id, dname, step)],
                  tags=["push"])


def conditionals(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = _world(rng, f"conditionals_{seed}_{index}")
    spec = parse_scene(data)
    buttons = [o for o in spec.objects if o.kind == "button"]
    targets = [o for o in spec.objects if o.kind in ("plate", "bowl", "tray")]
    picks = _picks(spec)
    if not buttons or not targets:
        return None
    b = _pick(rng, buttons)
    t = _pick(rng, targets)
    rb, rt = _refer(b, spec, rng), _refer(t, spec, rng)
    if rb is None or rt is None:
        return None
    kind = str(rng.choice(["box", "cylinder"]))
    noun = NOUNS[kind][0]
    present = {str(o.color) for o in spec.objects if o.kind == kind and isinstance(o.color, str)}
    if rng.random() < 0.5:  # the condition holds: one such object, graspable, that fits
        cands = [o for o in picks if o.kind == kind and isinstance(o.color, str)
                 and sum(p.kind == kind and p.color == o.color for p in spec.objects) == 1 and fits_on(o, t, spec)]
        if not cands:
            return None
        o = _pick(rng, cands)
        goal: list[G.Goal] = [G.OnTop(o.id, t.id)]
        color = str(o.color)
    else:
        absent = [c for c in ("red", "green", "blue", "yellow", "orange", "purple") if c not in present]
        if not absent:
            return None
        color, goal = str(rng.choice(absent)), [G.Pressed(b.id, 1)]
    cmd = str(rng.choice([f"if there is a {color} {noun}, put it {_prep(t)} {rt}; otherwise press {rb}",
                          f"if you see a {color} {noun}, put it {_prep(t)} {rt}, else press {rb}"]))
    return _trial("conditionals", index, seed, data, cmd, goal, tags=["true" if isinstance(goal[0], G.OnTop) else "false"])


# --- spread scenes, any boards, meshes ----------------------------------------------------------------------
def spread(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    base = _world(rng, f"spread_{seed}_{index}")
    data: dict[str, Any] = {**base, "objects": []}
    for o in base["objects"]:
        if o["pose"][2] > 0 or o["kind"] == "pegboard":
            continue  # re-placed one by one: stacks and boards stay out
        new = _try_add(data, o, rng, region=(SPREAD_X, SPREAD_Y))
        if new is not None:
            data = new
    spec = parse_scene(data)
    picks = _picks(spec)
    targets = [o for o in spec.objects if o.kind in ("plate", "bowl", "tray")]
    buttons = [o for o in spec.objects if o.kind == "button"]
    clauses: list[tuple[str, list[G.Goal]]] = []
    pairs = [(o, t) for o in picks for t in targets if fits_on(o, t, spec)]
    if pairs:
        o, t = _pick(rng, pairs)
        ro, rt = _refer(o, spec, rng), _refer(t, spec, rng)
        if ro and rt:
            clauses.append((f"put {ro} {_prep(t)} {rt}", [G.OnTop(o.id, t.id)]))
    if buttons and (not clauses or rng.random() < 0.5):
        b = _pick(rng, buttons)
        rb = _refer(b, spec, rng)
        if rb:
            clauses.append((f"press {rb}", [G.Pressed(b.id, 1)]))
    if not clauses:
        return None
    outside = sum(not (0.29 <= o.pose[0] <= 0.67 and -0.26 <= o.pose[1] <= 0.26) for o in spec.objects)
    return _trial("spread", index, seed, data, _join([c for c, _ in clauses], rng), [g for _, gs in clauses for g in gs],
                  tags=[f"outside_view_{outside}"])


def boards_any(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    spec = random_scene(rng, "pegboard_any", name=f"boards_any_{seed}_{index}")
    t = _pegboard(rng, index, seed, spec=spec, family="boards_any")
    return t


def mesh(rng: np.random.Generator, index: int, seed: int) -> Trial | None:
    data = random_scene(rng, "mesh", name=f"mesh_{seed}_{index}").model_dump(mode="json", exclude_none=True)
    spec = parse_scene(data)
    meshes = [o for o in spec.objects if o.kind == "mesh" and graspable(o, spec)]
    if not meshes:
        return None
    targets = [o for o in spec.objects if o.kind in ("plate", "bowl", "tray")]
    pairs = [(o, t) for o in meshes for t in targets if fits_on(o, t, spec)]
    if not pairs:  # a tray big enough for any of them
        tray = {"id": "tray_1", "kind": "tray", "color": str(rng.choice(["white", "gray", "blue"])),
                "size": [0.24, 0.16, 0.045], "pose": [0.0, 0.0, 0.0, round(float(rng.uniform(-0.3, 0.3)), 3)]}
        new = _try_add(data, tray, rng)
        if new is None:
            return None
        data, spec = new, parse_scene(new)
        pairs = [(spec.object(o.id), spec.object("tray_1")) for o in meshes if fits_on(o, spec.object("tray_1"), spec)]
    if not pairs:
        return None
    o, t = _pick(rng, pairs)
    assert o.shape is not None
    ro, rt = _refer(o, spec, rng, noun=MESH_NOUNS[o.shape]), _refer(t, spec, rng)
    if ro is None or rt is None:
        return None
    cmd = str(rng.choice([f"put {ro} {_prep(t)} {rt}", f"pick up {ro} and place it {_prep(t)} {rt}"]))
    return _trial("mesh", index, seed, data, cmd, [G.OnTop(o.id, t.id)], tags=[o.shape])


GENERATORS = {"quantified": quantified, "colour_match": colour_match, "towers": towers, "rows": rows,
              "corners": corners, "positions": positions, "offsets": offsets, "return": return_,
              "repetition": repetition, "conditionals": conditionals, "containers": containers, "spread": spread,
              "boards_any": boards_any, "mesh": mesh}
assert tuple(GENERATORS) == WIDE_FAMILIES
