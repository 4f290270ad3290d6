"""The one typed goal vocabulary of the benches, scored on a world's final state.

A goal is a list of conditions (frozen dataclasses below). The paper study (``semkin bench paper``)
scores them on the simulator's final state (:class:`semkin.bench.scenarios.SimView`) for its
execution gate and on the symbolically updated ground truth
(:class:`semkin.bench.paper.GroundTruthWorld`) for its translation gate; the corpus bench
(``semkin bench router --corpus``) scores its entries' conditions, parsed with :func:`from_corpus`,
on the same symbolic ground truth. Every condition reads the world through :class:`GoalView`.

=================  ==============================================================================
condition          holds when
=================  ==============================================================================
``Pressed``        the button was pressed exactly ``times`` times during the run
``OnTop``          the object ends on / in the target (a plate, box, bowl, tray, ...)
``Stacked``        each object ends on the one before it (a tower, bottom first)
``Filled``         exactly the named holes were filled (none emptied); in order when ``ordered``
``PushedBy``       the object's displacement along the direction is within
                   ``max(1 cm, 15 %)`` of the distance, at most 1 cm sideways, on the table;
                   several pushes of one object add up
``AtLocation``     the object ends on the table in the named ninth of the workspace
``AtOffset``       the object ends within 2 cm of ``distance`` in ``direction`` from where ``ref`` began
``Between``        the object ends within 2 cm of the midpoint of ``a`` and ``b`` (at the end)
``Returned``       the object was moved and ends within 1 cm of where it began, on what it rested on
``Home``           ``first``: the arm is at home before anything changes; ``last``: at home at the end
``Unmoved``        none of the objects moved more than 2 cm or tipped more than 15 deg, no button
                   among them was pressed, no board among them changed its fill (the bystanders:
                   :func:`bystanders` makes it from everything the other conditions do not move)
=================  ==============================================================================

Conditions serialise as ``{"type": <snake_case name>, ...fields}`` (:meth:`Goal.as_dict`,
:func:`from_dict`), the form trials.jsonl records.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, fields
from typing import Any, ClassVar, Protocol

import numpy as np
from numpy.typing import NDArray

from semkin.core.directions import canonical, direction_xy
from semkin.core.errors import ConfigError, choices

#: Named table locations: each is one ninth of the workspace rectangle (3 x 3 cells, image rows
#: top / middle / bottom by x, columns left / middle / right by y). A location is reached when the
#: object ends on the table inside its cell, whichever point in it a primitive chooses.
WORKSPACE_X_M = (0.25, 0.75)
WORKSPACE_Y_M = (-0.40, 0.40)
LOCATIONS: dict[str, tuple[int, int]] = {
    "top_left": (0, 0), "top_middle": (0, 1), "top_right": (0, 2),
    "left_middle": (1, 0), "centre": (1, 1), "right_middle": (1, 2),
    "bottom_left": (2, 0), "bottom_middle": (2, 1), "bottom_right": (2, 2),
}
#: A push ends within max(PUSH_ALONG_MIN_M, PUSH_ALONG_FRAC * distance) along its direction ...
PUSH_ALONG_MIN_M = 0.01
PUSH_ALONG_FRAC = 0.15
#: ... and within this sideways (m).
PUSH_SIDE_M = 0.01
#: An object placed at an offset or between two others must end within this of the point (m).
PLACE_TOL_M = 0.02
#: "Put it back": within this of where it was (m).
RETURN_TOL_M = 0.01
#: A bystander fails the goal when it moved more than this (m) or tipped more than this (rad).
BYSTANDER_MOVED_M = 0.02
BYSTANDER_TIP_RAD = math.radians(15.0)


class GoalView(Protocol):
    """What conditions read: the simulator's final state, or the symbolic ground truth after a plan.
    Objects are ground-truth ids; holes are ``"<board>#<index>"``."""

    def objects(self) -> list[str]: ...  # every object the view can tell about (no holes)

    def kind(self, obj: str) -> str: ...  # scene kind: box, button, pegboard, peg, ...

    def presses(self, button: str) -> int: ...  # presses at the end (with those before the run)

    def presses_at_start(self, button: str) -> int: ...

    def on(self, obj: str, target: str) -> bool: ...  # obj ends on / in target

    def resting_on(self, obj: str) -> str | None: ...  # what obj rests on at the end (None: the table)

    def initial_support(self, obj: str) -> str | None: ...

    def position(self, obj: str) -> NDArray[np.float64]: ...  # world xy at the end (m)

    def start_position(self, obj: str) -> NDArray[np.float64]: ...  # world xy at the start (m)

    def tilt_rad(self, obj: str) -> float: ...  # how far its up axis turned from the start

    def moved_ever(self, obj: str) -> bool: ...  # whether it was moved at any time in the run

    def filled(self, board: str) -> set[tuple[int, ...]]: ...

    def filled_at_start(self, board: str) -> set[tuple[int, ...]]: ...

    def insert_order(self, board: str) -> list[tuple[int, ...]]: ...

    def occupant(self, board: str, hole: tuple[int, ...]) -> str | None: ...  # the peg in a hole at the end

    def at_home(self) -> bool: ...  # the arm is at home at the end

    def home_first(self) -> bool: ...  # the arm was at home before anything changed


def hole(v: Any) -> tuple[int, ...]:
    """A hole index from a scene or goal value (``3`` or ``[1, 2]``)."""
    return tuple(int(i) for i in v) if isinstance(v, list | tuple) else (int(v),)


def hole_key(board: str, idx: tuple[int, ...]) -> str:
    return f"{board}#{','.join(str(i) for i in idx)}"


@dataclass(frozen=True)
class Goal:
    """A goal condition: ``why(view)`` is None when it holds, else why not."""

    TYPE: ClassVar[str] = ""

    def why(self, view: GoalView) -> str | None:
        raise NotImplementedError

    def names(self) -> list[str]:
        """The ground-truth objects and holes the condition names (for the perception gate)."""
        return []

    def may_move(self, view: GoalView) -> set[str]:
        """Objects the condition lets move (not bystanders)."""
        return set()

    def as_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"type": self.TYPE}
        for f in fields(self):
            v = getattr(self, f.name)
            d[f.name] = [list(h) for h in v] if f.name == "holes" else (list(v) if isinstance(v, tuple) else v)
        return d


@dataclass(frozen=True)
class Pressed(Goal):
    TYPE: ClassVar[str] = "pressed"
    button: str
    times: int = 1

    def why(self, view: GoalView) -> str | None:
        got = view.presses(self.button) - view.presses_at_start(self.button)
        return None if got == self.times else f"{self.button!r} pressed {got} times, expected {self.times}"

    def names(self) -> list[str]:
        return [self.button]


@dataclass(frozen=True)
class OnTop(Goal):
    TYPE: ClassVar[str] = "on_top"
    object: str
    target: str

    def why(self, view: GoalView) -> str | None:
        if view.on(self.object, self.target):
            return None
        return f"{self.object!r} is not on/in {self.target!r} (it rests on {view.resting_on(self.object) or 'the table'})"

    def names(self) -> list[str]:
        return [self.object, self.target]

    def may_move(self, view: GoalView) -> set[str]:
        return {self.object}


@dataclass(frozen=True)
class Stacked(Goal):
    TYPE: ClassVar[str] = "stacked"
    objects: tuple[str, ...]

    def why(self, view: GoalView) -> str | None:
        for lower, upper in zip(self.objects, self.objects[1:], strict=False):
            if not view.on(upper, lower):
                return f"{upper!r} is not on {lower!r} (it rests on {view.resting_on(upper) or 'the table'})"
        return None

    def names(self) -> list[str]:
        return list(self.objects)

    def may_move(self, view: GoalView) -> set[str]:
        return set(self.objects)


@dataclass(frozen=True)
class Filled(Goal):
    TYPE: ClassVar[str] = "filled"
    board: str
    holes: tuple[tuple[int, ...], ...]
    ordered: bool = False

    def why(self, view: GoalView) -> str | None:
        want = list(self.holes)
        init, now = view.filled_at_start(self.board), view.filled(self.board)
        new, emptied = now - init, init - now
        if new != set(want) or emptied:
            return (f"board {self.board!r}: missing {sorted(set(want) - new)}, unexpected {sorted(new - set(want))}"
                    + (f", emptied {sorted(emptied)}" if emptied else ""))
        if self.ordered:
            order = [h for h in view.insert_order(self.board) if h in want]
            if order != want:
                return f"board {self.board!r}: holes filled in order {order}, expected {want}"
        return None

    def names(self) -> list[str]:
        return [self.board, *[hole_key(self.board, h) for h in self.holes]]

    def may_move(self, view: GoalView) -> set[str]:  # the pegs that went into the wanted holes
        return {p for h in self.holes if (p := view.occupant(self.board, h)) is not None}


@dataclass(frozen=True)
class PushedBy(Goal):
    TYPE: ClassVar[str] = "pushed_by"
    object: str
    direction: str
    distance_m: float

    def delta(self) -> NDArray[np.float64]:
        return direction_xy(self.direction) * float(self.distance_m)

    def why(self, view: GoalView, delta: NDArray[np.float64] | None = None) -> str | None:
        """``delta``: the object's whole commanded displacement (this push plus its others)."""
        own = self.delta()
        delta = own if delta is None else delta
        moved = view.position(self.object) - view.start_position(self.object)
        dist = float(np.linalg.norm(delta))
        u = delta / max(dist, 1e-9)
        along, side = float(moved @ u), float(abs(moved[0] * u[1] - moved[1] * u[0]))
        tol = max(PUSH_ALONG_MIN_M, PUSH_ALONG_FRAC * dist)
        where = view.resting_on(self.object)
        if abs(along - dist) <= tol and side <= PUSH_SIDE_M and where is None:
            return None
        return (f"{self.object!r} moved by {np.round(moved, 3).tolist()} m, expected {np.round(delta, 3).tolist()} "
                f"({self.direction} {self.distance_m:g} m{'' if np.allclose(delta, own) else ' plus its other pushes'}; "
                f"{along * 100:.1f} cm along, {side * 100:.1f} cm sideways, tolerance {tol * 100:.1f} cm along, "
                f"{PUSH_SIDE_M * 100:.0f} cm sideways"
                + ("" if where is None else f"; it rests on {where!r}") + ")")

    def names(self) -> list[str]:
        return [self.object]

    def may_move(self, view: GoalView) -> set[str]:
        return {self.object}


