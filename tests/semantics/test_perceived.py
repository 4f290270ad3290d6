"""The rules router on what perception really reports for the example scenes (rendered in MuJoCo).

The simulator appears here only to make the observation; the router sees perceive()'s output.
"""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")

from semkin.examples import scene_path  # noqa: E402
from semkin.library import AtHome, FilledHoles, InOrder, PlacedOn, Pressed  # noqa: E402
from semkin.semantics import RulesRouter, SymbolicWorld, reaches  # noqa: E402


def _perceived(name: str):
    from semkin.perception import perceive
    from semkin.sim.scene_file import load_scene
    from semkin.sim.world import SimWorld

    w = SimWorld(load_scene(scene_path(name)))
    try:
        w.reset(q=w.robot.named_pose("observe"))
        w.run_for(0.3)
        obs = w.observation()
    finally:
        w.close()
    return perceive(obs)


@pytest.fixture(scope="module")
def open_world():
    return _perceived("open_world")


@pytest.fixture(scope="module")
def board():
    return _perceived("pegboard_5x5")


def _one(scene, shape, color=None):
    (m,) = [m for m in scene.marks if m.shape == shape and (color is None or m.color == color)]
    return m.id


def test_demo_command_on_perceived_open_world(open_world):
    inst = RulesRouter().route("start from home, then press the red button, then pick the pen and place it on the "
                               "white board, then return home", open_world)
    goal = InOrder((AtHome(), Pressed(_one(open_world, "button", "red")),
                    PlacedOn(_one(open_world, "rod"), _one(open_world, "plate", "white")), AtHome()))
    assert reaches(inst, goal, SymbolicWorld.from_scene(open_world)) is None, inst


def test_fill_middle_row_on_perceived_board(board):
    inst = RulesRouter().route("fill the middle row", board)
    want = frozenset(m.id for m in board.marks if m.shape == "hole" and m.index[0] == 2 and not m.filled)
    world = SymbolicWorld.from_scene(board)
    if len(want) > len(world.loose_pegs()):
        assert inst.status == "infeasible" and "loose pegs" in inst.reason
    else:
        assert reaches(inst, FilledHoles(want), world) is None, inst
