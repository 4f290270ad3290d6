"""Workspace scan fusion: several wrist views -> one set of marks and one top-down SoM image.

``fuse(views, config)`` is pure: it takes the (observation, perceived scene) of each view and
returns one :class:`~semkin.perception.types.PerceivedScene`:

1. **Top-down image.** Every view's valid depth pixels, back-projected into the world (the same
   levelled geometry ``perceive`` measured from), are binned into an orthographic grid over the
   workspace rectangle plus a margin (``FusionConfig``: image-up = world +x, image-right = world -y,
   ``pixel_m`` per pixel); a cell keeps the highest point a view saw there (a top-down z-buffer),
   and of the views that saw a cell, the one whose camera is nearest to it horizontally (the least
   oblique look). Gaps of up to ``fill_px`` pixels (a side hidden from every camera) take the mean
   colour of their seen neighbours;
   a cell no view saw stays dark gray. The image is stored as the ``observation`` of a virtual
   camera ``ORTHO_CAMERA_HEIGHT_M`` above the table looking straight down: a pinhole that far is
   orthographic to 0.2 mm over the workspace, so code that reads an observation (pixel pointing on
   the SoM image, ``place_at``'s view check) reads the fused image unchanged. Its depth is that
   distance minus the height; it is *not* for ``perceive`` (whose depth filter stops at 6.5 m):
   per-pixel work uses ``views``.
2. **Sightings.** Each view's object and board marks (holes go with their board) are projected
   into the grid (their mask pixels' world points; pixels without depth meet the plane of the
   mark's top), giving a footprint. A sighting is **cut** when its mask comes within ``border_px``
   of the image border (or perception marked it partial): the rest of the object may lie outside
   that view. Each view's points are those of the geometry ``perceive`` measured from
   (``PerceivedScene.geometry``), recomputed only when a scene lacks it.
3. **Dedup.** Two sightings from different views are one object when their footprints overlap
   (intersection over the smaller footprint >= ``overlap_min``), their tops are at the same height
   (within ``height_tol_m`` or ``height_tol_frac`` of the taller) and, when both are whole and
   overlap less than ``same_place_overlap``, they have the same colour name and board-ness (a cut
   sighting's colour and shape class are not trusted; two whole sightings of one footprint at one
   height are one object even when the light of two views names its colour differently). Pairs join
   greedily, best match first; two sightings of one view never join (perception there told them
   apart); pairs are taken by intersection over union. A cut sighting may be lower than a whole
   one (its top may be cut off), never higher (``cut_rise_m``); one higher than every whole sighting
   of its group leaves it.
   The shape class is not a condition: the sightings of one object from two sides may be classed
   differently, and the measured one decides. Then a group seen only cut whose footprint lies
   mostly (``overlap_min``) on an object seen whole (grown by ``piece_reach_px``) joins that object:
   it is a piece of it; so does one lying mostly on a larger group seen only cut, no higher; and two
   groups on one footprint (``same_place_overlap``) at one height are one object (a view may split
   one object into two marks).
4. **Measurement.** An object with a whole sighting is measured from it (frame, extents, colour,
   shape, a board's holes and their indices: the view's own, geometric in the table frame, so any
   view that sees the board whole numbers its holes alike); of several whole sightings, one that
   recognised a board with holes first, then the one nearest its image's centre (least oblique). An object cut in every view it
   appears in is a **partial mark**: ``partial`` is set, its shape class is ``partial`` (never a
   class it was not seen to have), its frame, extents and colour are those of its largest piece,
   and a partial board gets no holes.
5. **Ids**: as one view numbers them, over the fused image: objects in reading order (rows of
   ``ROW_BAND_PX`` pixels from the top, left to right, by the footprint's centroid), each board
   followed at once by its holes in index order.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace

import cv2
import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field

from semkin.core.errors import SemkinError
from semkin.core.observation import CameraInfo, Observation
from semkin.core.se3 import SE3
from semkin.perception.config import PerceptionConfig
from semkin.perception.geometry import SceneGeometry, compute_geometry
from semkin.perception.pipeline import ROW_BAND_PX, near_border
from semkin.perception.som import Placement, draw_som, label_size, label_text, mark_color, place_labels
from semkin.perception.types import Mark, OrthoGrid, PerceivedScene

#: Height (m) of the virtual camera of the fused image (see the module docstring).
ORTHO_CAMERA_HEIGHT_M = 1000.0
#: The colour of top-down cells no view saw.
UNSEEN_RGB = (40, 40, 40)


class FusionConfig(BaseModel):
    """Options of :func:`fuse`. Units in the names; unknown keys fail."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    x_m: tuple[float, float] = Field(default=(0.25, 0.75), description="workspace rectangle, world x range, m "
                                     "(the default is semkin.library.positions.WORKSPACE_X_M)")
    y_m: tuple[float, float] = Field(default=(-0.40, 0.40), description="workspace rectangle, world y range, m")
    margin_m: float = Field(default=0.06, ge=0, description="the top-down image covers the rectangle plus this, m "
                            "(marks wholly outside it are dropped: off the workspace)")
    pixel_m: float = Field(default=0.00125, gt=0, description="top-down image: metres per pixel")
    border_px: int = Field(default=3, ge=0, description="a mask this close to the image border is cut, px")
    overlap_min: float = Field(default=0.5, gt=0, le=1, description="footprint intersection over the smaller "
                               "footprint above which two sightings may be one object")
    height_tol_m: float = Field(default=0.008, ge=0, description="tops of one object's sightings differ by at most "
                                "this, m (or height_tol_frac of the taller)")
    height_tol_frac: float = Field(default=0.15, ge=0)
    cut_rise_m: float = Field(default=0.004, ge=0, description="a sighting cut at the border may have lost the "
                              "object's top, never gained height: it is at most this much higher, m (depth noise)")
    same_place_overlap: float = Field(default=0.7, gt=0, le=1, description="two whole sightings overlapping this "
                                      "much at the same height are one object even if their colour names differ")
    fill_px: int = Field(default=3, ge=0, description="top-down gaps up to this wide are filled, px")
    piece_reach_px: int = Field(default=2, ge=0, description="a piece seen cut at a view's border (a side wall, "
                                "a rim) may reach this far past the footprint of the object it belongs to, px")

    def grid(self) -> OrthoGrid:
        m = self.margin_m
        return OrthoGrid((self.x_m[0] - m, self.x_m[1] + m), (self.y_m[0] - m, self.y_m[1] + m), self.pixel_m)


