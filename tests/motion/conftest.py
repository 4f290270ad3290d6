from __future__ import annotations

import numpy as np
import pytest

from semkin.core.se3 import SE3
from semkin.motion import CollisionObject, PlanningScene, State
from semkin.robot import DEFAULT_ROBOT

HOME = DEFAULT_ROBOT.named_pose("home")
OPEN = DEFAULT_ROBOT.gripper.max_opening_m


@pytest.fixture
def table_scene() -> PlanningScene:
    return PlanningScene.from_objects([
        CollisionObject.table(),
        CollisionObject.box("cube", (0.04, 0.04, 0.04), SE3.from_xyz_yaw(0.5, 0.0, 0.0, 0.3)),
    ])


@pytest.fixture
def home_state(table_scene: PlanningScene) -> State:
    return State(HOME, OPEN, table_scene)


def seeded_rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)
