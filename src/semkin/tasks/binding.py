"""Binding: a task instance's slots -> frames and values from the perceived scene.

Everything comes from perception: mark ids resolve to the frames ``mark_<id>`` of the frame tree,
and the planning scene is built from the perceived marks (their frames and extents), never from
the simulator. Expressions a template may use (each a one-key mapping):

- ``$slot``: a mark slot -> the planning-scene object ``mark_<id>``; enum and number slots -> value
- ``{above: $slot, fingertips_m: h}``: tcp pointing down, fingertips ``h`` above the mark's top
- ``{place_on: $slot}``: the carried object's bottom-centre pose at the target (on a surface at
  its perceived height; 1 cm above a container's rim at its centre; 2 mm above a hole's board top)
- ``{board_of: $slot}``: the board a hole belongs to, as a planning-scene object
- ``{push_start: $slot, direction: $dir, gap_m: g}``: tcp behind the object, fingertips 6 mm up
- ``{direction_vector: $dir}``: the world vector of an image direction
- ``{moved: $slot, direction: $dir, distance_m: d}``: the object's collision object after a push
- ``{sum: [a, b, ...]}``: a number
- ``{pregrasp_width: $slot}``: the gripper opening to approach the object with (m)
- ``{release_width: $slot}``: the opening that lets go of the held object without hitting neighbours (m)
- ``{touching: $slot}``: collision pairs of the object with the table and everything it touches
- ``{fingers_near: $slot, radius_m: r}``: collision pairs of the fingers with what stands within r of a mark
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from semkin.core.directions import DIRECTIONS, canonical, direction_xyz
from semkin.core.errors import ConfigError, SemkinError, choices
from semkin.core.frames import FrameTree
from semkin.core.polygons import penetration, rectangle
from semkin.core.se3 import SE3, rot_z
from semkin.library import Primitive
from semkin.motion.scene import CollisionObject, PlanningScene
from semkin.perception.types import CONTAINERS, Mark, PerceivedScene
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription

FINGERTIP_BELOW_TCP_M = 0.010
PUSH_FINGERTIP_HEIGHT_M = 0.006
FINGER_HALF_WIDTH_M = 0.012


class BindingError(SemkinError):
    """A slot could not be bound to the scene (unknown mark, wrong shape, missing board)."""


def object_id(mark: Mark) -> str:
    """The planning-scene id of a mark's object (= its frame name)."""
    return mark.frame


def world_T_bottom(mark: Mark) -> SE3:
    """Bottom-centre pose of a mark's object: its top-centre frame lowered by its height."""
    return mark.world_T_mark @ SE3.from_translation([0.0, 0.0, -mark.extents_m[2]])


def collision_object(mark: Mark) -> CollisionObject | None:
    """The planning-scene object of a mark (holes are part of their board: None)."""
    if mark.shape == "hole":
        return None
    length, width, height = (max(float(v), 0.004) for v in mark.extents_m)
    pose = world_T_bottom(mark)
    if mark.shape in ("cylinder", "peg", "bowl"):
        return CollisionObject.cylinder(object_id(mark), max(length, width), height, pose)
    if mark.shape == "sphere":
        return CollisionObject.sphere(object_id(mark), max(length, width, height), pose)
    return CollisionObject.box(object_id(mark), (length, width, height), pose)


def planning_scene(scene: PerceivedScene, robot: RobotDescription = DEFAULT_ROBOT) -> PlanningScene:
    """The table (the known workcell) plus one collision object per perceived mark."""
    objects = [CollisionObject.table()]
    for m in scene.marks:
        o = collision_object(m)
        if o is not None:
            objects.append(o)
    return PlanningScene.from_objects(objects, robot=robot)


def frame_tree(scene: PerceivedScene) -> FrameTree:
    tree = FrameTree()
    tree.set("camera_color_optical_frame", "world", scene.observation.world_T_camera)
    for m in scene.marks:
        tree.set(m.frame, "world", m.world_T_mark)
    return tree


def down(yaw: float, position: Any) -> SE3:
    """tcp pointing straight down (z = world -z) with tool x at ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    return SE3(np.column_stack([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]]), np.asarray(position, float))


def yaw_of(T: SE3) -> float:
    return math.atan2(T.R[1, 0], T.R[0, 0])


@dataclass(frozen=True)
class Binder:
    """Resolves one step's template expressions against the perceived scene."""

    scene: PerceivedScene
    template: Primitive
    slots: Mapping[str, Any]
    tree: FrameTree
    where: str
    template_robot: RobotDescription = DEFAULT_ROBOT

    def mark(self, slot: str) -> Mark:
        v = self.slots.get(slot)
        try:
            return self.scene.mark(int(v))  # type: ignore[arg-type]
        except (SemkinError, TypeError, ValueError):
            raise BindingError(f"{self.where}: slot {slot!r} = {v!r} is not a mark of this scene; marks: "
                               f"{choices(m.id for m in self.scene.marks)}") from None

    def world_T(self, slot: str) -> SE3:
        return self.tree.lookup("world", self.mark(slot).frame)

    def resolve(self, value: Any) -> Any:
        if isinstance(value, str) and value.startswith("$"):
            return self._slot_value(value[1:])
        if isinstance(value, list):
            return [self.resolve(v) for v in value]
        if isinstance(value, Mapping):
            if len(value) >= 1 and next(iter(value)) in _EXPRESSIONS:
                key = next(iter(value))
                return _EXPRESSIONS[key](self, value)
            return {k: self.resolve(v) for k, v in value.items()}
        return value

    def _slot_name(self, ref: Any) -> str:
        if not (isinstance(ref, str) and ref.startswith("$")):
            raise ConfigError(f"{self.where}: expected a $slot reference, got {ref!r}")
        return ref[1:]

    def _slot_value(self, name: str) -> Any:
        if name not in self.template.slots:
            raise ConfigError(f"{self.where}: unknown slot ${name}; slots: {choices(self.template.slots)}")
        s = self.template.slots[name]
        if s.type == "mark":
            return object_id(self.mark(name))
        v = self.slots.get(name)
        if s.type == "number":
            return float(v)  # type: ignore[arg-type]
        return v


