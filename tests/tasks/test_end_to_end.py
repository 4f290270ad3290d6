"""End to end in the simulator: perception -> routing -> whole-task planning -> physics -> verification."""

from pathlib import Path

import numpy as np

from semkin.app.session import run_in_sim
from semkin.examples import scenes_dir
from semkin.perception.types import PerceivedScene
from semkin.semantics import RulesRouter, TaskInstance

SCENES = scenes_dir()
DEMO = "start from home, then press the red button, then pick the pen and place it on the white board, then return home"


def _objects_unmoved(report) -> bool:  # noqa: ANN001
    before, after = report.evaluation["before"]["objects"], report.evaluation["after"]["objects"]
    return all(np.allclose(before[k]["position"], after[k]["position"], atol=2e-3) for k in before)


def test_multi_step_open_world_command(tmp_path: Path) -> None:
    r = run_in_sim(SCENES / "open_world.yaml", DEMO, RulesRouter(), tmp_path)
    assert r.status == "succeeded", r.failure
    ev = r.evaluation
    assert ev["after"]["buttons"]["red_button"]["presses"] == 1
    assert ev["after"]["buttons"]["blue_button"]["presses"] == 0
    releases = [e for e in ev["events"] if e["type"] == "release" and e["object"] == "pen"]
    assert releases and releases[-1]["on"] == "white_board"
    assert ev["after"]["robot"]["at_home"] is True
    assert [e.type for e in r.events] == ["home", "press", "grasp", "release", "home"]
    for f in ("observation.png", "som.png", "scene_facts.md", "plan.yaml", "stage_tree.txt", "trajectory.png", "report.json"):
        assert (tmp_path / f).is_file(), f


def test_fill_the_middle_row_fills_exactly_that_row() -> None:
    r = run_in_sim(SCENES / "pegboard_5x5.yaml", "fill the middle row", RulesRouter())
    assert r.status == "succeeded", r.failure
    before = {tuple(h) for h in r.evaluation["before"]["pegboards"]["board"]["filled"]}
    after = {tuple(h) for h in r.evaluation["after"]["pegboards"]["board"]["filled"]}
    assert after - before == {(2, c) for c in range(5)}
    assert before <= after


def test_ambiguous_command_is_refused_and_nothing_moves() -> None:
    r = run_in_sim(SCENES / "open_world.yaml", "put the cube in the bowl", RulesRouter())
    assert r.status == "refused" and r.exit_code == 3
    assert r.plan is not None and r.plan["status"] == "clarify" and len(r.plan["candidates"]) == 3
    assert not any(s.executed for s in r.steps)
    assert r.evaluation["events"] == [] and _objects_unmoved(r)


class HallucinatingRouter:
    """A router whose plan names a mark that is not in the scene (like 'press the paint brush')."""

    name = "hallucinating"

    def route(self, command: str, scene: PerceivedScene) -> TaskInstance:
        return TaskInstance(steps=[{"primitive": "home"}, {"primitive": "button_press", "press": 99}])  # type: ignore[list-item]


def test_a_router_with_an_invalid_plan_never_moves_the_robot() -> None:
    r = run_in_sim(SCENES / "open_world.yaml", "press the paint brush", HallucinatingRouter())
    assert r.status == "failed" and r.failure is not None and r.failure.gate == "translation"
    assert "mark 99 is not in the scene" in r.failure.message
    assert r.events == [] and r.evaluation["events"] == [] and _objects_unmoved(r)
    q_obs = np.array(r.evaluation["after"]["robot"]["q"])
    views = [np.array(v["joint_positions_rad"]) for v in r.scan["observations"][0]["views"]]
    # only the scan's moves: the arm stands at the view it took last
    assert min(float(np.abs(q_obs - q).max()) for q in views) < 0.02, "only the scan's moves"


def test_a_plan_that_cannot_be_planned_fails_at_planning_and_nothing_moves(tmp_path: Path) -> None:
    scene = tmp_path / "wide.yaml"
    scene.write_text(
        "objects:\n"
        "  - {id: wide_box, kind: box, color: blue, size: [0.07, 0.07, 0.04], pose: [0.45, 0.15, 0.0, 0.0]}\n"
        "  - {id: plate, kind: plate, color: white, size: [0.16, 0.12, 0.006], pose: [0.5, -0.15, 0.0, 0.0]}\n"
    )
    r = run_in_sim(scene, "put the blue box on the white plate", RulesRouter(), tmp_path / "out")
    assert r.status == "failed" and r.failure is not None and r.failure.gate == "planning", r.failure
    assert "wider than the gripper" in r.failure.message
    assert "GenerateGraspPose" in (tmp_path / "out" / "stage_tree.txt").read_text()
    assert r.evaluation["events"] == [] and _objects_unmoved(r)
