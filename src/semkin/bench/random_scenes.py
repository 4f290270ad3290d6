"""Seeded random scenes for benchmarks: open-world tables and pegboards, always valid scene files.

Reuse it from any benchmark::

    from semkin.bench.random_scenes import random_scene, random_scenes

    specs = random_scenes(seed=0, n=50)                 # a fixed mix of the four families below
    spec = random_scene(np.random.default_rng(7), "pegboard_5x5", name="b0")

Every scene goes through ``semkin.sim.scene_file.parse_scene``, so it obeys every rule a scene file
does (reach, table, no interpenetration); a draw that breaks one is re-drawn. Families:

- ``open_world``: 4-9 objects drawn from every kind (box, cylinder, sphere, rod, plate, bowl, tray,
  button, peg, and now and then a small 3x3 pegboard), any palette colour, random sizes and yaws; in
  about half the scenes one pair of boxes *touch* side by side, in two colours from different
  colour groups (not both of white/grey/black, which shading cannot tell apart); in about 60% of the
  scenes one or two *stacked or contained* pairs: a box, a rod, a peg lying on its side or a short
  cylinder on a plate, a small box on a bigger box, a box or a lying peg in a bowl or a tray. The
  upper object starts a few mm above its support (above the rim for a container) and physics
  settles it (``STACK_SETTLE_S``); the two are in different colour groups, as for touching pairs.
- ``pegboard_3x3``, ``pegboard_5x5``, ``pegboard_circle12``: one board (random pitch or radius,
  yaw within +-20 deg so its own indices are the image's, any colour but black, which would hide its
  holes), each hole filled with a random probability, 0-5 loose pegs, sometimes one more object.
  Pegs are chromatic and never the board's colour.

- ``pegboard_any`` (``random_board_scenes``, its own stream of the seed): one board of any palette
  colour (white, gray, black included), any yaw 0-360 deg, a grid of 2x2..8x8 (rows and columns
  drawn apart) at any valid pitch or a circle of 6..16 holes, hole size 16-30 mm, from no hole
  filled to all but one, 0-5 loose pegs standing or lying on the table (and in 20 % of the grid
  scenes, pegs 18 mm or thinner, one lying on the board's plain top margin), sometimes one more object.

- ``mesh`` (``random_mesh_scenes``, its own stream of the seed): 2-4 irregular objects (scene kind
  ``mesh``: mug, bottle, banana, l_block, ring, screwdriver at 0.8-1.2x their default size per
  axis, any colour and yaw) and 0-3 primitives.

- ``workspace`` (``random_workspace_scenes``, its own stream of the seed): objects over the whole
  workspace rectangle, near both y edges and the far and near x edges, and partial objects reaching
  beyond the scan (``_workspace_scene``).

Everything else lies inside the wrist camera's view from the ``observe`` pose (x 0.29-0.67 m,
|y| <= 0.26 m), on the table (z = 0), at least ``CLEARANCE_M`` apart unless touching or stacked on purpose; only stacked objects start
above the table (pose z > 0).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np

from semkin.core.errors import SceneError
from semkin.core.palette import PALETTE
from semkin.core.polygons import penetration, rectangle
from semkin.sim.meshes import MESH_DEFAULT_SIZE, MESH_SHAPES
from semkin.sim.scene_file import SceneSpec, parse_scene

FAMILIES = ("open_world", "pegboard_3x3", "pegboard_5x5", "pegboard_circle12")
#: Footprints stay inside this box (world metres): the observe view with a margin for perspective.
VIEW_X = (0.29, 0.67)
VIEW_Y = (-0.26, 0.26)
CLEARANCE_M = 0.012
#: The scene files' reach rule: an object's centre 0.25-0.78 m from the base axis.
REACH_M = (0.25, 0.78)
#: ``workspace`` scenes: footprints inside the workspace rectangle (``semkin.library.positions``)
#: plus the scan's edge margin, and partial objects out to ``WORKSPACE_PARTIAL_Y`` (beyond the scan).
WORKSPACE_X = (0.22, 0.78)
WORKSPACE_Y = (-0.43, 0.43)
WORKSPACE_PARTIAL_Y = (0.43, 0.46)
COLORS = tuple(PALETTE)
NEUTRAL = ("white", "gray", "black")
CHROMATIC = tuple(c for c in COLORS if c not in NEUTRAL)
OBJECT_KINDS = ("box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg")
#: What rests on or in what (support kind -> payload kinds; "lying_peg" is a rod of a peg's size).
STACKS = {"plate": ("box", "rod", "lying_peg", "cylinder"), "box": ("box",), "bowl": ("box", "lying_peg"),
          "tray": ("box", "lying_peg", "rod")}
#: Simulated seconds a scene with dropped objects needs to come to rest (a drop from a bowl's rim
#: takes about 0.1 s, the bounce dies within a few tenths).
STACK_SETTLE_S = 0.8
#: Wall and floor thickness of the simulated bowls and trays (``semkin.sim.builder.WALL_M``).
_WALL_M = 0.006


def random_scenes(seed: int, n: int, families: tuple[str, ...] = FAMILIES,
                  weights: tuple[float, ...] = (0.55, 0.15, 0.15, 0.15)) -> list[SceneSpec]:
    """``n`` scenes from one seed; scene ``k`` is named ``<family>_<seed>_<k>``."""
    rng = np.random.default_rng(seed)
    p = np.asarray(weights, float) / np.sum(weights)
    out = []
    for k in range(n):
        fam = str(rng.choice(families, p=p))
        out.append(random_scene(rng, fam, name=f"{fam}_{seed}_{k}"))
    return out


def random_scene(rng: np.random.Generator, family: str, name: str = "random", max_tries: int = 50) -> SceneSpec:
    """One valid scene of ``family`` (see the module doc)."""
    if family not in (*FAMILIES, "pegboard_any", "mesh", "workspace"):
        raise SceneError(f"unknown random scene family {family!r}; families: {', '.join(FAMILIES)}")
    last: Exception | None = None
    for _ in range(max_tries):
        if family == "open_world":
            objs = _open_world(rng)
        elif family == "pegboard_any":
            objs = _any_board(rng)
        elif family == "mesh":
            objs = _mesh_scene(rng)
        elif family == "workspace":
            objs = _workspace_scene(rng)
        else:
            objs = _pegboard(rng, family)
        try:
            return parse_scene({"name": name, "description": f"random {family}", "objects": objs}, source=name)
        except SceneError as e:  # rare: a draw broke a rule the sampler does not model
            last = e
    raise SceneError(f"could not draw a valid {family} scene in {max_tries} tries: {last}")


# --- samplers ---------------------------------------------------------------------------------


def _size(rng: np.random.Generator, kind: str) -> list[float]:
    u = rng.uniform
    if kind == "box":
        return [u(0.02, 0.06), u(0.02, 0.06), u(0.02, 0.06)]
    if kind == "cylinder":
        d = u(0.03, 0.065)
        return [d, d, u(0.03, 0.08)]
    if kind == "sphere":
        d = u(0.03, 0.06)
        return [d, d, d]
    if kind == "rod":
        d = u(0.01, 0.02)
        return [u(0.08, 0.18), d, d]
    if kind == "plate":
        return [u(0.08, 0.17), u(0.06, 0.13), u(0.004, 0.01)]
    if kind == "bowl":
        d = u(0.08, 0.14)
        return [d, d, u(0.03, 0.06)]
    if kind == "tray":
        return [u(0.08, 0.16), u(0.06, 0.12), u(0.03, 0.05)]
    if kind == "button":
        s = u(0.045, 0.07)
        return [s, s * u(0.9, 1.1), u(0.02, 0.035)]
    if kind == "peg":
        d = u(0.016, 0.022)
        return [d, d, u(0.035, 0.06)]
    raise AssertionError(kind)


def _corners(x: float, y: float, yaw: float, ex: float, ey: float, pad: float = 0.0) -> np.ndarray:
    return rectangle(x, y, yaw, ex + 2 * pad, ey + 2 * pad)


def _separated(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two convex polygons are disjoint (they may touch)."""
    return penetration(a, b) <= 0