def _above(b: Binder, e: Mapping[str, Any]) -> SE3:
    slot = b._slot_name(e["above"])
    T = b.world_T(slot)
    h = float(e.get("fingertips_m", 0.05))
    return down(yaw_of(T), T.t + [0.0, 0.0, h + FINGERTIP_BELOW_TCP_M])


def _place_on(b: Binder, e: Mapping[str, Any]) -> SE3:
    slot = b._slot_name(e["place_on"])
    m = b.mark(slot)
    T = b.world_T(slot)
    yaw = yaw_of(T)
    if m.shape == "hole":
        board = _board(b, m)
        top = board.world_T_mark.t[2]
        return SE3(rot_z(yaw_of(board.world_T_mark)), np.array([T.t[0], T.t[1], top + 0.002]))
    carried = b.mark(b._slot_name(e["object"])) if "object" in e else None
    xy = free_spot(b.scene, m, carried)
    if m.shape in CONTAINERS:
        return SE3(rot_z(yaw), np.array([xy[0], xy[1], T.t[2] + 0.010]))
    return SE3(rot_z(yaw), np.array([xy[0], xy[1], T.t[2] + 0.001]))


def free_spot(scene: PerceivedScene, target: Mark, carried: Mark | None, step_m: float = 0.01) -> np.ndarray:
    """Where on ``target`` to put ``carried``: the point nearest the target's centre whose distance to
    every other object resting on the target leaves room for the carried object (+ 1.5 cm); the
    centre when nothing else is there (or no point has room)."""
    T = target.world_T_mark
    centre = np.asarray(T.t[:2], dtype=float)
    half = 0.5 * (max(carried.extents_m[:2]) if carried is not None else 0.03)
    R2 = T.R[:2, :2]
    hx, hy = target.extents_m[0] / 2, target.extents_m[1] / 2

    def inside(p: np.ndarray, pad: float) -> bool:
        loc = R2.T @ (p - centre)
        return bool(abs(loc[0]) <= hx - pad and abs(loc[1]) <= hy - pad)

    others = [m for m in scene.marks if m.id not in (target.id, getattr(carried, "id", None))
              and m.shape not in ("hole", "board") and inside(np.asarray(m.position[:2]), -0.005)]
    if not others:
        return centre
    rects = [(np.asarray(m.position[:2]), m.world_T_mark.R[:2, :2], np.asarray(m.extents_m[:2]) / 2) for m in others]

    def room(p: np.ndarray) -> float:
        """Distance from ``p`` to the nearest other object's footprint rectangle."""
        return min(float(np.linalg.norm(np.maximum(np.abs(Rm.T @ (p - c)) - h, 0.0))) for c, Rm, h in rects)

    need = half * math.sqrt(2) + 0.015
    best: tuple[float, np.ndarray] | None = None
    for u in np.arange(-hx, hx + 1e-9, step_m):
        for v in np.arange(-hy, hy + 1e-9, step_m):
            p = centre + R2 @ np.array([u, v])
            if not inside(p, half * 0.8) or room(p) < need:
                continue
            d = float(np.hypot(u, v))
            if best is None or d < best[0]:
                best = (d, p)
    return centre if best is None else best[1]


def _board(b: Binder, hole: Mark) -> Mark:
    if hole.board is None:
        raise BindingError(f"{b.where}: hole mark {hole.id} belongs to no board")
    return b.scene.mark(hole.board)


def _board_of(b: Binder, e: Mapping[str, Any]) -> str:
    return object_id(_board(b, b.mark(b._slot_name(e["board_of"]))))


def _direction(b: Binder, ref: Any) -> np.ndarray:
    d = b.resolve(ref)
    try:
        return direction_xyz(canonical(str(d)))
    except ConfigError:
        raise BindingError(f"{b.where}: unknown direction {d!r}; directions: {choices(DIRECTIONS)}") from None


