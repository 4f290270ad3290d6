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


def _sighting(view: int, mid: int, r0: int, c0: int, crop: np.ndarray, cut: bool, top: float, color: str = "red"):
    from semkin.core.se3 import SE3
    from semkin.perception.fusion import _Sighting
    from semkin.perception.types import Mark

    m = Mark(mid, np.zeros((4, 4), bool), (0, 0, 1, 1), (0, 0), SE3.from_xyz_yaw(0.5, 0.0, top, 0.0), (0.05, 0.05, top),
             color, "box")
    return _Sighting(view, m, _Foot(r0, c0, crop.astype(bool)), cut, top)


def test_cut_pieces_join_the_object_they_lie_on_the_edge_of():
    """A side wall seen cut at a view's border projects onto the edge of the object's footprint, half
    of it just outside: it is a piece of that object (within ``piece_reach_px``), not a partial
    object; a cut floor inside a larger cut rim (one object split at the border) joins the rim;
    a cut object apart from the others stays itself."""
    from semkin.perception.fusion import FusionConfig, _cluster

    cfg = FusionConfig()
    whole = _sighting(0, 1, 10, 10, np.ones((20, 20)), cut=False, top=0.07)
    wall = _sighting(1, 1, 12, 29, np.ones((8, 3)), cut=True, top=0.04)  # columns 29-31: one in, two out
    rim = _sighting(2, 1, 50, 10, np.ones((30, 30)), cut=True, top=0.03)
    floor = _sighting(3, 2, 55, 15, np.ones((10, 10)), cut=True, top=0.007)
    other = _sighting(3, 3, 100, 100, np.ones((10, 10)), cut=True, top=0.02)
    groups = _cluster([whole, wall, rim, floor, other], cfg)
    assert sorted(sorted(s.mark.id + 10 * s.view for s in g) for g in groups) == [[1, 11], [21, 32], [33]]
    # a cut piece higher than the cut group it lies on is not part of it (a cube in a tray)
    cube = _sighting(3, 4, 55, 15, np.ones((10, 10)), cut=True, top=0.045)
    groups = _cluster([rim, cube], cfg)
    assert len(groups) == 2


def test_a_cut_piece_of_a_seated_peg_joins_the_peg_not_the_board():
    """A piece of a peg seated in a board, cut at one view's border, lies on the board's footprint as
    well as on the peg's: the board's two sightings pair first (best intersection over union), the
    piece, higher than the board's top, goes with the peg."""
    from semkin.perception.fusion import FusionConfig, _cluster

    piece = _sighting(1, 7, 41, 41, np.ones((6, 6)), cut=True, top=0.032)
    board_cut = _sighting(1, 1, 0, 0, np.ones((100, 100)), cut=True, top=0.025)
    board = _sighting(0, 1, 0, 0, np.ones((100, 100)), cut=False, top=0.025)
    peg = _sighting(0, 2, 40, 40, np.ones((8, 8)), cut=False, top=0.05)
    groups = _cluster([piece, board_cut, board, peg], FusionConfig())
    assert sorted(sorted((s.view, s.mark.id) for s in g) for g in groups) == [[(0, 1), (1, 1)], [(0, 2), (1, 7)]]
