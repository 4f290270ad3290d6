"""The grammar front of the rules router (rules/grammar.lark, rules/compose.py): per class, commands
that must parse (checked on the steps and by applying them symbolically) and commands that must be
refused; the pegboard readings it must leave to the pattern rules; a property test over random table
scenes x arrangement intents (an ok answer must do what was asked: never a wrong ok)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from semkin.library import FilledHoles, InOrder, PlacedOn, as_library
from semkin.semantics import RulesRouter, SymbolicWorld, reaches
from semkin.semantics.rules import compose
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene
from tests.semantics.scenes import demo_scene, tabletop_scene

ROUTER = RulesRouter()
LIB = as_library(None)
TABLE = tabletop_scene()
SMALL_RED, BIG_RED, BLUE_CUBE, BALL, PLATE, BOWL, CAN = 3, 4, 5, 6, 9, 10, 12


def positions(command, scene=TABLE):
    inst = ROUTER.route(command, scene)
    assert inst.status == "ok", f"{command!r}: {inst.status} {inst.reason}"
    assert inst.reasoning.startswith("grammar"), inst.reasoning
    return [(s.slots["object"], s.slots["position"]) for s in inst.steps]


def refused(command, status, words="", scene=TABLE):
    inst = ROUTER.route(command, scene)
    assert inst.status == status, f"{command!r}: {inst.status} {inst.reason} {inst.steps}"
    assert words in inst.reason, inst.reason
    return inst


# --- positions ----------------------------------------------------------------------------------
@pytest.mark.parametrize("command,expected", [
    ("Place the ball at the top right.", [(BALL, "forward_right")]),
    ("green ball to the top-left corner", [(BALL, "forward_left")]),
    ("Ball: bottom right corner, please.", [(BALL, "back_right")]),
    ("Could you put the ball in the corner at the top right?", [(BALL, "forward_right")]),
    ("Put the ball ten centimetres below the plate in the picture.", [(BALL, f"back 0.1 of {PLATE}")]),
    ("Set the ball down 100 mm to the right of the bowl.", [(BALL, f"right 0.1 of {BOWL}")]),
    ("the ball 0.08 m left of the bowl", [(BALL, f"left 0.08 of {BOWL}")]),
    ("Move the ball to the midpoint of the plate and the bowl.", [(BALL, f"between {PLATE} {BOWL}")]),
    ("move the ball so it is in between the plate and the bowl", [(BALL, f"between {PLATE} {BOWL}")]),
    # anaphora: "another 7 cm below that" adds to the offset said before, from the same fixed object
    ("put the blue cube 7 cm below the plate and the ball another 7 cm below that",
     [(BLUE_CUBE, f"back 0.07 of {PLATE}"), (BALL, f"back 0.14 of {PLATE}")]),
    ("Put the blue cube 6 cm left of the bowl and the ball 6 cm to the right of it.",
     [(BLUE_CUBE, f"left 0.06 of {BOWL}"), (BALL, f"right 0.06 of {BOWL}")]),
])
def test_positions_compile_to_place_at(command, expected):
    assert positions(command) == expected


@pytest.mark.parametrize("command,status,words", [
    ("put the ball 80 cm right of the bowl", "infeasible", "out of place_at's range"),
    ("put the ball 8 cm right of the ball", "infeasible", "from itself"),
    ("put the red cube 8 cm right of the bowl", "clarify", "fits 2 marks"),          # two red cubes
    ("put the purple ball in the top left corner", "infeasible", "purple"),          # nothing fits
    ("put the ball 8 cm to its left", "clarify", "from which object"),               # 'its' names nothing yet
])
def test_positions_are_refused_honestly(command, status, words):
    refused(command, status, words)


def test_put_it_back_compiles_to_start_of_the_mark():
    """'Put it back' -> place_at at 'start of N'. positions.py reads that form only once branch
    s2-closedloop is merged, so this checks the router's steps (the evaluator's output), not the schema."""
    for command in ("Pick up the ball and put it back where it was.", "lift the ball, then put it back",
                    "Grab the ball and return it to its place.", "pick up the ball. Now put it back."):
        form, _ = compose.read(command, LIB)
        ev = compose.Evaluator(SymbolicWorld.from_scene(TABLE), LIB)
        # The clauses' own steps (run() also applies them to the symbolic world, whose place_at does
        # not read 'start of N' before the merge).
        steps = [s for a in form.actions for s in ev._action(a)]
        assert [(s.primitive, dict(s.slots)) for s in steps] == [
            ("place_at", {"object": BALL, "position": f"start of {BALL}"})], command
    # Through the router: the schema's verdict is passed on, never an ok it cannot validate.
    inst = ROUTER.route("Pick up the ball and put it back where it was.", TABLE)
    assert inst.status == "ok" or (inst.status == "infeasible" and "start of" in inst.reason), inst


# --- towers ---------------------------------------------------------------------------------------
BIG_FIRST = InOrder((PlacedOn(BLUE_CUBE, BIG_RED), PlacedOn(SMALL_RED, BLUE_CUBE)))


@pytest.mark.parametrize("command", [
    "Stack all the cubes into one tower, biggest at the bottom.", "build a tower of every block, largest first",
    "Stack the cubes by size, the largest one at the base.", "Please pile up every cube, biggest first, smallest last.",
    "Tower: all cubes, sorted by size, big to small going up.", "Can you stack all teh cubes, largest at the bottom?",
    "Make a tower out of all three blocks with the big one on the bottom and the tiny one on top.",
])
def test_tower_biggest_first(command):
    inst = ROUTER.route(command, TABLE)
    assert reaches(inst, BIG_FIRST, SymbolicWorld.from_scene(TABLE)) is None, (command, inst)


def test_tower_smallest_first_and_explicit_members():
    small_first = InOrder((PlacedOn(BLUE_CUBE, SMALL_RED), PlacedOn(BIG_RED, BLUE_CUBE)))
    inst = ROUTER.route("stack all the cubes, smallest at the bottom", TABLE)
    assert reaches(inst, small_first, SymbolicWorld.from_scene(TABLE)) is None, inst
    inst = ROUTER.route("Build a tower: the blue cube at the bottom, then the small red cube, then the big red cube on top.",
                        TABLE)
    goal = InOrder((PlacedOn(SMALL_RED, BLUE_CUBE), PlacedOn(BIG_RED, SMALL_RED)))
    assert reaches(inst, goal, SymbolicWorld.from_scene(TABLE)) is None, inst


@pytest.mark.parametrize("command,status,words", [
    ("stack all the cubes into one tower", "clarify", "in which order"),
    ("stack all the balls into one tower, biggest at the bottom", "infeasible", "two objects or more"),
    ("stack all the cubes, biggest at the bottom, smallest at the bottom", "clarify", "contradictory"),
])
def test_towers_are_refused_honestly(command, status, words):
    refused(command, status, words)


# --- rows ------------------------------------------------------------------------------------------
def test_rows_through_a_fixed_anchor():
    assert positions("line up the blue cube and the ball below the plate, 7 cm apart") == [
        (BLUE_CUBE, f"back 0.07 of {PLATE}"), (BALL, f"back 0.14 of {PLATE}")]
    assert positions("Line up the blue cube, the orange can and the ball from left to right, 6 cm apart, "
                     "keeping the can where it is.") == [(BLUE_CUBE, f"left 0.06 of {CAN}"), (BALL, f"right 0.06 of {CAN}")]
    assert positions("Flank the orange can with the blue cube on the left and the ball on the right, six cm each.") == [
        (BLUE_CUBE, f"left 0.06 of {CAN}"), (BALL, f"right 0.06 of {CAN}")]
    assert positions("Make a vertical row below the plate: the blue cube 7 cm under it and the ball 7 cm under the blue cube.") == [
        (BLUE_CUBE, f"back 0.07 of {PLATE}"), (BALL, f"back 0.14 of {PLATE}")]


def test_a_row_without_a_fixed_object_is_asked_about():
    refused("line up the blue cube, the orange can and the ball from left to right, 6 cm apart", "clarify",
            "stays where it is")


# --- corners and colour matching ------------------------------------------------------------------
def four_cubes(sizes=(0.06, 0.05, 0.04, 0.03)):
    colours = ("red", "blue", "green", "yellow")
    objs = [O("box", c, (0.40 + 0.08 * i, 0.10 - 0.05 * i), (s, s, s)) for i, (c, s) in enumerate(zip(colours, sizes, strict=True))]
    objs += [O("bowl", c, (0.65, 0.30 - 0.15 * i), (0.12, 0.12, 0.06)) for i, c in enumerate(("yellow", "red", "blue"))]
    return build_scene(objs)


def test_one_cube_per_corner_clockwise_by_size():
    scene = four_cubes()
    expected = [(1, "forward_left"), (2, "forward_right"), (3, "back_right"), (4, "back_left")]
    for command in ("Put one cube in each corner: the biggest top-left, then clockwise from biggest to smallest.",
                    "one block per corner, largest in the top left, going clockwise by size",
                    "Distribute the cubes one per corner, clockwise from top-left, large to small"):
        assert positions(command, scene) == expected, command
    ccw = positions("Place a cube in every corner of the table, counterclockwise from the upper left, in decreasing size.",
                    scene)
    assert ccw == [(1, "forward_left"), (2, "back_left"), (3, "back_right"), (4, "forward_right")]
    refused("put one cube in each corner", "clarify", "which corner to start from", scene=scene)
    refused("Put one cube in each corner: the biggest top-left, then clockwise.", "infeasible", "four objects")  # 3 cubes


def test_each_cube_into_the_bowl_of_its_colour():
    scene = four_cubes()
    inst = ROUTER.route("Put every red or blue block into the bowl of its colour.", scene)
    assert inst.status != "ok" or all(s.primitive == "pick_and_place" for s in inst.steps)
    inst = ROUTER.route("Drop the red and blue cubes into the matching coloured bowl.", scene)
    assert inst.status == "ok", inst.reason
    assert [(s["pick_frame"], s["place_frame"]) for s in inst.steps] == [(1, 6), (2, 7)]
    refused("Put every block into the bowl of its colour.", "infeasible", "green", scene=scene)  # no green bowl


# --- what the grammar leaves to the pattern rules, and unknown words --------------------------------
def test_pegboard_corners_are_holes_not_table_positions():
    demo = demo_scene(filled=[], pegs=6)
    inst = ROUTER.route("put a peg in the top left corner", demo)
    corner = frozenset(m.id for m in demo.marks if m.shape == "hole" and m.index == (0, 0))
    assert reaches(inst, FilledHoles(corner), SymbolicWorld.from_scene(demo)) is None, inst


def test_an_unknown_word_is_named():
    refused("stack all the cubes into a wobbly tower, biggest at the bottom", "infeasible", "wobbly")


def test_surface_forms():
    norm, _ = compose.surface("Could you put the Red cube ten centimetres to the left-hand side, please?",
                              compose.vocabulary(LIB))
    assert norm == "put the red cube 10 cm to the left hand side ,"
    assert compose.surface("seventy five millimetres", compose.vocabulary(LIB))[0] == "75 mm"
    assert compose.surface("the yelow disc", compose.vocabulary(LIB))[0] == "the yellow plate"


# --- property: random table scenes x arrangement intents --------------------------------------------
@st.composite
def cube_scenes(draw):
    n = draw(st.integers(2, 5))
    sizes = draw(st.lists(st.sampled_from([0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06]), min_size=n, max_size=n))
    colours = ("red", "blue", "green", "yellow", "purple")[:n]
    objs = [O("box", c, (0.35 + 0.07 * i, 0.25 - 0.12 * i), (s, s, s)) for i, (c, s) in enumerate(zip(colours, sizes, strict=True))]
    objs.append(O("plate", "white", (0.70, 0.0), (0.15, 0.15, 0.01)))
    return build_scene(objs), sizes


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cube_scenes(), st.sampled_from(["stack all the cubes, biggest at the bottom", "build a tower of every cube, smallest first",
                                       "one cube per corner, the biggest top left, going clockwise by size",
                                       "line up the red cube and the blue cube below the plate, 5 cm apart"]))
def test_property_arrangements_never_a_wrong_ok(scene_sizes, command):
    scene, sizes = scene_sizes
    inst = ROUTER.route(command, scene)
    if inst.status != "ok":
        assert inst.reason
        return
    steps = inst.steps
    vols = sorted(s ** 3 for s in sizes)
    tie = any(b - a < 0.10 * b for a, b in zip(vols, vols[1:], strict=False))
    assert not (tie and ("tower" in command or "stack" in command or "corner" in command)), \
        f"{command!r}: sizes {sizes} tie, yet ok: {steps}"
    if "stack" in command or "tower" in command:
        chain = [steps[0]["place_frame"]] + [s["pick_frame"] for s in steps]
        assert all(s.primitive == "pick_and_place" for s in steps)
        assert len(chain) == len(sizes) and len(set(chain)) == len(chain)
        s_of = {i + 1: sizes[i] for i in range(len(sizes))}
        order = [s_of[i] for i in chain]
        assert order == sorted(order, reverse="biggest" in command), (chain, sizes)
    elif "corner" in command:
        assert len(sizes) == 4
        s_of = {i + 1: sizes[i] for i in range(4)}
        assert [s["position"] for s in steps] == ["forward_left", "forward_right", "back_right", "back_left"]
        assert [s_of[s["object"]] for s in steps] == sorted(sizes, reverse=True)
    else:
        assert [(s["object"], s["position"]) for s in steps] == [(1, f"back 0.05 of {len(sizes) + 1}"),
                                                                  (2, f"back 0.1 of {len(sizes) + 1}")]


# --- discourse: the last target ("the same bowl", "there", "into it too") ----------------------------
def test_the_same_place_as_before():
    for command in ("Put the blue cube in the bowl, and after that put the ball in there too.",
                    "first drop the blue cube into the bowl, then the ball into the same bowl",
                    "blue cube into the bowl, then the ball into it too"):
        inst = ROUTER.route(command, TABLE)
        assert inst.status == "ok", (command, inst.reason)
        assert [(s["pick_frame"], s["place_frame"]) for s in inst.steps] == [(BLUE_CUBE, BOWL), (BALL, BOWL)], command
    refused("put the ball into the same bowl too", "clarify", "nothing was put anywhere before")
