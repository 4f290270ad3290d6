"""The task-instance schema of one live scene, generated from the template library.

Primitive and slot names are enums; a mark-valued slot is the enum of the marks present whose
shape the slot takes (a hole only where a template expects one, and only an empty hole as a
place target); enum slots list their values; numbers carry their range. The schema is exported as
JSON Schema (to decode under it) and enforced again by :meth:`InstanceSchema.validate`, whose
error names the step, the slot, the bad value and the valid ones, so it can go back to a model.

Validation is strict and total: it is the one path every router's output takes (the rules router's,
a model's, an instance given by hand) before anything is bound or moves. Mark ids are ``int`` (not
``bool``, not ``"7"``, ``"#2"``, ``"²"`` or ``2.0``); numbers are finite ``int``/``float`` within the
slot's range; a value of any other shape is an :class:`Issue`, never an exception; sizes are bounded
by :class:`~semkin.semantics.limits.RouterLimits`; and steps that contradict themselves or the scene
(pick and place on one mark, placing an object on something resting on it, a second peg into a hole
an earlier step filled) are refused by running the plan through the symbolic world.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from pydantic import ValidationError

from semkin.core.errors import ConfigError, SemkinError, choices
from semkin.core.safe_yaml import short_repr
from semkin.library import Primitive, Slot, as_library
from semkin.library.positions import FORMS, NAMED_LOCATIONS, check_position, parse_position
from semkin.perception.types import Mark, PerceivedScene
from semkin.semantics.instance import STATUSES, Step, TaskInstance
from semkin.semantics.limits import RouterLimits
from semkin.semantics.parsing import extract_payload

TOP_KEYS = ("reasoning", "status", "reason", "candidates", "steps")
#: Issues spelled out in an InstanceValidationError's message (all are in ``issues``).
MAX_ISSUES_SHOWN = 20


@dataclass(frozen=True)
class Issue:
    """One thing wrong with an instance: where (step, slot), what value, and what would be valid."""

    message: str
    step: int | None = None  # 1-based, as a person counts
    primitive: str | None = None
    slot: str | None = None
    value: Any = None
    valid: tuple[Any, ...] = ()

    def __str__(self) -> str:
        where = ""
        if self.step is not None:
            where = f"step {self.step}" + (f" ({self.primitive})" if self.primitive else "")
            if self.slot:
                where += f" slot {self.slot!r}"
            where += ": "
        elif self.slot:
            where = f"{self.slot!r}: "
        return where + self.message


class InstanceValidationError(SemkinError):
    """A task instance does not fit the live scene's schema. ``issues`` lists every problem."""

    def __init__(self, issues: Sequence[Issue], payload: Any = None) -> None:
        self.issues = tuple(issues)
        self.payload = payload
        shown = "\n".join(f"- {i}" for i in self.issues[:MAX_ISSUES_SHOWN])
        more = len(self.issues) - MAX_ISSUES_SHOWN
        super().__init__("invalid task instance:\n" + shown + (f"\n- ... and {more} more issues" if more > 0 else ""))


