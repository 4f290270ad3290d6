"""The interpreter: bound template stages -> a motion stage tree (MTC-style). Stateless and
deterministic: the same bound task always gives the same tree.

A task instance of N steps becomes one Task whose top level is, as in MTC, a chain of
generators and propagators joined by the templates' connectors::

    CurrentState
    <step 1's template stages, bound>, MoveTo observe, "step 1 done"
    ...
    <step N's template stages, bound>, MoveTo observe, "step N done"

Every step but ``home`` ends at the ``observe`` pose, so that the orchestrator can re-perceive and
verify it. The no-op stage ``step <k> done`` closes each step, so that the planned solution can
be split into per-step parts. (Steps are not wrapped in containers: a template's connector must
sit at the task's top level, between the generators it joins.)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from semkin.core.errors import ConfigError, choices
from semkin.library import Primitive
from semkin.library.stages import build_stage, declared_events
from semkin.motion import CurrentState, ModifyPlanningScene, MoveTo, Solution, Stage, Task
from semkin.motion.solution import SubSolution
from semkin.perception.types import PerceivedScene
from semkin.tasks.binding import Binder, Placed, frame_tree


@dataclass(frozen=True)
class BoundStep:
    """One primitive of a task instance with its slot values (mark ids, enums, numbers)."""

    index: int
    primitive: str
    slots: Mapping[str, Any]


def step_done_name(index: int) -> str:
    return f"step {index} done"


def interpret(steps: Sequence[BoundStep], scene: PerceivedScene, library: Mapping[str, Primitive],
              name: str = "task", events: dict[int, dict[str, str]] | None = None,
              start: Mapping[int, Any] | None = None, planned: dict[int, Placed] | None = None) -> Task:
    """The whole task's stage tree, ready to plan from the current state. ``events``, when given, is
    filled with each step's declared events (``{step index: {stage name: event}}``) for the stages
    the bound templates kept. ``start``: where each mark was when the command began (mark id -> world
    xyz, m), what ``start of MARK`` resolves to; None: ``scene`` is the command's first perception.
    ``planned``, when given, is filled with where the steps put objects (mark id -> ``Placed``)."""
    tree = frame_tree(scene)
    if planned is None:
        planned = {}  # what earlier steps put where, for the free spots of later ones
    stages: list[Stage] = [CurrentState("current state")]
    for k, step in enumerate(steps):
        if step.primitive not in library:
            raise ConfigError(f"step {step.index}: unknown primitive {step.primitive!r}; primitives: {choices(library)}")
        t = library[step.primitive]
        where = f"step {step.index} ({t.primitive}, {t.source})"
        binder = Binder(scene, t, step.slots, tree, where, planned=planned, start=dict(start or {}),
                        incoming=_incoming(steps[k + 1:]))
        if events is not None:
            events[step.index] = declared_events(t.template, binder)
        stages += [c for c in (build_stage(s, binder, where) for s in t.stages) if c is not None]
        if step.primitive != "home":
            stages.append(MoveTo("observe", goal="observe"))
        stages.append(ModifyPlanningScene(step_done_name(step.index)))
    return Task(name, stages)


def _incoming(later: Sequence[BoundStep]) -> dict[int, int]:
    """Per mark, how many of the ``later`` steps put an object on or into it (their ``place_frame``)."""
    out: dict[int, int] = {}
    for s in later:
        v = s.slots.get("place_frame") if s.primitive == "pick_and_place" else None
        if isinstance(v, int) or (isinstance(v, str) and v.isdigit()):
            out[int(v)] = out.get(int(v), 0) + 1
    return out


def split_by_step(solution: Solution, n_steps: int, first: int = 1) -> list[list[SubSolution]]:
    """The solution's parts per step (the markers ``step <k> done`` close each step); ``first``: the
    index of its first step (a re-plan of the remaining steps starts later)."""
    out: list[list[SubSolution]] = [[] for _ in range(n_steps)]
    k = 0
    for p in solution.parts:
        if k >= n_steps:
            raise ConfigError(f"solution has parts after the last step marker: {p.stage!r}")
        out[k].append(p)
        if p.stage == step_done_name(first + k):
            k += 1
    if k != n_steps:
        raise ConfigError(f"solution closes {k} of {n_steps} steps")
    return out


def tree_spec(stage: Stage) -> dict[str, Any]:
    """The stage tree as plain data (type, name, parameters, children): what the golden test pins."""
    out: dict[str, Any] = {"type": stage.type_name, "name": stage.name}
    params = _plain(stage.params())
    if params:
        out["params"] = params
    kids = stage.children()
    if kids:
        out["children"] = [tree_spec(c) for c in kids]
    return out


def _plain(v: Any) -> Any:
    import numpy as np

    if isinstance(v, Mapping):
        return {str(k): _plain(x) for k, x in v.items() if x is not None}
    if isinstance(v, list | tuple):
        return [_plain(x) for x in v]
    if isinstance(v, float | np.floating):
        return round(float(v), 4) + 0.0
    if isinstance(v, np.ndarray):
        return _plain(v.tolist())
    return v
