"""Headless rendering of every example scene; world-state export shape; the scene CLI."""

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from semkin.cli import app
from semkin.examples import scene_files
from semkin.sim import SimWorld, load_scene

EXAMPLES = scene_files()


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_every_example_renders_headless(path: Path) -> None:
    world = SimWorld(load_scene(path))
    world.reset(q=world.robot.named_pose("observe"))
    obs = world.observation()
    assert obs.rgb.shape == (480, 640, 3) and obs.rgb.dtype == np.uint8
    assert obs.depth.shape == (480, 640) and obs.depth.dtype == np.float32
    assert obs.rgb.std() > 10, "not a blank image"
    valid = np.isfinite(obs.depth)
    assert valid.mean() > 0.95
    # The table top is the plane z = 0 about 0.62 m below the camera.
    assert 0.55 < np.nanmedian(obs.depth) < 0.65
    seg, ids = world.segmentation()
    visible = {ids[k - 1] for k in np.unique(seg) if k > 0}
    assert visible == set(world.objects), "every object is in view of the observe pose"
    world.close()


def test_world_state_has_the_documented_shape() -> None:
    world = SimWorld(load_scene(EXAMPLES[0]))
    s = world.world_state()
    assert set(s) == {"time", "objects", "buttons", "pegboards", "robot"}
    assert set(s["robot"]) == {"q", "tcp", "gripper_opening", "holding", "at_home"}
    assert s["robot"]["at_home"] is True and s["robot"]["holding"] is None
    o = next(iter(s["objects"].values()))
    assert set(o) == {"kind", "position", "quaternion"} and len(o["quaternion"]) == 4
    json.dumps(s)


def test_scene_cli(tmp_path: Path) -> None:
    runner = CliRunner()
    r = runner.invoke(app, ["scene", "check", str(EXAMPLES[0]), "--json"])
    assert r.exit_code == 0, r.output
    assert json.loads(r.stdout)["valid"] is True
    r = runner.invoke(app, ["scene", "render", str(EXAMPLES[0]), "--out", str(tmp_path), "--camera", "overview"])
    assert r.exit_code == 0, r.output
    assert {p.name for p in tmp_path.iterdir()} == {"rgb.png", "depth.png", "depth.npy", "state.json", "depth_mm.png",
                                                    "intrinsics.yaml", "camera_pose.yaml"}
    assert np.load(tmp_path / "depth.npy").shape == (720, 960)
    r = runner.invoke(app, ["robot", "fk", "0", "-1.57", "1.57", "-1.57", "-1.57", "0", "--json"])
    assert r.exit_code == 0, r.output
    assert len(json.loads(r.stdout)["base_T_tool0"]["quaternion"]) == 4