class InstanceSchema:
    """The schema of task instances for one scene and one template library."""

    def __init__(self, scene: PerceivedScene | Sequence[Mark], library: Mapping[str, Primitive] | None = None,
                 limits: RouterLimits | None = None) -> None:
        self.marks: tuple[Mark, ...] = tuple(scene.marks if isinstance(scene, PerceivedScene) else scene)
        self.limits = limits or RouterLimits()
        self.library: dict[str, Primitive] = as_library(library)
        self._by_id = {m.id: m for m in self.marks}
        self._valid: dict[tuple[str, str], tuple[int, ...]] = {}
        for t in self.library.values():
            for s in t.slots.values():
                if s.type == "mark":
                    self._valid[(t.primitive, s.name)] = tuple(m.id for m in self.marks if _fits(m, s))

    # --- what is valid ----------------------------------------------------------------------------
    @property
    def primitives(self) -> tuple[str, ...]:
        return tuple(self.library)

    @property
    def mark_ids(self) -> tuple[int, ...]:
        return tuple(self._by_id)

    def valid_marks(self, primitive: str, slot: str) -> tuple[int, ...]:
        """Mark ids that may fill ``slot`` of ``primitive`` in this scene."""
        key = (primitive, slot)
        if key not in self._valid:
            raise SemkinError(f"{primitive}.{slot} is not a mark slot; mark slots: "
                              f"{choices(f'{p}.{s}' for p, s in self._valid)}")
        return self._valid[key]

    def usable(self, primitive: str) -> bool:
        """Whether every mark slot of ``primitive`` has at least one fitting mark in the scene."""
        t = self.library[primitive]
        return all(self._valid[(primitive, s.name)] for s in t.slots.values() if s.type == "mark")

    # --- JSON Schema ------------------------------------------------------------------------------
    def json_schema(self, mark_value: Mapping[str, Any] | None = None) -> dict[str, Any]:
        """JSON Schema of an instance. ``mark_value`` replaces the enum of mark ids (the no-marks mode
        asks for points instead); primitives whose mark slots no mark fits are left out."""
        step_schemas = []
        for t in self.library.values():
            if mark_value is None and not self.usable(t.primitive):
                continue
            props: dict[str, Any] = {"primitive": {"type": "string", "enum": [t.primitive]}}
            for s in t.slots.values():
                props[s.name] = self._slot_schema(t.primitive, s, mark_value)
            step_schemas.append({"type": "object", "title": t.primitive, "description": t.description,
                                 "properties": props, "required": ["primitive", *t.slots],
                                 "additionalProperties": False})
        # An empty library (or a scene no primitive fits) still gets a valid strict schema: no steps.
        item: dict[str, Any] = {"anyOf": step_schemas} if step_schemas else \
            {"type": "object", "properties": {}, "required": [], "additionalProperties": False}
        steps: dict[str, Any] = {"type": "array", "items": item,
                                 "maxItems": self.limits.max_steps if step_schemas else 0}
        if mark_value is not None:
            candidates: dict[str, Any] = {"type": "array", "items": dict(mark_value)}
        elif self.mark_ids:
            candidates = {"type": "array", "items": {"type": "integer", "enum": list(self.mark_ids)}}
        else:
            candidates = {"type": "array", "items": {"type": "integer"}, "maxItems": 0}
        candidates["maxItems"] = min(candidates.get("maxItems", self.limits.max_candidates), self.limits.max_candidates)
        candidates["description"] = "for clarify: the marks the command could mean; else empty"
        # OpenAI's strict mode (semkin.semantics.strict): every property required, an optional one nullable.
        return {
            "title": "TaskInstance",
            "type": "object",
            "properties": {
                "reasoning": {"type": "string", "description": "which marks the command refers to and why; then the primitives"},
                "status": {"type": "string", "enum": list(STATUSES)},
                "reason": {"type": ["string", "null"], "description": "unless ok: what is ambiguous or impossible; "
                                                                        "null (or empty) when ok"},
                "candidates": candidates,
                "steps": steps,
            },
            "required": list(TOP_KEYS),
            "additionalProperties": False,
        }

    def json_schema_text(self) -> str:
        return json.dumps(self.json_schema(), indent=2)

    def _slot_schema(self, primitive: str, s: Slot, mark_value: Mapping[str, Any] | None) -> dict[str, Any]:
        if s.type == "mark":
            if mark_value is not None:
                return {**mark_value, "description": f"{s.doc} (a {' | '.join(s.shapes)})"}
            return {"type": "integer", "enum": list(self._valid[(primitive, s.name)]), "description": s.doc}
        if s.type == "enum":
            return {"type": "string", "enum": list(s.values), "description": s.doc}
        if s.type == "position":
            return {"type": "string", "description": f"{s.doc}: {FORMS}"}
        out: dict[str, Any] = {"type": "number", "description": s.doc + (f" ({s.unit})" if s.unit else "")}
        if s.min is not None:
            out["minimum"] = s.min
        if s.max is not None:
            out["maximum"] = s.max
        return out

    # --- validation -------------------------------------------------------------------------------
    def validate(self, data: Any) -> TaskInstance:
        """Check ``data`` (an instance, a dict, or JSON/YAML text, also in code fences) against the
        scene; return the instance or raise :class:`InstanceValidationError` listing every issue."""
        if isinstance(data, TaskInstance):
            data = data.model_dump()
        elif isinstance(data, str | bytes):
            try:
                if isinstance(data, bytes):
                    if len(data) > self.limits.max_answer_bytes:
                        raise SemkinError(f"the answer is {len(data)} bytes, more than the limit of "
                                          f"{self.limits.max_answer_bytes} bytes")
                    data = data.decode("utf-8")
                data = extract_payload(data, max_bytes=self.limits.max_answer_bytes)
            except (SemkinError, UnicodeDecodeError) as e:
                raise InstanceValidationError([Issue(str(e)[:500])], payload=data) from None
        issues = self.issues(data)
        if issues:
            raise InstanceValidationError(issues, payload=data)
        try:
            inst = TaskInstance.model_validate(_normalised(data, self.library))
        except ValidationError as e:  # cannot happen after issues() passed; kept as a guard
            raise InstanceValidationError([Issue(str(err["msg"])[:300]) for err in e.errors()], payload=data) from None
        contradictions = self.contradictions(inst.steps)
        if contradictions:
            raise InstanceValidationError(contradictions, payload=data)
        return inst

    def contradictions(self, steps: Sequence[Step]) -> list[Issue]:
        """Steps that contradict themselves or the scene, found by applying them in order to the
        symbolic world of the marks: pick and place on one mark, placing an object on something that
        rests on it, a peg into a hole already filled (by the scene or an earlier step), ..."""
        from semkin.library import SymbolicError, SymbolicWorld

        world = SymbolicWorld.from_marks(self.marks)
        for o, under in _stacked(self.marks):  # what the scene tells rests on what
            if world.support.get(o) is None:
                world.support[o] = under
        for i, st in enumerate(steps, start=1):
            if st.primitive not in self.library:  # a primitive of another library: nothing to check
                continue
            try:
                world.apply_step(i, st, self.library)
            except SymbolicError as e:
                msg = str(e)
                head = f"step {i} ({st}): "
                return [Issue(msg[len(head):] if msg.startswith(head) else msg, step=i, primitive=st.primitive)]
        return []

    def issues(self, data: Any) -> list[Issue]:
        """Every problem of ``data`` against this schema (empty when valid)."""
        lim = self.limits
        if not isinstance(data, dict):
            return [Issue(f"an instance is a mapping with keys {choices(TOP_KEYS)}, got {type(data).__name__} {_short(data)}")]
        out: list[Issue] = []
        for k in data:
            if k not in TOP_KEYS:
                out.append(Issue(f"unknown key {_short(k)}; keys: {choices(TOP_KEYS)}", slot=_key(k), value=k,
                                 valid=TOP_KEYS))
        status = data.get("status", "ok")
        if not isinstance(status, str) or status not in STATUSES:
            out.append(Issue(f"status {_short(status)} is not one of {choices(STATUSES)}", slot="status", value=status,
                             valid=STATUSES))
            status = None
        for k in ("reason", "reasoning"):
            if k in data and data[k] is not None and not isinstance(data[k], str):
                out.append(Issue(f"{k} must be a string, got {_short(data[k])}", slot=k, value=data[k]))
            elif isinstance(data.get(k), str) and len(data[k]) > lim.max_text_chars:
                out.append(Issue(f"{k} has {len(data[k])} characters, more than the limit of {lim.max_text_chars}",
                                 slot=k))
        cands = data.get("candidates", []) or []
        if not isinstance(cands, list):
            out.append(Issue(f"candidates must be a list of mark ids, got {_short(cands)}", slot="candidates", value=cands))
        elif len(cands) > lim.max_candidates:
            out.append(Issue(f"{len(cands)} candidates, more than the limit of {lim.max_candidates}", slot="candidates"))
        else:
            for c in cands:
                if _as_int(c) not in self._by_id:
                    out.append(Issue(f"candidate {_short(c)} is not a mark id in the scene; marks: {choices(self.mark_ids)}",
                                     slot="candidates", value=c, valid=self.mark_ids))
        steps = data.get("steps", [])
        if steps is None:
            steps = []
        if not isinstance(steps, list):
            out.append(Issue(f"steps must be a list, got {_short(steps)}", slot="steps", value=steps))
            steps = []
        if len(steps) > lim.max_steps:
            out.append(Issue(f"{len(steps)} steps, more than the limit of {lim.max_steps} per instance", slot="steps"))
            return out
        if status == "ok" and not steps:
            out.append(Issue("status 'ok' needs at least one step", slot="steps"))
        if status in ("clarify", "infeasible"):
            if not str(data.get("reason", "") or "").strip():
                out.append(Issue(f"status {status!r} needs a reason (what is ambiguous or impossible)", slot="reason"))
            if steps:
                out.append(Issue(f"status {status!r} must have no steps, got {len(steps)}", slot="steps"))
        for i, step in enumerate(steps, start=1):
            out.extend(self._step_issues(i, step))
        return out

    def _step_issues(self, i: int, step: Any) -> list[Issue]:
        if not isinstance(step, dict):
            return [Issue(f"a step is a mapping {{primitive: ..., <slot>: ...}}, got {_short(step)}", step=i)]
        prim = step.get("primitive")
        if prim is None:
            return [Issue(f"missing 'primitive'; primitives: {choices(self.primitives)}", step=i, slot="primitive",
                          valid=self.primitives)]
        if not isinstance(prim, str) or prim not in self.library:
            return [Issue(f"unknown primitive {_short(prim)}; primitives: {choices(self.primitives)}", step=i,
                          slot="primitive", value=prim, valid=self.primitives)]
        t = self.library[prim]
        out: list[Issue] = []
        given = _given_slots(step)
        for k in given:
            if not isinstance(k, str) or k not in t.slots:
                out.append(Issue(f"unknown slot {_short(k)}; slots of {prim}: {choices(t.slots) or 'none'}", step=i,
                                 primitive=prim, slot=_key(k), value=given[k], valid=tuple(t.slots)))
        for s in t.slots.values():
            if s.name not in given:
                out.append(Issue(f"missing slot; valid values: {self._valid_text(prim, s)}", step=i, primitive=prim,
                                 slot=s.name, valid=self._valid_values(prim, s)))
                continue
            out.extend(self._slot_issues(i, prim, s, given[s.name]))
        return out

    def _slot_issues(self, i: int, prim: str, s: Slot, v: Any) -> list[Issue]:
        def issue(msg: str) -> list[Issue]:
            return [Issue(msg, step=i, primitive=prim, slot=s.name, value=v, valid=self._valid_values(prim, s))]

        if s.type == "mark":
            mid = _as_int(v)
            valid = self._valid[(prim, s.name)]
            if mid is None:
                return issue(f"{_short(v)} is not a mark id; valid: {self._valid_text(prim, s)}")
            if mid in valid:
                return []
            if mid not in self._by_id:
                return issue(f"mark {mid} is not in the scene; valid: {self._valid_text(prim, s)}")
            m = self._by_id[mid]
            what = "a filled hole" if m.shape == "hole" and m.filled else f"a {m.shape}"
            return issue(f"mark {mid} is {what}; {s.name} takes {' | '.join(s.shapes)}"
                         f"{' (empty holes only)' if 'hole' in s.shapes else ''}; valid: {self._valid_text(prim, s)}")
        if s.type == "enum":
            if isinstance(v, str) and v in s.values:
                return []
            return issue(f"{_short(v)} is not one of {choices(s.values)}")
        if s.type == "position":
            try:
                why = check_position(parse_position(v), frozenset(self._by_id))
            except ConfigError as e:
                return issue(str(e))
            return [] if why is None else issue(why)
        x = _as_float(v)
        if x is None:
            what = "not a finite number" if isinstance(v, int | float) and not isinstance(v, bool) else "not a number"
            return issue(f"{_short(v)} is {what} ({s.unit or 'SI units'}); valid: {self._valid_text(prim, s)}")
        if (s.min is not None and x < s.min) or (s.max is not None and x > s.max):
            return issue(f"{x:g} {s.unit} is out of range {_range(s)}")
        return []

    def _valid_values(self, prim: str, s: Slot) -> tuple[Any, ...]:
        if s.type == "mark":
            return self._valid[(prim, s.name)]
        if s.type == "enum":
            return s.values
        if s.type == "position":
            return tuple(NAMED_LOCATIONS)
        return tuple(v for v in (s.min, s.max) if v is not None)

    def _valid_text(self, prim: str, s: Slot) -> str:
        if s.type == "mark":
            ids = self._valid[(prim, s.name)]
            if not ids:
                return f"none (no {' | '.join(s.shapes)} in the scene)"
            return ", ".join(f"{m} ({self._by_id[m].color} {self._by_id[m].shape})" for m in ids)
        if s.type == "enum":
            return choices(s.values)
        if s.type == "position":
            return FORMS
        return f"a number in {_range(s)}"

    def describe(self, ids: Iterable[int]) -> str:
        return ", ".join(f"{i} ({self._by_id[i].color} {self._by_id[i].shape})" for i in ids if i in self._by_id)