@dataclass(eq=False)
class _Foot:
    """A set of top-down pixels: a mask ``crop`` whose (0, 0) is grid pixel (``r0``, ``c0``)."""

    r0: int
    c0: int
    crop: NDArray[np.bool_]

    @staticmethod
    def empty() -> _Foot:
        return _Foot(0, 0, np.zeros((0, 0), bool))

    @property
    def area(self) -> int:
        cached = self.__dict__.get("_area")
        if cached is None:
            cached = self.__dict__["_area"] = int(np.count_nonzero(self.crop))
        return cached

    @property
    def box(self) -> tuple[int, int, int, int]:
        """(row0, col0, row1, col1), end-exclusive."""
        return self.r0, self.c0, self.r0 + self.crop.shape[0], self.c0 + self.crop.shape[1]

    def pixels(self) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        """(rows, cols) in the grid, in raster order."""
        r, c = np.nonzero(self.crop)
        return r + self.r0, c + self.c0

    def inter(self, other: _Foot) -> int:
        """How many pixels the two share."""
        a, b = self.box, other.box
        r0, c0, r1, c1 = max(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), min(a[3], b[3])
        if r1 <= r0 or c1 <= c0:
            return 0
        return int(np.count_nonzero(self.crop[r0 - a[0]:r1 - a[0], c0 - a[1]:c1 - a[1]]
                                    & other.crop[r0 - b[0]:r1 - b[0], c0 - b[1]:c1 - b[1]]))

    def grown(self, px: int) -> _Foot:
        """Grown by ``px`` pixels every way (a square neighbourhood)."""
        if px <= 0 or not self.crop.size:
            return self
        k = np.ones((2 * px + 1, 2 * px + 1), np.uint8)
        return _Foot(self.r0 - px, self.c0 - px, cv2.dilate(np.pad(self.crop, px).view(np.uint8), k).view(bool))

    def union(self, other: _Foot) -> _Foot:
        if not self.crop.size:
            return other
        a, b = self.box, other.box
        r0, c0, r1, c1 = min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3])
        crop = np.zeros((r1 - r0, c1 - c0), bool)
        for f, (fr0, fc0, fr1, fc1) in ((self, a), (other, b)):
            crop[fr0 - r0:fr1 - r0, fc0 - c0:fc1 - c0] |= f.crop
        return _Foot(r0, c0, crop)


