"""General constructs of English the rules router reads (issue 13, session 3): each rule with phrasings
written for it here (none from the command corpus), and the refusals it must still give.

Rules: verb synonyms and hedges (``rules/synonyms.py``), typo ties broken by a slip of the finger,
predicative relative clauses and comparatives, gapping (one verb, several placements), repetition
("do that again", "N more times", "again" after a clause said in full), conditionals (a comparison
with the other object named, "whichever of A and B", "vice versa", "check whether"), discourse ("that
bowl" = the one named last, a button named alone, "before you"), filters said after the noun, put
back, offsets behind / in front of, the middle of a table edge, the middle one of three, sorting by
colour, the mesh objects' nouns."""

from __future__ import annotations

import pytest

from semkin.library import AllOf, AtHome, InOrder, PlacedOn, Pressed, Pushed
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene
from tests.semantics.test_language import (
    BALL,
    BIG_RED,
    BLUE_CUBE,
    BOWL,
    CAN,
    GREEN_BTN,
    PEN,
    PENCIL,
    PLATE,
    RED_BTN,
    ROUTER,
    SMALL_RED,
    TABLE,
    TRAY,
    check,
    refused,
)


def steps(command, scene=TABLE):
    inst = ROUTER.route(command, scene)
    assert inst.status == "ok", f"{command!r}: {inst.status} {inst.reason}"
    return [(s.primitive, dict(s.slots)) for s in inst.steps]


# --- verbs, hedges, typos -------------------------------------------------------------------------------
@pytest.mark.parametrize("command, goal", [
    ("Pack the blue cube into the tray.", PlacedOn(BLUE_CUBE, TRAY)),
    ("Stow the green ball in the bowl, pls", PlacedOn(BALL, BOWL)),
    ("Would you mind putting the yellow pencil in the tray?", PlacedOn(PENCIL, TRAY)),
    ("Shove the blue cube leftwards about 4 cm.", Pushed(BLUE_CUBE, "left", 0.04)),
    ("Move the orange can 3 cm to the right by pushing it", Pushed(CAN, "right", 0.03)),
    ("Could you press down on the green button just once?", Pressed(GREEN_BTN, 1)),
    ("Hit the grren button.", Pressed(GREEN_BTN, 1)),  # one letter doubled
    ("Put the big rde cube on the plate.", PlacedOn(BIG_RED, PLATE)),  # a swap in a three-letter colour
])
def test_verbs_hedges_and_slips(command, goal):
    check(TABLE, command, goal)


@pytest.mark.parametrize("command, status, words", [
    ("put the blue cube in the bawl", "infeasible", "bawl"),  # bowl and ball fit equally: no slip explains either
    ("pack the walrus into the tray", "infeasible", "walrus"),
    ("stow the red cube in the bowl", "clarify", ""),  # two red cubes
])
def test_synonyms_still_refuse(command, status, words):
    refused(TABLE, command, status, words)


# --- noun phrases: predicates after the noun, comparatives, filters -----------------------------------
@pytest.mark.parametrize("command, goal", [
    ("Put the cube that's blue on the plate.", PlacedOn(BLUE_CUBE, PLATE)),
    ("Drop the red cube which is smaller into the bowl.", PlacedOn(SMALL_RED, BOWL)),
    ("Put the tinier red cube in the tray.", PlacedOn(SMALL_RED, TRAY)),
    ("The less big red block goes on the plate.", PlacedOn(SMALL_RED, PLATE)),
    ("Of the two red cubes, move the big one into the tray.", PlacedOn(BIG_RED, TRAY)),
    ("Find the cube furthest left and put it on the plate.", PlacedOn(SMALL_RED, PLATE)),
    ("Put the cube nearest the right edge of the table in the bowl.", PlacedOn(BLUE_CUBE, BOWL)),
    ("Press every button on the table.", AllOf((Pressed(RED_BTN), Pressed(GREEN_BTN)))),
])
def test_filters_said_after_the_noun(command, goal):
    check(TABLE, command, goal)


# --- one verb, several placements; the rest ---------------------------------------------------------------
@pytest.mark.parametrize("command, goal", [
    ("Put the blue cube on the plate, the green ball in the bowl and the blue pen in the tray.",
     AllOf((PlacedOn(BLUE_CUBE, PLATE), PlacedOn(BALL, BOWL), PlacedOn(PEN, TRAY)))),
    ("Move the small red cube to the tray and all the other cubes to the plate.",
     AllOf((PlacedOn(SMALL_RED, TRAY), PlacedOn(BIG_RED, PLATE), PlacedOn(BLUE_CUBE, PLATE)))),
    ("Put the blue cube in the bowl, and the green ball too.", AllOf((PlacedOn(BLUE_CUBE, BOWL), PlacedOn(BALL, BOWL)))),
    ("Pack the blue pen and the yellow pencil into the tray.", AllOf((PlacedOn(PEN, TRAY), PlacedOn(PENCIL, TRAY)))),
])
def test_gapping(command, goal):
    check(TABLE, command, goal)


