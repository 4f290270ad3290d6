"""Mark tracking across observations: the same object keeps its mark id.

The closed loop (``semkin.app.orchestrator``) re-perceives after every step; perception numbers each
observation's marks afresh. ``track(previous, current, expected)`` renumbers the current observation
so that every object seen before keeps its id, new objects get new ids (above every id used so far)
and objects no longer seen are reported. Pure: two perceived scenes in, one scene and a record out.

Matching, per pair of a previous mark ``a`` and a current mark ``b``:

- **attributes** gate the pair: the same colour, and the same shape or a similar size (the sum of
  the two horizontal extents within ``SIZE_TOLERANCE``); holes match holes only (their ``board`` is
  renumbered with the board), and a hole of a different board index never matches;
- **3D footprint overlap** scores it: the overlap (intersection over union) of the two oriented
  footprint rectangles times the overlap of their height ranges, against ``a`` where it was and
  where the step was expected to put it (``expected``: mark id -> world xyz of its top centre);
- the **distance** (the smaller of the two, xy plus height) breaks ties and gates: a pair farther
  than ``TRACK_GATE_M`` matches only when it is the one pair of compatible marks in both scenes
  (the only red cube before and after), up to ``TRACK_UNIQUE_M``.

Pairs are assigned one to one minimising ``distance - OVERLAP_WEIGHT_M * overlap`` (Hungarian
assignment), so a nudged cube (no footprint overlap left) is still re-found by distance and
attributes, and two alike cubes side by side are not swapped.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.perception.types import Mark, PerceivedScene

#: A pair farther apart than this (m, xy distance plus height difference) matches only when unique.
TRACK_GATE_M = 0.10
#: ... and never farther than this (m).
TRACK_UNIQUE_M = 0.60
#: Relative tolerance on the sum of the two horizontal extents (as ``semkin.library.verification``).
SIZE_TOLERANCE = 0.35
#: How much (m) a full 3D footprint overlap is worth against distance.
OVERLAP_WEIGHT_M = 0.05
#: Holes and boards do not move: a hole matches within this distance (m) only.
HOLE_GATE_M = 0.015


@dataclass(frozen=True)
class Tracked:
    """The current observation renumbered (``scene``), and what tracking decided: ``kept`` (mark id
    -> how far it moved, m), ``new`` (ids given to objects not seen before), ``gone`` (ids seen before
    and not now), ``renumbered`` (perception's id in this observation -> the tracked id)."""

    scene: PerceivedScene
    kept: dict[int, float] = field(default_factory=dict)
    new: list[int] = field(default_factory=list)
    gone: list[int] = field(default_factory=list)
    renumbered: dict[int, int] = field(default_factory=dict)
    #: Gone marks that a current mark covers (gone id -> the covering mark's id).
    covered: dict[int, int] = field(default_factory=dict)

    def summary(self, previous: PerceivedScene) -> dict[str, Any]:
        """For the report: ids kept (with the moved ones and by how much), new and gone."""
        moved = {str(k): round(v, 4) for k, v in sorted(self.kept.items()) if v >= 0.01}

        def describe(m: Mark) -> str:
            return f"{m.id} ({m.color} {m.shape})"

        return {"kept": sorted(self.kept), "moved_m": moved,
                "new": [describe(self.scene.mark(i)) for i in self.new],
                "gone": [describe(previous.mark(i)) + (f": under mark {self.covered[i]}" if i in self.covered else "")
                         for i in self.gone],
                "renumbered": {str(k): v for k, v in sorted(self.renumbered.items()) if k != v}}


def compatible(a: Mark, b: Mark) -> bool:
    """Whether ``b`` may be the object ``a`` (attributes only)."""
    if (a.shape == "hole") != (b.shape == "hole") or (a.shape == "board") != (b.shape == "board"):
        return False
    if a.shape == "hole":
        return a.index == b.index
    if a.color != b.color:
        return False
    if a.shape == b.shape:
        return True
    sa, sb = a.extents_m[0] + a.extents_m[1], b.extents_m[0] + b.extents_m[1]
    return abs(sa - sb) <= SIZE_TOLERANCE * max(sa, sb)


def footprint(m: Mark, top: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """The mark's footprint rectangle (4 x 2 world xy corners, counter-clockwise), at ``top`` (its top
    centre) when given."""
    T = m.world_T_mark
    c = T.t[:2] if top is None else np.asarray(top, float)[:2]
    ax, ay = T.R[:2, 0], T.R[:2, 1]
    hx, hy = 0.5 * float(m.extents_m[0]), 0.5 * float(m.extents_m[1])
    pts = [c + sx * hx * ax + sy * hy * ay for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    out = np.array(pts)
    if _area(out) < 0:
        out = out[::-1]
    return out


def overlap_3d(a: Mark, b: Mark, a_top: NDArray[np.float64] | None = None) -> float:
    """Intersection over union of the footprints times that of the height ranges (0..1)."""
    pa, pb = footprint(a, a_top), footprint(b)
    inter = abs(_area(_clip(pa, pb)))
    union = abs(_area(pa)) + abs(_area(pb)) - inter
    iou_xy = inter / union if union > 1e-12 else 0.0
    za1 = float(a.world_T_mark.t[2] if a_top is None else a_top[2])
    za = (za1 - a.extents_m[2], za1)
    zb = (float(b.world_T_mark.t[2]) - b.extents_m[2], float(b.world_T_mark.t[2]))
    zi = max(0.0, min(za[1], zb[1]) - max(za[0], zb[0]))
    zu = max(za[1], zb[1]) - min(za[0], zb[0])
    return iou_xy * (zi / zu if zu > 1e-9 else 1.0)


def _distance(p: NDArray[np.float64], q: NDArray[np.float64]) -> float:
    return float(np.linalg.norm(p[:2] - q[:2]) + abs(p[2] - q[2]))


def track(previous: PerceivedScene, current: PerceivedScene, expected: Mapping[int, Any] | None = None,
          next_id: int | None = None) -> Tracked:
    """``current`` with the ids of ``previous`` kept for the objects found again (module docstring).
    ``expected``: where steps since ``previous`` meant to put marks (id -> world xyz of the top centre).
    ``next_id``: the first id for new objects (default: one above every id in ``previous``)."""
    from scipy.optimize import linear_sum_assignment

    expected = expected or {}
    prev, cur = list(previous.marks), list(current.marks)
    big = 1e6
    cost = np.full((len(prev), len(cur)), big)
    dist = np.full((len(prev), len(cur)), big)
    for i, a in enumerate(prev):
        tops = [np.asarray(a.position, float)]
        if a.id in expected:
            tops.append(np.asarray(expected[a.id], float))
        for j, b in enumerate(cur):
            if not compatible(a, b):
                continue
            d = min(_distance(t, np.asarray(b.position, float)) for t in tops)
            if a.shape in ("hole", "board") and d > HOLE_GATE_M + (0.0 if a.shape == "hole" else 0.02):
                continue
            ov = max(overlap_3d(a, b, t) for t in tops)
            cost[i, j], dist[i, j] = d - OVERLAP_WEIGHT_M * ov, d
    unique_pair = {(i, j) for i in range(len(prev)) for j in range(len(cur))
                   if cost[i, j] < big and int((cost[i] < big).sum()) == 1 and int((cost[:, j] < big).sum()) == 1}
    for i in range(len(prev)):
        for j in range(len(cur)):
            d = dist[i, j]
            if cost[i, j] < big and d > TRACK_GATE_M and not ((i, j) in unique_pair and d <= TRACK_UNIQUE_M):
                cost[i, j] = big
    rows, cols = linear_sum_assignment(cost) if prev and cur else (np.array([], int), np.array([], int))
    mapping: dict[int, int] = {}  # current index -> previous id
    kept: dict[int, float] = {}
    for i, j in zip(rows.tolist(), cols.tolist(), strict=True):
        if cost[i, j] >= big:
            continue
        mapping[j] = prev[i].id
        kept[prev[i].id] = float(np.linalg.norm(np.asarray(cur[j].position) - np.asarray(prev[i].position)))
    nid = next_id if next_id is not None else max([m.id for m in prev] + [0]) + 1
    new: list[int] = []
    renumbered: dict[int, int] = {}
    for j, b in enumerate(cur):
        if j not in mapping:
            mapping[j] = nid
            new.append(nid)
            nid += 1
        renumbered[b.id] = mapping[j]
    gone = sorted(m.id for m in prev if m.id not in kept)
    marks = tuple(sorted((dataclasses.replace(b, id=renumbered[b.id],
                                              board=None if b.board is None else renumbered.get(b.board, b.board))
                          for b in cur), key=lambda m: m.id))
    boxes = {renumbered[k]: v for k, v in current.label_boxes.items() if k in renumbered}
    scene = dataclasses.replace(current, marks=marks, label_boxes=boxes)
    covered: dict[int, int] = {}
    by_id = {m.id: m for m in previous.marks}
    for g in gone:
        a = by_id[g]
        for b in marks:
            bottom = float(b.position[2]) - float(b.extents_m[2])
            pa, pb = footprint(a), footprint(b)
            inter = abs(_area(_clip(pa, pb)))
            if b.shape not in ("hole", "board") and bottom <= float(a.position[2]) - 0.005 \
                    and float(b.position[2]) > float(a.position[2]) and inter >= 0.5 * abs(_area(pa)):
                covered[g] = b.id
                break
    return Tracked(scene, kept, new, gone, renumbered, covered)


def _area(poly: NDArray[np.float64]) -> float:
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _clip(subject: NDArray[np.float64], clip: NDArray[np.float64]) -> NDArray[np.float64]:
    """Sutherland-Hodgman: ``subject`` clipped by the convex counter-clockwise polygon ``clip``."""
    out = [p for p in subject]
    for k in range(len(clip)):
        a, b = clip[k], clip[(k + 1) % len(clip)]
        if not out:
            break
        inp, out = out, []
        e = b - a

        def side(p: NDArray[np.float64], a: NDArray[np.float64] = a, e: NDArray[np.float64] = e) -> float:
            return float(e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0]))

        for m in range(len(inp)):
            p, q = inp[m], inp[(m + 1) % len(inp)]
            sp, sq = side(p), side(q)
            if sp >= 0:
                out.append(p)
            if (sp >= 0) != (sq >= 0):
                t = sp / (sp - sq)
                out.append(p + t * (q - p))
    return np.array(out) if out else np.zeros((0, 2))
