"""A symbolic world: marks, their attributes and positions, and what each primitive does to them.

Applying a task instance to it tells, without physics, whether the plan reaches a goal ("the
pen rests on the white plate", "the middle row is filled", "the red button was pressed once,
after going home"). Benchmarks and tests use it to score routers; a goal also rejects steps
nobody asked for.

Effects, per primitive:
- ``home``: the arm is at home.
- ``button_press``: the button's press count goes up by one.
- ``pick_and_place``: the object now rests on the target (on top of it, or in the hole: the hole is
  filled; a peg taken out of a hole leaves it empty). Only pegs go into holes.
- ``push``: the object moves by the distance in the image direction (left = +y, right = -y,
  forward = +x, back = -x) and rests on the table.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import SemkinError, choices
from semkin.perception.types import Mark, PerceivedScene
from semkin.semantics.instance import Step, TaskInstance

#: Image directions as world xy unit vectors (DESIGN.md "Spatial words").
DIRECTIONS: dict[str, tuple[float, float]] = {"left": (0.0, 1.0), "right": (0.0, -1.0), "forward": (1.0, 0.0),
                                              "back": (-1.0, 0.0)}
PICKABLE = ("box", "cylinder", "sphere", "rod", "peg")


class SymbolicError(SemkinError):
    """A step cannot be applied to the symbolic world (it names the step and why)."""


@dataclass
class SymObject:
    id: int
    shape: str
    color: str
    position: NDArray[np.float64]  # top centre, world, m
    extents: tuple[float, float, float]
    board: int | None = None
    index: tuple[int, ...] | None = None
    filled: bool | None = None
    layout: dict | None = None

    def describe(self) -> str:
        if self.shape == "hole":
            return f"{self.id} (hole {list(self.index or ())} of board {self.board})"
        return f"{self.id} ({self.color} {self.shape})"


@dataclass(frozen=True)
class Event:
    """What one step did: ``kind`` home | press | place | push, the marks involved, and push parameters."""

    kind: str
    object: int | None = None
    target: int | None = None
    direction: str | None = None
    distance: float | None = None

    def __str__(self) -> str:
        if self.kind == "home":
            return "home"
        if self.kind == "press":
            return f"press {self.object}"
        if self.kind == "place":
            return f"place {self.object} on {self.target}"
        return f"push {self.object} {self.direction} {self.distance:g} m"


@dataclass
class SymbolicWorld:
    objects: dict[int, SymObject]
    support: dict[int, int | None] = field(default_factory=dict)
    presses: dict[int, int] = field(default_factory=dict)
    at_home: bool = False
    events: list[Event] = field(default_factory=list)

    @classmethod
    def from_marks(cls, marks: Sequence[Mark]) -> SymbolicWorld:
        objs = {m.id: SymObject(m.id, m.shape, m.color, np.array(m.position, float), m.extents_m, m.board, m.index,
                                m.filled, dict(m.layout) if m.layout else None) for m in marks}
        w = cls(objs)
        holes = [o for o in objs.values() if o.shape == "hole" and o.filled]
        for o in objs.values():
            w.support[o.id] = None
            if o.shape == "peg":
                for h in holes:
                    if np.linalg.norm(o.position[:2] - h.position[:2]) < max(0.01, h.extents[0] / 2):
                        w.support[o.id] = h.id
        return w

    @classmethod
    def from_scene(cls, scene: PerceivedScene) -> SymbolicWorld:
        return cls.from_marks(scene.marks)

    def copy(self) -> SymbolicWorld:
        return copy.deepcopy(self)

    # --- queries ----------------------------------------------------------------------------------
    def get(self, mark_id: int, where: str) -> SymObject:
        if mark_id not in self.objects:
            raise SymbolicError(f"{where}: no mark {mark_id}; marks: {choices(sorted(self.objects))}")
        return self.objects[mark_id]

    def filled_holes(self, board: int | None = None) -> set[int]:
        return {o.id for o in self.objects.values() if o.shape == "hole" and o.filled and (board is None or o.board == board)}

    def loose_pegs(self) -> list[int]:
        return [o.id for o in self.objects.values() if o.shape == "peg" and not self._in_hole(o.id)]

    def _in_hole(self, oid: int) -> bool:
        s = self.support.get(oid)
        return s is not None and self.objects[s].shape == "hole"

    # --- effects ----------------------------------------------------------------------------------
    def apply(self, plan: TaskInstance | Sequence[Step]) -> SymbolicWorld:
        """A new world after every step of ``plan`` (an ok instance or its steps)."""
        if isinstance(plan, TaskInstance):
            if plan.status != "ok":
                raise SymbolicError(f"cannot apply a {plan.status!r} instance ({plan.reason})")
            steps: Sequence[Step] = plan.steps
        else:
            steps = plan
        w = self.copy()
        for i, s in enumerate(steps, start=1):
            w._step(i, s)
        return w

    def _step(self, i: int, s: Step) -> None:
        where = f"step {i} ({s})"
        p = s.primitive
        if p == "home":
            self.at_home = True
            self.events.append(Event("home"))
            return
        self.at_home = False
        if p == "button_press":
            b = self.get(int(s["press"]), where)
            if b.shape != "button":
                raise SymbolicError(f"{where}: mark {b.describe()} is not a button")
            self.presses[b.id] = self.presses.get(b.id, 0) + 1
            self.events.append(Event("press", b.id))
        elif p == "pick_and_place":
            self._place(where, self.get(int(s["pick_frame"]), where), self.get(int(s["place_frame"]), where))
        elif p == "push":
            o = self.get(int(s["object"]), where)
            d = str(s["direction"])
            if d not in DIRECTIONS:
                raise SymbolicError(f"{where}: direction {d!r}; directions: {choices(DIRECTIONS)}")
            dist = float(s["distance"])
            self._leave_hole(o.id)
            self.support[o.id] = None
            o.position = o.position + np.array([*DIRECTIONS[d], 0.0]) * dist
            self.events.append(Event("push", o.id, direction=d, distance=dist))
        else:
            raise SymbolicError(f"{where}: no symbolic effect for primitive {p!r}; "
                                f"primitives: 'home', 'button_press', 'pick_and_place', 'push'")

    def _place(self, where: str, o: SymObject, t: SymObject) -> None:
        if o.id == t.id:
            raise SymbolicError(f"{where}: cannot place mark {o.describe()} on itself")
        if o.shape not in PICKABLE:
            raise SymbolicError(f"{where}: mark {o.describe()} cannot be picked; pickable: {choices(PICKABLE)}")
        if self._rests_on(t.id, o.id):
            raise SymbolicError(f"{where}: mark {t.describe()} rests on {o.describe()}")
        if t.shape == "hole":
            if o.shape != "peg":
                raise SymbolicError(f"{where}: only pegs go into holes, not {o.describe()}")
            if t.filled:
                raise SymbolicError(f"{where}: hole {t.describe()} is already filled")
            self._leave_hole(o.id)
            t.filled = True
            o.position = np.array([t.position[0], t.position[1], t.position[2] + 0.02])
        else:
            self._leave_hole(o.id)
            o.position = np.array([t.position[0], t.position[1], t.position[2] + o.extents[2]])
        self.support[o.id] = t.id
        self.events.append(Event("place", o.id, t.id))

    def _leave_hole(self, oid: int) -> None:
        s = self.support.get(oid)
        if s is not None and self.objects[s].shape == "hole":
            self.objects[s].filled = False

    def _rests_on(self, a: int, b: int) -> bool:
        seen = set()
        s = self.support.get(a)
        while s is not None and s not in seen:
            if s == b:
                return True
            seen.add(s)
            s = self.support.get(s)
        return False


# --- goals ----------------------------------------------------------------------------------------
class Goal(Protocol):
    """What a command asks for. ``consume`` walks the event log from ``i`` over the events this goal
    explains (returning the next index, or a reason when its events are missing); ``holds`` checks
    the final state."""

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]: ...

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None: ...


def _run(events: Sequence[Event], i: int, match: object) -> int:
    while i < len(events) and match(events[i]):  # type: ignore[operator]
        i += 1
    return i


@dataclass(frozen=True)
class AtHome:
    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        j = _run(events, i, lambda e: e.kind == "home")
        return j, None if j > i else f"expected going home at step {i + 1}"

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        return None


@dataclass(frozen=True)
class Pressed:
    button: int
    times: int = 1

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        j = _run(events, i, lambda e: e.kind == "press" and e.object == self.button)
        return j, None if j - i == self.times else f"expected {self.times} press(es) of {self.button} at step {i + 1}, got {j - i}"

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        n = after.presses.get(self.button, 0) - before.presses.get(self.button, 0)
        return None if n == self.times else f"button {self.button} pressed {n} times, expected {self.times}"


@dataclass(frozen=True)
class PlacedOn:
    """``object`` was put on ``target`` (the event log proves it; a later goal may move it again)."""

    object: int
    target: int

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        j = _run(events, i, lambda e: e.kind == "place" and e.object == self.object and e.target == self.target)
        return j, None if j > i else f"expected placing {self.object} on {self.target} at step {i + 1}"

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        return None


@dataclass(frozen=True)
class FilledHoles:
    """Exactly these holes get a peg (any of ``pegs`` when given), in any order."""

    holes: frozenset[int]
    pegs: frozenset[int] | None = None

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        j = _run(events, i, lambda e: e.kind == "place" and e.target in self.holes
                 and (self.pegs is None or e.object in self.pegs))
        return j, None if j > i else f"expected pegs into holes {sorted(self.holes)} at step {i + 1}"

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        empty = sorted(h for h in self.holes if not after.objects[h].filled)
        return None if not empty else f"holes {empty} are still empty"


@dataclass(frozen=True)
class Pushed:
    """``object`` was pushed ``distance`` m in ``direction`` (one push event, exact to 1 mm)."""

    object: int
    direction: str
    distance: float

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        j = _run(events, i, lambda e: e.kind == "push" and e.object == self.object and e.direction == self.direction
                 and abs((e.distance or 0.0) - self.distance) < 1e-3)
        if j - i == 1:
            return j, None
        got = str(events[i]) if i < len(events) else "nothing"
        return j, f"expected pushing {self.object} {self.direction} {self.distance:g} m at step {i + 1}, got {got}"

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        return None


@dataclass(frozen=True)
class InOrder:
    goals: tuple[Goal, ...]

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        for g in self.goals:
            i, err = g.consume(events, i)
            if err:
                return i, err
        return i, None

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        for g in self.goals:
            err = g.holds(before, after)
            if err:
                return err
        return None


@dataclass(frozen=True)
class AllOf:
    """Every goal, in any order (each goal's events may interleave with the others')."""

    goals: tuple[Goal, ...]

    def consume(self, events: Sequence[Event], i: int) -> tuple[int, str | None]:
        done = [False] * len(self.goals)
        progressed = True
        while progressed and i < len(events):
            progressed = False
            for k, g in enumerate(self.goals):
                j, err = g.consume(events, i)
                if err is None and j > i:
                    i, done[k], progressed = j, True, True
        missing = [k for k, d in enumerate(done) if not d]
        if missing:
            return i, f"expected events for {self.goals[missing[0]]} by step {i + 1}"
        return i, None

    def holds(self, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
        return InOrder(self.goals).holds(before, after)


def check_goal(goal: Goal, before: SymbolicWorld, after: SymbolicWorld) -> str | None:
    """None when ``after`` (``before`` with a plan applied) reaches ``goal`` with no step nobody asked for;
    otherwise why not."""
    i, err = goal.consume(after.events, 0)
    if err:
        return err
    if i < len(after.events):
        return f"step {i + 1} ({after.events[i]}) was not asked for"
    return goal.holds(before, after)


def reaches(instance: TaskInstance, goal: Goal, world: SymbolicWorld) -> str | None:
    """Apply ``instance`` to ``world`` and check ``goal``: None on success, else why it fails."""
    if instance.status != "ok":
        return f"router answered {instance.status}: {instance.reason}"
    try:
        after = world.apply(instance)
    except SymbolicError as e:
        return str(e)
    return check_goal(goal, world, after)