@dataclass(eq=False)
class _Sighting:
    view: int
    mark: Mark
    foot: _Foot  # top-down footprint
    cut: bool
    top_m: float
    holes: list[Mark] = field(default_factory=list)
    centre_dist: float = 0.0  # of the mark's label point from its image's centre, relative (0 centre, 1 corner)

    @property
    def area(self) -> int:
        return self.foot.area

    @property
    def board_like(self) -> bool:
        return self.mark.shape == "board"


def ortho_observation(grid: OrthoGrid, rgb: NDArray[np.uint8], height_m: NDArray[np.float32], joints: NDArray[np.float64],
                      gripper_m: float, time_s: float) -> Observation:
    """The top-down image as the observation of a virtual camera ``ORTHO_CAMERA_HEIGHT_M`` above
    the grid's centre, looking down with image-up = +x (K with pixel centres at +0.5)."""
    H, W = grid.shape
    f = ORTHO_CAMERA_HEIGHT_M / grid.pixel_m
    K = np.array([[f, 0.0, W / 2], [0.0, f, H / 2], [0.0, 0.0, 1.0]])
    R = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    centre = np.array([(grid.x_m[0] + grid.x_m[1]) / 2, (grid.y_m[0] + grid.y_m[1]) / 2, ORTHO_CAMERA_HEIGHT_M])
    depth = (np.float32(ORTHO_CAMERA_HEIGHT_M) - height_m).astype(np.float32)
    return Observation(rgb, depth, CameraInfo(W, H, K), SE3(R, centre), np.asarray(joints, float), float(gripper_m), time_s)


def _render_view(grid: OrthoGrid, geom: SceneGeometry
                 ) -> tuple[NDArray[np.float32], NDArray[np.int32]]:
    """Top-down z-buffer of one view over the whole grid (flat): each cell's top height (-inf where
    the view saw nothing) and that point's pixel (flat index into the view's image)."""
    H, W = grid.shape
    X, Y, Z = geom.xyz
    inv = np.float32(1.0 / grid.pixel_m)
    with np.errstate(invalid="ignore"):
        rf = (np.float32(grid.x_m[1]) - X) * inv
        cf = (np.float32(grid.y_m[1]) - Y) * inv
        # No depth: NaN, which fails every comparison.
        src = np.flatnonzero((rf >= 0) & (rf < H) & (cf >= 0) & (cf < W))
    # Non-negative: truncation is the floor.
    cell = rf.ravel().take(src).astype(np.int32) * np.int32(W) + cf.ravel().take(src).astype(np.int32)
    z = Z.ravel().take(src)
    top = np.full(H * W, -np.inf, np.float32)
    np.maximum.at(top, cell, z)
    win = np.flatnonzero(z >= top.take(cell))  # the highest point of each cell (ties: the same height, any of them)
    pixel = np.zeros(H * W, np.int32)
    pixel[cell.take(win)] = src.take(win)
    return top, pixel


