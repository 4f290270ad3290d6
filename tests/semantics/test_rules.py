"""The built-in router on many phrasings per family, checked by applying the plan symbolically."""

from __future__ import annotations

import pytest

from semkin.library import AllOf, AtHome, FilledHoles, InOrder, PlacedOn, Pressed, Pushed
from semkin.semantics import RulesRouter, SymbolicWorld, reaches
from tests.semantics.scenes import circle_scene, demo_scene, tabletop_scene

ROUTER = RulesRouter()
TABLE = tabletop_scene()
DEMO = demo_scene(filled=[(2, 2)], pegs=10)
CIRCLE = circle_scene(holes=12, filled=[0], pegs=6)
RED_BTN, GREEN_BTN, SMALL_RED, BIG_RED, BLUE_CUBE, BALL, PEN, PENCIL, PLATE, BOWL, TRAY, CAN = range(1, 13)


def hole(scene, *index):
    return next(m.id for m in scene.marks if m.shape == "hole" and m.index == tuple(index))


def holes(scene, pred):
    return frozenset(m.id for m in scene.marks if m.shape == "hole" and pred(*m.index))


def check(scene, command, goal):
    inst = ROUTER.route(command, scene)
    why = reaches(inst, goal, SymbolicWorld.from_scene(scene))
    assert why is None, f"{command!r}: {why}\n{inst.to_yaml()}"
    return inst


@pytest.mark.parametrize("command", [
    "start from home, then press the red button, then pick the pen and place it on the white board, then return home",
    "Start at home. Press the red button. Pick up the pen and put it onto the white board. Go home.",
    "first go home, press the red button, then grab the stylus and drop it on the white pad, finally go back home",
    "begin from the home position; hit the red button; take the pen and set it on the white plate; return to home",
])
def test_demo_sequence(command):
    inst = check(DEMO, command, InOrder((AtHome(), Pressed(1), PlacedOn(2, 3), AtHome())))
    assert [s.primitive for s in inst.steps] == ["home", "button_press", "pick_and_place", "home"]


@pytest.mark.parametrize("command", ["fill the middle row", "Fill the middle row with pegs.", "put pegs in the middle row",
                                     "insert pegs into the centre row", "fill the third row"])
def test_demo_fill_middle_row(command):
    check(DEMO, command, FilledHoles(holes(DEMO, lambda r, c: r == 2 and c != 2)))


@pytest.mark.parametrize("command,button", [
    ("press the red button", RED_BTN), ("hit the green button", GREEN_BTN), ("push the green button", GREEN_BTN),
    ("tap the red switch", RED_BTN), ("press the leftmost button", RED_BTN), ("press the button on the right", GREEN_BTN),
    ("press mark 2", GREEN_BTN), ("press #1", RED_BTN), ("please press the green one", GREEN_BTN),
])
def test_press(command, button):
    check(TABLE, command, Pressed(button))


def test_press_repeated_and_several():
    check(TABLE, "press the red button twice", Pressed(RED_BTN, 2))
    check(TABLE, "press the green button 3 times", Pressed(GREEN_BTN, 3))
    check(TABLE, "press the red button and the green button", InOrder((Pressed(RED_BTN), Pressed(GREEN_BTN))))
    check(TABLE, "press the red button, then the green one", InOrder((Pressed(RED_BTN), Pressed(GREEN_BTN))))
    check(TABLE, "press both buttons", AllOf((Pressed(RED_BTN), Pressed(GREEN_BTN))))


@pytest.mark.parametrize("command,obj,target", [
    ("put the blue cube in the tray", BLUE_CUBE, TRAY),
    ("place the blue block into the bin", BLUE_CUBE, TRAY),
    ("drop the green ball in the bowl", BALL, BOWL),
    ("pick up the ball and put it on the white plate", BALL, PLATE),
    ("grab the blue cube, then drop it into the box", BLUE_CUBE, TRAY),
    ("move the orange can onto the plate", CAN, PLATE),
    ("take the yellow pencil to the tray", PENCIL, TRAY),
    ("put the blue pen in the dustpan", PEN, TRAY),
    ("put the blue marker on top of the white board", PEN, PLATE),
    ("stack the small red cube on the blue cube", SMALL_RED, BLUE_CUBE),
    ("put mark 6 in mark 10", BALL, BOWL),
    ("put the sphere into the black container", BALL, TRAY),
])
def test_pick_and_place_by_attribute(command, obj, target):
    check(TABLE, command, PlacedOn(obj, target))


