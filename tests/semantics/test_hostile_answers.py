"""Issue 14: hostile or careless router output. Each test is one broken promise, its example literal."""

from __future__ import annotations

import json

import pytest

from semkin.semantics import InstanceSchema, InstanceValidationError, RulesRouter
from semkin.semantics.limits import RouterLimits
from tests.semantics.scenes import demo_scene, tabletop_scene

SCENE = demo_scene()
SCHEMA = InstanceSchema(SCENE)
BUTTON, PEN, PLATE, BOARD = 1, 2, 3, 4
PEG = next(m.id for m in SCENE.marks if m.shape == "peg")
EMPTY_HOLE = next(m.id for m in SCENE.marks if m.shape == "hole" and not m.filled)


def _err(data) -> InstanceValidationError:
    with pytest.raises(InstanceValidationError) as e:
        SCHEMA.validate(data)
    return e.value


def _press(v) -> dict:
    return {"status": "ok", "steps": [{"primitive": "button_press", "press": v}]}


def _push(distance) -> dict:
    return {"status": "ok", "steps": [{"primitive": "push", "object": PEN, "direction": "left", "distance": distance}]}


@pytest.mark.parametrize("bad", ["²", " 1", "#1", "１", "1", True, 1.0, [1], {"id": 1}, None])
def test_mark_ids_are_integers_never_coerced(bad):
    e = _err(_press(bad))
    assert e.issues[0].slot == "press" and "not a mark id" in str(e)
    assert SCHEMA.validate(_press(BUTTON)).steps[0]["press"] == BUTTON


@pytest.mark.parametrize("bad", ["²", " 7", "#2", "７"])
def test_candidate_ids_are_integers(bad):
    e = _err({"status": "clarify", "reason": "which?", "candidates": [bad], "steps": []})
    assert "is not a mark id" in str(e)


def test_huge_and_non_finite_numbers_are_validation_errors():
    # A distance of 1 followed by 400 zeros overflowed float(): now an issue naming the slot.
    text = ('{"status": "ok", "steps": [{"primitive": "push", "object": ' + str(PEN)
            + ', "direction": "left", "distance": 1' + "0" * 400 + "}]}")
    e = _err(text)
    assert e.issues[0].slot == "distance" and "not a finite number" in str(e)
    for bad in (10 ** 400, 1e400, float("nan"), float("-inf"), "0.1", True):
        assert _err(_push(bad)).issues[0].slot == "distance"
    e = _err(_push(0.5))
    assert "out of range [0.01, 0.25] m" in str(e)
    assert SCHEMA.validate(_push(0.1)).steps[0]["distance"] == 0.1
    # Digits beyond Python's int-string limit are refused by the parser, not raised as ValueError.
    _err('{"status": "ok", "steps": [{"primitive": "push", "object": 2, "direction": "left", "distance": 1'
         + "0" * 5000 + "}]}")


@pytest.mark.parametrize("step", [
    {"primitive": ["push"]},  # a primitive given as a list was unhashable
    {"primitive": {"name": "home"}},
    {"primitive": "push", "object": PEN, "direction": ["left"], "distance": 0.1},
    {"primitive": "push", "object": PEN, "direction": {"d": "left"}, "distance": [0.1]},
    {"primitive": "button_press", "press": BUTTON, "slots": [1]},
])
def test_unknown_value_shapes_are_issues_not_exceptions(step):
    _err({"status": "ok", "steps": [step]})


def test_top_level_odd_shapes():
    for data in ([], "steps: 5", {"status": ["ok"], "steps": []}, {"status": "ok", "steps": {"a": 1}},
                 {"status": "ok", "reasoning": ["x"], "steps": [{"primitive": "home"}]}, {"steps": [1, None, "x"]}):
        _err(data)


def test_self_contradictions_are_refused():
    schema = InstanceSchema(tabletop_scene())  # 3: small red cube, 5: blue cube (each a pick and a place target)
    e = pytest.raises(InstanceValidationError, schema.validate, {"status": "ok", "steps": [
        {"primitive": "pick_and_place", "pick_frame": 3, "place_frame": 3}]}).value
    assert "on itself" in str(e)
    # Placing an object on something that (by an earlier step) rests on it.
    e2 = pytest.raises(InstanceValidationError, schema.validate, {"status": "ok", "steps": [
        {"primitive": "pick_and_place", "pick_frame": 3, "place_frame": 5},
        {"primitive": "pick_and_place", "pick_frame": 5, "place_frame": 3}]}).value
    assert "rests on" in str(e2) and e2.issues[0].step == 2
    # Two pegs into the one empty hole.
    pegs = [m.id for m in SCENE.marks if m.shape == "peg"]
    e3 = _err({"status": "ok", "steps": [
        {"primitive": "pick_and_place", "pick_frame": pegs[0], "place_frame": EMPTY_HOLE},
        {"primitive": "pick_and_place", "pick_frame": pegs[1], "place_frame": EMPTY_HOLE}]})
    assert "already filled" in str(e3)