def _footprint(grid: OrthoGrid, geom: SceneGeometry, m: Mark) -> _Foot:
    """Top-down pixels of a view mark: its mask's world points (rays without depth meet the plane of
    the mark's top), closed by one pixel."""
    H, W = grid.shape
    x0, y0, x1, y1 = m.box_xyxy
    rr, cc = np.nonzero(m.mask[y0:y1, x0:x1])
    rr, cc = rr + y0, cc + x0
    flat = rr * geom.height.shape[1] + cc
    px, py = geom.xyz[0].ravel().take(flat).astype(float), geom.xyz[1].ravel().take(flat).astype(float)
    bad = ~np.isfinite(px)  # x and y are NaN together (no depth)
    if bad.any():
        p = geom.camera.intersect_plane(cc[bad], rr[bad], [0.0, 0.0, 1.0], float(m.world_T_mark.t[2]))
        px[bad], py[bad] = p[..., 0], p[..., 1]
    r, c = grid.pixels(px, py)
    keep = (r >= 0) & (r < H) & (c >= 0) & (c < W)
    if not keep.any():
        return _Foot.empty()
    r, c = r[keep], c[keep]
    r0, c0 = int(r.min()) - 1, int(c.min()) - 1
    crop = np.zeros((int(r.max()) - r0 + 2, int(c.max()) - c0 + 2), np.uint8)
    crop[r - r0, c - c0] = 1
    closed = cv2.morphologyEx(crop, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8)).view(bool)
    # The one-pixel frame may reach past the grid's edge: cut it there.
    a0, b0 = max(-r0, 0), max(-c0, 0)
    a1, b1 = min(H - r0, closed.shape[0]), min(W - c0, closed.shape[1])
    return _Foot(r0 + a0, c0 + b0, closed[a0:a1, b0:b1])


def _same_object(a: _Sighting, b: _Sighting, overlap: float, cfg: FusionConfig) -> bool:
    if overlap < cfg.overlap_min:
        return False
    tol = max(cfg.height_tol_m, cfg.height_tol_frac * max(a.top_m, b.top_m))
    if a.cut != b.cut:
        # A cut sighting may have lost the object's top (a tall object seen from the side at the
        # image border), never gained height.
        cut, whole = (a, b) if a.cut else (b, a)
        # (A piece of a peg seated in a board, cut at the border, stands above the board's top: it is
        # the peg's, not the board's.)
        return cut.top_m <= whole.top_m + cfg.cut_rise_m
    if abs(a.top_m - b.top_m) > tol:
        return False
    if not a.cut and not b.cut and overlap < cfg.same_place_overlap:
        # Two whole sightings that only partly overlap must agree on colour and board-ness; two
        # that cover the same footprint at the same height are one object whatever their names
        # (nothing else can be there: the name differs between views under other light).
        return a.mark.color == b.mark.color and a.board_like == b.board_like
    return True


