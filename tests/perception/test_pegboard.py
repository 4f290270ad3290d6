"""Every hole of every example board gets a mark with the right index, board and filled flag."""

import numpy as np
import pytest

from semkin.perception import perceive
from semkin.sim.builder import hole_world_xy


@pytest.mark.parametrize("name", ["pegboard_3x3", "pegboard_5x5", "pegboard_circle12", "open_world"])
def test_every_hole_gets_its_index(render, name):
    obs, spec = render(name)
    scene = perceive(obs)
    boards = [o for o in spec.objects if o.kind == "pegboard"]
    board_marks = [m for m in scene.marks if m.shape == "board"]
    assert len(board_marks) == len(boards)
    for o in boards:
        bm = min(board_marks, key=lambda m: np.linalg.norm(m.position[:2] - np.array(o.pose[:2])))
        holes = [m for m in scene.marks if m.shape == "hole" and m.board == bm.id]
        truth = hole_world_xy(o)
        assert len(holes) == len(truth)
        filled = set(spec.filled_holes(o))
        for idx, xy in truth.items():
            m = min(holes, key=lambda h: np.linalg.norm(h.position[:2] - np.array(xy)))
            assert m.index == idx
            assert np.linalg.norm(m.position[:2] - np.array(xy)) < 0.003
            assert m.filled == (idx in filled)
        lay = o.layout
        want = {"type": "grid", "rows": lay.rows, "cols": lay.cols} if lay.type == "grid" else {"type": "circle", "holes": lay.holes}
        assert {k: bm.layout[k] for k in want} == want
        # holes are numbered right after their board, in index order
        ids = [m.id for m in sorted(holes, key=lambda h: h.index)]
        assert ids == list(range(bm.id + 1, bm.id + 1 + len(holes)))


def test_seated_pegs_are_pegs_standing_in_holes(render):
    obs, spec = render("pegboard_5x5")
    scene = perceive(obs)
    pegs = [m for m in scene.marks if m.shape == "peg"]
    assert len(pegs) == 5 + 2
    for idx, xy in hole_world_xy(spec.object("board")).items():
        if idx in spec.filled_holes(spec.object("board")):
            p = min(pegs, key=lambda m: np.linalg.norm(m.position[:2] - np.array(xy)))
            assert np.linalg.norm(p.position[:2] - np.array(xy)) < 0.004
            assert p.extents_m[2] == pytest.approx(0.05, abs=0.003)  # from the hole's bottom