# --- repetition ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("command, goal", [
    ("Tap the red button, then do that again.", Pressed(RED_BTN, 2)),
    ("Hit the green button once and then three more times.", Pressed(GREEN_BTN, 4)),
    ("Press the red button, and afterwards press it one more time.", Pressed(RED_BTN, 2)),
])
def test_repetition(command, goal):
    check(TABLE, command, goal)


def test_again_after_a_clause_said_in_full_is_the_clause_itself():
    assert steps("Nudge the blue cube 2 cm left. Then nudge it 2 cm left again.") == \
        [("push", {"object": BLUE_CUBE, "direction": "left", "distance": 0.02})] * 2


def test_them_all_again():
    assert steps("Press both buttons, then press them all again.") == [("button_press", {"press": b}) for b in (1, 2, 1, 2)]


def test_again_with_nothing_before_is_asked():
    refused(TABLE, "do it again", "clarify", "repeat what")


# --- conditionals ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("command, goal", [
    # the big red cube is bigger than the small one: the then branch
    ("If the big red cube is the larger of the two, set the small red cube on it; otherwise vice versa.",
     PlacedOn(SMALL_RED, BIG_RED)),
    ("Put the blue cube on the small red cube if the small red one is bigger; the reverse if not.",
     PlacedOn(SMALL_RED, BLUE_CUBE)),
    ("Whichever of the small red cube and the blue cube is smaller, stack it onto the other one.",
     PlacedOn(SMALL_RED, BLUE_CUBE)),
    ("Check whether the red button is left of the green button; if so press it, otherwise press the green one.",
     Pressed(RED_BTN)),
    ("Press the green button unless the red button is to its left, in which case press the red one.", Pressed(RED_BTN)),
    ("If the blue cube > the small red cube in size, put the small red cube on the blue cube, else press the red button.",
     PlacedOn(SMALL_RED, BLUE_CUBE)),
    ("Look for a green ball: if there is one, drop it in the tray, otherwise press the red button.", PlacedOn(BALL, TRAY)),
])
def test_conditionals(command, goal):
    check(TABLE, command, goal)


@pytest.mark.parametrize("command, status, words", [
    ("if the blue pen > the yellow pencil in size, press the red button, else press the green button", "clarify", "same size"),
    ("if the blue cube is bigger, press the red button", "clarify", "bigger than what"),  # no other cube named
    ("check whether the purple cube is left of the bowl; if so press the red button", "infeasible", "purple"),
])
def test_conditionals_still_refuse(command, status, words):
    refused(TABLE, command, status, words)


# --- discourse -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("command, goal", [
    ("Put the blue cube in the bowl, and once it's there, drop the green ball into the same bowl.",
     AllOf((PlacedOn(BLUE_CUBE, BOWL), PlacedOn(BALL, BOWL)))),
    ("Place the blue pen in the tray; the yellow pencil follows it into that tray.", AllOf((PlacedOn(PEN, TRAY), PlacedOn(PENCIL, TRAY)))),
    ("Red button first, then the green button.", InOrder((Pressed(RED_BTN), Pressed(GREEN_BTN)))),
    ("Go home before you press the red button.", InOrder((AtHome(), Pressed(RED_BTN)))),
    ("Put the blue cube on the plate; when you're done with it, go home.", InOrder((PlacedOn(BLUE_CUBE, PLATE), AtHome()))),
])
def test_discourse(command, goal):
    check(TABLE, command, goal)


def test_that_bowl_with_two_bowls_is_the_one_named_last():
    two_bowls = build_scene([O("box", "red", (0.45, 0.20), (0.04, 0.04, 0.04)), O("box", "blue", (0.45, -0.10), (0.04, 0.04, 0.04)),
                             O("bowl", "pink", (0.65, 0.20), (0.12, 0.12, 0.06)), O("bowl", "yellow", (0.65, -0.15), (0.12, 0.12, 0.06))])
    check(two_bowls, "Put the red cube into the yellow bowl, then the blue cube into that bowl too.",
          AllOf((PlacedOn(1, 4), PlacedOn(2, 4))))
    refused(two_bowls, "Put the red cube into that bowl.", "clarify", "")  # no bowl named before