def _in_view(poly: np.ndarray) -> bool:
    return bool(VIEW_X[0] <= poly[:, 0].min() and poly[:, 0].max() <= VIEW_X[1]
                and VIEW_Y[0] <= poly[:, 1].min() and poly[:, 1].max() <= VIEW_Y[1])


class _Placer:
    """Rejection sampling of footprints inside the view (or ``region``: x range, y range), CLEARANCE_M apart."""

    def __init__(self, rng: np.random.Generator, region: tuple[tuple[float, float], tuple[float, float]] | None = None) -> None:
        self.rng = rng
        self.polys: list[np.ndarray] = []
        self.region = region

    def free(self, poly: np.ndarray, ignore: int | None = None) -> bool:
        if self.region is None:
            inside = _in_view(poly)
        else:
            (x0, x1), (y0, y1) = self.region
            inside = bool(x0 <= poly[:, 0].min() and poly[:, 0].max() <= x1 and y0 <= poly[:, 1].min() and poly[:, 1].max() <= y1)
        return inside and all(_separated(poly, p) for k, p in enumerate(self.polys) if k != ignore)

    def place(self, ex: float, ey: float, yaw: float | None = None, tries: int = 200,
              x_range: tuple[float, float] | None = None, y_range: tuple[float, float] | None = None
              ) -> tuple[float, float, float] | None:
        region = self.region or (VIEW_X, VIEW_Y)
        xr, yr = x_range or region[0], y_range or region[1]
        for _ in range(tries):
            x, y = self.rng.uniform(*xr), self.rng.uniform(*yr)
            if not REACH_M[0] + 0.01 <= math.hypot(x, y) <= REACH_M[1] - 0.01:
                continue
            a = self.rng.uniform(-math.pi / 2, math.pi / 2) if yaw is None else yaw
            if self.free(_corners(x, y, a, ex, ey, CLEARANCE_M / 2)):
                self.polys.append(_corners(x, y, a, ex, ey, CLEARANCE_M / 2))
                return x, y, a
        return None


