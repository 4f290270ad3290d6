"""Condition forms read generally: yes/no questions turned into statements ("is the bowl gray?",
"is there a peg in X?"), counts with "N or more", "should there be", "the table has N X"."""

from __future__ import annotations

import pytest

from semkin.library import FilledHoles, PlacedOn, Pressed
from semkin.semantics.rules.conditions import declarative, parse_condition
from tests.semantics.test_language import (
    BLUE_CUBE,
    BOWL,
    DEMO,
    GREEN_BTN,
    RED_BTN,
    TABLE,
    TRAY,
    check,
    holes,
    refused,
)


@pytest.mark.parametrize("aux, rest, statement", [
    ("is", "there a purple cube on the table", "there is a purple cube on the table"),
    ("are", "there more than two blocks", "there are more than two blocks"),
    ("is", "the left bowl yellow", "the left bowl is yellow"),
    ("is", "the middle hole of the board empty", "the middle hole of the board is empty"),
    ("is", "the red button left of the green one", "the red button is left of the green one"),
    ("is", "the big red cube bigger than the blue cube", "the big red cube is bigger than the blue cube"),
])
def test_questions_become_statements(aux, rest, statement):
    assert declarative(aux, rest) == statement
    parse_condition(statement)  # and the statement is a condition the router reads


@pytest.mark.parametrize("command, goal", [
    ("Is the bowl gray? If so, put the blue cube in it. Otherwise put it in the tray.", PlacedOn(BLUE_CUBE, BOWL)),
    ("Is the bowl pink? If so, put the blue cube in it. Otherwise put the blue cube in the tray.", PlacedOn(BLUE_CUBE, TRAY)),
    ("Are there more than two cubes? Then press the red button. If not, press the green one.", Pressed(RED_BTN)),
    ("Is there a purple cube? If yes, put it in the tray. If no, press the green button.", Pressed(GREEN_BTN)),
    ("Press the red button twice if there are three or more cubes, otherwise press it once.", Pressed(RED_BTN, 2)),
    ("Should there be over five cubes on the table, press the red button; if not, press the green one.",
     Pressed(GREEN_BTN)),
    ("If the table has more than two cubes, press the red button, otherwise press the green one.", Pressed(RED_BTN)),
])
def test_condition_forms(command, goal):
    inst = check(TABLE, command, goal)
    assert "condition" in inst.reasoning


def test_there_is_a_peg_in_a_hole_is_a_hole_condition():
    cond = parse_condition("there is a peg in the centre hole")
    assert (cond.kind, cond.subject, cond.word) == ("hole", "the centre hole", "filled")
    assert parse_condition("there's no peg in the top left corner").word == "empty"
    check(DEMO, "Is there a peg in the centre hole? If yes, fill the four holes around it. If no, fill the centre.",
          FilledHoles(holes(DEMO, lambda r, c: abs(r - 2) + abs(c - 2) == 1)))


def test_a_question_that_is_no_condition_is_refused():
    refused(TABLE, "Is the moon full? If so, press the red button. Otherwise press the green one.", "infeasible")
