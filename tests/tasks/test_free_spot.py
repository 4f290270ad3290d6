"""Free spots on targets (``free_spot``) and on the table (``table_spot``), from synthetic marks."""

from __future__ import annotations

import numpy as np
import pytest

from semkin.core.polygons import penetration, rectangle
from semkin.semantics.synthetic import ObjectSpec, build_scene
from semkin.tasks.binding import SURFACE_GAP_M, NoRoom, Placed, free_spot, table_spot


def _by_shape(scene, shape: str, color: str):  # noqa: ANN001, ANN202
    return next(m for m in scene.marks if (m.shape, m.color) == (shape, color))


def test_the_centre_of_an_empty_target_and_room_beside_an_object_on_a_plate() -> None:
    scene = build_scene([ObjectSpec("plate", "white", (0.5, 0.0), (0.20, 0.14, 0.006)),
                         ObjectSpec("box", "red", (0.5, 0.0), (0.04, 0.04, 0.03), z_m=0.006),
                         ObjectSpec("box", "blue", (0.4, 0.2), (0.04, 0.04, 0.04))])
    plate, blue = _by_shape(scene, "plate", "white"), _by_shape(scene, "box", "blue")
    p = free_spot(scene, plate, blue)
    mine = rectangle(p[0], p[1], 0.0, 0.04 + 2 * SURFACE_GAP_M - 1e-3, 0.04 + 2 * SURFACE_GAP_M - 1e-3)
    assert penetration(mine, rectangle(0.5, 0.0, 0.0, 0.04, 0.04)) == 0.0
    assert abs(p[0] - 0.5) <= 0.10 and abs(p[1]) <= 0.07, "on the plate"
    assert np.hypot(p[0] - 0.5, p[1]) < 0.08, "the nearest such spot to the centre"
    empty = build_scene([ObjectSpec("plate", "white", (0.5, 0.0), (0.20, 0.14, 0.006)),
                         ObjectSpec("box", "blue", (0.4, 0.2), (0.04, 0.04, 0.04))])
    assert np.allclose(free_spot(empty, _by_shape(empty, "plate", "white"), _by_shape(empty, "box", "blue")),
                       [0.5, 0.0], atol=1e-6)


def test_a_box_top_holds_one_cube_and_then_has_no_room() -> None:
    scene = build_scene([ObjectSpec("box", "green", (0.5, 0.0), (0.06, 0.06, 0.03)),
                         ObjectSpec("box", "red", (0.4, 0.15), (0.04, 0.04, 0.04))])
    top, red = _by_shape(scene, "box", "green"), _by_shape(scene, "box", "red")
    first = free_spot(scene, top, red)
    assert np.allclose(first, [0.5, 0.0], atol=1e-6)
    planned = {99: Placed(first, 0.04, top.id)}
    with pytest.raises(NoRoom, match=f"no room on mark {top.id} \\(green box\\) for the red box"):
        free_spot(scene, top, red, planned=planned)


def test_the_table_spot_nearest_a_point_and_none_within_the_tolerance() -> None:
    scene = build_scene([ObjectSpec("plate", "white", (0.5, 0.0), (0.08, 0.06, 0.006)),
                         ObjectSpec("box", "red", (0.4, 0.15), (0.04, 0.04, 0.04))])
    red = _by_shape(scene, "box", "red")
    p = table_spot(scene, np.array([0.5, 0.0]), red)
    assert 0.05 < np.hypot(p[0] - 0.5, p[1]) <= 0.08 + 1e-9, "beside the plate, within the tolerance"
    assert np.allclose(table_spot(scene, np.array([0.45, -0.2]), red), [0.45, -0.2]), "a free point is taken as it is"
    with pytest.raises(NoRoom, match="within 2 cm"):
        table_spot(scene, np.array([0.5, 0.0]), red, tolerance_m=0.02)


def test_a_target_that_takes_more_objects_is_packed_from_a_corner() -> None:
    # containers, seed 500: the block put at the centre of a small tray left no room for the peg.
    from semkin.library import load_library
    from semkin.tasks.binding import BindingError
    from semkin.tasks.interpreter import BoundStep, interpret

    scene = build_scene([ObjectSpec("tray", "white", (0.45, -0.05), (0.104, 0.089, 0.0415), yaw=0.3),
                         ObjectSpec("box", "red", (0.36, -0.20), (0.05, 0.027, 0.026)),
                         ObjectSpec("peg", "pink", (0.38, 0.24), (0.017, 0.017, 0.037))])
    tray, block, peg = scene.marks
    with pytest.raises(NoRoom):  # one at a time, each nearest the centre: no room for the second
        free_spot(scene, tray, peg, planned={block.id: Placed(free_spot(scene, tray, block), 0.05, tray.id)})
    steps = [BoundStep(1, "pick_and_place", {"pick_frame": block.id, "place_frame": tray.id}),
             BoundStep(2, "pick_and_place", {"pick_frame": peg.id, "place_frame": tray.id})]
    planned: dict = {}
    try:
        interpret(steps, scene, load_library(), planned=planned)
    except BindingError as e:
        pytest.fail(f"both should fit when the first is put in a corner: {e}")
    a, b = planned[block.id].xy, planned[peg.id].xy
    assert np.hypot(*(a - b)) > (0.05 + 0.017) / 2, "side by side, not on top of each other"
    # The last (or only) object still goes to the centre.
    assert np.allclose(free_spot(scene, tray, block), tray.position[:2], atol=1e-6)