def _ids(prefix: str) -> Iterator[str]:
    k = 0
    while True:
        k += 1
        yield f"{prefix}_{k}"


def _open_world(rng: np.random.Generator) -> list[dict[str, Any]]:
    placer = _Placer(rng)
    objs: list[dict[str, Any]] = []
    names = _ids("obj")
    if rng.random() < 0.15:
        objs.extend(_board_objects(rng, placer, "pegboard_3x3", small=True))
    n = int(rng.integers(4, 10))
    if rng.random() < 0.6:  # placed first: a support needs room
        for _ in range(int(rng.integers(1, 3))):
            objs.extend(_stacked_pair(rng, placer, names))
    for _ in range(n * 3):
        if len(objs) >= n:
            break
        kind = str(rng.choice(OBJECT_KINDS))
        size = _size(rng, kind)
        pose = placer.place(size[0], size[1])
        if pose is None:
            continue
        x, y, yaw = pose
        objs.append({"id": next(names), "kind": kind, "color": str(rng.choice(COLORS)), "size": _r(size),
                     "pose": _r([x, y, 0.0, yaw])})
    if rng.random() < 0.5:
        pair = _touching_pair(rng, placer, names)
        if pair:
            objs.extend(pair)
    return objs


def _other_group_color(rng: np.random.Generator, ca: str) -> str:
    return str(rng.choice([k for k in COLORS if k != ca and not (k in NEUTRAL and ca in NEUTRAL)]))


