"""The primitive registry: each primitive is one unit, a template YAML plus one Python module.

``<name>.yaml`` (``semkin.library.template``) holds the slots a router fills and the stages the
interpreter compiles, with ``emits`` on the stages whose execution is an event. ``<name>.py``
beside it holds:

- ``effect(world: SymbolicWorld, step: SymStep) -> None``: what the step does to a symbolic world
  (raise ``step.fail(...)`` when it cannot be applied);
- ``verify(check: StepCheck) -> Verdict``: whether the step had its effect, from re-perception and
  the robot's own record;
- ``OBSERVE: bool``: whether ``verify`` needs a re-observation after the step;
- ``ROUTER: RouterHook``: the words the built-in router knows the primitive by;
- optionally ``event(kind, segment, context) -> PipelineEvent | None`` to refine its events;
- optionally ``RETRY: bool`` (default True): whether the closed loop may retry the step once, from a
  new observation, when its verification fails (False for a primitive whose goal is relative to
  where the object was: a second push would push it further).

Loading fails with an error naming the primitive and the missing part. Everything that dispatches
on a primitive (the schema and the prompt, the symbolic world, verification, the pipeline's events,
the built-in router, the benchmarks' ground-truth check) goes through this registry.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any

from semkin.core.errors import ConfigError, choices
from semkin.library.events import EventContext, PipelineEvent, mark_slots
from semkin.library.stages import check_template, declared_events
from semkin.library.symbolic import SymbolicWorld, SymStep
from semkin.library.template import Slot, Template, load_template
from semkin.library.verification import StepCheck, Verdict

#: The shipped primitives (package data).
PRIMITIVES_DIR = Path(__file__).parent / "primitives"


@dataclass(frozen=True)
class RouterHook:
    """How the built-in router says a primitive.

    ``verbs`` maps a verb class to the words that start a clause of it (``{"press": ("press",
    "hit", ...)}``); the router has its own grammar for the shipped classes (press, pick, place,
    push, move, fill) and reads any other class as "VERB the <noun phrase>", binding the noun phrase
    to ``object_slot``. ``phrases`` are whole clauses that mean the primitive with no slots ("go
    home").
    """

    verbs: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    object_slot: str | None = None
    phrases: tuple[str, ...] = ()


EffectFn = Callable[[SymbolicWorld, SymStep], None]
VerifyFn = Callable[[StepCheck], Verdict]
EventFn = Callable[[str, Any, EventContext], "PipelineEvent | None"]


@dataclass(frozen=True)
class Primitive:
    """One registered primitive: its template and its module's hooks."""

    template: Template
    effect_fn: EffectFn
    verify_fn: VerifyFn
    observe: bool
    router: RouterHook
    event_fn: EventFn | None = None
    module: str = ""
    retry: bool = True

    # The template's parts, as every consumer reads them.
    @property
    def primitive(self) -> str:
        return self.template.primitive

    @property
    def name(self) -> str:
        return self.template.primitive

    @property
    def description(self) -> str:
        return self.template.description

    @property
    def slots(self) -> dict[str, Slot]:
        return self.template.slots

    @property
    def stages(self) -> list[dict[str, Any]]:
        return self.template.stages

    @property
    def source(self) -> str:
        return self.template.source

    @property
    def mark_slots(self) -> tuple[str, ...]:
        return tuple(n for n, s in self.slots.items() if s.type == "mark")

    # The hooks.
    def effect(self, world: SymbolicWorld, step: SymStep) -> None:
        self.effect_fn(world, step)

    def verify(self, check: StepCheck) -> Verdict:
        return self.verify_fn(check)

    def event(self, kind: str, segment: Any, ctx: EventContext) -> PipelineEvent | None:
        """The pipeline event for a segment of a stage that declared ``emits: kind``."""
        if self.event_fn is not None:
            return self.event_fn(kind, segment, ctx)
        mark, on = mark_slots(ctx.slots, self.mark_slots)
        return PipelineEvent(t=round(float(segment.end_time_s), 3), type=kind, step=ctx.step, mark=mark, on=on)


#: A loaded library: primitives by name, in load order.
Library = dict[str, Primitive]

REQUIRED = {
    "effect": "effect(world, step) -> None: the primitive's symbolic effect",
    "verify": "verify(check) -> Verdict: the verification of its effect",
    "OBSERVE": "OBSERVE: bool: whether verify needs a re-observation after the step",
    "ROUTER": "ROUTER: RouterHook: the words the built-in router knows it by",
}


def _module_for(yaml_path: Path) -> ModuleType:
    py = yaml_path.with_suffix(".py")
    if yaml_path.parent.resolve() == PRIMITIVES_DIR.resolve():
        return importlib.import_module(f"semkin.library.primitives.{yaml_path.stem}")
    if not py.is_file():
        raise ConfigError(f"primitive {yaml_path.stem!r} ({yaml_path}): missing its module {py.name} beside the "
                          f"template (it must define {choices(REQUIRED)})")
    digest = hashlib.sha1(str(py.resolve()).encode()).hexdigest()[:10]
    spec = importlib.util.spec_from_file_location(f"semkin_primitive_{yaml_path.stem}_{digest}", py)
    if spec is None or spec.loader is None:
        raise ConfigError(f"primitive {yaml_path.stem!r}: cannot import {py}")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def load_primitive(yaml_path: Path) -> Primitive:
    """One primitive from its template file and the module beside it."""
    t = load_template(yaml_path)
    if t.primitive != yaml_path.stem:
        raise ConfigError(f"{yaml_path}: the file of primitive {t.primitive!r} must be named {t.primitive}.yaml")
    check_template(t)
    mod = _module_for(yaml_path)
    where = f"primitive {t.primitive!r} ({getattr(mod, '__file__', mod.__name__)})"
    for attr, what in REQUIRED.items():
        if not hasattr(mod, attr):
            raise ConfigError(f"{where}: missing {what}")
    for attr in ("effect", "verify"):
        if not callable(getattr(mod, attr)):
            raise ConfigError(f"{where}: {attr} must be a function")
    if not isinstance(mod.ROUTER, RouterHook):
        raise ConfigError(f"{where}: ROUTER must be a semkin.library.RouterHook, got {type(mod.ROUTER).__name__}")
    if mod.ROUTER.object_slot is not None and mod.ROUTER.object_slot not in t.slots:
        raise ConfigError(f"{where}: ROUTER.object_slot {mod.ROUTER.object_slot!r} is not a slot; slots: "
                          f"{choices(t.slots) or 'none'}")
    if not declared_events(t):
        raise ConfigError(f"{where}: no stage declares the event it stands for (add `emits: <event>` to a stage)")
    return Primitive(template=t, effect_fn=mod.effect, verify_fn=mod.verify, observe=bool(mod.OBSERVE),
                     router=mod.ROUTER, event_fn=getattr(mod, "event", None), module=mod.__name__,
                     retry=bool(getattr(mod, "RETRY", True)))


def load_library(*directories: str | Path) -> Library:
    """Every primitive in ``directories`` (default: the shipped ones), by name. A primitive defined
    twice is an error naming both files."""
    dirs = [Path(d) for d in directories] or [PRIMITIVES_DIR]
    lib: Library = {}
    for d in dirs:
        files = sorted(d.glob("*.yaml"))
        if not files:
            raise ConfigError(f"no primitives (*.yaml) in {str(d)!r}")
        for f in files:
            p = load_primitive(f)
            if p.primitive in lib:
                raise ConfigError(f"{f}: primitive {p.primitive!r} is already defined in {lib[p.primitive].source}")
            lib[p.primitive] = p
    return lib


@lru_cache(maxsize=1)
def _shipped() -> tuple[tuple[str, Primitive], ...]:
    return tuple(load_library().items())


def default_library() -> Library:
    """The shipped library (loaded once per process; a fresh dict each call)."""
    return dict(_shipped())


def as_library(library: Mapping[str, Primitive] | None) -> Library:
    return default_library() if library is None else dict(library)
