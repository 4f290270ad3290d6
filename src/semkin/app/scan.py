"""The workspace scan: wrist views that together cover the workspace rectangle, visited through the
Backend and Camera seams, perceived one by one and fused (``semkin.perception.fusion``).

**The plan** (:class:`ScanPlan`, options in :class:`ScanConfig`). Every view looks straight down
from ``camera_height_m`` (the observe pose's 0.62 m, where perception is tuned) with image-up =
world +x, like the observe view. The views form an ``nx`` x ``ny`` grid over the rectangle plus
``edge_margin_m`` (objects may stick out of it): along each axis the outer views are placed so that
an object up to ``edge_height_m`` tall at the rectangle's edge is still inside the image (an image
edge is nearer at an object's top than on the table), the others evenly between. ``views``: 1 is
today's single ``observe`` view, unchanged (no fusion); 2, 3, 4, 6, 8, 9 are the grids 1x2, 1x3,
2x2, 2x3, 2x4, 3x3 (x rows by y columns) and 5 is 2x2 plus a view at the rectangle's centre;
``auto`` (the default) is the smallest grid whose neighbouring views overlap by at least
``whole_size_m`` on the table along both axes, so every object up to that size is seen whole in
some view, plus the centre view where the grid is 2x2 or more (``centre_view``: a large board in
the middle, up to about 0.45 m, is whole there). For the default rectangle: 2x2 + centre = 5
views, overlaps of 0.31 m. Each view's joints come from analytic IK (the solution nearest the observe pose,
collision-free against the table), and a clear error names any view out of reach.

**A scan** (:class:`Scanner`): the whole route (current joints -> each view in order, nearest
first) is planned before anything moves, against the table and the objects known from the last
scan; if any leg fails to plan, nothing moves and :class:`ScanError` says which. Then the arm moves
leg by leg and the camera observes at each view; the views are perceived and fused into one scene.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, field_validator

from semkin.core.errors import SemkinError, choices
from semkin.core.observation import Observation
from semkin.core.se3 import SE3
from semkin.execution.base import Backend, Camera, ExecutionReport
from semkin.library.positions import WORKSPACE_X_M, WORKSPACE_Y_M
from semkin.motion import (
    CollisionObject,
    CurrentState,
    MoveTo,
    PlanningFailure,
    PlanningScene,
    Solution,
    State,
    Task,
)
from semkin.motion.collision import checker_for
from semkin.motion.ik import IKSolver
from semkin.perception import PerceptionConfig, perceive
from semkin.perception.fusion import FusionConfig, fuse
from semkin.perception.types import PerceivedScene
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription
from semkin.robot.kinematics import fk
from semkin.tasks.binding import planning_scene

log = logging.getLogger(__name__)

#: views -> (rows along x, columns along y).
GRIDS: dict[int, tuple[int, int]] = {2: (1, 2), 3: (1, 3), 4: (2, 2), 5: (2, 2), 6: (2, 3), 8: (2, 4), 9: (3, 3)}
#: Grids with one more view at the rectangle's centre (2x2 + centre): large objects in the middle
#: (a 0.3 m pegboard at any yaw) are whole there, not only in the corners' overlaps.
WITH_CENTRE = (5,)
#: The observe view's camera orientation: looking down, image-up = +x, image-right = -y.
DOWN_R = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


class ScanError(SemkinError):
    """The scan could not be planned or executed (nothing moved when it failed to plan)."""


class ScanConfig(BaseModel):
    """How the workspace is observed. Units in the names; unknown keys fail."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    views: int | Literal["auto"] = Field(default="auto", description="1 (the observe view), 2, 3, 4, 5 (2x2 + "
                                         "centre), 6, 8, 9 or auto (the smallest grid meeting whole_size_m, + centre)")
    x_m: tuple[float, float] = Field(default=WORKSPACE_X_M, description="workspace rectangle, world x, m")
    y_m: tuple[float, float] = Field(default=WORKSPACE_Y_M, description="workspace rectangle, world y, m")
    edge_margin_m: float = Field(default=0.03, ge=0, description="objects may stick out of the rectangle by this, m")
    edge_height_m: float = Field(default=0.08, ge=0, description="objects up to this tall at the rectangle's edge "
                                 "are inside an image, m")
    whole_size_m: float = Field(default=0.25, gt=0, description="auto: neighbouring views overlap by this on the "
                                "table, so objects up to this size are seen whole in a view, m")
    centre_view: bool = Field(default=True, description="auto: a grid of 2 x 2 or more gets one more view at the "
                              "rectangle's centre (large objects in the middle are whole there)")
    camera_height_m: float = Field(default=0.62, gt=0.2, description="camera above the table, m (observe: 0.62)")
    border_px: int = Field(default=4, ge=0, description="image border kept free at the rectangle's edge, px")
    plan_timeout_s: float = Field(default=10.0, gt=0, description="planning time for the whole route, s")
    return_after_rescan: bool = Field(default=True, description="a re-observation (verification) returns the arm "
                                      "to where it was, where the planned task goes on from")

    @field_validator("views")
    @classmethod
    def _known(cls, v: int | str) -> int | str:
        if v != "auto" and v != 1 and v not in GRIDS:
            raise ValueError(f"views {v!r}: one of {choices(['auto', 1, *GRIDS])}")
        return v

    def fusion(self) -> FusionConfig:
        """The fusion options over the same rectangle."""
        return FusionConfig(x_m=self.x_m, y_m=self.y_m)


