"""The pegboard language in general form (issue 13 item 2): each rule with phrasings written for
these tests (none from the command corpus), on grids 2x2..8x8 and rings of 6..16 holes, and the
refusals that must stay refusals."""

from __future__ import annotations

import pytest

from semkin.semantics import RulesRouter, SymbolicWorld
from semkin.semantics.rules.router import normalise
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene
from tests.semantics.test_rules_clock import circle, route_ok

ROUTER = RulesRouter()


def grid(rows: int = 5, cols: int = 5, filled=(), pegs: int = 10):
    objs = [O("board", "brown", (0.60, -0.05), (), layout={"type": "grid", "rows": rows, "cols": cols, "pitch": 0.04},
              filled=list(filled))]
    objs += [O("peg", "yellow", (0.32 + 0.03 * i, -0.36), (0.015, 0.015, 0.04)) for i in range(pegs)]
    return build_scene(objs)


def refused(scene, command: str, status: str, words: str = "") -> None:
    inst = ROUTER.route(command, scene)
    assert inst.status == status, (command, inst)
    assert words in inst.reason, (command, inst.reason)


G5 = grid(filled=((2, 2),))  # 5x5, the centre filled
G46 = grid(4, 6, filled=((0, 0), (2, 3)))
C12 = circle(12, filled=(3,), pegs=6)


# --- clause forms: the region said before or around the action ----------------------------------------
@pytest.mark.parametrize("command", [
    "Every corner hole needs a peg.",
    "The corners should all get pegs",
    "Make sure each of the four corners has a peg.",
    "Corners: fill them.",
    "corner holes, all pegs",
])
def test_predicates_and_topics(command):
    route_ok(G5, command, ((0, 0), (0, 4), (4, 0), (4, 4)))


@pytest.mark.parametrize("command, expected", [
    ("In the bottom row, fill every other hole starting from the right end.", ((4, 0), (4, 2), (4, 4))),
    ("bottom row: every second hole from the right", ((4, 0), (4, 2), (4, 4))),
    ("Fill the bottom row's columns two and four.", ((4, 1), (4, 3))),
    ("find the second column and fill it", ((0, 1), (1, 1), (2, 1), (3, 1), (4, 1))),
])
def test_a_scope_or_a_topic_first(command, expected):
    route_ok(G5, command, expected)


def test_a_board_named_first_or_by_a_possessive():
    two = build_scene([
        O("board", "brown", (0.55, 0.12), (), layout={"type": "grid", "rows": 3, "cols": 3, "pitch": 0.04}),
        O("board", "white", (0.60, -0.15), (), layout={"type": "circle", "holes": 8, "radius": 0.07}),
        *[O("peg", "red", (0.32 + 0.03 * i, -0.38), (0.015, 0.015, 0.04)) for i in range(6)]])
    route_ok(two, "The square board: its bottom row, please fill it.", ((2, 0), (2, 1), (2, 2)))
    route_ok(two, "On the round one put pegs at 3 and 9 o'clock.", (2, 6))
    route_ok(two, "Put a peg in the ring's 6 o'clock hole and its 12 o'clock hole.", (4, 0))
    route_ok(two, "round board: two holes counterclockwise from 3 o'clock", (2, 1))


def test_the_pegs_named_first_and_shapes():
    route_ok(grid(2, 2, filled=((0, 1),)), "Use the spare pegs to fill the whole board.", ((0, 0), (1, 0), (1, 1)))
    route_ok(G5, "Form a plus with the pegs around the middle.", ((1, 2), (2, 1), (2, 3), (3, 2)))
    route_ok(grid(3, 3), "make an X across the board", ((0, 0), (0, 2), (1, 1), (2, 0), (2, 2)))
    route_ok(G5, "surround the peg that is sitting in the board with pegs", ((1, 2), (2, 1), (2, 3), (3, 2)))


# --- rows and columns -------------------------------------------------------------------------------
@pytest.mark.parametrize("command, expected", [
    ("fill row two", [(1, c) for c in range(6)]),
    ("Fill the second line from the top.", [(1, c) for c in range(6)]),
    ("put pegs in the row closest to the robot", [(3, c) for c in range(6)]),
    ("fill the far row", [(0, c) for c in range(1, 6)]),
    ("the third column from the right should get pegs", [(0, 3), (1, 3), (3, 3)]),
    ("fill columns 2 and 5", [(r, c) for c in (1, 4) for r in range(4)]),  # a list: in the order said
])
def test_rows_and_columns_by_name_or_number(command, expected):
    route_ok(G46, command, expected)


