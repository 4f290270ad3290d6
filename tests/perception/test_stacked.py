"""Objects resting on other objects: a pen on a plate, a cube in a bowl, a cube on a box, a peg lying
on a plate. Each is a mark of its own, its height counted from the top of what it rests on, its
frame on its own top; the support keeps its own extents."""

import numpy as np
import yaml

from semkin.perception import perceive


def _scene(objects):
    return yaml.safe_dump({"name": "t", "objects": objects})


def _by_color(scene):
    out = {m.color: m for m in scene.marks}
    assert len(out) == len(scene.marks), [(m.color, m.shape) for m in scene.marks]
    return out


def test_pen_on_plate_gives_a_plate_and_a_rod(render):
    obs, _ = render(_scene([
        {"id": "white_board", "kind": "plate", "color": "white", "size": [0.16, 0.12, 0.006], "pose": [0.58, -0.16, 0.0, 0.0]},
        {"id": "pen", "kind": "rod", "color": "purple", "size": [0.14, 0.014, 0.014], "pose": [0.58, -0.1587, 0.006, 0.0]},
        {"id": "red_button", "kind": "button", "color": "red", "size": [0.06, 0.06, 0.03], "pose": [0.45, 0.10, 0.0, 0.0]},
    ]))
    marks = _by_color(perceive(obs))
    assert set(marks) == {"white", "purple", "red"}
    plate, pen, button = marks["white"], marks["purple"], marks["red"]
    assert plate.shape == "plate" and pen.shape == "rod" and button.shape == "button"
    # The plate keeps its whole footprint (the area under the pen included) and its thickness.
    assert np.allclose(plate.extents_m, (0.16, 0.12, 0.006), atol=0.002)
    assert np.allclose(plate.position, [0.58, -0.16, 0.006], atol=0.002)
    # The pen is as tall as a pen (from the plate's top); its frame is on its own top.
    assert np.allclose(pen.extents_m, (0.14, 0.014, 0.014), atol=0.002)
    assert np.allclose(pen.position, [0.58, -0.1587, 0.020], atol=0.002)


def test_cube_in_bowl_gives_a_bowl_and_a_box(render):
    obs, _ = render(_scene([
        {"id": "bowl", "kind": "bowl", "color": "pink", "size": [0.12, 0.12, 0.05], "pose": [0.45, 0.05, 0.0, 0.0]},
        # Dropped from just above the rim onto the bowl's 6 mm floor.
        {"id": "cube", "kind": "box", "color": "green", "size": [0.03, 0.03, 0.03], "pose": [0.45, 0.05, 0.053, 0.3]},
    ]))
    marks = _by_color(perceive(obs))
    assert set(marks) == {"pink", "green"}
    bowl, cube = marks["pink"], marks["green"]
    assert bowl.shape == "bowl" and cube.shape == "box"
    assert np.allclose(bowl.extents_m, (0.12, 0.12, 0.05), atol=0.003)
    assert np.allclose(cube.extents_m, (0.03, 0.03, 0.03), atol=0.002)
    assert np.allclose(cube.position, [0.45, 0.05, 0.036], atol=0.003)


def test_cube_on_box_gives_two_marks(render):
    obs, _ = render(_scene([
        {"id": "box", "kind": "box", "color": "gray", "size": [0.06, 0.06, 0.04], "pose": [0.60, 0.20, 0.0, 0.0]},
        {"id": "cube", "kind": "box", "color": "blue", "size": [0.025, 0.025, 0.025], "pose": [0.60, 0.20, 0.041, 0.0]},
    ]))
    marks = _by_color(perceive(obs))
    assert set(marks) == {"gray", "blue"}
    box, cube = marks["gray"], marks["blue"]
    assert box.shape == "box" and cube.shape == "box"  # a cube centred on a grey box is no button
    assert np.allclose(box.extents_m, (0.06, 0.06, 0.04), atol=0.002)
    assert np.allclose(box.position, [0.60, 0.20, 0.04], atol=0.002)
    assert np.allclose(cube.extents_m, (0.025, 0.025, 0.025), atol=0.002)
    assert np.allclose(cube.position, [0.60, 0.20, 0.065], atol=0.002)


