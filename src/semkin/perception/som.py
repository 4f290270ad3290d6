"""Set-of-Mark: label placement and drawing.

Each mark's label goes at the point deepest inside its mask (distance-transform maximum), on a box
filled with the mark's outline colour and edged in black, so it reads on any background. Boxes
never overlap each other or leave the image: marks with small masks are placed first (they have
the fewest places to go); when the deepest point's box collides, the next-deepest points are tried,
then boxes beside the point (the point stays inside its mask and on the box's edge).
"""

from __future__ import annotations

import colorsys
import logging
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

log = logging.getLogger(__name__)

FONT = cv2.FONT_HERSHEY_SIMPLEX
Box = tuple[int, int, int, int]  # x0, y0, x1, y1 (end-exclusive)


def label_text(mark_id: int, style: str = "numbers") -> str:
    """``1 -> "1"`` (numbers) or ``1 -> "A"``, ``27 -> "AA"`` (letters)."""
    if style == "numbers":
        return str(mark_id)
    s, n = "", mark_id
    while n > 0:
        n, r = divmod(n - 1, 26)
        s = chr(ord("A") + r) + s
    return s


def mark_color(k: int) -> tuple[int, int, int]:
    """Distinct bright outline colours (RGB): hues spaced by the golden ratio."""
    h = (0.07 + k * 0.618033988749895) % 1.0
    r, g, b = colorsys.hsv_to_rgb(h, 0.85, 1.0)
    return int(r * 255), int(g * 255), int(b * 255)


@dataclass(frozen=True)
class Placement:
    point: tuple[int, int]  # (x, y), inside the mask
    box: Box
    overlaps: bool = False  # True only when no free place existed (logged)


def label_size(text: str, font_scale: float, pad: int) -> tuple[int, int]:
    (w, h), base = cv2.getTextSize(text, FONT, font_scale, 1)
    return w + 2 * pad, h + base + 2 * pad


