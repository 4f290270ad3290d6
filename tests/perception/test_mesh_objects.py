"""Irregular objects (scene kind `mesh`): each is one whole mark (a mug's handle is no second
mark) with a frame, extents and the shape class `object`."""

import numpy as np
import pytest

from semkin.bench.perception_bench import evaluate_scene
from semkin.sim.meshes import MESH_DEFAULT_SIZE
from semkin.sim.scene_file import parse_scene
from semkin.sim.sensor import sensor_config

XY = [(0.40, 0.15), (0.40, -0.12), (0.56, 0.15), (0.56, -0.12), (0.48, 0.0), (0.62, 0.02)]
SHAPES = ["mug", "bottle", "banana", "l_block", "ring", "screwdriver"]


@pytest.mark.parametrize("sensor", ["ideal", "realistic"])
def test_every_mesh_shape_is_one_whole_object_mark(sensor):
    objs = [{"id": f"m{k}", "kind": "mesh", "shape": sh, "color": c, "pose": [*XY[k], 0.0, 0.4 + 0.3 * k]}
            for k, (sh, c) in enumerate(zip(SHAPES, ["red", "blue", "yellow", "green", "orange", "purple"], strict=True))]
    spec = parse_scene({"name": "meshes", "objects": objs})
    res, scene = evaluate_scene(spec, pin_core=False, sensor=sensor_config(sensor, seed=3))
    assert len(scene.marks) == len(SHAPES)  # one mark per object: no handle, neck or arm on its own
    for row in res["objects"]:
        assert row["found"] and row["iou"] > 0.85, row
        assert row["shape"] == "object", row
        assert row["color_ok"], row
        assert row["size_error_m"] < 0.02, row


def test_a_mug_gives_one_mark():
    spec = parse_scene({"name": "mug", "objects": [
        {"id": "mug", "kind": "mesh", "shape": "mug", "color": "white", "pose": [0.48, 0.05, 0.0, 2.0]}]})
    res, scene = evaluate_scene(spec, pin_core=False, sensor=sensor_config("realistic", seed=1))
    assert len(scene.marks) == 1
    m = scene.marks[0]
    assert m.shape == "object"
    ex, ey, ez = MESH_DEFAULT_SIZE["mug"]
    # the thin handle, lower than the rim, is measured about 1 cm short (its ends lie on depth edges)
    assert m.extents_m[0] == pytest.approx(ex, abs=0.015) and m.extents_m[1] == pytest.approx(ey, abs=0.005)
    assert m.extents_m[2] == pytest.approx(ez, abs=0.005)
    assert np.linalg.norm(m.world_T_mark.t[:2] - [0.48 + 0.0, 0.05]) < 0.03