def _cell(xy: NDArray[np.float64]) -> tuple[int, int]:
    (x0, x1), (y0, y1) = WORKSPACE_X_M, WORKSPACE_Y_M
    row = min(2, max(0, int((x1 - xy[0]) / ((x1 - x0) / 3))))
    col = min(2, max(0, int((y1 - xy[1]) / ((y1 - y0) / 3))))
    return row, col


def location_xy(name: str) -> NDArray[np.float64]:
    """The centre of a named location's cell (world xy, m)."""
    r, c = LOCATIONS[name]
    (x0, x1), (y0, y1) = WORKSPACE_X_M, WORKSPACE_Y_M
    return np.array([x1 - (r + 0.5) * (x1 - x0) / 3, y1 - (c + 0.5) * (y1 - y0) / 3])


@dataclass(frozen=True)
class _OnTable(Goal):
    object: str

    def _table(self, view: GoalView) -> str | None:
        where = view.resting_on(self.object)
        return None if where is None else f"{self.object!r} is not on the table (it rests on {where!r})"

    def names(self) -> list[str]:
        return [self.object]

    def may_move(self, view: GoalView) -> set[str]:
        return {self.object}


@dataclass(frozen=True)
class AtLocation(_OnTable):
    TYPE: ClassVar[str] = "at_location"
    location: str = "centre"

    def why(self, view: GoalView) -> str | None:
        if (w := self._table(view)) is not None:
            return w
        pos = view.position(self.object)
        cell = _cell(pos)
        if cell != LOCATIONS[self.location]:
            got = next(k for k, v in LOCATIONS.items() if v == cell)
            return f"{self.object!r} ends at {np.round(pos, 3).tolist()} ({got}), not at {self.location}"
        return None