def _stacked_pair(rng: np.random.Generator, placer: _Placer, names: Iterator[str]) -> list[dict[str, Any]]:
    """A support on the table and one object resting on it (or in it, for a bowl or a tray), the
    object's footprint well inside the support's top (or floor, clear of the walls)."""
    u = rng.uniform
    support = str(rng.choice(list(STACKS)))
    payload = str(rng.choice(STACKS[support]))
    if support == "box":
        s_size = [u(0.05, 0.08), u(0.05, 0.08), u(0.02, 0.045)]
    else:
        s_size = _size(rng, support)
    if payload == "lying_peg":
        d = u(0.016, 0.02)
        p_size, p_kind = [u(0.048, 0.06), d, d], "rod"
    elif payload == "rod":
        d = u(0.01, 0.018)
        p_size, p_kind = [u(0.06, 0.12), d, d], "rod"
    elif payload == "cylinder":
        d = u(0.03, 0.045)
        p_size, p_kind = [d, d, u(0.02, 0.05)], "cylinder"
    else:
        side = (0.02, 0.035) if support == "box" else (0.02, 0.04)
        p_size, p_kind = [u(*side), u(*side), u(0.02, 0.04)], "box"
    pose = placer.place(s_size[0], s_size[1])
    if pose is None:
        return []
    x, y, yaw = pose
    contained = support in ("bowl", "tray")
    # Room for the payload's centre: inside the top (or the floor, clear of the walls by 1 cm).
    margin = (_WALL_M + 0.01) if contained else 0.006
    if support == "bowl":
        r = s_size[0] / 2 - margin - math.hypot(p_size[0], p_size[1]) / 2
        if r < 0:
            placer.polys.pop()
            return []
        a, rr = u(-math.pi, math.pi), r * math.sqrt(u(0, 1))
        dx, dy, p_yaw = rr * math.cos(a), rr * math.sin(a), u(-math.pi / 2, math.pi / 2)
    else:
        # Axis-aligned with the support (a rod along its long side) so it fits by construction.
        p_yaw_rel = 0.0 if p_size[0] > min(s_size) - 2 * margin else float(rng.choice([0.0, math.pi / 2]))
        ex, ey = (p_size[0], p_size[1]) if p_yaw_rel == 0.0 else (p_size[1], p_size[0])
        if s_size[0] < s_size[1] and p_yaw_rel == 0.0 and p_size[0] > s_size[0] - 2 * margin:
            p_yaw_rel, ex, ey = math.pi / 2, p_size[1], p_size[0]
        hx, hy = s_size[0] / 2 - margin - ex / 2, s_size[1] / 2 - margin - ey / 2
        if hx < 0 or hy < 0:
            placer.polys.pop()
            return []
        lx, ly = u(-hx, hx), u(-hy, hy)
        c, sn = math.cos(yaw), math.sin(yaw)
        dx, dy, p_yaw = c * lx - sn * ly, sn * lx + c * ly, yaw + p_yaw_rel
    # Start a few mm above the support's top (a container's rim) and let physics settle it.
    z = s_size[2] + (0.003 if contained else 0.002)
    sc = str(rng.choice(COLORS))
    pc = _other_group_color(rng, sc)
    sid = next(names)
    return [
        {"id": sid, "kind": support, "color": sc, "size": _r(s_size), "pose": _r([x, y, 0.0, yaw])},
        {"id": next(names), "kind": p_kind, "color": pc, "size": _r(p_size),
         "pose": _r([x + dx, y + dy, z, (p_yaw + math.pi / 2) % math.pi - math.pi / 2])},
    ]


def _touching_pair(rng: np.random.Generator, placer: _Placer, names: Iterator[str]) -> list[dict[str, Any]]:
    """Two boxes side by side, touching along a face, in colours from different colour groups."""
    for _ in range(50):
        a_size = _size(rng, "box")
        b_size = _size(rng, "box")
        b_size[1] = a_size[1] * rng.uniform(0.7, 1.0)
        x, y, yaw = rng.uniform(*VIEW_X), rng.uniform(*VIEW_Y), rng.uniform(-math.pi / 2, math.pi / 2)
        c, s = math.cos(yaw), math.sin(yaw)
        d = (a_size[0] + b_size[0]) / 2
        bx, by = x + c * d, y + s * d
        pa = _corners(x, y, yaw, a_size[0], a_size[1], CLEARANCE_M / 2)
        pb = _corners(bx, by, yaw, b_size[0], b_size[1], CLEARANCE_M / 2)
        if not (placer.free(pa) and placer.free(pb)):
            continue
        placer.polys.extend([pa, pb])
        ca = str(rng.choice(COLORS))
        cb = _other_group_color(rng, ca)
        return [
            {"id": next(names), "kind": "box", "color": ca, "size": _r(a_size), "pose": _r([x, y, 0.0, yaw])},
            {"id": next(names), "kind": "box", "color": cb, "size": _r(b_size), "pose": _r([bx, by, 0.0, yaw])},
        ]
    return []


def _add_object(rng: np.random.Generator, placer: _Placer, objs: list[dict[str, Any]], names: Iterator[str],
                exclude: str) -> None:
    """One random primitive object (any kind but ``exclude``), added where the placer finds room; it
    takes the next id of ``names`` only when it is placed."""
    kind = str(rng.choice([k for k in OBJECT_KINDS if k != exclude]))
    size = _size(rng, kind)
    pose = placer.place(size[0], size[1])
    if pose is not None:
        objs.append({"id": next(names), "kind": kind, "color": str(rng.choice(COLORS)), "size": _r(size),
                     "pose": _r([pose[0], pose[1], 0.0, pose[2]])})


