"""The motion bench's ``press_realistic`` family: its cases are valid scenes with the pressed button
among them, and its judge counts a press of the wrong button or a double press as a failure."""

from __future__ import annotations

import numpy as np

from semkin.bench.motion_bench import case_press_realistic, judge_press
from semkin.sim.scene_file import SceneSpec


def test_cases_are_valid_scenes_on_drawn_sensor_seeds() -> None:
    rng = np.random.default_rng(5)
    seeds = set()
    for _ in range(12):
        case = case_press_realistic(rng)
        spec = SceneSpec.model_validate({"objects": case["objects"]})
        target = next(o for o in spec.objects if o.id == case["target"])
        assert target.kind == "button" and case["sensor"] == "realistic"
        assert case["steps"] == [{"primitive": "button_press", "press": ("button", target.color)}]
        assert sum(o.kind == "button" and o.color == target.color for o in spec.objects) == 1
        seeds.add(case["sensor_seed"])
    assert len(seeds) == 12


def test_the_judge_wants_one_press_of_the_target_only() -> None:
    case = {"target": "a"}
    assert judge_press(case, {"buttons": {"a": {"presses": 1}, "b": {"presses": 0}}}) == (True, 1.0)
    assert not judge_press(case, {"buttons": {"a": {"presses": 0}, "b": {"presses": 0}}})[0]
    assert not judge_press(case, {"buttons": {"a": {"presses": 2}, "b": {"presses": 0}}})[0]
    assert not judge_press(case, {"buttons": {"a": {"presses": 1}, "b": {"presses": 1}}})[0]
