"""The fast paths of the perception pipeline give what the plain computations give: separable pixel
rays against per-pixel back-projection, the partial-sort median against ``np.median``, the seam
assignment on padded flat indices against a direct neighbour loop, the up-facing test at the image
border, and the labels' boxes from component stats against the tight boxes of the label image."""

import numpy as np
import pytest

from semkin.core.observation import CameraInfo
from semkin.core.se3 import SE3
from semkin.perception.camera import PinholeCamera
from semkin.perception.geometry import Plane, SceneGeometry, _camera_rays, _to_world, filter_depth, median
from semkin.perception.segment import (
    _assign_seams,
    _merge_fragments,
    _regions,
    _split_by_group,
    bounding_slices,
)


def _pose(rng: np.random.Generator) -> SE3:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    return SE3(R, rng.uniform(-1, 1, 3))


def test_separable_rays_back_project_every_pixel():
    rng = np.random.default_rng(1)
    w, h = 64, 48
    K = np.array([[61.3, 0, 31.7], [0, 60.2, 24.9], [0, 0, 1]])
    pose = _pose(rng)
    depth = rng.uniform(0.3, 1.2, (h, w)).astype(np.float32)
    depth[5, 7] = np.nan
    rx, ry = _camera_rays(K, w, h, 0.5)
    X, Y, Z = _to_world(pose, depth, rx, ry)
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    ref = PinholeCamera(CameraInfo(w, h, K), pose, 0.5).back_project(u, v, depth)
    got = np.stack([X, Y, Z], axis=-1)
    assert np.isnan(got[5, 7]).all()
    ok = np.isfinite(depth)
    assert np.abs(got[ok] - ref[ok]).max() < 1e-5


def test_filter_depth_marks_invalid_depth():
    d = np.full((20, 20), 0.6, np.float32)
    d[3, 3], d[4, 4], d[5, 5], d[6, 6] = np.nan, 0.0, -1.0, 7.0
    out, reliable = filter_depth(d, 0, 0.01)
    assert np.isnan(out[[3, 4, 5, 6], [3, 4, 5, 6]]).all()
    assert abs(float(out[10, 10]) - 0.6) < 1e-4 and reliable[10, 10] and not reliable[3, 3]


@pytest.mark.parametrize("n", [1, 2, 7, 10, 31])
def test_median_is_numpy_median(n):
    rng = np.random.default_rng(n)
    a = rng.integers(0, 255, (n, 3)).astype(np.uint8)
    assert np.array_equal(median(a, axis=0), np.median(a, axis=0))
    v = rng.normal(size=n)
    assert median(v) == np.median(v)


def _assign_seams_direct(lab, seam, height, rounds=3):
    """The plain version: each seam pixel takes the label of its 8-neighbour closest in height."""
    H, W = lab.shape
    todo = list(zip(*np.nonzero(seam), strict=True))
    for _ in range(rounds):
        got = {}
        for r, c in todo:
            best, cost = 0, np.inf
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1)):
                rr, cc = r + dr, c + dc
                if 0 <= rr < H and 0 <= cc < W and lab[rr, cc] > 0:
                    d = abs(float(height[rr, cc]) - float(height[r, c]))
                    if d < cost:
                        best, cost = int(lab[rr, cc]), d
            if best:
                got[(r, c)] = best
        for (r, c), v in got.items():
            lab[r, c] = v
        todo = [p for p in todo if p not in got]


def test_seam_assignment_matches_the_direct_loop():
    rng = np.random.default_rng(3)
    lab = rng.integers(0, 4, (30, 40)).astype(np.int32)
    seam = rng.random((30, 40)) < 0.35
    lab[seam] = 0
    # only interior pixels: the direct loop skips neighbours off the image, the fast one clips
    seam[[0, -1], :] = False
    seam[:, [0, -1]] = False
    height = rng.normal(size=(30, 40)).astype(np.float32)
    height[rng.random((30, 40)) < 0.05] = np.nan
    a, b = lab.copy(), lab.copy()
    _assign_seams(a, seam, height)
    _assign_seams_direct(b, seam, height)
    assert np.array_equal(a, b)


def test_up_facing_at_the_image_border():
    h, w = 12, 16
    xx, yy = np.meshgrid(np.arange(w) * 0.001, np.arange(h) * 0.001)
    z = np.full((h, w), 0.02, np.float32)
    xyz = (xx.astype(np.float32), yy.astype(np.float32), z)
    geom = SceneGeometry(None, xyz, np.ones((h, w), bool), Plane(np.array([0.0, 0.0, 1.0]), 0.0), z,  # type: ignore[arg-type]
                         np.ones((h, w), bool))
    rows, cols = np.array([0, 0, h - 1, 5, 11]), np.array([0, w - 1, w - 1, 7, 0])
    assert geom.up_facing(rows, cols).all()
    # a wall: z rising with x faces sideways
    z2 = (xx * 10).astype(np.float32)
    geom2 = SceneGeometry(None, (xyz[0], xyz[1], z2), geom.valid, geom.plane, z2, geom.roi)  # type: ignore[arg-type]
    assert not geom2.up_facing(rows, cols).any()
    assert np.allclose(geom.points(rows, cols)[:, 0], xx[rows, cols])


def test_region_boxes_from_component_stats_are_tight():
    rng = np.random.default_rng(5)
    fg = rng.random((60, 80)) < 0.6
    grp = rng.integers(0, 3, (60, 80)).astype(np.uint8)
    height = rng.random((60, 80)).astype(np.float32)
    labels, n, boxes, area = _split_by_group(fg, grp, height)
    assert np.array_equal(area[1:], np.bincount(labels.ravel(), minlength=n + 1)[1:])  # counts from the stats
    slow_merge = _merge_fragments(labels, n, 20, boxes)
    labels, n, boxes = _merge_fragments(labels, n, 20, boxes, area)
    assert np.array_equal(labels, slow_merge[0]) and np.array_equal(boxes, slow_merge[2])
    cls = grp.copy()
    fast = _regions(labels, n, cls, 1, (0, 0), labels.shape, boxes)
    slow = _regions(labels, n, cls, 1, (0, 0), labels.shape)
    assert [r.box for r in fast] == [r.box for r in slow]
    assert all(np.array_equal(a.crop, b.crop) for a, b in zip(fast, slow, strict=True))
    assert len(fast) == sum(sl is not None for sl in bounding_slices(labels, n))
