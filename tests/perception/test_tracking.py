"""Mark tracking across observations (``semkin.perception.tracking``): pure, on synthetic scenes."""

from __future__ import annotations

from semkin.perception.tracking import track
from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene


def _scene(*objs: O):  # noqa: ANN202
    return build_scene(list(objs))


RED = O("box", "red", (0.45, 0.12), (0.04, 0.04, 0.04))
BLUE = O("box", "blue", (0.55, -0.10), (0.04, 0.04, 0.04))
BLUE2 = O("box", "blue", (0.40, -0.15), (0.04, 0.04, 0.04))


def test_the_same_objects_keep_their_ids_whatever_order_perception_numbers_them() -> None:
    before = _scene(RED, BLUE, BLUE2)
    after = _scene(BLUE2, RED, BLUE)  # perception numbers them 1, 2, 3 in another order
    tr = track(before, after)
    assert tr.new == [] and tr.gone == []
    for m in before.marks:
        again = tr.scene.mark(m.id)
        assert again.color == m.color and abs(again.position[0] - m.position[0]) < 1e-9, m.id


def test_a_nudged_cube_is_re_found_and_two_alike_cubes_are_not_swapped() -> None:
    before = _scene(RED, BLUE, BLUE2)
    nudged = O("box", "blue", (0.55, -0.07), (0.04, 0.04, 0.04))  # 3 cm: no footprint overlap left
    tr = track(before, _scene(BLUE2, nudged, RED))
    blue = next(m.id for m in before.marks if abs(m.position[0] - 0.55) < 1e-6)
    assert abs(tr.scene.mark(blue).position[1] + 0.07) < 1e-9
    assert abs(tr.kept[blue] - 0.03) < 1e-6 and tr.summary(before)["moved_m"] == {str(blue): 0.03}
    other = next(m.id for m in before.marks if abs(m.position[0] - 0.40) < 1e-6)
    assert abs(tr.scene.mark(other).position[0] - 0.40) < 1e-9


def test_where_a_step_put_an_object_finds_it_among_alike_ones() -> None:
    before = _scene(RED, BLUE, BLUE2)
    blue = next(m.id for m in before.marks if abs(m.position[0] - 0.55) < 1e-6)
    moved = O("box", "blue", (0.62, 0.20), (0.04, 0.04, 0.04))  # 31 cm away; another blue cube exists
    tr = track(before, _scene(RED, BLUE2, moved), expected={blue: (0.62, 0.20, 0.04)})
    assert abs(tr.scene.mark(blue).position[1] - 0.20) < 1e-9 and tr.new == [] and tr.gone == []
    tr = track(before, _scene(RED, BLUE2, moved))  # without the expectation: too far for two alike cubes
    assert tr.gone == [blue] and len(tr.new) == 1 and tr.new[0] > max(m.id for m in before.marks)


def test_new_objects_get_new_ids_and_objects_gone_are_reported() -> None:
    before = _scene(RED, BLUE)
    green = O("sphere", "green", (0.40, 0.05), (0.04, 0.04, 0.04))
    tr = track(before, _scene(green, RED), next_id=7)
    red = next(m.id for m in before.marks if m.color == "red")
    blue = next(m.id for m in before.marks if m.color == "blue")
    assert tr.new == [7] and tr.scene.mark(7).color == "green"
    assert tr.gone == [blue] and red in tr.kept
    assert tr.summary(before)["gone"] == [f"{blue} (blue box)"]


def test_a_cube_covered_by_the_one_stacked_on_it_is_reported_under_it() -> None:
    before = _scene(RED, BLUE)
    stack = O("box", "blue", (0.45, 0.12), (0.04, 0.04, 0.08))  # seen from above: one box, blue on top
    tr = track(before, _scene(stack), expected={2: (0.45, 0.12, 0.08)})
    red = next(m.id for m in before.marks if m.color == "red")
    blue = next(m.id for m in before.marks if m.color == "blue")
    assert tr.gone == [red] and tr.covered == {red: blue}
    assert tr.summary(before)["gone"] == [f"{red} (red box): under mark {blue}"]


def test_colour_gates_a_match() -> None:
    before = _scene(RED)
    tr = track(before, _scene(O("box", "green", (0.45, 0.12), (0.04, 0.04, 0.04))))
    assert tr.gone == [1] and tr.new == [2]
