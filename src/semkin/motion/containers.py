"""Containers: SerialContainer (children in sequence), Alternatives (every child's solutions),
Fallbacks (the first child that succeeds).

A serial sequence is cut at its connectors into segments; each segment holds at most one
generator. Stages before a segment's generator are solved backward from the generated states,
stages after it forward; connectors then join consecutive segments. The search is depth-first
and lazy, best-ranked candidates first, so a task asking for one solution stops at the first.
Scenes before a generator come from a forward pass over the stages that change only the scene
(``Stage.static``), so a connector always joins states whose scenes agree.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from typing import Any

from semkin.core.errors import ConfigError
from semkin.motion.errors import PlanningError
from semkin.motion.solution import State
from semkin.motion.stage import CONNECTOR, GENERATOR, PROPAGATOR, Chain, Context, Failure, Outcome, Stage


class _Lazy:
    """A lazily filled list over an iterator, shared by several consumers."""

    def __init__(self, it: Iterator[Chain]) -> None:
        self._it = it
        self._items: list[Chain] = []
        self._done = False

    def __iter__(self) -> Iterator[Chain]:
        k = 0
        while True:
            if k < len(self._items):
                yield self._items[k]
                k += 1
            elif self._done:
                return
            else:
                try:
                    self._items.append(next(self._it))
                except StopIteration:
                    self._done = True


class Container(Stage):
    type_name = "Container"

    def __init__(self, name: str | None = None, children: Sequence[Stage] = (), properties: Mapping[str, Any] | None = None
                 ) -> None:
        super().__init__(name, properties)
        self._children: list[Stage] = []
        for c in children:
            self.add(c)

    def add(self, *stages: Stage) -> Container:
        for s in stages:
            if not isinstance(s, Stage):
                raise ConfigError(f"{self.label}: child {s!r} is not a stage")
            if s.parent is not None:
                raise ConfigError(f"{self.label}: stage {s.label} already belongs to {s.parent.label}")
            s.parent = self
            self._children.append(s)
        return self

    def children(self) -> list[Stage]:
        return list(self._children)


class SerialContainer(Container):
    """Children run one after the other; their solutions chain into this container's solutions."""

    type_name = "SerialContainer"

    @property
    def kind(self) -> str:  # type: ignore[override]
        kinds = [c.kind for c in self._children]
        if GENERATOR in kinds:
            return GENERATOR
        if CONNECTOR in kinds:
            return CONNECTOR
        return PROPAGATOR

    def static(self, scene: Any, gripper_m: float) -> tuple[Any, float]:
        for c in self._children:
            scene, gripper_m = c.static(scene, gripper_m)
        return scene, gripper_m

    # --- the sequence solver ------------------------------------------------------------------
    def _segments(self) -> tuple[list[list[Stage]], list[Stage]]:
        segs: list[list[Stage]] = [[]]
        conns: list[Stage] = []
        for c in self._children:
            if c.kind == CONNECTOR:
                conns.append(c)
                segs.append([])
            else:
                segs[-1].append(c)
        for seg in segs:
            gens = [s for s in seg if s.kind == GENERATOR]
            if len(gens) > 1:
                raise PlanningError(f"{self.label}: {gens[0].label} and {gens[1].label} are generators with no "
                                    "connector between them")
        return segs, conns

    def _solve(self, starts: list[State] | None, ends: list[State] | None, ctx: Context) -> Iterator[Outcome]:
        if not self._children:
            if starts:
                yield from (Chain.at(s) for s in starts)
            return
        segs, conns = self._segments()
        gen_at = [next((i for i, s in enumerate(seg) if s.kind == GENERATOR), None) for seg in segs]
        for k, gi in enumerate(gen_at):
            first, last = k == 0, k == len(segs) - 1
            if gi is None and not (first and starts is not None) and not (last and ends is not None):
                where = "first" if first else "last" if last else f"segment {k + 1}"
                raise PlanningError(f"{self.label}: the {where} run of stages has no generator and nothing "
                                    "outside to start from (add a generator such as CurrentState or ComputeIK)")
            if gi is not None and ((first and starts is not None) or (last and ends is not None)):
                raise PlanningError(f"{self.label}: {segs[k][gi].label} generates states where the container's "
                                    "neighbours already give them")
        cache: dict[tuple[int, object], _Lazy] = {}

        def seg_chains(k: int, prev: Chain | None) -> _Lazy:
            key = (k, None if prev is None else (prev.end.scene.state_key(), round(prev.end.gripper_m, 6)))
            if key not in cache:
                cache[key] = _Lazy(self._segment(segs[k], gen_at[k], prev, starts if k == 0 else None,
                                                 ends if k == len(segs) - 1 else None, ctx))
            return cache[key]

        def dfs(k: int, prev: Chain | None) -> Iterator[Chain]:
            if k == len(segs):
                assert prev is not None
                yield prev
                return
            if ctx.expired():
                return
            if prev is None:
                for c in seg_chains(k, None):
                    yield from dfs(k + 1, c)
                    if ctx.expired():
                        return
                return
            conn = conns[k - 1]
            tried = 0
            for c in seg_chains(k, prev):
                if tried >= ctx.max_connect_attempts or ctx.expired():
                    return
                tried += 1
                why = prev.end.compatible(c.start)
                if why is not None:
                    conn.stats.failures[f"{conn.label}: {why}"] += 1
                    continue
                for cc in conn.connect(prev.end, c.start, ctx):
                    yield from dfs(k + 1, prev.then(cc).then(c))

        yield from dfs(0, None)

    def _segment(self, seg: list[Stage], gi: int | None, prev: Chain | None, starts: list[State] | None,
                 ends: list[State] | None, ctx: Context) -> Iterator[Chain]:
        scene = prev.end.scene if prev is not None else ctx.scene
        grip = prev.end.gripper_m if prev is not None else ctx.gripper_m
        seed = prev.end if prev is not None else ctx.seed
        if gi is None and starts is not None:
            for s in starts:
                yield from _forward(seg, s, ctx.at(s.scene, s.gripper_m, s))
            return
        stop = gi if gi is not None else len(seg)
        befores: list[tuple[Any, float]] = []
        for st in seg[:stop]:
            befores.append((scene, grip))
            scene, grip = st.static(scene, grip)
        if gi is None:
            assert ends is not None
            for e in ends:
                yield from _backward(seg, befores, e, ctx.at(ctx.scene, ctx.gripper_m, e))
            return
        gctx = ctx.at(scene, grip, seed)
        for g in seg[gi].generate(gctx):
            for b in _backward(seg[:gi], befores, g.start, gctx):
                for f in _forward(seg[gi + 1:], g.end, gctx.at(g.end.scene, g.end.gripper_m, g.end)):
                    yield b.then(g).then(f)
                    if ctx.expired():
                        return

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        return self._solve(None, None, ctx)

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        return self._solve([state], None, ctx)

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        return self._solve(None, [state], ctx)

    def _connect(self, a: State, b: State, ctx: Context) -> Iterator[Outcome]:
        return self._solve([a], [b], ctx.at(a.scene, a.gripper_m, a))


