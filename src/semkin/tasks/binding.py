"""Binding: a task instance's slots -> frames and values from the perceived scene.

Everything comes from perception: mark ids resolve to the frames ``mark_<id>`` of the frame tree,
and the planning scene is built from the perceived marks (their frames and extents), never from
the simulator. Expressions a template may use (each a one-key mapping):

- ``$slot``: a mark slot -> the planning-scene object ``mark_<id>``; enum and number slots -> value
- ``{above: $slot, fingertips_m: h}``: tcp pointing down, fingertips ``h`` above the mark's top
- ``{place_on: $slot, object: $slot}``: the carried object's bottom-centre pose at the target, at
  the free spot nearest its centre (``free_spot``: on a surface at its perceived height; 1 cm above
  a container's rim; 2 mm above a hole's board top); a ``NoRoom`` binding error when nothing fits
- ``{place_at: $position, object: $slot}``: the carried object's bottom-centre pose on the table at
  the nearest free, reachable spot within ``PLACE_AT_TOLERANCE_M`` of the position (``table_spot``)
- ``{board_of: $slot}``: the board a hole belongs to, as a planning-scene object
- ``{push_start: $slot, direction: $dir, distance_m: d, leg: first|last, gap_m: g}``: tcp behind the
  object for one leg of the push (``push_legs``: one for a round object, at most two square to a
  box's faces), fingertips low (``push_fingertip_height``)
- ``{push_vector: ..., leg: L}``, ``{push_length: ..., leg: L, plus_m: p}``: a leg's world unit
  vector and its length (+ p); ``{push_opening: $slot}``: the finger opening to push with (m);
  ``{two_leg_push: ...}``: whether the push has two legs (for ``when``)
- ``{direction_vector: $dir}``: the world vector of an image direction
- ``{moved: $slot, direction: $dir, distance_m: d, leg: L}``: the object's collision object after a
  push (or its first leg)
- ``{sum: [a, b, ...]}``: a number
- ``{pregrasp_width: $slot}``: the gripper opening to approach the object with (m)
- ``{release_width: $slot}``: the opening that lets go of the held object without hitting neighbours (m)
- ``{touching: $slot}``: collision pairs of the object with the table and everything it touches
- ``{fingers_near: $slot, radius_m: r}``: collision pairs of the fingers with what stands within r of a mark
- ``{drop_into: $target, object: $slot}``: ``[[object, container, floor z]]`` when the target is a
  container (the object let go above its rim falls to its floor: ``ModifyPlanningScene``'s
  ``drop``), else ``[]``
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from semkin.core.directions import DIRECTIONS, canonical, direction_xyz
from semkin.core.errors import ConfigError, SemkinError, choices
from semkin.core.frames import FrameTree
from semkin.core.polygons import penetration, rectangle
from semkin.core.se3 import SE3, rot_z
from semkin.library import Primitive
from semkin.library.positions import REACH_M, check_position, parse_position, resolve_xy
from semkin.library.verification import inside
from semkin.motion.scene import CollisionObject, PlanningScene
from semkin.perception.types import CONTAINERS, Mark, PerceivedScene
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription

FINGERTIP_BELOW_TCP_M = 0.010
PUSH_FINGERTIP_HEIGHT_M = 0.006
#: The palm's clearance above a pushed object's top (m): the planning scene pads by 5 mm.
PUSH_PALM_CLEARANCE_M = 0.008
#: Raised fingertips stay below this fraction of a pushed object's smaller half-width (friction ~1).
PUSH_TIP_RATIO = 0.8
FINGER_HALF_WIDTH_M = 0.012
#: A push leg shorter than this is left out (m).
PUSH_LEG_MIN_M = 0.004
#: A round object is pushed between the fingertips opened to this fraction of its diameter (at most
#: ``PUSH_CAGE_MAX_M``).
PUSH_CAGE_FRACTION = 0.6
PUSH_CAGE_MAX_M = 0.03
#: Shapes whose footprint is a disc.
ROUND_SHAPES = ("cylinder", "peg", "sphere", "bowl")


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
    #: Where earlier steps of the same task put objects (mark id -> Placed), shared by the task's
    #: binders and filled as they bind, so that a later step sees a target as it will be then.
    planned: dict[int, Placed] = field(default_factory=dict)
    #: Where each mark was when the command began (mark id -> world xyz, m): what ``start of MARK``
    #: resolves to. Empty: this scene is the command's first perception.
    start: Mapping[int, Any] = field(default_factory=dict)
    #: How many later steps of the task put an object on or into each mark (mark id -> count): a
    #: target that will take more is packed from a corner (``free_spot``'s ``pack``).
    incoming: Mapping[int, int] = field(default_factory=dict)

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
    try:
        xy = free_spot(b.scene, m, carried, planned=b.planned, pack=b.incoming.get(m.id, 0) > 0)
    except NoRoom as err:
        raise BindingError(f"{b.where}: {err}") from None
    if m.shape in CONTAINERS:
        z = max(T.t[2] + CONTAINER_DROP_M, _top_inside(b, m, carried) + ABOVE_CONTENTS_M)
        if carried is not None:
            b.planned[carried.id] = Placed(xy.copy(), float(max(carried.extents_m[:2])), m.id,
                                           top_m=_floor_z(m) + float(carried.extents_m[2]))
        return SE3(rot_z(yaw), np.array([xy[0], xy[1], z]))
    if carried is not None:
        b.planned[carried.id] = Placed(xy.copy(), float(max(carried.extents_m[:2])), m.id)
    return SE3(rot_z(yaw), np.array([xy[0], xy[1], T.t[2] + 0.001]))


#: How far above a container's rim (m) the carried object's bottom is let go ...
CONTAINER_DROP_M = 0.010
#: ... or above the highest top of what is already in it, when that stands higher (the planning
#: scene's 5 mm padding and 3 mm to spare).
ABOVE_CONTENTS_M = 0.008


def _top_inside(b: Binder, container: Mark, carried: Mark | None) -> float:
    """The highest top (world z, m) of what lies in ``container``: the marks seen inside it and what
    earlier steps of the task put there (at its floor); -inf when it is empty."""
    tops = [float(o.position[2]) for o in b.scene.marks
            if o.id not in (container.id, getattr(carried, "id", None)) and o.id not in b.planned
            and o.shape not in ("hole", "board") and inside(np.asarray(o.position[:2], float), container, margin=0.0)]
    tops += [p.top_m for mid, p in b.planned.items() if p.on == container.id and p.top_m is not None]
    return max(tops, default=-math.inf)


def _floor_z(container: Mark) -> float:
    """World z (m) of a container's floor: its rim's height less its depth, plus a wall's thickness."""
    return float(container.world_T_mark.t[2] - container.extents_m[2] + CONTAINER_WALL_M)


