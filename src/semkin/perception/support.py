"""What each region rests on: the table, or the top of another object (a plate, a box, a bowl's floor).

The segmenters cut regions where the colour changes, so a purple pen lying on a white plate, or a
cube sitting in a bowl, is already a region of its own. What the pixels of the region alone cannot
say is *where the object stands*: its visible points are all higher than the table because
something is under it. This step finds that something from the height steps around each region:

- the region's *ring* (pixels 1-3 px outside its mask) is looked up in the label image of all
  regions. Its *contact* pixels are those level with the lowest object pixel beside them: where a
  visible side of the object meets the surface it stands on (the rest of the ring lies beyond
  occluding edges: a tall cube near the edge of a box hides the table behind the box). When at
  least ``RING_FRAC`` of the contact pixels (of all ring pixels where hardly any touch: a camera
  straight above, a rod's round side; table pixels far below the object's edge then count half:
  they may lie under an overhang) belong to one other region, that region is the candidate
  support; a box touching a taller box side by side has its contact pixels on the table;
- the support's surface under the object is the median height of the ring pixels on the support
  that face up (a plate's or a box's top, a bowl's or a tray's floor; its walls and rim do not
  face up), or of all its ring pixels where too few face up;
- the object rests on it when that surface stands at least ``min_base_m`` above the table, the
  object's top is at least ``min_step_m`` above it, the object's points do not reach far below
  it (a box merely touching a taller one shows its side down to the table), and the centre of the
  object's footprint lies over the support's (a box standing behind a slightly lower one, its
  sides hidden, shows only a top a few mm above its neighbour's).

The result is each supported region's base height (metres above the table plane), which the mark
measurement subtracts: a supported object's height is measured from its support's top, its frame
stays on its own top. The support keeps its own extents: its footprint (the minimum-area rectangle
of its points) spans the hidden area under the object, and a support the object cuts in two (a pen
lying across a plate) is joined back into one region (``join_pieces``).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.perception.geometry import SceneGeometry, quantile
from semkin.perception.segment import Region

RING_FRAC = 0.6
RING_PX = 3
#: Below this many up-facing ring pixels on the support, all its ring pixels give the surface height.
MIN_UP_PX = 12
#: A ring pixel this close in height to the lowest object pixel beside it is where the two touch.
CONTACT_M = 0.005


@dataclass(frozen=True)
class Support:
    """Region ``index`` rests on region ``on`` (with ``pieces``) whose surface there is ``base_m``
    above the table."""

    index: int
    on: int
    base_m: float
    ring_frac: float
    #: Other regions that are pieces of the same support, cut apart by the object lying across it.
    pieces: tuple[int, ...] = ()


def label_image(regions: list[Region], shape: tuple[int, int]) -> NDArray[np.int32]:
    """(H, W) image of region index + 1 (0 = no region); later regions win where masks overlap."""
    lab = np.zeros(shape, dtype=np.int32)
    for k, r in enumerate(regions):
        sub = lab[r.slices]
        sub[r.crop] = k + 1
    return lab


def find_supports(regions: list[Region], geometry: SceneGeometry, skip: set[int] | None = None,
                  min_base_m: float = 0.003, min_step_m: float = 0.004,
                  carriers: set[int] | None = None) -> dict[int, Support]:
    """Region index -> what it rests on, for the regions that rest on another region (see module doc).
    Regions in ``skip`` (a board's pits, the pegs seated in its holes) neither rest on nor carry
    anything; regions in ``carriers`` (boards) rest on nothing but may carry others (a peg lying
    on a board's top), and are never joined with pieces."""
    skip = skip or set()
    carriers = carriers or set()
    if len(regions) < 2:
        return {}
    H, W = geometry.height.shape
    lab = label_image(regions, (H, W))
    height = geometry.height
    kernel = np.ones((2 * RING_PX + 1, 2 * RING_PX + 1), np.uint8)
    out: dict[int, Support] = {}
    for i, reg in enumerate(regions):
        if i in skip or i in carriers or reg.area == 0:
            continue
        r0, c0, r1, c1 = reg.box
        box = (max(r0 - RING_PX, 0), max(c0 - RING_PX, 0), min(r1 + RING_PX, H), min(c1 + RING_PX, W))
        own = reg.in_box(box)
        ring = cv2.dilate(own.astype(np.uint8), kernel).astype(bool) & ~own
        sl = (slice(box[0], box[2]), slice(box[1], box[3]))
        h_ring = height[sl]
        finite = np.isfinite(h_ring)
        ring &= finite
        n_ring = int(ring.sum())
        if n_ring < 8:
            continue
        lab_ring = lab[sl][ring]
        # Contact pixels: ring pixels level (within CONTACT_M) with the lowest object pixel next to
        # them, where the object's visible side meets the surface it stands on. The rest of the
        # ring lies across occluding edges (the object's top edge over whatever is behind it) and
        # says nothing about what is under it.
        h_own = np.where(own & finite, h_ring, np.float32(np.inf)).astype(np.float32)
        low = cv2.erode(h_own, kernel)[ring]
        hr = h_ring[ring]
        contact = np.abs(hr - low) < CONTACT_M
        n_contact = int(contact.sum())
        if n_contact >= max(8, int(0.1 * n_ring)):
            use, weight = contact, np.ones(n_contact)
        else:
            # Hardly any contact: every ring pixel votes, but table pixels far below the object's
            # edge only half (they may lie under an overhang: a pen longer than the plate it is on).
            use = np.ones(n_ring, dtype=bool)
            weight = np.where((lab_ring == 0) & ~contact, 0.5, 1.0)
        counts = np.bincount(lab_ring[use], weights=weight, minlength=len(regions) + 1).astype(np.float64)
        counts[i + 1] = 0
        j = int(np.argmax(counts[1:]))  # the most common other region (the table, label 0, counts too)
        if j in skip or counts[j + 1] == 0:
            continue
        # Pieces of one support cut apart by the object (a pen lying across a plate): other regions
        # of the support's colour class whose ring pixels lie at the same height.
        pieces = _pieces(regions, i, j, counts, lab_ring, hr, skip | carriers) if j not in carriers else []
        frac = float(counts[j + 1] + sum(counts[k + 1] for k in pieces)) / max(float(counts.sum()), 1e-9)
        if frac < RING_FRAC:
            continue
        on_j = np.zeros_like(ring)
        on_j[ring] = use & np.isin(lab_ring, [j + 1, *(k + 1 for k in pieces)])
        rr, cc = np.nonzero(on_j)
        rr, cc = rr + box[0], cc + box[1]
        up = geometry.up_facing(rr, cc)
        hs = height[rr, cc]
        base = quantile(hs[up], 0.5) if int(up.sum()) >= MIN_UP_PX else quantile(hs, 0.5)
        if not np.isfinite(base) or base < min_base_m:
            continue
        pr, pc = reg.pixels()
        own_h = height[pr, pc]
        top = quantile(own_h, 0.99)
        if not top - base >= min_step_m:
            continue
        if quantile(own_h, 0.05) < base - 0.004:
            continue  # its side reaches below the surface around it: it stands lower, beside it
        if not _over(geometry, reg, [regions[k] for k in (j, *pieces)]):
            continue  # beside it, level with its top (a box behind a slightly lower one)
        out[i] = Support(i, j, float(base), frac, tuple(pieces))
    # A support cannot itself rest on what it carries (two regions enclosing each other).
    for i, s in list(out.items()):
        t = out.get(s.on)
        if t is not None and t.on == i:
            drop = i if s.base_m < t.base_m else s.on
            out.pop(drop, None)
    return out


def _xy(geometry: SceneGeometry, regions: list[Region], max_points: int = 1500) -> NDArray[np.float32]:
    """World (x, y) of the regions' pixels (subsampled), finite ones only."""
    rows = np.concatenate([r.pixels()[0] for r in regions])
    cols = np.concatenate([r.pixels()[1] for r in regions])
    step = max(len(rows) // max_points, 1)
    rows, cols = rows[::step], cols[::step]
    xy = np.stack([geometry.xyz[0][rows, cols], geometry.xyz[1][rows, cols]], axis=-1)
    return np.asarray(xy[np.isfinite(xy).all(axis=1)], dtype=np.float32)


def _over(geometry: SceneGeometry, obj: Region, support: list[Region], tol_m: float = 0.003) -> bool:
    """Whether the object's footprint centre lies over the support's (convex hull of its points):
    what rests on something has its weight over it."""
    o, sp = _xy(geometry, [obj], 600), _xy(geometry, support)
    if len(o) < 3 or len(sp) < 3:
        return False
    hull = cv2.convexHull(sp)
    c = np.median(o, axis=0)
    return bool(cv2.pointPolygonTest(hull, (float(c[0]), float(c[1])), True) >= -tol_m)


def _pieces(regions: list[Region], i: int, j: int, counts: NDArray[np.floating], lab_ring: NDArray[np.int32],
            h_ring: NDArray[np.float32], skip: set[int], tol_m: float = 0.003) -> list[int]:
    """Regions in the ring of region ``i``, besides ``j``, of ``j``'s colour class and whose ring
    pixels lie at ``j``'s height (median within ``tol_m``): more of the same surface."""
    cls = regions[j].color_class
    if cls is None:
        return []
    h_j = quantile(h_ring[lab_ring == j + 1], 0.5)
    out = []
    for k in np.nonzero(counts[1:])[0].tolist():
        if k in (i, j) or k in skip or regions[k].color_class != cls:
            continue
        if abs(quantile(h_ring[lab_ring == k + 1], 0.5) - h_j) <= tol_m:
            out.append(int(k))
    return out


def join_pieces(regions: list[Region], supports: dict[int, Support]) -> dict[int, int]:
    """Join the pieces of every cut support into the support's region (in place: the support's entry
    becomes the union, each piece's an empty region); returns piece index -> support index."""
    joined: dict[int, int] = {}

    def root(k: int) -> int:
        while k in joined:
            k = joined[k]
        return k

    for s in supports.values():
        j = root(s.on)
        for k in s.pieces:
            k = root(k)
            if k == j:
                continue
            regions[j] = regions[j].union(regions[k], color_class=regions[j].color_class)
            regions[k] = Region((0, 0, 0, 0), np.zeros((0, 0), bool), regions[k].shape)
            joined[k] = j
    return joined
