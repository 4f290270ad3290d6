"""A primitive's template: its YAML file (slots a router fills, stages the interpreter compiles).

The file holds ``primitive``, ``description``, ``slots`` and ``stages``; this module reads and checks
the slots and keeps the stage entries as data (``semkin.library.stages`` checks them).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from semkin.core.errors import ConfigError, choices
from semkin.core.safe_yaml import YAMLLoadError, load_yaml
from semkin.perception.types import SHAPES


@dataclass(frozen=True)
class Slot:
    """A slot of a primitive: a mark id (restricted to ``shapes``), an enum, a number or a table
    position (a string of one of the forms of ``semkin.library.positions``)."""

    name: str
    type: Literal["mark", "enum", "number", "position"]
    doc: str = ""
    shapes: tuple[str, ...] = ()
    values: tuple[str, ...] = ()
    min: float | None = None
    max: float | None = None
    unit: str = ""


@dataclass(frozen=True)
class Template:
    primitive: str
    description: str
    slots: dict[str, Slot]
    stages: list[dict[str, Any]] = field(default_factory=list)
    source: str = ""


def _slot(name: str, raw: Any, where: str) -> Slot:
    if not isinstance(raw, dict):
        raise ConfigError(f"{where}: slot {name!r} must be a mapping, got {raw!r}")
    known = {"type", "doc", "shapes", "values", "min", "max", "unit"}
    extra = set(raw) - known
    if extra:
        raise ConfigError(f"{where}: slot {name!r} has unknown keys {choices(sorted(extra))}; known: {choices(sorted(known))}")
    typ = raw.get("type")
    if typ not in ("mark", "enum", "number", "position"):
        raise ConfigError(f"{where}: slot {name!r} has type {typ!r}; types: 'mark', 'enum', 'number', 'position'")
    shapes = tuple(raw.get("shapes", ()))
    bad = [s for s in shapes if s not in SHAPES]
    if bad:
        raise ConfigError(f"{where}: slot {name!r} names unknown shapes {choices(bad)}; shapes: {choices(SHAPES)}")
    if typ == "enum" and not raw.get("values"):
        raise ConfigError(f"{where}: enum slot {name!r} needs 'values'")
    return Slot(name=name, type=typ, doc=str(raw.get("doc", "")), shapes=shapes, values=tuple(raw.get("values", ())),
                min=raw.get("min"), max=raw.get("max"), unit=str(raw.get("unit", "")))


def load_template(path: Path) -> Template:
    """Read one template file; its stages are checked later, with the rest of the primitive."""
    where = str(path)
    try:
        raw = load_yaml(path.read_bytes(), where=where)
    except YAMLLoadError as e:
        raise ConfigError(str(e)) from None
    if not isinstance(raw, dict) or "primitive" not in raw:
        raise ConfigError(f"{where}: a template is a mapping with 'primitive', 'description', 'slots', 'stages'")
    extra = set(raw) - {"primitive", "description", "slots", "stages"}
    if extra:
        raise ConfigError(f"{where}: unknown keys {choices(sorted(extra))}")
    slots = {n: _slot(n, s, where) for n, s in (raw.get("slots") or {}).items()}
    return Template(primitive=str(raw["primitive"]), description=str(raw.get("description", "")).strip(), slots=slots,
                    stages=list(raw.get("stages") or []), source=where)