@dataclass(frozen=True)
class AtOffset(_OnTable):
    TYPE: ClassVar[str] = "at_offset"
    ref: str = ""
    direction: str = "left"
    distance_m: float = 0.0

    def why(self, view: GoalView) -> str | None:
        if (w := self._table(view)) is not None:
            return w
        point = view.start_position(self.ref) + direction_xy(self.direction) * float(self.distance_m)
        return _near(view, self.object, point, "at offset")

    def names(self) -> list[str]:
        return [self.object, self.ref]


@dataclass(frozen=True)
class Between(_OnTable):
    TYPE: ClassVar[str] = "between"
    a: str = ""
    b: str = ""

    def why(self, view: GoalView) -> str | None:
        if (w := self._table(view)) is not None:
            return w
        return _near(view, self.object, (view.position(self.a) + view.position(self.b)) / 2, "between")

    def names(self) -> list[str]:
        return [self.object, self.a, self.b]


def _near(view: GoalView, obj: str, point: NDArray[np.float64], what: str) -> str | None:
    err = float(np.linalg.norm(view.position(obj) - point))
    if err > PLACE_TOL_M:
        return f"{obj!r} ends {err * 100:.1f} cm from the {what} point {np.round(point, 3).tolist()}"
    return None


@dataclass(frozen=True)
class Returned(_OnTable):
    TYPE: ClassVar[str] = "returned"

    def why(self, view: GoalView) -> str | None:
        o = self.object
        if not view.moved_ever(o):
            return f"{o!r} was never moved (put back needs a move first)"
        d = float(np.linalg.norm(view.position(o) - view.start_position(o)))
        if d > RETURN_TOL_M or view.resting_on(o) != view.initial_support(o):
            return f"{o!r} ends {d * 100:.1f} cm from where it was, on {view.resting_on(o) or 'the table'}"
        return None