class NoRoom(BindingError):
    """No spot on or in a target leaves room for the carried object."""


@dataclass(frozen=True)
class Placed:
    """Where an earlier step of the same task puts an object: its centre (world xy, m), the side of
    the square (aligned with the target) its footprint takes in any of its place rotations, and the
    mark it goes on or into."""

    xy: np.ndarray
    side_m: float
    on: int
    #: Its top (world z, m) where it comes to rest in a container (it falls to the floor); None elsewhere.
    top_m: float | None = None


#: ``Placed.on`` of an object an earlier step leaves on the table (pushed).
TABLE_ON = -1

#: Room (m) between a placed object's footprint and its neighbours'. Inside a container objects may
#: nearly touch: the carried object is let go above the rim and drops in, so a perceived neighbour
#: needs only a margin for perception's error, and one that an earlier step of the task puts there
#: (which the planning scene holds where it was let go, above the rim) the planning scene's 5 mm
#: padding. On a surface the fingers come down beside the object: a finger (12 mm) and its clearance
#: on every side.
CONTAINER_GAP_M = 0.003
PLANNED_GAP_M = 0.006
SURFACE_GAP_M = 0.015
#: A mark counts as standing on a surface when its top is this much (m) above the surface's top.
SURFACE_ABOVE_M = 0.004
#: Wall thickness assumed for containers (perception sees the rim, not the wall), m.
CONTAINER_WALL_M = 0.007
#: Spacing of the candidate spots searched on a target, m.
SPOT_STEP_M = 0.0025


