"""The planning scene: what the planner believes about the world, built from what the caller gives it.

A scene holds collision objects (boxes, cylinders, spheres) resting in the world, objects
attached to the tcp (they move with it), and allowed collision pairs. It never reads the
simulator: the caller (later: perception) supplies every object.

Object frames follow DESIGN.md: the origin is the centre of the object's bottom face, ``size``
is its extents ``[x, y, z]`` in its own frame (cylinder and sphere: ``[d, d, h]`` and ``[d, d, d]``).
Scenes are immutable values; every change returns a new scene.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

from semkin.core.errors import choices
from semkin.core.se3 import SE3
from semkin.motion.errors import PlanningError
from semkin.robot.description import DEFAULT_ROBOT, LINK_NAMES, RobotDescription

Shape = Literal["box", "cylinder", "sphere"]
SHAPES: tuple[str, ...] = ("box", "cylinder", "sphere")

#: Robot bodies by collision group. Names usable in allowed collision pairs: an object id, a
#: robot body name, or one of these groups.
ROBOT_BODIES: tuple[str, ...] = ("base_link", *LINK_NAMES, "tool0", "finger_left", "finger_right")
GROUPS: dict[str, tuple[str, ...]] = {
    "robot": ROBOT_BODIES,
    "gripper": ("tool0", "finger_left", "finger_right"),
    "fingers": ("finger_left", "finger_right"),
}


@dataclass(frozen=True, eq=False)
class CollisionObject:
    """A box, cylinder or sphere. ``world_T_object`` puts the centre of its bottom face."""

    id: str
    shape: Shape
    size: tuple[float, float, float]
    world_T_object: SE3 = field(default_factory=SE3.identity)

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise PlanningError(f"collision object {self.id!r}: unknown shape {self.shape!r}; shapes: {choices(SHAPES)}")
        size = tuple(float(v) for v in self.size)
        if len(size) != 3 or min(size) <= 0:
            raise PlanningError(f"collision object {self.id!r}: size {list(self.size)} must be 3 positive extents in m")
        object.__setattr__(self, "size", size)

    @staticmethod
    def box(id: str, size: Iterable[float], world_T_object: SE3) -> CollisionObject:
        return CollisionObject(id, "box", tuple(size), world_T_object)  # type: ignore[arg-type]

    @staticmethod
    def cylinder(id: str, diameter: float, height: float, world_T_object: SE3) -> CollisionObject:
        return CollisionObject(id, "cylinder", (diameter, diameter, height), world_T_object)

    @staticmethod
    def sphere(id: str, diameter: float, world_T_object: SE3) -> CollisionObject:
        return CollisionObject(id, "sphere", (diameter, diameter, diameter), world_T_object)

    @staticmethod
    def table(id: str = "table", x: tuple[float, float] = (-0.25, 0.95), y: tuple[float, float] = (-0.6, 0.6),
              thickness: float = 0.04) -> CollisionObject:
        """A table slab whose top is the plane z = 0."""
        centre = [(x[0] + x[1]) / 2, (y[0] + y[1]) / 2, -thickness]
        return CollisionObject(id, "box", (x[1] - x[0], y[1] - y[0], thickness), SE3.from_translation(centre))

    @property
    def height(self) -> float:
        return self.size[2]

    def geometry_key(self) -> tuple[Any, ...]:
        return (self.id, self.shape, tuple(round(v, 6) for v in self.size))

    def moved(self, world_T_object: SE3) -> CollisionObject:
        return replace(self, world_T_object=world_T_object)

    def as_dict(self) -> dict[str, Any]:
        return {"id": self.id, "shape": self.shape, "size": [round(v, 5) for v in self.size],
                "world_T_object": self.world_T_object.as_dict()}


@dataclass(frozen=True, eq=False)
class AttachedObject:
    """An object held by the gripper: it moves rigidly with the tcp."""

    object: CollisionObject
    tcp_T_object: SE3


@dataclass(frozen=True, eq=False)
class PlanningScene:
    """Robot model + world objects + attached objects + allowed collision pairs (immutable).

    ``padding_m`` inflates the distance at which a robot or attached geometry counts as touching a
    world object (not robot self-collision), to absorb tracking error in execution.
    """

    robot: RobotDescription = DEFAULT_ROBOT
    objects: Mapping[str, CollisionObject] = field(default_factory=dict)
    attached: Mapping[str, AttachedObject] = field(default_factory=dict)
    allowed: frozenset[frozenset[str]] = frozenset()
    padding_m: float = 0.005

    @staticmethod
    def from_objects(objects: Iterable[CollisionObject], robot: RobotDescription = DEFAULT_ROBOT,
                     padding_m: float = 0.005) -> PlanningScene:
        objs: dict[str, CollisionObject] = {}
        for o in objects:
            if o.id in objs:
                raise PlanningError(f"planning scene: duplicate object id {o.id!r}")
            if o.id in ROBOT_BODIES or o.id in GROUPS:
                raise PlanningError(f"planning scene: object id {o.id!r} is a robot body or group name")
            objs[o.id] = o
        return PlanningScene(robot=robot, objects=objs, padding_m=padding_m)

    # --- queries ------------------------------------------------------------------------------
    def ids(self) -> list[str]:
        return [*self.objects, *self.attached]

    def object(self, oid: str) -> CollisionObject:
        """A world or attached object (an attached one's ``world_T_object`` is where it was attached)."""
        if oid in self.objects:
            return self.objects[oid]
        if oid in self.attached:
            return self.attached[oid].object
        raise PlanningError(f"planning scene: unknown object {oid!r}; objects: {choices(self.ids()) or 'none'}")

    def is_allowed(self, a: str, b: str) -> bool:
        return frozenset((a, b)) in self.allowed

    def names(self) -> list[str]:
        """Every name an allowed-collision pair may use."""
        return [*self.ids(), *ROBOT_BODIES, *GROUPS]

    def geometry_key(self) -> tuple[Any, ...]:
        """What the collision model depends on: object ids, shapes and sizes (not poses)."""
        return tuple(sorted(o.geometry_key() for o in [*self.objects.values(), *(a.object for a in self.attached.values())]))

    def state_key(self) -> tuple[Any, ...]:
        """Everything but the robot's joints: two states with equal keys can be joined by arm motion."""
        objs = tuple(sorted((o.id, tuple(np.round(o.world_T_object.matrix()[:3].ravel(), 5))) for o in self.objects.values()))
        att = tuple(sorted((k, tuple(np.round(a.tcp_T_object.matrix()[:3].ravel(), 5))) for k, a in self.attached.items()))
        allowed = tuple(sorted(tuple(sorted(p)) for p in self.allowed))
        return (self.geometry_key(), objs, att, allowed, round(self.padding_m, 6))

    # --- changes (each returns a new scene) ---------------------------------------------------
    def with_object(self, obj: CollisionObject) -> PlanningScene:
        if obj.id in self.attached:
            raise PlanningError(f"planning scene: object {obj.id!r} is attached; detach it before re-adding it")
        return replace(self, objects={**self.objects, obj.id: obj})

    def without_object(self, oid: str) -> PlanningScene:
        self.object(oid)
        objs = {k: v for k, v in self.objects.items() if k != oid}
        att = {k: v for k, v in self.attached.items() if k != oid}
        return replace(self, objects=objs, attached=att)

    def attach(self, oid: str, world_T_tcp: SE3) -> PlanningScene:
        if oid in self.attached:
            raise PlanningError(f"attach: object {oid!r} is already attached")
        if oid not in self.objects:
            raise PlanningError(f"attach: unknown object {oid!r}; world objects: {choices(self.objects) or 'none'}")
        obj = self.objects[oid]
        tcp_T_object = world_T_tcp.inverse() @ obj.world_T_object
        objs = {k: v for k, v in self.objects.items() if k != oid}
        return replace(self, objects=objs, attached={**self.attached, oid: AttachedObject(obj, tcp_T_object)})

    def detach(self, oid: str, world_T_tcp: SE3) -> PlanningScene:
        if oid not in self.attached:
            raise PlanningError(f"detach: object {oid!r} is not attached; attached: {choices(self.attached) or 'none'}")
        a = self.attached[oid]
        att = {k: v for k, v in self.attached.items() if k != oid}
        return replace(self, objects={**self.objects, oid: a.object.moved(world_T_tcp @ a.tcp_T_object)}, attached=att)

    def allow(self, a: str, b: str, allowed: bool = True) -> PlanningScene:
        """Allow (or forbid again) contacts between ``a`` and ``b`` (object ids, robot bodies or groups)."""
        valid = self.names()
        for n in (a, b):
            if n not in valid:
                raise PlanningError(f"allowed collisions: unknown name {n!r}; names: {choices(valid)}")
        pair = frozenset((a, b))
        return replace(self, allowed=self.allowed | {pair} if allowed else self.allowed - {pair})

    def attached_world_T_object(self, oid: str, world_T_tcp: SE3) -> SE3:
        return world_T_tcp @ self.attached[oid].tcp_T_object

    def as_dict(self) -> dict[str, Any]:
        return {
            "objects": [o.as_dict() for o in self.objects.values()],
            "attached": {k: {"object": a.object.as_dict(), "tcp_T_object": a.tcp_T_object.as_dict()}
                         for k, a in self.attached.items()},
            "allowed": sorted(sorted(p) for p in self.allowed),
            "padding_m": self.padding_m,
        }
