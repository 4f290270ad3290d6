"""Primitive stages: generators, propagators, connectors and the ComputeIK wrapper.

Constructors take plain parameters (names, floats, lists, SE3 or pose dicts) so that a template
interpreter can build them from YAML. Poses may be an ``SE3``, ``[x, y, z, yaw]``,
``[x, y, z, qw, qx, qy, qz]`` or ``{"position": [...], "quaternion": [w, x, y, z]}``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError, choices
from semkin.core.se3 import SE3, rot_z
from semkin.motion.collision import checker_for
from semkin.motion.errors import PlanningError
from semkin.motion.ik import IKSolver
from semkin.motion.scene import CollisionObject, PlanningScene
from semkin.motion.solution import GripperCommand, State, SubSolution
from semkin.motion.solvers import (
    PLANNERS,
    CartesianPath,
    JointInterpolation,
    SamplingPlanner,
    SolverResult,
    collision_text,
    limits_for,
)
from semkin.motion.stage import CONNECTOR, GENERATOR, PROPAGATOR, Chain, Context, Failure, Outcome, Stage

Array = NDArray[np.float64]
SOLVERS = ("ompl", "joint", "cartesian")
#: Time the gripper is given to settle after its fingers reach the commanded opening, s.
GRIPPER_SETTLE_S = 0.35


def as_pose(value: Any, what: str = "pose") -> SE3:
    """An SE3 from SE3, [x, y, z, yaw], [x, y, z, qw, qx, qy, qz] or {position, quaternion}."""
    if isinstance(value, SE3):
        return value
    if isinstance(value, Mapping):
        try:
            return SE3.from_quat(value["position"], value.get("quaternion", [1, 0, 0, 0]))
        except KeyError as e:
            raise ConfigError(f"{what}: a pose mapping needs 'position' (and 'quaternion' w, x, y, z), got {dict(value)}"
                              ) from e
    v = [float(x) for x in value]
    if len(v) == 4:
        return SE3.from_xyz_yaw(*v)
    if len(v) == 7:
        return SE3.from_quat(v[:3], v[3:])
    raise ConfigError(f"{what}: {value!r} is not a pose (SE3, [x, y, z, yaw], [x, y, z, qw, qx, qy, qz] or a mapping)")


def _solver(name: Any, stage: str) -> Any:
    if not isinstance(name, str):
        return name
    if name not in SOLVERS:
        raise ConfigError(f"{stage}: unknown solver {name!r}; solvers: {choices(SOLVERS)}")
    return {"ompl": SamplingPlanner(), "joint": JointInterpolation(), "cartesian": CartesianPath()}[name]


def _is_free_fn(state: State) -> tuple[Any, Any]:
    chk = checker_for(state.scene)
    g = state.gripper_m
    return (lambda q: chk.is_free(q, g)), (lambda q: chk.contacts(q, g))


def _motion_part(stage: Stage, start: State, res: SolverResult, end_q: Array, kind: str = "motion") -> SubSolution:
    assert res.trajectory is not None
    traj = res.trajectory
    return SubSolution(stage.name, kind, start, start.with_q(end_q), traj, None, traj.duration, res.comment)


# --- generators ----------------------------------------------------------------------------------
class CurrentState(Stage):
    """The robot's state when planning starts (given to ``Task.plan``)."""

    kind = GENERATOR
    type_name = "CurrentState"

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        s = ctx.start
        chk = checker_for(s.scene)
        if not chk.is_free(s.q, s.gripper_m):
            yield Failure(f"{self.label}: current state {collision_text(chk, s.q, s.gripper_m)}")
            return
        yield Chain.at(s)