def fuse(views: Sequence[tuple[Observation, PerceivedScene]], config: FusionConfig | None = None,
         perception: PerceptionConfig | None = None) -> PerceivedScene:
    """One scene of the workspace from the perceived views (see the module docstring).
    ``perception``: the options the views were perceived with (their geometry is recomputed)."""
    if not views:
        raise SemkinError("fuse: no views given (a workspace scan needs at least one)")
    cfg = config or FusionConfig()
    pcfg = perception or PerceptionConfig()
    t0, c0 = time.perf_counter(), time.thread_time()
    grid = cfg.grid()
    H, W = grid.shape
    best_d = np.full(H * W, np.inf, np.float32)
    height = np.full(H * W, -np.inf, np.float32)
    # Which point each cell shows: its pixel in all the views' images one after another; the
    # one past the last (``unseen``) is the colour of cells no view saw.
    offsets = np.cumsum([0] + [o.rgb.shape[0] * o.rgb.shape[1] for o, _ in views])
    unseen = int(offsets[-1])
    best_pixel = np.full(H * W, unseen, np.int32)
    row_x, _ = grid.world_xy(np.arange(H), np.zeros(H))
    _, col_y = grid.world_xy(np.zeros(W), np.arange(W))
    row_x, col_y = row_x.astype(np.float32), col_y.astype(np.float32)
    sightings: list[_Sighting] = []
    for v, (obs, scene) in enumerate(views):
        geom = scene.geometry if scene.geometry is not None else compute_geometry(obs, pcfg)
        top, pixel = _render_view(grid, geom)
        cam = geom.camera.world_T_camera.t.astype(np.float32)
        # Squared horizontal distance of every cell to this camera: a row term plus a column term.
        d = np.add.outer((row_x - cam[0]) ** 2, (col_y - cam[1]) ** 2).ravel()
        better = (d < best_d) & (top > -np.inf)
        np.copyto(best_d, d, where=better)
        np.copyto(height, top, where=better)
        pixel += np.int32(offsets[v])
        np.copyto(best_pixel, pixel, where=better)
        ih, iw = obs.rgb.shape[:2]
        for m in scene.marks:
            if m.shape == "hole":
                continue
            foot = _footprint(grid, geom, m)
            if foot.area == 0:
                continue
            lx, ly = m.label_xy
            cd = float(np.hypot((lx - iw / 2) / (iw / 2), (ly - ih / 2) / (ih / 2)) / np.sqrt(2))
            x0, y0, x1, y1 = m.box_xyxy
            # Perception may have found it cut already.
            cut = m.partial or near_border((y0, x0, y1, x1), m.mask.shape, cfg.border_px)
            s = _Sighting(v, m, foot, cut, float(m.world_T_mark.t[2]), centre_dist=cd)
            if m.shape == "board":
                s.holes = [h for h in scene.marks if h.shape == "hole" and h.board == m.id]
            sightings.append(s)
    height[~np.isfinite(height)] = np.nan
    colours = np.concatenate([*(o.rgb.reshape(-1, 3) for o, _ in views), np.array([UNSEEN_RGB], np.uint8)])
    image = colours.take(best_pixel, axis=0).reshape(H, W, 3)
    height_img = height.reshape(H, W)
    if cfg.fill_px > 0:
        image = _fill_gaps(image, np.isfinite(height_img), cfg.fill_px)
    clusters = _cluster(sightings, cfg)
    last_obs = views[-1][0]
    obs = ortho_observation(grid, np.ascontiguousarray(image), height_img, last_obs.joint_positions,
                            last_obs.gripper_opening_m, last_obs.time_s)
    marks, boxes, sources = _fused_marks(clusters, grid, cfg, pcfg)
    som = _draw(obs.rgb, marks, boxes, pcfg)
    timings = {"total": time.perf_counter() - t0, "cpu_total": time.thread_time() - c0,
               "views_total": sum(s.timings_s.get("total", 0.0) for _, s in views),
               "views_cpu_total": sum(s.timings_s.get("cpu_total", 0.0) for _, s in views)}
    kept = tuple(replace(s, geometry=None) if s.geometry is not None else s for _, s in views)
    return PerceivedScene(obs, tuple(marks), som, boxes, pcfg.labels, timings, views=kept, sources=sources, ortho=grid)


def _fill_gaps(image: NDArray[np.uint8], seen: NDArray[np.bool_], fill_px: int) -> NDArray[np.uint8]:
    """Unseen cells with seen cells on both sides within ``fill_px`` (a closing of the seen cells)
    take the mean colour of their seen neighbours, grown inwards one pixel a round."""
    k = np.ones((2 * fill_px + 1,) * 2, np.uint8)
    gaps = ~seen & cv2.erode(cv2.dilate(seen.view(np.uint8), k), k).view(bool)
    if not gaps.any():
        return image
    # Work in the gaps' bounding box only (grown by the fill distance).
    rows, cols = np.flatnonzero(gaps.any(axis=1)), np.flatnonzero(gaps.any(axis=0))
    H, W = seen.shape
    r0, r1 = max(int(rows[0]) - fill_px - 1, 0), min(int(rows[-1]) + fill_px + 2, H)
    c0, c1 = max(int(cols[0]) - fill_px - 1, 0), min(int(cols[-1]) + fill_px + 2, W)
    out = image.copy()
    img = out[r0:r1, c0:c1].astype(np.float32)
    have = seen[r0:r1, c0:c1].astype(np.float32)
    todo = gaps[r0:r1, c0:c1].copy()
    img *= have[..., None]
    for _ in range(fill_px + 1):
        if not todo.any():
            break
        s = cv2.boxFilter(img, -1, (3, 3), normalize=False, borderType=cv2.BORDER_CONSTANT)
        n = cv2.boxFilter(have, -1, (3, 3), normalize=False, borderType=cv2.BORDER_CONSTANT)
        now = todo & (n > 0)
        img[now] = s[now] / n[now][:, None]
        have[now] = 1.0
        todo &= ~now
    region = out[r0:r1, c0:c1]
    fill = gaps[r0:r1, c0:c1] & ~todo
    region[fill] = np.clip(np.rint(img[fill]), 0, 255).astype(np.uint8)
    return out


