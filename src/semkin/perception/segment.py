"""Segmenters: one small protocol and the embedded RGB-D default.

A segmenter turns an observation (plus the frame geometry computed once from depth) into object
regions. The embedded one needs no learned weights:

1. foreground = pixels in the region of interest standing more than ``min_height_m`` above the
   fitted table plane;
2. every foreground pixel gets a colour class from the shipped palette calibration (white, grey and
   black share one *neutral* group: shading alone cannot tell them apart);
3. the one- or two-pixel seams where the colour group changes are cut, the rest is split into
   connected components, and the seam pixels go back to their nearest component: touching objects
   of different colours become separate regions, while a thin rod stays whole;
4. colour fragments too small to be objects merge into the neighbour they share most border with
   (anti-aliasing, highlights);
5. a button (a raised round cap centred on a neutral base) is re-joined into one region;
6. a region whose points fall into separate footprints on the table (two pegs of one colour that
   overlap in the image, one behind the other) is split: one object's visible surface projects onto
   one connected footprint.

Pegboards (board, holes, pegs) are recognised afterwards, from geometry, by ``semkin.perception.pegboard``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.observation import Observation
from semkin.perception.colors import ColorModel, color_model
from semkin.perception.config import PerceptionConfig
from semkin.perception.geometry import SceneGeometry, median, quantile

log = logging.getLogger(__name__)


@dataclass(eq=False)
class Region:
    """One segmented region: ``crop`` is its mask inside the image box ``box`` = (row0, col0, row1,
    col1) (end-exclusive); ``mask`` gives it over the full ``shape`` image.

    ``hint`` is a shape the segmenter is sure of (``"button"``), else None. ``color_class`` is the
    dominant colour-class index of ``semkin.perception.colors.ColorModel`` (None when unknown);
    ``cap`` is, for a button, the crop mask of its cap (same box)."""

    box: tuple[int, int, int, int]
    crop: NDArray[np.bool_]
    shape: tuple[int, int]
    hint: str | None = None
    color_class: int | None = None
    cap: NDArray[np.bool_] | None = field(default=None, repr=False)

    @staticmethod
    def from_mask(mask: NDArray[np.bool_], **kw) -> Region:  # noqa: ANN003
        rows, cols = np.nonzero(mask)
        if len(rows) == 0:
            return Region((0, 0, 0, 0), np.zeros((0, 0), bool), mask.shape, **kw)  # type: ignore[arg-type]
        r0, r1, c0, c1 = int(rows.min()), int(rows.max()) + 1, int(cols.min()), int(cols.max()) + 1
        return Region((r0, c0, r1, c1), mask[r0:r1, c0:c1].copy(), mask.shape, **kw)  # type: ignore[arg-type]

    @staticmethod
    def from_pixels(rows: NDArray[np.intp], cols: NDArray[np.intp], shape: tuple[int, int], **kw) -> Region:  # noqa: ANN003
        """The region of the given (non-empty) pixels of a ``shape`` image, its crop cut to their box."""
        r0, c0 = int(rows.min()), int(cols.min())
        crop = np.zeros((int(rows.max()) + 1 - r0, int(cols.max()) + 1 - c0), dtype=bool)
        crop[rows - r0, cols - c0] = True
        return Region((r0, c0, r0 + crop.shape[0], c0 + crop.shape[1]), crop, shape, **kw)

    @property
    def area(self) -> int:
        """Pixel count (computed once: a region's crop is never changed after it is made)."""
        cached = self.__dict__.get("_area")
        if cached is None:
            cached = int(np.count_nonzero(self.crop))
            self.__dict__["_area"] = cached
        return cached

    @property
    def slices(self) -> tuple[slice, slice]:
        r0, c0, r1, c1 = self.box
        return slice(r0, r1), slice(c0, c1)

    @property
    def mask(self) -> NDArray[np.bool_]:
        m = np.zeros(self.shape, dtype=bool)
        m[self.slices] = self.crop
        return m

    def pixels(self) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        """(rows, cols) of the region's pixels in full-image coordinates (computed once)."""
        cached = self.__dict__.get("_pixels")
        if cached is None:
            r, c = np.nonzero(self.crop)
            cached = (r + self.box[0], c + self.box[1])
            self.__dict__["_pixels"] = cached
        return cached

    def union(self, other: Region, **kw) -> Region:  # noqa: ANN003
        r0, c0 = min(self.box[0], other.box[0]), min(self.box[1], other.box[1])
        r1, c1 = max(self.box[2], other.box[2]), max(self.box[3], other.box[3])
        crop = np.zeros((r1 - r0, c1 - c0), dtype=bool)
        for reg in (self, other):
            crop[reg.box[0] - r0:reg.box[2] - r0, reg.box[1] - c0:reg.box[3] - c0] |= reg.crop
        return Region((r0, c0, r1, c1), crop, self.shape, **kw)

    def in_box(self, box: tuple[int, int, int, int]) -> NDArray[np.bool_]:
        """This region's mask re-cut to another image box."""
        out = np.zeros((box[2] - box[0], box[3] - box[1]), dtype=bool)
        r0, c0 = max(box[0], self.box[0]), max(box[1], self.box[1])
        r1, c1 = min(box[2], self.box[2]), min(box[3], self.box[3])
        if r1 > r0 and c1 > c0:
            out[r0 - box[0]:r1 - box[0], c0 - box[1]:c1 - box[1]] = \
                self.crop[r0 - self.box[0]:r1 - self.box[0], c0 - self.box[1]:c1 - self.box[1]]
        return out


@runtime_checkable
class Segmenter(Protocol):
    """Observation (+ its geometry) -> object regions. Two implementations: ``RGBDSegmenter``
    (embedded, default) and ``semkin.perception.fastsam.FastSAMSegmenter`` (optional extra)."""

    def segment(self, observation: Observation, geometry: SceneGeometry) -> list[Region]: ...


class RGBDSegmenter:
    """The embedded default: table plane, height, colour classes, seams, fragments, buttons."""

    def __init__(self, config: PerceptionConfig | None = None) -> None:
        self.config = config or PerceptionConfig()
        self.colors = color_model()

    def segment(self, observation: Observation, geometry: SceneGeometry) -> list[Region]:
        cfg = self.config
        with np.errstate(invalid="ignore"):
            fg_full = geometry.roi & (geometry.height > cfg.min_height_m)
        # Work inside the foreground's bounding box only.
        rows, cols = np.nonzero(fg_full.any(axis=1))[0], np.nonzero(fg_full.any(axis=0))[0]
        if len(rows) == 0:
            return []
        r0, r1, c0, c1 = int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
        fg = fg_full[r0:r1, c0:c1]
        gains = table_gains(observation.rgb, geometry, self.colors) if cfg.white_balance else None
        # A 3x3 median first: sensor noise would otherwise flip pixels near a colour-class boundary
        # into specks (each a fragment to merge); edges between objects stay where they are.
        smooth = np.asarray(cv2.medianBlur(np.ascontiguousarray(observation.rgb[r0:r1, c0:c1]), 3), dtype=np.uint8)
        # Colour classes of the foreground pixels only (about a fifth of its box); the rest stays 0
        # and is never read (labels live on the foreground).
        at = np.flatnonzero(fg)
        cls_fg = self.colors.classify(smooth.reshape(-1, 3).take(at, axis=0), gains)
        cls = np.zeros(fg.shape, np.uint8)
        cls.reshape(-1)[at] = cls_fg
        grp = np.zeros(fg.shape, np.uint8)
        grp.reshape(-1)[at] = self.colors.group[cls_fg]
        labels, n, boxes, area = _split_by_group(fg, grp, geometry.height[r0:r1, c0:c1])
        if n == 0:
            return []
        labels, n, boxes = _merge_fragments(labels, n, cfg.fragment_px, boxes, area)
        regions = _regions(labels, n, cls, cfg.min_object_px, (r0, c0), fg_full.shape, boxes)
        regions = _join_buttons(regions, geometry, self.colors.is_neutral, cfg.plate_max_height_m)
        regions = split_by_footprint(regions, geometry, cfg.min_object_px)
        log.debug("rgbd segmenter: %d regions", len(regions))
        return regions


# --- steps ------------------------------------------------------------------------------------


def table_gains(rgb: NDArray[np.uint8], geometry: SceneGeometry, colors: ColorModel,
                stride: int = 6) -> NDArray[np.float64] | None:
    """Per-channel gains that bring the table's median colour in this frame to its colour in the
    calibration (exposure and white balance, referenced to the table); None if too little table."""
    if colors.table_rgb is None:
        return None
    h = geometry.height[::stride, ::stride]
    with np.errstate(invalid="ignore"):
        on = (np.abs(h) < 0.0015) & geometry.roi[::stride, ::stride]
    if on.sum() < 50:
        return None
    med = median(rgb[::stride, ::stride][on], axis=0)
    return np.asarray(colors.table_rgb / np.maximum(med, 1.0), dtype=np.float64)


def _split_by_group(fg: NDArray[np.bool_], grp: NDArray[np.uint8], height: NDArray[np.float32],
                    rounds: int = 3) -> tuple[NDArray[np.int32], int, NDArray[np.int64], NDArray[np.int64]]:
    """Connected components of ``fg`` that never cross a change of colour group, a box (row0,
    col0, row1, col1) per label 0..n holding all its pixels: the component's own, grown by the
    ``rounds`` pixels its seams may add, and the pixel count of each label 1..n (index 0: 0)."""
    # Group + 1 on the foreground, 0 off it (one byte a pixel: groups are few).
    g = np.where(fg, grp + np.uint8(1), np.uint8(0)).astype(np.uint8)
    seam = np.zeros_like(fg)
    dh = (g[:, 1:] != g[:, :-1]) & (np.minimum(g[:, 1:], g[:, :-1]) > 0)
    dv = (g[1:, :] != g[:-1, :]) & (np.minimum(g[1:, :], g[:-1, :]) > 0)
    seam[:, 1:] |= dh
    seam[:, :-1] |= dh
    seam[1:, :] |= dv
    seam[:-1, :] |= dv
    core = fg & ~seam
    # 16-bit labels where they cannot overflow (fewer core pixels than labels): OpenCV's statistics
    # pass is a fifth cheaper on them.
    ltype = cv2.CV_16U if np.count_nonzero(core) < 65535 else cv2.CV_32S
    n, lab_any, st, _ = cv2.connectedComponentsWithStatsWithAlgorithm(core.view(np.uint8), 4, ltype, cv2.CCL_SAUF)
    lab: NDArray[np.int32] = np.asarray(lab_any, dtype=np.int32)
    seam_labels = _assign_seams(lab, seam & fg, height, rounds)
    area = st[:, cv2.CC_STAT_AREA].astype(np.int64) + np.bincount(seam_labels, minlength=n)[:n]
    area[0] = 0
    H, W = fg.shape
    x, y = st[:, cv2.CC_STAT_LEFT].astype(np.int64), st[:, cv2.CC_STAT_TOP].astype(np.int64)
    boxes = np.column_stack([np.maximum(y - rounds, 0), np.maximum(x - rounds, 0),
                             np.minimum(y + st[:, cv2.CC_STAT_HEIGHT] + rounds, H),
                             np.minimum(x + st[:, cv2.CC_STAT_WIDTH] + rounds, W)])
    return lab, int(n) - 1, boxes, area


_OFFSETS = ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1))


