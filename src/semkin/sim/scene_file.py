"""Scene files (YAML): the simulator's input. Format in DESIGN.md, "Scene files".

Loading validates everything a person can get wrong and names the object and the field:
unknown kinds or keys, bad sizes, overlapping objects, objects off the table or out of the
arm's reach, pegboard indices out of range, pegs that do not fit the holes. What it accepts the
simulator can build: numbers are finite numbers (not ``.nan``, ``.inf``, ``true`` or ``"0.5"``),
sizes positive, colours known at every depth (the seated pegs' too), ids distinct from the ids the
builder generates (``<board>_peg_<row>_<col>``) and the workcell's names, every object above the
table resting on another one, at most :data:`MAX_OBJECTS` objects, files UTF-8 YAML of at most
:data:`MAX_SCENE_BYTES` bytes read by the one safe loader (no aliases). The overlap and support
tests use a uniform grid over the table, so checking is near-linear in the number of objects.
"""

from __future__ import annotations

import math
from collections import defaultdict
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from semkin.core.errors import ConfigError, SceneError, choices
from semkin.core.palette import resolve_color
from semkin.core.polygons import penetration, rectangle
from semkin.core.safe_yaml import YAMLLoadError, load_yaml, short_repr
from semkin.robot.description import JOINT_NAMES, LINK_NAMES
from semkin.sim.meshes import MESH_DEFAULT_SIZE, MESH_SHAPES

