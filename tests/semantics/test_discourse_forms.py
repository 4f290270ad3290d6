"""Discourse forms read generally: a fronted topic ("X: put it in Y", "X: push right 5 cm"), "one"
after an indefinite ("a peg in A, then one in B" is a second peg), "them both"."""

from __future__ import annotations

import pytest

from semkin.library import AllOf, FilledHoles, InOrder, PlacedOn, Pressed, Pushed
from semkin.semantics.rules.router import normalise
from tests.semantics.test_language import (
    BLUE_CUBE,
    BOWL,
    DEMO,
    GREEN_BTN,
    PEN,
    RED_BTN,
    SMALL_RED,
    TABLE,
    TRAY,
    check,
    holes,
)


@pytest.mark.parametrize("command, goal", [
    ("The blue cube: put it in the tray. Afterwards, press the red button.",
     InOrder((PlacedOn(BLUE_CUBE, TRAY), Pressed(RED_BTN)))),
    ("Green button: press it twice.", Pressed(GREEN_BTN, 2)),
    ("The blue pen: push it 5 cm to the left.", Pushed(PEN, "left", 0.05)),
    ("Pick the small red cube and the blue cube and put them both in the bowl.",
     AllOf((PlacedOn(SMALL_RED, BOWL), PlacedOn(BLUE_CUBE, BOWL)))),
])
def test_fronted_topics_and_them_both(command, goal):
    check(TABLE, command, goal)


@pytest.mark.parametrize("text", ["Corners: red top left, blue top right"])
def test_a_colon_without_a_verb_and_pronoun_is_left_alone(text):
    assert ":" in normalise(text)


def test_a_board_named_first_is_the_region_s_board():
    # A pegboard topic ("the square board: ...") is the board of the region after it (rules/pegboard_forms.py).
    assert normalise("the square board: fill its middle row") == "fill the middle row of the square board"


def test_one_after_an_indefinite_is_another_of_its_kind():
    assert "then a peg in" in normalise("Put a peg in the top left corner, then one in the bottom right corner.")
    assert "that one" in normalise("Pick the red cube and put that one in the bowl.")
    check(DEMO, "Put a peg in the top left corner hole, then one in the bottom right corner hole.",
          FilledHoles(holes(DEMO, lambda r, c: (r, c) in ((0, 0), (4, 4)))))


@pytest.mark.parametrize("command, goal", [
    ("Push the green button three times.", Pressed(GREEN_BTN, 3)),
    ("Give the red button two presses.", Pressed(RED_BTN, 2)),
    ("Give the green button a single press.", Pressed(GREEN_BTN)),
    ("Give the blue cube a push to the left, 5 cm.", Pushed(BLUE_CUBE, "left", 0.05)),
])
def test_pushing_a_button_counts_presses_and_give_a_press(command, goal):
    check(TABLE, command, goal)
