"""Scene kind `mesh`: generated visual meshes, convex collision parts, validation."""

import numpy as np
import pytest

from semkin.core.errors import SceneError
from semkin.sim.meshes import MESH_DEFAULT_SIZE, MESH_SHAPES, collision_parts, visual_mesh
from semkin.sim.scene_file import parse_scene
from semkin.sim.world import SimWorld


@pytest.mark.parametrize("shape", MESH_SHAPES)
def test_meshes_fill_their_size(shape):
    size = MESH_DEFAULT_SIZE[shape]
    v, f = visual_mesh(shape, size)
    assert len(f) > 10 and f.max() < len(v)
    lo, hi = v.min(axis=0), v.max(axis=0)
    np.testing.assert_allclose(hi - lo, size, atol=0.004)
    assert abs(lo[2]) < 1e-6  # the origin is the bottom centre
    assert len(collision_parts(shape, size)) >= 2


def test_mesh_objects_rest_on_the_table_and_are_rendered_whole():
    spec = parse_scene({"objects": [
        {"id": "mug", "kind": "mesh", "shape": "mug", "color": "red", "pose": [0.45, 0.1, 0.0, 0.3]},
        {"id": "ring", "kind": "mesh", "shape": "ring", "color": "blue", "pose": [0.5, -0.1, 0.0, 0.0]}]})
    world = SimWorld(spec)
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(0.5)
        state = world.world_state()["objects"]
        for oid in ("mug", "ring"):
            assert abs(state[oid]["position"][2]) < 0.002  # neither sank nor fell through
        seg, ids = world.segmentation()
        assert (seg == ids.index("mug") + 1).sum() > 500
    finally:
        world.close()


def test_mesh_needs_a_known_shape():
    with pytest.raises(SceneError, match="shape"):
        parse_scene({"objects": [{"id": "a", "kind": "mesh", "pose": [0.45, 0, 0, 0]}]})
    with pytest.raises(SceneError, match="shape"):
        parse_scene({"objects": [{"id": "a", "kind": "mesh", "shape": "teapot", "pose": [0.45, 0, 0, 0]}]})
    with pytest.raises(SceneError, match="shape"):
        parse_scene({"objects": [{"id": "a", "kind": "box", "shape": "mug", "pose": [0.45, 0, 0, 0]}]})