@pytest.mark.parametrize("command,obj,target", [
    ("put the biggest cube on the plate", BIG_RED, PLATE),
    ("put the largest red block in the tray", BIG_RED, TRAY),
    ("put the smallest cube in the bowl", SMALL_RED, BOWL),
    ("put the small red cube in the bowl", SMALL_RED, BOWL),
    ("put the big red cube in the bowl", BIG_RED, BOWL),
    ("put the longest rod in the tray", PENCIL, TRAY),
    ("put the shortest pen in the tray", PEN, TRAY),
    ("put the tallest object on the plate", CAN, PLATE),
    ("put the second biggest cube in the tray", BLUE_CUBE, TRAY),
])
def test_size_superlatives(command, obj, target):
    check(TABLE, command, PlacedOn(obj, target))


@pytest.mark.parametrize("command,obj,target", [
    ("put the leftmost cube in the tray", SMALL_RED, TRAY),
    ("put the rightmost cube on the plate", BLUE_CUBE, PLATE),
    ("put the cube on the far left in the bowl", SMALL_RED, BOWL),
    ("put the second cube from the right in the bowl", BIG_RED, BOWL),
    ("put the second from the left cube in the bowl", BIG_RED, BOWL),
    ("put the middle cube in the bowl", BIG_RED, BOWL),
    ("put the cube closest to the bowl on the plate", BLUE_CUBE, PLATE),
    ("put the object nearest to the bowl in the tray", CAN, TRAY),
    ("put the cube farthest from the bowl in the tray", SMALL_RED, TRAY),
    ("put the red cube left of the big red cube in the bowl", SMALL_RED, BOWL),
    ("put the cube to the right of the green ball in the tray", BLUE_CUBE, TRAY),
    ("put the rod nearest to me in the tray", PEN, TRAY),
    ("put the last cube from the left in the bowl", BLUE_CUBE, BOWL),
])
def test_positions(command, obj, target):
    check(TABLE, command, PlacedOn(obj, target))


@pytest.mark.parametrize("command,direction,dist", [
    ("push the blue cube left 5 cm", "left", 0.05),
    ("slide the blue cube 10 centimeters to the right", "right", 0.10),
    ("push the blue block forward by 3 cm", "forward", 0.03),
    ("nudge the blue cube back 20 mm", "back", 0.02),
    ("shove the blue cube away from the robot by 0.1 m", "forward", 0.10),
    ("move the blue cube to the left by five cm", "left", 0.05),
    ("push the blue cube towards me 4 cm", "back", 0.04),
    ("push the blue cube forward left 5 cm", "forward_left", 0.05),
    ("slide the blue cube up and to the right by 4 cm", "forward_right", 0.04),
    ("push the blue cube diagonally back-left 6 cm", "back_left", 0.06),
    ("move the blue cube 3 cm towards the bottom right", "back_right", 0.03),
])
def test_push(command, direction, dist):
    check(TABLE, command, Pushed(BLUE_CUBE, direction, dist))


def test_sequences_and_pronouns():
    check(TABLE, "first press the red button, then push the blue cube left 5 cm, finally go home",
          InOrder((Pressed(RED_BTN), Pushed(BLUE_CUBE, "left", 0.05), AtHome())))
    check(TABLE, "pick up the green ball. put it in the bowl. after that press the green button",
          InOrder((PlacedOn(BALL, BOWL), Pressed(GREEN_BTN))))
    check(TABLE, "put the blue cube in the tray and the green ball in the bowl",
          InOrder((PlacedOn(BLUE_CUBE, TRAY), PlacedOn(BALL, BOWL))))
    check(TABLE, "put all the cubes in the tray",
          AllOf((PlacedOn(SMALL_RED, TRAY), PlacedOn(BIG_RED, TRAY), PlacedOn(BLUE_CUBE, TRAY))))
    check(TABLE, "put the red cubes on the plate", AllOf((PlacedOn(SMALL_RED, PLATE), PlacedOn(BIG_RED, PLATE))))
    check(TABLE, "put the ball on the plate, then push it left 5 cm",
          InOrder((PlacedOn(BALL, PLATE), Pushed(BALL, "left", 0.05))))
    check(TABLE, "push the blue cube left 5 cm and then put it in the tray",
          InOrder((Pushed(BLUE_CUBE, "left", 0.05), PlacedOn(BLUE_CUBE, TRAY))))


