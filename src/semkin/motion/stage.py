"""Stage machinery: the three stage kinds, inherited properties, statistics and partial solutions.

MTC's model, in Python: a *generator* produces states on its own (its solutions have a start and
an end state); a *propagator* extends a state forward (or, backward, to the state it ends in); a
*connector* joins an end state of the stage before it to a start state of the stage after it.
Stages yield ``Chain``s (partial solutions) lazily, best first, or ``Failure``s that say why.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

from semkin.core.errors import ConfigError, choices
from semkin.motion.errors import PlanningError
from semkin.motion.scene import PlanningScene
from semkin.motion.solution import State, SubSolution

GENERATOR, PROPAGATOR, CONNECTOR = "generator", "propagator", "connector"

#: Properties every stage has; a stage inherits its parent's value unless set. Units in the names.
PROPERTY_DEFAULTS: dict[str, Any] = {
    "group": "arm",
    "ik_frame": "tcp",
    "timeout_s": 1.0,
    "speed_scaling": 1.0,
    "acceleration_scaling": None,  # None: follows speed_scaling
}


@dataclass(frozen=True, eq=False)
class Chain:
    """A partial solution: sub-solutions from ``start`` to ``end``. ``rank`` orders alternatives (lower first)."""

    start: State
    end: State
    parts: tuple[SubSolution, ...] = ()
    rank: float = 0.0

    @property
    def cost(self) -> float:
        return float(sum(p.cost for p in self.parts))

    def then(self, other: Chain) -> Chain:
        return Chain(self.start, other.end, self.parts + other.parts, self.rank + other.rank)

    @staticmethod
    def single(part: SubSolution, rank: float | None = None) -> Chain:
        return Chain(part.start, part.end, (part,), part.cost if rank is None else rank)

    @staticmethod
    def at(state: State, rank: float = 0.0) -> Chain:
        return Chain(state, state, (), rank)


@dataclass(frozen=True)
class Failure:
    """Why a stage produced nothing for one input: the check and the value."""

    reason: str


Outcome = Chain | Failure


@dataclass
class Context:
    """What a stage call knows besides its input state.

    ``scene``/``gripper_m``: what holds at the stage's start (for generators: where they generate;
    for backward propagation: the state before). ``seed``: the nearest known robot state (IK seeds).
    """

    start: State
    scene: PlanningScene
    gripper_m: float
    seed: State
    deadline: float
    max_connect_attempts: int = 8

    def at(self, scene: PlanningScene, gripper_m: float, seed: State | None = None) -> Context:
        return replace(self, scene=scene, gripper_m=gripper_m, seed=self.seed if seed is None else seed)

    def expired(self) -> bool:
        return time.perf_counter() > self.deadline


@dataclass
class StageStats:
    calls: int = 0
    solutions: int = 0
    failures: Counter[str] = field(default_factory=Counter)
    time_s: float = 0.0

    def reset(self) -> None:
        self.calls, self.solutions, self.time_s = 0, 0, 0.0
        self.failures = Counter()


class Stage:
    """Base of every stage. Subclasses set ``kind`` and implement the verbs of their kind."""

    kind: ClassVar[str] = PROPAGATOR
    type_name: ClassVar[str] = "Stage"

    def __init__(self, name: str | None = None, properties: Mapping[str, Any] | None = None) -> None:
        self.name = name or self.type_name
        self.parent: Stage | None = None
        self._props: dict[str, Any] = {}
        for k, v in (properties or {}).items():
            self.set_property(k, v)
        self.stats = StageStats()

    # --- properties ---------------------------------------------------------------------------
    def set_property(self, key: str, value: Any) -> None:
        if key not in PROPERTY_DEFAULTS:
            raise ConfigError(f"{self.label}: unknown property {key!r}; properties: {choices(PROPERTY_DEFAULTS)}")
        self._props[key] = value

    def prop(self, key: str) -> Any:
        """This stage's value of ``key``, else its parent's, else the default."""
        s: Stage | None = self
        while s is not None:
            if key in s._props:
                return s._props[key]
            s = s.parent
        if key not in PROPERTY_DEFAULTS:
            raise ConfigError(f"{self.label}: unknown property {key!r}; properties: {choices(PROPERTY_DEFAULTS)}")
        return PROPERTY_DEFAULTS[key]

    @property
    def label(self) -> str:
        return f"{self.type_name} {self.name!r}" if self.name != self.type_name else self.type_name

    # --- the verbs (recorded) -----------------------------------------------------------------
    def generate(self, ctx: Context) -> Iterator[Chain]:
        return self._recorded(lambda: self._generate(ctx))

    def forward(self, state: State, ctx: Context) -> Iterator[Chain]:
        return self._recorded(lambda: self._forward(state, ctx))

    def backward(self, state: State, ctx: Context) -> Iterator[Chain]:
        """Solutions ending at ``state``; ``ctx.scene``/``ctx.gripper_m`` hold at their start."""
        return self._recorded(lambda: self._backward(state, ctx))

    def connect(self, a: State, b: State, ctx: Context) -> Iterator[Chain]:
        return self._recorded(lambda: self._connect(a, b, ctx))

    def static(self, scene: PlanningScene, gripper_m: float) -> tuple[PlanningScene, float]:
        """Scene and gripper opening after this stage, where they do not depend on the arm's joints."""
        return scene, gripper_m

    def _recorded(self, make: Any) -> Iterator[Chain]:
        self.stats.calls += 1
        t0 = time.perf_counter()
        n = 0
        last: Failure | None = None
        try:
            for out in make():
                if isinstance(out, Failure):
                    last = out
                    self.stats.failures[out.reason] += 1
                    continue
                n += 1
                self.stats.solutions += 1
                self.stats.time_s += time.perf_counter() - t0
                yield out
                t0 = time.perf_counter()
        finally:
            self.stats.time_s += time.perf_counter() - t0
        if n == 0 and last is None:
            self.stats.failures["no solution"] += 1

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        raise PlanningError(f"{self.label} is a {self.kind}, not a generator")

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        raise PlanningError(f"{self.label} is a {self.kind}, not a propagator")

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        raise PlanningError(f"{self.label} is a {self.kind}, not a propagator")

    def _connect(self, a: State, b: State, ctx: Context) -> Iterator[Outcome]:
        raise PlanningError(f"{self.label} is a {self.kind}, not a connector")

    # --- reporting ----------------------------------------------------------------------------
    def children(self) -> list[Stage]:
        return []

    def reset_stats(self) -> None:
        self.stats.reset()
        for c in self.children():
            c.reset_stats()

    def params(self) -> dict[str, Any]:
        """The stage's own parameters, for describe() and JSON export."""
        return {}

    def report(self) -> dict[str, Any]:
        s = self.stats
        out: dict[str, Any] = {"type": self.type_name, "name": self.name, "kind": self.kind, "calls": s.calls,
                               "solutions": s.solutions, "failures": dict(s.failures.most_common()),
                               "time_s": round(s.time_s, 4)}
        if self._props:
            out["properties"] = dict(self._props)
        p = self.params()
        if p:
            out["params"] = p
        kids = self.children()
        if kids:
            out["children"] = [c.report() for c in kids]
        return out

    def __repr__(self) -> str:
        return f"<{self.label} ({self.kind})>"
