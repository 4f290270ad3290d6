"""The wordings of the paper study's wider families (``semkin.bench.wide_families``) routed by the rules
router on their generated scenes, as perception would mark them (synthetic marks from the scene file:
mesh objects are ``object``s, pegboards get their holes). Every family's wording must be read
(``ok``), except three honest refusals: ``colour_match`` draws a distractor block of a colour no plate
has, and "put every block on the plate of its colour" then presupposes a plate it lacks (refused,
naming the colour); ``mesh`` scenes hold several meshes, and perception calls all of them ``object``,
so "the screwdriver" among them is a clarify; ``corners`` may move a peg "to the bottom right corner" with a
pegboard in view, where the corner is the board's (``rules/pegboard.py``) and its hole is filled."""

from __future__ import annotations

import numpy as np
import pytest

from semkin.bench import wide_families as W
from semkin.semantics import RulesRouter
from semkin.semantics.synthetic import ObjectSpec, build_scene
from semkin.sim.scene_file import parse_scene

ROUTER = RulesRouter()
DRAWS = 6
REFUSALS = {"colour_match": ("infeasible", "no plate is"), "mesh": ("clarify", "fits"),
            "corners": ("infeasible", "already filled")}


def perceived(data):
    objs = []
    for o in parse_scene(data).objects:
        if o.kind == "screen":
            continue
        x, y, _, yaw = o.pose
        if o.kind == "pegboard":
            filled = tuple(tuple(f) if isinstance(f, list | tuple) else f for f in (o.filled or []))
            objs.append(ObjectSpec("board", o.color, (x, y), (), yaw=yaw, layout=o.layout.model_dump(), filled=filled))
            continue
        a, b, c = o.size or (0.04, 0.04, 0.04)
        objs.append(ObjectSpec({"mesh": "object"}.get(o.kind, o.kind), o.color, (x, y), (max(a, b), min(a, b), c), yaw=yaw))
    return build_scene(objs)


def trials(family, seed=5):
    rng = np.random.default_rng(seed)
    out, tries = [], 0
    while len(out) < DRAWS and tries < 300:
        tries += 1
        t = W.GENERATORS[family](rng, len(out), seed)
        if t is not None:
            out.append(t)
    return out


@pytest.mark.parametrize("family", [f for f in W.WIDE_FAMILIES if f != "boards_any"])  # boards_any: the pegboard language
def test_wide_family_wordings_are_read(family):
    bad = []
    for t in trials(family):
        inst = ROUTER.route(t.command, perceived(t.scene))
        if inst.status == "ok":
            continue
        status, words = REFUSALS.get(family, ("ok", ""))
        if inst.status != status or words not in (inst.reason or ""):
            bad.append(f"{t.command!r}: {inst.status} {inst.reason}")
    assert not bad, "\n".join(bad)