def _assign_seams(lab: NDArray[np.int32], seam: NDArray[np.bool_], height: NDArray[np.float32], rounds: int = 3
                  ) -> NDArray[np.int32]:
    """Give each seam pixel the label of the labelled neighbour closest to it in height, so a seam
    pixel on a hole's wall joins the board, not the peg standing in the hole (in place). Returns
    the labels the seam pixels got (0: none within ``rounds`` pixels).

    Works on flat indices into copies padded by one pixel (label 0, height NaN): a neighbour is
    the pixel's index plus a constant, with no clipping at the border."""
    H, W = lab.shape
    Wp = W + 2
    sp = np.zeros((H + 2, Wp), bool)
    sp[1:-1, 1:-1] = seam
    idx = np.flatnonzero(sp)  # flat indices into the padded copies (one pass, no (row, col) pair)
    if len(idx) == 0:
        return np.zeros(0, np.int32)
    all_idx = idx
    lp = np.zeros((H + 2, Wp), np.int32)
    lp[1:-1, 1:-1] = lab
    hp = np.full((H + 2, Wp), np.nan, np.float32)
    hp[1:-1, 1:-1] = height
    lflat, hflat = lp.reshape(-1), hp.reshape(-1)
    steps = [dr * Wp + dc for dr, dc in _OFFSETS]
    hs = hflat[idx]
    for _ in range(rounds):
        best_cost = np.full(len(idx), np.inf, dtype=np.float32)
        best_lab = np.zeros(len(idx), dtype=np.int32)
        for st in steps:
            nb = idx + st
            nl = lflat[nb]
            cost = np.abs(hflat[nb] - hs)
            # A neighbour without depth (NaN) or without a label never wins.
            cost[np.isnan(cost)] = np.float32(np.inf)
            cost[nl <= 0] = np.float32(np.inf)
            better = cost < best_cost
            best_cost[better] = cost[better]
            best_lab[better] = nl[better]
        got = best_lab > 0
        lflat[idx[got]] = best_lab[got]
        idx, hs = idx[~got], hs[~got]
        if len(idx) == 0:
            break
    lab[:] = lp[1:-1, 1:-1]
    return lflat.take(all_idx)