def free_spot(scene: PerceivedScene, target: Mark, carried: Mark | None, step_m: float = SPOT_STEP_M,
              planned: Mapping[int, Placed] | None = None, pack: bool = False) -> np.ndarray:
    """Where on or in ``target`` to put ``carried`` (world xy): the candidate nearest the target's
    centre (``pack``, when later steps put more on the target: nearest one corner of it, so that the
    objects fill it from that corner and leave the rest free) where the carried object's footprint, in one of the two orientations its place rotations
    give it (its axes along the target's), keeps ``CONTAINER_GAP_M`` (inside a bowl or tray) or
    ``SURFACE_GAP_M`` (on a plate, board, box or cylinder) from every other object on the target.

    The others are the marks perceived on the target (less those an earlier step of the task moves
    away) and the objects earlier steps put there (``planned``). Inside a container the footprint must
    clear the walls (``CONTAINER_WALL_M``; a bowl is round); on a surface at most a tenth of its
    width overhangs the edge. The centre when nothing else is there; ``NoRoom``
    naming the target when nothing fits."""
    planned = planned or {}
    T = target.world_T_mark
    centre = np.asarray(T.t[:2], dtype=float)
    yaw = yaw_of(T)
    R2 = T.R[:2, :2]
    hx, hy = target.extents_m[0] / 2, target.extents_m[1] / 2
    carried_id = getattr(carried, "id", None)
    size = np.asarray(carried.extents_m[:2], float) if carried is not None else np.array([0.06, 0.06])
    round_ = carried is not None and carried.shape in ("cylinder", "peg", "sphere")
    contained = target.shape in CONTAINERS

    def on_target(p: np.ndarray, pad: float) -> bool:
        loc = R2.T @ (p - centre)
        return bool(abs(loc[0]) <= hx - pad and abs(loc[1]) <= hy - pad)

    others: list[tuple[np.ndarray, float]] = []  # footprint, room to keep from it
    gap = CONTAINER_GAP_M if contained else SURFACE_GAP_M
    for m in scene.marks:
        if m.id in (target.id, carried_id) or m.shape in ("hole", "board") or m.id in planned:
            continue
        # On a surface, what stands on it reaches above its top: a mark seen lower (the rim of a wider
        # box below a stacked one) is not on it.
        if on_target(np.asarray(m.position[:2]), -0.005) and (contained or m.position[2] > T.t[2] + SURFACE_ABOVE_M):
            others.append((_footprint(m, 0.0), gap))
    for mid, pl in planned.items():
        if pl.on == target.id and mid != carried_id:
            others.append((rectangle(pl.xy[0], pl.xy[1], yaw, pl.side_m, pl.side_m), max(gap, PLANNED_GAP_M)))
    if not others and not pack:
        return centre
    shapes = [(size[0], size[1])] if round_ or abs(size[0] - size[1]) < 1e-3 else [(size[0], size[1]), (size[1], size[0])]

    def fits(p: np.ndarray) -> bool:
        loc = R2.T @ (p - centre)
        for sx, sy in shapes:
            if contained:
                if target.shape == "bowl":
                    reach = float(np.hypot(*loc)) + sx / 2 if round_ else math.hypot(abs(loc[0]) + sx / 2,
                                                                                     abs(loc[1]) + sy / 2)
                    if reach > min(hx, hy) - CONTAINER_WALL_M:
                        continue
                elif abs(loc[0]) + sx / 2 > hx - CONTAINER_WALL_M or abs(loc[1]) + sy / 2 > hy - CONTAINER_WALL_M:
                    continue
            elif not on_target(p, 0.4 * min(sx, sy)):
                continue
            if all(penetration(rectangle(p[0], p[1], yaw, sx + 2 * g, sy + 2 * g), o) <= 0 for o, g in others):
                return True
        return False

    uu, vv = np.meshgrid(np.arange(-hx, hx + 1e-9, step_m), np.arange(-hy, hy + 1e-9, step_m), indexing="ij")
    order = np.argsort(np.hypot(uu + hx, vv + hy) if pack else np.hypot(uu, vv), axis=None, kind="stable")
    for k in order:
        p = centre + R2 @ np.array([uu.flat[k], vv.flat[k]])
        if fits(p):
            return p
    what = f"the {carried.color} {carried.shape} (mark {carried.id})" if carried is not None else "an object"
    prep = "in" if contained else "on"
    raise NoRoom(f"no room {prep} mark {target.id} ({target.color} {target.shape}) for {what}: the "
                 f"{len(others)} object(s) already there or put there by earlier steps leave no spot for it")


#: How far (m) from the position a ``place_at`` names the object may be put, when that very point is
#: taken or out of reach.
PLACE_AT_TOLERANCE_M = 0.08


