"""Circle boards in the paper study's words: "the first N empty holes clockwise from 12 o'clock",
o'clock lists, "the next N holes", "the first N holes"; the order of the steps is the order asked for."""

from __future__ import annotations

import pytest

from semkin.library import FilledHoles
from semkin.semantics import RulesRouter, SymbolicWorld, reaches
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene

ROUTER = RulesRouter()


def circle(holes: int = 12, filled=(), pegs: int = 6, yaw: float = 0.0):
    objs = [O("board", "white", (0.60, 0.0), (), yaw=yaw, layout={"type": "circle", "holes": holes, "radius": 0.08},
              filled=list(filled))]
    objs += [O("peg", "red", (0.35 + 0.035 * i, -0.35), (0.015, 0.015, 0.04)) for i in range(pegs)]
    return build_scene(objs)


def grid(filled=((2, 2),), pegs: int = 8):
    objs = [O("board", "brown", (0.60, -0.05), (), layout={"type": "grid", "rows": 5, "cols": 5, "pitch": 0.04},
              filled=list(filled))]
    objs += [O("peg", "yellow", (0.32 + 0.035 * i, -0.35), (0.015, 0.015, 0.04)) for i in range(pegs)]
    return build_scene(objs)


def indices(scene, inst):
    idx = {m.id: m.index for m in scene.marks}
    return [idx[s["place_frame"]] for s in inst.steps]


def route_ok(scene, command, expected):
    """The plan inserts pegs into exactly ``expected`` (indices), in that order, and reaches it symbolically."""
    inst = ROUTER.route(command, scene)
    assert inst.status == "ok", inst
    assert all(s.primitive == "pick_and_place" for s in inst.steps)
    got = indices(scene, inst)
    want = [e if isinstance(e, tuple) else (e,) for e in expected]
    assert got == want, f"{command!r}: {got} != {want}"
    goal = FilledHoles(frozenset(m.id for m in scene.marks if m.shape == "hole" and m.index in want))
    assert reaches(inst, goal, SymbolicWorld.from_scene(scene)) is None
    return inst


FILLED_0_4 = circle(filled=(0, 4))

ORDERED = [
    # the paper study's phrasings
    ("fill the first 3 empty holes clockwise from 12 o'clock", (1, 2, 3)),
    ("fill the first 2 empty holes counter-clockwise from 12 o'clock", (11, 10)),
    ("fill the first 4 empty holes clockwise from 12 o'clock", (1, 2, 3, 5)),
    ("fill the first 3 empty holes counter-clockwise from 12 o'clock", (11, 10, 9)),
    ("put pegs in the first 3 empty holes clockwise from 12 o'clock", (1, 2, 3)),
    ("insert pegs into the first 2 empty holes counter-clockwise from 12 o'clock", (11, 10)),
    ("fill up the first 2 empty holes clockwise from 12 o'clock", (1, 2)),
    # neighbours
    ("fill the next 3 holes clockwise", (1, 2, 3)),
    ("fill the next two holes counterclockwise", (11, 10)),
    ("fill 3 empty holes clockwise starting at 3 o'clock", (3, 5, 6)),
    ("fill 2 empty holes counter-clockwise starting at 6 o'clock", (6, 5)),
    ("fill the next two empty holes going clockwise from the 6 o'clock hole", (6, 7)),
    ("fill the first 4 holes counterclockwise starting at 9 o'clock", (9, 8, 7, 6)),
    ("put a peg in the first empty hole clockwise from 3 o'clock", (3,)),
    ("fill 3 holes anticlockwise from 2 o'clock", (2, 1, 11)),
]


@pytest.mark.parametrize("command,expected", ORDERED, ids=[c for c, _ in ORDERED])
def test_ordered_circle_phrasings(command, expected):
    route_ok(FILLED_0_4, command, expected)


def test_first_n_holes_when_none_is_filled():
    c = circle(filled=(6,))
    route_ok(c, "fill the first three holes", (0, 1, 2))
    route_ok(c, "fill the first 4 holes counterclockwise", (0, 11, 10, 9))
    route_ok(c, "fill the first 3 holes clockwise", (0, 1, 2))


