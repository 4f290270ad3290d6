"""Touching objects of different colours split; thin objects stay whole."""

import numpy as np
import yaml

from semkin.perception import perceive


def _scene(objects):
    return yaml.safe_dump({"name": "t", "objects": objects})


def test_two_touching_cubes_of_different_colours_give_two_marks(render):
    obs, _ = render(_scene([
        {"id": "a", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04], "pose": [0.46, 0.02, 0.0, 0.0]},
        {"id": "b", "kind": "box", "color": "green", "size": [0.04, 0.04, 0.04], "pose": [0.50, 0.02, 0.0, 0.0]},
    ]))
    scene = perceive(obs)
    assert sorted(m.color for m in scene.marks) == ["green", "red"]
    for m in scene.marks:
        assert m.shape == "box"
        assert np.allclose(m.extents_m, (0.04, 0.04, 0.04), atol=0.003)
        x = 0.46 if m.color == "red" else 0.50
        assert np.allclose(m.position, [x, 0.02, 0.04], atol=0.003)


def test_touching_boxes_across_shading_split_too(render):
    obs, _ = render(_scene([
        {"id": "a", "kind": "box", "color": "blue", "size": [0.05, 0.03, 0.03], "pose": [0.40, -0.15, 0.0, 0.4]},
        {"id": "b", "kind": "box", "color": "yellow", "size": [0.03, 0.03, 0.05],
         "pose": [round(0.40 + 0.04 * float(np.cos(0.4)), 5), round(-0.15 + 0.04 * float(np.sin(0.4)), 5), 0.0, 0.4]},
    ]))
    scene = perceive(obs)
    assert sorted(m.color for m in scene.marks) == ["blue", "yellow"]


def test_a_rod_gives_one_mark(render):
    obs, _ = render(_scene([
        {"id": "pen", "kind": "rod", "color": "purple", "size": [0.16, 0.012, 0.012], "pose": [0.50, -0.05, 0.0, 0.7]},
    ]))
    scene = perceive(obs)
    assert len(scene.marks) == 1
    m = scene.marks[0]
    assert (m.shape, m.color) == ("rod", "purple")
    assert np.allclose(m.extents_m, (0.16, 0.012, 0.012), atol=0.003)
    x_axis = m.world_T_mark.R[:, 0]
    assert abs(abs(x_axis @ [np.cos(0.7), np.sin(0.7), 0.0]) - 1) < 1e-3  # x along the rod
    assert np.allclose(m.world_T_mark.R[:, 2], [0, 0, 1], atol=1e-3)


def test_open_world_example(render):
    obs, spec = render("open_world")
    scene = perceive(obs)
    got = sorted((m.shape, m.color) for m in scene.marks)
    want = sorted(("board" if o.kind == "pegboard" else o.kind, o.color) for o in spec.objects)
    assert got == want
    for m in scene.marks:
        o = next(o for o in spec.objects if o.color == m.color)
        assert np.linalg.norm(m.position[:2] - np.array(o.pose[:2])) < 0.004