def _place_at(b: Binder, e: Mapping[str, Any]) -> SE3:
    """The carried object's bottom-centre pose on the table at the position a ``position`` slot names."""
    text = b.resolve(e["place_at"])
    carried = b.mark(b._slot_name(e["object"]))
    try:
        pos = parse_position(text)
    except ConfigError as err:
        raise BindingError(f"{b.where}: {err}") from None
    known = frozenset(b.start) if pos.kind == "start" and b.start else frozenset(m.id for m in b.scene.marks)
    why = check_position(pos, known)
    if why is not None:
        raise BindingError(f"{b.where}: position {text!r}: {why}"
                           + (" when the command began" if pos.kind == "start" and b.start else ""))

    def xy_of(mid: int) -> np.ndarray:
        if mid in b.planned:
            return b.planned[mid].xy
        return np.asarray(b.scene.mark(mid).position[:2], float)

    def start_xy_of(mid: int) -> np.ndarray:
        if b.start:
            return np.asarray(b.start[mid], float)[:2]
        return np.asarray(b.scene.mark(mid).position[:2], float)

    want = resolve_xy(pos, xy_of, start_xy_of)
    try:
        xy = table_spot(b.scene, want, carried, planned=b.planned)
    except NoRoom as err:
        raise BindingError(f"{b.where}: position {text!r}: {err}") from None
    b.planned[carried.id] = Placed(xy.copy(), float(max(carried.extents_m[:2])), TABLE_ON)
    return SE3(np.eye(3), np.array([xy[0], xy[1], 0.001]))


def table_spot(scene: PerceivedScene, want: np.ndarray, carried: Mark, planned: Mapping[int, Placed] | None = None,
               tolerance_m: float = PLACE_AT_TOLERANCE_M, step_m: float = SPOT_STEP_M) -> np.ndarray:
    """The table spot nearest ``want`` (world xy) within ``tolerance_m`` where ``carried`` stands free
    (its footprint, in either of the orientations its place rotations give it, ``SURFACE_GAP_M`` from
    every other object and from what earlier steps put on the table), on the table and within the
    arm's reach (``semkin.library.positions.REACH_M``, less its half size); ``NoRoom`` otherwise."""
    planned = planned or {}
    size = np.asarray(carried.extents_m[:2], float)
    shapes = [(size[0], size[1]), (size[1], size[0])]
    half = 0.5 * float(np.hypot(*size))
    others = [_footprint(m, 0.0) for m in scene.marks
              if m.id != carried.id and m.shape not in ("hole",) and m.id not in planned
              and not (m.board is not None)]
    others += [rectangle(p.xy[0], p.xy[1], 0.0, p.side_m, p.side_m) for mid, p in planned.items() if mid != carried.id]
    n = int(math.ceil(tolerance_m / step_m))
    grid = np.arange(-n, n + 1) * step_m
    uu, vv = np.meshgrid(grid, grid, indexing="ij")
    dist = np.hypot(uu, vv)
    for k in np.argsort(dist, axis=None, kind="stable"):
        if dist.flat[k] > tolerance_m + 1e-9:
            break
        p = np.asarray(want, float) + np.array([uu.flat[k], vv.flat[k]])
        r = float(np.hypot(*p))
        if not (REACH_M[0] + half <= r <= REACH_M[1] - half):
            continue
        if not (TABLE_X_M[0] + half <= p[0] <= TABLE_X_M[1] - half and TABLE_Y_M[0] + half <= p[1] <= TABLE_Y_M[1] - half):
            continue
        for sx, sy in shapes:
            mine = rectangle(p[0], p[1], 0.0, sx + 2 * SURFACE_GAP_M, sy + 2 * SURFACE_GAP_M)
            if all(penetration(mine, o) <= 0 for o in others):
                return p
    raise NoRoom(f"no free, reachable table spot for the {carried.color} {carried.shape} (mark {carried.id}) "
                 f"within {tolerance_m * 100:.0f} cm of ({want[0]:.3f}, {want[1]:.3f}) m")


#: The table's extent (world, m; the workcell).
TABLE_X_M = (-0.25, 0.95)
TABLE_Y_M = (-0.6, 0.6)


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


@dataclass(frozen=True)
class PushLeg:
    """One straight push: the object's centre before it (world xy), the unit direction, the length (m)."""

    start_xy: np.ndarray
    direction: np.ndarray
    length_m: float