def parse_views(text: str | int) -> int | Literal["auto"]:
    """``--views``: 'auto' or a number of views (a clear error otherwise)."""
    if isinstance(text, int) or str(text).strip().isdigit():
        v: int | str = int(text)
    else:
        v = str(text).strip()
    try:
        return ScanConfig(views=v).views  # type: ignore[arg-type]
    except ValueError:
        raise ScanError(f"--views {text!r}: one of {choices(['auto', 1, *GRIDS])}") from None


@dataclass(frozen=True)
class View:
    """One wrist view: where the camera looks (table point under it), its pose and the joints."""

    index: int
    target_xy_m: tuple[float, float]
    world_T_camera: SE3
    q: NDArray[np.float64]


def _axis(lo: float, hi: float, n: int, half_table: float, half_edge: float) -> tuple[list[float], float, bool]:
    """View centres along one axis, their overlap on the table (m), and whether the span is covered."""
    if n == 1:
        c = (lo + hi) / 2
        return [c], 0.0, half_edge >= (hi - lo) / 2
    first, last = lo + half_edge, hi - half_edge
    if first >= last:
        first = last = (lo + hi) / 2
    step = (last - first) / (n - 1)
    centres = [first + k * step for k in range(n)]
    return centres, 2 * half_table - step, step <= 2 * half_edge