def _cluster(sightings: list[_Sighting], cfg: FusionConfig) -> list[list[_Sighting]]:
    """Sightings grouped into objects: greedy, best overlap first, never two of one view."""
    pairs: list[tuple[float, int, int]] = []
    for i in range(len(sightings)):
        for j in range(i + 1, len(sightings)):
            a, b = sightings[i], sightings[j]
            if a.view == b.view:
                continue
            inter = a.foot.inter(b.foot)
            ov = inter / max(min(a.area, b.area), 1)
            if _same_object(a, b, ov, cfg):
                # Best match first by intersection over union: two sightings of one object's whole
                # footprint pair before a small piece lying on it takes one of them.
                pairs.append((inter / max(a.area + b.area - inter, 1), i, j))
    pairs.sort(key=lambda p: (-p[0], p[1], p[2]))
    owner = list(range(len(sightings)))
    members: dict[int, list[int]] = {i: [i] for i in range(len(sightings))}
    for _ov, i, j in pairs:
        oa, ob = owner[i], owner[j]
        if oa == ob:
            continue
        if {sightings[k].view for k in members[oa]} & {sightings[k].view for k in members[ob]}:
            continue
        for k in members[ob]:
            owner[k] = oa
        members[oa] += members.pop(ob)
    # A cut sighting higher than every whole sighting of its group is no piece of that object (a
    # piece of a peg seated in a board, cut at the border, joined the board's cut sightings): it
    # goes back on its own, to be placed below.
    regrouped: dict[int, list[int]] = {}
    for ks in members.values():
        tops_whole = [sightings[k].top_m for k in ks if not sightings[k].cut]
        off = [k for k in ks if tops_whole and sightings[k].cut and sightings[k].top_m > max(tops_whole) + cfg.cut_rise_m]
        rest = [k for k in ks if k not in off]
        regrouped[min(rest)] = rest
        regrouped.update({k: [k] for k in off})
    members = regrouped
    # A group seen only cut that lies mostly (>= overlap_min of it) on the footprint of an object
    # seen whole (grown by ``piece_reach_px``: a side wall seen at the border projects onto the
    # footprint's edge) is a piece of that object (its colour or height misread at the border), not
    # another, partial object. So is one that lies mostly on a larger group seen only cut and is
    # no higher (a tray's floor and its rim, split at the border).
    foot = {g: _union(sightings[k].foot for k in ks) for g, ks in members.items()}

    def top(g: int) -> float:
        return max(sightings[k].top_m for k in members[g])

    def cut_only(g: int) -> bool:
        return all(sightings[k].cut for k in members[g])

    whole = [g for g in members if not cut_only(g)]
    for g in sorted((g for g in members if cut_only(g)), key=lambda g: foot[g].area):
        hosts = [w for w in whole if top(g) <= top(w) + cfg.cut_rise_m]
        hosts += [c for c in members if c != g and cut_only(c) and foot[c].area > foot[g].area
                  and top(g) <= top(c) + max(cfg.height_tol_m, cfg.height_tol_frac * top(c))]
        best, share = None, 0.0
        for w in hosts:
            inter = foot[g].inter(foot[w].grown(cfg.piece_reach_px))
            if inter / max(foot[g].area, 1) > share:
                best, share = w, inter / max(foot[g].area, 1)
        if best is not None and share >= cfg.overlap_min:
            members[best] += members.pop(g)
            foot[best] = foot[best].union(foot.pop(g))
    # One view may give one object two marks (an oblique look at a tray splits it): two groups on
    # the same footprint (``same_place_overlap``) at the same height are one object.
    merged = True
    while merged:
        merged = False
        groups = sorted(members)
        for a_i, ga in enumerate(groups):
            for gb in groups[a_i + 1:]:
                top_a = max(sightings[k].top_m for k in members[ga])
                top_b = max(sightings[k].top_m for k in members[gb])
                if abs(top_a - top_b) > max(cfg.height_tol_m, cfg.height_tol_frac * max(top_a, top_b)):
                    continue
                inter = foot[ga].inter(foot[gb])
                if inter / max(min(foot[ga].area, foot[gb].area), 1) >= cfg.same_place_overlap:
                    members[ga] += members.pop(gb)
                    foot[ga] = foot[ga].union(foot.pop(gb))
                    merged = True
                    break
            if merged:
                break
    return [[sightings[k] for k in sorted(ks)] for _, ks in sorted(members.items())]