def push_legs(m: Mark, direction: np.ndarray, distance_m: float) -> list[PushLeg]:
    """The straight pushes that move ``m`` by ``distance_m`` along ``direction`` (world xyz, z = 0).

    A round object goes in one push through its centre. A flat pusher meeting a box's face at an angle
    (or its corner) turns the box until a face lies against it, and the box ends short and to the
    side; so a box or a tray goes in at most two pushes, each square to one of its faces through its
    centre: the displacement along the face normal nearest the direction, then the rest along the
    other. A leg under ``PUSH_LEG_MIN_M`` is left out (its part is at most that error)."""
    c = np.asarray(m.position[:2], dtype=float)
    D = np.asarray(direction[:2], dtype=float) * distance_m
    if m.shape in ROUND_SHAPES:
        return [PushLeg(c, np.array([*direction[:2], 0.0]), distance_m)]
    R2 = m.world_T_mark.R[:2, :2]
    comps = [(float(R2[:, k] @ D), R2[:, k]) for k in (0, 1)]
    comps.sort(key=lambda t: -abs(t[0]))
    legs: list[PushLeg] = []
    at = c
    for a, n in comps:
        if abs(a) < PUSH_LEG_MIN_M:
            continue
        u = np.sign(a) * n
        legs.append(PushLeg(at, np.array([u[0], u[1], 0.0]), abs(a)))
        at = at + u * abs(a)
    return legs


def _push_args(b: Binder, e: Mapping[str, Any], key: str) -> tuple[Mark, list[PushLeg], PushLeg]:
    """The mark, its push legs and the leg ``e`` names (``leg: first | last``; ``last`` by default)."""
    m = b.mark(b._slot_name(e[key]))
    d = _direction(b, e["direction"])
    if "distance_m" not in e:
        leg = PushLeg(np.asarray(m.position[:2], float), d, 0.0)
        return m, [leg], leg
    legs = push_legs(m, d, float(b.resolve(e["distance_m"])))
    which = e.get("leg", "last")
    if which not in ("first", "last"):
        raise ConfigError(f"{b.where}: push leg {which!r}; legs: 'first', 'last'")
    if which == "first" and len(legs) < 2:
        raise BindingError(f"{b.where}: this push has one leg only (guard its first-leg stages with `when`)")
    return m, legs, legs[0] if which == "first" else legs[-1]


def _push_start(b: Binder, e: Mapping[str, Any]) -> SE3:
    m, _legs, leg = _push_args(b, e, "push_start")
    d = leg.direction
    bottom = world_T_bottom(m)
    # Half the object's extent along the push direction: its radius when round, else its footprint
    # rectangle's (square to a face: half that side).
    R = bottom.R
    if m.shape in ROUND_SHAPES:
        half = 0.25 * (m.extents_m[0] + m.extents_m[1])
    else:
        half = 0.5 * (abs(R[:, 0] @ d) * m.extents_m[0] + abs(R[:, 1] @ d) * m.extents_m[1])
    gap = float(e.get("gap_m", 0.015))
    centre = np.array([*leg.start_xy, bottom.t[2]]) - d * (half + gap + FINGER_HALF_WIDTH_M)
    tcp_z = bottom.t[2] + push_fingertip_height(m, b.template_robot) + FINGERTIP_BELOW_TCP_M
    return down(math.atan2(d[1], d[0]), [centre[0], centre[1], tcp_z])


def _push_vector(b: Binder, e: Mapping[str, Any]) -> list[float]:
    """A leg's world unit vector (``back: true``: the opposite one, to back off the object)."""
    v = _push_args(b, e, "push_vector")[2].direction
    return (-v if e.get("back") else v).tolist()


def push_opening_m(m: Mark) -> float:
    """The finger opening to push ``m`` with (m): a round object sits between the two fingertips'
    edges, which hold it on the line of the push (a flat pusher lets a cylinder roll off to the side);
    anything else is pushed with the fingers closed (a flat face)."""
    if m.shape not in ROUND_SHAPES:
        return 0.0
    return float(min(PUSH_CAGE_FRACTION * 0.5 * (m.extents_m[0] + m.extents_m[1]), PUSH_CAGE_MAX_M))


def _push_setback_m(m: Mark) -> float:
    """How much nearer the centre of a round object the fingers' front meets it when it sits between
    them (m): the push is that much longer."""
    if m.shape not in ROUND_SHAPES:
        return 0.0
    r = 0.25 * (m.extents_m[0] + m.extents_m[1])
    w = 0.5 * push_opening_m(m)
    return float(r - math.sqrt(max(r * r - w * w, 0.0)))


