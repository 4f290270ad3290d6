"""Reading a model's answer: JSON or YAML, bare or inside a Markdown code fence."""

from __future__ import annotations

import json
import re
from typing import Any

from semkin.core.errors import SemkinError
from semkin.core.safe_yaml import YAMLLoadError, load_yaml

_FENCE = re.compile(r"```[ \t]*([A-Za-z0-9_-]*)[ \t]*\n(.*?)(?:```|\Z)", re.S)


class PayloadError(SemkinError):
    """A model's output holds no JSON or YAML mapping."""


#: Default bound on an answer's size (bytes of UTF-8); see ``semantics.limits.RouterLimits``.
MAX_ANSWER_BYTES = 65_536


def extract_payload(text: str, max_bytes: int = MAX_ANSWER_BYTES) -> dict[str, Any]:
    """The first mapping found in ``text``: a fenced block (```json / ```yaml / ```), the whole text as
    JSON or YAML, or the outermost ``{...}`` span. Reasoning-model ``<think>`` blocks are skipped.
    YAML is read by the one safe loader (no aliases, bounded depth); answers over ``max_bytes`` are
    refused before any parsing."""
    if not isinstance(text, str):
        raise PayloadError(f"expected text, got {type(text).__name__}")
    size = len(text.encode("utf-8", "surrogatepass"))
    if size > max_bytes:
        raise PayloadError(f"the answer is {size} bytes, more than the limit of {max_bytes} bytes; "
                           "answer with one short JSON object")
    body = _strip_think(text).strip()
    if not body:
        raise PayloadError("the output is empty")
    tried: list[str] = []
    for m in _FENCE.finditer(body):
        got = _load(m.group(2), tried)
        if got is not None:
            return got
    # Whole text as JSON, then the outermost {...} as JSON (prose around it), then the whole as YAML.
    got = _load(body, tried, yaml_too=False)
    start, end = body.find("{"), body.rfind("}")
    if got is None and 0 <= start < end:
        got = _load(body[start:end + 1], tried, yaml_too=False)
    if got is None:
        got = _load(body, tried)
    if got is not None:
        return got
    detail = f" ({tried[-1]})" if tried else ""
    raise PayloadError(f"no JSON or YAML mapping in the output{detail}; answer with one object, e.g. "
                       '{"reasoning": "...", "status": "ok", "reason": "", "steps": [{"primitive": "home"}]}')


def _strip_think(text: str) -> str:
    """``text`` without ``<think>...</think>`` blocks (case-insensitive; an unclosed one stays). A linear
    scan: the regex ``<think>.*?</think>`` is quadratic on thousands of unclosed ``<think>``s."""
    low = text.lower()
    out: list[str] = []
    i = 0
    while True:
        j = low.find("<think>", i)
        k = low.find("</think>", j) if j >= 0 else -1
        if k < 0:
            out.append(text[i:])
            return "".join(out)
        out.append(text[i:j])
        i = k + len("</think>")


def _load(text: str, tried: list[str], yaml_too: bool = True) -> dict[str, Any] | None:
    text = text.strip()
    if not text:
        return None
    try:
        v = json.loads(text)
    except (ValueError, RecursionError) as e:  # JSONDecodeError, an int over the digit limit, deep nesting
        tried.append(f"JSON: {str(e)[:200]}")
        if not yaml_too:
            return None
        try:
            v = load_yaml(text, where="answer", max_bytes=len(text.encode("utf-8", "surrogatepass")) + 1)
        except YAMLLoadError as e2:
            tried.append(f"YAML: {str(e2)[:300]}")
            return None
    return v if isinstance(v, dict) else None
