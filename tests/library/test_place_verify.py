"""pick_and_place's verification into a hole when the re-observation no longer shows the hole."""

from __future__ import annotations

import numpy as np

from semkin.core.observation import RobotState
from semkin.library import StepCheck, default_library
from semkin.robot import DEFAULT_ROBOT
from semkin.semantics.synthetic import ObjectSpec, build_scene

LAYOUT = {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045}
FILLED = tuple((r, c) for r in range(3) for c in range(3) if (r, c) != (1, 0))
BEFORE = build_scene([ObjectSpec("peg", "green", (0.45, 0.20), (0.02, 0.02, 0.05)),
                      ObjectSpec("board", "gray", (0.45, 0.0), (), layout=LAYOUT, filled=FILLED)])
PEG = BEFORE.marks[0]
HOLE = next(m for m in BEFORE.marks if m.shape == "hole" and m.index == (1, 0))
BOARD = next(m for m in BEFORE.marks if m.shape == "board")


def _verdict(peg_xy: tuple[float, float], peg_size: tuple[float, float, float], peg_z: float):  # noqa: ANN202
    # The last peg in, every hole filled: the board shows no hole and is seen as a white box.
    after = build_scene([ObjectSpec("box", "white", (0.45, 0.0), BOARD.extents_m),
                         ObjectSpec("box", "green", peg_xy, peg_size, z_m=peg_z)])
    check = StepCheck(slots={"pick_frame": PEG.id, "place_frame": HOLE.id}, before=BEFORE, after=after,
                      robot_state=RobotState(np.zeros(6), 0.0, 0.0), robot=DEFAULT_ROBOT, executed_ok=True)
    return default_library()["pick_and_place"].verify(check)


def test_a_peg_seen_upright_in_the_place_of_a_hole_no_longer_seen_is_seated() -> None:
    hole_top = float(HOLE.position[2])
    # Seated: its top its height less the hole's depth (the synthetic hole's is 0) less 5 mm above the
    # hole's top, seen as a green box (part of its top).
    v = _verdict((float(HOLE.position[0]) + 0.003, float(HOLE.position[1])), (0.018, 0.014, 0.045), hole_top)
    assert v.ok and "stands in its place" in v.message, v.message


def test_a_peg_lying_at_a_hole_no_longer_seen_is_not_seated() -> None:
    hole_top = float(HOLE.position[2])
    v = _verdict((float(HOLE.position[0]), float(HOLE.position[1])), (0.018, 0.014, 0.011), hole_top)
    assert not v.ok and "no longer seen" in v.message, v.message


def test_a_block_merged_with_a_plate_of_its_colour_is_found_by_the_depth() -> None:
    # colour_match, seeds 500/501 (realistic): the red block on the red plate is one red region after
    # the step, so no red box mark is found there; the new surface above the plate's top shows it.
    import dataclasses

    plate = ObjectSpec("plate", "red", (0.50, -0.10), (0.11, 0.09, 0.006))
    before = build_scene([plate, ObjectSpec("box", "red", (0.40, 0.15), (0.03, 0.025, 0.03))])
    on_plate = build_scene([plate, ObjectSpec("box", "red", (0.505, -0.10), (0.03, 0.025, 0.03), z_m=0.006)])
    beside = build_scene([plate, ObjectSpec("box", "red", (0.50, 0.02), (0.03, 0.025, 0.03))])

    def verdict(after):  # noqa: ANN001, ANN202
        merged = dataclasses.replace(after, marks=(after.marks[0],))  # the block is not a mark of its own
        check = StepCheck(slots={"pick_frame": before.marks[1].id, "place_frame": before.marks[0].id}, before=before,
                          after=merged, robot_state=RobotState(np.zeros(6), 0.0, 0.0), robot=DEFAULT_ROBOT,
                          executed_ok=True)
        return default_library()["pick_and_place"].verify(check)

    v = verdict(on_plate)
    assert v.ok and "new pixels of surface on mark" in v.message, v.message
    v = verdict(beside)
    assert not v.ok and "no red box found on mark" in v.message, v.message