#: An object rests on another when its centre is over that object's footprint and its bottom is
#: within this of that object's top (containers: anywhere between its floor and its rim).
_STACK_GAP_M = 0.015


def _stacked(marks: Sequence[Mark]) -> list[tuple[int, int]]:
    """(object, the mark it rests on or in) for each object the perceived geometry puts on another."""
    out: list[tuple[int, int]] = []
    for o in marks:
        if o.shape in ("hole", "board"):
            continue
        ox, oy, otop = (float(v) for v in o.position)
        obottom = otop - o.extents_m[2]
        if obottom < 0.005:  # on the table
            continue
        best: tuple[float, int] | None = None
        for s in marks:
            if s.id == o.id or s.shape in ("hole", "board"):
                continue
            sx, sy, stop = (float(v) for v in s.position)
            reach = min(s.extents_m[0], s.extents_m[1]) / 2
            if (ox - sx) ** 2 + (oy - sy) ** 2 > reach ** 2:
                continue
            low = stop - s.extents_m[2] if s.shape in ("bowl", "tray") else stop - _STACK_GAP_M
            if low <= obottom <= stop + _STACK_GAP_M and (best is None or stop > best[0]):
                best = (stop, s.id)
        if best is not None:
            out.append((o.id, best[1]))
    return out