@dataclass(frozen=True)
class Home(Goal):
    TYPE: ClassVar[str] = "home"
    when: str = "last"

    def __post_init__(self) -> None:
        if self.when not in ("first", "last"):
            raise ConfigError(f"Home(when={self.when!r}): valid: first, last")

    def why(self, view: GoalView) -> str | None:
        if self.when == "first":
            return None if view.home_first() else "the arm does not go home first"
        return None if view.at_home() else "the arm does not go home last (it is not at home at the end)"


@dataclass(frozen=True)
class Unmoved(Goal):
    """Bystanders: ``objects`` stay put (buttons among them unpressed, boards among them keep their fill)."""

    TYPE: ClassVar[str] = "unmoved"
    objects: tuple[str, ...] = ()
    moved_m: float = BYSTANDER_MOVED_M
    tip_rad: float = BYSTANDER_TIP_RAD
    #: Buttons and boards named by other conditions: their presses / fill are those conditions' business.
    pressed_ok: tuple[str, ...] = ()
    fill_ok: tuple[str, ...] = ()

    def why(self, view: GoalView) -> str | None:
        for o in self.objects:
            kind = view.kind(o)
            if kind == "button" and o not in self.pressed_ok and view.presses(o) != view.presses_at_start(o):
                return f"{o!r} was pressed though the goal does not ask for it"
            if kind == "pegboard" and o not in self.fill_ok and view.filled(o) != view.filled_at_start(o):
                return f"the fill of {o!r} changed though the goal does not name its board"
            d = float(np.linalg.norm(view.position(o) - view.start_position(o)))
            if d > self.moved_m or view.resting_on(o) != view.initial_support(o):
                return (f"{o!r} moved ({d * 100:.1f} cm, now on {view.resting_on(o) or 'the table'}) "
                        "though the goal does not name it")
            tip = view.tilt_rad(o)
            if kind != "sphere" and tip > self.tip_rad:  # a ball rolls: its tilt means nothing
                return f"{o!r} tipped by {math.degrees(tip):.0f} deg though the goal does not name it"
        return None


TYPES: dict[str, type[Goal]] = {c.TYPE: c for c in (Pressed, OnTop, Stacked, Filled, PushedBy, AtLocation, AtOffset,
                                                    Between, Returned, Home, Unmoved)}