def _pegboard(rng: np.random.Generator, family: str) -> list[dict[str, Any]]:
    placer = _Placer(rng)
    objs = _board_objects(rng, placer, family)
    names = _ids("obj")
    if rng.random() < 0.3:
        _add_object(rng, placer, objs, names, exclude="peg")
    return objs


def _board_objects(rng: np.random.Generator, placer: _Placer, family: str, small: bool = False) -> list[dict[str, Any]]:
    hole = float(rng.uniform(0.026, 0.03))
    if family == "pegboard_3x3":
        layout: dict[str, Any] = {"type": "grid", "rows": 3, "cols": 3, "pitch": round(float(rng.uniform(0.038, 0.05)), 4)}
        n_holes = 9
    elif family == "pegboard_5x5":
        layout = {"type": "grid", "rows": 5, "cols": 5, "pitch": round(float(rng.uniform(0.036, 0.042)), 4)}
        n_holes = 25
    else:
        layout = {"type": "circle", "holes": 12, "radius": round(float(rng.uniform(0.075, 0.09)), 4)}
        n_holes = 12
    margin = hole / 2 + 0.02
    if layout["type"] == "grid":
        side = (layout["rows"] - 1) * layout["pitch"] + 2 * margin
    else:
        side = 2 * (layout["radius"] + margin)
    board_color = str(rng.choice([c for c in COLORS if c != "black"]))
    peg_color = str(rng.choice([c for c in CHROMATIC if c != board_color]))
    peg_d = round(float(rng.uniform(0.018, min(0.022, hole - 0.004))), 4)
    peg_h = round(float(rng.uniform(0.04, 0.06)), 4)
    yaw = float(rng.uniform(-0.35, 0.35))
    if small:
        pose = placer.place(side, side, yaw=yaw)
    else:
        pose = None
        for _ in range(100):
            x, y = rng.uniform(0.42, 0.54), rng.uniform(-0.1, 0.1)
            poly = _corners(x, y, yaw, side, side, CLEARANCE_M / 2)
            if placer.free(poly):
                placer.polys.append(poly)
                pose = (x, y, yaw)
                break
    if pose is None:
        return []
    p_fill = float(rng.uniform(0.0, 0.4))
    holes = ([[r, c] for r in range(layout["rows"]) for c in range(layout["cols"])]
             if layout["type"] == "grid" else list(range(n_holes)))
    filled = [h for h in holes if rng.random() < p_fill]
    board = {"id": "board", "kind": "pegboard", "color": board_color, "layout": layout, "filled": filled,
             "hole_size": round(hole, 4), "peg": {"size": [peg_d, peg_d, peg_h], "color": peg_color},
             "pose": _r([pose[0], pose[1], 0.0, pose[2]])}
    objs: list[dict[str, Any]] = [board]
    names = _ids("peg")
    for _ in range(int(rng.integers(0, 6)) if not small else int(rng.integers(0, 3))):
        p = placer.place(peg_d, peg_d, yaw=0.0)
        if p is not None:
            objs.append({"id": next(names), "kind": "peg", "color": peg_color, "size": [peg_d, peg_d, peg_h],
                         "pose": _r([p[0], p[1], 0.0, 0.0])})
    return objs


def random_board_scenes(seed: int, n: int) -> list[SceneSpec]:
    """``n`` scenes of the ``pegboard_any`` family from their own stream of ``seed`` (the scenes of
    ``random_scenes(seed, ...)`` stay what they were); scene ``k`` is ``pegboard_any_<seed>_<k>``."""
    rng = np.random.default_rng([seed, 11])
    return [random_scene(rng, "pegboard_any", name=f"pegboard_any_{seed}_{k}") for k in range(n)]


def random_mesh_scenes(seed: int, n: int) -> list[SceneSpec]:
    """``n`` scenes of the ``mesh`` family from their own stream of ``seed``; ``mesh_<seed>_<k>``."""
    rng = np.random.default_rng([seed, 13])
    return [random_scene(rng, "mesh", name=f"mesh_{seed}_{k}") for k in range(n)]


def random_workspace_scenes(seed: int, n: int) -> list[SceneSpec]:
    """``n`` scenes of the ``workspace`` family from their own stream of ``seed``; ``workspace_<seed>_<k>``."""
    rng = np.random.default_rng([seed, 17])
    return [random_scene(rng, "workspace", name=f"workspace_{seed}_{k}") for k in range(n)]