def test_placing_an_object_on_what_rests_on_it_where_the_scene_tells():
    from semkin.semantics.synthetic import ObjectSpec as O
    from semkin.semantics.synthetic import build_scene

    scene = build_scene([O("box", "blue", (0.5, 0.0), (0.06, 0.06, 0.04)),  # 1, under
                         O("box", "red", (0.5, 0.0), (0.03, 0.03, 0.03), z_m=0.04),  # 2, resting on 1
                         O("plate", "white", (0.65, -0.2), (0.15, 0.15, 0.01))])  # 3
    schema = InstanceSchema(scene)
    e = pytest.raises(InstanceValidationError, schema.validate, {"status": "ok", "steps": [
        {"primitive": "pick_and_place", "pick_frame": 1, "place_frame": 2}]}).value
    assert str(e.issues[0]) == "step 1 (pick_and_place): mark 2 (red box) rests on 1 (blue box)"
    schema.validate({"status": "ok", "steps": [{"primitive": "pick_and_place", "pick_frame": 2, "place_frame": 3},
                                               {"primitive": "pick_and_place", "pick_frame": 1, "place_frame": 2}]})
    inst = RulesRouter().route("put the big box on the small box", scene)
    assert inst.status == "infeasible" and "rests on" in inst.reason


def test_rules_router_refuses_placing_the_small_cube_on_itself():
    inst = RulesRouter().route("pick the small cube and place it on the small cube", tabletop_scene())
    assert inst.status == "infeasible" and "itself" in inst.reason
    ok = RulesRouter().route("stack the small red cube on the blue cube", tabletop_scene())
    assert ok.status == "ok"


def test_steps_per_instance_are_bounded():
    many = {"status": "ok", "steps": [{"primitive": "home"}] * 500}
    e = _err(many)
    assert "500 steps, more than the limit of 64" in str(e) and len(e.issues) == 1
    e = _err({"status": "ok", "steps": [{"primitive": "fly"}] * 64})  # 64 issues: the message shows 20
    assert len(e.issues) == 64 and "... and 44 more issues" in str(e)
    small = InstanceSchema(SCENE, limits=RouterLimits(max_steps=2))
    with pytest.raises(InstanceValidationError):
        small.validate({"status": "ok", "steps": [{"primitive": "home"}] * 3})
    assert len(SCHEMA.validate({"status": "ok", "steps": [{"primitive": "home"}] * 64}).steps) == 64


def test_alias_bomb_answer_is_refused_fast():
    levels = ['a0: &a0 ["x","x","x","x","x","x","x","x","x","x"]']
    for i in range(1, 9):
        levels.append(f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 10) + "]")
    bomb = "status: ok\nsteps: [{primitive: home}]\n" + "\n".join(levels) + "\n"
    assert len(bomb) < 700
    e = _err(bomb)  # refused at the first alias, before any expansion (it took 60 s and 1.4 GB)
    assert "aliases" in str(e)


def test_many_unclosed_think_tags_are_a_validation_error():
    # The old `<think>.*?</think>` regex took about 15 s on this 63 KB answer (quadratic).
    assert "no JSON or YAML mapping" in str(_err("<think>" * 9000))


def test_answer_size_is_bounded_and_errors_are_short():
    five_mb = json.dumps({"status": "ok", "reasoning": "x" * 5_000_000, "steps": [{"primitive": "home"}]})
    e = _err(five_mb)
    assert "more than the limit of 65536 bytes" in str(e) and len(str(e)) < 1000
    # A huge value inside a small-enough answer: the message quotes a bounded piece of it.
    e2 = _err({"status": "ok", "steps": [{"primitive": "push", "object": PEN, "direction": "l" * 5_000_000,
                                          "distance": 0.1}]})
    assert len(str(e2)) < 1000 and "5000000 chars" in str(e2)
    e3 = _err({"status": "ok", "steps": [{"primitive": "home", "k" * 5_000_000: 1}]})
    assert len(str(e3)) < 1000
