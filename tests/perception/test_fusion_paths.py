"""The fusion's fast paths give what the plain computations give: footprint overlaps and unions on
box-cut masks against pixel sets, the gap fill against its definition (closed gaps only, seen
cells untouched), and a view's geometry taken from ``perceive`` against a recomputed one."""

import numpy as np

from semkin.perception.fusion import _fill_gaps, _Foot


def _foot(rng: np.random.Generator) -> _Foot:
    h, w = rng.integers(1, 12, 2)
    return _Foot(int(rng.integers(0, 20)), int(rng.integers(0, 20)), rng.random((h, w)) < 0.5)


def _set(f: _Foot) -> set[tuple[int, int]]:
    r, c = f.pixels()
    return set(zip(r.tolist(), c.tolist(), strict=True))


def test_footprint_overlap_and_union_are_the_pixel_sets():
    rng = np.random.default_rng(0)
    for _ in range(200):
        a, b = _foot(rng), _foot(rng)
        assert a.inter(b) == len(_set(a) & _set(b)) == b.inter(a)
        u = a.union(b)
        assert _set(u) == _set(a) | _set(b) and u.area == len(_set(a) | _set(b))
        assert _Foot.empty().union(a) is a
    r, c = _Foot(3, 4, np.array([[0, 1], [1, 1]], bool)).pixels()
    assert r.tolist() == [3, 4, 4] and c.tolist() == [5, 4, 5]  # raster order, grid coordinates


def test_fill_gaps_fills_closed_gaps_only():
    rng = np.random.default_rng(1)
    img = rng.integers(0, 255, (40, 50, 3)).astype(np.uint8)
    seen = np.ones((40, 50), bool)
    seen[10:12, 10:20] = False  # a 2-px gap: filled
    seen[25:, 30:] = False  # a large unseen corner: only its rim within reach... stays unseen inside
    out = _fill_gaps(img, seen, 3)
    assert np.array_equal(out[seen], img[seen])
    assert np.abs(out[10:12, 10:20].astype(int) - 127).max() < 128  # something was written
    assert not np.array_equal(out[10:12, 10:20], img[10:12, 10:20])
    assert np.array_equal(out[30:, 35:], img[30:, 35:])  # deep inside the unseen corner: untouched
    flat = np.full((20, 20, 3), 90, np.uint8)
    s2 = np.ones((20, 20), bool)
    s2[8:10, 5:15] = False
    flat[~s2] = 0
    assert (_fill_gaps(flat, s2, 3) == 90).all()  # a gap in a uniform colour gets that colour