def _union(feet: Iterable[_Foot]) -> _Foot:
    out = _Foot.empty()
    for f in feet:
        out = out.union(f)
    return out


@dataclass
class _Fused:
    rows: NDArray[np.intp]
    cols: NDArray[np.intp]
    mark: Mark  # the measured (or largest, if partial) view mark
    partial: bool
    sightings: list[_Sighting]
    holes: list[Mark]
    is_hole: bool = False
    board: int | None = None  # index into the fused list (holes)
    label_rows: NDArray[np.intp] | None = None
    label_cols: NDArray[np.intp] | None = None
    hole_list: list[int] = field(default_factory=list)


def _hole_pixels(grid: OrthoGrid, h: Mark) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    H, W = grid.shape
    s = h.extents_m[0] / 2
    corners = h.world_T_mark.apply(np.array([[s, s, 0.0], [s, -s, 0.0], [-s, -s, 0.0], [-s, s, 0.0]]))
    r, c = grid.pixels(corners[:, 0], corners[:, 1])
    poly = np.column_stack([c, r]).astype(np.int32)
    r0, c0 = max(int(r.min()) - 1, 0), max(int(c.min()) - 1, 0)
    r1, c1 = min(int(r.max()) + 2, H), min(int(c.max()) + 2, W)
    if r1 <= r0 or c1 <= c0:
        return np.zeros(0, np.intp), np.zeros(0, np.intp)
    crop = np.zeros((r1 - r0, c1 - c0), np.uint8)
    cv2.fillConvexPoly(crop, poly - np.array([c0, r0]), 1)
    rr, cc = np.nonzero(crop)
    return rr + r0, cc + c0


