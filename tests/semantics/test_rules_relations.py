"""Pegboard relations read generally: the hole opposite another, an order that starts at the filled
hole, a fronted start ("Starting at X, fill ..."), o'clock lists in words, sides and semicircles as
halves, "lowest" / "highest" hole."""

from __future__ import annotations

import pytest

from semkin.semantics import RulesRouter
from tests.semantics.test_rules_clock import circle, grid, indices, route_ok

ROUTER = RulesRouter()


@pytest.mark.parametrize("command", [
    "fill the hole opposite the filled one",
    "put a peg in the hole across from the one with a peg",
    "fill the hole diametrically opposite the one that already has a peg",
    "peg the hole on the other side of the ring from the filled one",
    "put one peg in the hole facing the filled hole across the ring",
])
def test_opposite_on_a_circle(command):
    route_ok(circle(filled=(3,)), command, (9,))


def test_opposite_on_a_grid_mirrors_through_the_centre():
    route_ok(grid(filled=((0, 1),)), "fill the hole opposite the filled one", ((4, 3),))


@pytest.mark.parametrize("scene, status", [
    (circle(holes=11, filled=(0,)), "infeasible"),  # no hole is exactly opposite on an odd circle
    (circle(filled=(0, 4)), "clarify"),  # two filled holes: opposite which?
    (circle(filled=()), "infeasible"),  # nothing to be opposite
])
def test_opposite_refusals(scene, status):
    assert ROUTER.route("fill the hole opposite the filled one", scene).status == status


@pytest.mark.parametrize("command, expected", [
    ("fill three holes clockwise starting from the filled one", (6, 7, 8)),
    ("fill the next two holes clockwise from the filled hole", (6, 7)),
    ("put pegs in the two holes that follow the filled one counterclockwise", (4, 3)),
    ("Starting at the filled hole, fill 2 holes clockwise.", (6, 7)),
    ("Counterclockwise from 3 o'clock: fill two holes.", (3, 2)),
    ("Beginning at 9 o'clock, fill three holes clockwise.", (9, 10, 11)),
])
def test_orders_that_start_at_a_hole(command, expected):
    route_ok(circle(filled=(5,)), command, expected)


def test_start_at_the_filled_hole_needs_one_filled_hole_on_a_circle():
    assert ROUTER.route("fill three holes clockwise from the filled one", circle(filled=(0, 4))).status == "clarify"
    assert ROUTER.route("fill three holes clockwise from the filled one", grid()).status == "infeasible"


@pytest.mark.parametrize("command, expected", [
    ("fill the holes at one, five and seven o'clock", (1, 5, 7)),
    ("fill the holes at 2, 4, 8 o'clock", (2, 4, 8)),
    ("fill the holes at two and ten o'clock", (2, 10)),
])
def test_oclock_lists_in_words_and_commas(command, expected):
    route_ok(circle(), command, expected)


@pytest.mark.parametrize("side", ["left", "right"])
@pytest.mark.parametrize("phrase", ["the {s}-hand side of the ring", "the {s} semicircle of holes",
                                    "the half of the ring that's on the {s} in the picture"])
def test_sides_and_semicircles_are_halves(side, phrase):
    scene = circle()
    half = indices(scene, ROUTER.route(f"fill the {side} half", scene))
    assert half
    route_ok(scene, "fill " + phrase.format(s=side), half)


@pytest.mark.parametrize("word, same", [("lowest", "bottom"), ("highest", "top")])
def test_lowest_and_highest_hole(word, same):
    scene = circle()
    want = indices(scene, ROUTER.route(f"put a peg in the {same} hole", scene))
    route_ok(scene, f"put a peg in the {word} hole", want)


@pytest.mark.parametrize("command", [
    "fill the holes directly above, below, left and right of the centre hole",
    "fill the holes below, above, to the right and to the left of the centre hole",
    "put pegs in the four holes touching the centre hole (not the diagonals)",
    "fill the four neighbours of the centre hole",
])
def test_the_four_sides_are_the_4_neighbourhood(command):
    route_ok(grid(filled=()), command, ((1, 2), (2, 1), (2, 3), (3, 2)))
