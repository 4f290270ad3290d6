"""Verification: after each step, check its expected effect from what the pipeline has.

Each primitive's module has a ``verify(check: StepCheck) -> Verdict``; this module holds the
check's inputs and the helpers verifications share. Checks use only what a real robot has: the
marks before and after (perception of two observations) and the robot's own state and execution
report. Marks are matched across observations by shape, colour and size.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from semkin.core.observation import RobotState
from semkin.perception.types import CONTAINERS, Mark, PerceivedScene
from semkin.robot.description import RobotDescription

#: How far (m) an object must have moved to count as gone from its place, and how close (m) to
#: its expected position it must be found.
LEFT_PLACE_M = 0.02
FOUND_NEAR_M = 0.03
SIZE_TOLERANCE = 0.35  # relative, on the two horizontal extents' sum


@dataclass(frozen=True)
class Verdict:
    """Whether a step had its effect, and what was seen (one line, for the report)."""

    ok: bool
    message: str


@dataclass(frozen=True)
class StepCheck:
    """What a verification reads: the step's slot values, the scene it was planned on (``before``),
    the re-observation after it (``after``; None when the primitive does not ask for one), the
    robot's state and description, and what the execution reported."""

    slots: Mapping[str, Any]
    before: PerceivedScene
    after: PerceivedScene | None
    robot_state: RobotState
    robot: RobotDescription
    executed_ok: bool
    #: The executed segments (stage name, backend time, gripper opening), as the robot reported them.
    segments: Sequence[Any] = ()
    #: Where each mark was when the command began (mark id -> world xyz, m; the command's first
    #: perception): what ``start of MARK`` names. Empty: ``before`` is the first perception.
    start: Mapping[int, Any] = field(default_factory=dict)

    def start_xy(self, mark_id: int) -> np.ndarray:
        """Where mark ``mark_id`` was when the command began (world xy, m)."""
        if mark_id in self.start:
            return np.asarray(self.start[mark_id], float)[:2]
        return xy(self.before.mark(mark_id))

    def mark(self, slot: str) -> Mark:
        return self.before.mark(int(self.slots[slot]))

    def observed(self) -> PerceivedScene:
        if self.after is None:
            raise ValueError("this verification needs a re-observation (set `observe: true` in the primitive)")
        return self.after


def similar(a: Mark, b: Mark) -> bool:
    if a.color != b.color:
        return False
    sa, sb = a.extents_m[0] + a.extents_m[1], b.extents_m[0] + b.extents_m[1]
    return abs(sa - sb) <= SIZE_TOLERANCE * max(sa, sb)


def candidates(obj: Mark, after: PerceivedScene) -> list[Mark]:
    return [m for m in after.marks if m.shape not in ("hole", "board") and similar(obj, m)]


def xy(m: Mark) -> np.ndarray:
    return np.asarray(m.world_T_mark.t[:2], dtype=float)


def inside(p: np.ndarray, target: Mark, margin: float = 0.01) -> bool:
    T = target.world_T_mark
    local = T.R[:2, :2].T @ (p - T.t[:2])
    return bool(abs(local[0]) <= target.extents_m[0] / 2 + margin and abs(local[1]) <= target.extents_m[1] / 2 + margin)


def hole_after(hole: Mark, after: PerceivedScene) -> Mark | None:
    """The same hole in the new observation: nearest hole mark with the same index."""
    same = [m for m in after.marks if m.shape == "hole" and m.index == hole.index]
    if not same:
        return None
    return min(same, key=lambda m: float(np.linalg.norm(xy(m) - xy(hole))))


MIN_NEW_PIXELS = 80


def interior_points(scene: PerceivedScene, container: Mark, obj: Mark) -> int:
    """Pixels seen inside ``container`` (its footprint less 1 cm of wall) on a surface at least half
    the object's smallest extent above the container's floor; for a target that is not a container
    (a plate, a box top), above its top."""
    from semkin.perception.config import PerceptionConfig
    from semkin.perception.geometry import compute_geometry

    obs = scene.observation
    if scene.views:  # a fused scan: the wrist view whose camera is nearest above the container
        # (the same view in the scans before and after a step: the plan's views do not move)
        c = container.world_T_mark.t[:2]
        obs = min((v.observation for v in scene.views),
                  key=lambda o: float(np.hypot(*(o.world_T_camera.t[:2] - c))))
    g = compute_geometry(obs, PerceptionConfig())
    X, Y, Z = g.xyz
    T = container.world_T_mark
    R2 = T.R[:2, :2]
    dx, dy = X - T.t[0], Y - T.t[1]
    u = R2[0, 0] * dx + R2[1, 0] * dy
    v = R2[0, 1] * dx + R2[1, 1] * dy
    floor = T.t[2] - container.extents_m[2] + 0.006 if container.shape in CONTAINERS else T.t[2]
    with np.errstate(invalid="ignore"):
        inside = (np.abs(u) < container.extents_m[0] / 2 - 0.01) & (np.abs(v) < container.extents_m[1] / 2 - 0.01)
        raised = Z > floor + 0.5 * min(obj.extents_m)
    return int(np.count_nonzero(inside & raised & g.valid))


