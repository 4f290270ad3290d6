"""Goals: what a command asks for, checked against a symbolic world (typed, one definition).

A goal ``consume``s the world's event log (the events it explains, in order; a step nobody asked
for fails :func:`check_goal`) and checks the final state (``holds``). Routers' benchmarks and tests
score a plan by applying it to a :class:`~semkin.library.symbolic.SymbolicWorld` and checking the
goal; the paper study applies the plan to a world built from ground truth.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from semkin.library.symbolic import Event, SymbolicError, SymbolicWorld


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


def reaches(instance: Any, goal: Goal, world: SymbolicWorld, library: Any = None) -> str | None:
    """Apply ``instance`` (a task instance) to ``world`` with the primitives of ``library`` (default:
    the shipped ones) and check ``goal``: None on success, else why it fails."""
    if instance.status != "ok":
        return f"router answered {instance.status}: {instance.reason}"
    try:
        after = world.apply(instance, library)
    except SymbolicError as e:
        return str(e)
    return check_goal(goal, world, after)
