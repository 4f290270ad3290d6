"""Task capabilities end to end in physics (issue 12): each test writes a small scene, runs one command
through ``run_in_sim`` (perception -> rules router -> whole-task planning -> MuJoCo -> verification) and
judges the result from the simulator's final state."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from semkin.app.session import run_in_sim
from semkin.robot import DEFAULT_ROBOT
from semkin.semantics import RulesRouter


def _scene(tmp_path: Path, *objects: str) -> Path:
    p = tmp_path / "scene.yaml"
    p.write_text("objects:\n" + "".join(f"  - {o}\n" for o in objects))
    return p


def _upright(quaternion: list[float]) -> bool:
    w, x, y, _z = quaternion
    return 1 - 2 * (x * x + y * y) > np.cos(np.radians(5))


def test_the_gripper_takes_objects_up_to_46_mm_across() -> None:
    assert abs(DEFAULT_ROBOT.gripper.usable_opening_m - 0.046) < 1e-9


def test_a_45_mm_cube_is_picked_and_placed_on_a_plate(tmp_path: Path) -> None:
    scene = _scene(tmp_path,
                   "{id: cube, kind: box, color: blue, size: [0.045, 0.045, 0.045], pose: [0.45, 0.12, 0.0, 0.3]}",
                   "{id: plate, kind: plate, color: white, size: [0.16, 0.12, 0.006], pose: [0.5, -0.15, 0.0, 0.0]}")
    r = run_in_sim(scene, "put the blue cube on the white plate", RulesRouter())
    assert r.status == "succeeded", r.failure
    after = r.evaluation["after"]["objects"]["cube"]
    x, y, z = after["position"]
    assert abs(x - 0.5) < 0.06 and abs(y + 0.15) < 0.05 and abs(z - 0.006) < 0.003, after
    assert _upright(after["quaternion"]), after
    assert [e["type"] for e in r.evaluation["events"]] == ["grasp", "release"]


def test_a_46_mm_cylinder_goes_into_a_tray_and_a_49_mm_box_is_refused_at_planning(tmp_path: Path) -> None:
    scene = _scene(tmp_path,
                   "{id: can, kind: cylinder, color: red, size: [0.046, 0.046, 0.06], pose: [0.42, 0.15, 0.0, 0.0]}",
                   "{id: tray, kind: tray, color: gray, size: [0.16, 0.14, 0.04], pose: [0.55, -0.15, 0.0, 0.0]}",
                   "{id: big, kind: box, color: green, size: [0.049, 0.049, 0.04], pose: [0.60, 0.15, 0.0, 0.0]}")
    r = run_in_sim(scene, "put the red cylinder in the gray tray", RulesRouter())
    assert r.status == "succeeded", r.failure
    x, y, z = r.evaluation["after"]["objects"]["can"]["position"]
    assert abs(x - 0.55) < 0.06 and abs(y + 0.15) < 0.05 and z < 0.01
    r = run_in_sim(scene, "put the green box in the gray tray", RulesRouter())
    assert r.status == "failed" and r.failure is not None and r.failure.gate == "planning"
    assert "usable opening 0.046 m" in r.failure.message
    assert r.evaluation["events"] == []