def test_peg_lying_on_a_plate_and_a_cube_in_a_tray(render):
    obs, _ = render(_scene([
        {"id": "plate", "kind": "plate", "color": "blue", "size": [0.12, 0.10, 0.008], "pose": [0.55, -0.12, 0.0, 0.3]},
        {"id": "peg", "kind": "rod", "color": "yellow", "size": [0.05, 0.018, 0.018], "pose": [0.55, -0.12, 0.009, 1.0]},
        {"id": "tray", "kind": "tray", "color": "brown", "size": [0.14, 0.10, 0.04], "pose": [0.42, 0.12, 0.0, 0.2]},
        {"id": "cube", "kind": "box", "color": "white", "size": [0.03, 0.03, 0.03], "pose": [0.42, 0.12, 0.043, 0.5]},
    ]))
    marks = _by_color(perceive(obs))
    assert set(marks) == {"blue", "yellow", "brown", "white"}
    assert marks["blue"].shape == "plate" and np.allclose(marks["blue"].extents_m, (0.12, 0.10, 0.008), atol=0.002)
    peg = marks["yellow"]
    assert peg.shape == "rod" and np.allclose(peg.extents_m, (0.05, 0.018, 0.018), atol=0.002)
    assert np.allclose(peg.position, [0.55, -0.12, 0.026], atol=0.002)
    assert marks["brown"].shape == "tray" and np.allclose(marks["brown"].extents_m, (0.14, 0.10, 0.04), atol=0.003)
    cube = marks["white"]
    assert cube.shape == "box" and np.allclose(cube.extents_m, (0.03, 0.03, 0.03), atol=0.002)
    assert np.allclose(cube.position, [0.42, 0.12, 0.036], atol=0.003)


def test_a_box_touching_a_taller_one_stands_on_the_table(render):
    obs, _ = render(_scene([
        {"id": "a", "kind": "box", "color": "blue", "size": [0.05, 0.03, 0.03], "pose": [0.40, -0.15, 0.0, 0.4]},
        {"id": "b", "kind": "box", "color": "yellow", "size": [0.03, 0.03, 0.05],
         "pose": [round(0.40 + 0.04 * float(np.cos(0.4)), 5), round(-0.15 + 0.04 * float(np.sin(0.4)), 5), 0.0, 0.4]},
    ]))
    marks = _by_color(perceive(obs))
    assert abs(marks["blue"].extents_m[2] - 0.03) < 0.002 and abs(marks["yellow"].extents_m[2] - 0.05) < 0.002


def test_a_pen_longer_than_the_plate_across_it_leaves_one_plate(render):
    obs, _ = render(_scene([
        {"id": "plate", "kind": "plate", "color": "white", "size": [0.10, 0.08, 0.006], "pose": [0.55, -0.05, 0.0, 0.0]},
        {"id": "pen", "kind": "rod", "color": "purple", "size": [0.14, 0.014, 0.014], "pose": [0.55, -0.05, 0.006, 1.57]},
    ]))
    marks = _by_color(perceive(obs))
    assert set(marks) == {"white", "purple"}
    assert marks["white"].shape == "plate" and np.allclose(marks["white"].extents_m, (0.10, 0.08, 0.006), atol=0.002)
    assert marks["purple"].shape == "rod" and np.allclose(marks["purple"].extents_m, (0.14, 0.014, 0.014), atol=0.002)
    assert np.allclose(marks["purple"].position, [0.55, -0.05, 0.020], atol=0.002)


def test_a_box_behind_a_slightly_lower_one_is_not_on_it(render):
    # Seen from the blue box's side, the grey box shows only its top, 5 mm above the blue one's.
    obs, _ = render(_scene([
        {"id": "grey", "kind": "box", "color": "gray", "size": [0.0228, 0.0262, 0.0578], "pose": [0.4587, 0.0224, 0.0, -0.3189]},
        {"id": "blue", "kind": "box", "color": "blue", "size": [0.0425, 0.0235, 0.0528], "pose": [0.4897, 0.0121, 0.0, -0.3189]},
    ]))
    marks = _by_color(perceive(obs))
    assert abs(marks["gray"].extents_m[2] - 0.0578) < 0.002 and abs(marks["blue"].extents_m[2] - 0.0528) < 0.002
