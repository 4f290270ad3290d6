"""Pinhole camera model: projection, back-projection and ray-plane intersection.

Pixel convention: pixel (u, v) covers [u, u + 1) x [v, v + 1) and its centre is at
``(u + pixel_offset_px, v + pixel_offset_px)`` in the coordinates ``K`` is written in. The
simulator (and OpenGL) write K with the image centre at (w / 2, h / 2), so the offset is 0.5;
a camera calibrated with OpenCV (pixel centres at integers) uses 0.0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from semkin.core.observation import CameraInfo
from semkin.core.se3 import SE3

F64 = NDArray[np.float64]


@dataclass(frozen=True)
class PinholeCamera:
    """Intrinsics plus the optical frame's pose in the world (z forward, x right, y down)."""

    info: CameraInfo
    world_T_camera: SE3
    pixel_offset_px: float = 0.5

    def rays_camera(self, u: ArrayLike, v: ArrayLike) -> F64:
        """Unnormalised rays (z = 1) in the camera frame through pixel centres, shape (..., 3)."""
        uu = np.asarray(u, dtype=float) + self.pixel_offset_px
        vv = np.asarray(v, dtype=float) + self.pixel_offset_px
        x = (uu - self.info.cx) / self.info.fx
        y = (vv - self.info.cy) / self.info.fy
        return np.stack([x, y, np.ones_like(x)], axis=-1)

    def back_project(self, u: ArrayLike, v: ArrayLike, depth_m: ArrayLike) -> F64:
        """World points (..., 3) of pixels (u, v) with depth along the optical axis (m)."""
        d = np.asarray(depth_m, dtype=float)
        pc = self.rays_camera(u, v) * d[..., None]
        return self.world_T_camera.apply(pc.reshape(-1, 3)).reshape(pc.shape)

    def project(self, world_points: ArrayLike) -> tuple[F64, F64]:
        """Image coordinates (..., 2) with pixel centres at integers (``round(u)`` is the pixel
        column, as OpenCV draws), and depth along the optical axis (m)."""
        p = np.asarray(world_points, dtype=float)
        pc = self.world_T_camera.inverse().apply(p.reshape(-1, 3)).reshape(p.shape)
        z = pc[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self.info.fx * pc[..., 0] / z + self.info.cx - self.pixel_offset_px
            v = self.info.fy * pc[..., 1] / z + self.info.cy - self.pixel_offset_px
        return np.stack([u, v], axis=-1), z

    def intersect_plane(self, u: ArrayLike, v: ArrayLike, normal: ArrayLike, offset: float) -> F64:
        """World points where the rays through pixels (u, v) meet the plane ``normal . p = offset``."""
        n = np.asarray(normal, dtype=float)
        d_world = self.world_T_camera.rotate(self.rays_camera(u, v).reshape(-1, 3))
        o = self.world_T_camera.t
        denom = d_world @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (offset - o @ n) / denom
        pts = o + d_world * s[:, None]
        return pts.reshape(*np.shape(np.asarray(u)), 3)


def pixel_grid(width: int, height: int) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
    """(u, v) integer coordinates of every pixel, each of shape (height, width)."""
    u, v = np.meshgrid(np.arange(width, dtype=np.int32), np.arange(height, dtype=np.int32))
    return u, v