def _fused_marks(clusters: list[list[_Sighting]], grid: OrthoGrid, cfg: FusionConfig, pcfg: PerceptionConfig
                 ) -> tuple[list[Mark], dict[int, tuple[int, int, int, int]], dict[int, tuple[tuple[int, int], ...]]]:
    H, W = grid.shape
    tops: list[_Fused] = []
    for cl in clusters:
        whole = [s for s in cl if not s.cut]
        if whole:
            # A whole view that recognised a board (and numbered its holes) says more than one that
            # did not; otherwise the least oblique view.
            best = min(whole, key=lambda s: (not (s.board_like and s.holes), s.centre_dist, s.view))
            ordered = [best, *[s for s in cl if s is not best]]
            r, c = best.foot.pixels()
            tops.append(_Fused(r, c, best.mark, False, ordered, best.holes))
        else:
            big = max(cl, key=lambda s: (s.area, -s.view))
            r, c = _union(s.foot for s in cl).pixels()
            ordered = [big, *[s for s in cl if s is not big]]
            tops.append(_Fused(r, c, big.mark, True, ordered, []))

    def centroid(f: _Fused) -> tuple[float, float]:
        return float(f.rows.mean()), float(f.cols.mean())

    cents = [centroid(f) for f in tops]
    order_tops = sorted(range(len(tops)), key=lambda i: (int(cents[i][0] // ROW_BAND_PX), cents[i][1]))
    items: list[_Fused] = []
    for i in order_tops:
        f = tops[i]
        items.append(f)
        board_item = len(items) - 1
        if f.mark.shape == "board" and not f.partial:
            pits = np.zeros((H, W), bool)
            for h in f.holes:
                r, c = _hole_pixels(grid, h)
                if len(r) == 0:
                    continue
                pits[r, c] = True
                items.append(_Fused(r, c, h, False, [], [], is_hole=True, board=board_item))
                f.hole_list.append(len(items) - 1)
            if f.hole_list:
                lab = np.zeros((H, W), np.uint8)
                lab[f.rows, f.cols] = 1
                lab[cv2.dilate(pits.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)] = 0
                lr, lc = np.nonzero(lab)
                if len(lr) > 50:
                    f.label_rows, f.label_cols = lr, lc
    ids = {k: k + 1 for k in range(len(items))}
    texts = [label_text(ids[k], pcfg.labels) for k in range(len(items))]
    sizes = [label_size(t, pcfg.label_font_scale, pcfg.label_pad_px) for t in texts]
    crops: list[tuple[NDArray[np.bool_], tuple[int, int]]] = []
    deepest: list[tuple[int, int] | None] = []
    for f in items:
        r, c = f.rows, f.cols
        if f.label_rows is not None and f.label_cols is not None:
            r, c = f.label_rows, f.label_cols
        r0, c0 = int(r.min()), int(c.min())
        crop = np.zeros((int(r.max()) - r0 + 1, int(c.max()) - c0 + 1), bool)
        crop[r - r0, c - c0] = True
        crops.append((crop, (r0, c0)))
        deepest.append((crop.shape[0] // 2, crop.shape[1] // 2) if f.is_hole else None)
    placements = place_labels(crops, sizes, (W, H), deepest=deepest)
    marks: list[Mark] = []
    boxes: dict[int, tuple[int, int, int, int]] = {}
    sources: dict[int, tuple[tuple[int, int], ...]] = {}
    for k, (f, pl) in enumerate(zip(items, placements, strict=True)):
        mid = ids[k]
        full = np.zeros((H, W), bool)
        full[f.rows, f.cols] = True
        box = (int(f.cols.min()), int(f.rows.min()), int(f.cols.max()) + 1, int(f.rows.max()) + 1)
        m = f.mark
        marks.append(Mark(
            id=mid, mask=full, box_xyxy=box, label_xy=pl.point, world_T_mark=m.world_T_mark, extents_m=m.extents_m,
            color=m.color, color_confidence=m.color_confidence, shape="partial" if f.partial else m.shape,
            board=ids[f.board] if f.board is not None else None, index=m.index, filled=m.filled,
            layout=None if f.partial else m.layout, partial=f.partial))
        boxes[mid] = pl.box
        if not f.is_hole:
            sources[mid] = tuple((s.view, s.mark.id) for s in f.sightings)
    return marks, boxes, sources


def _draw(rgb: NDArray[np.uint8], marks: list[Mark], boxes: dict[int, tuple[int, int, int, int]],
          cfg: PerceptionConfig) -> NDArray[np.uint8]:
    outlines, labels = [], []
    for k, m in enumerate(marks):
        x0, y0, x1, y1 = m.box_xyxy
        outlines.append((m.mask[y0:y1, x0:x1], (y0, x0), 1 if m.shape == "hole" else cfg.outline_px))
        labels.append((label_text(m.id, cfg.labels), Placement(m.label_xy, boxes[m.id]), mark_color(k)))
    return draw_som(rgb, outlines, labels, cfg.label_font_scale, cfg.label_pad_px)


def view_of(scene: PerceivedScene, mark_id: int) -> int | None:
    """The index of the view a fused mark was measured from (None for one view, or a hole)."""
    src = scene.sources.get(mark_id)
    return src[0][0] if src else None


def observations(scene: PerceivedScene) -> list[Observation]:
    """The camera observations behind a scene: its views' for a fused scan, else its own."""
    return [v.observation for v in scene.views] if scene.views else [scene.observation]


__all__ = ["FusionConfig", "ORTHO_CAMERA_HEIGHT_M", "fuse", "observations", "ortho_observation", "view_of"]