KINDS = ("box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "pegboard", "mesh", "screen")
#: Kinds that may carry ``text``: a screen shows it on its display; a box or a plate has it printed on its top
#: (a label, a sign).
TEXT_KINDS = ("screen", "box", "plate")
#: The longest ``text`` (characters): what fits a display in a size an OCR reads from the observe pose.
MAX_TEXT_CHARS = 120

#: Table top (z = 0), in world coordinates: x from -0.25 to 0.95, y from -0.6 to 0.6.
TABLE_X = (-0.25, 0.95)
TABLE_Y = (-0.60, 0.60)
#: Horizontal distance from the base axis within which an object's centre must lie.
REACH_M = (0.25, 0.78)
#: The most objects a scene file may list (seated pegs not counted) and its largest size in bytes.
MAX_OBJECTS = 256
#: Smallest height of a bowl or tray (the floor is 6 mm) and thickness of a pegboard (its base is 4 mm).
MIN_CONTAINER_H_M = 0.015
MIN_BOARD_THICKNESS_M = 0.01
MAX_SCENE_BYTES = 1_000_000
#: An object whose bottom is above this height must rest on another object: its centre over that
#: object's footprint and its bottom from 1 mm below to ``SUPPORT_GAP_M`` above that object's top.
RESTING_Z_M = 0.001
SUPPORT_GAP_M = 0.01
#: Names the simulator gives its own bodies (the workcell, the robot); object ids may not take them.
RESERVED_IDS = frozenset({"table", "floor", "key", "overview", "world", "base", "base_link", "tool0", "flange", "tcp",
                          "camera_color_optical_frame", "camera_housing", "gripper_coupling", "gripper_palm",
                          "finger_left", "finger_right", *LINK_NAMES, *JOINT_NAMES})

#: Default sizes per kind (metres, see DESIGN.md for the meaning of each entry).
DEFAULT_SIZE: dict[str, tuple[float, float, float]] = {
    "box": (0.04, 0.04, 0.04),
    "cylinder": (0.04, 0.04, 0.06),
    "sphere": (0.04, 0.04, 0.04),
    "rod": (0.14, 0.014, 0.014),
    "plate": (0.16, 0.12, 0.006),
    "bowl": (0.14, 0.14, 0.06),
    "tray": (0.16, 0.12, 0.05),
    "button": (0.06, 0.06, 0.03),
    "peg": (0.02, 0.02, 0.05),
    # A tablet-like display lying on the table: long side along y, so its text reads left to right in the image.
    "screen": (0.13, 0.24, 0.012),
}


class _Strict(BaseModel):
    # NaN and infinities are refused in every float field, at every depth.
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


#: A finite number: an int or a float, never a bool or a string ("0.5" and true are not numbers).
Num = Annotated[float, Field(strict=True)]
#: An integer: never a bool, a float or a string.
Int = Annotated[int, Field(strict=True)]
Color = str | tuple[Num, Num, Num]


def _check_color(v: Any) -> Any:
    try:
        resolve_color(v)
    except ConfigError as e:
        raise ValueError(str(e)) from None
    return v


def _check_size(v: Any) -> Any:
    if v is not None and not all(0.003 <= s <= 0.6 for s in v):
        raise ValueError(f"every extent must be between 0.003 and 0.6 m, got {list(v)}")
    return v


class GridLayout(_Strict):
    type: Literal["grid"]
    rows: Int = Field(ge=1, le=12)
    cols: Int = Field(ge=1, le=12)
    pitch: Num = Field(default=0.04, gt=0.02, le=0.1, description="hole centre spacing, m")


class CircleLayout(_Strict):
    type: Literal["circle"]
    holes: Int = Field(ge=2, le=24)
    radius: Num = Field(gt=0.02, le=0.2, description="radius of the hole centres, m")


class PegSpec(_Strict):
    """The pegs seated in a board's ``filled`` holes: ``size`` [d, d, h] (m) and ``color``."""

    size: tuple[Num, Num, Num] = (0.02, 0.02, 0.05)
    color: Color = "yellow"

    _color = field_validator("color")(_check_color)
    _size = field_validator("size")(_check_size)

    @model_validator(mode="after")
    def _round(self) -> PegSpec:
        if abs(self.size[0] - self.size[1]) > 1e-9:
            raise ValueError(f"a peg's size is [d, d, h] (equal x and y), got {list(self.size)}")
        return self


class SceneObject(_Strict):
    id: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_\-]+$")
    kind: Literal["box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "pegboard", "mesh", "screen"]
    color: Color = "gray"
    #: kind ``mesh`` only: the named shape (``semkin.sim.meshes.MESH_SHAPES``)
    shape: Literal["mug", "bottle", "banana", "l_block", "ring", "screwdriver"] | None = None
    size: tuple[Num, Num, Num] | None = None
    pose: tuple[Num, Num, Num, Num] = Field(description="x, y, z of the bottom centre (m), yaw (rad)")
    mass: Num | None = Field(default=None, gt=0, le=5.0, description="kg; default from a density per kind")
    # pegboard only
    layout: Annotated[GridLayout | CircleLayout, Field(discriminator="type")] | None = None
    filled: list[Any] | None = Field(default=None, max_length=24 * 12)
    hole_size: Num = Field(default=0.028, gt=0.005, le=0.08, description="square hole side, m (pegboard)")
    peg: PegSpec = PegSpec()
    #: kinds screen (required: what its display shows), box and plate (printed on the top face)
    text: str | None = Field(default=None, min_length=1, max_length=MAX_TEXT_CHARS,
                             description="text shown on a screen's display, or printed on a box's or plate's top")

    _color = field_validator("color")(_check_color)
    _size = field_validator("size")(_check_size)

    @model_validator(mode="after")
    def _kind_fields(self) -> SceneObject:
        if self.kind == "pegboard":
            if self.layout is None:
                raise ValueError("a pegboard needs 'layout' ({type: grid, rows, cols, pitch} or {type: circle, holes, radius})")
        else:
            for name in ("layout", "filled"):
                if getattr(self, name) is not None:
                    raise ValueError(f"field {name!r} is only for kind 'pegboard', not {self.kind!r}")
        if self.kind == "mesh" and self.shape is None:
            raise ValueError(f"a mesh needs 'shape' (one of {', '.join(MESH_SHAPES)})")
        if self.kind != "mesh" and self.shape is not None:
            raise ValueError(f"field 'shape' is only for kind 'mesh', not {self.kind!r}")
        if self.text is not None:
            if self.kind not in TEXT_KINDS:
                raise ValueError(f"field 'text' is only for kinds {', '.join(TEXT_KINDS)}, not {self.kind!r}")
            bad = sorted({c for c in self.text if not (" " <= c <= "~")})
            if bad or not self.text.strip():
                raise ValueError(f"field 'text' takes printable ASCII (letters, digits, punctuation, spaces), got "
                                 f"{short_repr(self.text)}" + (f" with {', '.join(repr(c) for c in bad[:5])}" if bad else ""))
        elif self.kind == "screen":
            raise ValueError("a screen needs 'text': what its display shows (e.g. text: press the red button)")
        return self

    # --- derived geometry ----------------------------------------------------------------------
    @property
    def rgb(self) -> tuple[float, float, float]:
        return resolve_color(self.color)

    @property
    def extents(self) -> tuple[float, float, float]:
        """Object extents [x, y, z] in its own frame at yaw 0 (m)."""
        if self.size is not None:
            return self.size
        if self.kind == "pegboard":
            return board_extents(self)
        if self.kind == "mesh":
            assert self.shape is not None
            return MESH_DEFAULT_SIZE[self.shape]
        return DEFAULT_SIZE[self.kind]

    @property
    def is_fixture(self) -> bool:
        """Fixtures are welded to the table: buttons, pegboards and screens."""
        return self.kind in ("button", "pegboard", "screen")


def hole_centres(obj: SceneObject) -> list[tuple[tuple[int, ...], float, float]]:
    """Hole index and centre (x, y) in the board frame. Grid index (row, col): row 0 at +x, col 0 at
    +y. Circle index (i,): 0 at +x, clockwise seen from above (towards -y)."""
    lay = obj.layout
    out: list[tuple[tuple[int, ...], float, float]] = []
    if isinstance(lay, GridLayout):
        for r in range(lay.rows):
            for c in range(lay.cols):
                out.append(((r, c), ((lay.rows - 1) / 2 - r) * lay.pitch, ((lay.cols - 1) / 2 - c) * lay.pitch))
    elif isinstance(lay, CircleLayout):
        for i in range(lay.holes):
            a = -2 * math.pi * i / lay.holes
            out.append(((i,), lay.radius * math.cos(a), lay.radius * math.sin(a)))
    return out


def board_extents(obj: SceneObject) -> tuple[float, float, float]:
    lay = obj.layout
    margin = obj.hole_size / 2 + 0.02
    thickness = 0.025
    if isinstance(lay, GridLayout):
        return ((lay.rows - 1) * lay.pitch + 2 * margin, (lay.cols - 1) * lay.pitch + 2 * margin, thickness)
    assert isinstance(lay, CircleLayout)
    side = 2 * (lay.radius + margin)
    return (side, side, thickness)


class SceneSpec(_Strict):
    name: str = Field(default="scene", max_length=200)
    description: str = Field(default="", max_length=10_000)
    objects: list[SceneObject] = Field(default_factory=list, max_length=MAX_OBJECTS)
    #: The wrist camera's sensor model: a preset name (ideal | realistic) or a mapping of
    #: ``semkin.sim.sensor.SensorConfig`` overrides (``preset`` picks the base). None = ideal.
    sensor: str | dict[str, Any] | None = None

    @field_validator("sensor")
    @classmethod
    def _sensor_valid(cls, v: str | dict[str, Any] | None) -> str | dict[str, Any] | None:
        from semkin.sim.sensor import sensor_config

        if v is not None:
            try:
                sensor_config(v)
            except ConfigError as e:
                raise ValueError(str(e)) from None
        return v

    def object(self, object_id: str) -> SceneObject:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise SceneError(f"unknown object {object_id!r}; objects: {choices(o.id for o in self.objects)}")

    def filled_holes(self, obj: SceneObject) -> list[tuple[int, ...]]:
        return [tuple(int(i) for i in ([f] if isinstance(f, int) else f)) for f in (obj.filled or [])]


def seated_peg_id(board_id: str, hole: tuple[int, ...]) -> str:
    """Object id of a peg that a scene file seats in ``hole`` of ``board_id``."""
    return f"{board_id}_peg_" + "_".join(str(i) for i in hole)


def load_scene(path: str | Path) -> SceneSpec:
    """Read and validate a scene file; raises SceneError naming the object and the field."""
    p = Path(path)
    if not p.is_file():
        raise SceneError(f"scene file {short_repr(str(p), 200)} does not exist")
    size = p.stat().st_size
    if size > MAX_SCENE_BYTES:
        raise SceneError(f"{p}: {size} bytes is more than the limit of {MAX_SCENE_BYTES} bytes for a scene file")
    try:
        data = load_yaml(p.read_bytes(), where=str(p), max_bytes=MAX_SCENE_BYTES)
    except YAMLLoadError as e:
        raise SceneError(str(e)) from None
    return parse_scene(data, source=str(p))


def parse_scene(data: Any, source: str = "<scene>", allow_floating: bool = False) -> SceneSpec:
    """Validate a scene given as data. ``allow_floating`` (not reachable from a file) lets a physics test
    start an object in mid-air on purpose, to drop it."""
    if not isinstance(data, dict):
        raise SceneError(f"{source}: a scene file is a mapping with 'name' and 'objects', got {type(data).__name__}")
    objs = data.get("objects")
    if isinstance(objs, list) and len(objs) > MAX_OBJECTS:
        raise SceneError(f"{source}: field 'objects': {len(objs)} objects, more than the limit of {MAX_OBJECTS}")
    try:
        spec = SceneSpec.model_validate(data)
    except ValidationError as e:
        raise SceneError(f"{source}: " + _explain(e, data)) from None
    check_scene(spec, source, allow_floating=allow_floating)
    return spec


def _explain(e: ValidationError, data: dict[str, Any]) -> str:
    msgs = []
    raw_objs = data.get("objects")
    objs: list[Any] = raw_objs if isinstance(raw_objs, list) else []
    for err in e.errors():
        loc = list(err["loc"])
        where = ".".join(str(x) for x in loc)
        if len(loc) >= 2 and loc[0] == "objects" and isinstance(loc[1], int):
            i = loc[1]
            oid = objs[i].get("id", "?") if i < len(objs) and isinstance(objs[i], dict) else "?"
            oid = oid if isinstance(oid, str) and len(oid) <= 64 else short_repr(oid, 40)
            # Union branches (grid | circle, str | tuple[...]) are no part of the field's name.
            rest = [x for x in loc[2:] if not (isinstance(x, str) and (x in ("grid", "circle", "str", "int", "float")
                                                                      or "[" in x))]
            names = [str(x) for x in rest if not isinstance(x, int)]
            entries = [str(x) for x in rest if isinstance(x, int)]
            field = ".".join(names) or "(object)"
            where = f"object {oid!r} (objects[{i}]), field {field!r}" + (f" entry {entries[-1]}" if entries else "")
        msg = str(err["msg"])[:300]
        if err["type"] == "extra_forbidden":
            msg = "unknown key"
        elif err["type"] == "literal_error" and loc[-1] == "kind":
            msg = f"unknown kind {short_repr(err.get('input'))}; kinds: {choices(KINDS)}"
        elif err["type"] == "union_tag_invalid":
            inp = err.get("input")
            msg = f"unknown layout type {short_repr(inp.get('type') if isinstance(inp, dict) else inp)}; types: 'grid', 'circle'"
        if "input" in err and err["type"] not in ("extra_forbidden", "literal_error", "union_tag_invalid", "missing", "value_error") \
                and not isinstance(err["input"], dict):
            msg += f", got {short_repr(err['input'], 40)}"  # the value itself: `inf` must not vanish from the message
        msgs.append(f"{where}: {msg}")
    return "; ".join(msgs)


# --- physical checks ---------------------------------------------------------------------------


def footprint(obj: SceneObject) -> np.ndarray:
    """Corners (4, 2) of the object's footprint on the table, world xy."""
    ex, ey, _ = obj.extents
    x, y, _, yaw = obj.pose
    return rectangle(x, y, yaw, ex, ey)


def check_scene(spec: SceneSpec, source: str = "<scene>", allow_floating: bool = False) -> None:
    if len(spec.objects) > MAX_OBJECTS:
        raise SceneError(f"{source}: field 'objects': {len(spec.objects)} objects, more than the limit of {MAX_OBJECTS}")
    ids = {o.id for o in spec.objects}
    seen: set[str] = set()
    for o in spec.objects:
        where = f"{source}: object {o.id!r}"
        if o.id in seen:
            raise SceneError(f"{where}, field 'id': duplicate id")
        seen.add(o.id)
        if o.id in RESERVED_IDS or o.id.startswith("robot"):
            raise SceneError(f"{where}, field 'id': {o.id!r} is reserved (the simulator's own names: "
                             f"{choices(sorted(RESERVED_IDS))}, robot*)")
        ex, ey, ez = o.extents
        x, y, z, _ = o.pose
        corners = footprint(o)
        if not (TABLE_X[0] <= corners[:, 0].min() and corners[:, 0].max() <= TABLE_X[1]
                and TABLE_Y[0] <= corners[:, 1].min() and corners[:, 1].max() <= TABLE_Y[1]):
            raise SceneError(f"{where}, field 'pose': footprint leaves the table (x in {TABLE_X}, y in {TABLE_Y})")
        r = math.hypot(x, y)
        if not REACH_M[0] <= r <= REACH_M[1]:
            raise SceneError(
                f"{where}, field 'pose': out of the arm's reach ({r:.3f} m from the base axis; "
                f"allowed {REACH_M[0]}..{REACH_M[1]} m)"
            )
        if not 0 <= z <= 0.3:
            raise SceneError(f"{where}, field 'pose': z = {z} m must be in 0..0.3 (0 = on the table)")
        if o.kind in ("cylinder", "sphere", "peg", "bowl") and abs(ex - ey) > 1e-9:
            raise SceneError(f"{where}, field 'size': a {o.kind} has equal x and y extents (its diameter), got {ex} and {ey}")
        if o.kind == "sphere" and abs(ez - ex) > 1e-9:
            raise SceneError(f"{where}, field 'size': a sphere's extents are [d, d, d], got {list(o.extents)}")
        if o.kind == "rod" and abs(ey - ez) > 1e-9:
            raise SceneError(f"{where}, field 'size': a rod's extents are [length, d, d], got {list(o.extents)}")
        if o.kind == "mesh":
            _check_mesh_size(o, where)
        if o.kind in ("bowl", "tray") and min(ex, ey) < 0.04:
            raise SceneError(f"{where}, field 'size': a {o.kind} must be at least 0.04 m across to hold anything")
        if o.kind in ("bowl", "tray") and ez < MIN_CONTAINER_H_M:
            raise SceneError(f"{where}, field 'size': a {o.kind} must be at least {MIN_CONTAINER_H_M} m high "
                             f"(its floor alone is 0.006 m), got {ez}")
        if o.kind == "pegboard" and o.size is not None:
            need = board_extents(o.model_copy(update={"size": None}))
            if ex < need[0] - 1e-9 or ey < need[1] - 1e-9 or ez < MIN_BOARD_THICKNESS_M:
                raise SceneError(f"{where}, field 'size': this layout needs a board of at least "
                                 f"[{need[0]:.3f}, {need[1]:.3f}, {MIN_BOARD_THICKNESS_M}] m, got {list(o.size)}")
        if o.kind == "pegboard":
            _check_board(o, where)
            for idx, _, _ in hole_centres(o):
                pid = seated_peg_id(o.id, idx)
                if pid in ids:
                    raise SceneError(f"{source}: object {pid!r}, field 'id': clashes with the id the simulator gives "
                                     f"the peg seated in hole {list(idx)} of pegboard {o.id!r}; choose another id")
    grid = _Grid(spec.objects)
    # Overlaps: footprints may touch, not interpenetrate (unless one is stacked above the other).
    objs = spec.objects
    for i, j in sorted(grid.pairs()):
        a, b = objs[i], objs[j]
        za = (a.pose[2], a.pose[2] + a.extents[2])
        zb = (b.pose[2], b.pose[2] + b.extents[2])
        if za[1] <= zb[0] + 1e-6 or zb[1] <= za[0] + 1e-6:
            continue
        d = penetration(footprint(a), footprint(b))
        if d > 1e-3:
            raise SceneError(
                f"{source}: object {b.id!r}, field 'pose': overlaps object {a.id!r} by {d * 1000:.1f} mm"
            )
    # Support: an object above the table rests on another one (physics would drop it, somewhere).
    for i, o in enumerate(objs):
        if allow_floating or o.pose[2] <= RESTING_Z_M:
            continue
        if not any(_rests_on(o, objs[j]) for j in grid.near_point(o.pose[0], o.pose[1]) if j != i):
            raise SceneError(f"{source}: object {o.id!r}, field 'pose': z = {o.pose[2]} m but nothing is under its centre "
                             f"within {SUPPORT_GAP_M * 1000:.0f} mm (an object above the table must rest on another; "
                             "z = 0 puts it on the table)")


def _rests_on(a: SceneObject, b: SceneObject) -> bool:
    """Whether ``a``'s bottom centre is over ``b``'s footprint, at most SUPPORT_GAP_M above its top."""
    gap = a.pose[2] - (b.pose[2] + b.extents[2])
    if not -RESTING_Z_M <= gap <= SUPPORT_GAP_M:
        return False
    bx, by, _, yaw = b.pose
    dx, dy = a.pose[0] - bx, a.pose[1] - by
    c, s = math.cos(yaw), math.sin(yaw)
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return abs(lx) <= b.extents[0] / 2 + 1e-9 and abs(ly) <= b.extents[1] / 2 + 1e-9


class _Grid:
    """A uniform grid over the table: each object is filed under every cell its footprint's bounding
    box touches, so overlap candidates are the pairs that share a cell (near-linear, not n²)."""

    CELL_M = 0.05

    def __init__(self, objs: list[SceneObject]) -> None:
        self.cells: dict[tuple[int, int], list[int]] = defaultdict(list)
        for i, o in enumerate(objs):
            c = footprint(o)
            for key in self._keys(float(c[:, 0].min()), float(c[:, 1].min()), float(c[:, 0].max()), float(c[:, 1].max())):
                self.cells[key].append(i)

    def _keys(self, x0: float, y0: float, x1: float, y1: float) -> list[tuple[int, int]]:
        k = self.CELL_M
        return [(i, j) for i in range(math.floor(x0 / k), math.floor(x1 / k) + 1)
                for j in range(math.floor(y0 / k), math.floor(y1 / k) + 1)]

    def pairs(self) -> set[tuple[int, int]]:
        out: set[tuple[int, int]] = set()
        for members in self.cells.values():
            for n, i in enumerate(members):
                for j in members[n + 1:]:
                    out.add((i, j) if i < j else (j, i))
        return out

    def near_point(self, x: float, y: float) -> list[int]:
        return list(self.cells.get((math.floor(x / self.CELL_M), math.floor(y / self.CELL_M)), []))


def _check_mesh_size(o: SceneObject, where: str) -> None:
    ex, ey, ez = o.extents
    bad = None
    if o.shape == "mug" and ex < ey + 0.015:
        bad = "a mug's x (body and handle) must exceed its y (the body's diameter) by at least 0.015 m"
    elif o.shape == "ring" and (abs(ex - ey) > 1e-9 or ez > ex / 3):
        bad = "a ring is [d, d, t] with the tube thickness t at most d / 3"
    elif o.shape == "banana" and not (ez < ey and 2 * ez < ex):
        bad = "a banana's y (sag + thickness) must exceed its z (thickness), and x twice its z"
    elif o.shape in ("l_block", "bottle", "screwdriver") and min(ex, ey, ez) < 0.008:
        bad = f"a {o.shape} must be at least 0.008 m along every axis"
    if bad:
        raise SceneError(f"{where}, field 'size': {bad}, got {list(o.extents)}")


def _check_board(o: SceneObject, where: str) -> None:
    lay = o.layout
    pd = o.peg.size[0]
    if pd >= o.hole_size - 0.002:
        raise SceneError(f"{where}, field 'peg.size': pegs {pd} m wide do not fit holes of {o.hole_size} m (need 2 mm play)")
    if isinstance(lay, GridLayout) and lay.pitch < o.hole_size + 0.006:
        raise SceneError(f"{where}, field 'layout.pitch': {lay.pitch} m leaves walls under 6 mm between {o.hole_size} m holes")
    if isinstance(lay, CircleLayout):
        chord = 2 * lay.radius * math.sin(math.pi / lay.holes)
        if chord < o.hole_size * 1.42 + 0.004:
            raise SceneError(f"{where}, field 'layout.radius': holes {chord:.3f} m apart overlap; use a larger radius")
    valid = {idx for idx, _, _ in hole_centres(o)}
    seen = set()
    for f in o.filled or []:
        # type() is int: a bool is not a hole index (`filled: [true]` is not hole 1).
        idx: tuple[Any, ...] | None = None
        if type(f) is int:
            idx = (f,)
        elif isinstance(f, list | tuple):
            idx = tuple(f)
        if idx is None or not all(type(i) is int for i in idx) or idx not in valid:
            if isinstance(lay, GridLayout):
                rng = f"[row, col] with row 0..{lay.rows - 1}, col 0..{lay.cols - 1}"
            else:
                assert isinstance(lay, CircleLayout)
                rng = f"a hole index 0..{lay.holes - 1}"
            what = "is out of range" if idx is not None and all(type(i) is int for i in idx) else \
                "is not a hole index (integers; true/false are not numbers)"
            raise SceneError(f"{where}, field 'filled': {short_repr(f)} {what}; expected {rng}")
        if idx in seen:
            raise SceneError(f"{where}, field 'filled': {short_repr(f)} is listed twice")
        seen.add(idx)
