"""OpenAI's strict structured-output rules, checked on a JSON Schema before it is sent.

A schema sent as ``response_format: {type: json_schema, json_schema: {strict: true, schema: ...}}``
must use the subset of JSON Schema that OpenAI's Structured Outputs guide ("Supported schemas")
allows; a server rejects anything else with HTTP 400 before a token is decoded. The rules checked
here, structurally (:func:`strict_issues` lists every breach with its JSON pointer):

- the root is an object (not ``anyOf``);
- every object lists ``additionalProperties: false`` and names every one of its properties in
  ``required`` (an optional field is required and nullable: ``"type": ["string", "null"]``);
- only supported keywords: ``type`` (string, number, integer, boolean, object, array, null, or a
  list of them), ``properties``, ``required``, ``additionalProperties``, ``items``, ``anyOf``,
  ``enum``, ``const``, ``$defs``, ``$ref``, ``description``, ``title``; strings ``pattern``,
  ``format``; numbers ``minimum``, ``maximum``, ``exclusiveMinimum``, ``exclusiveMaximum``,
  ``multipleOf``; arrays ``minItems``, ``maxItems``. Not ``oneOf``, ``allOf``, ``not``,
  ``if``/``then``/``else``, ``patternProperties``, ``default``, ``minLength``, ...;
- the documented size limits: at most ``MAX_PROPERTIES`` object properties in all, ``MAX_DEPTH``
  levels of object nesting, ``MAX_ENUM_VALUES`` enum values in all, ``MAX_STRING_CHARS`` characters
  of property names, definition names, enum and const values together;
- an ``enum`` is non-empty and its values match the declared ``type``.
"""

from __future__ import annotations

from typing import Any

TYPES = frozenset({"string", "number", "integer", "boolean", "object", "array", "null"})
COMMON = frozenset({"type", "description", "title", "enum", "const", "anyOf", "$ref", "$defs"})
BY_TYPE: dict[str, frozenset[str]] = {
    "object": frozenset({"properties", "required", "additionalProperties"}),
    "array": frozenset({"items", "minItems", "maxItems"}),
    "string": frozenset({"pattern", "format"}),
    "number": frozenset({"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "multipleOf"}),
    "integer": frozenset({"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "multipleOf"}),
    "boolean": frozenset(),
    "null": frozenset(),
}
FORMATS = frozenset({"date-time", "time", "date", "duration", "email", "hostname", "ipv4", "ipv6", "uuid"})
MAX_PROPERTIES = 5000
MAX_DEPTH = 10
MAX_ENUM_VALUES = 1000
MAX_STRING_CHARS = 120_000


def strict_issues(schema: Any) -> list[str]:
    """Every breach of the strict rules in ``schema``, each as ``"<json pointer>: <what>"`` (empty: it complies)."""
    out: list[str] = []
    totals = {"properties": 0, "enum": 0, "chars": 0}
    if not isinstance(schema, dict) or schema.get("type") != "object" or "anyOf" in schema:
        out.append("/: the root must be an object schema ({'type': 'object', ...}), not anyOf or another type")
    if isinstance(schema, dict):
        _walk(schema, "", 1, out, totals)
        for name in schema.get("$defs", {}) or {}:
            totals["chars"] += len(str(name))
    if totals["properties"] > MAX_PROPERTIES:
        out.append(f"/: {totals['properties']} object properties in all, more than {MAX_PROPERTIES}")
    if totals["enum"] > MAX_ENUM_VALUES:
        out.append(f"/: {totals['enum']} enum values in all, more than {MAX_ENUM_VALUES}")
    if totals["chars"] > MAX_STRING_CHARS:
        out.append(f"/: {totals['chars']} characters of names and enum values, more than {MAX_STRING_CHARS}")
    return out


def _types(node: dict[str, Any]) -> list[str]:
    t = node.get("type")
    return [t] if isinstance(t, str) else list(t) if isinstance(t, list) else []


def _walk(node: Any, at: str, depth: int, out: list[str], totals: dict[str, int]) -> None:
    here = at or "/"
    if not isinstance(node, dict):
        out.append(f"{here}: a schema is a mapping, got {type(node).__name__}")
        return
    types = _types(node)
    if "type" in node and (not types or any(t not in TYPES for t in types)):
        out.append(f"{here}: type {node['type']!r} is not one of {sorted(TYPES)} (or a list of them)")
    if "type" not in node and not ({"anyOf", "$ref", "enum", "const"} & set(node)):
        out.append(f"{here}: no 'type' (nor anyOf, $ref, enum or const)")
    allowed = set(COMMON).union(*(BY_TYPE.get(t, frozenset()) for t in types))
    for k in node:
        if k not in allowed:
            out.append(f"{here}: keyword {k!r} is not supported in strict mode for type {types or 'untyped'}")
    if "format" in node and node["format"] not in FORMATS:
        out.append(f"{here}: format {node['format']!r} is not one of {sorted(FORMATS)}")
    if "enum" in node:
        values = node["enum"]
        if not isinstance(values, list) or not values:
            out.append(f"{here}: enum must be a non-empty list, got {values!r}")
        else:
            totals["enum"] += len(values)
            totals["chars"] += sum(len(v) for v in values if isinstance(v, str))
            for v in values:
                if types and not any(_is(v, t) for t in types):
                    out.append(f"{here}: enum value {v!r} is not of type {types}")
    if "const" in node and isinstance(node["const"], str):
        totals["chars"] += len(node["const"])
    if "object" in types:
        if depth > MAX_DEPTH:
            out.append(f"{here}: object nesting depth {depth} is more than {MAX_DEPTH}")
        props = node.get("properties")
        if not isinstance(props, dict):
            out.append(f"{here}: an object lists its 'properties'")
            props = {}
        if node.get("additionalProperties") is not False:
            out.append(f"{here}: an object needs 'additionalProperties': false")
        required = node.get("required")
        if not isinstance(required, list) or set(required) != set(props) or len(required) != len(set(required)):
            missing = sorted(set(props) - set(required or []))
            extra = sorted(set(required or []) - set(props))
            out.append(f"{here}: 'required' must list every property exactly once (missing {missing}, unknown {extra}); "
                       "make an optional field nullable instead")
        totals["properties"] += len(props)
        for name, sub in props.items():
            totals["chars"] += len(str(name))
            _walk(sub, f"{at}/properties/{name}", depth + 1 if "object" in _types(sub) else depth, out, totals)
    if "array" in types:
        if "items" not in node:
            out.append(f"{here}: an array needs 'items'")
        else:
            items = node["items"]
            _walk(items, f"{at}/items", depth + 1 if isinstance(items, dict) and "object" in _types(items) else depth,
                  out, totals)
    if "anyOf" in node:
        branches = node["anyOf"]
        if not isinstance(branches, list) or not branches:
            out.append(f"{here}: anyOf must be a non-empty list")
        else:
            for i, b in enumerate(branches):
                _walk(b, f"{at}/anyOf/{i}", depth, out, totals)
    for name, sub in (node.get("$defs") or {}).items():
        _walk(sub, f"{at}/$defs/{name}", depth, out, totals)


def _is(v: Any, t: str) -> bool:
    if t == "null":
        return v is None
    if t == "boolean":
        return isinstance(v, bool)
    if t == "integer":
        return type(v) is int
    if t == "number":
        return type(v) in (int, float)
    if t == "string":
        return isinstance(v, str)
    return False
