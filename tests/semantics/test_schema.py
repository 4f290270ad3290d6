"""The live-scene schema: enums of present marks, errors that name step, slot, value and valid ones."""

from __future__ import annotations

import json

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.semantics import InstanceSchema, InstanceValidationError, Step, TaskInstance
from semkin.semantics.parsing import PayloadError, extract_payload
from tests.semantics.scenes import demo_scene

SCENE = demo_scene()
SCHEMA = InstanceSchema(SCENE)
BUTTON, PEN, PLATE, BOARD = 1, 2, 3, 4
HOLES = [m for m in SCENE.marks if m.shape == "hole"]
EMPTY_HOLE = next(m.id for m in HOLES if not m.filled)
FILLED_HOLE = next(m.id for m in HOLES if m.filled)
PEG = next(m.id for m in SCENE.marks if m.shape == "peg")


def test_mark_slots_are_enums_of_fitting_marks():
    assert SCHEMA.valid_marks("button_press", "press") == (BUTTON,)
    assert PEN in SCHEMA.valid_marks("pick_and_place", "pick_frame")
    place = SCHEMA.valid_marks("pick_and_place", "place_frame")
    assert PLATE in place and EMPTY_HOLE in place
    assert FILLED_HOLE not in place  # a filled hole is no place target
    assert BOARD not in place and BUTTON not in place
    assert not set(SCHEMA.valid_marks("pick_and_place", "pick_frame")) & {h.id for h in HOLES}


def test_json_schema_lists_primitives_slots_and_marks():
    js = SCHEMA.json_schema()
    json.dumps(js)
    assert js["properties"]["status"]["enum"] == ["ok", "clarify", "infeasible"]
    steps = {s["title"]: s for s in js["properties"]["steps"]["items"]["anyOf"]}
    assert set(steps) == {"home", "button_press", "pick_and_place", "push", "place_at"}
    assert steps["button_press"]["properties"]["press"]["enum"] == [BUTTON]
    assert steps["push"]["properties"]["direction"]["enum"] == ["left", "right", "forward", "back", "forward_left",
                                                                 "forward_right", "back_left", "back_right"]
    assert steps["push"]["properties"]["distance"]["maximum"] == 0.25
    assert steps["pick_and_place"]["required"] == ["primitive", "pick_frame", "place_frame"]
    assert all(s["additionalProperties"] is False for s in steps.values())


def test_primitive_without_fitting_marks_is_left_out():
    from tests.semantics.scenes import circle_scene

    js = InstanceSchema(circle_scene()).json_schema()
    titles = [s["title"] for s in js["properties"]["steps"]["items"]["anyOf"]]
    assert "button_press" not in titles and "home" in titles
    with pytest.raises(InstanceValidationError, match=r"press.*none \(no button in the scene\)"):
        InstanceSchema(circle_scene()).validate({"status": "ok", "steps": [{"primitive": "button_press", "press": 1}]})


def _err(data) -> InstanceValidationError:
    with pytest.raises(InstanceValidationError) as e:
        SCHEMA.validate(data)
    return e.value


def test_rejects_hallucinated_mark_listing_valid_ones():
    e = _err({"status": "ok", "steps": [{"primitive": "home"}, {"primitive": "button_press", "press": 99}]})
    (issue,) = e.issues
    assert (issue.step, issue.primitive, issue.slot, issue.value) == (2, "button_press", "press", 99)
    assert issue.valid == (BUTTON,)
    assert "step 2 (button_press) slot 'press': mark 99 is not in the scene; valid: 1 (red button)" in str(e)


def test_rejects_mark_of_wrong_shape_and_filled_hole():
    e = _err({"status": "ok", "steps": [{"primitive": "pick_and_place", "pick_frame": BOARD, "place_frame": FILLED_HOLE}]})
    msgs = [str(i) for i in e.issues]
    assert any(f"mark {BOARD} is a board; pick_frame takes box | cylinder | sphere | rod | peg" in m for m in msgs)
    assert any(f"mark {FILLED_HOLE} is a filled hole" in m and str(EMPTY_HOLE) in m for m in msgs)


def test_rejects_unknown_primitive_listing_primitives():
    (issue,) = _err({"status": "ok", "steps": [{"primitive": "teleport", "to": 3}]}).issues
    assert issue.slot == "primitive" and issue.value == "teleport"
    assert set(issue.valid) == {"home", "button_press", "pick_and_place", "push", "place_at"}
    assert ("unknown primitive 'teleport'; primitives: 'button_press', 'home', 'pick_and_place', 'place_at', 'push'"
            in str(issue))


