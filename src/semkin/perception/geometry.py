"""Per-frame geometry from depth: world points, the table plane (RANSAC), heights and normals."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import SemkinError
from semkin.core.observation import Observation
from semkin.core.se3 import SE3
from semkin.perception.camera import PinholeCamera
from semkin.perception.config import PerceptionConfig

F64 = NDArray[np.float64]


def quantile(a: NDArray[np.floating], q: float) -> float:
    """The q-quantile (0..1) of the finite values of ``a`` by partial sort (nearest rank): much
    cheaper than ``np.percentile`` on the small arrays perception uses it on. NaN if none."""
    v = np.asarray(a).ravel()
    v = v[np.isfinite(v)]
    if len(v) == 0:
        return float("nan")
    k = min(max(int(round(q * (len(v) - 1))), 0), len(v) - 1)
    return float(np.partition(v, k)[k])


def median(a: NDArray[np.generic], axis: int | None = None) -> NDArray[np.float64] | float:
    """``np.median`` of ``a`` (flattened, or along ``axis``) by partial sort: the same values
    (the mean of the two middle ones for an even count), a fraction of the per-call cost on the
    small arrays perception uses it on. ``a`` holds no NaN."""
    v = np.asarray(a)
    if axis is None:
        v = v.ravel()
        axis = 0
    n = v.shape[axis]
    if n == 0:
        return np.median(v, axis=axis)  # NaN, with numpy's warning
    k = n // 2
    if n % 2:
        return np.take(np.partition(v, k, axis=axis), k, axis=axis).astype(np.float64)
    part = np.partition(v, (k - 1, k), axis=axis)
    return (np.take(part, k - 1, axis=axis).astype(np.float64) + np.take(part, k, axis=axis)) / 2


@dataclass(frozen=True)
class Plane:
    """``normal . p = offset`` with a unit ``normal`` pointing up (towards the camera)."""

    normal: F64
    offset: float

    def height(self, points: NDArray[np.floating]) -> NDArray[np.float64]:
        return np.asarray(points @ self.normal - self.offset, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class SceneGeometry:
    """What every later step needs from one RGB-D frame, computed once.

    ``xyz`` is three (H, W) float32 images of world x, y, z in metres (NaN where depth is invalid);
    ``height`` (H, W) metres above the table plane (NaN invalid); ``roi`` (H, W) inside the region
    of interest; ``reliable`` (H, W) off depth edges."""

    camera: PinholeCamera
    xyz: tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]
    valid: NDArray[np.bool_]
    plane: Plane
    height: NDArray[np.float32]
    roi: NDArray[np.bool_]
    #: (H, W) depth away from depth edges (see ``filter_depth``): the pixels to measure from.
    reliable: NDArray[np.bool_] | None = None

    def points(self, rows: NDArray[np.intp], cols: NDArray[np.intp]) -> NDArray[np.float64]:
        """World points (N, 3) of the given pixels."""
        i = np.asarray(rows) * self.height.shape[1] + np.asarray(cols)
        return np.stack([c.ravel().take(i) for c in self.xyz], axis=-1).astype(np.float64)

    def up_facing(self, rows: NDArray[np.intp], cols: NDArray[np.intp], min_cos: float = 0.9) -> NDArray[np.bool_]:
        """Whether the surface at each pixel faces up (normal within acos(min_cos) of the plane's)."""
        h, w = self.height.shape
        # Differences over 4 pixels: over 2, a D435's depth noise alone tilts a flat top's normal
        # past the threshold. Gathers of flat indices (rows and columns clipped to the image).
        rows, cols = np.asarray(rows), np.asarray(cols)
        r0, r1 = np.maximum(rows - 2, 0) * w, np.minimum(rows + 2, h - 1) * w
        c0, c1 = np.maximum(cols - 2, 0), np.minimum(cols + 2, w - 1)
        rw = rows * w
        il, ir, iu, id_ = rw + c0, rw + c1, r0 + cols, r1 + cols
        X, Y, Z = (c.ravel() for c in self.xyz)
        ax, ay, az = X.take(ir) - X.take(il), Y.take(ir) - Y.take(il), Z.take(ir) - Z.take(il)
        bx, by, bz = X.take(id_) - X.take(iu), Y.take(id_) - Y.take(iu), Z.take(id_) - Z.take(iu)
        nx, ny, nz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
        u = self.plane.normal
        with np.errstate(invalid="ignore"):
            dot = nx * u[0] + ny * u[1] + nz * u[2]
            ok = dot * dot > (min_cos * min_cos) * (nx * nx + ny * ny + nz * nz)
        return np.asarray(ok & np.isfinite(dot), dtype=bool)


def compute_geometry(obs: Observation, config: PerceptionConfig) -> SceneGeometry:
    cam = PinholeCamera(obs.camera, obs.world_T_camera, config.pixel_offset_px)
    h, w = obs.depth.shape
    if (w, h) != (obs.camera.width, obs.camera.height):
        raise SemkinError(f"depth image is {w}x{h} but the camera info says {obs.camera.width}x{obs.camera.height}")
    depth, reliable = filter_depth(obs.depth, config.depth_median_px, config.edge_range_m)
    valid = np.isfinite(depth)
    rx, ry = _camera_rays(obs.camera.K, w, h, config.pixel_offset_px)
    world_T_camera = obs.world_T_camera
    # The table plane from a subsample first, so the camera pose can be corrected before the
    # full point image is computed (once).
    stride = 12
    sub = _to_world(world_T_camera, depth[::stride, ::stride], rx[::stride], ry[::stride])
    plane = fit_table_plane(sub, valid[::stride, ::stride], config.plane_inlier_m, stride=1)
    levelled = False
    if config.level_table:
        # The table is the world plane z = 0: the fitted plane's tilt and height are the camera
        # pose's error (hand-eye, principal point). Turn and shift the camera about its own centre
        # so the plane becomes z = 0; only the yaw and x, y errors remain.
        corr = _levelling(plane, world_T_camera.t)
        if corr is not None:
            world_T_camera = corr @ world_T_camera
            cam = PinholeCamera(obs.camera, world_T_camera, config.pixel_offset_px)
            plane = Plane(np.array([0.0, 0.0, 1.0]), 0.0)
            levelled = True
    xyz = _to_world(world_T_camera, depth, rx, ry)
    if levelled:
        height = xyz[2]
    else:
        n = plane.normal.astype(np.float32)
        height = (n[0] * xyz[0] + n[1] * xyz[1] + n[2] * xyz[2] - np.float32(plane.offset)).astype(np.float32)
    roi = _roi_mask(xyz, height, config)
    return SceneGeometry(cam, xyz, valid, plane, height, roi, reliable)  # type: ignore[arg-type]


def filter_depth(depth: NDArray[np.floating], ksize: int, edge_range_m: float
                 ) -> tuple[NDArray[np.float32], NDArray[np.bool_]]:
    """Depth after a ``ksize`` x ``ksize`` median (3 or 5; 0 or 1: none) that also fills small holes,
    and where it is *reliable* (its 3x3 neighbourhood spans less than ``edge_range_m``: not on a
    depth edge, where stereo gives mixed "flying" depths). The median cuts depth noise (a D435's
    ~1.3 mm RMS at 0.6 m) by about the window's square root and keeps edges sharp. Runs on 0.1 mm
    integers (uint16, invalid = 0), exact for depths up to 6.5 m."""
    x = np.multiply(depth, np.float32(1e4), dtype=np.float32)
    # Invalid (NaN, <= 0, beyond 6.5 m) -> 0 before the cast: casting NaN to an integer is ten
    # times slower than the whole conversion.
    with np.errstate(invalid="ignore"):
        x[~(x < np.float32(65000))] = 0
        x[x < 0] = 0
    mm = x.astype(np.uint16)
    if ksize > 1:
        med = cv2.medianBlur(mm, ksize)
        # Where half the window or more was invalid the median is 0: keep the pixel's own value.
        mm = np.where(med > 0, med, mm)
    k3 = np.ones((3, 3), np.uint8)
    hi = cv2.dilate(mm, k3)
    lo = cv2.erode(mm, k3)
    reliable = (lo > 0) & ((hi - lo) < np.uint16(min(edge_range_m * 1e4, 65535)))
    out = mm.astype(np.float32) * np.float32(1e-4)
    out[mm == 0] = np.nan
    return out, reliable


def _levelling(plane: Plane, camera_xyz: F64, max_tilt_rad: float = 0.05) -> SE3 | None:
    """The small rigid motion, about the camera centre, that maps ``plane`` onto z = 0 (None if the
    plane is already level or too tilted to be a calibration error)."""
    n = plane.normal
    tilt = float(np.arccos(np.clip(n[2], -1.0, 1.0)))
    if tilt > max_tilt_rad:
        return None
    axis = np.cross(n, [0.0, 0.0, 1.0])
    s = float(np.linalg.norm(axis))
    if s < 1e-12:
        R = np.eye(3)
    else:
        k = axis / s
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        R = np.eye(3) + np.sin(tilt) * K + (1 - np.cos(tilt)) * K @ K
    # p' = R (p - c) + c, then shift so the plane's points land at z = 0.
    c = np.asarray(camera_xyz, dtype=float)
    t = c - R @ c
    # A point on the plane: the foot of the camera centre.
    foot = c - (c @ n - plane.offset) * n
    t[2] -= (R @ foot + t)[2]
    return SE3(R, t)


def _camera_rays(K: NDArray[np.float64], w: int, h: int, offset: float) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """x / z of every column's ray (w,) and y / z of every row's (h,) in the camera frame: a
    pinhole's rays are separable, so no per-pixel grid is built (each frame may bring its own
    intrinsics)."""
    rx = (np.arange(w, dtype=np.float64) + offset - K[0, 2]) / K[0, 0]
    ry = (np.arange(h, dtype=np.float64) + offset - K[1, 2]) / K[1, 1]
    return rx.astype(np.float32), ry.astype(np.float32)


def _to_world(world_T_camera: SE3, depth: NDArray[np.float32], rx: NDArray[np.float32], ry: NDArray[np.float32]
              ) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]:
    """World x, y, z images (float32) of a depth image whose column rays are ``rx`` and row rays
    ``ry`` (``_camera_rays``): p = t + depth * R (rx, ry, 1), the ray direction per world axis an
    outer sum of a row and a column vector."""
    R = world_T_camera.R.astype(np.float32)
    t = world_T_camera.t.astype(np.float32)
    out = []
    for i in range(3):
        o = np.add.outer(R[i, 1] * ry + R[i, 2], R[i, 0] * rx)
        o *= depth
        o += t[i]
        out.append(o)
    return out[0], out[1], out[2]