def _adjacency(labels: NDArray[np.int32], n: int) -> dict[tuple[int, int], int]:
    """Shared border length (pixel pairs) between every two touching labels."""
    out: dict[tuple[int, int], int] = {}
    for a, b in ((labels[:, 1:], labels[:, :-1]), (labels[1:, :], labels[:-1, :])):
        m = (a != b) & (np.minimum(a, b) > 0)
        if not m.any():
            continue
        x, y = a[m].astype(np.int64), b[m].astype(np.int64)
        lo, hi = np.minimum(x, y), np.maximum(x, y)
        keys, counts = np.unique(lo * (n + 1) + hi, return_counts=True)
        for k, c in zip(keys.tolist(), counts.tolist(), strict=True):
            key = (k // (n + 1), k % (n + 1))
            out[key] = out.get(key, 0) + c
    return out


def _merge_fragments(labels: NDArray[np.int32], n: int, fragment_px: int, boxes: NDArray[np.int64],
                     area: NDArray[np.int64] | None = None) -> tuple[NDArray[np.int32], int, NDArray[np.int64]]:
    """Merge regions smaller than ``fragment_px`` into the neighbour sharing the most border;
    ``boxes`` (one per label, see ``_split_by_group``) are merged alike. ``area``: each label's
    pixel count if known (index 0 is not read)."""
    if area is None:
        area = np.bincount(labels.ravel(), minlength=n + 1)
    small = [i for i in np.flatnonzero((area > 0) & (area < fragment_px)).tolist() if i > 0]
    if not small:
        return labels, n, boxes
    adj = _adjacency(labels, n)
    nbrs: dict[int, dict[int, int]] = {}
    for (a, b), c in adj.items():
        nbrs.setdefault(a, {})[b] = c
        nbrs.setdefault(b, {})[a] = c
    # Union-find on Python lists (numpy scalars are slow to index one by one).
    parent = list(range(n + 1))
    size = area.tolist()

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in sorted(small, key=lambda k: size[k]):
        r = find(i)
        if size[r] >= fragment_px:
            continue
        cand: dict[int, int] = {}
        for j, c in nbrs.get(i, {}).items():
            rj = find(j)
            if rj != r:
                cand[rj] = cand.get(rj, 0) + c
        if not cand:
            continue
        best = max(cand, key=lambda k: (cand[k], size[k]))
        parent[r] = best
        size[best] += size[r]
        size[r] = 0
    roots = np.array([find(i) for i in range(n + 1)])
    uniq, inv = np.unique(roots, return_inverse=True)
    m = len(uniq)
    merged = np.column_stack([np.full(m, np.iinfo(np.int64).max), np.full(m, np.iinfo(np.int64).max),
                              np.zeros(m, np.int64), np.zeros(m, np.int64)])
    for k, fn in ((0, np.minimum), (1, np.minimum), (2, np.maximum), (3, np.maximum)):
        fn.at(merged[:, k], inv, boxes[:, k])
    # label 0 stays 0 (roots[0] == 0 is the smallest value)
    return inv.astype(np.int32)[labels], m - 1, merged


def _regions(labels: NDArray[np.int32], n: int, cls: NDArray[np.uint8], min_px: int,
             origin: tuple[int, int] = (0, 0), shape: tuple[int, ...] | None = None,
             boxes: NDArray[np.int64] | None = None) -> list[Region]:
    """Regions of a label image cut from a larger image at ``origin`` (row, col) of ``shape``;
    ``boxes`` (row0, col0, row1, col1 per label 0..n), if given, hold each label's pixels (its
    tight box is found inside), saving a pass over the whole label image."""
    full = tuple(shape) if shape is not None else labels.shape
    out = []
    n_cls = int(cls.max()) + 1
    if boxes is None:
        slices = bounding_slices(labels, n)
    else:
        slices = [(slice(int(b[0]), int(b[2])), slice(int(b[1]), int(b[3]))) for b in boxes[1:n + 1]]
    for i, sl in enumerate(slices, start=1):
        if sl is None:
            continue
        crop = labels[sl] == i
        if boxes is not None:
            rs, cs = np.flatnonzero(crop.any(axis=1)), np.flatnonzero(crop.any(axis=0))
            if len(rs) == 0:
                continue
            r0, c0 = sl[0].start, sl[1].start
            sl = (slice(r0 + int(rs[0]), r0 + int(rs[-1]) + 1), slice(c0 + int(cs[0]), c0 + int(cs[-1]) + 1))
            crop = crop[int(rs[0]):int(rs[-1]) + 1, int(cs[0]):int(cs[-1]) + 1]
        if int(crop.sum()) < min_px:
            continue
        counts = np.bincount(cls[sl][crop], minlength=n_cls)
        box = (sl[0].start + origin[0], sl[1].start + origin[1], sl[0].stop + origin[0], sl[1].stop + origin[1])
        out.append(Region(box, crop, full, color_class=int(np.argmax(counts))))  # type: ignore[arg-type]
    return out


def bounding_slices(labels: NDArray[np.int32], n: int) -> list[tuple[slice, slice] | None]:
    """The bounding box of labels 1..n as (row, col) slices, None for an absent label: what
    ``scipy.ndimage.find_objects`` gives, without importing scipy.ndimage (a third of a second in
    a fresh process: the first perception would pay it)."""
    r, c = np.nonzero(labels)
    lab = labels[r, c]
    big = np.iinfo(np.int64).max
    rmin, cmin = np.full(n + 1, big, np.int64), np.full(n + 1, big, np.int64)
    rmax, cmax = np.full(n + 1, -1, np.int64), np.full(n + 1, -1, np.int64)
    np.minimum.at(rmin, lab, r)
    np.maximum.at(rmax, lab, r)
    np.minimum.at(cmin, lab, c)
    np.maximum.at(cmax, lab, c)
    out: list[tuple[slice, slice] | None] = []
    for i in range(1, n + 1):
        if rmax[i] < 0:
            out.append(None)
        else:
            out.append((slice(int(rmin[i]), int(rmax[i]) + 1), slice(int(cmin[i]), int(cmax[i]) + 1)))
    return out


def _join_buttons(regions: list[Region], geometry: SceneGeometry, is_neutral,  # noqa: ANN001
                  plate_max_m: float = 0.012) -> list[Region]:
    """A round coloured cap standing 4-30 mm above the neutral region enclosing it, near its centre
    and a tenth to two thirds of its area, is a button: one region, the cap kept as its part.

    Not a button: a cap that is not round (it fills under 80% of its enclosing circle in the image:
    a cube or a pen lying on something), or a base no taller than a plate (a thing lying on a plate)."""
    if len(regions) < 2:
        return regions
    h = geometry.height
    kernel = np.ones((5, 5), np.uint8)
    used: set[int] = set()
    joined: list[Region] = []
    neutral = [j for j, r in enumerate(regions) if r.color_class is not None and is_neutral(r.color_class)]
    for i, cap in enumerate(regions):
        if cap.color_class is None or is_neutral(cap.color_class) or i in used:
            continue
        r0, c0, r1, c1 = cap.box
        box = (max(r0 - 3, 0), max(c0 - 3, 0), r1 + 3, c1 + 3)
        capm = cap.in_box(box)
        ring = cv2.dilate(capm.astype(np.uint8), kernel).astype(bool) & ~capm
        n_ring = max(int(ring.sum()), 1)
        best, best_frac = -1, 0.0
        for j in neutral:
            if j in used or not _overlaps(regions[j].box, box):
                continue
            frac = float((ring & regions[j].in_box(box)).sum()) / n_ring
            if frac > best_frac:
                best, best_frac = j, frac
        if best < 0 or best_frac < 0.6:
            continue
        base = regions[best]
        cap_top = quantile(h[cap.slices][cap.crop], 0.95)
        base_top = quantile(h[base.slices][base.crop], 0.9)
        if not 0.004 < cap_top - base_top < 0.03 or not 1.5 * cap.area < base.area < 10 * cap.area:
            continue
        if base_top <= plate_max_m or _circle_fill(cap.crop) < 0.8:
            continue
        cr, cc = cap.pixels()
        both = cap.union(base)
        br, bc = both.pixels()
        if np.hypot(cr.mean() - br.mean(), cc.mean() - bc.mean()) > 0.2 * np.sqrt(base.area):
            continue
        used.update((i, best))
        both.hint, both.color_class, both.cap = "button", cap.color_class, cap.in_box(both.box)
        joined.append(both)
    return [r for k, r in enumerate(regions) if k not in used] + joined


def _circle_fill(crop: NDArray[np.bool_]) -> float:
    """Area of a mask over the area of its minimum enclosing circle (a disc ~0.9-1, a square 0.64)."""
    pts = cv2.findNonZero(crop.astype(np.uint8))
    if pts is None:
        return 0.0
    _, r = cv2.minEnclosingCircle(pts)
    return float(crop.sum()) / max(np.pi * (r + 0.5) ** 2, 1.0)


def split_by_footprint(regions: list[Region], geometry: SceneGeometry, min_px: int, cell_m: float = 0.002) -> list[Region]:
    """Split regions whose points project onto disconnected table footprints (2 mm cells, gaps of
    one cell closed); pieces smaller than ``min_px`` pixels are dropped (stray seam pixels)."""
    out: list[Region] = []
    kernel = np.ones((3, 3), np.uint8)
    for reg in regions:
        rows, cols = reg.pixels()
        flat = rows * geometry.height.shape[1] + cols
        x, y = geometry.xyz[0].ravel().take(flat), geometry.xyz[1].ravel().take(flat)
        ok = np.isfinite(x)  # x and y are NaN together (no depth)
        if geometry.reliable is not None:
            ok &= geometry.reliable.ravel().take(flat)  # edge pixels (mixed depths) go with the main piece
        n_ok = int(np.count_nonzero(ok))
        if n_ok < min_px:
            out.append(reg)
            continue
        xo, yo = x[ok], y[ok]
        ix = ((xo - xo.min()) / np.float32(cell_m)).astype(np.int32)
        iy = ((yo - yo.min()) / np.float32(cell_m)).astype(np.int32)
        grid = np.zeros((int(ix.max()) + 1, int(iy.max()) + 1), np.uint8)
        grid[ix, iy] = 1
        n, lab = cv2.connectedComponents(cv2.dilate(grid, kernel), connectivity=8)
        if n <= 2:
            out.append(reg)
            continue
        piece = lab[ix, iy]
        sizes = np.bincount(piece, minlength=n)
        big = [k for k in range(1, n) if sizes[k] >= min_px]
        if len(big) <= 1 and sizes.max() >= n_ok - min_px:
            # one object plus a few stray pixels: drop the strays
            keep = piece == int(np.argmax(sizes))
            crop = np.zeros_like(reg.crop)
            crop[rows[ok][keep] - reg.box[0], cols[ok][keep] - reg.box[1]] = True
            crop |= reg.crop & ~_ok_crop(reg, rows, cols, ok)
            out.append(Region(reg.box, crop, reg.shape, reg.hint, reg.color_class, reg.cap))
            continue
        r_ok, c_ok = rows[ok], cols[ok]
        for k in big:
            sel = piece == k
            out.append(Region.from_pixels(r_ok[sel], c_ok[sel], reg.shape, hint=reg.hint, color_class=reg.color_class))
    return out


def _ok_crop(reg: Region, rows: NDArray[np.intp], cols: NDArray[np.intp], ok: NDArray[np.bool_]) -> NDArray[np.bool_]:
    m = np.zeros_like(reg.crop)
    m[rows[ok] - reg.box[0], cols[ok] - reg.box[1]] = True
    return m


def _overlaps(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
