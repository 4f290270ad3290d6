"""push's verification: where the object was seen after the push, and whether it still stands."""

from __future__ import annotations

import numpy as np

from semkin.core.observation import RobotState
from semkin.library import StepCheck, default_library
from semkin.robot import DEFAULT_ROBOT
from semkin.semantics.synthetic import ObjectSpec, build_scene

BEFORE = build_scene([ObjectSpec("cylinder", "red", (0.45, 0.18), (0.034, 0.034, 0.042))])


def _verdict(after_spec: ObjectSpec):  # noqa: ANN202
    after = build_scene([after_spec])
    check = StepCheck(slots={"object": BEFORE.marks[0].id, "direction": "right", "distance": 0.08}, before=BEFORE,
                      after=after, robot_state=RobotState(np.zeros(6), 0.0, 0.0), robot=DEFAULT_ROBOT, executed_ok=True)
    return default_library()["push"].verify(check)


def test_a_push_that_lands_is_verified() -> None:
    v = _verdict(ObjectSpec("cylinder", "red", (0.45, 0.10), (0.034, 0.034, 0.042)))
    assert v.ok and "0.0 cm from where the push should take it" in v.message


def test_a_push_that_tips_the_object_over_fails() -> None:
    v = _verdict(ObjectSpec("rod", "red", (0.45, 0.10), (0.042, 0.034, 0.034)))
    assert not v.ok and "fell over" in v.message


def test_a_push_that_falls_short_fails() -> None:
    v = _verdict(ObjectSpec("cylinder", "red", (0.45, 0.13), (0.034, 0.034, 0.042)))
    assert not v.ok and "3.0 cm from where the push should take it" in v.message
