"""Scene files (YAML): the simulator's input. Format in DESIGN.md, "Scene files".

Loading validates everything a person can get wrong and names the object and the field:
unknown kinds or keys, bad sizes, overlapping objects, objects off the table or out of the
arm's reach, pegboard indices out of range, pegs that do not fit the holes.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from semkin.core.errors import ConfigError, SceneError, choices
from semkin.core.palette import resolve_color
from semkin.core.polygons import penetration, rectangle

KINDS = ("box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "pegboard")

#: Table top (z = 0), in world coordinates: x from -0.25 to 0.95, y from -0.6 to 0.6.
TABLE_X = (-0.25, 0.95)
TABLE_Y = (-0.60, 0.60)
#: Horizontal distance from the base axis within which an object's centre must lie.
REACH_M = (0.25, 0.78)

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
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class GridLayout(_Strict):
    type: Literal["grid"]
    rows: int = Field(ge=1, le=12)
    cols: int = Field(ge=1, le=12)
    pitch: float = Field(default=0.04, gt=0.02, le=0.1, description="hole centre spacing, m")


class CircleLayout(_Strict):
    type: Literal["circle"]
    holes: int = Field(ge=2, le=24)
    radius: float = Field(gt=0.02, le=0.2, description="radius of the hole centres, m")


class PegSpec(_Strict):
    """The pegs seated in a board's ``filled`` holes."""

    size: tuple[float, float, float] = (0.02, 0.02, 0.05)
    color: str | tuple[float, float, float] = "yellow"


