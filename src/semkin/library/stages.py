"""Template stage entries -> motion stages, and the checks a template gets when the library loads.

A stage entry is a mapping with ``type`` (a motion stage type), ``name``, the stage's parameters
(values may be binding expressions, see ``semkin.tasks.binding``), and the structure keys:
``stages`` (a container's children), ``generator`` (ComputeIK's pose generator), ``when``
(``{slot: S, shapes: [...]}``: keep the stage only when the mark bound to S has one of those
shapes; ``{test: <binding expression>}``: keep it when the expression is true) and ``emits`` (the pipeline event the stage's execution stands for: ``grasp``,
``release``, ``insert``, ``press``, ``push``, ``home`` or a primitive's own).
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from semkin.core.errors import ConfigError, choices
from semkin.library.template import Template
from semkin.motion import Stage, stage_type
from semkin.perception.types import Mark


class SlotBinder(Protocol):
    """What building a stage needs from the binder (``semkin.tasks.binding.Binder``)."""

    def resolve(self, value: Any) -> Any: ...

    def mark(self, slot: str) -> Mark: ...


#: Keys of a template stage entry that are not constructor parameters.
STRUCTURE_KEYS = ("type", "when", "stages", "generator", "emits")
CONTAINER_TYPES = ("SerialContainer", "Alternatives", "Fallbacks")


def build_stage(spec: Mapping[str, Any], binder: SlotBinder | None, where: str) -> Stage | None:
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


def _when(cond: Any, binder: SlotBinder, where: str) -> bool:
    if isinstance(cond, Mapping) and set(cond) == {"test"}:
        return bool(binder.resolve(cond["test"]))
    if not isinstance(cond, Mapping) or set(cond) != {"slot", "shapes"}:
        raise ConfigError(f"{where}: 'when' is {{slot: <mark slot>, shapes: [...]}} or {{test: <expression>}}, "
                          f"got {cond!r}")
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
        if isinstance(when, Mapping) and set(when) == {"test"}:
            continue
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




def declared_events(t: Template, binder: SlotBinder | None = None) -> dict[str, str]:
    """``{stage name: event}`` for the stages of ``t`` that declare ``emits`` (with a binder: only the
    stages its ``when`` guards keep)."""
    out: dict[str, str] = {}

    def walk(entries: Sequence[Any]) -> None:
        for e in entries:
            if not isinstance(e, Mapping):
                continue
            if binder is not None and "when" in e and not _when(e["when"], binder, t.source):
                continue
            if "emits" in e:
                out[str(e.get("name", e["type"]))] = str(e["emits"])
            walk(e.get("stages") or [])

    walk(t.stages)
    return out