def test_rejects_missing_and_unknown_slot():
    e = _err({"status": "ok", "steps": [{"primitive": "pick_and_place", "pick_frame": PEN, "target": PLATE}]})
    by_slot = {i.slot: i for i in e.issues}
    assert "missing slot" in str(by_slot["place_frame"]) and PLATE in by_slot["place_frame"].valid
    assert "unknown slot 'target'; slots of pick_and_place: 'pick_frame', 'place_frame'" in str(by_slot["target"])


def test_rejects_enum_and_number_out_of_range():
    e = _err({"status": "ok", "steps": [{"primitive": "push", "object": PEN, "direction": "up", "distance": 0.5}]})
    msgs = "\n".join(str(i) for i in e.issues)
    assert "'up' is not one of 'left', 'right', 'forward', 'back', 'forward_left'" in msgs
    assert "0.5 m is out of range [0.01, 0.25] m" in msgs


def test_status_rules():
    assert "needs a reason" in str(_err({"status": "clarify", "reason": "", "steps": []}))
    assert "at least one step" in str(_err({"status": "ok", "steps": []}))
    assert "must have no steps" in str(_err({"status": "infeasible", "reason": "x", "steps": [{"primitive": "home"}]}))
    assert "status 'maybe'" in str(_err({"status": "maybe", "reason": "x"}))
    assert "candidate 77 is not a mark" in str(_err({"status": "clarify", "reason": "which?", "candidates": [77]}))
    ok = SCHEMA.validate({"status": "clarify", "reason": "which?", "candidates": [PEN, PLATE], "steps": []})
    assert ok.candidates == [PEN, PLATE]


def test_accepts_text_in_fences_and_never_coerces_types():
    text = ("Sure! Here is the plan:\n```yaml\nstatus: ok\nreason: ''\nreasoning: pen is 2\nsteps:\n"
            f"  - {{primitive: pick_and_place, pick_frame: {PEN}, place_frame: {PLATE}}}\n"
            "  - {primitive: push, object: 2, direction: left, distance: 0.1}\n```\n")
    # A mark id given as a string is refused, not coerced (the schema says integer).
    assert "is not a mark id" in str(_err(text.replace(f"pick_frame: {PEN}", f"pick_frame: '{PEN}'")))
    inst = SCHEMA.validate(text)
    assert inst.steps[0] == Step(primitive="pick_and_place", slots={"pick_frame": PEN, "place_frame": PLATE})
    assert inst.steps[1]["distance"] == 0.1
    assert SCHEMA.validate('{"status": "ok", "steps": [{"primitive": "home"}]}').steps[0].primitive == "home"
    assert "no JSON or YAML mapping" in str(_err("I cannot help with that."))


def test_extract_payload_forms():
    assert extract_payload('```json\n{"a": 1}\n```') == {"a": 1}
    assert extract_payload('<think>hmm {no}</think> {"a": 2}') == {"a": 2}
    assert extract_payload('The answer is {"a": 3} as JSON.') == {"a": 3}
    assert extract_payload("a: 4\nb: [1, 2]") == {"a": 4, "b": [1, 2]}
    with pytest.raises(PayloadError):
        extract_payload("")


def test_every_issue_is_reported_at_once():
    e = _err({"status": "ok", "steps": [{"primitive": "button_press", "press": 42}, {"primitive": "fly"},
                                        {"primitive": "push", "object": PEN}]})
    assert [i.step for i in e.issues] == [1, 2, 3, 3]


_valid_step = st.one_of(
    st.just({"primitive": "home"}),
    st.just({"primitive": "button_press", "press": BUTTON}),
    st.builds(lambda p, t: {"primitive": "pick_and_place", "pick_frame": p, "place_frame": t},
              st.sampled_from(SCHEMA.valid_marks("pick_and_place", "pick_frame")),
              st.sampled_from(SCHEMA.valid_marks("pick_and_place", "place_frame"))),
    st.builds(lambda o, d, x: {"primitive": "push", "object": o, "direction": d, "distance": x},
              st.sampled_from(SCHEMA.valid_marks("push", "object")), st.sampled_from(["left", "right", "forward", "back"]),
              st.floats(0.01, 0.25)),
)


@settings(max_examples=60, deadline=None)
@given(steps=st.lists(_valid_step, min_size=1, max_size=6), reasoning=st.text(max_size=40))
def test_round_trip_json_yaml(steps, reasoning):
    data = {"status": "ok", "reason": "", "reasoning": reasoning, "steps": steps}
    if SCHEMA.contradictions([Step.model_validate(x) for x in steps]):  # e.g. a rod into a hole
        with pytest.raises(InstanceValidationError):
            SCHEMA.validate(data)
        return
    inst = SCHEMA.validate(data)
    assert TaskInstance.from_json(inst.to_json()) == inst
    assert TaskInstance.from_yaml(inst.to_yaml()) == inst
    assert SCHEMA.validate(inst.to_yaml()) == inst
    assert yaml.safe_load(inst.to_yaml())["steps"] == steps
