"""2D footprints on the table: oriented rectangles and their overlap (separating axis test)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def rectangle(cx: float, cy: float, yaw: float, size_x: float, size_y: float) -> Array:
    """Corners (4, 2) of a ``size_x`` x ``size_y`` rectangle centred at (cx, cy), turned by ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * np.array([size_x / 2, size_y / 2])
    return local @ np.array([[c, s], [-s, c]]) + np.array([cx, cy])


def penetration(a: Array, b: Array) -> float:
    """Overlap depth of two convex polygons along their best separating axis; 0 when they are
    apart or only touch."""
    depth = math.inf
    for poly in (a, b):
        for i in range(len(poly)):
            edge = poly[(i + 1) % len(poly)] - poly[i]
            n = np.array([-edge[1], edge[0]]) / (np.linalg.norm(edge) + 1e-12)
            pa, pb = a @ n, b @ n
            overlap = min(pa.max(), pb.max()) - max(pa.min(), pb.min())
            if overlap <= 0:
                return 0.0
            depth = min(depth, overlap)
    return float(depth)
