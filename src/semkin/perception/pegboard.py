"""Pegboards: a board region, its holes with grid (row, col) or clock indices, and which are filled.

A region is a board when its top is a flat plate (at least 8 mm above the table) with pits in it
and at least two pieces of hole evidence: empty holes (pits of one size) and pegs seated in holes
(pegs with pieces of pit around them). The hole size comes from the empty pits, else from the pits
around the seated pegs. Every index is computed geometrically, never guessed:

1. the board frame: minimum-area rectangle of the top-surface points; of its axes the one nearest
   world +x (image-up) is the board's x, so a board turned by more than 45 degrees is re-indexed in
   the image frame (DESIGN.md, "Scene files");
2. hole candidates: pits (pixels well below the top inside the board outline; centre = middle of
   the rays through them meeting the top plane, which is the hole's opening) and pegs standing
   inside the outline (filled holes);
3. a complete lattice centred on the board (rows x cols at one pitch) or a circle of N equally
   spaced holes explains the candidates; a least-squares fit of that model gives every hole's centre;
4. grid indices: row 0 is the row of largest board-x (image-top), column 0 that of largest board-y
   (image-left), in the board axes of step 1 (a rows x cols grid turned by about 90 degrees is seen
   as cols x rows); circle indices run clockwise seen from above, 0 on the hole nearest image-up
   (table +x) from the board centre (12 o'clock), for any yaw and any hole count.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.se3 import SE3
from semkin.perception.attributes import Measurement, axis_nearest_x, footprint
from semkin.perception.config import PerceptionConfig
from semkin.perception.geometry import SceneGeometry, quantile
from semkin.perception.segment import Region

log = logging.getLogger(__name__)
F64 = NDArray[np.float64]
#: Longest footprint side over the shortest of a peg's part above the board that may be seated in
#: a hole (a standing peg ~1-1.2; a peg lying across the board ~3).
SEATED_MAX_ELONGATION = 1.6


@dataclass
class Hole:
    index: tuple[int, ...]
    centre_xy: F64  # table frame
    filled: bool
    peg: int | None = None  # region index of the peg standing in it


@dataclass
class Board:
    region: int  # index into the region list
    absorbed: list[int]  # regions that are part of the board (pits seen as their own colour)
    centre_xy: F64  # table frame
    yaw: float  # board +x axis in the table frame
    long: float
    short: float
    top: float  # height of the top surface above the table plane, m
    hole_size: float
    hole_depth: float
    layout: dict[str, Any]
    holes: list[Hole] = field(default_factory=list)
    mask: NDArray[np.bool_] | None = None  # full-image mask: board + pits, no pegs
    #: Seated pegs: region index -> (axis centre (x, y) in the table frame, diameter), from the part
    #: of the peg above the board.
    seated: dict[int, tuple[F64, float]] = field(default_factory=dict)
    #: Seated pegs seen as several regions (a lit and a shaded side of another colour class): the
    #: region in ``seated`` -> the other pieces of that peg.
    pieces: dict[int, list[int]] = field(default_factory=dict)


def find_boards(regions: list[Region], meas: list[Measurement | None],
                geometry: SceneGeometry, world_T_table: SE3, config: PerceptionConfig) -> list[Board]:
    boards: list[Board] = []
    taken: set[int] = set()
    order = sorted(range(len(regions)), key=lambda i: -regions[i].area)
    for i in order:
        m = meas[i]
        if i in taken or m is None or regions[i].area < 800 or m.height < 0.008 or regions[i].hint == "button":
            continue
        if not _may_have_pits(i, regions, meas, geometry, config):
            continue
        b = _board(i, regions, meas, geometry, world_T_table, config, taken)
        if b is not None:
            boards.append(b)
            taken.add(i)
            taken.update(b.absorbed)
            taken.update(h.peg for h in b.holes if h.peg is not None)
            taken.update(j for js in b.pieces.values() for j in js)
    return boards


def _may_have_pits(i: int, regions: list[Region], meas: list[Measurement | None], geometry: SceneGeometry,
                   config: PerceptionConfig) -> bool:
    """Cheap necessary condition for a board: low pixels inside the region (a neutral board's pits
    belong to it) or at least two low regions inside its box (a coloured board's pits do not)."""
    reg, m = regions[i], meas[i]
    assert m is not None
    low = m.height - config.hole_min_depth_m
    rows, cols = reg.pixels()
    rows, cols = rows[::4], cols[::4]
    hs = geometry.height[rows, cols]
    with np.errstate(invalid="ignore"):
        cand = hs < low
    # hole bottoms face up; an object's side faces, low too, do not
    if int(cand.sum()) >= 8 and int(geometry.up_facing(rows[cand], cols[cand]).sum()) >= 8:
        return True
    r0, c0, r1, c1 = reg.box
    inside = rising = 0
    for j, r in enumerate(regions):
        mj = meas[j]
        if j != i and mj is not None and r.box[0] >= r0 and r.box[1] >= c0 and r.box[2] <= r1 and r.box[3] <= c1:
            if mj.height < low:
                inside += 1
            elif mj.height > m.height + 0.005:
                rising += 1
    # Two pits, or one pit and pegs standing in the outline (a board with all holes but one filled).
    return inside >= 2 or (inside >= 1 and rising >= 1)


def _board(i: int, regions: list[Region], meas: list[Measurement | None],
           geometry: SceneGeometry, world_T_table: SE3, config: PerceptionConfig, taken: set[int]) -> Board | None:
    reg = regions[i]
    m = meas[i]
    assert m is not None
    sl = reg.slices
    h = geometry.height[sl]
    rows, cols = reg.pixels()
    step = max(len(rows) // 4000, 1)
    rows_s, cols_s = rows[::step], cols[::step]
    hr = geometry.height[rows_s, cols_s]
    up = geometry.up_facing(rows_s, cols_s)
    # The plate's level, not the region's highest points: pegs of a like colour standing in the
    # holes (their sides shaded into the board's colour class) may belong to the region.
    level = plate_level(hr[up])
    if level is None:
        level = m.height
    # Cheap test first: at least two pits (pixels well below the top) inside the outline.
    contours, _ = cv2.findContours(reg.crop.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    filled = np.zeros(reg.crop.shape, np.uint8)
    cv2.drawContours(filled, contours, -1, 1, thickness=-1)
    outline = filled.astype(bool)
    with np.errstate(invalid="ignore"):
        low = outline & (h < level - config.hole_min_depth_m) & geometry.valid[sl]
    n_low, _, st_low, _ = cv2.connectedComponentsWithStats(low.astype(np.uint8), connectivity=8)
    areas = st_low[1:, cv2.CC_STAT_AREA]
    # Several pits, none of them most of the outline (a tray's or bowl's inside is one big pit).
    if int((areas >= 15).sum()) < 2 or areas.max() > 0.3 * float(outline.sum()):
        log.debug("region %d: no board (pits %s of outline %d)", i, sorted(areas.tolist())[-4:], int(outline.sum()))
        return None
    tops = hr[up & (hr > 0.5 * level)]
    if len(tops) < 50 or float(up.mean()) < 0.25:  # a board's top is mostly flat plate, unlike a tray's rim
        log.debug("region %d: no board (top not flat: %d points, %.2f up-facing)", i, len(tops), float(up.mean()))
        return None
    top = quantile(tops, 0.5)
    # Pegs and other objects rising above the board are not pits; regions lying low inside are.
    above = np.zeros_like(outline)
    absorbed: list[int] = []
    for j, r in enumerate(regions):
        if j == i or j in taken or not _overlap(r.box, reg.box):
            continue
        inside = r.in_box(reg.box)
        if not inside.any():
            continue
        mj = meas[j]
        if mj is not None and _rises(mj, top + 0.003):
            above |= inside
        elif float((inside & outline).sum()) >= 0.9 * r.area:
            absorbed.append(j)
    absorbed_set = set(absorbed)
    with np.errstate(invalid="ignore"):
        pit = outline & ~above & (h < top - config.hole_min_depth_m) & geometry.valid[sl]
    n, lab, stats, _ = cv2.connectedComponentsWithStats(pit.astype(np.uint8), connectivity=8)
    plane_n, plane_d = geometry.plane.normal, geometry.plane.offset
    table_T_world = world_T_table.inverse()
    big = [k for k in range(1, n) if stats[k, cv2.CC_STAT_AREA] >= 15]
    if not big:
        log.debug("region %d: no board (no pit of 15 px)", i)
        return None
    # Rays through a pit meet the top plane inside the hole's opening (all pits in one go).
    pr, pc = np.nonzero(pit)
    pl = lab[pr, pc]
    keep = np.isin(pl, big)
    pr, pc, pl = pr[keep], pc[keep], pl[keep]
    opening = geometry.camera.intersect_plane(pc + reg.box[1], pr + reg.box[0], plane_n, plane_d + top)
    xy_all = table_T_world.apply(opening)[:, :2]
    order = np.argsort(pl, kind="stable")
    bounds = np.searchsorted(pl[order], big + [n])
    pits = [xy_all[order[bounds[q]:bounds[q + 1]]] for q in range(len(big))]
    # Board frame: the footprint of the whole region (its outer walls included).
    centre, yaw, long, short = m.centre_xy, m.yaw, m.long, m.short
    yaw_long = yaw
    yaw = axis_nearest_x(yaw, square=True)
    # Half extents along the board's x and y (its x is the long side's axis or the short side's).
    turned = abs(math.sin(yaw - yaw_long)) > 0.5
    half_u, half_v = ((short, long) if turned else (long, short))
    half_u, half_v = half_u / 2, half_v / 2
    c, s = math.cos(yaw), math.sin(yaw)
    Rb = np.array([[c, -s], [s, c]])

    def to_board(p: F64) -> F64:
        return (p - centre) @ Rb

    pit_uv, sizes = [], []
    kept_pits = []
    for xy in pits:
        uv = to_board(xy)
        lo, hi = uv.min(axis=0), uv.max(axis=0)
        # A hole lies inside the board's rectangle with a wall round it; low pixels reaching its
        # border are table seen past the edge (a neighbour of a like colour merged into the region).
        if lo[0] < -half_u + 0.002 or lo[1] < -half_v + 0.002 or hi[0] > half_u - 0.002 or hi[1] > half_v - 0.002:
            continue
        kept_pits.append(xy)
        pit_uv.append((lo + hi) / 2)
        sizes.append(float((hi - lo).max()))
    pits = kept_pits
    # Extents between pixel centres miss one pixel's footprint on the plate.
    px_m = float(np.nanmedian(geometry.camera.world_T_camera.inverse().apply(
        world_T_table.apply(np.array([[*centre, top]])))[:, 2])) / geometry.camera.info.fx
    # Pegs standing in the outline, rising above the top: their part above the board gives the
    # peg's axis (whatever the colour seam around it in the hole). A standing peg's part above the
    # board is round in the footprint; a peg (or anything) lying on the board is long and thin,
    # stands in no hole, and the pits beside it are empty holes, not pieces of a filled one.
    peg_cand: list[tuple[int, F64, float, F64, float]] = []  # region, uv, long side, centre, diameter
    risers: list[tuple[int, F64, float]] = []  # region, uv, long side: all that rise in the outline
    for j in range(len(regions)):
        mj = meas[j]
        if j == i or j in taken or j in absorbed_set or mj is None or mj.height < top + 0.005 \
                or not _rises(mj, top + 0.003):
            continue
        above_pts = mj.points[mj.points[:, 2] > top + 0.002]
        if len(above_pts) < 8:
            continue
        peg_c, _, peg_l, peg_s = footprint(above_pts[:, :2])
        uv = to_board(peg_c)
        if abs(uv[0]) < half_u - 0.003 and abs(uv[1]) < half_v - 0.003:
            risers.append((j, uv, peg_l))
            if peg_l < 0.08 and peg_l < SEATED_MAX_ELONGATION * peg_s:
                peg_cand.append((j, uv, peg_l, peg_c, (peg_l + peg_s) / 2))
    # A filled hole shows only pieces of the gap between its peg and its walls: pits touching a
    # peg (centre within the peg's radius plus the piece's half size) are those pieces. The hole
    # size comes from the other pits, the empty holes (their median would otherwise be a piece's
    # size on a board with many filled holes), else from the pieces around each peg taken together.
    ring_of: dict[int, int] = {}
    for k, (p, sz) in enumerate(zip(pit_uv, sizes, strict=True)):
        for qi, (_, uv, _, _, dp) in enumerate(peg_cand):
            if math.hypot(*(p - uv)) < 1.15 * (dp / 2 + sz / 2) + px_m:
                ring_of[k] = qi
                break
    free_k = [k for k in range(len(pits)) if k not in ring_of]
    size = 0.0
    if free_k:
        areas_f = np.array([len(pits[k]) for k in free_k], float)
        solid = [k for k, a in zip(free_k, areas_f, strict=True) if a >= 0.25 * areas_f.max()]
        size = float(np.median([sizes[k] for k in solid])) + px_m
    elif ring_of:
        ext = []
        for qi in set(ring_of.values()):
            uv = np.concatenate([to_board(pits[k]) for k, qq in ring_of.items() if qq == qi])
            ext.append(float((uv.max(axis=0) - uv.min(axis=0)).max()))
        dp_med = float(np.median([peg_cand[qi][4] for qi in set(ring_of.values())]))
        size = max(float(np.median(ext)) + px_m, dp_med + 2 * px_m)
    if not 0.006 < size < 0.08:
        log.debug("region %d: no board (hole size %.4f m)", i, size)
        return None
    peg_uv: list[tuple[int, F64]] = []
    pegs: dict[int, tuple[F64, float]] = {}
    for j, uv, peg_l, peg_c, dp in peg_cand:
        if peg_l < 2 * size:
            peg_uv.append((j, uv))
            pegs[j] = (peg_c, dp)
    ok = [k for k in free_k if 0.5 * size < sizes[k] < 1.6 * size]
    # Hole evidence: empty holes and pegs seen seated in a hole (pieces of pit around them); pegs
    # standing on a plain top are no evidence of holes.
    ringed = {peg_cand[qi][0] for qi in ring_of.values()}
    # On a dark board the gaps round seated pegs give no depth (no pit pieces to ring them): with
    # an empty hole of the size seen, pegs count too when, all together, they are enough to pin a
    # layout down (four or more), which must then explain every one of them.
    pinned = len(ok) >= 1 and len(ok) + len(peg_uv) >= 4
    if len(ok) + len([j for j, _ in peg_uv if j in ringed]) < 2 and not pinned:
        log.debug("region %d: no board (%d pits of the hole size %.4f, sizes %s)", i, len(ok), size,
                  [round(sizes[k], 4) for k in free_k])
        return None
    pit_uv = [pit_uv[k] for k in ok]
    # Pieces of one hole merge: centres closer than a hole.
    merged: list[tuple[F64, int]] = []
    for p in pit_uv:
        for g_i, (q, cnt) in enumerate(merged):
            if math.hypot(*(p - q)) < 0.6 * size:
                merged[g_i] = ((q * cnt + p) / (cnt + 1), cnt + 1)
                break
        else:
            merged.append((p, 1))
    # A filled hole's pit is biased (the peg hides part of it): the peg stands for the hole instead
    # (at lower weight: it has play in the hole).
    free_pits = [(p, 1.0 if cnt == 1 else 0.3) for p, cnt in merged
                 if not any(math.hypot(*(p - uv)) < size for _, uv in peg_uv)]
    # One peg seen as two regions (its lit and its shaded side) stands for one hole.
    peg_pts: list[tuple[F64, int]] = []
    for _, uv in peg_uv:
        for g_i, (q, cnt) in enumerate(peg_pts):
            if math.hypot(*(uv - q)) < 0.6 * size:
                peg_pts[g_i] = ((q * cnt + uv) / (cnt + 1), cnt + 1)
                break
        else:
            peg_pts.append((uv, 1))
    cand = np.array([*[p for p, _ in free_pits], *[q for q, _ in peg_pts]])
    w = np.array([wt for _, wt in free_pits] + [0.3] * len(peg_pts))
    if len(cand) < 2:
        return None
    layout, holes = _fit_layout(cand, w)
    if layout is None:
        log.info("region %d has %d pits but no grid or circle explains them", i, len(pit_uv))
        return None
    if layout["type"] == "circle":
        holes = _circle_from_image_up(holes, yaw)
    # Filled: a peg within half a hole of the site. A peg may be seen as pieces (a lit and a
    # shaded side of two colour classes, each too long for its width to be a peg): anything
    # rising there no wider than the hole is a piece of it; the largest piece stands for the peg.
    site_xy = np.array([site for _, site in holes])
    at_site: dict[int, list[int]] = {}
    as_peg = {j for j, _ in peg_uv}
    for j, uv, peg_l in risers:
        if j not in as_peg and peg_l > size:
            continue
        d = np.hypot(*(site_xy - uv).T)
        k = int(np.argmin(d))
        if d[k] < size / 2:
            at_site.setdefault(k, []).append(j)
    peg_sites: dict[int, int] = {}
    pieces: dict[int, list[int]] = {}
    for k, js in at_site.items():
        js = sorted(js, key=lambda j: -regions[j].area)
        peg_sites[k] = js[0]
        if len(js) > 1:
            pieces[js[0]] = js[1:]
        if len(js) > 1 or js[0] not in pegs:
            # The peg's axis and diameter from all its pieces' part above the board.
            up_pts = np.concatenate([meas_j.points[meas_j.points[:, 2] > top + 0.002]
                                     for meas_j in (meas[j] for j in js) if meas_j is not None])
            peg_c, _, peg_l, peg_s = footprint(up_pts[:, :2])
            pegs[js[0]] = (peg_c, (peg_l + peg_s) / 2)
    hole_list = []
    for k, (idx, site) in enumerate(holes):
        hole_list.append(Hole(idx, centre + Rb @ site, k in peg_sites, peg_sites.get(k)))
    hole_depth = top - quantile(h[pit], 0.1)
    mask_crop = (reg.crop | outline) & ~above
    full = np.zeros(reg.shape, bool)
    full[sl] = mask_crop
    for j in absorbed:
        full[regions[j].slices] |= regions[j].crop
    seated = {j: pegs[j] for j in peg_sites.values()}
    return Board(i, absorbed, centre, yaw, long, short, top, size, hole_depth, layout, hole_list, full, seated, pieces)


def plate_level(h_up: NDArray[np.floating], min_share: float = 0.25, bin_m: float = 0.0015,
                min_m: float = 0.004) -> float | None:
    """The height of the highest level holding at least ``min_share`` of a region's up-facing
    points (those ``min_m`` or more above the table), in windows of three ``bin_m`` bins: a board's
    plate, not the tops of pegs merged into it (a small share) nor its hole bottoms (lower). None
    with fewer than 50 such points."""
    v = np.asarray(h_up, dtype=np.float64)
    v = v[np.isfinite(v) & (v >= min_m)]
    if len(v) < 50:
        return None
    k = np.floor(v / bin_m).astype(np.int64)
    k -= int(k.min())
    counts = np.bincount(k)
    win = counts.copy()
    win[1:] += counts[:-1]
    win[:-1] += counts[1:]
    ok = np.flatnonzero(win >= min_share * len(v))
    if len(ok) == 0:
        return None
    c = int(ok[-1])
    return float(np.median(v[np.abs(k - c) <= 1]))


def _rises(m: Measurement, level: float) -> bool:
    """A good part of the region stands above ``level`` (not a few edge pixels of mixed depth, as
    on a piece of pit beside a seated peg)."""
    return bool(m.height > level and float(np.mean(m.points[:, 2] > level)) >= 0.25)


def _fit_layout(cand: F64, w: F64) -> tuple[dict[str, Any] | None, list[tuple[tuple[int, ...], F64]]]:
    """A grid or circle explaining the candidate hole centres (board frame), weighted by ``w``."""
    if len(cand) < 2:
        return None, []
    d = np.linalg.norm(cand[:, None] - cand[None], axis=-1)
    np.fill_diagonal(d, np.inf)
    pitch = float(np.median(d.min(axis=1)))
    fits = [f for f in (_fit_grid(cand, w, pitch), _fit_circle(cand, w, pitch)) if f is not None]
    if not fits and len(cand) >= 5:
        # Candidates off the lattice's phase (a pit of table seen past the board's edge) are no
        # holes: keep those within a quarter pitch of the lattice through most candidates.
        on = _on_lattice(cand, pitch)
        if 2 <= int(on.sum()) < len(cand):
            fits = [f for f in (_fit_grid(cand[on], w[on], pitch),) if f is not None]
    if not fits and len(cand) >= 5:
        # One spurious candidate (a pit of invalid depth beside a peg, a stray piece) must not hide
        # the board: leave each out in turn, keep the best fit.
        for k in range(len(cand)):
            keep = np.arange(len(cand)) != k
            fits += [f for f in (_fit_grid(cand[keep], w[keep], pitch), _fit_circle(cand[keep], w[keep], pitch))
                     if f is not None]
    if not fits:
        return None, []
    # A grid is preferred when it explains the candidates about as well (a 2x2 grid is also a circle
    # of 4 holes turned by 45 degrees).
    best = min(fits, key=lambda f: f[2] + (0.1 * pitch if f[0]["type"] == "circle" else 0.0))
    return best[0], best[1]


def _on_lattice(cand: F64, pitch: float) -> NDArray[np.bool_]:
    """Which candidates lie within a quarter pitch (in u and v) of the square lattice, in the board
    axes, whose phase the most candidates share (each candidate tried as its anchor)."""
    best = np.zeros(len(cand), bool)
    for anchor in cand:
        d = (cand - anchor) / pitch
        on = (np.abs(d - np.rint(d)) < 0.25).all(axis=1)
        if on.sum() > best.sum():
            best = on
    return best


def _fit_grid(cand: F64, w: F64, pitch: float) -> tuple[dict[str, Any], list, float] | None:
    R = int(round(2 * np.abs(cand[:, 0]).max() / pitch)) + 1
    C = int(round(2 * np.abs(cand[:, 1]).max() / pitch)) + 1
    if R * C > 400:
        return None
    r = np.rint((R - 1) / 2 - cand[:, 0] / pitch).astype(int)
    c = np.rint((C - 1) / 2 - cand[:, 1] / pitch).astype(int)
    if r.min() < 0 or c.min() < 0 or r.max() >= R or c.max() >= C:
        return None
    U0, V0 = (R - 1) / 2 - r, (C - 1) / 2 - c
    # u = du + a U0 - b V0 ; v = dv + b U0 + a V0   (a, b) = pitch (cos, sin) of a small rotation
    A = np.zeros((2 * len(cand), 4))
    A[0::2] = np.column_stack([np.ones_like(U0), np.zeros_like(U0), U0, -V0])
    A[1::2] = np.column_stack([np.zeros_like(U0), np.ones_like(U0), V0, U0])
    y = cand.reshape(-1)
    W = np.repeat(w, 2)
    sol, *_ = np.linalg.lstsq(A * W[:, None], y * W, rcond=None)
    resid = np.abs(A @ sol - y).reshape(-1, 2).max(axis=1)
    sites = {(int(a), int(b)) for a, b in zip(r, c, strict=True)}
    if resid.max() > pitch / 4 or len(sites) < len(cand) or len(sites) < 0.75 * R * C:
        return None
    du, dv, a, b = sol
    holes = []
    for rr in range(R):
        for cc in range(C):
            u0, v0 = (R - 1) / 2 - rr, (C - 1) / 2 - cc
            holes.append(((rr, cc), np.array([du + a * u0 - b * v0, dv + b * u0 + a * v0])))
    score = float(np.mean(resid)) + (R * C - len(sites)) * pitch
    return {"type": "grid", "rows": R, "cols": C, "pitch_m": round(float(math.hypot(a, b)), 4)}, holes, score


def _fit_circle(cand: F64, w0: F64, pitch: float) -> tuple[dict[str, Any], list, float] | None:
    if len(cand) < 3:
        return None
    rho = np.linalg.norm(cand, axis=1)
    if rho.mean() < pitch / 2 or rho.std() > 0.1 * rho.mean():
        return None
    ang = np.sort(np.arctan2(cand[:, 1], cand[:, 0]))
    gaps = np.diff(np.concatenate([ang, ang[:1] + 2 * math.pi]))
    # The commonest gap is one step (filled holes missing from the candidates make a few gaps wider).
    step = float(np.median(gaps))
    N = int(round(2 * math.pi / step))
    if N < 2 or N > 48:
        return None
    dth = 2 * math.pi / N
    th = np.arctan2(cand[:, 1], cand[:, 0])
    # The holes' phase (a hole need not lie on the board's +x axis: 7 holes turned by 200 deg).
    phase = float(np.angle(np.mean(np.exp(1j * N * th)))) / N
    idx = np.rint((phase - th) / dth).astype(int) % N
    # u = du + A cos(i dth) + B sin(i dth) ; v = dv + B cos(i dth) - A sin(i dth)
    ci, si = np.cos(idx * dth), np.sin(idx * dth)
    M = np.zeros((2 * len(cand), 4))
    M[0::2] = np.column_stack([np.ones_like(ci), np.zeros_like(ci), ci, si])
    M[1::2] = np.column_stack([np.zeros_like(ci), np.ones_like(ci), -si, ci])
    w = np.repeat(w0, 2)
    y = cand.reshape(-1)
    sol, *_ = np.linalg.lstsq(M * w[:, None], y * w, rcond=None)
    resid = np.abs(M @ sol - y).reshape(-1, 2).max(axis=1)
    if resid.max() > pitch / 4 or len(set(idx.tolist())) < len(cand):
        return None
    du, dv, A, B = sol
    holes = []
    for k in range(N):
        ck, sk = math.cos(k * dth), math.sin(k * dth)
        holes.append(((k,), np.array([du + A * ck + B * sk, dv + B * ck - A * sk])))
    score = float(np.mean(resid)) + (N - len(cand)) * pitch
    return {"type": "circle", "holes": N, "radius_m": round(float(math.hypot(A, B)), 4)}, holes, score


def _circle_from_image_up(holes: list[tuple[tuple[int, ...], F64]], yaw: float) -> list[tuple[tuple[int, ...], F64]]:
    """Circle indices from the hole nearest image-up (table +x) seen from the board centre, whatever
    the board's yaw or hole count (the board axis nearest +x may fall between two holes)."""
    n = len(holes)
    ang = [abs((yaw + math.atan2(site[1], site[0]) + math.pi) % (2 * math.pi) - math.pi) for _, site in holes]
    k0 = int(np.argmin(ang))
    return sorted(((((k - k0) % n,), site) for k, (_, site) in enumerate(holes)), key=lambda h: h[0])


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