@dataclass(frozen=True)
class ScanPlan:
    """The views of a scan (see the module docstring)."""

    views: tuple[View, ...]
    grid: tuple[int, int]
    overlap_m: tuple[float, float]
    config: ScanConfig

    @property
    def single(self) -> bool:
        return self.grid == (1, 1)

    @staticmethod
    def layout(config: ScanConfig, robot: RobotDescription = DEFAULT_ROBOT) -> tuple[list[tuple[float, float]], tuple[int, int], tuple[float, float]]:
        """View targets (x, y), the grid and the overlaps (m along x, y) for ``config`` (no IK)."""
        cam = robot.camera
        h = config.camera_height_m
        f = float(robot.camera.K()[1, 1])
        ty, tx = math.tan(math.radians(cam.fovy_deg) / 2), math.tan(math.radians(cam.fovx_deg) / 2)
        border = config.border_px * h / f
        m = config.edge_margin_m
        (x0, x1), (y0, y1) = config.x_m, config.y_m

        def grid_for(nx: int, ny: int) -> tuple[list[float], list[float], tuple[float, float], bool]:
            xs, ox, okx = _axis(x0 - m, x1 + m, nx, h * ty - border, (h - config.edge_height_m) * ty - border)
            ys, oy, oky = _axis(y0 - m, y1 + m, ny, h * tx - border, (h - config.edge_height_m) * tx - border)
            return xs, ys, (ox, oy), okx and oky

        n = config.views
        if n == "auto":
            for n in sorted(g for g in GRIDS if g not in WITH_CENTRE):
                nx, ny = GRIDS[n]
                xs, ys, ov, ok = grid_for(nx, ny)
                if ok and (nx == 1 or ov[0] >= config.whole_size_m) and (ny == 1 or ov[1] >= config.whole_size_m):
                    if config.centre_view and nx > 1 and ny > 1 and n + 1 in WITH_CENTRE:
                        n += 1
                    break
            else:
                raise ScanError(f"no scan grid up to 3x3 covers x {config.x_m} m, y {config.y_m} m with overlaps of "
                                f"{config.whole_size_m} m; lower whole_size_m or the rectangle")
        else:
            assert isinstance(config.views, int) and config.views in GRIDS
            nx, ny = GRIDS[config.views]
            xs, ys, ov, _ok = grid_for(nx, ny)
        # Reading order of the grid, snaking so that neighbours follow each other: far row first.
        targets: list[tuple[float, float]] = []
        for r, x in enumerate(sorted(xs, reverse=True)):
            row = sorted(ys, reverse=(r % 2 == 0))
            targets += [(float(x), float(y)) for y in row]
        if n in WITH_CENTRE:
            targets.append(((x0 + x1) / 2, (y0 + y1) / 2))
        return targets, (nx, ny), ov

    @staticmethod
    def build(config: ScanConfig | None = None, robot: RobotDescription = DEFAULT_ROBOT) -> ScanPlan:
        """The plan for ``config``: ``views: 1`` is the observe pose; otherwise the grid's views with
        their joints (IK nearest the observe pose, free of the table)."""
        cfg = config or ScanConfig()
        observe = robot.named_pose("observe")
        if cfg.views == 1:
            T = fk(observe) @ robot.tool0_T_camera
            return ScanPlan((View(0, (float(T.t[0]), float(T.t[1])), T, observe),), (1, 1), (0.0, 0.0), cfg)
        targets, grid, ov = ScanPlan.layout(cfg, robot)
        ik = IKSolver(robot, "tool0")
        table = PlanningScene.from_objects([CollisionObject.table()], robot=robot)
        chk = checker_for(table)
        g = robot.gripper.max_opening_m
        camera_T_tool0 = robot.tool0_T_camera.inverse()
        views: list[View] = []
        for k, (x, y) in enumerate(targets):
            T = SE3(DOWN_R, np.array([x, y, cfg.camera_height_m]))
            res = ik.solve(T @ camera_T_tool0, observe, lambda q: chk.is_free(q, g))
            if not res.solutions:
                raise ScanError(f"scan view {k} (camera {cfg.camera_height_m:g} m above ({x:.3f}, {y:.3f}) m) has no "
                                f"valid IK: {res.reason}; change the workspace rectangle, camera_height_m or views")
            views.append(View(k, (x, y), T, res.solutions[0]))
        return ScanPlan(tuple(views), grid, (round(ov[0], 4), round(ov[1], 4)), cfg)

    def describe(self) -> dict[str, object]:
        return {"views": len(self.views), "grid": list(self.grid), "overlap_m": list(self.overlap_m),
                "centre_view": len(self.views) in WITH_CENTRE,
                "camera_height_m": self.config.camera_height_m if not self.single else None,
                "targets_xy_m": [[round(v.target_xy_m[0], 4), round(v.target_xy_m[1], 4)] for v in self.views],
                "x_m": list(self.config.x_m), "y_m": list(self.config.y_m)}