def _forward(stages: list[Stage], state: State, ctx: Context) -> Iterator[Chain]:
    if not stages:
        yield Chain.at(state)
        return
    for c in stages[0].forward(state, ctx):
        for rest in _forward(stages[1:], c.end, ctx.at(c.end.scene, c.end.gripper_m, c.end)):
            yield c.then(rest)


def _backward(stages: list[Stage], befores: list[tuple[Any, float]], state: State, ctx: Context) -> Iterator[Chain]:
    if not stages:
        yield Chain.at(state)
        return
    scene, grip = befores[len(stages) - 1]
    for c in stages[-1].backward(state, ctx.at(scene, grip, state)):
        for rest in _backward(stages[:-1], befores, c.start, ctx):
            yield rest.then(c)


class _Parallel(Container):
    """Children of one kind, solving the same problem."""

    @property
    def kind(self) -> str:  # type: ignore[override]
        kinds = {c.kind for c in self._children}
        if len(kinds) > 1:
            raise PlanningError(f"{self.label}: children mix stage kinds ({', '.join(sorted(kinds))})")
        return kinds.pop() if kinds else PROPAGATOR

    def static(self, scene: Any, gripper_m: float) -> tuple[Any, float]:
        return self._children[0].static(scene, gripper_m) if self._children else (scene, gripper_m)

    def _calls(self, verb: str, *args: Any) -> list[Iterator[Chain]]:
        if not self._children:
            raise PlanningError(f"{self.label} has no children")
        self.kind  # noqa: B018  (validates the children)
        return [(lambda c=c: getattr(c, verb)(*args)) for c in self._children]  # type: ignore[misc]

    def _combine(self, makers: list[Any]) -> Iterator[Outcome]:
        raise NotImplementedError

    def _generate(self, ctx: Context) -> Iterator[Outcome]:
        return self._combine(self._calls("generate", ctx))

    def _forward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        return self._combine(self._calls("forward", state, ctx))

    def _backward(self, state: State, ctx: Context) -> Iterator[Outcome]:
        return self._combine(self._calls("backward", state, ctx))

    def _connect(self, a: State, b: State, ctx: Context) -> Iterator[Outcome]:
        return self._combine(self._calls("connect", a, b, ctx))


class Alternatives(_Parallel):
    """Every child is solved; their solutions are merged, best ranked first."""

    type_name = "Alternatives"

    def _combine(self, makers: list[Any]) -> Iterator[Outcome]:
        found: list[Chain] = []
        for make in makers:
            found.extend(make())
        if not found:
            yield Failure(f"{self.label}: none of {len(makers)} alternatives succeeded")
        yield from sorted(found, key=lambda c: c.rank)


class Fallbacks(_Parallel):
    """Children are tried in order; the first with a solution is used, later ones are not run."""

    type_name = "Fallbacks"

    def _combine(self, makers: list[Any]) -> Iterator[Outcome]:
        for make in makers:
            it = iter(make())
            first = next(it, None)
            if first is None:
                continue
            yield first
            yield from it
            return
        yield Failure(f"{self.label}: all {len(makers)} fallbacks failed")