def _workspace_scene(rng: np.random.Generator) -> list[dict[str, Any]]:
    """``workspace``: objects over the whole workspace rectangle, not only the observe view: 1-2 near
    each y edge (|y| >= 0.32 m), 1-2 at the far and at the near x edge, 2-4 anywhere, and in about
    60 % of the scenes one or two *partial* objects whose footprint reaches beyond the scan (centre
    at |y| 0.43-0.46 m: its footprint reaches past the scan's images, so most are cut by the border of
    every view that sees them)."""
    (x0, x1), (y0, y1) = WORKSPACE_X, WORKSPACE_Y
    placer = _Placer(rng, region=(WORKSPACE_X, WORKSPACE_Y))
    objs: list[dict[str, Any]] = []
    names = _ids("obj")
    bands = [((x0, x1), (0.32, y1)), ((x0, x1), (y0, -0.32)), ((0.68, x1), (y0, y1)), ((x0, 0.30), (y0, y1))]
    wanted = [b for b in bands for _ in range(int(rng.integers(1, 3)))] + [((x0, x1), (y0, y1))] * int(rng.integers(2, 5))
    for xr, yr in wanted:
        kind = str(rng.choice(OBJECT_KINDS))
        size = _size(rng, kind)
        pose = placer.place(size[0], size[1], x_range=xr, y_range=yr)
        if pose is not None:
            objs.append({"id": next(names), "kind": kind, "color": str(rng.choice(COLORS)), "size": _r(size),
                         "pose": _r([pose[0], pose[1], 0.0, pose[2]])})
    if rng.random() < 0.6:
        wide = _Placer(rng, region=(WORKSPACE_X, (-0.55, 0.55)))
        wide.polys = placer.polys
        for _ in range(int(rng.integers(1, 3))):
            kind = str(rng.choice(("box", "cylinder", "tray", "bowl", "plate")))
            size = _size(rng, kind)
            side = 1.0 if rng.random() < 0.5 else -1.0
            yr = (side * WORKSPACE_PARTIAL_Y[0], side * WORKSPACE_PARTIAL_Y[1])
            pose = wide.place(size[0], size[1], x_range=(0.30, 0.60), y_range=(min(yr), max(yr)))
            if pose is not None:
                objs.append({"id": next(names), "kind": kind, "color": str(rng.choice(COLORS)), "size": _r(size),
                             "pose": _r([pose[0], pose[1], 0.0, pose[2]])})
    return objs


def _mesh_scene(rng: np.random.Generator) -> list[dict[str, Any]]:
    """``mesh``: 2-4 irregular objects (any of ``MESH_SHAPES``, size 0.8-1.2x the default per axis,
    any palette colour, any yaw) and 0-3 primitives."""
    placer = _Placer(rng)
    objs: list[dict[str, Any]] = []
    names = _ids("obj")
    for _ in range(int(rng.integers(2, 5))):
        shape = str(rng.choice(MESH_SHAPES))
        d = MESH_DEFAULT_SIZE[shape]
        size = [d[0] * rng.uniform(0.8, 1.2), d[1] * rng.uniform(0.8, 1.2), d[2] * rng.uniform(0.8, 1.2)]
        if shape == "ring":
            size[1] = size[0]
        if shape == "mug":
            size[0] = max(size[0], size[1] + 0.02)
        pose = placer.place(size[0], size[1])
        if pose is not None:
            objs.append({"id": next(names), "kind": "mesh", "shape": shape, "color": str(rng.choice(COLORS)),
                         "size": _r(size), "pose": _r([pose[0], pose[1], 0.0, pose[2]])})
    for _ in range(int(rng.integers(0, 4))):
        _add_object(rng, placer, objs, names, exclude="button")
    return objs


