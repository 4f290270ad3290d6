"""A command shown on a screen in a simulated scene: the scene kind ``screen`` (a display whose text
is an emissive texture), a sign and a labelled box as distractors, and ``--from-screen`` end to end."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from semkin.cli import app
from semkin.core.errors import SceneError
from semkin.examples import scene_path
from semkin.semantics.ocr import ScreenReader, find_display
from semkin.sim.scene_file import load_scene, parse_scene
from semkin.sim.world import SimWorld

SCENE = scene_path("screen_command.yaml")


def _observe(data: dict) -> np.ndarray:
    world = SimWorld(parse_scene(data))
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(0.05)
        return world.observation().rgb
    finally:
        world.close()


@pytest.fixture(scope="module")
def scene_data() -> dict:
    return yaml.safe_load(SCENE.read_text())


@pytest.fixture(scope="module")
def reader() -> ScreenReader:
    return ScreenReader()


def test_the_display_is_read_and_the_sign_and_label_are_not(scene_data, reader):
    rgb = _observe(scene_data)
    everything = reader.read(rgb).lower()
    assert "go home" in everything and "red" in everything.replace("press the blue button", "")  # legible distractors
    text, display = reader.read_display(rgb)
    assert text.lower() == "press the blue button"


def test_a_turned_screen_is_still_designated_and_read(scene_data, reader):
    data = copy.deepcopy(scene_data)
    screen = next(o for o in data["objects"] if o["kind"] == "screen")
    screen["pose"][3] = 0.35  # 20 degrees
    screen["text"] = "go home"
    text, display = reader.read_display(_observe(data))
    assert text.lower() == "go home"


def test_without_the_screen_no_text_is_taken(scene_data, reader):
    data = copy.deepcopy(scene_data)
    data["objects"] = [o for o in data["objects"] if o["kind"] != "screen"]
    rgb = _observe(data)
    assert "go home" in reader.read(rgb).lower()  # the sign is in view and legible
    assert find_display(rgb) is None


@pytest.mark.parametrize(("change", "message"), [
    (lambda o: o.pop("text"), "a screen needs 'text'"),
    (lambda o: o.update(kind="bowl", size=[0.12, 0.12, 0.05]), "field 'text' is only for kinds screen, box, plate"),
    (lambda o: o.update(text="press \u2603"), "printable ASCII"),
    (lambda o: o.update(text="x" * 121), "at most 120 characters"),
])
def test_bad_screen_fields_are_refused(scene_data, change, message):
    data = copy.deepcopy(scene_data)
    change(next(o for o in data["objects"] if o["kind"] == "screen"))
    with pytest.raises(SceneError, match=message):
        parse_scene(data)


def test_run_from_screen_routes_the_displayed_command(tmp_path):
    from semkin.app.session import run_in_sim
    from semkin.semantics.rules import RulesRouter

    r = run_in_sim(SCENE, None, RulesRouter(), tmp_path)
    assert r.command_source == "screen" and r.command.lower() == "press the blue button"
    assert r.status == "succeeded", r.failure
    (step,) = r.steps
    pressed = r.marks[str(step.slots["press"])]
    assert step.primitive == "button_press" and pressed["color"] == "blue"
    assert '"command_source": "screen"' in (tmp_path / "report.json").read_text()


@pytest.mark.parametrize("args", [["run", "--scene", "screen_command"],
                                  ["run", "--scene", "screen_command", "--from-screen", "go home"]])
def test_cli_takes_a_command_or_from_screen(args):
    r = CliRunner().invoke(app, args)
    assert r.exit_code != 0 and "give a COMMAND or --from-screen" in str(r.exception or "") + r.output


def test_example_scene_loads():
    assert any(o.kind == "screen" and o.text for o in load_scene(SCENE).objects)
