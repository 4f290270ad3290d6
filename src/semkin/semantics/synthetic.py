"""Synthetic perceived scenes: marks with masks drawn by a top-down pinhole camera, no renderer.

For tests, benchmarks and offline demos of the routers. The camera looks straight down with
image-up = world +x and image-right = world -y (DESIGN.md), so masks, boxes and label points are
where perception would put them. Boards get one hole mark per hole, indexed like perception:
grid (row, col) from the image's top-left, circle (clock index,) clockwise from 12 o'clock; a
filled hole also gets a peg mark standing in it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError, choices
from semkin.core.observation import CameraInfo, Observation
from semkin.core.palette import HOLE_RGB, TABLE_RGB, resolve_color
from semkin.core.se3 import SE3
from semkin.perception.types import SHAPES, Mark, PerceivedScene

#: camera_color_optical_frame looking down: x right = world -y, y down = world -x, z forward = world -z.
DOWN_R = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


@dataclass(frozen=True)
class TopDownCamera:
    """A pinhole camera at ``position_m`` looking straight down; ``f_px`` focal length in pixels."""

    position_m: tuple[float, float, float] = (0.5, 0.0, 1.0)
    width: int = 640
    height: int = 480
    f_px: float = 520.0

    @property
    def info(self) -> CameraInfo:
        K = np.array([[self.f_px, 0, self.width / 2], [0, self.f_px, self.height / 2], [0, 0, 1.0]])
        return CameraInfo(self.width, self.height, K)

    @property
    def world_T_camera(self) -> SE3:
        return SE3(DOWN_R, np.asarray(self.position_m, float))

    def project(self, world_xyz: NDArray[np.float64]) -> NDArray[np.float64]:
        """(N, 3) world points -> (N, 2) pixel coordinates (u right, v down)."""
        p = self.world_T_camera.inverse().apply(np.atleast_2d(world_xyz))
        K = self.info.K
        return np.column_stack([K[0, 0] * p[:, 0] / p[:, 2] + K[0, 2], K[1, 1] * p[:, 1] / p[:, 2] + K[1, 2]])

    def pixel_to_world(self, u: float, v: float, z: float) -> NDArray[np.float64]:
        """The world point at height ``z`` seen at pixel (u, v)."""
        K = self.info.K
        ray = np.array([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], 1.0])
        T = self.world_T_camera
        d = T.rotate(ray)
        s = (z - T.t[2]) / d[2]
        return np.asarray(T.t + s * d)


@dataclass(frozen=True)
class ObjectSpec:
    """One object as perception would describe it.

    ``size_m`` is (long side, short side, height); ``position_m`` the (x, y) of its centre on the
    table; ``yaw`` turns its long axis from world x. Boards take ``layout`` ({"type": "grid", "rows",
    "cols", "pitch"} or {"type": "circle", "holes", "radius"}) and ``filled`` (grid [row, col] pairs or
    circle indices).
    """

    shape: str
    color: str
    position_m: tuple[float, float]
    size_m: tuple[float, ...]  # () for a board: derived from its layout
    yaw: float = 0.0
    z_m: float = 0.0
    layout: dict[str, Any] | None = None
    filled: tuple[Any, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if self.shape not in SHAPES or self.shape == "hole":
            raise ConfigError(f"object shape {self.shape!r}; shapes: {choices(s for s in SHAPES if s != 'hole')}")
        if (self.shape == "board") != (self.layout is not None):
            raise ConfigError(f"{self.shape} {self.color}: a board needs a layout and only a board has one")
        if len(self.size_m) != 3 and not (self.shape == "board" and not self.size_m):
            raise ConfigError(f"{self.shape} {self.color}: size_m is (long side, short side, height), got {self.size_m}")


def hole_positions(spec: ObjectSpec) -> list[tuple[tuple[int, ...], NDArray[np.float64]]]:
    """(index, world xy) of every hole of a board, in index order."""
    assert spec.layout is not None
    lay = spec.layout
    c, s = np.cos(spec.yaw), np.sin(spec.yaw)
    R = np.array([[c, -s], [s, c]])
    centre = np.asarray(spec.position_m, float)
    out: list[tuple[tuple[int, ...], NDArray[np.float64]]] = []
    if lay["type"] == "grid":
        rows, cols, pitch = int(lay["rows"]), int(lay["cols"]), float(lay.get("pitch", 0.04))
        for r in range(rows):
            for k in range(cols):
                local = np.array([((rows - 1) / 2 - r) * pitch, ((cols - 1) / 2 - k) * pitch])
                out.append(((r, k), centre + R @ local))
    elif lay["type"] == "circle":
        n, radius = int(lay["holes"]), float(lay.get("radius", 0.08))
        for k in range(n):
            th = 2 * np.pi * k / n
            out.append(((k,), centre + R @ np.array([radius * np.cos(th), -radius * np.sin(th)])))
    else:
        raise ConfigError(f"board layout type {lay['type']!r}; types: 'grid', 'circle'")
    return out


def board_size(layout: dict[str, Any]) -> tuple[float, float, float]:
    if layout["type"] == "grid":
        p = float(layout.get("pitch", 0.04))
        a, b = int(layout["rows"]) * p, int(layout["cols"]) * p
        return (max(a, b), min(a, b), 0.02)
    d = 2 * float(layout.get("radius", 0.08)) + 0.05
    return (d, d, 0.02)


def build_scene(objects: Sequence[ObjectSpec], camera: TopDownCamera | None = None,
                peg_color: str = "yellow") -> PerceivedScene:
    """Marks (ids from 1 in the order given; each board's holes right after it) and the SoM image."""
    cam = camera or TopDownCamera()
    H, W = cam.height, cam.width
    canvas = np.zeros((H, W, 3), np.float32)
    canvas[:] = TABLE_RGB
    depth = np.full((H, W), np.float32(cam.position_m[2]), np.float32)
    marks: list[Mark] = []

    def add(shape: str, color: str, xy: NDArray[np.float64], size: tuple[float, float, float], yaw: float, z: float,
            rgb: tuple[float, float, float], round_: bool, **extra: Any) -> None:
        top = z + size[2]
        mask = _footprint_mask(cam, xy, size, yaw, top, round_)
        if not mask.any():
            raise ConfigError(f"{color} {shape} at {tuple(np.round(xy, 3))} is outside the camera image")
        canvas[mask] = rgb
        depth[mask] = np.float32(cam.position_m[2] - top)
        ys, xs = np.nonzero(mask)
        marks.append(Mark(id=len(marks) + 1, mask=mask, box_xyxy=(int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())),
                          label_xy=(int(round(xs.mean())), int(round(ys.mean()))),
                          world_T_mark=SE3.from_xyz_yaw(float(xy[0]), float(xy[1]), top, yaw),
                          extents_m=tuple(float(v) for v in size),  # type: ignore[arg-type]
                          color=color, shape=shape, **extra))

    for o in objects:
        xy = np.asarray(o.position_m, float)
        round_ = o.shape in ("cylinder", "sphere", "bowl", "peg", "button") or (
            o.shape == "board" and o.layout is not None and o.layout["type"] == "circle")
        size = (o.size_m[0], o.size_m[1], o.size_m[2]) if o.size_m else board_size(o.layout or {})
        add(o.shape, o.color, xy, size, o.yaw, o.z_m, resolve_color(o.color), round_,
            layout=dict(o.layout) if o.layout else None)
        if o.shape != "board":
            continue
        board_id = marks[-1].id
        top = o.z_m + size[2]
        filled = {tuple(f) if isinstance(f, list | tuple) else (int(f),) for f in o.filled}
        pitch = float((o.layout or {}).get("pitch", 0.04))
        d = min(0.6 * pitch, 0.025) if (o.layout or {}).get("type") == "grid" else 0.02
        pegs = []
        for index, hxy in hole_positions(o):
            full = index in filled
            add("hole", "black", hxy, (d, d, 0.0), 0.0, top, HOLE_RGB, True, board=board_id, index=index, filled=full)
            if full:
                pegs.append(hxy)
        for hxy in pegs:
            add("peg", peg_color, hxy, (0.8 * d, 0.8 * d, 0.04), 0.0, top - 0.02, resolve_color(peg_color), True)

    rgb = _to_srgb(canvas)
    obs = Observation(rgb=rgb, depth=depth, camera=cam.info, world_T_camera=cam.world_T_camera,
                      joint_positions=np.zeros(6), gripper_opening_m=0.05)
    return PerceivedScene(observation=obs, marks=tuple(marks), som_image=draw_marks(rgb, marks))