# --- pegboards ---------------------------------------------------------------------------------------
R = 5
GRID = [
    ("fill the top row", lambda r, c: r == 0),
    ("fill the bottom row", lambda r, c: r == 4),
    ("fill the second row from the bottom", lambda r, c: r == 3),
    ("fill row 2", lambda r, c: r == 1),  # as people count: row 1 is the top row
    ("fill row 1", lambda r, c: r == 0),
    ("put a peg in row 1, column 5", lambda r, c: (r, c) == (0, 4)),
    ("put pegs in the left column", lambda r, c: c == 0),
    ("fill the rightmost column", lambda r, c: c == 4),
    ("fill the middle column", lambda r, c: c == 2 and r != 2),
    ("fill the upper half of the left column", lambda r, c: c == 0 and r < 2),
    ("fill the diagonal", lambda r, c: r == c and r != 2),
    ("fill the anti-diagonal", lambda r, c: r + c == 4 and r != 2),
    ("fill the other diagonal, from the top right to the bottom left", lambda r, c: r + c == 4 and r != 2),
    ("fill the diagonal, from the bottom left to the top right", lambda r, c: r + c == 4 and r != 2),
    ("fill the main diagonal, running from the top left corner to the bottom right corner",
     lambda r, c: r == c and r != 2),
    ("fill the corners", lambda r, c: r in (0, 4) and c in (0, 4)),
    ("put a peg in the top left corner", lambda r, c: (r, c) == (0, 0)),
    ("put a peg in the bottom-right corner hole", lambda r, c: (r, c) == (4, 4)),
    ("fill the holes adjacent to the filled one", lambda r, c: abs(r - 2) + abs(c - 2) == 1),
    ("put pegs around the filled hole", lambda r, c: abs(r - 2) + abs(c - 2) == 1),
    ("fill the inner holes", lambda r, c: 0 < r < 4 and 0 < c < 4 and (r, c) != (2, 2)),
    ("fill 3 holes in the top row", lambda r, c: r == 0 and c < 3),
    ("put two pegs in the bottom row", lambda r, c: r == 4 and c < 2),
    ("put a peg in row 0 column 4", lambda r, c: (r, c) == (0, 4)),
    ("fill the top row and the bottom left corner", lambda r, c: r == 0 or (r, c) == (4, 0)),
    ("fill 3 holes of the border clockwise", lambda r, c: r == 0 and c in (2, 3, 4)),
    ("fill 3 holes of the border counter-clockwise", lambda r, c: r == 0 and c in (0, 1, 2)),
]


@pytest.mark.parametrize("command,pred", GRID, ids=[g[0] for g in GRID])
def test_grid_regions(command, pred):
    check(DEMO, command, FilledHoles(holes(DEMO, pred)))


def test_grid_halves_and_border_need_enough_pegs():
    big = demo_scene(filled=[(2, 2)], pegs=16)
    check(big, "fill the upper half", FilledHoles(holes(big, lambda r, c: r < 2)))
    check(big, "fill the right half", FilledHoles(holes(big, lambda r, c: c > 2)))
    check(big, "fill the lower half", FilledHoles(holes(big, lambda r, c: r > 2)))
    check(big, "fill the left half", FilledHoles(holes(big, lambda r, c: c < 2)))
    check(big, "fill the border", FilledHoles(holes(big, lambda r, c: r in (0, 4) or c in (0, 4))))
    check(big, "fill both diagonals", FilledHoles(holes(big, lambda r, c: (r == c or r + c == 4) and r != 2)))


def test_clockwise_order_on_grid_border():
    inst = ROUTER.route("fill 5 holes of the border clockwise", DEMO)
    idx = {m.id: m.index for m in DEMO.marks}
    assert [idx[s["place_frame"]] for s in inst.steps] == [(0, 2), (0, 3), (0, 4), (1, 4), (2, 4)]


def test_fill_then_fill_uses_remaining_pegs():
    check(DEMO, "fill the top row, then fill the left column",
          InOrder((FilledHoles(holes(DEMO, lambda r, c: r == 0)), FilledHoles(holes(DEMO, lambda r, c: c == 0 and r > 0)))))


CIRC = [
    ("fill 3 holes clockwise", (1, 2, 3)),
    ("fill 3 holes counterclockwise", (11, 10, 9)),
    ("fill 3 holes clockwise starting at 3 o'clock", (3, 4, 5)),
    ("put a peg in the hole at 6 o'clock", (6,)),
    ("put a peg at 9 o'clock", (9,)),
    ("put a peg in the bottom hole", (6,)),
    ("fill the holes adjacent to the filled one", (1, 11)),
    ("fill the upper half", (1, 2, 10, 11)),
    ("put a peg in hole 5", (5,)),
]


@pytest.mark.parametrize("command,indices", CIRC, ids=[c[0] for c in CIRC])
def test_circle_regions(command, indices):
    inst = check(CIRCLE, command, FilledHoles(frozenset(hole(CIRCLE, k) for k in indices)))
    idx = {m.id: m.index for m in CIRCLE.marks}
    if "clockwise" in command:
        assert [idx[s["place_frame"]][0] for s in inst.steps] == list(indices)


