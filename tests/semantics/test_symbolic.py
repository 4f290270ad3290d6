"""The symbolic world: effects of each primitive, goals that reject unasked-for steps."""

from __future__ import annotations

import pytest

from semkin.library import AtHome, FilledHoles, InOrder, PlacedOn, Pressed, Pushed
from semkin.semantics import Step, SymbolicError, SymbolicWorld, TaskInstance, check_goal
from tests.semantics.scenes import demo_scene

SCENE = demo_scene(filled=[(0, 0)])
W = SymbolicWorld.from_scene(SCENE)
HOLE_00 = next(m.id for m in SCENE.marks if m.shape == "hole" and m.index == (0, 0))
HOLE_01 = next(m.id for m in SCENE.marks if m.shape == "hole" and m.index == (0, 1))
IN_HOLE = next(i for i, s in W.support.items() if s == HOLE_00)
LOOSE = W.loose_pegs()


def plan(*steps) -> TaskInstance:
    return TaskInstance(steps=[Step.model_validate(s) for s in steps])


def test_pegs_standing_in_filled_holes_are_not_loose():
    assert IN_HOLE not in LOOSE and len(LOOSE) == 6


def test_effects():
    after = W.apply(plan({"primitive": "home"}, {"primitive": "button_press", "press": 1},
                         {"primitive": "pick_and_place", "pick_frame": 2, "place_frame": 3},
                         {"primitive": "pick_and_place", "pick_frame": LOOSE[0], "place_frame": HOLE_01},
                         {"primitive": "pick_and_place", "pick_frame": IN_HOLE, "place_frame": 3},
                         {"primitive": "push", "object": 3, "direction": "left", "distance": 0.1}))
    assert after.presses == {1: 1} and not after.at_home
    assert after.support[2] == 3 and after.objects[HOLE_01].filled
    assert not after.objects[HOLE_00].filled  # its peg was taken out
    assert after.objects[3].position[1] == pytest.approx(W.objects[3].position[1] + 0.1)
    assert W.presses == {} and W.objects[HOLE_00].filled  # apply() copies


@pytest.mark.parametrize("step,why", [
    ({"primitive": "button_press", "press": 2}, "not a button"),
    ({"primitive": "pick_and_place", "pick_frame": 2, "place_frame": HOLE_01}, "only pegs go into holes"),
    ({"primitive": "pick_and_place", "pick_frame": LOOSE[0], "place_frame": HOLE_00}, "already filled"),
    ({"primitive": "pick_and_place", "pick_frame": 3, "place_frame": 3}, "on itself"),
    ({"primitive": "push", "object": 99, "direction": "left", "distance": 0.1}, "no mark 99"),
])
def test_impossible_steps_raise(step, why):
    with pytest.raises(SymbolicError, match=why):
        W.apply(plan(step))


def test_goals_check_order_and_reject_extra_steps():
    goal = InOrder((AtHome(), Pressed(1), PlacedOn(2, 3), AtHome()))
    good = W.apply(plan({"primitive": "home"}, {"primitive": "button_press", "press": 1},
                        {"primitive": "pick_and_place", "pick_frame": 2, "place_frame": 3}, {"primitive": "home"}))
    assert check_goal(goal, W, good) is None
    swapped = W.apply(plan({"primitive": "home"}, {"primitive": "pick_and_place", "pick_frame": 2, "place_frame": 3},
                           {"primitive": "button_press", "press": 1}, {"primitive": "home"}))
    assert "expected 1 press" in check_goal(goal, W, swapped)
    extra = W.apply(plan({"primitive": "button_press", "press": 1}, {"primitive": "button_press", "press": 1}))
    assert "got 2" in check_goal(Pressed(1), W, extra)
    pushed = W.apply(plan({"primitive": "push", "object": 2, "direction": "left", "distance": 0.05},
                          {"primitive": "home"}))
    assert "was not asked for" in check_goal(Pushed(2, "left", 0.05), W, pushed)
    assert "expected pushing" in check_goal(Pushed(2, "right", 0.05), W, pushed)
    filled = W.apply(plan({"primitive": "pick_and_place", "pick_frame": LOOSE[0], "place_frame": HOLE_01}))
    assert check_goal(FilledHoles(frozenset({HOLE_01})), W, filled) is None
    two = frozenset({HOLE_01, HOLE_01 + 1})
    assert "still empty" in check_goal(FilledHoles(two), W, filled)