def fit_table_plane(xyz: tuple[NDArray[np.float32], ...], valid: NDArray[np.bool_], inlier_m: float,
                    iterations: int = 48, stride: int = 12, seed: int = 0) -> Plane:
    """The dominant near-horizontal plane, by RANSAC on a pixel subsample, refined by least squares."""
    vs = valid[::stride, ::stride]
    sub = np.stack([c[::stride, ::stride][vs] for c in xyz], axis=-1).astype(np.float64)
    if len(sub) < 50:
        raise SemkinError(f"table plane fit: only {len(sub)} valid depth samples (need 50); is the depth image empty?")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(sub), size=(iterations, 3))
    a, b, c = sub[idx[:, 0]], sub[idx[:, 1]], sub[idx[:, 2]]
    n = np.cross(b - a, c - a)
    norm = np.linalg.norm(n, axis=1)
    ok = norm > 1e-9
    n[ok] /= norm[ok, None]
    n[n[:, 2] < 0] *= -1
    ok &= n[:, 2] > 0.8  # the table is roughly horizontal in the world
    if not ok.any():
        raise SemkinError("table plane fit: no near-horizontal plane among the depth samples")
    d = np.einsum("ij,ij->i", n, a)
    resid = np.abs(sub.astype(np.float32) @ n[ok].T.astype(np.float32) - d[ok].astype(np.float32))  # (N, k)
    counts = (resid < inlier_m).sum(axis=0)
    # Ties go to the lowest plane: the table, not the top of a large board lying on it.
    best = int(np.lexsort((d[ok], -counts))[0])
    nb, db = n[ok][best], d[ok][best]
    inl = sub[np.abs(sub @ nb - db) < inlier_m]
    centroid = inl.mean(axis=0)
    _, _, vt = np.linalg.svd(inl - centroid, full_matrices=False)
    normal = vt[2] if vt[2][2] > 0 else -vt[2]
    return Plane(normal=normal, offset=float(normal @ centroid))


def _roi_mask(xyz: tuple[NDArray[np.float32], ...], height: NDArray[np.float32], config: PerceptionConfig) -> NDArray[np.bool_]:
    r = config.roi
    x, y = xyz[0], xyz[1]
    with np.errstate(invalid="ignore"):
        # (x and y are NaN where depth is invalid, and NaN fails every comparison: ``valid`` is implied.)
        m = (x >= r.x_m[0]) & (x <= r.x_m[1]) & (y >= r.y_m[0]) & (y <= r.y_m[1])
        m &= (x * x + y * y) <= r.reach_m**2
        m &= height <= r.max_height_m
    if r.image_box_xyxy is not None:
        x0, y0, x1, y1 = r.image_box_xyxy
        box = np.zeros_like(m)
        box[max(y0, 0):max(y1, 0), max(x0, 0):max(x1, 0)] = True
        m &= box
    return m
