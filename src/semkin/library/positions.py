"""Table positions: the value of a ``position`` slot (``place_at``), a short string a router writes.

Forms (``parse_position``):

- a named workspace location: ``centre`` or an image direction naming an edge middle or a corner
  (``left``, ``top_left``, ``forward_right``, ... with the aliases of ``semkin.core.directions``);
- ``xy X Y``: world metres (``xy 0.45 -0.10``);
- ``DIRECTION DISTANCE of MARK``: an offset in metres from a mark (``left 0.10 of 4``: 10 cm image-left
  of mark 4);
- ``between A B``: midway between two marks;
- ``start of MARK``: where the mark was when the command began (``start of 4``): "put it back". The
  orchestrator records every mark's pose at its first perception; the binder resolves the form to that
  pose however often the closed loop re-perceives (``semkin.tasks.binding``).

Named locations are the points of the workspace rectangle (x 0.25-0.75 m, y -0.40-0.40 m: DESIGN.md)
pulled along the ray from the robot's base until they lie inside its reach less a margin
(``REACH_MIN_M``..``REACH_MAX_M`` from the base axis); ``NAMED_LOCATIONS`` holds the results (listed
in the README). What a position resolves to is a wish: the binder puts the object at the nearest free,
reachable spot of the table within ``semkin.tasks.binding.PLACE_AT_TOLERANCE_M`` of it.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from semkin.core.directions import DIRECTIONS, canonical, direction_xy
from semkin.core.errors import ConfigError, choices

#: The workspace rectangle (world, m).
WORKSPACE_X_M = (0.25, 0.75)
WORKSPACE_Y_M = (-0.40, 0.40)
#: The arm's reach from the base axis (m; DESIGN.md), and the band named locations are pulled into.
REACH_M = (0.25, 0.78)
REACH_MIN_M = 0.32
REACH_MAX_M = 0.70
#: Offsets from a mark (m).
OFFSET_RANGE_M = (0.02, 0.40)


def _pulled(x: float, y: float) -> tuple[float, float]:
    r = math.hypot(x, y)
    k = min(max(r, REACH_MIN_M), REACH_MAX_M) / r
    return round(x * k, 3), round(y * k, 3)


def _named() -> dict[str, tuple[float, float]]:
    (x0, x1), (y0, y1) = WORKSPACE_X_M, WORKSPACE_Y_M
    xs = {"forward": x1, "back": x0, "": (x0 + x1) / 2}
    ys = {"left": y1, "right": y0, "": (y0 + y1) / 2}
    out = {"centre": _pulled(xs[""], ys[""])}
    for d in DIRECTIONS:
        vert = next((v for v in ("forward", "back") if d.startswith(v)), "")
        side = next((s for s in ("left", "right") if d.endswith(s)), "")
        out[d] = _pulled(xs[vert], ys[side])
    return out


#: Named workspace locations -> world xy (m).
NAMED_LOCATIONS: dict[str, tuple[float, float]] = _named()
_CENTRE_WORDS = ("centre", "center", "middle")


@dataclass(frozen=True)
class Position:
    """A parsed position: ``kind`` is ``named`` (``name``), ``xy`` (``xy``), ``offset`` (``direction``,
    ``distance_m`` from ``marks[0]``), ``between`` (``marks``) or ``start`` (where ``marks[0]`` was when
    the command began)."""

    kind: str
    text: str
    name: str = ""
    xy: tuple[float, float] = (0.0, 0.0)
    direction: str = ""
    distance_m: float = 0.0
    marks: tuple[int, ...] = ()


FORMS = ("a named location (" + ", ".join(NAMED_LOCATIONS) + "), 'xy X Y' (world metres), "
         "'DIRECTION DISTANCE_M of MARK' (e.g. 'left 0.10 of 4'), 'between A B' (two marks) or "
         "'start of MARK' (where the mark was when the command began)")


def parse_position(value: object) -> Position:
    """The position a slot value names; ``ConfigError`` naming the value and the forms otherwise."""
    text = str(value).strip().lower()
    words = text.replace(",", " ").split()
    try:
        if not words:
            raise ValueError
        if words[0] == "xy" and len(words) == 3:
            return Position("xy", text, xy=(float(words[1]), float(words[2])))
        if words[0] == "between" and len(words) in (3, 4):
            ids = [w for w in words[1:] if w != "and"]
            if len(ids) == 2:
                a, b = (int(re.sub(r"^mark_?", "", w)) for w in ids)
                return Position("between", text, marks=(a, b))
        m = re.fullmatch(r"start\s+(?:of|from)\s+(?:mark\s*_?)?(\d+)", text)
        if m:
            return Position("start", text, marks=(int(m.group(1)),))
        m = re.fullmatch(r"([a-z_\- ]+?)\s+(\d+(?:\.\d+)?)\s*m?\s+(?:of|from)\s+(?:mark\s*_?)?(\d+)", text)
        if m:
            return Position("offset", text, direction=canonical(m.group(1)), distance_m=float(m.group(2)),
                            marks=(int(m.group(3)),))
        if text in _CENTRE_WORDS:
            return Position("named", text, name="centre", xy=NAMED_LOCATIONS["centre"])
        name = canonical(text)
        return Position("named", text, name=name, xy=NAMED_LOCATIONS[name])
    except (ValueError, ConfigError, KeyError):
        raise ConfigError(f"position {str(value)[:60]!r} is not one of the forms: {FORMS}") from None


def check_position(p: Position, mark_ids: set[int] | frozenset[int]) -> str | None:
    """Why a parsed position cannot be used with these marks (None when it can): unknown marks,
    a point off the workspace or out of reach, an offset out of range."""
    missing = [i for i in p.marks if i not in mark_ids]
    if missing:
        return f"mark {missing[0]} is not in the scene; marks: {choices(sorted(mark_ids))}"
    if p.kind == "between" and p.marks[0] == p.marks[1]:
        return f"'between' needs two different marks, got {p.marks[0]} twice"
    if p.kind == "offset" and not OFFSET_RANGE_M[0] <= p.distance_m <= OFFSET_RANGE_M[1]:
        return f"offset {p.distance_m:g} m is out of range [{OFFSET_RANGE_M[0]:g}, {OFFSET_RANGE_M[1]:g}] m"
    if p.kind == "xy":
        x, y = p.xy
        if not (WORKSPACE_X_M[0] <= x <= WORKSPACE_X_M[1] and WORKSPACE_Y_M[0] <= y <= WORKSPACE_Y_M[1]):
            return (f"xy ({x:g}, {y:g}) m is off the workspace (x {WORKSPACE_X_M[0]:g}..{WORKSPACE_X_M[1]:g} m, "
                    f"y {WORKSPACE_Y_M[0]:g}..{WORKSPACE_Y_M[1]:g} m)")
        r = math.hypot(x, y)
        if not REACH_M[0] <= r <= REACH_M[1]:
            return f"xy ({x:g}, {y:g}) m is {r:.3f} m from the robot's base axis, out of its reach {REACH_M[0]:g}..{REACH_M[1]:g} m"
    return None


def resolve_xy(p: Position, xy_of: Callable[[int], np.ndarray],
               start_xy_of: Callable[[int], np.ndarray] | None = None) -> np.ndarray:
    """The world xy (m) a position names; ``xy_of(mark id)`` gives a mark's xy now, ``start_xy_of(mark
    id)`` where it was when the command began (``start of MARK``; ``xy_of`` when not given: the scene is
    the command's first)."""
    if p.kind in ("named", "xy"):
        return np.asarray(p.xy, dtype=float)
    if p.kind == "start":
        return np.asarray((start_xy_of or xy_of)(p.marks[0]), float)
    if p.kind == "between":
        return 0.5 * (np.asarray(xy_of(p.marks[0]), float) + np.asarray(xy_of(p.marks[1]), float))
    return np.asarray(xy_of(p.marks[0]), float) + direction_xy(p.direction) * p.distance_m