class Scanner:
    """Moves the arm through a :class:`ScanPlan`'s views (Backend seam), observes at each (Camera
    seam), perceives and fuses. With one view it is exactly the former observe + perceive: go to
    ``observe`` (planned against the table) unless there, then perceive one frame."""

    def __init__(self, backend: Backend, camera: Camera, robot: RobotDescription = DEFAULT_ROBOT,
                 config: ScanConfig | None = None, perception: PerceptionConfig | None = None) -> None:
        self.backend = backend
        self.camera = camera
        self.robot = robot
        self.config = config or ScanConfig()
        self.perception = perception or PerceptionConfig()
        self.plan = ScanPlan.build(self.config, robot)
        #: Frames captured by :meth:`capture` and not yet perceived.
        self._pending: list[Observation] = []
        #: The objects known from the last scan (the planning scene of later routes).
        self.known: PlanningScene | None = None
        self.last: PerceivedScene | None = None
        #: Per scan: its time, and per view the joints, camera target and marks (for the report).
        self.log: list[dict[str, object]] = []

    def _scene(self, q: NDArray[np.float64], gripper_m: float) -> PlanningScene:
        """The table and the objects of the last scan, less those the arm now touches: they were
        moved by the step since (the arm stands where they were), so they are stale."""
        if self.known is None:
            return PlanningScene.from_objects([CollisionObject.table()], robot=self.robot)
        scene = self.known
        chk = checker_for(scene)
        if not chk.is_free(q, gripper_m):
            ids = set(scene.ids())
            for c in chk.contacts(q, gripper_m):
                for name in (c.a, c.b):
                    if name in ids and name != "table":
                        scene = scene.without_object(name)
                        ids.discard(name)
        return scene

    def route(self, views: Sequence[View], back: bool = False) -> list[tuple[View | None, Solution | None]]:
        """The legs: current joints -> the nearest view -> the nearest of the rest ... (-> back to the
        current joints when ``back``), each with its solution (None where the arm is there already),
        planned as one task before anything moves; raises :class:`ScanError` naming the failure."""
        s = self.backend.state()
        start = np.asarray(s.q, float)
        left = list(views)
        order: list[View] = []
        q = start
        while left:
            nxt = min(left, key=lambda v: float(np.abs(v.q - q).max()))
            order.append(nxt)
            left.remove(nxt)
            q = nxt.q
        task = Task("scan", [])
        task.add(CurrentState("current"))
        legs: list[tuple[View | None, str]] = []
        q = start
        targets: list[tuple[View | None, NDArray[np.float64]]] = [(v, v.q) for v in order]
        if back:
            targets.append((None, start))
        for v, goal in targets:
            if float(np.abs(goal - q).max()) < 1e-3:
                legs.append((v, ""))
                continue
            name = f"scan view {v.index}" if v is not None else "back from the scan"
            task.add(MoveTo(name, goal=[float(a) for a in goal]))
            legs.append((v, name))
            q = goal
        if not any(name for _, name in legs):
            return [(v, None) for v, _ in legs]
        try:
            sol = task.plan(State(s.q, s.gripper_m, self._scene(start, s.gripper_m)),
                            timeout_s=self.config.plan_timeout_s)[0]
        except PlanningFailure as e:
            raise ScanError(f"the scan's motion did not plan, nothing moved: {e}") from e
        by_stage = {p.stage: p for p in sol.parts}
        return [(v, Solution.of([by_stage[name]]) if name else None) for v, name in legs]

    def capture(self, back: bool = False) -> ExecutionReport | None:
        """Move through the views and observe at each (one view: only the move to ``observe``, as
        before); with ``back``, return to where the arm was (a re-observation between planned
        steps). Returns the last move's report (None when nothing moved), or a failed one at once
        (the arm is held)."""
        if self.plan.single:
            return self._move_to_observe()
        frames: dict[int, Observation] = {}
        ex: ExecutionReport | None = None
        for v, sol in self.route(self.plan.views, back=back):
            if sol is not None:
                ex = self.backend.execute(sol)
                if not ex.success:
                    return ex
            if v is not None:
                frames[v.index] = self.camera.observe()
        self._pending = [frames[k] for k in sorted(frames)]  # in the plan's order, whatever the route's
        return ex

    def _move_to_observe(self) -> ExecutionReport | None:
        """Go to the observe pose first, planned against the table only: before the first
        observation nothing else is known, and the observe pose is high above the workspace."""
        s = self.backend.state()
        if float(np.abs(s.q - self.robot.named_pose("observe")).max()) < 0.01:
            return None
        scene = PlanningScene.from_objects([CollisionObject.table()], robot=self.robot)
        task = Task("go to observe", [])
        task.add(CurrentState("current"), MoveTo("observe", goal="observe"))
        sol = task.plan(State(s.q, s.gripper_m, scene), timeout_s=5.0)[0]
        return self.backend.execute(sol)

    def perceive(self) -> PerceivedScene:
        """The scene: one view perceived (single view), or the captured views fused (capturing them
        first if :meth:`capture` was not called since the last scene: a re-observation)."""
        if self.plan.single:
            scene = perceive(self.camera.observe(), self.perception)
        else:
            if not self._pending:  # a re-observation: come back to where the plan goes on from
                ex = self.capture(back=self.config.return_after_rescan)
                if ex is not None and not ex.success:
                    raise ScanError(f"moving between the scan's views: {ex.message}; the arm is held")
            frames, self._pending = self._pending, []
            scene = fuse([(o, perceive(o, self.perception)) for o in frames], self.config.fusion(), self.perception)
        self.last = scene
        self.known = planning_scene(scene, self.robot)
        views = scene.views or (scene,)
        self.log.append({"time_s": round(float(scene.observation.time_s), 3), "marks": len(scene.marks),
                         "partial": [m.id for m in scene.marks if m.partial],
                         "views": [{"index": k, "joint_positions_rad": [round(float(a), 4) for a in v.observation.joint_positions],
                                    "camera_xyz_m": [round(float(a), 4) for a in v.observation.world_T_camera.t],
                                    "marks": len(v.marks)} for k, v in enumerate(views)]})
        return scene

    def scan(self) -> PerceivedScene:
        ex = self.capture()
        if ex is not None and not ex.success:
            raise ScanError(f"moving between the scan's views: {ex.message}; the arm is held")
        return self.perceive()


__all__ = ["GRIDS", "ScanConfig", "ScanError", "ScanPlan", "Scanner", "View", "parse_views"]
