"""Templates load and are checked; binding and interpretation are deterministic (golden tree)."""

import json
import math
from pathlib import Path

import pytest

from semkin.core.errors import ConfigError
from semkin.library import PRIMITIVES_DIR, load_library
from semkin.tasks.binding import BindingError, planning_scene
from semkin.tasks.interpreter import BoundStep, interpret
from tests.tasks.golden_scene import GOLDEN, STEPS, current_tree, scene


def test_shipped_library_has_the_four_primitives() -> None:
    assert set(load_library()) == {"home", "button_press", "pick_and_place", "push", "place_at"}


def test_same_bound_task_gives_the_golden_stage_tree() -> None:
    first, second = current_tree(), current_tree()
    assert first == second
    assert first == json.loads(GOLDEN.read_text()), "regenerate with: python -m tests.tasks.golden_scene"


def test_insertion_variant_is_chosen_for_holes_and_place_for_plates() -> None:
    names = [c["name"] for c in current_tree()["children"]]
    assert names.count("place") == 1 and names.count("insert") == 1
    assert names.count("observe") == 4 and names[-1] == "step 6 done"


def test_place_pose_sits_on_the_perceived_top_and_insertion_above_the_hole() -> None:
    sc = scene()
    task = interpret(STEPS, sc, load_library())
    tree = {c.name: c for c in task.stages()}
    def generator(container):  # noqa: ANN001, ANN202 - the ComputeIK's pose generator
        return next(c for c in container.children() if c.type_name == "ComputeIK").children()[0]

    place = generator(tree["place"])
    plate = sc.mark(3)
    assert math.isclose(place.pose.t[2], plate.world_T_mark.t[2] + 0.001, abs_tol=1e-9)
    insert = generator(tree["insert"])
    hole, board = sc.mark(6), sc.mark(5)
    assert abs(insert.pose.t[0] - hole.world_T_mark.t[0]) < 1e-9 and abs(insert.pose.t[1] - hole.world_T_mark.t[1]) < 1e-9
    assert math.isclose(insert.pose.t[2], board.world_T_mark.t[2] + 0.002, abs_tol=1e-9)


def test_planning_scene_comes_from_marks_without_holes() -> None:
    sc = scene()
    ps = planning_scene(sc)
    assert set(ps.objects) == {"table"} | {m.frame for m in sc.marks if m.shape != "hole"}


def _write_template(tmp: Path, name: str, text: str) -> Path:
    d = tmp / "lib"
    d.mkdir(exist_ok=True)
    for f in PRIMITIVES_DIR.glob("*.yaml"):
        if f.stem != name:
            (d / f.name).write_text(f.read_text())
        (d / f"{f.stem}.py").write_text(f.with_suffix(".py").read_text())
    (d / f"{name}.yaml").write_text(text)
    return d


@pytest.mark.parametrize(
    ("text", "pattern"),
    [
        ("primitive: home\nslots: {}\nstages:\n  - {type: Teleport, name: jump}\n",
         r"home.yaml, stage 'jump': unknown stage type 'Teleport'; stage types: 'CurrentState'"),
        ("primitive: home\nslots: {}\nstages:\n  - {type: MoveTo, name: go, goal: $target}\n",
         r"home.yaml: stages refer to \$target, which is not a slot"),
        ("primitive: home\nslots: {}\nstages:\n  - {type: MoveTo, name: go, goal: home, speed: 3}\n",
         r"home.yaml, stage 'go': unknown parameter\(s\) 'speed' for MoveTo; parameters:"),
        ("primitive: home\nslots: {}\nstages: []\n", r"home.yaml: template 'home' has no stages"),
        ("primitive: home\nslots: {x: {type: colour}}\nstages:\n  - {type: MoveTo, goal: home}\n",
         r"home.yaml: slot 'x' has type 'colour'"),
    ],
)
def test_template_errors_name_the_file_and_the_stage(tmp_path: Path, text: str, pattern: str) -> None:
    with pytest.raises(ConfigError, match=pattern):
        load_library(_write_template(tmp_path, "home", text))


def test_binding_a_mark_that_does_not_exist_fails_clearly() -> None:
    with pytest.raises(BindingError, match=r"slot 'press' = 99 is not a mark of this scene; marks: 1, 2"):
        interpret([BoundStep(1, "button_press", {"press": 99})], scene(), load_library())
