"""The built-in router's place_at phrases: corners, edges and the centre of the table, offsets from
a mark, between two marks; pegboard corners stay pegboard regions."""

from __future__ import annotations

import pytest

from semkin.semantics import RulesRouter
from tests.semantics.scenes import demo_scene, tabletop_scene

ROUTER = RulesRouter()
TABLE = tabletop_scene()
BLUE_CUBE, BALL, PLATE, BOWL, TRAY = 5, 6, 9, 10, 11


@pytest.mark.parametrize("command,obj,position", [
    ("put the blue cube in the top left corner", BLUE_CUBE, "forward_left"),
    ("pick up the ball, then put it in the bottom-right corner of the workspace", BALL, "back_right"),
    ("move the ball to the centre of the table", BALL, "centre"),
    ("put the blue cube on the far edge of the table", BLUE_CUBE, "forward"),
    ("place the ball 10 cm to the left of the bowl", BALL, f"left 0.1 of {BOWL}"),
    ("move the blue cube 5 cm forward left of the plate", BLUE_CUBE, f"forward_left 0.05 of {PLATE}"),
    ("put the blue cube between the bowl and the tray", BLUE_CUBE, f"between {BOWL} {TRAY}"),
])
def test_place_at_phrases(command: str, obj: int, position: str) -> None:
    inst = ROUTER.route(command, TABLE)
    assert inst.status == "ok", inst.reason
    assert [(s.primitive, dict(s.slots)) for s in inst.steps] == [("place_at", {"object": obj, "position": position})]


def test_placements_onto_objects_and_pushes_are_unchanged() -> None:
    assert [s.primitive for s in ROUTER.route("put the ball in the bowl", TABLE).steps] == ["pick_and_place"]
    assert [s.primitive for s in ROUTER.route("move the blue cube to the left by five cm", TABLE).steps] == ["push"]


def test_a_corner_with_a_pegboard_in_view_is_the_boards() -> None:
    scene = demo_scene(pegs=4)
    inst = ROUTER.route("put a peg in the top left corner", scene)
    assert all(s.primitive == "pick_and_place" for s in inst.steps), inst.to_yaml()
    inst = ROUTER.route("put a peg in the top left corner of the table", scene)
    assert [s.primitive for s in inst.steps] == ["place_at"], inst.to_yaml()