def test_first_n_holes_with_a_filled_one_among_them_is_a_question():
    # "the first 3 holes" are 0 (filled), 1, 2: just 1 and 2, or the first three empty ones (1, 2, 3)?
    inst = ROUTER.route("fill the first three holes", FILLED_0_4)
    assert inst.status == "clarify" and not inst.steps
    assert "first 3 empty holes" in inst.reason
    ids = {m.index[0]: m.id for m in FILLED_0_4.marks if m.shape == "hole"}
    assert set(inst.candidates) == {ids[1], ids[2], ids[3]}
    assert ROUTER.route("fill the first 4 holes counterclockwise", FILLED_0_4).status == "clarify"


CLOCK_LISTS = [
    ("insert pegs into the holes at 3, 6 and 9 o'clock", (3, 6, 9)),
    ("fill the holes at 3, 6 and 9 o'clock", (3, 6, 9)),
    ("fill the holes at 3 and 9 o'clock", (3, 9)),
    ("put pegs in the holes at 3 o'clock, 6 o'clock, and 9 o'clock", (3, 6, 9)),
    ("put pegs at 2, 5 and 8 o'clock", (2, 5, 8)),
    ("fill the holes at 12 and 6 o'clock", (0, 6)),
]


@pytest.mark.parametrize("command,expected", CLOCK_LISTS, ids=[c for c, _ in CLOCK_LISTS])
def test_clock_lists(command, expected):
    route_ok(circle(filled=(1,)), command, expected)


def test_clock_list_skips_filled_and_refuses_when_all_are():
    route_ok(circle(filled=(3,)), "insert pegs into the holes at 3, 6 and 9 o'clock", (6, 9))
    inst = ROUTER.route("fill the holes at 3, 6 and 9 o'clock", circle(filled=(3, 6, 9)))
    assert inst.status == "infeasible" and "already filled" in inst.reason


def test_clock_on_other_circles():
    # 8 holes at 0, 45, 90, ... deg: 3 / 6 / 9 o'clock are holes 2 / 4 / 6; 1 o'clock (30 deg) is hole 1 (45 deg)
    c8 = circle(holes=8)
    route_ok(c8, "fill the holes at 3, 6 and 9 o'clock", (2, 4, 6))
    route_ok(c8, "put a peg at 1 o'clock", (1,))
    route_ok(c8, "fill 3 holes clockwise starting at 3 o'clock", (2, 3, 4))
    # 6 holes at 0, 60, ... deg: 1 o'clock (30 deg) is half way between holes 0 and 1: ask
    c6 = circle(holes=6)
    ids = {m.index[0]: m.id for m in c6.marks if m.shape == "hole"}
    for cmd in ("put a peg at 1 o'clock", "fill 2 holes clockwise starting at 1 o'clock"):
        inst = ROUTER.route(cmd, c6)
        assert inst.status == "clarify" and "half way" in inst.reason
        assert set(inst.candidates) == {ids[0], ids[1]}
    route_ok(c6, "put a peg at 2 o'clock", (1,))


def test_turned_board_counts_from_hole_0():
    # A ring turned by 11 deg: hole 0 is still the one nearest 12 o'clock (perception indexes a ring from
    # the hole nearest image-up), so o'clock words, read on the turned ring, start at it.
    c = circle(filled=(), yaw=0.2)
    route_ok(c, "fill the first 3 empty holes clockwise from 12 o'clock", (0, 1, 2))
    route_ok(c, "fill the first 2 empty holes counter-clockwise from 12 o'clock", (0, 11))


def test_first_n_on_a_grid_reads_row_by_row():
    g = grid()
    route_ok(g, "fill the first three holes", ((0, 0), (0, 1), (0, 2)))
    route_ok(g, "fill the first 3 empty holes of the middle row", ((2, 0), (2, 1), (2, 3)))
    assert ROUTER.route("fill the first 3 holes of the middle column", g).status == "clarify"
    inst = ROUTER.route("fill the holes at 3 and 9 o'clock", g)
    assert inst.status == "infeasible" and "circular board" in inst.reason


@pytest.mark.parametrize("scene,command,why", [
    (circle(pegs=2), "fill the first 3 empty holes clockwise from 12 o'clock", "only 2 loose pegs"),
    (circle(holes=4, pegs=6), "fill the first 5 empty holes clockwise", "only 4 empty holes"),
    (circle(), "fill the first holes", "'first'"),
    (circle(), "fill the holes at 3 or 9 o'clock", "I do not understand '3 or'"),
])
def test_refusals_with_reason(scene, command, why):
    inst = ROUTER.route(command, scene)
    assert inst.status == "infeasible", inst
    assert why in inst.reason