def test_every_other_hole():
    c = circle_scene(holes=8, filled=[], pegs=4)
    check(c, "fill every other hole", FilledHoles(frozenset(hole(c, k) for k in (0, 2, 4, 6))))


# --- refusals ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("scene,command,candidates", [
    (TABLE, "put the red cube in the bowl", {SMALL_RED, BIG_RED}),
    (TABLE, "pick the pen and put it in the tray", {PEN, PENCIL}),
    (TABLE, "press the button", {RED_BTN, GREEN_BTN}),
    (TABLE, "put the ball in the container", {BOWL, TRAY}),
    (TABLE, "push the blue cube left", {BLUE_CUBE}),
    (TABLE, "pick up the green ball", {BALL}),
    (DEMO, "fill the corner", None),
    (DEMO, "put the peg in the empty hole", None),
    (demo_scene(filled=[(1, 1), (3, 3)]), "fill the holes adjacent to the filled one", None),
    (demo_scene(filled=[]), "put a peg in the corner", None),
    (DEMO, "fill the other diagonal, from the top left to the bottom right", None),
])
def test_clarify_lists_candidates(scene, command, candidates):
    inst = ROUTER.route(command, scene)
    assert inst.status == "clarify", inst
    assert inst.reason and not inst.steps
    if candidates is not None:
        assert set(inst.candidates) == candidates


def test_even_board_has_no_middle_row():
    from semkin.semantics.synthetic import ObjectSpec as O
    from semkin.semantics.synthetic import build_scene

    s = build_scene([O("board", "white", (0.6, 0.0), (), layout={"type": "grid", "rows": 4, "cols": 4, "pitch": 0.04})]
                    + [O("peg", "red", (0.4, -0.3 + 0.04 * i), (0.015, 0.015, 0.04)) for i in range(4)])
    inst = ROUTER.route("fill the middle row", s)
    assert inst.status == "clarify" and "no single middle one" in inst.reason
    inst = ROUTER.route("fill the centre hole", s)
    assert inst.status == "clarify" and len(inst.candidates) == 4
    assert ROUTER.route("fill the diagonal", s).status == "ok"


def test_equal_sizes_are_a_tie_not_a_guess():
    from semkin.semantics.synthetic import ObjectSpec as O
    from semkin.semantics.synthetic import build_scene

    s = build_scene([O("box", "red", (0.5, 0.2), (0.04, 0.04, 0.04)), O("box", "blue", (0.5, 0.0), (0.041, 0.04, 0.04)),
                     O("bowl", "gray", (0.6, -0.2), (0.12, 0.12, 0.06))])
    inst = ROUTER.route("put the biggest cube in the bowl", s)
    assert inst.status == "clarify" and set(inst.candidates) == {1, 2}


@pytest.mark.parametrize("scene,command,why", [
    (TABLE, "put the green cube in the bowl", "no green cube"),
    (TABLE, "put the walrus in the bowl", "'walrus'"),
    (TABLE, "put the banana in the bowl", "there is no banana"),  # a mesh object's noun, none in view
    (TABLE, "press the blue cube", "takes button"),
    (TABLE, "put the bowl in the tray", "pick_frame"),
    (TABLE, "push the blue cube left 40 cm", "outside push's range"),
    (TABLE, "dance", "no primitive"),
    (TABLE, "fill the top row", "no pegboard"),
    (DEMO, "fill row 7", "row 7 does not exist"),
    (DEMO, "fill the sixth column", "only 5 columns"),
    (DEMO, "put a peg in the centre hole", "already filled"),
    (demo_scene(pegs=2), "fill the bottom row", "needs 5 pegs, only 2 loose pegs"),
    (CIRCLE, "fill the top row", "circle of 12 holes: it has no rows"),
    (CIRCLE, "put a peg at 12 o'clock", "already filled"),
    (demo_scene(filled=[]), "fill the holes adjacent to the filled one", "no filled hole"),
    (DEMO, f"put the pen in mark {hole(DEMO, 0, 1)}", "only pegs go into holes"),
    (DEMO, "put the pen in the top left corner", "is 2 (blue rod); pegs for the holes takes peg"),
    (DEMO, "fill the diagonal from the top left to the top right", "not the two ends of a diagonal"),
])
def test_infeasible_with_reason(scene, command, why):
    inst = ROUTER.route(command, scene)
    assert inst.status == "infeasible", inst
    assert why in inst.reason


def test_ok_instances_pass_the_schema_and_explain_themselves():
    inst = ROUTER.route("press the red button, then put the biggest cube on the plate", TABLE)
    assert "'the biggest cube' -> 4 (red box)" in inst.reasoning
    from semkin.semantics import InstanceSchema

    assert InstanceSchema(TABLE).validate(inst.to_json()) == inst
