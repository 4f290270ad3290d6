"""Mark frames and attributes from a region's back-projected points.

Every region is measured in the *table frame*: origin on the fitted plane under the camera, z along
the plane normal, x along world x projected onto the plane. From the points:

- footprint: minimum-area rectangle of the points' (x, y) -> centre, long axis, long and short side;
- height: 99th percentile of height above the plane, or above the top of what the object rests on
  (``semkin.perception.support``: a pen on a plate, a cube in a bowl);
- shape features on a small height grid over the footprint: ``flat`` (share of cells within 15% of
  the top: boxes, cylinders ~1, rods ~0.7-0.9 (their lower sides are not all seen), spheres ~0.5), ``hollow`` (share of the central cells far
  below the top: bowls, trays), ``corners`` (share of the rectangle's corners occupied: ~0 for round
  footprints, ~1 for rectangles);
- ``cap_step``: how far the middle stands above a flat ring near the edges (a button's cap: 12 mm);
- colour: the CIELAB-nearest palette name of the median up-facing pixel (the cap for a button).

The frame (``world_T_mark``) is the centre of the top surface, z along the plane normal, x along
the long axis (for round and square footprints, the axis nearest world +x, i.e. image-up).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.se3 import SE3
from semkin.perception.colors import ColorModel, name_by_reflectance, table_light
from semkin.perception.config import PerceptionConfig
from semkin.perception.geometry import SceneGeometry, median, quantile
from semkin.perception.segment import Region

F64 = NDArray[np.float64]
MAX_POINTS = 2500
_K3 = np.ones((3, 3), np.uint8)


def table_frame(geometry: SceneGeometry) -> SE3:
    """world_T_table: on the plane under the camera, z = plane normal, x = world x projected."""
    n = geometry.plane.normal
    x = np.array([1.0, 0.0, 0.0]) - n[0] * n
    x /= np.linalg.norm(x)
    y = np.cross(n, x)
    c = geometry.camera.world_T_camera.t
    origin = c - (c @ n - geometry.plane.offset) * n
    return SE3(np.column_stack([x, y, n]), origin)


@dataclass
class Measurement:
    """What the points of one region say. Lengths in metres, in the table frame (see module doc)."""

    centre_xy: F64  # footprint centre, table frame
    yaw: float  # long axis angle in the table frame, rad
    long: float
    short: float
    height: float
    n_points: int
    points: F64  # (N, 3) table-frame points (subsampled), for later refinements; z above ``base``
    base: float = 0.0  # height of the surface the object rests on (0 = the table), table frame
    _features: tuple[float, float, float, float, float, float] | None = None
    #: Which of ``points`` lie off depth edges (None: all): the footprint's corners are judged on these.
    reliable: NDArray[np.bool_] | None = None

    @property
    def elongation(self) -> float:
        return self.long / max(self.short, 1e-6)

    def _f(self) -> tuple[float, float, float, float, float, float]:
        # Shape features are computed on first use: regions that turn out to be parts of a board
        # never need them.
        if self._features is None:
            k = max(len(self.points) // 1500, 1)
            rel = None if self.reliable is None else self.reliable[::k]
            self._features = _shape_features(self.points[::k], self.centre_xy, self.yaw, self.long, self.short,
                                             self.height, rel)
        return self._features

    @property
    def flat(self) -> float:
        return self._f()[0]

    @property
    def hollow(self) -> float:
        return self._f()[1]

    @property
    def corners(self) -> float:
        return self._f()[2]

    @property
    def cap_step(self) -> float:
        """Median height of the central cells minus that of a ring near the edges, m."""
        return self._f()[3]

    @property
    def ring_iqr(self) -> float:
        """Spread of that ring's heights, m."""
        return self._f()[4]

    @property
    def fill(self) -> float:
        """Share of the footprint rectangle's cells the object covers (a box 1, a disc 0.79, an L,
        a curved banana, a ring much less), from points off depth edges."""
        return self._f()[5]


