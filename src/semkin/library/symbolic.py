"""A symbolic world: marks, their attributes and positions, and what each primitive does to them.

Applying a task instance's steps to it tells, without physics, whether the plan reaches a goal
("the pen rests on the white plate", "the middle row is filled", "the red button was pressed once,
after going home"). Routers use it to track the world across the clauses of a command; benchmarks
and tests use it to score plans (``semkin.library.goals``).

What a primitive does here is its module's ``effect`` (``semkin.library.primitives``): the world
dispatches every step through the primitive library, so a new primitive brings its own effect.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import SemkinError, choices
from semkin.perception.types import Mark, PerceivedScene

if TYPE_CHECKING:
    from semkin.library.registry import Library, Primitive


class SymbolicError(SemkinError):
    """A step cannot be applied to the symbolic world (it names the step and why)."""


class StepLike(Protocol):
    """A step of a plan: a primitive name and its slot values (``semkin.semantics.Step`` is one)."""

    @property
    def primitive(self) -> str: ...

    @property
    def slots(self) -> Mapping[str, Any]: ...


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
    """What one step did symbolically: ``kind`` (a primitive's own word: home, press, place, push,
    ...), the marks involved, and the step's numbers and words."""

    kind: str
    object: int | None = None
    target: int | None = None
    direction: str | None = None
    distance: float | None = None

    def __str__(self) -> str:
        parts = [self.kind]
        if self.object is not None:
            parts.append(str(self.object))
        if self.target is not None:
            parts += ["on", str(self.target)]
        if self.direction is not None:
            parts.append(self.direction)
        if self.distance is not None:
            parts.append(f"{self.distance:g} m")
        return " ".join(parts)


@dataclass(frozen=True)
class SymStep:
    """One step as an effect sees it: its primitive (template and hooks), slot values and where it is
    in the plan (for messages)."""

    primitive: Primitive
    slots: Mapping[str, Any]
    where: str

    def mark(self, world: SymbolicWorld, slot: str) -> SymObject:
        return world.get(int(self.slots[slot]), self.where)

    def fail(self, message: str) -> SymbolicError:
        return SymbolicError(f"{self.where}: {message}")


@dataclass
class SymbolicWorld:
    objects: dict[int, SymObject]
    support: dict[int, int | None] = field(default_factory=dict)
    presses: dict[int, int] = field(default_factory=dict)
    at_home: bool = False
    events: list[Event] = field(default_factory=list)
    #: Where each object was when the world was made (for "back where it was").
    start: dict[int, NDArray[np.float64]] = field(default_factory=dict)

    @classmethod
    def from_marks(cls, marks: Sequence[Mark]) -> SymbolicWorld:
        objs = {m.id: SymObject(m.id, m.shape, m.color, np.array(m.position, float), m.extents_m, m.board, m.index,
                                m.filled, dict(m.layout) if m.layout else None) for m in marks}
        return cls.of(objs)

    @classmethod
    def of(cls, objects: dict[int, SymObject]) -> SymbolicWorld:
        """A world of ``objects``; pegs standing in filled holes rest on them."""
        w = cls(objects)
        holes = [o for o in objects.values() if o.shape == "hole" and o.filled]
        for o in objects.values():
            w.support[o.id] = None
            w.start[o.id] = o.position.copy()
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
        return [o.id for o in self.objects.values() if o.shape == "peg" and not self.in_hole(o.id)]

    def in_hole(self, oid: int) -> bool:
        s = self.support.get(oid)
        return s is not None and self.objects[s].shape == "hole"

    def rests_on(self, a: int, b: int) -> bool:
        """Whether ``a`` rests on ``b``, directly or through a stack."""
        seen = set()
        s = self.support.get(a)
        while s is not None and s not in seen:
            if s == b:
                return True
            seen.add(s)
            s = self.support.get(s)
        return False

    # --- changes effects make ---------------------------------------------------------------------
    def leave_hole(self, oid: int) -> None:
        """``oid`` is taken out of the hole it stands in (if any): the hole is empty again."""
        s = self.support.get(oid)
        if s is not None and self.objects[s].shape == "hole":
            self.objects[s].filled = False

    def lift(self, oid: int) -> None:
        """``oid`` leaves what it rests on."""
        self.leave_hole(oid)
        self.support[oid] = None

    # --- applying a plan --------------------------------------------------------------------------
    def apply(self, plan: Sequence[StepLike] | Any, library: Library | None = None) -> SymbolicWorld:
        """A new world after every step of ``plan`` (steps, or an ok task instance): each primitive's
        ``effect``, from ``library`` (default: the shipped one)."""
        from semkin.library.registry import default_library

        status = getattr(plan, "status", "ok")
        if status != "ok":
            raise SymbolicError(f"cannot apply a {status!r} instance ({getattr(plan, 'reason', '')})")
        steps: Sequence[StepLike] = getattr(plan, "steps", plan)
        lib = default_library() if library is None else library
        w = self.copy()
        for i, s in enumerate(steps, start=1):
            w.apply_step(i, s, lib)
        return w

    def apply_step(self, i: int, s: StepLike, library: Library) -> None:
        """Step ``i`` (1-based) of a plan, in place: its primitive's ``effect`` from ``library``."""
        where = f"step {i} ({s})"
        if s.primitive != "home":
            self.at_home = False
        p = library.get(s.primitive)
        if p is None:
            raise SymbolicError(f"{where}: no symbolic effect for primitive {s.primitive!r}; "
                                f"primitives: {choices(library)}")
        p.effect(self, SymStep(p, s.slots, where))
