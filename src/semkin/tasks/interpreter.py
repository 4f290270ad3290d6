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

import inspect
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from semkin.core.errors import ConfigError, choices
from semkin.motion import CurrentState, ModifyPlanningScene, MoveTo, Solution, Stage, Task, stage_type
from semkin.motion.solution import SubSolution
from semkin.perception.types import PerceivedScene
from semkin.tasks.binding import Binder, frame_tree
from semkin.tasks.library import Template

#: Keys of a template stage entry that are not constructor parameters.
STRUCTURE_KEYS = ("type", "when", "stages", "generator")
CONTAINER_TYPES = ("SerialContainer", "Alternatives", "Fallbacks")


@dataclass(frozen=True)
class BoundStep:
    """One primitive of a task instance with its slot values (mark ids, enums, numbers)."""

    index: int
    primitive: str
    slots: Mapping[str, Any]


def step_done_name(index: int) -> str:
    return f"step {index} done"


def build_stage(spec: Mapping[str, Any], binder: Binder | None, where: str) -> Stage | None:
    """One template stage entry -> a motion stage (None when its ``when`` guard excludes it).

    With ``binder=None`` the entry is only checked (library loading): the type exists, the
    parameters are the stage type's, nested stages are valid.
    """
    if not isinstance(spec, Mapping) or "type" not in spec:
        raise ConfigError(f"{where}: a stage is a mapping with 'type', got {spec!r}")
    name = spec.get("name", spec["type"])
    here = f"{where}, stage {name!r}"
    cls = stage_type(str(spec["type"])) if binder is not None else _checked_type(spec["type"], here)
    if binder is not None and "when" in spec and not _when(spec["when"], binder, here):
        return None
    params = {k: v for k, v in spec.items() if k not in STRUCTURE_KEYS}
    allowed = _parameters(cls)
    unknown = sorted(set(params) - set(allowed) - {"name"})
    if unknown:
        raise ConfigError(f"{here}: unknown parameter(s) {choices(unknown)} for {spec['type']}; "
                          f"parameters: {choices(allowed)}")
    kwargs = {k: (binder.resolve(v) if binder is not None else v) for k, v in params.items()}
    if spec["type"] in CONTAINER_TYPES:
        children_specs = spec.get("stages")
        if not isinstance(children_specs, list) or not children_specs:
            raise ConfigError(f"{here}: a {spec['type']} needs a non-empty 'stages' list")
        children = [c for c in (build_stage(c, binder, here) for c in children_specs) if c is not None]
        if binder is None:
            return None
        return cls(str(name), children, kwargs.get("properties"))  # type: ignore[call-arg, arg-type]
    if spec["type"] == "ComputeIK":
        gen = spec.get("generator")
        if not isinstance(gen, Mapping):
            raise ConfigError(f"{here}: ComputeIK needs a 'generator' stage (GeneratePose, GenerateGraspPose, "
                              "GeneratePlacePose)")
        g = build_stage(gen, binder, here)
        if binder is None:
            return None
        kwargs["generator"] = g
    if binder is None:
        return None
    try:
        return cls(**kwargs)
    except TypeError as e:
        raise ConfigError(f"{here}: {e}") from None


def _checked_type(t: Any, where: str) -> type[Stage]:
    try:
        return stage_type(str(t))
    except ConfigError as e:
        raise ConfigError(f"{where}: {e}") from None


def _parameters(cls: type[Stage]) -> list[str]:
    sig = inspect.signature(cls.__init__)
    return [p for p in sig.parameters if p not in ("self", "generator") and
            sig.parameters[p].kind not in (inspect.Parameter.VAR_KEYWORD, inspect.Parameter.VAR_POSITIONAL)]


def _when(cond: Any, binder: Binder, where: str) -> bool:
    if not isinstance(cond, Mapping) or set(cond) != {"slot", "shapes"}:
        raise ConfigError(f"{where}: 'when' is {{slot: <mark slot>, shapes: [...]}}, got {cond!r}")
    return binder.mark(str(cond["slot"])).shape in cond["shapes"]


def check_template(t: Template) -> None:
    """Loading checks: stage types exist, parameters belong to them, every ``$slot`` is defined."""
    where = t.source or t.primitive
    if not t.stages:
        raise ConfigError(f"{where}: template {t.primitive!r} has no stages")
    for spec in t.stages:
        build_stage(spec, None, where)
    for ref in _slot_refs(t.stages):
        if ref not in t.slots:
            raise ConfigError(f"{where}: stages refer to ${ref}, which is not a slot; slots: {choices(t.slots) or 'none'}")
    for entry in _walk(t.stages):
        when = entry.get("when")
        if when is not None and (not isinstance(when, Mapping) or when.get("slot") not in t.slots):
            raise ConfigError(f"{where}, stage {entry.get('name', entry.get('type'))!r}: 'when' names slot "
                              f"{when.get('slot') if isinstance(when, Mapping) else when!r}; slots: {choices(t.slots)}")


def _walk(stages: Sequence[Any]) -> list[Mapping[str, Any]]:
    out: list[Mapping[str, Any]] = []
    for s in stages:
        if isinstance(s, Mapping):
            out.append(s)
            out += _walk(s.get("stages") or [])
            if isinstance(s.get("generator"), Mapping):
                out += _walk([s["generator"]])
    return out


def _slot_refs(value: Any) -> set[str]:
    if isinstance(value, str) and value.startswith("$"):
        return {value[1:]}
    if isinstance(value, Mapping):
        return set().union(*(_slot_refs(v) for v in value.values())) if value else set()
    if isinstance(value, list):
        return set().union(*(_slot_refs(v) for v in value)) if value else set()
    return set()


def interpret(steps: Sequence[BoundStep], scene: PerceivedScene, library: Mapping[str, Template],
              name: str = "task") -> Task:
    """The whole task's stage tree, ready to plan from the current state."""
    tree = frame_tree(scene)
    stages: list[Stage] = [CurrentState("current state")]
    for step in steps:
        if step.primitive not in library:
            raise ConfigError(f"step {step.index}: unknown primitive {step.primitive!r}; primitives: {choices(library)}")
        t = library[step.primitive]
        where = f"step {step.index} ({t.primitive}, {t.source})"
        binder = Binder(scene, t, step.slots, tree, where)
        stages += [c for c in (build_stage(s, binder, where) for s in t.stages) if c is not None]
        if step.primitive != "home":
            stages.append(MoveTo("observe", goal="observe"))
        stages.append(ModifyPlanningScene(step_done_name(step.index)))
    return Task(name, stages)


def split_by_step(solution: Solution, n_steps: int) -> list[list[SubSolution]]:
    """The solution's parts per step (the markers ``step <k> done`` close each step)."""
    out: list[list[SubSolution]] = [[] for _ in range(n_steps)]
    k = 0
    for p in solution.parts:
        if k >= n_steps:
            raise ConfigError(f"solution has parts after the last step marker: {p.stage!r}")
        out[k].append(p)
        if p.stage == step_done_name(k + 1):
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