# --- table positions: put back, offsets, edges, the middle of three ---------------------------------------
def test_put_back_in_many_words():
    assert steps("Put the blue cube in the bowl, then return it to its original position.") == [
        ("pick_and_place", {"pick_frame": BLUE_CUBE, "place_frame": BOWL}),
        ("place_at", {"object": BLUE_CUBE, "position": f"start of {BLUE_CUBE}"})]
    assert steps("Slide the blue pen 5 cm forward and then move it back to where it started.") == [
        ("push", {"object": PEN, "direction": "forward", "distance": 0.05}),
        ("place_at", {"object": PEN, "position": f"start of {PEN}"})]


def test_moving_back_a_distance_is_a_push_not_put_back():
    assert steps("move the blue pen 5 cm back") == [("push", {"object": PEN, "direction": "back", "distance": 0.05})]


@pytest.mark.parametrize("command, position", [
    ("Put the green ball 10 cm behind the plate.", f"forward 0.1 of {PLATE}"),
    ("Set the blue cube 8 cm in front of the bowl.", f"back 0.08 of {BOWL}"),
    ("Move the orange can to the middle of the right side of the table.", "right"),
    ("Put the blue cube at the top middle of the table.", "forward"),
])
def test_positions(command, position):
    (step,) = steps(command)
    assert step[0] == "place_at" and step[1]["position"] == position, step


def test_the_middle_one_of_three_goes_between_the_others():
    assert steps("Line up the blue pen, the green ball and the orange can in a row, with the green ball in the middle.") == [
        ("place_at", {"object": BALL, "position": f"between {PEN} {CAN}"})]


def test_the_middle_one_must_be_one_of_the_three():
    inst = ROUTER.route("Line up the pen, the green ball and the orange can in a row, with the blue cube in the middle.", TABLE)
    assert inst.status != "ok", inst


# --- sorting by colour, mesh nouns --------------------------------------------------------------------------
SORT = build_scene([O("box", "red", (0.40, 0.20), (0.04, 0.04, 0.04)), O("box", "blue", (0.40, 0.0), (0.04, 0.04, 0.04)),
                    O("box", "green", (0.40, -0.20), (0.04, 0.04, 0.04)),
                    O("plate", "red", (0.65, 0.20), (0.11, 0.09, 0.006)), O("plate", "blue", (0.65, -0.10), (0.11, 0.09, 0.006))])


def test_sorting_leaves_what_matches_no_target():
    check(SORT, "Sort the cubes onto the plates by colour.", AllOf((PlacedOn(1, 4), PlacedOn(2, 5))))


def test_every_cube_of_its_colour_presupposes_a_plate_for_each():
    refused(SORT, "Put every cube on the plate of its colour.", "infeasible", "green")


MESHES = build_scene([O("object", "red", (0.40, 0.20), (0.10, 0.08, 0.09)), O("object", "yellow", (0.40, -0.10), (0.18, 0.04, 0.04)),
                      O("tray", "gray", (0.65, 0.0), (0.24, 0.16, 0.045))])


def test_mesh_nouns():
    refused(MESHES, "put the mug in the tray", "clarify", "")  # two objects: perception does not tell a mug from a banana
    check(MESHES, "put the red mug in the tray", PlacedOn(1, 3))
    check(MESHES, "pack the yellow banana into the tray", PlacedOn(2, 3))
    refused(MESHES, "put the green mug in the tray", "infeasible", "green mug")


# --- order said vs order done, receivers, asides, bare destinations -------------------------------------------
@pytest.mark.parametrize("command, goal", [
    ("Set the green ball on the plate after putting the blue cube in the bowl.",
     InOrder((PlacedOn(BLUE_CUBE, BOWL), PlacedOn(BALL, PLATE)))),
    ("The tray should get the blue pen first and the yellow pencil second.",
     InOrder((PlacedOn(PEN, TRAY), PlacedOn(PENCIL, TRAY)))),
    ("the bowl gets the green ball, then the plate gets the blue cube",
     InOrder((PlacedOn(BALL, BOWL), PlacedOn(BLUE_CUBE, PLATE)))),
    ("press red button > blue cube in tray > home", InOrder((Pressed(RED_BTN), PlacedOn(BLUE_CUBE, TRAY), AtHome()))),
    ("Put the blue cube and the green ball into the bowl (in any order), then go home.",
     InOrder((AllOf((PlacedOn(BLUE_CUBE, BOWL), PlacedOn(BALL, BOWL))), AtHome()))),
    ("Both of them, the blue cube and the green ball, go on the plate.",
     AllOf((PlacedOn(BLUE_CUBE, PLATE), PlacedOn(BALL, PLATE)))),
    ("The blue cube on the plate. The green ball: bowl.", AllOf((PlacedOn(BLUE_CUBE, PLATE), PlacedOn(BALL, BOWL)))),
    ("Put the big red cube on the plate, then stack the blue cube on top.",
     InOrder((PlacedOn(BIG_RED, PLATE), PlacedOn(BLUE_CUBE, BIG_RED)))),
    ("Collect the blue cube and the green ball, and place them in the tray.",
     AllOf((PlacedOn(BLUE_CUBE, TRAY), PlacedOn(BALL, TRAY)))),
    ("Put the blue cube into the bowl if that bowl is gray, otherwise into the tray.", PlacedOn(BLUE_CUBE, BOWL)),
    ("Put the blue cube into the tray if that tray is white, otherwise into the bowl.", PlacedOn(BLUE_CUBE, BOWL)),
])
def test_order_receivers_and_asides(command, goal):
    check(TABLE, command, goal)