def _push_opening(b: Binder, e: Mapping[str, Any]) -> float:
    return push_opening_m(b.mark(b._slot_name(e["push_opening"])))


def _push_length(b: Binder, e: Mapping[str, Any]) -> float:
    """A leg's length plus ``plus_m`` (the gap the fingers start behind the object)."""
    m, _legs, leg = _push_args(b, e, "push_length")
    return leg.length_m + float(e.get("plus_m", 0.0)) + _push_setback_m(m)


def _two_leg_push(b: Binder, e: Mapping[str, Any]) -> bool:
    return len(_push_args(b, e, "two_leg_push")[1]) >= 2


def push_fingertip_height(m: Mark, robot: RobotDescription = DEFAULT_ROBOT) -> float:
    """Fingertip height above an object's bottom for pushing it (m): 6 mm, or high enough that the palm
    clears its top by ``PUSH_PALM_CLEARANCE_M`` (a bowl's or a tray's wall, a squat can) while the
    push stays low enough not to tip it: below its middle and below ``PUSH_TIP_RATIO`` times its
    smaller half-width (a push at height h on a footprint of half-width r tips it when friction x h > r).
    An object taller than that keeps 6 mm, and its push fails at planning with the palm's contact
    named (the palm would knock it over)."""
    g = robot.gripper
    palm_above_tips = g.finger_length_m  # the palm's underside above the fingertips
    h = float(m.extents_m[2])
    need = h - palm_above_tips + PUSH_PALM_CLEARANCE_M
    stable = need <= 0.5 * h and need <= PUSH_TIP_RATIO * 0.5 * float(min(m.extents_m[:2]))
    return max(PUSH_FINGERTIP_HEIGHT_M, need) if stable else PUSH_FINGERTIP_HEIGHT_M


def _direction_vector(b: Binder, e: Mapping[str, Any]) -> list[float]:
    return _direction(b, e["direction_vector"]).tolist()


def _moved(b: Binder, e: Mapping[str, Any]) -> CollisionObject:
    """The object's collision object after the push (``leg: first``: after its first leg)."""
    m, legs, leg = _push_args(b, e, "moved")
    shift = leg.start_xy + leg.direction[:2] * leg.length_m - np.asarray(m.position[:2], float)
    o = collision_object(m)
    assert o is not None
    if leg is legs[-1]:
        b.planned[m.id] = Placed(np.asarray(m.position[:2], float) + shift, float(max(m.extents_m[:2])), TABLE_ON)
    return CollisionObject(o.id, o.shape, o.size, SE3.from_translation([shift[0], shift[1], 0.0]) @ o.world_T_object)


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
    against), so that it may be lifted off them; for an object an earlier step of the task put
    somewhere, the table and what that step put it on."""
    m = b.mark(b._slot_name(e["touching"]))
    o = collision_object(m)
    assert o is not None
    pairs = [[o.id, "table"]]
    placed = b.planned.get(m.id)
    if placed is not None:  # an earlier step of the task moved it: it rests where that step put it
        if placed.on != TABLE_ON:
            pairs.append([o.id, object_id(b.scene.mark(placed.on))])
        return pairs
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


def _drop_into(b: Binder, e: Mapping[str, Any]) -> list[list[Any]]:
    """Where an object let go above a container comes to rest: its floor (the rim's height less the
    container's depth, plus a wall's thickness for the bottom); nothing for another target."""
    t = b.mark(b._slot_name(e["drop_into"]))
    if t.shape not in CONTAINERS:
        return []
    o = b.mark(b._slot_name(e["object"]))
    return [[object_id(o), object_id(t), _floor_z(t)]]


def _sum(b: Binder, e: Mapping[str, Any]) -> float:
    return float(sum(float(b.resolve(v)) for v in e["sum"]))


_EXPRESSIONS = {
    "above": _above,
    "place_on": _place_on,
    "place_at": _place_at,
    "board_of": _board_of,
    "push_start": _push_start,
    "direction_vector": _direction_vector,
    "moved": _moved,
    "push_vector": _push_vector,
    "push_length": _push_length,
    "push_opening": _push_opening,
    "two_leg_push": _two_leg_push,
    "sum": _sum,
    "pregrasp_width": _pregrasp_width,
    "release_width": _release_width,
    "touching": _touching,
    "fingers_near": _fingers_near,
    "drop_into": _drop_into,
}
EXPRESSIONS: tuple[str, ...] = tuple(_EXPRESSIONS)