def measure(region: Region, geometry: SceneGeometry, table_T_world: SE3, base: float = 0.0) -> Measurement | None:
    """The region's footprint and height; heights (``height``, the points' z) count from ``base``,
    the top of what the object rests on (0: the table), so a pen on a plate is as tall as a pen."""
    rows, cols = region.pixels()
    if len(rows) > MAX_POINTS:
        stride = int(math.ceil(len(rows) / MAX_POINTS))
        rows, cols = rows[::stride], cols[::stride]
    world = geometry.points(rows, cols)
    ok = np.isfinite(world[:, 0])  # a point is NaN in all three coordinates or none (no depth)
    n_ok = int(np.count_nonzero(ok))
    if n_ok < 8:
        return None
    # (Levelled, the table frame is the world's shifted: no rotation to multiply by.)
    pts = world[ok] + table_T_world.t if _is_identity(table_T_world.R) else table_T_world.apply(world[ok])
    if base:
        pts[:, 2] = np.maximum(pts[:, 2] - base, 0.0)
    # The footprint and height from pixels off depth edges only: mixed depths there land far
    # outside the object. The shape features keep every point (a rod's round sides are steep).
    sel = pts
    trimmed = False
    keep = None
    if geometry.reliable is not None:
        keep = geometry.reliable.ravel().take(rows[ok] * geometry.height.shape[1] + cols[ok])
        n_keep = int(np.count_nonzero(keep))
        if n_keep >= max(8, len(keep) // 4) and n_keep < len(keep):
            sel, trimmed = pts[keep], True
    # A rectangle depends on its points' convex hull only: the hull once, for both rectangles.
    hull = np.asarray(cv2.convexHull(_mm(sel[:, :2])).reshape(-1, 2), dtype=np.float32)
    centre, yaw, long, short = footprint_mm(hull)
    height = quantile(sel[:, 2], 0.99)
    if trimmed:
        # The edge pixels left out are about one pixel on every side: give them back, but never
        # beyond the footprint of all the points (which flying pixels can only make larger): the
        # kept points' hull plus the edge points have the hull of all.
        assert keep is not None
        cam_h = float(table_T_world.apply(geometry.camera.world_T_camera.t[None])[0, 2])
        gsd = max(cam_h - base - height, 0.05) / geometry.camera.info.fx
        _, _, long_all, short_all = footprint_mm(np.concatenate([hull, _mm(pts[~keep, :2])]))
        long, short = min(long + 2 * gsd, long_all), min(short + 2 * gsd, short_all)
    return Measurement(centre, yaw, long, short, height, n_ok, pts, base,
                       reliable=keep if trimmed else None)


def _is_identity(R: F64) -> bool:
    return bool(R[0, 0] == 1.0 and R[1, 1] == 1.0 and R[2, 2] == 1.0 and not np.count_nonzero(R - np.diag(np.diag(R))))


def footprint(xy: F64) -> tuple[F64, float, float, float]:
    """Minimum-area rectangle of 2D points (m): centre, long-axis angle, long side, short side."""
    return footprint_mm(_mm(xy))


def _mm(xy: F64) -> NDArray[np.float32]:
    return (xy * 1000.0).astype(np.float32)


def footprint_mm(xy_mm: NDArray[np.float32]) -> tuple[F64, float, float, float]:
    """``footprint`` of points given in mm as float32 (what OpenCV takes); the result in m."""
    (cx, cy), (w, h), ang = cv2.minAreaRect(xy_mm)
    a = math.radians(ang)
    if w < h:
        w, h = h, w
        a += math.pi / 2
    return np.array([cx, cy]) / 1000.0, _wrap_half(a), w / 1000.0, h / 1000.0


def _wrap_half(a: float) -> float:
    """An axis angle (direction-free) in (-pi/2, pi/2]."""
    a = (a + math.pi / 2) % math.pi - math.pi / 2
    return a if a > -math.pi / 2 + 1e-12 else a + math.pi


def axis_nearest_x(yaw: float, square: bool) -> float:
    """Of the rectangle's axis directions (two for a long axis, four for a square), the one nearest +x."""
    step = math.pi / 2 if square else math.pi
    return (yaw + step / 2) % step - step / 2


def _shape_features(pts: F64, centre: F64, yaw: float, long: float, short: float, height: float,
                    reliable: NDArray[np.bool_] | None = None) -> tuple[float, float, float, float, float, float]:
    c, s = math.cos(yaw), math.sin(yaw)
    d = pts[:, :2] - centre
    u = c * d[:, 0] + s * d[:, 1]
    v = -s * d[:, 0] + c * d[:, 1]
    cell = min(max(min(long, short) / 12.0, 0.001), 0.01)
    nu, nv = max(int(math.ceil(long / cell)), 1), max(int(math.ceil(short / cell)), 1)
    # (np.clip's per-call checks cost more than these small arrays)
    iu = np.minimum(np.maximum(((u + long / 2) / cell).astype(int), 0), nu - 1)
    iv = np.minimum(np.maximum(((v + short / 2) / cell).astype(int), 0), nv - 1)
    # Highest point per cell.
    cell_id = iu * nv + iv
    flat_max = np.full(nu * nv, -np.inf)
    np.maximum.at(flat_max, cell_id, pts[:, 2])
    hmax = flat_max.reshape(nu, nv)
    occ = np.isfinite(hmax)
    n_occ = max(int(occ.sum()), 1)
    flat = float((hmax[occ] >= 0.85 * height).sum()) / n_occ
    gu = ((np.arange(nu) + 0.5) * cell - long / 2) / (long / 2)
    gv = ((np.arange(nv) + 0.5) * cell - short / 2) / (short / 2)
    r2 = gu[:, None] ** 2 + gv[None, :] ** 2
    corner = r2 > 1.25
    occ_c = occ
    if reliable is not None and reliable.sum() >= 8:
        # Corners from points off depth edges only: stray edge depths would fill a round footprint's.
        occ_c = np.zeros(nu * nv, dtype=bool)
        occ_c[cell_id[reliable]] = True
        occ_c = occ_c.reshape(nu, nv)
    corners = float(occ_c[corner].sum()) / max(int(corner.sum()), 1) if corner.any() else 1.0
    central = (np.abs(gu)[:, None] < 0.5) & (np.abs(gv)[None, :] < 0.5) & occ
    hollow = float((hmax[central] < 0.5 * height).sum()) / max(int(central.sum()), 1)
    inner = (r2 < 0.16) & occ
    edge = np.maximum(np.abs(gu)[:, None], np.abs(gv)[None, :])
    ring = (edge > 0.7) & (edge < 0.95) & occ
    if inner.sum() >= 3 and ring.sum() >= 8:
        rv = hmax[ring]
        step = quantile(hmax[inner], 0.5) - quantile(rv, 0.5)
        iqr = quantile(rv, 0.75) - quantile(rv, 0.25)
    else:
        step, iqr = 0.0, float("inf")
    fill = float(occ_c.mean())
    return flat, hollow, corners, step, iqr, fill


def button_cap(region: Region, geometry: SceneGeometry, m: Measurement) -> NDArray[np.bool_]:
    """The cap of a button found from geometry: the region's pixels well above its base's top."""
    with np.errstate(invalid="ignore"):
        return region.crop & (geometry.height[region.slices] > m.height - max(m.cap_step, 0.004) / 2)


def region_color(region: Region, geometry: SceneGeometry, colors: ColorModel, rgb: NDArray[np.uint8],
                 part: NDArray[np.bool_] | None = None, naming: str = "reflectance") -> tuple[str, float]:
    """(palette name, confidence) of the up-facing pixels of ``part`` (a crop-sized mask; default: a
    button's cap if the segmenter found one, else the whole region). ``naming``: "reflectance"
    (against the light measured on the table round the region, ``colors.name_by_reflectance``) or
    "calibrated" (nearest calibrated rendered colour; confidence 1)."""
    crop = part if part is not None else (region.cap if region.cap is not None else region.crop)
    inner = cv2.erode(crop.view(np.uint8), _K3).view(bool)
    if np.count_nonzero(inner) >= 10:
        crop = inner
    r, c = np.nonzero(crop)
    r, c = r + region.box[0], c + region.box[1]
    if len(r) > 1200:
        k = int(math.ceil(len(r) / 1200))
        r, c = r[::k], c[::k]
    up = geometry.up_facing(r, c)
    n_up = int(np.count_nonzero(up))
    px = rgb[r[up], c[up]] if n_up >= 5 else rgb[r, c]
    if not n_up >= 5:
        # No flat top seen: the brightest fifth is the best lit, closest to the top-face calibration.
        lum = px.astype(np.float64).sum(axis=1)
        px = px[lum >= quantile(lum, 0.8)]
    if naming == "reflectance" and len(px) >= 10:
        # The better-lit half: a bowl's floor or a corner in a shadow the ring does not share
        # would make a white thing grey.
        lum = px.astype(np.int32).sum(axis=1)
        px = px[lum >= median(lum)]
    med = median(px, axis=0)
    if naming == "reflectance":
        light = _ring_light(region, geometry, rgb)
        if light is not None:
            return name_by_reflectance(med, light)
    return colors.name(med), 1.0


def _ring_light(region: Region, geometry: SceneGeometry, rgb: NDArray[np.uint8], inner_px: int = 4,
                outer_px: int = 14, stride: int = 2) -> NDArray[np.float64] | None:
    """The light on the table round the region (``colors.table_light``): table pixels in a frame
    between the region's box grown by ``inner_px`` and by ``outer_px``; the whole visible table if
    that frame holds too little of it (the region fills the view, or stands in clutter)."""
    H, W = geometry.height.shape
    r0, c0, r1, c1 = region.box
    R0, C0, R1, C1 = max(r0 - outer_px, 0), max(c0 - outer_px, 0), min(r1 + outer_px, H), min(c1 + outer_px, W)
    hb = geometry.height[R0:R1:stride, C0:C1:stride]
    with np.errstate(invalid="ignore"):
        table = np.abs(hb) < 0.002
    # Sample k of the strided frame is pixel R0 + k * stride: cut out the grown box.
    ka, kb = -(-(r0 - inner_px - R0) // stride), -(-(r1 + inner_px - R0) // stride)
    la, lb = -(-(c0 - inner_px - C0) // stride), -(-(c1 + inner_px - C0) // stride)
    table[max(ka, 0):max(kb, 0), max(la, 0):max(lb, 0)] = False
    kr, kc = np.nonzero(table)
    light = table_light(rgb, R0 + stride * kr, C0 + stride * kc)
    if light is None:
        # Once per frame (kept on the geometry, which belongs to this frame only).
        if "_table_light" not in geometry.__dict__:
            rr, cc = _table_pixels(geometry)
            geometry.__dict__["_table_light"] = table_light(rgb, rr, cc)
        light = geometry.__dict__["_table_light"]
    return light


def _table_pixels(geometry: SceneGeometry, stride: int = 8) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """(rows, cols) of a subsample (every ``stride``-th row and column) of the table-plane pixels."""
    sl = (slice(None, None, stride), slice(None, None, stride))
    with np.errstate(invalid="ignore"):
        on = (np.abs(geometry.height[sl]) < 0.002) & geometry.roi[sl]
    rr, cc = np.nonzero(on)
    return rr * stride, cc * stride


def classify_shape(m: Measurement, hint: str | None, config: PerceptionConfig, holds_others: bool = False) -> str:
    """Shape class from geometry alone (no model). The thresholds are the documented conventions
    above; a peg is a standing cylinder narrow enough for a board hole. ``holds_others``: something
    rests on or in the region (a bowl with cubes in it), so the gaps its contents leave in its
    footprint say nothing about its own shape."""
    if hint is not None:
        return hint
    round_ = m.corners < 0.4 and m.elongation < 1.3
    # Irregular: covers too little of its footprint rectangle for any primitive (an L, a curved
    # banana, a ring, a mug with its handle; primitives measure 0.69 or more), round without a
    # flat top and not a sphere (a bottle's shoulder and neck), or hollow and deeper than wide (a
    # mug or a cup: bowls and trays are wider than deep).
    if m.long >= 0.04 and ((m.fill < 0.68 and m.short >= 0.03 and not holds_others) or (round_ and m.flat < 0.4 and m.height > 1.5 * m.long)
                           or (m.hollow > 0.5 and m.height > 0.9 * m.short)):
        return "object"
    # A rod (or a peg lying on its side: a short one is only 1.3x as long as thick) has a round top.
    if (m.elongation > 2.2 or (m.elongation > 1.25 and m.flat < 0.8)) and m.flat < 0.93 and m.hollow < 0.3 \
            and abs(m.height - m.short) < 0.4 * m.short:
        # A bent one (a banana) is no rod: its centre line bows away from the straight axis; nor is
        # one of two thicknesses (a screwdriver's handle and shaft).
        bow, thick = _bow(m)
        return "object" if m.long >= 0.08 and (bow > 0.2 * m.short or thick > 2.0) else "rod"
    if m.height <= config.plate_max_height_m and m.long >= 3 * m.height:
        return "plate"
    if m.hollow > 0.5 and m.height >= 0.015 and min(m.long, m.short) >= 0.03:
        return "bowl" if round_ else "tray"
    if not round_ and 0.006 < m.cap_step < 0.025 and m.ring_iqr < 0.003 and m.elongation < 1.5:
        return "button"  # a flat square base with a raised round cap in the middle
    if round_:
        if m.flat < 0.75 and abs(m.height - m.long) < 0.3 * m.long:
            return "sphere"
        return "peg" if m.long <= config.peg_max_diameter_m else "cylinder"
    return "box"


def _bow(m: Measurement) -> tuple[float, float]:
    """Over 6 slices along the long axis: the largest distance (m) of the centre line (mid v of each
    slice) from the straight line through its ends (0 for a straight rod, the sag for a curved
    one), and the ratio of the widest slice's width to the narrowest's (1 for a rod)."""
    c, s = math.cos(m.yaw), math.sin(m.yaw)
    d = m.points[:, :2] - m.centre_xy
    u = c * d[:, 0] + s * d[:, 1]
    v = -s * d[:, 0] + c * d[:, 1]
    edges = np.linspace(-m.long / 2, m.long / 2, 7)
    mids, widths = [], []
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        sel = (u >= a) & (u < b)
        if sel.sum() < 5:
            return 0.0, 1.0
        hi, lo = quantile(v[sel], 0.95), quantile(v[sel], 0.05)
        mids.append((hi + lo) / 2)
        widths.append(hi - lo)
    t = np.linspace(0, 1, 6)
    line = mids[0] + (mids[-1] - mids[0]) * t
    return float(np.max(np.abs(np.array(mids) - line))), max(widths) / max(min(widths), 1e-3)


ROUND = ("cylinder", "peg", "sphere", "bowl")


def mark_pose(m: Measurement, shape: str, world_T_table: SE3, top_height: float | None = None) -> SE3:
    """world_T_mark: top-surface centre, z = plane normal, x = long axis (nearest +x when ambiguous)."""
    square = shape in ROUND or m.elongation < 1.1
    yaw = 0.0 if shape in ROUND else axis_nearest_x(m.yaw, square)
    centre = m.centre_xy
    if shape == "sphere":
        centre = _sphere_centre_xy(m.points, m.centre_xy)
    h = m.base + m.height if top_height is None else top_height
    table_T_mark = SE3.from_xyz_yaw(float(centre[0]), float(centre[1]), h, yaw)
    return world_T_table @ table_T_mark


def extents(m: Measurement, shape: str) -> tuple[float, float, float]:
    """(long, short, height) in metres; round shapes report their diameter twice."""
    if shape == "sphere":
        fit = _sphere_fit(m.points)
        if fit is not None and abs(2 * fit[1] - m.long) < 0.01:
            return (2 * fit[1], 2 * fit[1], m.height)
    if shape in ROUND:
        d = (m.long + m.short) / 2
        return (d, d, m.height)
    return (m.long, m.short, m.height)


def _sphere_fit(pts: F64) -> tuple[F64, float] | None:
    """Least-squares sphere through the visible points (points on the table excluded): centre, radius."""
    p = pts[pts[:, 2] > 0.004]
    if len(p) < 10:
        return None
    A = np.column_stack([2 * p, np.ones(len(p))])
    b = (p**2).sum(axis=1)
    sol, *_ = np.linalg.lstsq(A, b, rcond=None)
    c = sol[:3]
    r2 = float(sol[3] + c @ c)
    return (c, math.sqrt(r2)) if r2 > 0 else None


def _sphere_centre_xy(pts: F64, fallback: F64) -> F64:
    fit = _sphere_fit(pts)
    if fit is None or np.linalg.norm(fit[0][:2] - fallback) > 0.02:
        return fallback
    return fit[0][:2]