def _range(s: Slot) -> str:
    lo = "-inf" if s.min is None else f"{s.min:g}"
    hi = "inf" if s.max is None else f"{s.max:g}"
    return f"[{lo}, {hi}] {s.unit}".strip()


def _fits(m: Mark, s: Slot) -> bool:
    if m.shape not in s.shapes:
        return False
    # A hole is a place target only while it is empty.
    return not (m.shape == "hole" and m.filled)


def _given_slots(step: dict[str, Any]) -> dict[str, Any]:
    """Slots of a step in the flat form ({primitive, <slot>: ...}) or nested ({primitive, slots: {...}})."""
    nested = step.get("slots")
    if isinstance(nested, dict) and set(step) <= {"primitive", "slots"}:
        return nested
    return {k: v for k, v in step.items() if k != "primitive"}


def _as_int(v: Any) -> int | None:
    """``v`` if it is an integer (JSON/YAML ``int``), else None. No coercion: ``True``, ``2.0``, ``"7"``,
    ``" 7"``, ``"#2"``, ``"²"`` and ``"７"`` are not mark ids."""
    return v if type(v) is int else None


#: Numbers beyond this magnitude are refused before float() (10**400 overflows a float).
_MAX_MAGNITUDE = 1e300


def _as_float(v: Any) -> float | None:
    """``v`` as a float if it is a finite ``int`` or ``float`` (not ``bool``, not a string), else None."""
    if type(v) is int:
        return float(v) if abs(v) <= _MAX_MAGNITUDE else None
    if type(v) is float:
        return v if math.isfinite(v) else None
    return None


def _short(v: Any, n: int = 60) -> str:
    return short_repr(v, n)


def _key(k: Any) -> str:
    """A key for ``Issue.slot``: itself when a short string, else its bounded repr."""
    return k if isinstance(k, str) and len(k) <= 40 else short_repr(k, 40)


def _normalised(data: dict[str, Any], library: Mapping[str, Primitive]) -> dict[str, Any]:
    """Coerce checked values to their slot types (mark ids to int, numbers to float)."""
    out = {k: data[k] for k in TOP_KEYS if k in data and data[k] is not None}
    out["candidates"] = [_as_int(c) for c in data.get("candidates", []) or []]
    steps = []
    for st in data.get("steps", []) or []:
        t = library[st["primitive"]]
        given = _given_slots(st)
        slots: dict[str, Any] = {}
        for s in t.slots.values():
            v = given[s.name]
            slots[s.name] = _as_int(v) if s.type == "mark" else (_as_float(v) if s.type == "number" else v)
        steps.append({"primitive": t.primitive, "slots": slots})
    out["steps"] = steps
    return out
