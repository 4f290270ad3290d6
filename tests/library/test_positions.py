"""Table positions (the ``place_at`` slot): parsing, named locations, validation against the live scene."""

from __future__ import annotations

import math

import numpy as np
import pytest

from semkin.core.errors import ConfigError
from semkin.library.positions import (
    FORMS,
    NAMED_LOCATIONS,
    REACH_MAX_M,
    REACH_MIN_M,
    check_position,
    parse_position,
    resolve_xy,
)
from semkin.semantics import InstanceSchema, InstanceValidationError
from tests.semantics.scenes import demo_scene

SCENE = demo_scene()
PEN = 2


def test_named_locations_are_the_workspace_points_inside_the_reach() -> None:
    assert set(NAMED_LOCATIONS) == {"centre", "left", "right", "forward", "back", "forward_left", "forward_right",
                                    "back_left", "back_right"}
    for name, (x, y) in NAMED_LOCATIONS.items():
        assert REACH_MIN_M - 1e-3 <= math.hypot(x, y) <= REACH_MAX_M + 1e-3, name
        assert 0.25 - 1e-9 <= x <= 0.75 and -0.40 <= y <= 0.40, name
    assert NAMED_LOCATIONS["centre"] == (0.5, 0.0)
    assert NAMED_LOCATIONS["left"][1] > 0 and NAMED_LOCATIONS["right"][1] < 0  # image-left is +y


@pytest.mark.parametrize("text,kind", [("top_left", "named"), ("center", "named"), ("up-right", "named"),
                                       ("xy 0.45 -0.10", "xy"), ("left 0.10 of 4", "offset"),
                                       ("forward_right 0.05 of mark 3", "offset"), ("between 3 and 5", "between")])
def test_position_forms(text: str, kind: str) -> None:
    assert parse_position(text).kind == kind


def test_a_bad_position_names_the_forms() -> None:
    with pytest.raises(ConfigError, match=r"'somewhere' is not one of the forms: a named location \(centre, left"):
        parse_position("somewhere")


@pytest.mark.parametrize("position,why", [
    ("xy 1.20 0.0", "off the workspace"),
    ("xy 0.70 0.38", "out of its reach"),
    ("left 0.10 of 99", "mark 99 is not in the scene"),
    ("left 0.9 of 1", "out of range"),
])
def test_place_at_off_the_table_or_out_of_reach_is_refused_at_validation(position: str, why: str) -> None:
    data = {"status": "ok", "steps": [{"primitive": "place_at", "object": PEN, "position": position}]}
    with pytest.raises(InstanceValidationError, match=why):
        InstanceSchema(SCENE).validate(data)


def test_out_of_reach_inside_the_rectangle_is_refused() -> None:
    p = parse_position("xy 0.74 0.39")
    assert "out of its reach" in (check_position(p, frozenset()) or "")


def test_start_of_a_mark_is_a_position_form() -> None:
    for text in ("start of 4", "start of mark 4", "Start of mark_4"):
        p = parse_position(text)
        assert (p.kind, p.marks) == ("start", (4,)), text
    assert "'start of MARK'" in FORMS


def test_start_of_validates_and_is_refused_for_an_unknown_mark() -> None:
    ok = {"status": "ok", "steps": [{"primitive": "place_at", "object": PEN, "position": "left 0.10 of 1"},
                                    {"primitive": "place_at", "object": PEN, "position": f"start of {PEN}"}]}
    inst = InstanceSchema(SCENE).validate(ok)
    assert inst.steps[1].slots["position"] == f"start of {PEN}"
    bad = {"status": "ok", "steps": [{"primitive": "place_at", "object": PEN, "position": "start of 99"}]}
    with pytest.raises(InstanceValidationError, match="mark 99 is not in the scene"):
        InstanceSchema(SCENE).validate(bad)


def test_start_of_resolves_to_the_recorded_start_not_the_current_pose() -> None:
    p = parse_position("start of 2")
    now = {2: np.array([0.40, 0.10])}
    start = {2: np.array([0.55, -0.05, 0.02])}
    assert np.allclose(resolve_xy(p, now.__getitem__, lambda i: start[i][:2]), [0.55, -0.05])
    assert np.allclose(resolve_xy(p, now.__getitem__), [0.40, 0.10])  # no record: the scene is the first
