"""A colour relation in a noun phrase: "the X (that has / with / of) the same colour as Y", "a
different colour from Y", and its paraphrases ("whose colour is Y's", "that matches Y's colour",
"coloured like Y", "that is Y's colour")."""

from __future__ import annotations

import pytest

from semkin.library import PlacedOn
from semkin.semantics.rules.refs import parse_np
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene
from tests.semantics.test_language import check, refused

SCENE = build_scene([
    O("button", "green", (0.40, 0.25), (0.05, 0.05, 0.03)),  # 1
    O("box", "green", (0.50, 0.20), (0.04, 0.04, 0.04)),  # 2
    O("box", "blue", (0.50, 0.00), (0.04, 0.04, 0.04)),  # 3
    O("tray", "black", (0.70, -0.20), (0.20, 0.14, 0.05)),  # 4
])


@pytest.mark.parametrize("phrase", [
    "the cube that has the same colour as the button", "the cube with the same color as the button",
    "the cube of the same colour as the button", "the cube that's the same colour as the button",
    "the cube whose colour is the same as the button's", "the cube that matches the button's colour",
    "the cube coloured like the button", "the cube that is the button's colour",
])
def test_same_colour_as_a_landmark(phrase):
    np_ = parse_np(phrase)
    assert np_.noun == "cube" and np_.same_color is not None and np_.same_color[1] == 1
    inst = check(SCENE, f"put {phrase} in the tray", PlacedOn(2, 4))
    assert "the same colour as" in inst.reasoning


def test_a_different_colour_and_none_fitting():
    check(SCENE, "put the cube of a different colour from the button in the tray", PlacedOn(3, 4))
    refused(SCENE, "put the tray with the same colour as the button in the cube", "infeasible")