def _push_start(b: Binder, e: Mapping[str, Any]) -> SE3:
    slot = b._slot_name(e["push_start"])
    m = b.mark(slot)
    d = _direction(b, e["direction"])
    bottom = world_T_bottom(m)
    # Half the object's extent along the push direction (its footprint rectangle).
    R = bottom.R
    half = 0.5 * (abs(R[:, 0] @ d) * m.extents_m[0] + abs(R[:, 1] @ d) * m.extents_m[1])
    gap = float(e.get("gap_m", 0.015))
    centre = bottom.t - d * (half + gap + FINGER_HALF_WIDTH_M)
    tcp_z = bottom.t[2] + PUSH_FINGERTIP_HEIGHT_M + FINGERTIP_BELOW_TCP_M
    return down(math.atan2(d[1], d[0]), [centre[0], centre[1], tcp_z])


def _direction_vector(b: Binder, e: Mapping[str, Any]) -> list[float]:
    return _direction(b, e["direction_vector"]).tolist()


def _moved(b: Binder, e: Mapping[str, Any]) -> CollisionObject:
    m = b.mark(b._slot_name(e["moved"]))
    d = _direction(b, e["direction"])
    dist = float(b.resolve(e["distance_m"]))
    o = collision_object(m)
    assert o is not None
    return CollisionObject(o.id, o.shape, o.size, SE3.from_translation(d * dist) @ o.world_T_object)


def _pregrasp_width(b: Binder, e: Mapping[str, Any]) -> float:
    """Open only as wide as the object needs (its widest graspable side + 16 mm, at most the full
    opening: a 46 mm object is approached with 2 mm a side): full opening would hit neighbours
    standing close by."""
    m = b.mark(b._slot_name(e["pregrasp_width"]))
    g = b.template_robot.gripper
    sides = [s for s in (m.extents_m[0], m.extents_m[1]) if s <= g.usable_opening_m] or [min(m.extents_m[:2])]
    return float(min(g.max_opening_m, max(sides) + 0.016))


def _release_width(b: Binder, e: Mapping[str, Any]) -> float:
    """Open just enough to let go: the widest side the object can be held across + ``margin_m``
    (the grasp may be across either side). A full opening would hit pegs seated in the
    neighbouring holes or the walls of a container."""
    m = b.mark(b._slot_name(e["release_width"]))
    g = b.template_robot.gripper
    sides = [s for s in m.extents_m[:2] if s <= g.usable_opening_m] or [min(m.extents_m[:2])]
    return float(min(g.max_opening_m, max(sides) + float(e.get("margin_m", 0.014))))


def _fingers_near(b: Binder, e: Mapping[str, Any]) -> list[list[str]]:
    """Collision pairs of the fingers with the objects standing within ``radius_m`` of a mark (pegs in
    the holes around a target hole: the fingers pass them with millimetres to spare)."""
    m = b.mark(b._slot_name(e["fingers_near"]))
    r = float(e.get("radius_m", 0.05))
    c = np.asarray(m.position[:2])
    return [["fingers", object_id(o)] for o in b.scene.marks
            if o.id != m.id and o.shape not in ("hole", "board") and float(np.linalg.norm(np.asarray(o.position[:2]) - c)) < r]


def _touching(b: Binder, e: Mapping[str, Any]) -> list[list[str]]:
    """Collision pairs of the mark's object with every object it touches (what it rests on or leans
    against), so that it may be lifted off them."""
    m = b.mark(b._slot_name(e["touching"]))
    o = collision_object(m)
    assert o is not None
    pairs = [[o.id, "table"]]
    for other in b.scene.marks:
        if other.id == m.id or other.shape == "hole":
            continue
        if _boxes_touch(m, other, gap_m=0.008):
            pairs.append([o.id, object_id(other)])
    return pairs


def _boxes_touch(a: Mark, c: Mark, gap_m: float) -> bool:
    """Whether the footprints (``a``'s grown by ``gap_m``) overlap and the height ranges meet."""
    za = (a.world_T_mark.t[2] - a.extents_m[2], a.world_T_mark.t[2])
    zc = (c.world_T_mark.t[2] - c.extents_m[2], c.world_T_mark.t[2])
    if za[0] > zc[1] + gap_m or zc[0] > za[1] + gap_m:
        return False
    return penetration(_footprint(a, gap_m), _footprint(c, 0.0)) > 0


def _footprint(m: Mark, grow: float) -> np.ndarray:
    T = m.world_T_mark
    return rectangle(T.t[0], T.t[1], yaw_of(T), m.extents_m[0] + 2 * grow, m.extents_m[1] + 2 * grow)


def _sum(b: Binder, e: Mapping[str, Any]) -> float:
    return float(sum(float(b.resolve(v)) for v in e["sum"]))


_EXPRESSIONS = {
    "above": _above,
    "place_on": _place_on,
    "board_of": _board_of,
    "push_start": _push_start,
    "direction_vector": _direction_vector,
    "moved": _moved,
    "sum": _sum,
    "pregrasp_width": _pregrasp_width,
    "release_width": _release_width,
    "touching": _touching,
    "fingers_near": _fingers_near,
}
EXPRESSIONS: tuple[str, ...] = tuple(_EXPRESSIONS)