@pytest.mark.parametrize("command, expected", [
    ("fill the second hole of the top row", ((0, 1),)),
    ("fill the 2nd and 4th holes in the bottom row", ((3, 1), (3, 3))),
    ("fill the first and last holes of row 2", ((1, 0), (1, 5))),
    ("fill the second hole from the right in the bottom row", ((3, 4),)),
    ("fill the third hole of the left column", ((2, 0),)),
])
def test_the_nth_hole_of_a_line(command, expected):
    route_ok(G46, command, expected)


@pytest.mark.parametrize("command, expected", [
    ("Fill the row with the peg in it.", ((2, 0), (2, 1), (2, 3), (2, 4))),
    ("fill the column containing the peg", ((0, 2), (1, 2), (3, 2), (4, 2))),
])
def test_lines_by_what_they_hold(command, expected):
    route_ok(G5, command, expected)


def test_the_row_through_a_named_peg():
    route_ok(G46, "fill the row that has a peg in its fourth column", ((2, 0), (2, 1), (2, 2), (2, 4), (2, 5)))


@pytest.mark.parametrize("command, expected", [
    ("fill the top row from right to left", ((0, 5), (0, 4), (0, 3), (0, 2), (0, 1))),
    ("fill the left column from the bottom up", ((3, 0), (2, 0), (1, 0))),
])
def test_line_directions_keep_their_order(command, expected):
    route_ok(G46, command, expected)


# --- diagonals, halves, corners, border, centre ---------------------------------------------------------
@pytest.mark.parametrize("command", [
    "Fill the falling diagonal.",
    "fill the top-left/bottom-right diagonal",
    "fill the diagonal running from the bottom right to the top left",
    "put pegs along the line from the top left corner to the bottom right corner",
])
def test_the_main_diagonal_by_its_ends(command):
    route_ok(G5, command, ((0, 0), (1, 1), (3, 3), (4, 4)))


@pytest.mark.parametrize("command", [
    "peg the diagonal that passes through the bottom-left corner",
    "fill the rising diagonal",
    "the top right to bottom left diagonal needs pegs",
])
def test_the_other_diagonal_by_its_ends(command):
    route_ok(G5, command, ((0, 4), (1, 3), (3, 1), (4, 0)))


def test_both_diagonals_and_a_line_between_corners():
    route_ok(grid(4, 4), "Fill every hole on either diagonal.", ((0, 0), (0, 3), (1, 1), (1, 2), (2, 1), (2, 2), (3, 0), (3, 3)))
    route_ok(G46, "fill the line from the bottom left to the bottom right corner", ((3, c) for c in range(6)))


@pytest.mark.parametrize("command, expected", [
    ("both top holes should get pegs", ((0, 0), (0, 1))),
    ("fill the holes on the left", ((0, 0), (1, 0))),
    ("the right-hand holes need pegs", ((0, 1),)),
])
def test_side_holes_on_a_small_board(command, expected):
    route_ok(grid(2, 2, filled=((1, 1),)), command, expected)


@pytest.mark.parametrize("command", [
    "fill the holes that share a side with the centre hole",
    "the holes surrounding the pegged one need pegs",
    "fill the four holes that touch the middle one",
])
def test_the_centre_s_neighbours(command):
    route_ok(G5, command, ((1, 2), (2, 1), (2, 3), (3, 2)))


def test_every_other_hole_along_a_line_from_its_end():
    route_ok(G46, "fill every other hole in the second row, starting from the left end", ((1, 0), (1, 2), (1, 4)))
    route_ok(G46, "fill alternate holes of the third column from the top", ((0, 2), (2, 2)))
    route_ok(grid(3, 3), "fill the board in a checkerboard pattern starting at the top-left corner",
             ((0, 0), (0, 2), (1, 1), (2, 0), (2, 2)))


# --- rings: hours, starts at a hole, arcs ---------------------------------------------------------------
@pytest.mark.parametrize("command, expected", [
    ("starting with the 6 o'clock hole, fill three holes clockwise", (6, 7, 8)),
    ("fill the leftmost hole and the next two counterclockwise", (9, 8, 7)),
    ("put pegs in two holes clockwise after the top hole", (1, 2)),
    ("three holes anticlockwise of the filled one", (2, 1, 0)),
    ("four pegs clockwise, the first at 7 o'clock", (7, 8, 9, 10)),
    ("fill the 12 o'clock hole and the three after it", (0, 1, 2, 4)),
    ("fill the holes from 1 o'clock onwards, clockwise, three of them", (1, 2, 4)),
    ("fill three holes clockwise from 3 o'clock, excluding that one", (4, 5, 6)),
])
def test_n_holes_from_an_hour_or_a_hole(command, expected):
    route_ok(C12, command, expected)