def place_labels(crops: list[tuple[NDArray[np.bool_], tuple[int, int]]], sizes: list[tuple[int, int]],
                 image_wh: tuple[int, int], max_candidates: int = 600,
                 deepest: list[tuple[int, int] | None] | None = None) -> list[Placement]:
    """Label placements for masks given as (crop, (row0, col0)) with label box sizes (w, h).
    ``deepest`` may give a mask's deepest point (row, col in its crop) when it is known already
    (the centre of a hole's square), saving its distance transform when that point has room."""
    W, H = image_wh
    order = sorted(range(len(crops)), key=lambda i: int(np.count_nonzero(crops[i][0])))
    boxes_all = np.zeros((len(crops), 4), dtype=np.int64)
    out: dict[int, Placement] = {}
    for n_placed, i in enumerate(order):
        placed = boxes_all[:n_placed]
        crop, (r0, c0) = crops[i]
        bw, bh = sizes[i]
        choice = None
        hint = deepest[i] if deepest is not None else None
        if hint is not None and 0 <= hint[0] < crop.shape[0] and 0 <= hint[1] < crop.shape[1] and crop[hint]:
            choice = _try_point(hint[1] + c0, hint[0] + r0, bw, bh, W, H, placed)
        dt = _dt(crop) if choice is None else None
        if choice is None and dt is not None:
            # The deepest point usually has room: try it alone before ranking the whole mask.
            y, x = _deepest(crop, dt)
            choice = _try_point(x + c0, y + r0, bw, bh, W, H, placed)
            if choice is None:
                score = _score(crop, dt)
                pts = _candidates(crop, score, max_candidates)
                choice = _try(pts[:, 1] + c0, pts[:, 0] + r0, bw, bh, W, H, placed, _anchors(bw, bh))
                if choice is None:
                    xs, ys = pts[:, 1] + c0, pts[:, 0] + r0
                    boxes = _clamp_many(xs - bw // 2, ys - bh // 2, bw, bh, W, H)
                    area = _overlap_area(boxes, placed)
                    k = int(np.argmin(area))
                    log.warning("label of mask %d overlaps another: no free place for a %dx%d box", i, bw, bh)
                    choice = Placement((int(xs[k]), int(ys[k])), tuple(int(v) for v in boxes[k]), True)  # type: ignore[arg-type]
        elif choice is None:
            choice = Placement((c0, r0), _clamp(c0 - bw // 2, r0 - bh // 2, bw, bh, W, H), True)
        out[i] = choice
        boxes_all[n_placed] = choice.box
    return [out[i] for i in range(len(crops))]


def _dt(crop: NDArray[np.bool_]) -> NDArray[np.float32] | None:
    """Distance of each mask pixel to the mask border (the crop's edge counts as border)."""
    if crop.size == 0 or not crop.any():
        return None
    m = cv2.copyMakeBorder(crop.astype(np.uint8), 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=0)
    return np.asarray(cv2.distanceTransform(m, cv2.DIST_L2, 5)[1:-1, 1:-1], dtype=np.float32)


def _deepest(crop: NDArray[np.bool_], dt: NDArray[np.float32]) -> tuple[int, int]:
    """(row, col) of the deepest pixel; among (nearly) equally deep ones, the one nearest the centroid."""
    top = float(dt.max())
    rows, cols = np.nonzero(dt >= top - 0.25)
    if len(rows) == 1:
        return int(rows[0]), int(cols[0])
    mo = cv2.moments(crop.astype(np.uint8), binaryImage=True)
    cy, cx = mo["m01"] / mo["m00"], mo["m10"] / mo["m00"]
    k = int(np.argmin((rows - cy) ** 2 + (cols - cx) ** 2))
    return int(rows[k]), int(cols[k])


def _score(crop: NDArray[np.bool_], dt: NDArray[np.float32]) -> NDArray[np.float32]:
    """Distance to the mask border, ties broken towards the mask centroid (a symmetric mask gets its
    label in the middle); -inf outside the mask; flattened."""
    mo = cv2.moments(crop.astype(np.uint8), binaryImage=True)
    cy, cx = mo["m01"] / mo["m00"], mo["m10"] / mo["m00"]
    yy, xx = np.ogrid[: crop.shape[0], : crop.shape[1]]
    score = dt - 1e-3 * np.sqrt((yy - cy) ** 2 + (xx - cx) ** 2).astype(np.float32)
    score[~crop] = -np.inf
    return np.asarray(score, np.float32).ravel()


def _candidates(crop: NDArray[np.bool_], score: NDArray[np.float32], k: int) -> NDArray[np.intp]:
    """Mask pixels (row, col), best score first (at most ``k``)."""
    flat = np.nonzero(np.isfinite(score))[0]
    sc = score[flat]
    if len(sc) > k:
        top = np.argpartition(-sc, k)[:k]
    else:
        top = np.arange(len(sc))
    top = top[np.argsort(-sc[top])]
    rows, cols = np.divmod(flat[top], crop.shape[1])
    return np.column_stack([rows, cols])


def _try(xs: NDArray[np.intp], ys: NDArray[np.intp], bw: int, bh: int, W: int, H: int, placed: NDArray[np.int64],
         anchors: list[tuple[int, int]]) -> Placement | None:
    """The first (anchor, point) whose box is free and still holds its point."""
    for dx, dy in anchors:
        boxes = _clamp_many(xs - bw // 2 + dx, ys - bh // 2 + dy, bw, bh, W, H)
        free = ~_any_overlap(boxes, placed)
        on = (boxes[:, 0] <= xs) & (xs < boxes[:, 2]) & (boxes[:, 1] <= ys) & (ys < boxes[:, 3])
        ok = np.nonzero(free & on)[0]
        if len(ok):
            k = int(ok[0])
            return Placement((int(xs[k]), int(ys[k])), tuple(int(v) for v in boxes[k]))  # type: ignore[arg-type]
    return None


def _try_point(x: int, y: int, bw: int, bh: int, W: int, H: int, placed: NDArray[np.int64]) -> Placement | None:
    """``_try`` for one point and the centred anchor only (the common case), without arrays."""
    x, y = int(x), int(y)
    box = _clamp(x - bw // 2, y - bh // 2, bw, bh, W, H)
    if not (box[0] <= x < box[2] and box[1] <= y < box[3]):
        return None
    if len(placed):
        gap = 1
        p = placed
        sep = (box[2] + gap <= p[:, 0]) | (p[:, 2] + gap <= box[0]) | (box[3] + gap <= p[:, 1]) | (p[:, 3] + gap <= box[1])
        if not sep.all():
            return None
    return Placement((x, y), box)


def _anchors(bw: int, bh: int) -> list[tuple[int, int]]:
    """Box offsets: centred on the point first, then the point on the box's edges and corners."""
    ox, oy = bw // 2 - 1, bh // 2 - 1
    return [(0, 0), (ox, 0), (-ox, 0), (0, oy), (0, -oy), (ox, oy), (-ox, oy), (ox, -oy), (-ox, -oy)]


def _clamp(x0: int, y0: int, bw: int, bh: int, W: int, H: int) -> Box:
    x0 = min(max(x0, 0), max(W - bw, 0))
    y0 = min(max(y0, 0), max(H - bh, 0))
    return (x0, y0, x0 + bw, y0 + bh)


def _clamp_many(x0: NDArray[np.intp], y0: NDArray[np.intp], bw: int, bh: int, W: int, H: int) -> NDArray[np.int64]:
    x = np.minimum(np.maximum(x0, 0), max(W - bw, 0)).astype(np.int64)
    y = np.minimum(np.maximum(y0, 0), max(H - bh, 0)).astype(np.int64)
    return np.column_stack([x, y, x + bw, y + bh])


def _any_overlap(boxes: NDArray[np.int64], placed: NDArray[np.int64], gap: int = 1) -> NDArray[np.bool_]:
    if len(placed) == 0:
        return np.zeros(len(boxes), dtype=bool)
    b, p = boxes[:, None, :], placed[None, :, :]
    sep = (b[..., 2] + gap <= p[..., 0]) | (p[..., 2] + gap <= b[..., 0]) | (b[..., 3] + gap <= p[..., 1]) | (p[..., 3] + gap <= b[..., 1])
    return np.asarray(~sep.all(axis=1), dtype=bool)


def _overlap_area(boxes: NDArray[np.int64], placed: NDArray[np.int64]) -> NDArray[np.int64]:
    if len(placed) == 0:
        return np.zeros(len(boxes), dtype=np.int64)
    b, p = boxes[:, None, :], placed[None, :, :]
    w = np.clip(np.minimum(b[..., 2], p[..., 2]) - np.maximum(b[..., 0], p[..., 0]), 0, None)
    h = np.clip(np.minimum(b[..., 3], p[..., 3]) - np.maximum(b[..., 1], p[..., 1]), 0, None)
    return (w * h).sum(axis=1)


def boxes_overlap(a: Box, b: Box) -> bool:
    return not (a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1])


def draw_som(rgb: NDArray[np.uint8], outlines: list[tuple[NDArray[np.bool_], tuple[int, int], int]],
             labels: list[tuple[str, Placement, tuple[int, int, int]]], font_scale: float, pad: int) -> NDArray[np.uint8]:
    """The marked image: mask outlines (crop, (row0, col0), thickness) in their colours, then labels."""
    img = np.ascontiguousarray(rgb.copy())
    for (crop, (r0, c0), thick), (_, _, col) in zip(outlines, labels, strict=True):
        contours, _ = cv2.findContours(crop.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        cv2.drawContours(img, contours, -1, col, thickness=thick, offset=(c0, r0))
    for text, pl, col in labels:
        x0, y0, x1, y1 = pl.box
        cv2.rectangle(img, (x0, y0), (x1 - 1, y1 - 1), col, thickness=-1)
        cv2.rectangle(img, (x0, y0), (x1 - 1, y1 - 1), (0, 0, 0), thickness=1)
        lum = 0.299 * col[0] + 0.587 * col[1] + 0.114 * col[2]
        fg = (0, 0, 0) if lum > 110 else (255, 255, 255)
        (tw, th), base = cv2.getTextSize(text, FONT, font_scale, 1)
        org = (x0 + (x1 - x0 - tw) // 2, y0 + pad + th)
        cv2.putText(img, text, org, FONT, font_scale, fg, 1, cv2.LINE_AA)
    return img