class SceneObject(_Strict):
    id: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_\-]+$")
    kind: Literal["box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "pegboard"]
    color: str | tuple[float, float, float] = "gray"
    size: tuple[float, float, float] | None = None
    pose: tuple[float, float, float, float] = Field(description="x, y, z of the bottom centre (m), yaw (rad)")
    mass: float | None = Field(default=None, gt=0, le=5.0, description="kg; default from a density per kind")
    # pegboard only
    layout: Annotated[GridLayout | CircleLayout, Field(discriminator="type")] | None = None
    filled: list[Any] | None = None
    hole_size: float = Field(default=0.028, gt=0.005, le=0.08, description="square hole side, m (pegboard)")
    peg: PegSpec = PegSpec()

    @field_validator("color")
    @classmethod
    def _color(cls, v: Any) -> Any:
        try:
            resolve_color(v)
        except ConfigError as e:
            raise ValueError(str(e)) from None
        return v

    @field_validator("size")
    @classmethod
    def _size(cls, v: Any) -> Any:
        if v is not None and not all(0.003 <= s <= 0.6 for s in v):
            raise ValueError(f"every extent must be between 0.003 and 0.6 m, got {list(v)}")
        return v

    @model_validator(mode="after")
    def _kind_fields(self) -> SceneObject:
        if self.kind == "pegboard":
            if self.layout is None:
                raise ValueError("a pegboard needs 'layout' ({type: grid, rows, cols, pitch} or {type: circle, holes, radius})")
        else:
            for name in ("layout", "filled"):
                if getattr(self, name) is not None:
                    raise ValueError(f"field {name!r} is only for kind 'pegboard', not {self.kind!r}")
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
        return DEFAULT_SIZE[self.kind]

    @property
    def is_fixture(self) -> bool:
        """Fixtures are welded to the table: buttons and pegboards."""
        return self.kind in ("button", "pegboard")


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
    name: str = "scene"
    description: str = ""
    objects: list[SceneObject] = Field(default_factory=list)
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


def load_scene(path: str | Path) -> SceneSpec:
    """Read and validate a scene file; raises SceneError naming the object and the field."""
    p = Path(path)
    if not p.is_file():
        raise SceneError(f"scene file {str(p)!r} does not exist")
    try:
        data = yaml.safe_load(p.read_text())
    except yaml.YAMLError as e:
        raise SceneError(f"{p}: not valid YAML: {e}") from None
    return parse_scene(data, source=str(p))


def parse_scene(data: Any, source: str = "<scene>") -> SceneSpec:
    if not isinstance(data, dict):
        raise SceneError(f"{source}: a scene file is a mapping with 'name' and 'objects', got {type(data).__name__}")
    try:
        spec = SceneSpec.model_validate(data)
    except ValidationError as e:
        raise SceneError(f"{source}: " + _explain(e, data)) from None
    check_scene(spec, source)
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
            rest = [x for x in loc[2:] if not (isinstance(x, str) and x in ("grid", "circle"))]
            names = [str(x) for x in rest if not isinstance(x, int)]
            entries = [str(x) for x in rest if isinstance(x, int)]
            field = ".".join(names) or "(object)"
            where = f"object {oid!r} (objects[{i}]), field {field!r}" + (f" entry {entries[-1]}" if entries else "")
        msg = err["msg"]
        if err["type"] == "extra_forbidden":
            msg = "unknown key"
        elif err["type"] == "literal_error" and loc[-1] == "kind":
            msg = f"unknown kind {err.get('input')!r}; kinds: {choices(KINDS)}"
        elif err["type"] == "union_tag_invalid":
            msg = f"unknown layout type {err.get('input', {}).get('type') if isinstance(err.get('input'), dict) else err.get('input')!r}; types: 'grid', 'circle'"
        msgs.append(f"{where}: {msg}")
    return "; ".join(msgs)


# --- physical checks ---------------------------------------------------------------------------


def footprint(obj: SceneObject) -> np.ndarray:
    """Corners (4, 2) of the object's footprint on the table, world xy."""
    ex, ey, _ = obj.extents
    x, y, _, yaw = obj.pose
    return rectangle(x, y, yaw, ex, ey)


def check_scene(spec: SceneSpec, source: str = "<scene>") -> None:
    seen: set[str] = set()
    for o in spec.objects:
        where = f"{source}: object {o.id!r}"
        if o.id in seen:
            raise SceneError(f"{where}, field 'id': duplicate id")
        seen.add(o.id)
        if o.id == "table" or o.id.startswith("robot"):
            raise SceneError(f"{where}, field 'id': {o.id!r} is reserved")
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
        if z < 0 or z > 0.3:
            raise SceneError(f"{where}, field 'pose': z = {z} m must be in 0..0.3 (0 = on the table)")
        if o.kind in ("cylinder", "sphere", "peg", "bowl") and abs(ex - ey) > 1e-9:
            raise SceneError(f"{where}, field 'size': a {o.kind} has equal x and y extents (its diameter), got {ex} and {ey}")
        if o.kind == "sphere" and abs(ez - ex) > 1e-9:
            raise SceneError(f"{where}, field 'size': a sphere's extents are [d, d, d], got {list(o.extents)}")
        if o.kind == "rod" and abs(ey - ez) > 1e-9:
            raise SceneError(f"{where}, field 'size': a rod's extents are [length, d, d], got {list(o.extents)}")
        if o.kind in ("bowl", "tray") and min(ex, ey) < 0.04:
            raise SceneError(f"{where}, field 'size': a {o.kind} must be at least 0.04 m across to hold anything")
        if o.kind == "pegboard":
            _check_board(o, where)
    # Overlaps: footprints may touch, not interpenetrate (unless one is stacked above the other).
    objs = spec.objects
    for i, a in enumerate(objs):
        for b in objs[i + 1:]:
            za = (a.pose[2], a.pose[2] + a.extents[2])
            zb = (b.pose[2], b.pose[2] + b.extents[2])
            if za[1] <= zb[0] + 1e-6 or zb[1] <= za[0] + 1e-6:
                continue
            d = penetration(footprint(a), footprint(b))
            if d > 1e-3:
                raise SceneError(
                    f"{source}: object {b.id!r}, field 'pose': overlaps object {a.id!r} by {d * 1000:.1f} mm"
                )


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
        idx = tuple([f] if isinstance(f, int) else list(f)) if isinstance(f, int | list | tuple) else None
        if idx is None or not all(isinstance(i, int) for i in idx) or idx not in valid:
            if isinstance(lay, GridLayout):
                rng = f"[row, col] with row 0..{lay.rows - 1}, col 0..{lay.cols - 1}"
            else:
                assert isinstance(lay, CircleLayout)
                rng = f"a hole index 0..{lay.holes - 1}"
            raise SceneError(f"{where}, field 'filled': {f!r} is out of range; expected {rng}")
        if idx in seen:
            raise SceneError(f"{where}, field 'filled': {f!r} is listed twice")
        seen.add(idx)