def test_a_comparison_is_no_sequence():
    inst = ROUTER.route("press the red button if the blue cube > the small red cube", TABLE)
    assert [s.primitive for s in inst.steps] == ["button_press"], inst


@pytest.mark.parametrize("command, position", [
    ("Put the green ball on the left of the plate, 12 cm away from its centre.", f"left 0.12 of {PLATE}"),
    ("Place the blue cube on the right side of the bowl, 9 cm away.", f"right 0.09 of {BOWL}"),
])
def test_on_the_side_of_x_n_cm_away(command, position):
    (step,) = steps(command)
    assert step == ("place_at", {"object": step[1]["object"], "position": position}), step


def test_two_offsets_from_one_landmark():
    assert steps("Put the green ball 7 cm left and the blue cube 7 cm right of the orange can so that the three form a line.") == [
        ("place_at", {"object": BALL, "position": f"left 0.07 of {CAN}"}),
        ("place_at", {"object": BLUE_CUBE, "position": f"right 0.07 of {CAN}"})]


def test_there_is_the_place_just_spoken_of():
    check(TABLE, "Take a look at the tray. If it's black, the blue cube goes in there; otherwise press the red button.",
          PlacedOn(BLUE_CUBE, TRAY))
    check(TABLE, "Look at the tray: if it's white, put the green ball there. If not, press the green button.",
          Pressed(GREEN_BTN))


def test_telegraphic_pegs_and_holes_named_alone():
    from semkin.library import FilledHoles
    from tests.semantics.test_language import DEMO, holes

    check(DEMO, "peg into top left hole", FilledHoles(holes(DEMO, lambda r, c: (r, c) == (0, 0))))
    check(DEMO, "The top left hole first, then the bottom right hole.",
          FilledHoles(holes(DEMO, lambda r, c: (r, c) in ((0, 0), (4, 4)))))
    assert ROUTER.route("the holes first", DEMO).status != "ok"  # several holes named alone: refused


def test_same_bowl_after_a_comma():
    check(TABLE, "First the blue cube into the bowl. Next the green ball, same bowl.",
          AllOf((PlacedOn(BLUE_CUBE, BOWL), PlacedOn(BALL, BOWL))))


def test_a_verb_synonym_is_read_only_where_a_verb_stands():
    check(TABLE, "put the blue stick in the tray", PlacedOn(PEN, TRAY))  # "stick" the noun: a rod
    check(TABLE, "Grab the yellow pencil and stick it in the bowl.", PlacedOn(PENCIL, BOWL))


def test_a_hedged_distance_keeps_its_form():
    assert steps("put the blue cube about 6 cm left of the bowl") == [
        ("place_at", {"object": BLUE_CUBE, "position": f"left 0.06 of {BOWL}"})]


def test_a_wish_for_pegs_is_a_fill():
    from semkin.library import FilledHoles
    from tests.semantics.test_language import DEMO, holes

    corners = holes(DEMO, lambda r, c: r in (0, 4) and c in (0, 4))
    check(DEMO, "All four corner holes should get a peg.", FilledHoles(corners))
    check(DEMO, "Make sure every corner hole has a peg.", FilledHoles(corners))
    check(DEMO, "The top row needs pegs.", FilledHoles(holes(DEMO, lambda r, c: r == 0)))
    check(DEMO, "The left column: fill it.", FilledHoles(holes(DEMO, lambda r, c: c == 0)))
    check(DEMO, "Every hole in the bottom row gets a peg.", FilledHoles(holes(DEMO, lambda r, c: r == 4)))
