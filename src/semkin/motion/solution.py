"""Interface states and solutions.

A ``State`` is a robot configuration (arm joints, gripper opening) plus its planning scene.
A ``SubSolution`` is what one primitive stage contributed: a timed joint trajectory (or none,
for a pure scene change), an optional gripper command, cost, comment and the stage that made it.
A ``Solution`` is a complete sequence of them, from the task's first state to its last.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.core.se3 import SE3
from semkin.motion.scene import PlanningScene
from semkin.motion.trajectory import JointTrajectory
from semkin.robot.kinematics import fk

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class State:
    """Arm joints ``q`` (rad), gripper opening (m) and the planning scene they live in."""

    q: Array
    gripper_m: float
    scene: PlanningScene

    def __post_init__(self) -> None:
        q = np.array(self.q, dtype=float).reshape(-1)
        q.flags.writeable = False
        object.__setattr__(self, "q", q)

    @property
    def world_T_tcp(self) -> SE3:
        return fk(self.q) @ self.scene.robot.tool0_T_tcp

    def with_q(self, q: Array) -> State:
        return State(q, self.gripper_m, self.scene)

    def with_scene(self, scene: PlanningScene) -> State:
        return State(self.q, self.gripper_m, scene)

    def with_gripper(self, gripper_m: float) -> State:
        return State(self.q, gripper_m, self.scene)

    def compatible(self, other: State) -> str | None:
        """Why an arm motion cannot join ``self`` to ``other`` (None when it can)."""
        if abs(self.gripper_m - other.gripper_m) > 1e-6:
            return f"gripper opening differs ({self.gripper_m:.3f} m vs {other.gripper_m:.3f} m)"
        if self.scene is not other.scene and self.scene.state_key() != other.scene.state_key():
            return "planning scenes differ (objects, attachments or allowed collisions)"
        return None

    def as_dict(self) -> dict[str, Any]:
        return {"q": [round(float(v), 5) for v in self.q], "gripper_m": round(self.gripper_m, 5)}


@dataclass(frozen=True)
class GripperCommand:
    """Open or close the gripper to ``width_m`` pushing with at most ``force_n``; ``duration_s`` planned."""

    width_m: float
    force_n: float
    duration_s: float


@dataclass(frozen=True, eq=False)
class SubSolution:
    """One primitive stage's part of a solution."""

    stage: str
    kind: str
    start: State
    end: State
    trajectory: JointTrajectory | None = None
    gripper: GripperCommand | None = None
    cost: float = 0.0
    comment: str = ""

    @property
    def duration(self) -> float:
        d = 0.0 if self.trajectory is None else self.trajectory.duration
        return d + (0.0 if self.gripper is None else self.gripper.duration_s)

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"stage": self.stage, "kind": self.kind, "cost": round(self.cost, 5),
                               "comment": self.comment, "start": self.start.as_dict(), "end": self.end.as_dict()}
        if self.trajectory is not None:
            out["trajectory"] = self.trajectory.as_dict()
        if self.gripper is not None:
            out["gripper"] = {"width_m": self.gripper.width_m, "force_n": self.gripper.force_n,
                              "duration_s": round(self.gripper.duration_s, 4)}
        if self.start.scene is not self.end.scene:
            out["scene_after"] = self.end.scene.as_dict()
        return out


@dataclass(frozen=True, eq=False)
class Solution:
    """A complete plan: sub-solutions in execution order; cost is their sum."""

    parts: tuple[SubSolution, ...]
    comment: str = ""

    @staticmethod
    def of(parts: Sequence[SubSolution], comment: str = "") -> Solution:
        return Solution(tuple(parts), comment)

    @property
    def cost(self) -> float:
        return float(sum(p.cost for p in self.parts))

    @property
    def start(self) -> State:
        return self.parts[0].start

    @property
    def end(self) -> State:
        return self.parts[-1].end

    @property
    def duration(self) -> float:
        return float(sum(p.duration for p in self.parts))

    def trajectories(self) -> list[SubSolution]:
        return [p for p in self.parts if p.trajectory is not None]

    def as_dict(self) -> dict[str, Any]:
        return {"cost": round(self.cost, 5), "duration_s": round(self.duration, 4), "comment": self.comment,
                "parts": [p.as_dict() for p in self.parts]}
