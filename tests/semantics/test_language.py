"""The built-in router on what people say (issue 13): per class, commands that must parse (checked by
applying the plan symbolically) and commands that must be refused; guards for the two wrong `ok`
answers the review found; a property test over random boards x 1-based line intents."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from semkin.bench.router_bench import random_scene
from semkin.library import AllOf, AtHome, FilledHoles, InOrder, PlacedOn, Pressed, Pushed
from semkin.semantics import RulesRouter, SymbolicWorld, reaches
from semkin.semantics.rules.lexicon import base_vocabulary, correct_typos
from semkin.semantics.synthetic import TopDownCamera
from tests.semantics.scenes import demo_scene, tabletop_scene

ROUTER = RulesRouter()
TABLE = tabletop_scene()
DEMO = demo_scene(filled=[(2, 2)], pegs=10)  # 5x5, centre filled
RED_BTN, GREEN_BTN, SMALL_RED, BIG_RED, BLUE_CUBE, BALL, PEN, PENCIL, PLATE, BOWL, TRAY, CAN = range(1, 13)


def holes(scene, pred):
    return frozenset(m.id for m in scene.marks if m.shape == "hole" and pred(*m.index))


def check(scene, command, goal):
    inst = ROUTER.route(command, scene)
    why = reaches(inst, goal, SymbolicWorld.from_scene(scene))
    assert why is None, f"{command!r}: {why}\n{inst.to_yaml()}"
    assert inst.reasoning, command
    return inst


def refused(scene, command, status, words=""):
    inst = ROUTER.route(command, scene)
    assert inst.status == status, f"{command!r}: {inst.status} {inst.reason} {inst.steps}"
    assert words in inst.reason, inst.reason
    return inst


# --- the review's two wrong oks ------------------------------------------------------------------------
@pytest.mark.parametrize("command", ["put a peg in each hole of the middle column", "a peg in every hole of the middle column",
                                     "Put a peg in each hole of the centre column, please."])
def test_each_hole_of_the_middle_column_fills_the_whole_column(command):
    check(DEMO, command, FilledHoles(holes(DEMO, lambda r, c: c == 2 and r != 2)))


@pytest.mark.parametrize("command", ["fill the holes adjacent to the one with a peg", "Fill the holes next to the one with a peg.",
                                     "put a peg in each hole adjacent to the filled one", "fill the holes next to the pegged one",
                                     "fill the holes around the hole that already has a peg"])
def test_adjacent_to_the_filled_hole_not_the_supply_of_pegs(command):
    check(DEMO, command, FilledHoles(holes(DEMO, lambda r, c: abs(r - 2) + abs(c - 2) == 1)))


# --- numbers as people count ----------------------------------------------------------------------------
@pytest.mark.parametrize("command,pred", [
    ("fill row 1", lambda r, c: r == 0), ("fill row five", lambda r, c: r == 4), ("Fill column 1.", lambda r, c: c == 0),
    ("fill column 3 please", lambda r, c: c == 2 and r != 2), ("put a peg in row 1, column 1", lambda r, c: (r, c) == (0, 0)),
    ("Place a peg into the hole at row 2, column 4.", lambda r, c: (r, c) == (1, 3)),
    ("put a peg in row 0 column 4", lambda r, c: (r, c) == (0, 4)),  # a 0 named: counted from 0
])
def test_row_and_column_numbers(command, pred):
    inst = check(DEMO, command, FilledHoles(holes(DEMO, pred)))
    assert "counted from" in inst.reasoning


@pytest.mark.parametrize("command,why", [("fill row 6", "row 6 does not exist"), ("fill column 0 and row 5", "row 5 does not exist"),
                                         ("put a peg in row 3, column 3", "already filled")])
def test_row_and_column_numbers_refused(command, why):
    refused(DEMO, command, "infeasible", why)


# --- basic, typos, synonyms -----------------------------------------------------------------------------
@pytest.mark.parametrize("command,obj,target", [
    ("Put the blue cueb in the tray.", BLUE_CUBE, TRAY), ("the green ball goes in the bowl", BALL, BOWL),
    ("blue cube -> tray", BLUE_CUBE, TRAY), ("I'd like the green ball in the bowl.", BALL, BOWL),
    ("green ball into the gray bowl", BALL, BOWL), ("put the blue cube in the trya", BLUE_CUBE, TRAY), ("Grab the blue cube and put it in the bin, thanks", BLUE_CUBE, TRAY),
])
def test_basic_surface(command, obj, target):
    check(TABLE, command, PlacedOn(obj, target))


def test_an_unknown_word_is_named_not_skipped():
    refused(TABLE, "put the blue cube in the tray quixotically", "infeasible", "quixotically")


def test_pro_noun_one_is_not_a_count():
    inst = refused(TABLE, "move the red one into the tray", "clarify")
    assert set(inst.candidates) == {SMALL_RED, BIG_RED}


def test_typos_within_one_edit_only_and_never_plain_words():
    vocab = base_vocabulary() | {"press", "put", "fill"}
    assert correct_typos("fill teh coners", vocab)[0] == "fill the corners"
    assert correct_typos("the grene buttn", vocab)[0] == "the green button"
    for plain in ("sort the cubes", "when it is taken", "the left-hand side", "put them together"):
        assert correct_typos(plain, vocab)[0] == plain


# --- repetition -----------------------------------------------------------------------------------------
def test_repetition():
    check(TABLE, "press the red button, and again", Pressed(RED_BTN, 2))
    check(TABLE, "Press the green button. Then press it again.", Pressed(GREEN_BTN, 2))
    check(TABLE, "press the red button two times", Pressed(RED_BTN, 2))
    check(TABLE, "Double-press the green button.", Pressed(GREEN_BTN, 2))
    push = {"object": BLUE_CUBE, "direction": "left", "distance": 0.03}
    for command in ("Push the blue cube left 3 cm, and again.", "push the blue cube left 3 cm twice",
                    "push the blue cube left 3 cm, then once more"):
        inst = ROUTER.route(command, TABLE)
        assert inst.status == "ok" and [s.slots for s in inst.steps] == [push, push], (command, inst.reason)
    check(TABLE, "push the blue cube left 3 cm", Pushed(BLUE_CUBE, "left", 0.03))
    refused(TABLE, "put the ball in the bowl, and again", "clarify", "repeat which part")


# --- quantified and apposition --------------------------------------------------------------------------
def test_apposition_selects_only_the_named_objects():
    inst = check(TABLE, "Put those two, the green ball and the blue cube, into the tray.",
                 AllOf((PlacedOn(BALL, TRAY), PlacedOn(BLUE_CUBE, TRAY))))
    assert len(inst.steps) == 2
    refused(TABLE, "put those three, the green ball and the blue cube, into the tray", "clarify", "announces 3")


def test_definite_count_that_does_not_match_is_a_clarify():
    refused(TABLE, "put the two cubes in the tray", "clarify")  # three cubes: which two?


# --- filters ---------------------------------------------------------------------------------------------
def test_relative_clauses():
    check(TABLE, "Put the cubes that are left of the blue cube into the tray.",
          AllOf((PlacedOn(SMALL_RED, TRAY), PlacedOn(BIG_RED, TRAY))))
    check(TABLE, "Take the cube that's farthest right and drop it in the bowl.", PlacedOn(BLUE_CUBE, BOWL))


# --- discourse --------------------------------------------------------------------------------------------
def test_discourse():
    check(TABLE, "Start by pressing the red button; after that, drop the ball into the bowl; end at the home position.",
          InOrder((Pressed(RED_BTN), PlacedOn(BALL, BOWL), AtHome())))
    check(TABLE, "Put the ball in the bowl. Once that's done, press the green button.",
          InOrder((PlacedOn(BALL, BOWL), Pressed(GREEN_BTN))))
    # "it" after a placement into a container: the object or the container? asked. With "as well" /
    # "too" the same destination is meant (the grammar reads it so: test_compose.test_the_same_place_as_before;
    # this test expected a clarify there before the grammar).
    refused(TABLE, "Put the ball in the bowl. Then put the blue cube in it.", "clarify")
    check(TABLE, "Put the ball in the bowl. Then put the blue cube in it as well.",
          InOrder((PlacedOn(BALL, BOWL), PlacedOn(BLUE_CUBE, BOWL))))


# --- conditionals (evaluated on the scene: the red button is left of the green one) ---------------------------
@pytest.mark.parametrize("command,goal", [
    ("If the red button is left of the green one, press it; otherwise press the green one.", Pressed(RED_BTN)),
    ("if the green button is to the left of the red button press green, else press red", Pressed(RED_BTN)),
    ("Is the red button left of the green one? Then press it. If not, press the green one.", Pressed(RED_BTN)),
    ("Press the green button if it's left of the red button, otherwise press the red one.", Pressed(RED_BTN)),
    ("Press the green button unless the red button is left of it, in which case press the red one.", Pressed(RED_BTN)),
    ("If there is a purple cube, put it in the tray; otherwise press the green button.", Pressed(GREEN_BTN)),
    ("If there is a blue cube, put it in the tray; otherwise press the green button.", PlacedOn(BLUE_CUBE, TRAY)),
    ("If the big red cube is bigger than the blue cube, put the blue cube on it; otherwise press the red button.",
     PlacedOn(BLUE_CUBE, BIG_RED)),
    ("If there are more than two cubes, press the red button twice, otherwise press it once.", Pressed(RED_BTN, 2)),
])
def test_conditionals(command, goal):
    inst = check(TABLE, command, goal)
    assert "condition" in inst.reasoning


def test_conditional_on_a_hole():
    check(DEMO, "If the centre hole already has a peg, fill the four holes around it; otherwise fill the centre.",
          FilledHoles(holes(DEMO, lambda r, c: abs(r - 2) + abs(c - 2) == 1)))
    check(DEMO, "if the top left corner hole is empty, put a peg in it, else fill the bottom row",
          FilledHoles(holes(DEMO, lambda r, c: (r, c) == (0, 0))))


def test_conditionals_refused():
    refused(TABLE, "If the red cube is left of the bowl, put it in the tray.", "clarify")  # two red cubes
    refused(TABLE, "If the green button is left of the red one, press it.", "clarify", "does not hold")
    refused(TABLE, "if the moon is full press the red button", "infeasible")


def test_not_enough_pegs_for_every_free_hole():
    refused(DEMO, "Put a peg in every hole that is still free.", "infeasible", "only 10 loose pegs")


# --- pegboard language -----------------------------------------------------------------------------------
@pytest.mark.parametrize("command,pred", [
    ("put a peg in each corner", lambda r, c: r in (0, 4) and c in (0, 4)),
    ("fill teh left column", lambda r, c: c == 0), ("Fill up the column on the left.", lambda r, c: c == 0),
    ("Peg the left-hand column.", lambda r, c: c == 0), ("Put pegs along the lowest row.", lambda r, c: r == 4),
    ("Fill the fourth row counting from the top edge.", lambda r, c: r == 3),
    ("Fill the four holes directly around the centre.", lambda r, c: abs(r - 2) + abs(c - 2) == 1),
    ("Put a peg in every empty hole of both diagonals, please.", lambda r, c: (r == c or r + c == 4) and r != 2),
])
def test_pegboard_language(command, pred):
    check(DEMO, command, FilledHoles(holes(DEMO, pred)))


# --- table positions go to place_at; what no primitive does is refused, never approximated ---------------
@pytest.mark.parametrize("command,position", [
    ("Put the blue cube in the top right corner of the table.", "forward_right"),
    ("put the ball in the top left corner", "forward_left"),
    ("Put the ball 8 cm to the right of the bowl.", "right 0.08 of 10"),
    ("put the ball between the plate and the bowl", "between 9 10"),
])
def test_table_positions_are_place_at(command, position):
    from semkin.semantics import RulesRouter

    inst = RulesRouter().route(command, TABLE)
    assert inst.status == "ok", inst.reason
    assert [(s.primitive, s.slots["position"]) for s in inst.steps] == [("place_at", position)]


@pytest.mark.parametrize("command,steps", [
    ("pick up the ball and put it back where it was", [("place_at", {"object": BALL, "position": f"start of {BALL}"})]),
    ("put the blue cube on the plate, then put it back where it was",
     [("pick_and_place", {"pick_frame": BLUE_CUBE, "place_frame": PLATE}),
      ("place_at", {"object": BLUE_CUBE, "position": f"start of {BLUE_CUBE}"})]),
])
def test_put_it_back_is_place_at_start_of_the_mark(command, steps):
    """'Back where it was' is place_at at 'start of N' (library/positions.py): where the mark was
    when the command began, validated by the schema like every other plan."""
    inst = ROUTER.route(command, TABLE)
    assert inst.status == "ok", inst.reason
    assert [(s.primitive, dict(s.slots)) for s in inst.steps] == steps


def test_placement_on_an_object_in_the_middle_is_not_a_table_position():
    check(TABLE, "put the blue cube on the plate in the middle", PlacedOn(BLUE_CUBE, PLATE))


# --- property: random boards x 1-based line intents ------------------------------------------------------------
SMALL = TopDownCamera(width=320, height=240, f_px=260.0)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31 - 1), line=st.sampled_from(["row", "column"]), form=st.sampled_from(
    ["fill {line} {k}", "put a peg in each hole of {line} {k}", "Fill {line} {k}, please.", "fill {line} number {k}"]))
def test_property_line_numbers_on_random_boards(seed, line, form):
    rng = np.random.default_rng(seed)
    scene = random_scene(rng, "board", SMALL)
    boards = [m for m in scene.marks if m.shape == "board"]
    hs = [m for m in scene.marks if m.shape == "hole" and m.board == boards[0].id]
    if len(boards) != 1 or boards[0].layout is None or boards[0].layout["type"] != "grid":
        return
    j = 0 if line == "row" else 1
    n = max(h.index[j] for h in hs) + 1
    k = int(rng.integers(1, n + 2))  # 1-based; n + 1 is off the board
    inst = ROUTER.route(form.format(line=line, k=k), scene)
    if k > n:
        assert inst.status == "infeasible" and "does not exist" in inst.reason, inst.reason
        return
    want = frozenset(h.id for h in hs if h.index[j] == k - 1 and not h.filled)
    loose = [m for m in scene.marks if m.shape == "peg"]
    if inst.status != "ok":  # too few pegs or nothing empty: refused with the reason, never a partial fill
        assert inst.status == "infeasible" and ("loose pegs" in inst.reason or "already filled" in inst.reason
                                                or len(loose) < len(want)), inst.reason
        return
    why = reaches(inst, FilledHoles(want), SymbolicWorld.from_scene(scene))
    assert why is None, f"{form.format(line=line, k=k)!r}: {why}"


def test_the_rest_is_every_one_not_named_before():
    for command in ("put the blue cube on the plate and the rest of the cubes in the tray",
                    "Put the blue cube on the plate, then the rest in the tray, thanks!",
                    "put the blue cube on the plate and all the other cubes in the tray"):
        inst = check(TABLE, command, AllOf((PlacedOn(BLUE_CUBE, PLATE), PlacedOn(SMALL_RED, TRAY), PlacedOn(BIG_RED, TRAY))))
        assert len(inst.steps) == 3
    refused(TABLE, "put the rest in the tray", "clarify", "the rest of what")


def test_first_at_the_end_of_the_first_clause():
    check(TABLE, "Go home first, then press the red button.", InOrder((AtHome(), Pressed(RED_BTN))))


def test_emptiest_line_and_every_other_from_an_end():
    scene = demo_scene(filled=[(2, 2), (0, 1), (1, 0), (4, 4)], pegs=10)
    for command in ("Fill the column with the most empty holes.", "fill the column with the fewest pegs",
                    "Fill the column that has no pegs at all."):
        check(scene, command, FilledHoles(holes(scene, lambda r, c: c == 3)))
    six = demo_scene(filled=[(2, 2)], pegs=10)
    check(six, "Fill every other hole of the top row, starting from the left corner.",
          FilledHoles(holes(six, lambda r, c: r == 0 and c % 2 == 0)))
    check(scene, "fill the emptiest row", FilledHoles(holes(scene, lambda r, c: r == 3)))
    refused(DEMO, "fill the emptiest row", "clarify", "rows 1, 2, 4, 5")  # four rows tie: asked
