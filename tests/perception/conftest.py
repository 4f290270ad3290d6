"""Shared renders: each scene is built and rendered once per test session (the simulator is used
here, in tests, as the stand-in for a real camera; perception itself never imports it)."""

from __future__ import annotations

import functools
import os
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import pytest  # noqa: E402

from semkin.core.observation import Observation  # noqa: E402
from semkin.examples import scenes_dir

EXAMPLES = scenes_dir()


@functools.lru_cache(maxsize=16)
def _render(key: str) -> tuple[Observation, Any]:
    obs, spec, _ = _render_with_truth(key)
    return obs, spec


@functools.lru_cache(maxsize=16)
def _render_with_truth(key: str) -> tuple[Observation, Any, Any]:
    import yaml

    from semkin.sim.scene_file import load_scene, parse_scene
    from semkin.sim.world import SimWorld

    is_example = "\n" not in key and (EXAMPLES / f"{key}.yaml").is_file()
    spec = load_scene(EXAMPLES / f"{key}.yaml") if is_example else parse_scene(yaml.safe_load(key))
    world = SimWorld(spec)
    try:
        world.reset(q=world.robot.named_pose("observe"))
        # Objects that start above the table (dropped onto a plate, into a bowl) need time to land.
        world.run_for(0.8 if any(o.pose[2] > 0 for o in spec.objects) else 0.1)
        return world.observation(), spec, world.segmentation()
    finally:
        world.close()


@pytest.fixture(scope="session")
def render():
    """render(example_name_or_scene_yaml) -> (Observation, SceneSpec), cached."""
    return _render


@pytest.fixture(scope="session")
def render_truth():
    """render_truth(name) -> (Observation, SceneSpec, (ground-truth object map, object ids)), cached."""
    return _render_with_truth