class FixedState(Stage):
    """A given joint configuration (and gripper opening) in the incoming scene."""

    kind = GENERATOR
    type_name = "FixedState"

    def __init__(self, name: str | None = None, q: Sequence[float] = (), gripper_m: float | None = None,
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        self.q = np.asarray(q, dtype=float)
        if self.q.shape != (6,):
            raise ConfigError(f"{self.label}: q must have 6 joint values, got {list(q)}")
        self.gripper_m = gripper_m

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        s = State(self.q, ctx.gripper_m if self.gripper_m is None else self.gripper_m, ctx.scene)
        chk = checker_for(s.scene)
        if not chk.is_free(s.q, s.gripper_m):
            yield Failure(f"{self.label}: {collision_text(chk, s.q, s.gripper_m)}")
            return
        yield Chain.at(s)

    def params(self) -> dict[str, Any]:
        return {"q": [round(float(v), 5) for v in self.q]}


class PoseTarget:
    """A pose for the ik frame, with its cost and a comment saying what it is."""

    def __init__(self, world_T_frame: SE3, cost: float = 0.0, comment: str = "") -> None:
        self.world_T_frame, self.cost, self.comment = world_T_frame, cost, comment


class PoseGenerator(Stage):
    """A generator of ik-frame poses; it becomes a state generator inside ``ComputeIK``."""

    kind = GENERATOR
    what = "poses"

    def poses(self, ctx: Context) -> list[PoseTarget] | Failure:
        raise NotImplementedError

    def subject(self) -> str:
        return ""

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        raise PlanningError(f"{self.label} generates poses, not states: wrap it in ComputeIK")


class GeneratePose(PoseGenerator):
    """Fixed pose(s) of the ik frame, optionally rotated about the pose's z in ``angle_delta_rad`` steps."""

    type_name = "GeneratePose"

    def __init__(self, name: str | None = None, pose: Any = None, angle_delta_rad: float | None = None,
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        if pose is None:
            raise ConfigError(f"{self.label}: 'pose' is required")
        self.pose = as_pose(pose, self.label)
        self.angle_delta_rad = angle_delta_rad

    def poses(self, ctx: Context) -> list[PoseTarget] | Failure:
        angles = [0.0] if not self.angle_delta_rad else _angles(self.angle_delta_rad)
        return [PoseTarget(self.pose @ SE3(rot_z(a), np.zeros(3)), 0.0, f"rotated {math.degrees(a):.0f} deg")
                for a in angles]

    def params(self) -> dict[str, Any]:
        return {"pose": self.pose.as_dict(), "angle_delta_rad": self.angle_delta_rad}


def _angles(delta: float) -> list[float]:
    n = max(1, int(round(2 * math.pi / delta)))
    return [k * 2 * math.pi / n for n_ in [n] for k in range(n_)]


def top_down(yaw: float) -> Array:
    """tcp rotation pointing straight down (z = world -z), tool x at ``yaw``; fingers close along tool y."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])


class GenerateGraspPose(PoseGenerator):
    """Top-down grasps of a scene object, sampled by rotation about the (vertical) approach axis.

    The tcp sits on the object's axis at ``grasp_depth_m`` below its top (default: half its height,
    at most 3 cm, fingertips at least ``fingertip_clearance_m`` above its bottom, so that a low lying
    rod is held below its axis). Boxes are grasped across a face whose width fits the gripper's usable
    opening (four rotations); cylinders and spheres at every ``angle_delta_rad``. The usable opening is
    the gripper's ``usable_opening_m`` (its stroke less ``side_clearance_m`` a side), or the full
    opening less ``width_margin_m`` when that is given.
    """

    type_name = "GenerateGraspPose"
    what = "grasp poses"

    def __init__(self, name: str | None = None, object: str = "", angle_delta_rad: float = math.pi / 4,
                 grasp_depth_m: float | None = None, width_margin_m: float | None = None,
                 fingertip_clearance_m: float = 0.004,
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        if not object:
            raise ConfigError(f"{self.label}: 'object' is required")
        self.object = object
        self.angle_delta_rad = angle_delta_rad
        self.grasp_depth_m = grasp_depth_m
        self.fingertip_clearance_m = fingertip_clearance_m
        self.width_margin_m = width_margin_m

    def subject(self) -> str:
        return self.object

    def poses(self, ctx: Context) -> list[PoseTarget] | Failure:
        scene = ctx.scene
        if self.object not in scene.objects:
            where = "attached" if self.object in scene.attached else "unknown"
            return Failure(f"{self.label}: object {self.object!r} is {where}; world objects: "
                           f"{choices(scene.objects) or 'none'}")
        obj = scene.objects[self.object]
        grip = scene.robot.gripper
        h = obj.height
        depth = self.grasp_depth_m if self.grasp_depth_m is not None else min(h / 2, 0.03)
        tip_below_tcp = grip.palm_length_m + grip.finger_length_m - grip.tcp_offset_m
        tcp_z = max(h - depth, tip_below_tcp + self.fingertip_clearance_m)
        R_obj = obj.world_T_object.R
        obj_yaw = math.atan2(R_obj[1, 0], R_obj[0, 0])
        centre = obj.world_T_object.apply([0.0, 0.0, tcp_z])
        fits = grip.usable_opening_m if self.width_margin_m is None else grip.max_opening_m - self.width_margin_m
        yaws: list[tuple[float, float]] = []
        if obj.shape == "box":
            # yaw = obj_yaw closes along the object's y extent; + pi/2 along its x extent.
            for off, width in ((0.0, obj.size[1]), (math.pi / 2, obj.size[0])):
                if width <= fits:
                    yaws += [(obj_yaw + off, width), (obj_yaw + off + math.pi, width)]
        elif obj.size[0] <= fits:
            yaws = [(obj_yaw + a, obj.size[0]) for a in _angles(self.angle_delta_rad)]
        if not yaws:
            return Failure(f"{self.label}: {self.object!r} ({obj.shape} {list(obj.size)}) is wider than the "
                           f"gripper's usable opening {fits:.3f} m")
        return [PoseTarget(SE3(top_down(y), centre), 0.0, f"grasp {self.object} yaw {math.degrees(y):.0f} deg")
                for y, _w in yaws]

    def params(self) -> dict[str, Any]:
        return {"object": self.object, "angle_delta_rad": self.angle_delta_rad, "grasp_depth_m": self.grasp_depth_m}


class GeneratePlacePose(PoseGenerator):
    """Where the tcp must be to put an attached object at ``pose`` (its bottom centre), sampled by
    rotation of the object about the target's z axis; ``lift_m`` releases slightly above it."""

    type_name = "GeneratePlacePose"
    what = "place poses"

    def __init__(self, name: str | None = None, object: str = "", pose: Any = None,
                 angle_delta_rad: float = math.pi / 2, lift_m: float = 0.003,
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        if not object or pose is None:
            raise ConfigError(f"{self.label}: 'object' and 'pose' are required")
        self.object = object
        self.pose = as_pose(pose, self.label)
        self.angle_delta_rad = angle_delta_rad
        self.lift_m = lift_m

    def subject(self) -> str:
        return self.object

    def poses(self, ctx: Context) -> list[PoseTarget] | Failure:
        scene = ctx.scene
        if self.object not in scene.attached:
            return Failure(f"{self.label}: object {self.object!r} is not attached; attached: "
                           f"{choices(scene.attached) or 'none'}")
        object_T_tcp = scene.attached[self.object].tcp_T_object.inverse()
        target = SE3.from_translation([0, 0, self.lift_m]) @ self.pose
        out = []
        for a in _angles(self.angle_delta_rad):
            T = target @ SE3(rot_z(a), np.zeros(3)) @ object_T_tcp
            out.append(PoseTarget(T, 0.0, f"place {self.object} rotated {math.degrees(a):.0f} deg"))
        return out

    def params(self) -> dict[str, Any]:
        return {"object": self.object, "pose": self.pose.as_dict(), "angle_delta_rad": self.angle_delta_rad}


class ComputeIK(Stage):
    """Turns a pose generator's poses into robot states: every IK solution within limits and free of
    collisions, nearest to the seed (the state before) first, at most ``max_ik_solutions`` per pose."""

    kind = GENERATOR
    type_name = "ComputeIK"

    def __init__(self, name: str | None = None, generator: PoseGenerator | None = None, max_ik_solutions: int = 4,
                 ignore_collisions: bool = False, properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        if not isinstance(generator, PoseGenerator):
            raise ConfigError(f"{self.label}: 'generator' must be a pose generator (GeneratePose, "
                              f"GenerateGraspPose, GeneratePlacePose), got {generator!r}")
        self.generator = generator
        generator.parent = self
        self.max_ik_solutions = max_ik_solutions
        self.ignore_collisions = ignore_collisions

    def children(self) -> list[Stage]:
        return [self.generator]

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        g = self.generator
        g.stats.calls += 1
        poses = g.poses(ctx)
        if isinstance(poses, Failure):
            g.stats.failures[poses.reason] += 1
            yield poses
            return
        g.stats.solutions += len(poses)
        ik = IKSolver(ctx.scene.robot, self.prop("ik_frame"))
        probe = State(ctx.seed.q, ctx.gripper_m, ctx.scene)
        is_free, contacts = _is_free_fn(probe)
        cands: list[tuple[float, Array, PoseTarget]] = []
        out_of_reach = n_col = n_lim = 0
        names: list[str] = []
        reachable = 0
        for p in poses:
            res = ik.solve(p.world_T_frame, ctx.seed.q, None if self.ignore_collisions else is_free,
                           contacts=contacts)
            if res.candidates == 0:
                out_of_reach += 1
            n_lim += res.out_of_limits
            n_col += res.in_collision
            names.extend(res.collisions)
            if res.solutions:
                reachable += 1
            for q in res.solutions[: self.max_ik_solutions]:
                cands.append((p.cost + float(np.abs(q - ctx.seed.q).sum()), q, p))
        if not cands:
            subj = f" for {g.subject()!r}" if g.subject() else ""
            detail = [f"{out_of_reach} out of reach"] if out_of_reach else []
            if n_lim:
                detail.append(f"{n_lim} IK solutions outside joint limits")
            if n_col:
                uniq = list(dict.fromkeys(names))
                detail.append(f"{n_col} in collision" + (f": {', '.join(uniq[:3])}" if uniq else ""))
            yield Failure(f"{self.label}: 0 of {len(poses)} {g.what} reachable{subj}"
                          + (f" ({'; '.join(detail)})" if detail else ""))
            return
        cands.sort(key=lambda c: c[0])
        for rank, q, p in cands:
            s = State(q, ctx.gripper_m, ctx.scene)
            part = SubSolution(self.name, "state", s, s, None, None, 0.0, p.comment)
            yield Chain(s, s, (part,), rank)

    def params(self) -> dict[str, Any]:
        return {"max_ik_solutions": self.max_ik_solutions, "ignore_collisions": self.ignore_collisions}


# --- propagators ---------------------------------------------------------------------------------
class MoveTo(Stage):
    """Move to a joint goal (6 values or {joint: value}), a named pose ('home') or an ik-frame pose.

    ``solver``: 'ompl' (default), 'joint' or 'cartesian' (pose goals only).
    """

    kind = PROPAGATOR
    type_name = "MoveTo"

    def __init__(self, name: str | None = None, goal: Any = None, solver: Any = "ompl",
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        if goal is None:
            raise ConfigError(f"{self.label}: 'goal' is required (joints, a named pose or a pose)")
        self.goal = goal
        self.solver = _solver(solver, self.label)

    def _goal_qs(self, state: State) -> list[Array] | Failure:
        robot = state.scene.robot
        g = self.goal
        if isinstance(g, str):
            if g not in robot.named_poses:
                return Failure(f"{self.label}: unknown named pose {g!r}; named poses: {choices(robot.named_poses)}")
            return [robot.named_pose(g)]
        if isinstance(g, Mapping) and "position" not in g:
            q = np.array(state.q, dtype=float)
            for k, v in g.items():
                if k not in robot.joint_names:
                    return Failure(f"{self.label}: unknown joint {k!r}; joints: {choices(robot.joint_names)}")
                q[robot.joint_names.index(k)] = float(v)
            return [q]
        if not isinstance(g, SE3 | Mapping) and len(list(g)) == 6:
            return [np.asarray(g, dtype=float)]
        pose = as_pose(g, self.label)
        ik = IKSolver(robot, self.prop("ik_frame"))
        is_free, contacts = _is_free_fn(state)
        res = ik.solve(pose, state.q, is_free, contacts=contacts)
        if not res.solutions:
            return Failure(f"{self.label}: goal pose {np.round(pose.t, 3).tolist()} has no valid IK: {res.reason}")
        return res.solutions

    def _plan(self, start: State, goal_q: Array) -> SolverResult:
        limits = limits_for(start, self.prop("speed_scaling"), self.prop("acceleration_scaling"))
        if isinstance(self.solver, CartesianPath):
            ik = IKSolver(start.scene.robot, self.prop("ik_frame"))
            T = State(goal_q, start.gripper_m, start.scene).world_T_tcp
            if ik.ik_frame == "tool0":
                T = T @ start.scene.robot.tool0_T_tcp.inverse()
            return self.solver.plan(start, T, limits, ik)
        if isinstance(self.solver, SamplingPlanner):
            return self.solver.plan(start, goal_q, limits, self.prop("timeout_s"))
        return self.solver.plan(start, goal_q, limits)

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        goals = self._goal_qs(state)
        if isinstance(goals, Failure):
            yield goals
            return
        for q in goals:
            res = self._plan(state, q)
            if res.ok:
                assert res.end_q is not None
                yield Chain.single(_motion_part(self, state, res, res.end_q))
                return
            yield Failure(f"{self.label}: {res.comment}")

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        goals = self._goal_qs(state)
        if isinstance(goals, Failure):
            yield goals
            return
        for q in goals:
            start = state.with_q(q)
            res = self._plan(state, q)
            if res.ok:
                assert res.trajectory is not None
                rev = SolverResult(res.trajectory.reversed(), res.comment, res.fraction, state.q)
                yield Chain.single(_motion_part(self, start, rev, np.asarray(state.q)))
                return
            yield Failure(f"{self.label}: {res.comment}")

    def params(self) -> dict[str, Any]:
        g = self.goal
        goal = g.as_dict() if isinstance(g, SE3) else g if isinstance(g, str | Mapping) else [float(v) for v in g]
        return {"goal": goal, "solver": type(self.solver).__name__}


class MoveRelative(Stage):
    """Move the ik frame along ``direction`` (in 'world' or 'tcp' coordinates) by ``max_distance_m``,
    succeeding if at least ``min_distance_m`` is achieved; a Cartesian straight line by default."""

    kind = PROPAGATOR
    type_name = "MoveRelative"

    def __init__(self, name: str | None = None, direction: Sequence[float] = (0, 0, 1), frame: str = "world",
                 min_distance_m: float | None = None, max_distance_m: float = 0.1, tcp_speed_mps: float | None = None,
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        d = np.asarray(direction, dtype=float)
        if d.shape != (3,) or np.linalg.norm(d) < 1e-9:
            raise ConfigError(f"{self.label}: direction must be a nonzero 3-vector, got {list(direction)}")
        if frame not in ("world", "tcp"):
            raise ConfigError(f"{self.label}: unknown frame {frame!r}; frames: 'world', 'tcp'")
        self.direction = d / np.linalg.norm(d)
        self.frame = frame
        self.max_distance_m = float(max_distance_m)
        self.min_distance_m = float(max_distance_m if min_distance_m is None else min_distance_m)
        if not 0 <= self.min_distance_m <= self.max_distance_m:
            raise ConfigError(f"{self.label}: need 0 <= min_distance_m ({self.min_distance_m}) <= max_distance_m "
                              f"({self.max_distance_m})")
        self.tcp_speed_mps = tcp_speed_mps

    def _line(self, state: State, sign: float) -> SolverResult:
        ik = IKSolver(state.scene.robot, self.prop("ik_frame"))
        world_T_frame = state.world_T_tcp if ik.ik_frame == "tcp" else state.world_T_tcp @ state.scene.robot.tool0_T_tcp.inverse()
        d = self.direction if self.frame == "world" else world_T_frame.R @ self.direction
        goal = SE3(world_T_frame.R, world_T_frame.t + sign * self.max_distance_m * d)
        frac = self.min_distance_m / self.max_distance_m if self.max_distance_m > 0 else 1.0
        solver = CartesianPath(min_fraction=frac, tcp_speed_mps=self.tcp_speed_mps)
        limits = limits_for(state, self.prop("speed_scaling"), self.prop("acceleration_scaling"))
        return solver.plan(state, goal, limits, ik)

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        res = self._line(state, 1.0)
        if not res.ok:
            yield Failure(f"{self.label}: {res.comment}")
            return
        assert res.end_q is not None
        yield Chain.single(_motion_part(self, state, res, res.end_q))

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        res = self._line(state, -1.0)
        if not res.ok:
            yield Failure(f"{self.label}: {res.comment}")
            return
        assert res.trajectory is not None and res.end_q is not None
        rev = SolverResult(res.trajectory.reversed(), res.comment, res.fraction, np.asarray(state.q))
        yield Chain.single(_motion_part(self, state.with_q(res.end_q), rev, np.asarray(state.q)))

    def params(self) -> dict[str, Any]:
        return {"direction": self.direction.round(4).tolist(), "frame": self.frame,
                "min_distance_m": self.min_distance_m, "max_distance_m": self.max_distance_m}


class Gripper(Stage):
    """Open or close the gripper: to ``width_m`` (or 'open'/'close'), pushing with at most ``force_n``.

    Closing on ``object`` plans the fingers at the object's width across them (they stop there),
    while the command still asks for ``width_m`` (0 for 'close') so the grasp squeezes.
    """

    kind = PROPAGATOR
    type_name = "Gripper"

    def __init__(self, name: str | None = None, action: str | None = None, width_m: float | None = None,
                 force_n: float | None = None, object: str | None = None,
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name or action, properties)
        self.object = object
        if (action is None) == (width_m is None):
            raise ConfigError(f"{self.label}: give exactly one of action ('open' | 'close') and width_m")
        if action is not None and action not in ("open", "close"):
            raise ConfigError(f"{self.label}: unknown action {action!r}; actions: 'open', 'close'")
        self.action = action
        self._width = width_m
        self.force_n = force_n

    def width(self, scene: PlanningScene) -> float:
        g = scene.robot.gripper
        w = self._width if self._width is not None else (g.max_opening_m if self.action == "open" else 0.0)
        if not 0.0 <= w <= g.max_opening_m + 1e-9:
            raise PlanningError(f"{self.label}: width {w} m outside 0..{g.max_opening_m} m")
        return float(w)

    def static(self, scene: PlanningScene, gripper_m: float) -> tuple[PlanningScene, float]:
        return scene, self.width(scene)

    def _planned_width(self, state: State) -> float:
        """The opening the fingers stop at: the commanded width, or the held object's width across them."""
        w = self.width(state.scene)
        if self.object is None:
            return w
        obj = state.scene.object(self.object)
        tool_y = state.world_T_tcp.R[:, 1]
        d = np.abs(obj.world_T_object.R.T @ tool_y)
        across = float(d @ np.asarray(obj.size)) if obj.shape == "box" else obj.size[0]
        return float(np.clip(max(w, across), 0.0, state.scene.robot.gripper.max_opening_m))

    def _part(self, start: State, end: State) -> SubSolution:
        g = start.scene.robot.gripper
        force = g.max_force_n if self.force_n is None else float(self.force_n)
        commanded = self.width(start.scene)
        dur = abs(commanded - start.gripper_m) / g.speed_mps + GRIPPER_SETTLE_S
        cmd = GripperCommand(commanded, force, dur)
        note = f"gripper to {commanded * 1000:.0f} mm"
        if abs(commanded - end.gripper_m) > 1e-6:
            note += f" (stops at {end.gripper_m * 1000:.0f} mm on {self.object})"
        return SubSolution(self.name, "gripper", start, end, None, cmd, dur, note)

    def _check(self, s: State) -> Failure | None:
        chk = checker_for(s.scene)
        if not chk.is_free(s.q, s.gripper_m):
            return Failure(f"{self.label}: fingers at {s.gripper_m * 1000:.0f} mm {collision_text(chk, s.q, s.gripper_m)}")
        return None

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        try:
            end = state.with_gripper(self._planned_width(state))
        except PlanningError as e:
            yield Failure(f"{self.label}: {e}")
            return
        bad = self._check(end)
        if bad:
            yield bad
            return
        yield Chain.single(self._part(state, end))

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        start = State(state.q, ctx.gripper_m, ctx.scene)
        bad = self._check(start)
        if bad:
            yield bad
            return
        yield Chain.single(self._part(start, state))

    def params(self) -> dict[str, Any]:
        return {"action": self.action, "width_m": self._width, "force_n": self.force_n, "object": self.object}


class ModifyPlanningScene(Stage):
    """Attach or detach objects (to/from the tcp), allow or forbid collision pairs, add or remove objects,
    drop objects.

    Pairs name object ids, robot bodies or the groups 'gripper', 'fingers', 'robot'. Attach and
    detach use the robot's pose, so they must come after the generator of their run of stages.
    ``drop``: (object, container, bottom z m) triples, applied last: an object let go above a
    container's rim falls in, so it moves straight down until its bottom is at z, and its contact with
    the container (a solid in the planning scene) is allowed from then on.
    """

    kind = PROPAGATOR
    type_name = "ModifyPlanningScene"

    def __init__(self, name: str | None = None, attach: Sequence[str] = (), detach: Sequence[str] = (),
                 allow: Sequence[Sequence[str]] = (), forbid: Sequence[Sequence[str]] = (),
                 add: Sequence[CollisionObject] = (), remove: Sequence[str] = (),
                 drop: Sequence[Sequence[Any]] = (), properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        self.drops = [(str(d[0]), str(d[1]), float(d[2])) for d in drop if len(d) == 3]
        if len(self.drops) != len(drop):
            raise ConfigError(f"{self.label}: a drop is (object, container, bottom z m), got {[list(d) for d in drop]}")
        self.attach_ids = list(attach)
        self.detach_ids = list(detach)
        self.allow_pairs = [tuple(p) for p in allow]
        self.forbid_pairs = [tuple(p) for p in forbid]
        for p in [*self.allow_pairs, *self.forbid_pairs]:
            if len(p) != 2:
                raise ConfigError(f"{self.label}: a collision pair needs two names, got {list(p)}")
        self.add_objects = list(add)
        self.remove_ids = list(remove)

    def _apply(self, scene: PlanningScene, world_T_tcp: SE3 | None) -> PlanningScene:
        # Remove first, then add: "remove X, add X at its new pose" moves an object.
        for oid in self.remove_ids:
            scene = scene.without_object(oid)
        for o in self.add_objects:
            scene = scene.with_object(o)
        if self.attach_ids or self.detach_ids:
            if world_T_tcp is None:
                raise PlanningError(f"{self.label}: attach/detach needs the robot's pose; put it after the generator "
                                    "of its run of stages")
            for oid in self.detach_ids:
                scene = scene.detach(oid, world_T_tcp)
            for oid in self.attach_ids:
                scene = scene.attach(oid, world_T_tcp)
        for a, b in self.allow_pairs:
            scene = scene.allow(a, b)
        for a, b in self.forbid_pairs:
            scene = scene.allow(a, b, allowed=False)
        for oid, container, z in self.drops:
            if oid not in scene.objects:
                raise PlanningError(f"{self.label}: drop: {oid!r} is not a world object (detach it first)")
            obj = scene.objects[oid]
            T = obj.world_T_object
            scene = scene.without_object(oid).with_object(obj.moved(SE3(T.R, np.array([T.t[0], T.t[1], z]))))
            scene = scene.allow(oid, container)
        return scene

    def static(self, scene: PlanningScene, gripper_m: float) -> tuple[PlanningScene, float]:
        return self._apply(scene, None), gripper_m

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        try:
            scene = self._apply(state.scene, state.world_T_tcp)
        except PlanningError as e:
            yield Failure(str(e) if str(e).startswith(self.label) else f"{self.label}: {e}")
            return
        end = state.with_scene(scene)
        yield Chain.single(SubSolution(self.name, "scene", state, end, None, None, 0.0, self._summary()))

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        start = State(state.q, state.gripper_m, ctx.scene)
        yield Chain.single(SubSolution(self.name, "scene", start, state, None, None, 0.0, self._summary()))

    def _summary(self) -> str:
        bits = []
        for verb, items in (("attach", self.attach_ids), ("detach", self.detach_ids), ("remove", self.remove_ids)):
            if items:
                bits.append(f"{verb} {', '.join(items)}")
        if self.add_objects:
            bits.append(f"add {', '.join(o.id for o in self.add_objects)}")
        if self.drops:
            bits.append("drop " + ", ".join(f"{o} into {c}" for o, c, _ in self.drops))
        for verb, pairs in (("allow", self.allow_pairs), ("forbid", self.forbid_pairs)):
            if pairs:
                bits.append(f"{verb} " + ", ".join(f"{a}–{b}" for a, b in pairs))
        return "; ".join(bits)

    def params(self) -> dict[str, Any]:
        return {k: v for k, v in {"attach": self.attach_ids, "detach": self.detach_ids,
                                  "allow": [list(p) for p in self.allow_pairs],
                                  "forbid": [list(p) for p in self.forbid_pairs],
                                  "add": [o.id for o in self.add_objects], "remove": self.remove_ids,
                                  "drop": [[o, c, round(z, 4)] for o, c, z in self.drops]}.items() if v}


# --- connectors ----------------------------------------------------------------------------------
class Connect(Stage):
    """Free motion between the end state of the stage before and the start state of the stage after.

    ``solver``: 'ompl' (``planner`` selects the OMPL planner, RRTConnect by default) or 'joint'.
    """

    kind = CONNECTOR
    type_name = "Connect"

    def __init__(self, name: str | None = None, solver: str = "ompl", planner: str = "RRTConnect",
                 properties: Mapping[str, Any] | None = None) -> None:
        super().__init__(name, properties)
        if solver not in ("ompl", "joint"):
            raise ConfigError(f"{self.label}: unknown solver {solver!r}; solvers: 'ompl', 'joint'")
        if planner not in PLANNERS:
            raise ConfigError(f"{self.label}: unknown planner {planner!r}; planners: {choices(PLANNERS)}")
        self.solver_name = solver
        self.planner = planner

    def _connect(self, a: State, b: State, ctx: Context) -> Iterator[Outcome]:
        why = a.compatible(b)
        if why is not None:
            yield Failure(f"{self.label}: {why}")
            return
        limits = limits_for(a, self.prop("speed_scaling"), self.prop("acceleration_scaling"))
        if self.solver_name == "joint":
            res = JointInterpolation().plan(a, b.q, limits)
        else:
            timeout = min(float(self.prop("timeout_s")), max(0.01, ctx.deadline - time.perf_counter()))
            res = SamplingPlanner(planner=self.planner).plan(a, b.q, limits, timeout)
        if not res.ok:
            yield Failure(f"{self.label}: {res.comment}")
            return
        assert res.trajectory is not None
        part = SubSolution(self.name, "motion", a, b, res.trajectory, None, res.trajectory.duration, res.comment)
        yield Chain.single(part)

    def params(self) -> dict[str, Any]:
        return {"solver": self.solver_name, "planner": self.planner}


__all__ = ["CurrentState", "FixedState", "GeneratePose", "GenerateGraspPose", "GeneratePlacePose", "ComputeIK",
           "MoveTo", "MoveRelative", "Gripper", "ModifyPlanningScene", "Connect", "PoseGenerator", "PoseTarget",
           "as_pose", "top_down"]
