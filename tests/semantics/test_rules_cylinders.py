"""A peg is a small cylinder: perception splits them by width alone, the words do not."""

from __future__ import annotations

from semkin.library import PlacedOn, Pushed
from semkin.semantics import RulesRouter, SymbolicWorld, reaches
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene

ROUTER = RulesRouter()

# 1 white cylinder (34 mm), 2 white "peg" (a 24 mm cylinder perception calls a peg), 3-4 brown pegs, 5 tray
SCENE = build_scene([
    O("cylinder", "white", (0.55, 0.09), (0.034, 0.034, 0.06)),
    O("peg", "white", (0.64, -0.18), (0.024, 0.024, 0.048)),
    O("peg", "brown", (0.40, -0.20), (0.02, 0.02, 0.055)),
    O("peg", "brown", (0.45, -0.22), (0.02, 0.02, 0.055)),
    O("tray", "gray", (0.45, 0.20), (0.15, 0.10, 0.04)),
])


def test_a_comparison_ranks_pegs_among_cylinders():
    inst = ROUTER.route("pick up the smallest white cylinder and drop it into the bin", SCENE)
    assert reaches(inst, PlacedOn(2, 5), SymbolicWorld.from_scene(SCENE)) is None, inst
    inst = ROUTER.route("put the biggest white cylinder in the tray", SCENE)
    assert reaches(inst, PlacedOn(1, 5), SymbolicWorld.from_scene(SCENE)) is None, inst


def test_the_cylinder_is_the_one_perception_calls_a_cylinder():
    inst = ROUTER.route("push the cylinder back 5 cm", SCENE)
    assert reaches(inst, Pushed(1, "back", 0.05), SymbolicWorld.from_scene(SCENE)) is None, inst
    inst = ROUTER.route("slide the can left 4 cm", SCENE)
    assert inst.status == "ok" and inst.steps[0]["object"] == 1


def test_a_peg_only_cylinder_is_still_found():
    only_pegs = build_scene([O("peg", "white", (0.60, -0.10), (0.024, 0.024, 0.048)),
                             O("tray", "gray", (0.45, 0.20), (0.15, 0.10, 0.04))])
    inst = ROUTER.route("put the white cylinder in the tray", only_pegs)
    assert reaches(inst, PlacedOn(1, 2), SymbolicWorld.from_scene(only_pegs)) is None, inst


def test_a_peg_is_no_can():
    only_pegs = build_scene([O("peg", "yellow", (0.60, -0.10), (0.024, 0.024, 0.048)),
                             O("tray", "gray", (0.45, 0.20), (0.15, 0.10, 0.04))])
    inst = ROUTER.route("put the yellow can in the tray", only_pegs)
    assert inst.status == "infeasible" and "no yellow can" in inst.reason


def test_pegs_are_not_cans_for_peg_words():
    # the 34 mm cylinder is no peg: the biggest peg is the white one
    inst = ROUTER.route("put the biggest peg in the tray", SCENE)
    assert reaches(inst, PlacedOn(2, 5), SymbolicWorld.from_scene(SCENE)) is None, inst