def _any_layout(rng: np.random.Generator) -> tuple[dict[str, Any], float, tuple[float, float]]:
    """A grid of 2x2 to 8x8 (rows and columns drawn apart) at a valid pitch, or a circle of 6 to 16
    holes at a valid radius; the hole size; the board's extents. Boards fit the view at any yaw."""
    u = rng.uniform
    for _ in range(200):
        hole = float(u(0.016, 0.03))
        margin = hole / 2 + 0.02
        if rng.random() < 0.6:
            rows, cols = int(rng.integers(2, 9)), int(rng.integers(2, 9))
            pitch = round(float(u(hole + 0.007, hole + 0.02)), 4)
            layout: dict[str, Any] = {"type": "grid", "rows": rows, "cols": cols, "pitch": pitch}
            ext = ((rows - 1) * pitch + 2 * margin, (cols - 1) * pitch + 2 * margin)
        else:
            n = int(rng.integers(6, 17))
            r_min = (hole * 1.42 + 0.005) / (2 * math.sin(math.pi / n))
            radius = round(float(max(r_min, 0.03) + u(0.0, 0.025)), 4)
            layout = {"type": "circle", "holes": n, "radius": radius}
            ext = (2 * (radius + margin), 2 * (radius + margin))
        if math.hypot(*ext) <= 0.36:  # the diagonal fits the view's 0.38 m at any yaw
            return layout, round(hole, 4), ext
    raise AssertionError("no board layout fits the view")


def _any_board(rng: np.random.Generator) -> list[dict[str, Any]]:
    """``pegboard_any``: a board of any palette colour (white, gray and black included) at any yaw
    (0-360 deg), any layout of ``_any_layout``, from no hole filled to all but one; 0-5 loose pegs
    standing or lying on the table, now and then one lying on the board's top; sometimes one more object."""
    placer = _Placer(rng)
    layout, hole, (ex, ey) = _any_layout(rng)
    board_color = str(rng.choice(COLORS))
    peg_color = str(rng.choice([c for c in CHROMATIC if c != board_color]))
    peg_d = round(float(rng.uniform(max(0.01, hole - 0.009), hole - 0.003)), 4)
    peg_h = round(float(rng.uniform(0.035, 0.06)), 4)
    yaw = float(rng.uniform(0.0, 2 * math.pi))
    pose = None
    for _ in range(200):
        x, y = rng.uniform(*VIEW_X), rng.uniform(*VIEW_Y)
        poly = _corners(x, y, yaw, ex, ey, CLEARANCE_M / 2)
        if placer.free(poly):
            placer.polys.append(poly)
            pose = (x, y, yaw)
            break
    if pose is None:
        return []
    holes: list[Any] = ([[r, c] for r in range(layout["rows"]) for c in range(layout["cols"])]
                        if layout["type"] == "grid" else list(range(layout["holes"])))
    k = int(rng.integers(0, len(holes)))  # 0 .. all but one
    filled = [holes[i] for i in sorted(rng.choice(len(holes), size=k, replace=False).tolist())]
    objs: list[dict[str, Any]] = [
        {"id": "board", "kind": "pegboard", "color": board_color, "layout": layout, "filled": filled,
         "hole_size": hole, "peg": {"size": [peg_d, peg_d, peg_h], "color": peg_color},
         "pose": _r([pose[0], pose[1], 0.0, pose[2]])}]
    names = _ids("peg")
    for _ in range(int(rng.integers(0, 6))):
        if rng.random() < 0.5:
            p = placer.place(peg_d, peg_d, yaw=0.0)
            if p is not None:
                objs.append({"id": next(names), "kind": "peg", "color": peg_color, "size": [peg_d, peg_d, peg_h],
                             "pose": _r([p[0], p[1], 0.0, 0.0])})
        else:
            p = placer.place(peg_h, peg_d)
            if p is not None:
                objs.append({"id": next(names), "kind": "rod", "color": peg_color, "size": [peg_h, peg_d, peg_d],
                             "pose": _r([p[0], p[1], 0.0, p[2]])})
    if rng.random() < 0.2 and layout["type"] == "grid":
        # A peg lying on the top along a wall between two rows of holes (it settles there).
        c, s = math.cos(yaw), math.sin(yaw)
        lx = ex / 2 - 0.01  # the middle of the 20 mm plain margin beyond the first row
        if peg_d <= 0.018:
            objs.append({"id": next(names), "kind": "rod", "color": peg_color, "size": [peg_h, peg_d, peg_d],
                         "pose": _r([pose[0] + c * lx, pose[1] + s * lx, 0.027, yaw + math.pi / 2])})
    if rng.random() < 0.3:
        _add_object(rng, placer, objs, iter(["obj_1"]), exclude="peg")
    return objs


def _r(v: list[float]) -> list[float]:
    return [round(float(x), 4) for x in v]