@pytest.mark.parametrize("holes, command, expected", [
    (12, "fill the holes between 3 and 6 o'clock", (4, 5)),
    (12, "fill the holes between 9 and 3 o'clock at the top", (0, 1, 2, 10, 11)),
    (16, "fill the holes between 12 and 6 o'clock on the left", (9, 10, 11, 12, 13, 14, 15)),
])
def test_arcs_between_two_hours(holes, command, expected):
    route_ok(circle(holes, pegs=8), command, expected)


def test_every_other_hole_of_a_ring_from_its_start():
    route_ok(circle(8, pegs=8), "fill every other hole starting from the 3 o'clock hole", (2, 4, 6, 0))
    route_ok(circle(7, pegs=8), "fill every other hole", (0, 2, 4))  # an odd ring stops before hole 0's neighbour


def test_hours_on_a_turned_ring():
    # a 6-hole ring turned 17 deg counterclockwise: hole 1 (43 deg) is nearest 2 o'clock, hole 2 (103 deg) nearest 3
    c = circle(6, pegs=6, yaw=0.3)
    route_ok(c, "fill the 2 o'clock hole", (1,))
    route_ok(c, "put a peg in the hole at three o'clock", (2,))


def test_numbers_words_and_typos():
    route_ok(C12, "fill for holse clockwise from the 9 o'clock hole".replace("for", "four"), (9, 10, 11, 0))
    route_ok(G5, "fill the forth row from the top", ((3, c) for c in range(5)))


# --- refusals that must stay refusals ----------------------------------------------------------------
@pytest.mark.parametrize("scene, command, status, words", [
    (C12, "fill hole 20", "infeasible", "does not exist"),
    (G46, "fill column seven", "infeasible", "does not exist"),
    (C12, "fill seven holes clockwise from 12 o'clock", "infeasible", "loose pegs"),
    (G5, "fill the middle line", "clarify", "row or a column"),
    (G5, "make a cross", "clarify", "plus"),
    (G5, "fill the left-hand holes", "clarify", "left half"),
    (G5, "fill both holes in the top row", "clarify", "both"),
    (G5, "fill the diagonal from the top left to the top right", "infeasible", "not the two ends"),
    (G46, "fill the diagonal", "infeasible", "not square"),
    (G46, "fill the centre", "clarify", "no single centre"),
    (G46, "fill the column that has a peg in it", "clarify", "which"),
    (G46, "fill the holes next to the filled hole in the top row", "clarify", "or the holes there"),
    (G46, "fill every other hole in the second row", "clarify", "which end"),
    (C12, "fill the holes between 9 and 3 o'clock", "clarify", "which side"),
    (circle(6), "fill the 1 o'clock hole", "clarify", "half way"),
    (circle(12), "fill two holes clockwise from the filled one", "infeasible", "no filled hole"),
    (circle(12, filled=(0, 6)), "fill two holes clockwise from the peg", "clarify", "start from which"),
    (G5, "fill three holes clockwise from the filled one", "infeasible", "circular board"),
    (G5, "fill the ring from left to right", "infeasible", "no such board"),
    (G5, "whichever row is emptiest, fill it", "clarify", "which"),
])
def test_refusals(scene, command, status, words):
    refused(scene, command, status, words)


@pytest.mark.parametrize("command", [
    "Put the red cube in the bowl, then press the button.",
    "Pick up the blue cube and put it on the plate; afterwards push it 5 cm left.",
    "After that, put the cube in the tray.",
    "The blue cube: put it in the tray.",
])
def test_forms_leave_other_commands_alone(command):
    from semkin.semantics.rules.pegboard_forms import rewrite

    text = " ".join(command.lower().split())
    assert rewrite(text) == text
    assert "fill" not in normalise(command)


# --- more of the board: quadrants, middle lines, lines from the end, one step from a hole -----------------
G44 = grid(4, 4, filled=((1, 1),))


@pytest.mark.parametrize("command, expected", [
    ("fill the top-left quadrant", ((0, 0), (0, 1), (1, 0))),
    ("fill the bottom right quarter of the board", ((2, 2), (2, 3), (3, 2), (3, 3))),
    ("fill the middle two columns", ((0, 1), (0, 2), (1, 2), (2, 1), (2, 2), (3, 1), (3, 2))),
    ("fill the penultimate column", ((0, 2), (1, 2), (2, 2), (3, 2))),
    ("fill the second-to-last row", ((2, 0), (2, 1), (2, 2), (2, 3))),
    ("fill the final row", ((3, 0), (3, 1), (3, 2), (3, 3))),
])
def test_quadrants_middle_lines_and_lines_from_the_end(command, expected):
    route_ok(G44, command, expected)