def draw_marks(rgb: NDArray[np.uint8], marks: Sequence[Mark]) -> NDArray[np.uint8]:
    """Set-of-Mark overlay: mask outlines and a numbered label on each mark."""
    img = rgb.copy()
    for m in marks:
        cnts, _ = cv2.findContours(m.mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(img, cnts, -1, (255, 255, 255), 1)
    for m in marks:
        text = str(m.id)
        scale = 0.35 if m.shape == "hole" else 0.45
        (tw, th), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)
        x, y = m.label_xy
        cv2.rectangle(img, (x - tw // 2 - 2, y - th // 2 - 2), (x + tw // 2 + 2, y + th // 2 + 2), (0, 0, 0), -1)
        cv2.putText(img, text, (x - tw // 2, y + th // 2), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)
    return img


def _footprint_mask(cam: TopDownCamera, xy: NDArray[np.float64], size: tuple[float, float, float], yaw: float,
                    top: float, round_: bool) -> NDArray[np.bool_]:
    c, s = np.cos(yaw), np.sin(yaw)
    if round_:
        th = np.linspace(0, 2 * np.pi, 24, endpoint=False)
        local = np.column_stack([size[0] / 2 * np.cos(th), size[1] / 2 * np.sin(th)])
    else:
        a, b = size[0] / 2, size[1] / 2
        local = np.array([[a, b], [a, -b], [-a, -b], [-a, b]])
    world = np.column_stack([xy[0] + c * local[:, 0] - s * local[:, 1], xy[1] + s * local[:, 0] + c * local[:, 1],
                             np.full(len(local), top)])
    px = np.round(cam.project(world)).astype(np.int32)
    m = np.zeros((cam.height, cam.width), np.uint8)
    cv2.fillPoly(m, [px], 1)
    return m.astype(bool)


def _to_srgb(linear: NDArray[np.float32]) -> NDArray[np.uint8]:
    x = np.clip(linear, 0, 1)
    srgb = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    return np.asarray(np.round(srgb * 255), dtype=np.uint8)
