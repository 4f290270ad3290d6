"""Boards whose holes are mostly filled, turned boards, thick boards: still boards, every hole indexed.

On such boards most pits are only the pieces of gap between a seated peg and its hole's walls; the
hole size, the grid and the filled flags must come from the empty pits and the seated pegs together.
"""

import numpy as np
import pytest
import yaml

from semkin.perception import perceive
from semkin.sim.builder import hole_world_xy


def _scene(name, color, peg_color, rows, pitch, hole, peg, yaw, filled, pose_xy, loose):
    objs = [{"id": "board", "kind": "pegboard", "color": color, "hole_size": hole,
             "layout": {"type": "grid", "rows": rows, "cols": rows, "pitch": pitch},
             "filled": [list(f) for f in filled], "peg": {"color": peg_color, "size": list(peg)},
             "pose": [*pose_xy, 0.0, yaw]}]
    for k, (x, y) in enumerate(loose):
        objs.append({"id": f"peg_{k + 1}", "kind": "peg", "color": peg_color, "size": list(peg), "pose": [x, y, 0.0, 0.0]})
    return yaml.safe_dump({"name": name, "objects": objs})


ALL_3 = [(r, c) for r in range(3) for c in range(3)]
ALL_5 = [(r, c) for r in range(5) for c in range(5)]
SCENES = {
    # 3x3, 8 of 9 holes filled, turned 7 degrees
    "filled_3x3": _scene("filled_3x3", "blue", "pink", 3, 0.0424, 0.0263, (0.0212, 0.0212, 0.0477), 0.122,
                         [h for h in ALL_3 if h != (2, 2)], (0.45, 0.07), [(0.33, 0.11), (0.59, 0.115)]),
    # 5x5, 19 of 25 filled, turned -7 degrees
    "filled_5x5": _scene("filled_5x5", "green", "yellow", 5, 0.04, 0.028, (0.02, 0.02, 0.05), -0.122,
                         [h for h in ALL_5 if h not in {(0, 1), (1, 3), (2, 2), (3, 0), (4, 4), (2, 4)}],
                         (0.47, 0.0), [(0.31, 0.0)]),
    # the 25 mm board of the bench's pegboard_5x5_1_12: 10 of 25 filled, brown, yellow pegs
    "thick_5x5": _scene("thick_5x5", "brown", "yellow", 5, 0.0406, 0.027, (0.0218, 0.0218, 0.0576), -0.0994,
                        [(0, 0), (0, 4), (1, 2), (1, 4), (2, 1), (3, 0), (3, 3), (4, 0), (4, 1), (4, 3)],
                        (0.4632, -0.0028), [(0.312, 0.005), (0.5269, -0.1836)]),
    # the blue 3x3 of trial pegboard 19 (seed 1): 5 of 9 filled
    "blue_3x3": _scene("blue_3x3", "blue", "pink", 3, 0.0424, 0.0263, (0.0212, 0.0212, 0.0477), 0.1285,
                       [(0, 2), (1, 1), (1, 2), (2, 0), (2, 1)], (0.4463, 0.0708), [(0.5883, 0.1154), (0.326, 0.108)]),
}


@pytest.mark.parametrize("name", sorted(SCENES))
def test_filled_board_every_hole(render, name):
    obs, spec = render(SCENES[name])
    scene = perceive(obs)
    board = spec.object("board")
    board_marks = [m for m in scene.marks if m.shape == "board"]
    assert len(board_marks) == 1
    bm = board_marks[0]
    lay = board.layout
    assert {k: bm.layout[k] for k in ("type", "rows", "cols")} == {"type": "grid", "rows": lay.rows, "cols": lay.cols}
    assert bm.layout["pitch_m"] == pytest.approx(lay.pitch, abs=0.001)
    holes = [m for m in scene.marks if m.shape == "hole" and m.board == bm.id]
    truth = hole_world_xy(board)
    assert len(holes) == len(truth)
    filled = set(spec.filled_holes(board))
    for idx, xy in truth.items():
        m = min(holes, key=lambda h: np.linalg.norm(h.position[:2] - np.array(xy)))
        assert m.index == idx
        assert np.linalg.norm(m.position[:2] - np.array(xy)) < 0.003
        assert m.filled == (idx in filled), idx
    assert sorted(m.index for m in holes) == sorted(truth)
    # seated and loose pegs are pegs; nothing else on or around the board
    loose = [o for o in spec.objects if o.kind == "peg"]
    pegs = [m for m in scene.marks if m.shape == "peg"]
    assert len(pegs) == len(filled) + len(loose)
    assert {m.shape for m in scene.marks} == {"board", "hole", "peg"}


#: A black board, 10 of its 11 circle holes filled (the bench's pegboard_any_103_29): under the
#: realistic sensor the gaps round the pegs give no depth (dark), so only one pit is seen; the
#: pegs, some seen as two half-pieces of two colour classes, pin the circle down.
DARK_CIRCLE = yaml.safe_dump({
    "name": "dark_circle", "sensor": {"preset": "realistic", "seed": 103084},
    "objects": [{"id": "board", "kind": "pegboard", "color": "black", "hole_size": 0.0172,
                 "layout": {"type": "circle", "holes": 11, "radius": 0.0763},
                 "filled": [0, 1, 2, 4, 5, 6, 7, 8, 9, 10], "peg": {"color": "brown", "size": [0.014, 0.014, 0.0481]},
                 "pose": [0.4712, 0.0539, 0.0, 1.3779]},
                {"id": "obj_1", "kind": "rod", "color": "green", "size": [0.1106, 0.0189, 0.0189],
                 "pose": [0.4603, -0.1884, 0.0, 1.5618]}]})


def test_dark_board_with_one_empty_hole_is_a_board_with_one_mark_per_peg(render):
    obs, spec = render(DARK_CIRCLE)
    scene = perceive(obs)
    boards = [m for m in scene.marks if m.shape == "board"]
    assert len(boards) == 1 and boards[0].layout["type"] == "circle" and boards[0].layout["holes"] == 11
    holes = [m for m in scene.marks if m.shape == "hole"]
    truth = hole_world_xy(spec.object("board"))
    filled = set(spec.filled_holes(spec.object("board")))
    for idx, xy in truth.items():
        m = min(holes, key=lambda h: np.linalg.norm(h.position[:2] - np.array(xy)))
        assert np.linalg.norm(m.position[:2] - np.array(xy)) < 0.5 * 0.0172  # the bench's match (hand-eye error)
        assert m.filled == (idx in filled), idx
    # one mark per seated peg, none of them a box (a half-piece of a peg)
    assert sorted(m.shape for m in scene.marks if m.shape not in ("board", "hole", "rod")) == ["peg"] * len(filled)
