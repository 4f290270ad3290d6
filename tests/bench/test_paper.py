"""The paper study: generators are deterministic and their goals honest; gates are scored right."""

import numpy as np
import pytest

from semkin.bench.paper import run_paper, run_trial
from semkin.bench.scenarios import (
    SimView,
    Trial,
    generate,
    goal_holds,
    graspable,
    initial_filled,
)
from semkin.sim import SimWorld

RULES = {"name": "rules"}


def test_generators_are_deterministic_for_a_seed() -> None:
    for fam in ("open_world", "pegboard"):
        a = [generate(fam, i, 3).as_dict() for i in range(4)]
        b = [generate(fam, i, 3).as_dict() for i in range(4)]
        assert a == b
        assert [t["command"] for t in a] != [generate(fam, i, 4).command for i in range(4)]


class _Oracle:
    """Applies a goal's own conditions to ground truth: what a perfect pipeline would achieve."""

    def __init__(self, trial: Trial) -> None:
        self.goal = trial.goal

    def presses(self, button: str) -> int:
        return next((g["count"] for g in self.goal if g["type"] == "pressed" and g["button"] == button), 0)

    def on(self, obj: str, target: str) -> bool:
        return any(g["type"] == "on" and g["object"] == obj and g["target"] == target for g in self.goal)

    def displacement(self, obj: str) -> np.ndarray:
        return next(np.asarray(g["delta"]) for g in self.goal if g["type"] == "moved" and g["object"] == obj)

    def filled(self, board: str) -> set:
        spec_filled = self._initial[board]
        add = {tuple(h) if isinstance(h, list) else (h,) for g in self.goal if g["type"] == "filled" for h in g["holes"]}
        return spec_filled | add

    def insert_order(self, board: str) -> list:
        return [tuple(h) if isinstance(h, list) else (h,) for g in self.goal if g["type"] == "filled" for h in g["holes"]]

    def at_home(self) -> bool:
        return True


@pytest.mark.parametrize("family", ["open_world", "pegboard"])
def test_every_goal_is_false_at_the_start_and_achievable(family: str) -> None:
    for i in range(12):
        t = generate(family, i, 0)
        spec = t.spec()
        world = SimWorld(spec)
        world.reset(q=world.robot.named_pose("observe"))  # the pipeline starts away from home
        state = world.world_state()
        world.close()
        assert goal_holds(t.goal, initial_filled(spec), SimView(spec, state, state, [])) is not None, t.command
        oracle = _Oracle(t)
        oracle._initial = initial_filled(spec)  # type: ignore[attr-defined]
        assert goal_holds(t.goal, initial_filled(spec), oracle) is None
        for g in t.goal:
            if g["type"] == "on":
                assert graspable(spec.object(g["object"]), spec), t.command
            if g["type"] == "filled":
                pegs = [o for o in spec.objects if o.kind == "peg"]
                assert len(pegs) >= len(g["holes"]) and g["holes"], t.command
        assert set(t.referred) and all(r.split("#")[0] in {o.id for o in spec.objects} for r in t.referred)


def _trial(objects: list, command: str, referred: list, goal: list) -> Trial:
    return Trial("open_world", 0, 0, {"name": "hand_made", "objects": objects}, command, referred, goal)


RED = {"id": "red_button", "kind": "button", "color": "red", "pose": [0.55, 0.15, 0.0, 0.0]}
BLUE = {"id": "blue_button", "kind": "button", "color": "blue", "pose": [0.55, -0.05, 0.0, 0.0]}


def test_a_trial_that_passes_every_gate() -> None:
    r = run_trial(_trial([RED, BLUE], "press the red button", ["red_button"],
                         [{"type": "pressed", "button": "red_button", "count": 1},
                          {"type": "pressed", "button": "blue_button", "count": 0}]), RULES)
    assert r["category"] == "passed" and r["end_to_end"], r


def test_perception_gate_fails_for_an_object_out_of_view() -> None:
    far = {"id": "far_cube", "kind": "box", "color": "green", "size": [0.03, 0.03, 0.03], "pose": [0.76, 0.0, 0.0, 0.0]}
    r = run_trial(_trial([RED, far], "put the green cube on the table", ["far_cube"],
                         [{"type": "moved", "object": "far_cube", "delta": [0.0, 0.1], "tol_m": 0.03}]), RULES)
    assert r["category"] == "perception" and not r["end_to_end"]
    assert "far_cube" in r["perception_why"] and "IoU" in r["perception_why"]


def test_translation_gate_fails_when_the_plan_misses_the_goal(tmp_path) -> None:  # noqa: ANN001
    r = run_trial(_trial([RED, BLUE], "press the blue button", ["red_button"],
                         [{"type": "pressed", "button": "red_button", "count": 1}]), RULES, record_dir=tmp_path)
    assert r["perception"] and r["category"] == "translation"
    assert "pressed 0 times, expected 1" in r["translation_why"]
    # A failed trial leaves its ROS 2 record (read back with the mcap reader).
    from mcap.reader import make_reader

    with open(tmp_path / r["record"], "rb") as f:
        topics = {c.topic for c in make_reader(f).get_summary().channels.values()}
    assert {"/joint_states", "/tf", "/report", "/task_instance"} <= topics


def test_execution_gate_fails_when_physics_does_not_reach_the_goal() -> None:
    wide = {"id": "wide_box", "kind": "box", "color": "blue", "size": [0.07, 0.07, 0.04], "pose": [0.45, 0.15, 0.0, 0.0]}
    plate = {"id": "plate", "kind": "plate", "color": "white", "size": [0.16, 0.12, 0.006], "pose": [0.5, -0.15, 0.0, 0.0]}
    r = run_trial(_trial([wide, plate], "put the blue box on the white plate", ["wide_box", "plate"],
                         [{"type": "on", "object": "wide_box", "target": "plate"}]), RULES)
    assert r["perception"] and r["translation"] and r["category"] == "execution"
    assert "wider than the gripper" in r["execution_why"]


def test_results_do_not_depend_on_the_number_of_workers(tmp_path) -> None:  # noqa: ANN001
    import json

    def records(workers: int) -> list[dict]:
        out = tmp_path / f"w{workers}"
        run_paper(seed=5, trials=1, workers=workers, out=out)
        keep = ("family", "index", "command", "plan", "perception", "translation", "execution", "category")
        return [{k: r.get(k) for k in keep} for r in map(json.loads, (out / "trials.jsonl").read_text().splitlines())]

    one, two = records(1), records(2)
    assert len(one) == 2 and one == two
    assert {"trials.jsonl", "summary.json", "report.md", "gates.png"} <= {p.name for p in (tmp_path / "w2").iterdir()}
