"""Task capabilities end to end in physics (issue 12): each test writes a small scene, runs one command
through ``run_in_sim`` (perception -> rules router -> whole-task planning -> MuJoCo -> verification) and
judges the result from the simulator's final state."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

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


def _in_bowl(obj: dict, centre: tuple[float, float], inner_radius_m: float) -> bool:
    x, y, z = obj["position"]
    return bool(np.hypot(x - centre[0], y - centre[1]) < inner_radius_m and z < 0.012 and _upright(obj["quaternion"]))


def test_a_second_and_a_third_object_go_into_a_bowl_that_holds_one(tmp_path: Path) -> None:
    # The green cube starts above the rim and drops into the bowl before the first observation.
    scene = _scene(tmp_path,
                   "{id: bowl, kind: bowl, color: white, size: [0.16, 0.16, 0.05], pose: [0.52, -0.12, 0.0, 0.0]}",
                   "{id: inside, kind: box, color: green, size: [0.04, 0.04, 0.03], pose: [0.52, -0.12, 0.053, 0.0]}",
                   "{id: red, kind: box, color: red, size: [0.035, 0.035, 0.035], pose: [0.40, 0.10, 0.0, 0.2]}",
                   "{id: can, kind: cylinder, color: yellow, size: [0.035, 0.035, 0.05], pose: [0.56, 0.14, 0.0, 0.0]}")
    r = run_in_sim(scene, "put the red box in the white bowl, then put the yellow cylinder in the white bowl",
                   RulesRouter())
    assert r.status == "succeeded", r.failure
    after = r.evaluation["after"]["objects"]
    for name in ("inside", "red", "can"):
        assert _in_bowl(after[name], (0.52, -0.12), 0.074), (name, after[name])
    xy = {n: np.array(after[n]["position"][:2]) for n in ("inside", "red", "can")}
    assert min(np.linalg.norm(xy[a] - xy[b]) for a, b in (("inside", "red"), ("inside", "can"), ("red", "can"))) > 0.035
    assert all(s.verified for s in r.steps)


def test_a_full_bowl_gives_no_room_and_nothing_moves(tmp_path: Path) -> None:
    scene = _scene(tmp_path,
                   "{id: bowl, kind: bowl, color: white, size: [0.12, 0.12, 0.05], pose: [0.52, -0.12, 0.0, 0.0]}",
                   "{id: in1, kind: box, color: green, size: [0.04, 0.04, 0.03], pose: [0.545, -0.12, 0.053, 0.0]}",
                   "{id: in2, kind: box, color: purple, size: [0.04, 0.04, 0.03], pose: [0.495, -0.12, 0.053, 0.0]}",
                   "{id: red, kind: box, color: red, size: [0.035, 0.035, 0.035], pose: [0.40, 0.10, 0.0, 0.2]}")
    r = run_in_sim(scene, "put the red box in the white bowl", RulesRouter())
    assert r.status == "failed" and r.failure is not None
    bowl = next(k for k, m in r.marks.items() if m["shape"] == "bowl")
    assert f"no room in mark {bowl} (white bowl) for the red box" in r.failure.message, r.failure.message
    assert r.failure.gate == "translation" and r.failure.message.startswith("step 1 (pick_and_place")
    assert r.evaluation["events"] == [] and r.planning == {}, "refused at binding, before any motion is planned"


def test_what_earlier_steps_put_in_a_bowl_counts_for_the_later_ones(tmp_path: Path) -> None:
    # A 9 cm bowl holds one 3.5 cm cube and no second one beside it (a 12 cm bowl holds two, packed
    # side by side: ``free_spot``'s ``pack``).
    scene = _scene(tmp_path,
                   "{id: bowl, kind: bowl, color: white, size: [0.09, 0.09, 0.05], pose: [0.52, -0.12, 0.0, 0.0]}",
                   "{id: red, kind: box, color: red, size: [0.035, 0.035, 0.035], pose: [0.40, 0.10, 0.0, 0.2]}",
                   "{id: blue, kind: box, color: blue, size: [0.035, 0.035, 0.035], pose: [0.50, 0.15, 0.0, 0.0]}")
    r = run_in_sim(scene, "put the red box in the white bowl, then put the blue box in the white bowl", RulesRouter())
    assert r.status == "failed" and r.failure is not None
    assert "step 2" in r.failure.message and "no room in mark" in r.failure.message, r.failure.message
    assert "for the blue box" in r.failure.message
    assert r.evaluation["events"] == [], "nothing moves unless the whole task binds and plans"


class _PushRouter:
    """Pushes the one object of the scene (the rules router says diagonals too; this keeps the test on motion)."""

    name = "push-one"

    def __init__(self, direction: str, distance_m: float) -> None:
        self.direction, self.distance_m = direction, distance_m

    def route(self, command: str, scene):  # noqa: ANN001, ANN201
        from semkin.semantics import TaskInstance

        m = scene.marks[0]
        return TaskInstance(steps=[{"primitive": "push", "object": m.id, "direction": self.direction,  # type: ignore[list-item]
                                    "distance": self.distance_m}])


@pytest.mark.parametrize("obj,direction,distance_m", [
    ("{id: o, kind: box, color: blue, size: [0.04, 0.05, 0.04], pose: [0.46, -0.03, 0.0, 0.3]}", "forward_left", 0.08),
    ("{id: o, kind: cylinder, color: red, size: [0.042, 0.042, 0.036], pose: [0.56, 0.06, 0.0, 0.0]}", "back_right", 0.12),
    ("{id: o, kind: bowl, color: white, size: [0.14, 0.14, 0.05], pose: [0.48, 0.05, 0.0, 0.0]}", "right", 0.10),
])
def test_pushes_in_image_directions_land_within_a_centimetre(tmp_path: Path, obj: str, direction: str,
                                                            distance_m: float) -> None:
    from semkin.core.directions import direction_xy

    r = run_in_sim(_scene(tmp_path, obj), "push", _PushRouter(direction, distance_m))
    assert r.status == "succeeded", r.failure
    before, after = r.evaluation["before"]["objects"]["o"], r.evaluation["after"]["objects"]["o"]
    expected = np.array(before["position"][:2]) + direction_xy(direction) * distance_m
    assert np.linalg.norm(np.array(after["position"][:2]) - expected) < 0.01, (before, after)
    assert _upright(after["quaternion"])
    assert [e.type for e in r.events] == ["push"]


class _Fault:
    """Perception with the button's mark raised ``dz_m`` (a cap perceived too high): in the first
    ``times`` perceptions (planning; the re-observations after the step are left as they are), or in
    every observation (``persistent``: a bias the verification cannot tell from the truth)."""

    def __init__(self, dz_m: float = 0.03, persistent: bool = False, times: int = 1) -> None:
        self.calls = 0
        self.dz_m = dz_m
        self.persistent = persistent
        self.times = times

    def __call__(self, scene):  # noqa: ANN001, ANN204
        import dataclasses

        from semkin.core.se3 import SE3

        self.calls += 1
        if self.calls > self.times and not self.persistent:
            return scene
        marks = tuple(dataclasses.replace(m, world_T_mark=SE3.from_translation([0, 0, self.dz_m]) @ m.world_T_mark)
                      if m.shape == "button" else m for m in scene.marks)
        return dataclasses.replace(scene, marks=marks)


def _press(tmp_path: Path, fault: _Fault | None, misses: int = 0, sensor: str = "ideal", seed: int = 0):  # noqa: ANN202
    from semkin.app.orchestrator import Orchestrator
    from semkin.bench.faults import FaultySimBackend, PressMiss
    from semkin.execution.sim import SimBackend, SimCamera
    from semkin.sim.scene_file import load_scene
    from semkin.sim.sensor import sensor_config
    from semkin.sim.world import SimWorld

    scene = _scene(tmp_path, "{id: b, kind: button, color: red, size: [0.05, 0.05, 0.03], pose: [0.45, 0.15, 0.0, 0.0]}")
    world = SimWorld(load_scene(scene), sensor=sensor_config(sensor, seed=seed))
    backend = FaultySimBackend(world, PressMiss(times=misses)) if misses else SimBackend(world)
    camera = SimCamera(world)
    orch = Orchestrator(backend, camera, RulesRouter())
    if fault is not None:
        perceive = orch._perceive
        orch._perceive = lambda: fault(perceive())  # type: ignore[method-assign]
    with backend, camera:
        report = orch.run("press the red button")
    presses = world.world_state()["buttons"]["b"]["presses"]
    world.close()
    return report, presses


def test_a_press_is_verified_from_the_depth_the_fingertips_reached(tmp_path: Path) -> None:
    r, presses = _press(tmp_path, None)
    assert r.status == "succeeded", r.failure
    assert presses == 1
    assert "mm below the red button's cap" in r.steps[0].message
    assert r.steps[0].attempts == 1 and r.loop["retries"] == []


def test_a_missed_press_is_caught_by_verification_and_retried_once_from_the_new_observation(tmp_path: Path) -> None:
    r, presses = _press(tmp_path, _Fault(times=1))  # planned on a cap seen too high; re-observed as it is
    assert r.status == "succeeded", r.failure
    assert presses == 1, "the first press stopped above the cap, the retry pressed it"
    assert r.steps[0].attempts == 2 and r.steps[0].verified and r.steps[0].planned_on == 1
    (retry,) = r.loop["retries"]
    assert retry["step"] == 1 and retry["attempt"] == 2 and "a press needs 10 mm" in retry["reason"]
    assert [p["reason"][:16] for p in r.loop["replans"]] == ["retry of step 1:"] and r.loop["replans"][0]["ok"]


def test_a_failed_verification_is_retried_once_then_the_run_stops(tmp_path: Path) -> None:
    r, presses = _press(tmp_path, None, misses=2)  # the arm stops above the cap in both attempts
    assert presses == 0, "the fingers never reached the cap"
    assert r.status == "failed" and r.failure is not None and r.failure.gate == "verification", r.failure
    assert r.steps[0].executed and not r.steps[0].verified and r.steps[0].attempts == 2
    assert "a press needs 10 mm" in r.failure.message and "(after 2 attempts)" in r.failure.message
    assert len(r.loop["retries"]) == 1 and r.loop["observations"] == 3


def test_a_press_planned_on_a_cap_seen_8_mm_too_high_misses_and_fails_verification(tmp_path: Path) -> None:
    """The fingers reach the cap but only 4 mm into its travel (no press in physics): the fingertips'
    depth under the re-observed cap is short of the press point + the sensing budget, so the first
    attempt fails verification; the retry, planned on the new observation, presses it."""
    r, presses = _press(tmp_path, _Fault(0.008))
    (retry,) = r.loop["retries"]
    assert "a press needs 10 mm" in retry["reason"]
    assert presses == 1 and r.status == "succeeded" and r.steps[0].attempts == 2, r.failure


def test_a_cap_seen_3_mm_too_high_in_every_observation_is_still_pressed(tmp_path: Path) -> None:
    """A bias inside the sensing budget, in the plan and the verification alike: the press goes a full
    stroke + the budget below the perceived top, so the cap is pressed and the verdict is right."""
    r, presses = _press(tmp_path, _Fault(0.003, persistent=True))
    assert presses == 1
    assert r.status == "succeeded", r.failure


def test_a_press_with_realistic_sensing_presses_the_button(tmp_path: Path) -> None:
    r, presses = _press(tmp_path, None, sensor="realistic", seed=11)
    assert presses == 1, r.steps[0].message if r.steps else r.failure
    assert r.status == "succeeded", r.failure


def test_the_press_template_goes_a_stroke_plus_the_sensing_budget_below_the_cap() -> None:
    import yaml

    from semkin.library.primitives import button_press as bp

    t = yaml.safe_load((Path(bp.__file__).with_suffix(".yaml")).read_text())
    stages = {s["name"]: s for s in t["stages"][2]["stages"]}
    hover = stages["hover IK"]["generator"]["pose"]["fingertips_m"]
    assert abs(stages["push down"]["max_distance_m"] - hover - bp.PLANNED_DEPTH_M) < 1e-9
    assert abs(stages["come up"]["max_distance_m"] - stages["push down"]["max_distance_m"]) < 1e-9
    assert bp.MIN_PRESS_DEPTH_M < bp.PLANNED_DEPTH_M - 0.001  # room for the spring's tracking lag


class _PlaceAtRouter:
    """place_at of the blue box at a position (``CAN`` stands for the red cylinder's mark id)."""

    name = "place-at"

    def __init__(self, position: str) -> None:
        self.position = position

    def route(self, command: str, scene):  # noqa: ANN001, ANN201
        from semkin.semantics import TaskInstance

        box = next(m.id for m in scene.marks if m.shape == "box")
        can = next(m.id for m in scene.marks if m.shape == "cylinder")
        return TaskInstance(steps=[{"primitive": "place_at", "object": box,  # type: ignore[list-item]
                                    "position": self.position.replace("CAN", str(can))}])


PLACE_AT_SCENE = ("{id: cube, kind: box, color: blue, size: [0.04, 0.04, 0.04], pose: [0.45, 0.12, 0.0, 0.3]}",
                  "{id: can, kind: cylinder, color: red, size: [0.04, 0.04, 0.06], pose: [0.55, -0.10, 0.0, 0.0]}")


@pytest.mark.parametrize("position,expected", [("centre", (0.5, 0.0)), ("left 0.10 of CAN", (0.55, 0.0)),
                                               ("xy 0.40 -0.15", (0.40, -0.15))])
def test_place_at_puts_the_object_at_the_position(tmp_path: Path, position: str, expected: tuple[float, float]) -> None:
    r = run_in_sim(_scene(tmp_path, *PLACE_AT_SCENE), "place at", _PlaceAtRouter(position))
    assert r.status == "succeeded", r.failure
    cube = r.evaluation["after"]["objects"]["cube"]
    assert np.hypot(cube["position"][0] - expected[0], cube["position"][1] - expected[1]) < 0.01, cube
    assert cube["position"][2] < 0.003 and _upright(cube["quaternion"])


def test_place_at_a_taken_spot_goes_beside_it_or_says_there_is_no_room(tmp_path: Path) -> None:
    # A plate lies over the named point: the nearest free spot is past its edge (within 8 cm) ...
    scene = _scene(tmp_path, *PLACE_AT_SCENE,
                   "{id: plate, kind: plate, color: white, size: [0.08, 0.06, 0.006], pose: [0.40, -0.15, 0.0, 0.0]}")
    r = run_in_sim(scene, "place at", _PlaceAtRouter("xy 0.40 -0.15"))
    assert r.status == "succeeded", r.failure
    x, y, z = r.evaluation["after"]["objects"]["cube"]["position"]
    assert z < 0.003 and 0.0 < np.hypot(x - 0.40, y + 0.15) <= 0.081 + 0.005
    # ... and a board far larger than the tolerance leaves none.
    scene = _scene(tmp_path, *PLACE_AT_SCENE,
                   "{id: plate, kind: plate, color: white, size: [0.24, 0.20, 0.006], pose: [0.40, -0.15, 0.0, 0.0]}")
    r = run_in_sim(scene, "place at", _PlaceAtRouter("xy 0.40 -0.15"))
    assert r.status == "failed" and r.failure is not None
    assert "no free, reachable table spot for the blue box" in r.failure.message and "within 8 cm" in r.failure.message
    assert r.evaluation["events"] == []


def test_the_rules_router_puts_a_box_next_to_a_can(tmp_path: Path) -> None:
    r = run_in_sim(_scene(tmp_path, *PLACE_AT_SCENE), "put the blue box 10 cm to the left of the red cylinder",
                   RulesRouter())
    assert r.status == "succeeded", r.failure
    assert r.plan is not None and r.plan["steps"][0]["primitive"] == "place_at"
    x, y, _z = r.evaluation["after"]["objects"]["cube"]["position"]
    assert np.hypot(x - 0.55, y - 0.0) < 0.01


TOWER = ("{id: red, kind: box, color: red, size: [0.04, 0.04, 0.04], pose: [0.45, 0.12, 0.0, 0.0]}",
         "{id: blue, kind: box, color: blue, size: [0.04, 0.04, 0.04], pose: [0.55, -0.10, 0.0, 0.3]}",
         "{id: yellow, kind: box, color: yellow, size: [0.04, 0.04, 0.04], pose: [0.40, -0.15, 0.0, -0.2]}")
TOWER_COMMAND = "put the blue cube on the red cube, then put the yellow cube on the blue cube"


def _tower_stands(after: dict, names: tuple[str, ...], side_m: float = 0.04, within_m: float = 0.003) -> None:
    for k, (low, high) in enumerate(zip(names, names[1:], strict=False)):
        a, b = after[low]["position"], after[high]["position"]
        assert np.hypot(b[0] - a[0], b[1] - a[1]) < within_m, (low, high, a, b)
        assert abs(b[2] - (k + 1) * side_m) < 0.004, (high, b)
        assert _upright(after[high]["quaternion"]), high


def test_the_tower_command_builds_a_tower_of_three(tmp_path: Path) -> None:
    r = run_in_sim(_scene(tmp_path, *TOWER), TOWER_COMMAND, RulesRouter())
    assert r.status == "succeeded", r.failure
    _tower_stands(r.evaluation["after"]["objects"], ("red", "blue", "yellow"))
    # Step 2 was bound and planned on the re-perception after step 1 (where blue then stood).
    assert [s.planned_on for s in r.steps] == [0, 1] and all(s.verified for s in r.steps)
    (replan,) = r.loop["replans"]
    assert replan["ok"] and replan["steps"] == [2] and replan["observation"] == 1
    blue = r.steps[0].slots["pick_frame"]
    track1 = r.loop["tracking"][0]
    assert blue in track1["kept"] and str(blue) in track1["moved_m"]
    red = r.steps[0].slots["place_frame"]
    # From straight above the red box is covered (gone, under blue); an oblique view of the scan may
    # still see its side, and then it keeps its id.
    assert track1["gone"] == [f"{red} (red box): under mark {blue}"] or red in track1["kept"], track1


class _Nudge:
    """A SimBackend whose world gets a shove after the first step: ``body`` slides 3 cm along +y."""

    def __init__(self, body: str) -> None:
        self.body = body

    def __call__(self, world):  # noqa: ANN001, ANN204
        from semkin.bench.faults import FaultySimBackend, Nudge

        return FaultySimBackend(world, Nudge(self.body, after_step=1, offset_m=(0.0, 0.03)))


def test_a_nudged_object_is_re_found_with_its_mark_id_and_the_rest_of_the_plan_adapts(tmp_path: Path) -> None:
    r = run_in_sim(_scene(tmp_path, *TOWER), TOWER_COMMAND, RulesRouter(), make_backend=_Nudge("yellow"))
    assert r.status == "succeeded", r.failure
    after = r.evaluation["after"]["objects"]
    _tower_stands(after, ("red", "blue", "yellow"))
    yellow = r.steps[1].slots["pick_frame"]
    seen = r.loop["tracking"][0]
    assert yellow in seen["kept"] and abs(seen["moved_m"][str(yellow)] - 0.03) < 0.006, seen
    assert r.steps[1].planned_on == 1


class _PlaceAtThenBack:
    """place_at of the blue box to the centre, then back to where it was (``start of N``)."""

    name = "start-of"

    def route(self, command: str, scene):  # noqa: ANN001, ANN201
        from semkin.semantics import TaskInstance

        box = next(m.id for m in scene.marks if m.shape == "box")
        return TaskInstance(steps=[{"primitive": "place_at", "object": box, "position": "centre"},  # type: ignore[list-item]
                                   {"primitive": "place_at", "object": box, "position": f"start of {box}"}])


def test_start_of_a_mark_puts_the_object_back_within_a_centimetre_and_a_half(tmp_path: Path) -> None:
    r = run_in_sim(_scene(tmp_path, *PLACE_AT_SCENE), "move it to the centre and put it back", _PlaceAtThenBack())
    assert r.status == "succeeded", r.failure
    before, after = r.evaluation["before"]["objects"]["cube"], r.evaluation["after"]["objects"]["cube"]
    assert np.hypot(after["position"][0] - before["position"][0], after["position"][1] - before["position"][1]) < 0.015
    assert r.steps[1].planned_on == 1 and "start of" in r.steps[1].message


def test_the_stale_plan_check_catches_an_open_loop_run_after_a_nudge(tmp_path: Path) -> None:
    from semkin.app.orchestrator import RunOptions
    from semkin.bench.faults import FaultLog, FaultySimBackend, Nudge

    log = FaultLog()
    r = run_in_sim(_scene(tmp_path, *TOWER), TOWER_COMMAND, RulesRouter(), options=RunOptions(verify=False),
                   make_backend=lambda w: FaultySimBackend(w, Nudge("yellow", after_step=1), log))
    assert log.injected and [(c, o) for c, o, _d in log.stale] == [(2, "yellow")], log
    assert r.loop["replans"] == [] and [s.planned_on for s in r.steps] == [0, 0]