@pytest.mark.parametrize("command, expected", [
    ("fill the hole to the left of the filled one", ((1, 0),)),
    ("fill the hole just above the peg", ((0, 1),)),
    ("fill the holes on either side of the peg", ((1, 0), (1, 2))),
])
def test_one_step_from_a_hole(command, expected):
    route_ok(G44, command, expected)


def test_a_hole_and_its_neighbours():
    route_ok(grid(5, 5), "fill the centre and its neighbours", ((2, 2), (1, 2), (2, 1), (2, 3), (3, 2)))
    route_ok(G5, "fill the centre hole and the four around it", ((1, 2), (2, 1), (2, 3), (3, 2)))
    route_ok(C12, "fill the holes either side of the filled one", (2, 4))
    route_ok(C12, "fill the hole just clockwise of the filled one", (4,))


@pytest.mark.parametrize("scene, command, status, words", [
    (G44, "fill the holes above the peg", "clarify", "every hole above"),
    (G44, "fill the middle three rows", "clarify", "no middle 3"),
    (C12, "fill the hole above the filled one", "clarify", "clockwise"),
    (G44, "fill the centre and its neighbours", "clarify", "no single centre"),
])
def test_more_refusals(scene, command, status, words):
    refused(scene, command, status, words)


G33 = grid(3, 3, filled=((0, 0),), pegs=9)


@pytest.mark.parametrize("command, expected", [
    ("fill the last two holes", ((2, 1), (2, 2))),
    ("fill the last empty hole of the top row", ((0, 2),)),
    ("fill the hole in the middle of the top row", ((0, 1),)),
    ("fill the middle hole of the left column", ((1, 0),)),
    ("fill 3 holes around the edge clockwise from the top left corner", ((0, 1), (0, 2), (1, 2))),
    ("fill the border going counterclockwise from the top-right", ((0, 2), (0, 1), (1, 0), (2, 0), (2, 1), (2, 2), (1, 2))),
])
def test_the_last_holes_a_line_s_middle_and_round_the_border(command, expected):
    route_ok(G33, command, expected)


@pytest.mark.parametrize("scene, command, status, words", [
    (grid(4, 4), "fill the middle hole of the top row", "clarify", "no single middle"),
    (G33, "fill three holes clockwise from the filled one", "infeasible", "round its border"),
])
def test_refusals_of_lines_and_orders(scene, command, status, words):
    refused(scene, command, status, words)


@pytest.mark.parametrize("command, expected", [
    ("put pins in the slots of the top row", ((0, 1), (0, 2), (0, 3))),
    ("stick pegs into every spot in the bottom row", ((3, 0), (3, 1), (3, 2), (3, 3))),
    ("fill the top row of the plate with holes", ((0, 1), (0, 2), (0, 3))),
    ("fill row no. 2", ((1, 0), (1, 1), (1, 2), (1, 3))),
    ("fill row three's holes", ((2, 0), (2, 1), (2, 2), (2, 3))),
])
def test_synonyms_and_numbering(command, expected):
    route_ok(grid(4, 4, filled=((0, 0),)), command, expected)


@pytest.mark.parametrize("command, expected", [
    ("fill the bottom corners", ((3, 0), (3, 3))),
    ("fill the corner holes on the right", ((0, 3), (3, 3))),
    ("fill the two left corners", ((3, 0),)),
])
def test_corners_of_one_side(command, expected):
    route_ok(grid(4, 4, filled=((0, 0),)), command, expected)


def test_starts_named_by_a_side_or_a_peg_at_an_hour():
    c = circle(16, filled=(0, 4, 8), pegs=6)
    route_ok(c, "fill three holes counter clockwise starting at the bottom", (7, 6, 5))
    route_ok(c, "fill the next two slots clockwise after the peg at 6 o'clock", (9, 10))


def test_put_back_keeps_its_spot():
    assert "same spot" in normalise("put the peg back in the same spot")


def test_an_indefinite_peg_to_pick_is_a_loose_one():
    # "take a blue peg": a loose one, never one pulled out of its hole (that would empty the hole)
    scene = grid(2, 2, filled=((0, 1),), pegs=2)
    for command in ("Take a peg and stick it in the top-left hole.", "grab any peg and put it in the bottom right hole"):
        inst = ROUTER.route(command, scene)
        assert inst.status == "ok", inst
        loose = set(SymbolicWorld.from_scene(scene).loose_pegs())
        assert len(loose) == 2 and all(s.slots["pick_frame"] in loose for s in inst.steps), inst