def from_dict(d: Mapping[str, Any]) -> Goal:
    """A condition from its ``as_dict`` form; an unknown type or field is a ConfigError."""
    t = d.get("type")
    if t not in TYPES:
        raise ConfigError(f"unknown goal condition type {t!r}; types: {choices(TYPES)}")
    cls = TYPES[str(t)]
    names = {f.name for f in fields(cls)}
    args = {k: v for k, v in d.items() if k != "type"}
    if bad := set(args) - names:
        raise ConfigError(f"goal condition {t!r}: unknown fields {sorted(bad)}; fields: {choices(sorted(names))}")
    if "holes" in args:
        args["holes"] = tuple(hole(h) for h in args["holes"])
    for k in ("objects", "pressed_ok", "fill_ok"):
        if k in args:
            args[k] = tuple(args[k])
    return cls(**args)


def from_corpus(cond: Mapping[Any, Any], ordered: bool = False) -> Goal:
    """A corpus entry's condition (``{name: arg}``, see the corpus README) as a typed condition."""
    (k, arg), = cond.items()
    name = "on" if k is True else str(k)  # YAML 1.1 reads a bare ``on`` key as True
    if name == "on":
        return OnTop(str(arg["object"]), str(arg["target"]))
    if name == "stacked":
        return Stacked(tuple(str(a) for a in arg))
    if name == "pressed":
        return Pressed(str(arg["button"]), int(arg["times"]))
    if name == "filled":
        return Filled(str(arg["board"]), tuple(hole(h) for h in arg["holes"]), ordered)
    if name == "pushed":
        return PushedBy(str(arg["object"]), canonical(arg["direction"]), float(arg["distance_m"]))
    if name == "at_location":
        return AtLocation(str(arg["object"]), str(arg["location"]))
    if name == "at_offset":
        return AtOffset(str(arg["object"]), str(arg["from"]), canonical(arg["direction"]), float(arg["distance_m"]))
    if name == "between":
        return Between(str(arg["object"]), str(arg["a"]), str(arg["b"]))
    if name == "returned":
        return Returned(str(arg["object"]))
    if name == "home":
        return Home(str(arg))
    raise ConfigError(f"unsupported goal condition {name}")


def _payload_of(view: GoalView, moving: set[str]) -> set[str]:
    """Objects that started on something that moves (they ride along)."""
    out = set(moving)
    for _ in range(3):
        out |= {o for o in view.objects() if view.initial_support(o) in out}
    return out


def bystanders(goals: Sequence[Goal], view: GoalView) -> Unmoved:
    """Everything the view tells about that no condition lets move: the bystanders."""
    moving: set[str] = set()
    for g in goals:
        moving |= g.may_move(view)
    moving = _payload_of(view, moving)
    pressed = tuple(sorted(g.button for g in goals if isinstance(g, Pressed)))
    fill = tuple(sorted(g.board for g in goals if isinstance(g, Filled)))
    rest = tuple(o for o in view.objects() if o not in moving)
    return Unmoved(rest, pressed_ok=pressed, fill_ok=fill)


def push_totals(goals: Iterable[Goal]) -> dict[str, NDArray[np.float64]]:
    """Each pushed object's whole commanded displacement (several pushes add up)."""
    out: dict[str, NDArray[np.float64]] = {}
    for g in goals:
        if isinstance(g, PushedBy):
            out[g.object] = out.get(g.object, np.zeros(2)) + g.delta()
    return out


def why_one(g: Goal, view: GoalView, totals: Mapping[str, NDArray[np.float64]]) -> str | None:
    if isinstance(g, PushedBy):
        return g.why(view, totals[g.object])
    return g.why(view)


def check(goals: Sequence[Goal], view: GoalView, strict: bool = True) -> str | None:
    """None when every condition holds (and, ``strict``, no bystander moved), else why the first
    one does not."""
    totals = push_totals(goals)
    for g in goals:
        if (w := why_one(g, view, totals)) is not None:
            return w
    return bystanders(goals, view).why(view) if strict else None


def names(goals: Sequence[Goal]) -> list[str]:
    return list(dict.fromkeys(n for g in goals for n in g.names()))


__all__ = ["LOCATIONS", "TYPES", "AtLocation", "AtOffset", "Between", "Filled", "Goal", "GoalView", "Home", "OnTop",
           "Pressed", "PushedBy", "Returned", "Stacked", "Unmoved", "bystanders", "check", "from_corpus",
           "from_dict", "hole", "hole_key", "location_xy", "names", "push_totals", "why_one"]
