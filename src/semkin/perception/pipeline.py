"""``perceive(observation, config) -> PerceivedScene``: segment, measure, recognise boards, number
the marks, place and draw the Set-of-Mark labels. Also ``publish_marks`` into a frame tree.

Mark ids: objects in reading order of the image (rows of 48 px from the top, left to right), each
board followed at once by its holes in index order. Ids are stable for one observation only.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import FrameError
from semkin.core.frames import FrameTree
from semkin.core.observation import Observation
from semkin.core.se3 import SE3
from semkin.perception.attributes import (
    Measurement,
    button_cap,
    classify_shape,
    extents,
    mark_pose,
    measure,
    region_color,
    table_frame,
)
from semkin.perception.colors import color_model
from semkin.perception.config import PerceptionConfig
from semkin.perception.geometry import SceneGeometry, compute_geometry
from semkin.perception.pegboard import Board, find_boards
from semkin.perception.segment import Region, Segmenter
from semkin.perception.som import draw_som, label_size, label_text, mark_color, place_labels
from semkin.perception.support import find_supports, join_pieces
from semkin.perception.types import Mark, PerceivedScene

log = logging.getLogger(__name__)
ROW_BAND_PX = 48


def warm_up() -> None:
    """Pay the one-time costs at import, not in the first ``perceive``: numpy's lazily imported
    ``random`` and ``ma`` (the table plane's RANSAC, ``np.load``) and the shipped colour tables."""
    import numpy.ma  # noqa: F401
    import numpy.random  # noqa: F401

    color_model()


warm_up()


def make_segmenter(config: PerceptionConfig) -> Segmenter:
    """The segmenter ``config.segmenter`` names in :data:`~semkin.perception.registry.SEGMENTERS`,
    with its options (``config.fastsam`` for 'fastsam')."""
    from semkin.perception.registry import SEGMENTERS

    return SEGMENTERS.create(config.segmenter, config.segmenter_options(), perception=config)


@dataclass
class _Draft:
    """A mark before its id: full mask crop, pose, attributes."""

    crop: NDArray[np.bool_]
    origin: tuple[int, int]  # (row0, col0) of the crop
    world_T_mark: SE3
    extents_m: tuple[float, float, float]
    color: str
    shape: str
    color_confidence: float = 1.0
    board: int | None = None  # draft index of the board (holes)
    index: tuple[int, ...] | None = None
    filled: bool | None = None
    layout: dict[str, Any] | None = None
    holes: list[int] = field(default_factory=list)  # draft indices (boards)
    label_crop: NDArray[np.bool_] | None = None  # where the label may go, if not the whole mask
    deepest: tuple[int, int] | None = None  # the mask's deepest point (row, col in the crop), if known
    partial: bool = False  # cut by the image border (shape "partial")

    def centroid(self) -> tuple[float, float]:
        mo = cv2.moments(self.crop.astype(np.uint8), binaryImage=True)
        if mo["m00"] == 0:
            return float(self.origin[0]), float(self.origin[1])
        return float(mo["m01"] / mo["m00"] + self.origin[0]), float(mo["m10"] / mo["m00"] + self.origin[1])


def perceive(observation: Observation, config: PerceptionConfig | None = None,
             segmenter: Segmenter | None = None) -> PerceivedScene:
    """Marks (frames, attributes, board holes) and the SoM image of one observation."""
    cfg = config or PerceptionConfig()
    c0 = time.thread_time()
    t0 = time.perf_counter()
    geom = compute_geometry(observation, cfg)
    t1 = time.perf_counter()
    seg = segmenter if segmenter is not None else make_segmenter(cfg)
    regions = seg.segment(observation, geom)
    t2 = time.perf_counter()
    drafts = _drafts(regions, observation, geom, cfg)
    t3 = time.perf_counter()
    marks, boxes = _number_and_place(drafts, observation, cfg)
    t4 = time.perf_counter()
    som = _draw(observation.rgb, marks, boxes, cfg)
    t5 = time.perf_counter()
    # Wall time per stage, and the CPU time of this thread for the whole call (what one core spent,
    # whatever else the machine runs).
    timings = {"geometry": t1 - t0, "segment": t2 - t1, "marks": t3 - t2, "labels": t4 - t3, "draw": t5 - t4,
               "total": t5 - t0, "cpu_total": time.thread_time() - c0}
    log.info("perceived %d marks in %.1f ms", len(marks), 1000 * (t5 - t0))
    return PerceivedScene(observation, tuple(marks), som, boxes, cfg.labels, timings, geometry=geom)


def _drafts(regions: list[Region], obs: Observation, geom: SceneGeometry, cfg: PerceptionConfig) -> list[_Draft]:
    colors = color_model()
    world_T_table = table_frame(geom)
    table_T_world = world_T_table.inverse()
    meas = [measure(r, geom, table_T_world) for r in regions]
    boards = find_boards(regions, meas, geom, world_T_table, cfg)
    in_board: set[int] = set()
    seated: dict[int, Board] = {}
    for b in boards:
        in_board.add(b.region)
        in_board.update(b.absorbed)
        for j in b.seated:
            seated[j] = b
        for j, rest in b.pieces.items():
            # One seated peg seen as several regions: one region, one mark.
            regions = list(regions)
            for k in rest:
                regions[j] = regions[j].union(regions[k], color_class=regions[j].color_class)
                meas[k] = None
            meas[j] = measure(regions[j], geom, table_T_world)
            in_board.update(rest)
    # Objects resting on other objects (on a plate, in a bowl, lying on a board's top): measured
    # from their support's top. A board carries, but its pits and seated pegs are its own.
    board_regions = {b.region for b in boards}
    supports = find_supports(regions, geom, skip=(in_board - board_regions) | set(seated), min_base_m=cfg.support_min_m,
                             carriers=board_regions)
    if any(s.pieces for s in supports.values()):
        regions = list(regions)
        joined = join_pieces(regions, supports)
        for k in joined:
            meas[k] = None
        for j in set(joined.values()):
            meas[j] = measure(regions[j], geom, table_T_world)
    for i, s in supports.items():
        meas[i] = measure(regions[i], geom, table_T_world, base=s.base_m)
    holders = {s.on for s in supports.values()}
    drafts: list[_Draft] = []
    for i, (r, m) in enumerate(zip(regions, meas, strict=True)):
        if i in in_board or m is None:
            continue
        if m.short < cfg.min_object_width_m and i not in seated:
            # A sliver (a shadowed strip of a wall split off by its colour, flying pixels at an
            # edge) is no object.
            continue
        shape = classify_shape(m, r.hint, cfg, holds_others=i in holders)
        ext = extents(m, shape)
        pose = mark_pose(m, shape, world_T_table)
        if i in seated:
            # A peg seated in a hole: its axis and diameter from the part above the board, its
            # height from the hole's bottom, not the table.
            b = seated[i]
            (cx, cy), d = b.seated[i]
            shape = "peg"
            ext = (d, d, max(m.height - (b.top - b.hole_depth), 0.0))
            pose = world_T_table @ SE3.from_xyz_yaw(float(cx), float(cy), m.height, 0.0)
        part = button_cap(r, geom, m) if shape == "button" and r.cap is None else None
        color, conf = region_color(r, geom, colors, obs.rgb, part, cfg.color_naming)
        cut = i not in seated and near_border(r.box, r.shape, cfg.cut_border_px)
        drafts.append(_Draft(r.crop, (r.box[0], r.box[1]), pose, ext, color, "partial" if cut else shape, conf,
                             partial=cut))
    for b in boards:
        drafts.extend(_board_drafts(b, regions, meas, geom, world_T_table, obs, len(drafts), cfg))
    return drafts


def near_border(box: tuple[int, int, int, int], shape: tuple[int, int], border_px: int) -> bool:
    """Whether a box (row0, col0, row1, col1; end-exclusive) comes within ``border_px`` of the border
    of an image of ``shape`` (-1: never): the object may go on beyond the image, its shape is not seen."""
    if border_px < 0:
        return False
    H, W = shape
    return box[0] <= border_px or box[1] <= border_px or box[2] >= H - border_px or box[3] >= W - border_px


def _board_drafts(b: Board, regions: list[Region], meas: list[Measurement | None], geom: SceneGeometry,
                  world_T_table: SE3, obs: Observation, offset: int, cfg: PerceptionConfig) -> list[_Draft]:
    colors = color_model()
    assert b.mask is not None
    board_region = regions[b.region]
    # The board's mask lies inside its region's box and those of the regions it absorbed.
    bbs = [board_region.box, *(regions[j].box for j in b.absorbed)]
    R0, C0 = min(x[0] for x in bbs), min(x[1] for x in bbs)
    reg = Region.from_mask(b.mask[R0:max(x[2] for x in bbs), C0:max(x[3] for x in bbs)])
    if reg.crop.size:
        r0, c0, r1, c1 = reg.box
        reg = Region((r0 + R0, c0 + C0, r1 + R0, c1 + C0), reg.crop, b.mask.shape)  # type: ignore[arg-type]
    color, conf = region_color(board_region, geom, colors, obs.rgb, naming=cfg.color_naming)
    pose = world_T_table @ SE3.from_xyz_yaw(float(b.centre_xy[0]), float(b.centre_xy[1]), b.top, b.yaw)
    out = [_Draft(reg.crop, (reg.box[0], reg.box[1]), pose, (b.long, b.short, b.top), color, "board", conf,
                  layout=dict(b.layout))]
    board_idx = offset
    s = b.hole_size / 2
    corners = np.array([[s, s], [s, -s], [-s, -s], [-s, s]])
    c, sn = np.cos(b.yaw), np.sin(b.yaw)
    Rb = np.array([[c, -sn], [sn, c]])
    H, W = obs.rgb.shape[:2]
    # Every hole's four corners projected in one go.
    if b.holes:
        xy_all = (np.array([h.centre_xy for h in b.holes])[:, None, :] + (corners @ Rb.T)[None]).reshape(-1, 2)
        uv_all, _ = geom.camera.project(world_T_table.apply(np.column_stack([xy_all, np.full(len(xy_all), b.top)])))
        uv_all = uv_all.reshape(len(b.holes), 4, 2)
    for k_hole, hole in enumerate(b.holes):
        uv = uv_all[k_hole]
        poly = np.rint(uv).astype(np.int32)
        c0, r0 = max(int(poly[:, 0].min()), 0), max(int(poly[:, 1].min()), 0)
        c1, r1 = min(int(poly[:, 0].max()) + 1, W), min(int(poly[:, 1].max()) + 1, H)
        if c1 <= c0 or r1 <= r0:
            continue
        crop = np.zeros((r1 - r0, c1 - c0), np.uint8)
        cv2.fillConvexPoly(crop, poly - np.array([c0, r0]), 1)
        centre_uv = uv.mean(axis=0)  # a square's deepest point is its centre
        hole_pose = world_T_table @ SE3.from_xyz_yaw(float(hole.centre_xy[0]), float(hole.centre_xy[1]), b.top, b.yaw)
        out.append(_Draft(crop.astype(bool), (r0, c0), hole_pose, (b.hole_size, b.hole_size, b.hole_depth),
                          "black", "hole", board=board_idx, index=hole.index, filled=hole.filled,
                          deepest=(int(round(centre_uv[1])) - r0, int(round(centre_uv[0])) - c0)))
        out[0].holes.append(offset + len(out) - 1)
    # The board's own label goes on the board's surface, not into a hole.
    label = out[0].crop.copy()
    br0, bc0 = out[0].origin
    pits = np.zeros_like(label)
    for hd in out[1:]:
        r0, c0 = hd.origin[0] - br0, hd.origin[1] - bc0
        rr0, cc0 = max(r0, 0), max(c0, 0)
        rr1, cc1 = min(r0 + hd.crop.shape[0], label.shape[0]), min(c0 + hd.crop.shape[1], label.shape[1])
        if rr1 > rr0 and cc1 > cc0:
            pits[rr0:rr1, cc0:cc1] |= hd.crop[rr0 - r0:rr1 - r0, cc0 - c0:cc1 - c0]
    label &= ~cv2.dilate(pits.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    if label.sum() > 50:
        out[0].label_crop = label
    return out


def _number_and_place(drafts: list[_Draft], obs: Observation, cfg: PerceptionConfig
                      ) -> tuple[list[Mark], dict[int, tuple[int, int, int, int]]]:
    tops = [i for i, d in enumerate(drafts) if d.shape != "hole"]
    cents = {i: drafts[i].centroid() for i in tops}
    tops.sort(key=lambda i: (int(cents[i][0] // ROW_BAND_PX), cents[i][1]))
    order: list[int] = []
    for i in tops:
        order.append(i)
        order.extend(drafts[i].holes)
    ids = {draft: k + 1 for k, draft in enumerate(order)}
    texts = [label_text(ids[i], cfg.labels) for i in order]
    sizes = [label_size(t, cfg.label_font_scale, cfg.label_pad_px) for t in texts]
    H, W = obs.rgb.shape[:2]
    crops: list[tuple[NDArray[np.bool_], tuple[int, int]]] = []
    for i in order:
        lc = drafts[i].label_crop
        crops.append((lc if lc is not None else drafts[i].crop, drafts[i].origin))
    placements = place_labels(crops, sizes, (W, H), deepest=[drafts[i].deepest for i in order])
    marks: list[Mark] = []
    boxes: dict[int, tuple[int, int, int, int]] = {}
    # Every mark's full-image mask is a plane of one zeroed block: one allocation, and only the
    # pages under a mark are ever written (a board's holes are many small masks).
    planes = np.zeros((len(order), H, W), dtype=bool)
    for k, (i, pl) in enumerate(zip(order, placements, strict=True)):
        d = drafts[i]
        full = planes[k]
        r0, c0 = d.origin
        full[r0:r0 + d.crop.shape[0], c0:c0 + d.crop.shape[1]] = d.crop
        bx, by, bw, bh = cv2.boundingRect(d.crop.astype(np.uint8))
        box = (bx + c0, by + r0, bx + bw + c0, by + bh + r0)
        mid = ids[i]
        marks.append(Mark(
            id=mid, mask=full, box_xyxy=box, label_xy=pl.point, world_T_mark=d.world_T_mark,
            extents_m=tuple(float(v) for v in d.extents_m),  # type: ignore[arg-type]
            color=d.color, color_confidence=round(float(d.color_confidence), 3), shape=d.shape, board=ids[d.board] if d.board is not None else None,
            index=d.index, filled=d.filled, layout=d.layout, partial=d.partial,
        ))
        boxes[mid] = pl.box
    return marks, boxes


def _draw(rgb: NDArray[np.uint8], marks: list[Mark], boxes: dict[int, tuple[int, int, int, int]],
          cfg: PerceptionConfig) -> NDArray[np.uint8]:
    from semkin.perception.som import Placement

    outlines, labels = [], []
    for k, m in enumerate(marks):
        x0, y0, x1, y1 = m.box_xyxy
        outlines.append((m.mask[y0:y1, x0:x1], (y0, x0), 1 if m.shape == "hole" else cfg.outline_px))
        labels.append((label_text(m.id, cfg.labels), Placement(m.label_xy, boxes[m.id]), mark_color(k)))
    return draw_som(rgb, outlines, labels, cfg.label_font_scale, cfg.label_pad_px)


def publish_marks(tree: FrameTree, scene: PerceivedScene, parent: str = "world") -> list[str]:
    """Set every mark as frame ``mark_<id>`` under ``parent`` (replacing the marks of an earlier
    observation); returns the frame names."""
    if parent not in tree:
        raise FrameError(f"unknown parent frame {parent!r} for the marks; known frames: {', '.join(tree.frames())}")
    for f in [f for f in tree.frames() if f.startswith("mark_")]:
        tree.remove(f)
    parent_T_world = tree.root_T(parent).inverse()
    for m in scene.marks:
        tree.set(m.frame, parent, parent_T_world @ m.world_T_mark)
    return [m.frame for m in scene.marks]
