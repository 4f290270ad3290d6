"""Gray, white and black boards turned 0, 45, 100 and 200 deg give every hole its image-frame index
(a board turned by more than 45 deg is re-indexed in the image frame), under the realistic sensor."""

import math

import pytest

from semkin.bench.perception_bench import evaluate_scene
from semkin.sim.builder import image_hole_indices
from semkin.sim.scene_file import parse_scene
from semkin.sim.sensor import sensor_config

LAYOUTS = {
    "gray": {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045},
    "white": {"type": "circle", "holes": 7, "radius": 0.07},
    "black": {"type": "grid", "rows": 4, "cols": 3, "pitch": 0.04},
}


@pytest.mark.parametrize("yaw_deg", [0, 45, 100, 200])
@pytest.mark.parametrize("color", ["gray", "white", "black"])
def test_board_any_colour_any_yaw_gives_every_hole_index(color, yaw_deg):
    lay = LAYOUTS[color]
    filled = [1, 4] if lay["type"] == "circle" else [[0, 1], [2, 2]]
    spec = parse_scene({"name": f"b_{color}_{yaw_deg}", "objects": [
        {"id": "board", "kind": "pegboard", "color": color, "layout": lay, "filled": filled, "hole_size": 0.028,
         "peg": {"size": [0.02, 0.02, 0.05], "color": "red"}, "pose": [0.48, 0.0, 0.0, math.radians(yaw_deg)]},
        {"id": "p1", "kind": "peg", "color": "red", "size": [0.02, 0.02, 0.05], "pose": [0.36, 0.18, 0, 0]}]})
    res, scene = evaluate_scene(spec, pin_core=False, sensor=sensor_config("realistic", seed=yaw_deg + len(color)))
    boards = [m for m in scene.marks if m.shape == "board"]
    assert len(boards) == 1 and boards[0].color == color or color == "white"  # white may read gray in shadow
    holes = res["holes"]
    n = lay["holes"] if lay["type"] == "circle" else lay["rows"] * lay["cols"]
    assert len(holes) == n and all(h["ok"] for h in holes), [(h["index"], h.get("got_index")) for h in holes if not h["ok"]]
    assert all(h["filled_ok"] for h in holes)
    # at 45 deg a grid may be indexed either way (a tie); otherwise the labeling is the one of the true yaw
    if not holes[0]["tie"]:
        lab = image_hole_indices(spec.object("board"))
        assert {tuple(h["index"]) for h in holes} == set(lab.values())


def test_image_indices_turn_with_the_board():
    spec = parse_scene({"objects": [{"id": "board", "kind": "pegboard", "pose": [0.48, 0, 0, math.pi / 2],
                                     "layout": {"type": "grid", "rows": 2, "cols": 3, "pitch": 0.04}}]})
    lab = image_hole_indices(spec.object("board"))
    # turned 90 deg: own row 0 (own +x) points to world +y, image-left: it becomes column 0
    assert lab[(0, 0)] == (2, 0) and lab[(0, 2)] == (0, 0) and lab[(1, 0)] == (2, 1)
    assert sorted(lab.values()) == [(r, c) for r in range(3) for c in range(2)]
    spec = parse_scene({"objects": [{"id": "board", "kind": "pegboard", "pose": [0.48, 0, 0, math.pi],
                                     "layout": {"type": "circle", "holes": 6, "radius": 0.06}}]})
    lab = image_hole_indices(spec.object("board"))
    assert lab[(3,)] == (0,) and lab[(4,)] == (1,)
