"""A peg lying on a board's top, beside its holes, is no peg seated in a hole: the pits beside it are
empty holes (every hole keeps its index), and the lying peg is measured from the board's top (a
rod as thick as it is high, not a box standing on the table)."""

import math

import pytest

from semkin.bench.perception_bench import evaluate_scene
from semkin.sim.scene_file import parse_scene
from semkin.sim.sensor import sensor_config


@pytest.mark.parametrize(("color", "rows", "cols", "pitch", "yaw_deg"), [
    ("orange", 2, 3, 0.028, 250.0),
    ("gray", 3, 4, 0.032, 30.0),
])
def test_peg_lying_on_the_board_top_hides_no_hole(color, rows, cols, pitch, yaw_deg):
    hole, peg_d, peg_h = 0.018, 0.013, 0.045
    # The board's footprint: the grid plus a 20 mm margin round it; the rod lies in the middle of
    # the margin beyond the first row, across the board (where the generator puts one).
    ex = (rows - 1) * pitch + hole + 0.04
    yaw = math.radians(yaw_deg)
    x, y = 0.5, -0.05
    lx = ex / 2 - 0.01
    spec = parse_scene({"name": f"lying_{color}", "objects": [
        {"id": "board", "kind": "pegboard", "color": color, "hole_size": hole, "filled": [[rows - 1, 0]],
         "layout": {"type": "grid", "rows": rows, "cols": cols, "pitch": pitch},
         "peg": {"size": [peg_d, peg_d, peg_h], "color": "blue"}, "pose": [x, y, 0.0, yaw]},
        {"id": "lying", "kind": "rod", "color": "blue", "size": [peg_h, peg_d, peg_d],
         "pose": [x + math.cos(yaw) * lx, y + math.sin(yaw) * lx, 0.027, yaw + math.pi / 2]}]})
    res, scene = evaluate_scene(spec, pin_core=False, sensor=sensor_config("realistic", seed=7))
    holes = res["holes"]
    assert len(holes) == rows * cols
    assert all(h["ok"] and h["filled_ok"] for h in holes), [(h["index"], h.get("got_index")) for h in holes if not h["ok"]]
    row = next(r for r in res["objects"] if r["object"] == "lying")
    assert row["found"] and row["shape"] == "rod", row
    assert row["size_error_m"] < 0.006, row
    assert [m.shape for m in scene.marks].count("board") == 1


def test_plate_level_is_the_plate_not_merged_peg_tops_nor_hole_bottoms():
    import numpy as np

    from semkin.perception.pegboard import plate_level

    rng = np.random.default_rng(0)
    top = 0.025 + rng.normal(0, 0.0008, 600)  # the plate
    pegs = 0.057 + rng.normal(0, 0.0008, 90)  # tops of pegs merged into the region
    bottoms = 0.005 + rng.normal(0, 0.0008, 500)  # hole bottoms (more of them than plate is fine)
    level = plate_level(np.concatenate([top, pegs, bottoms]))
    assert level is not None and abs(level - 0.025) < 0.001
    assert plate_level(np.full(10, 0.02)) is None  # too few points


def test_board_with_pegs_of_its_own_colour_is_a_board():
    """Pegs of the board's colour merge into its region (their tops then are the region's highest
    points); the board is still found from its plate, with every hole's index."""
    spec = parse_scene({"name": "same_colour", "objects": [
        {"id": "board", "kind": "pegboard", "color": "yellow", "hole_size": 0.026, "filled": [[0, 0], [0, 2], [1, 1]],
         "layout": {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.04},
         "peg": {"size": [0.02, 0.02, 0.055], "color": "yellow"}, "pose": [0.47, -0.05, 0.0, math.radians(20)]}]})
    res, scene = evaluate_scene(spec, pin_core=False, sensor=sensor_config("realistic", seed=3))
    assert [m.shape for m in scene.marks].count("board") == 1
    holes = res["holes"]
    assert len(holes) == 9 and all(h["ok"] for h in holes), [(h["index"], h.get("got_index")) for h in holes if not h["ok"]]
