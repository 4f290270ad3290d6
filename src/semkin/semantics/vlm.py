"""The VLM router (``--router openai``): any OpenAI-compatible chat-completions server.

vLLM (Molmo, Qwen-VL), llama.cpp's server and Ollama's ``/v1`` all speak ``POST {base_url}/chat/completions``;
``api="ollama"`` uses Ollama's native ``POST {base_url}/api/chat`` instead (its ``format`` field takes
the JSON schema). The Set-of-Mark image goes as a PNG data URL with the prompt and the scene facts;
the answer is decoded under the scene's JSON schema where the server supports it, then parsed
(JSON or YAML, also in code fences) and validated again. A validation error goes back to the model
(at most ``max_reasks`` times); 429, 5xx, timeouts and connection errors are retried with
exponential backoff (at most ``max_retries`` per request); a total ``deadline_s`` bounds the whole
call, so it never hangs. When it gives up, :class:`VLMRouterError` carries every attempt and its raw
output, as instructor does.

Hostile servers are bounded too: an answer over ``limits.max_answer_bytes`` is refused unparsed (and
re-asked), the invalid answer sent back with a re-ask is cut to ``limits.reask_answer_chars``, a
response body is read up to a byte limit only, and the API key is redacted from every attempt, error
message and log line (a server that echoes it in an error body does not get it into a report).

``marks=False`` is the ablation without Set-of-Mark: the plain image is sent, the model answers with
points ``[x, y]`` instead of mark ids, and each point is mapped to the mark under it.
"""

from __future__ import annotations

import base64
import json
import logging
import math
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import cv2
import httpx
import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError
from semkin.core.safe_yaml import short_repr
from semkin.core.secrets import configured_secrets, redact
from semkin.perception.facts import facts_markdown
from semkin.perception.types import Mark, PerceivedScene
from semkin.semantics.config import VLMConfig
from semkin.semantics.instance import TaskInstance
from semkin.semantics.parsing import PayloadError, extract_payload
from semkin.semantics.prompts import library_text, load_prompt
from semkin.semantics.router import RouterError
from semkin.semantics.schema import InstanceSchema, InstanceValidationError, Issue, _given_slots

log = logging.getLogger(__name__)

RETRY_STATUS = frozenset({408, 425, 429, 500, 502, 503, 504})
REASK = ("Your answer is not a valid task instance for this scene:\n{error}\n"
         "Answer again with only the corrected JSON object.")
POINT_SCHEMA: dict[str, Any] = {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}


@dataclass(frozen=True)
class Attempt:
    """One request or one answer: ``kind`` ok | invalid | http | timeout | transport | deadline."""

    ask: int
    kind: str
    seconds: float
    raw: str = ""
    error: str = ""
    status_code: int | None = None

    def __str__(self) -> str:
        code = f" HTTP {self.status_code}" if self.status_code else ""
        raw = self.raw if len(self.raw) <= 400 else self.raw[:400] + f"... ({len(self.raw)} chars)"
        return (f"ask {self.ask} {self.kind}{code} after {self.seconds:.2f}s: {self.error}"
                + (f"\n    raw output: {raw!r}" if raw else ""))


class VLMRouterError(RouterError):
    """The model never gave a valid instance (or the server never answered). ``attempts`` has them all."""

    def __init__(self, message: str, attempts: Sequence[Attempt], secrets: Sequence[str] = ()) -> None:
        self.attempts = tuple(_redacted(a, secrets) for a in attempts)
        lines = "\n".join(f"  {i + 1}. {a}" for i, a in enumerate(self.attempts))
        super().__init__(redact(f"{message}; {len(self.attempts)} attempts:\n{lines}", secrets))


def _redacted(a: Attempt, secrets: Sequence[str]) -> Attempt:
    return replace(a, raw=redact(a.raw, secrets), error=redact(a.error, secrets))


def _cut(text: str, n: int) -> str:
    return text if len(text) <= n else text[:n] + f"\n[... {len(text) - n} more characters cut]"


class VLMRouter:
    """A :class:`~semkin.semantics.router.Router` backed by a vision-language model server."""

    name = "openai"

    def __init__(self, config: VLMConfig | None = None, transport: httpx.BaseTransport | None = None) -> None:
        self.config = config or VLMConfig()
        c = self.config
        self.prompt = load_prompt(c.prompt or ("grounding" if c.marks else "grounding_points"))
        self._client = httpx.Client(transport=transport, follow_redirects=False)
        self.last_attempts: tuple[Attempt, ...] = ()
        self._secrets: tuple[str, ...] = ()

    def close(self) -> None:
        self._client.close()

    def __enter__(self) -> VLMRouter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- the seam -----------------------------------------------------------------------------
    def route(self, command: str, scene: PerceivedScene) -> TaskInstance:
        c = self.config
        schema = InstanceSchema(scene, limits=c.limits)
        json_schema = schema.json_schema(None if c.marks else POINT_SCHEMA)
        messages = self.messages(command, scene, schema)
        attempts: list[Attempt] = []
        deadline = time.monotonic() + c.deadline_s
        secrets = self._secrets = configured_secrets([c.api_key()])
        try:
            for ask in range(1, c.max_reasks + 2):
                t0 = time.monotonic()
                raw = self._complete(messages, json_schema, attempts, ask, deadline)
                try:
                    if time.monotonic() > deadline:
                        attempts.append(Attempt(ask, "deadline", 0.0, error=f"deadline of {c.deadline_s:g}s passed"))
                        raise VLMRouterError(f"no valid answer within the deadline of {c.deadline_s:g}s", attempts,
                                             secrets)
                    data = extract_payload(raw, max_bytes=c.limits.max_answer_bytes)
                    if c.marks and scene.label_style != "numbers":
                        data = labels_to_ids(data, scene, schema)
                    if not c.marks:
                        data = points_to_marks(data, scene, schema, self._point_scale(scene), c.point_snap_px)
                    inst = schema.validate(data)
                except (PayloadError, InstanceValidationError) as e:
                    err = str(e)
                    attempts.append(Attempt(ask, "invalid", time.monotonic() - t0, raw=_cut(raw, 4 * c.limits.max_answer_bytes),
                                            error=_cut(err, c.limits.reask_error_chars)))
                    log.info("VLM answer %d invalid: %s", ask, redact(_cut(err, 2000), secrets))
                    messages = [*messages, {"role": "assistant", "content": _cut(raw, c.limits.reask_answer_chars)},
                                {"role": "user", "content": REASK.format(error=_cut(err, c.limits.reask_error_chars))}]
                    continue
                attempts.append(Attempt(ask, "ok", time.monotonic() - t0, raw=raw))
                # The model's own words go into reports: a key it repeats must not.
                return inst.model_copy(update={"reasoning": redact(inst.reasoning, secrets),
                                               "reason": redact(inst.reason, secrets)})
            raise VLMRouterError(f"no valid task instance after {c.max_reasks + 1} answers from {c.model!r}", attempts,
                                 secrets)
        finally:
            self.last_attempts = tuple(_redacted(a, secrets) for a in attempts)

    # --- messages -----------------------------------------------------------------------------
    def messages(self, command: str, scene: PerceivedScene, schema: InstanceSchema) -> list[dict[str, Any]]:
        c = self.config
        h, w = scene.som_image.shape[:2]
        system, user = self.prompt.render(
            library=library_text(schema.library), facts=facts_markdown(scene), command=command.strip(), width=w, height=h,
            units="pixels" if c.point_units == "px" else "thousandths of the image width and height (0..1000)")
        if c.marks and scene.label_style != "numbers":
            user += ("The image labels marks with letters: "
                     + ", ".join(f"{scene.label(m.id)} = mark {m.id}" for m in scene.marks)
                     + ". Answer with mark numbers (labels are accepted too).\n")
        png = png_base64(scene.som_image if c.marks else scene.observation.rgb)
        if c.api == "ollama":
            return [{"role": "system", "content": system}, {"role": "user", "content": user, "images": [png]}]
        return [{"role": "system", "content": system},
                {"role": "user", "content": [{"type": "text", "text": user},
                                             {"type": "image_url", "image_url": {"url": f"data:image/png;base64,{png}"}}]}]

    def _body(self, messages: list[dict[str, Any]], json_schema: dict[str, Any]) -> tuple[str, dict[str, Any]]:
        c = self.config
        base = c.base_url.rstrip("/")
        if c.api == "ollama":
            body: dict[str, Any] = {"model": c.model, "messages": messages, "stream": False,
                                    "options": {"temperature": c.temperature, "num_predict": c.max_tokens}}
            if c.structured == "json_schema":
                body["format"] = json_schema
            elif c.structured == "json_object":
                body["format"] = "json"
            return base + "/api/chat", body
        body = {"model": c.model, "messages": messages, "temperature": c.temperature, "max_tokens": c.max_tokens}
        if c.structured == "json_schema":
            body["response_format"] = {"type": "json_schema",
                                       "json_schema": {"name": "task_instance", "schema": json_schema, "strict": True}}
        elif c.structured == "json_object":
            body["response_format"] = {"type": "json_object"}
        return base + "/chat/completions", body

    def _headers(self) -> dict[str, str]:
        h = {"Content-Type": "application/json", "Accept": "application/json"}
        key = os.environ.get(self.config.api_key_env) if self.config.api_key_env else None
        if key:
            h["Authorization"] = f"Bearer {key}"
        return h

    # --- transport ----------------------------------------------------------------------------
    def _complete(self, messages: list[dict[str, Any]], json_schema: dict[str, Any], attempts: list[Attempt], ask: int,
                  deadline: float) -> str:
        """The model's text for ``messages``, retrying what is worth retrying. Raises VLMRouterError."""
        c = self.config
        url, body = self._body(messages, json_schema)
        payload = json.dumps(body).encode()
        for retry in range(c.max_retries + 1):
            left = deadline - time.monotonic()
            if left <= 0:
                attempts.append(Attempt(ask, "deadline", 0.0, error=f"deadline of {c.deadline_s:g}s passed"))
                raise VLMRouterError(f"{url}: no answer within the deadline of {c.deadline_s:g}s", attempts, self._secrets)
            t0 = time.monotonic()
            timeout = httpx.Timeout(connect=min(c.connect_timeout_s, left), read=min(c.read_timeout_s, left),
                                    write=min(c.read_timeout_s, left), pool=min(c.connect_timeout_s, left))
            retry_after: float | None = None
            try:
                status, text, retry_after = self._post(url, payload, timeout, deadline)
            except httpx.TimeoutException as e:
                attempts.append(Attempt(ask, "timeout", time.monotonic() - t0, error=f"{type(e).__name__}: {e}"))
            except httpx.TransportError as e:
                attempts.append(Attempt(ask, "transport", time.monotonic() - t0, error=f"{type(e).__name__}: {e}"))
            else:
                if status < 400:
                    return self._content(text, url, attempts, ask, time.monotonic() - t0)
                attempts.append(Attempt(ask, "http", time.monotonic() - t0, raw=text, status_code=status,
                                        error=f"{url} answered {status}"))
                if status not in RETRY_STATUS:
                    raise VLMRouterError(f"{url} answered HTTP {status} (not retried)", attempts, self._secrets)
            # Exponential backoff; a server's Retry-After is honoured up to backoff_max_s.
            delay = min(max(c.backoff_s * 2 ** retry, retry_after or 0.0), c.backoff_max_s)
            if retry < c.max_retries:
                log.info("VLM request failed (%s); retrying in %.2fs", attempts[-1].kind, delay)
                time.sleep(max(0.0, min(delay, deadline - time.monotonic())))
        raise VLMRouterError(f"{url}: no answer after {c.max_retries + 1} tries", attempts, self._secrets)

    def _post(self, url: str, payload: bytes, timeout: httpx.Timeout, deadline: float) -> tuple[int, str, float | None]:
        # Streamed so that a server trickling bytes cannot outlast the deadline.
        with self._client.stream("POST", url, content=payload, headers=self._headers(), timeout=timeout) as r:
            chunks, size, cap = [], 0, self.config.max_response_bytes
            for chunk in r.iter_bytes():
                chunks.append(chunk)
                size += len(chunk)
                if time.monotonic() > deadline:
                    raise httpx.ReadTimeout("deadline passed while reading the answer")
                if size > cap:  # the rest is not read: the cut text fails validation and is re-asked
                    log.info("VLM response over %d bytes; the rest is not read", cap)
                    break
            ra = r.headers.get("retry-after")
            try:
                retry_after = float(ra) if ra is not None else None
            except ValueError:
                retry_after = None
            return r.status_code, b"".join(chunks).decode("utf-8", "replace"), retry_after

    def _content(self, text: str, url: str, attempts: list[Attempt], ask: int, seconds: float) -> str:
        """The assistant's text from a chat response (OpenAI or Ollama shape); an odd response is
        returned whole, so that it fails validation and is re-asked."""
        try:
            resp = json.loads(text)
        except json.JSONDecodeError:
            return text
        if not isinstance(resp, dict):
            return text
        if self.config.api == "ollama":
            msg = resp.get("message") or {}
        else:
            choices = resp.get("choices") or [{}]
            msg = (choices[0] or {}).get("message") or {}
        content = msg.get("content")
        if isinstance(content, list):  # content parts
            content = "".join(p.get("text", "") for p in content if isinstance(p, dict))
        if not content:
            # Some servers put structured output in tool calls or reasoning fields.
            content = msg.get("reasoning_content") or ""
            calls = msg.get("tool_calls") or []
            if calls and isinstance(calls[0], dict):
                content = (calls[0].get("function") or {}).get("arguments") or content
        return content if isinstance(content, str) and content else text

    def _point_scale(self, scene: PerceivedScene) -> tuple[float, float]:
        if self.config.point_units == "px":
            return (1.0, 1.0)
        h, w = scene.som_image.shape[:2]
        return (w / 1000.0, h / 1000.0)


def png_base64(image: NDArray[np.uint8]) -> str:
    """An RGB image as base64 PNG."""
    if image.ndim != 3 or image.shape[2] != 3:
        raise ConfigError(f"expected an RGB image (H, W, 3), got shape {image.shape}")
    ok, buf = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover
        raise ConfigError("PNG encoding failed")
    return base64.b64encode(buf.tobytes()).decode("ascii")


def labels_to_ids(data: dict[str, Any], scene: PerceivedScene, schema: InstanceSchema) -> dict[str, Any]:
    """Letter labels ("C", "AA") in mark slots and candidates -> mark ids (numbers pass through)."""
    by_label = {scene.label(m.id).upper(): m.id for m in scene.marks}

    def conv(v: Any) -> Any:
        return by_label.get(v.strip().upper(), v) if isinstance(v, str) else v

    out = dict(data)
    steps = []
    for st in _list(data.get("steps")):
        if isinstance(st, dict) and isinstance(st.get("primitive"), str) and st["primitive"] in schema.library:
            t = schema.library[st["primitive"]]
            given = dict(_given_slots(st))
            for sl in t.slots.values():
                if sl.type == "mark" and sl.name in given:
                    given[sl.name] = conv(given[sl.name])
            st = {"primitive": t.primitive, **given}
        steps.append(st)
    if isinstance(data.get("steps"), list):
        out["steps"] = steps
    if isinstance(data.get("candidates"), list):
        out["candidates"] = [conv(c) for c in data["candidates"]]
    return out


# --- the no-marks ablation: points -> marks --------------------------------------------------------
def mark_at(scene: PerceivedScene, xy_px: tuple[float, float], ids: Sequence[int] | None = None,
            snap_px: float = 12.0) -> Mark | None:
    """The mark under pixel ``xy_px`` (the smallest if several: a hole over its board), among ``ids``;
    failing that, the nearest one within ``snap_px``."""
    x, y = int(round(xy_px[0])), int(round(xy_px[1]))
    cands = [m for m in scene.marks if ids is None or m.id in ids]
    h, w = scene.som_image.shape[:2]
    if 0 <= x < w and 0 <= y < h:
        under = [m for m in cands if m.mask[y, x]]
        if under:
            return min(under, key=lambda m: int(m.mask.sum()))
    best, best_d = None, snap_px
    for m in cands:
        x0, y0, x1, y1 = m.box_xyxy
        if x < x0 - snap_px or x > x1 + snap_px or y < y0 - snap_px or y > y1 + snap_px:
            continue
        ys, xs = np.nonzero(m.mask[max(0, y0):y1 + 1, max(0, x0):x1 + 1])
        if len(xs) == 0:
            continue
        d = float(np.sqrt(((xs + max(0, x0) - x) ** 2 + (ys + max(0, y0) - y) ** 2).min()))
        if d <= best_d:
            best, best_d = m, d
    return best


def _list(v: Any) -> list[Any]:
    """``v`` if it is a list, else empty: a value of another shape is left for validation to name."""
    return v if isinstance(v, list) else []


def _point(v: Any) -> tuple[float, float] | None:
    if isinstance(v, dict) and "x" in v and "y" in v:
        v = [v["x"], v["y"]]
    if isinstance(v, list | tuple) and len(v) == 2:
        # Numbers only (no bools, no strings), finite and of a plausible size: 1e400 or NaN is no pixel.
        if all(type(c) in (int, float) and math.isfinite(c) and abs(c) < 1e6 for c in v):
            return float(v[0]), float(v[1])
        return None
    return None


def points_to_marks(data: dict[str, Any], scene: PerceivedScene, schema: InstanceSchema,
                    scale: tuple[float, float] = (1.0, 1.0), snap_px: float = 12.0) -> dict[str, Any]:
    """Replace every point in mark slots (and candidates) by the id of the mark under it that fits
    the slot. Raises InstanceValidationError, naming the step, slot and point, when none is there."""
    issues: list[Issue] = []
    out = dict(data)
    steps = []
    for i, st in enumerate(_list(data.get("steps")), start=1):
        if not isinstance(st, dict) or not isinstance(st.get("primitive"), str) or st["primitive"] not in schema.library:
            steps.append(st)
            continue
        t = schema.library[st["primitive"]]
        given = dict(_given_slots(st))
        for s in t.slots.values():
            if s.type != "mark" or s.name not in given:
                continue
            p = _point(given[s.name])
            if p is None:
                issues.append(Issue(f"{short_repr(given[s.name])} is not a point [x, y] of finite numbers", step=i, primitive=t.primitive,
                                    slot=s.name, value=given[s.name]))
                continue
            px = (p[0] * scale[0], p[1] * scale[1])
            m = mark_at(scene, px, schema.valid_marks(t.primitive, s.name), snap_px)
            if m is None:
                other = mark_at(scene, px, None, snap_px)
                what = f"on {other.color} {other.shape}, which {s.name} cannot take" if other else "on no object"
                issues.append(Issue(f"point {list(p)} is {what}; {s.name} takes a {' | '.join(s.shapes)}",
                                    step=i, primitive=t.primitive, slot=s.name, value=list(p)))
                continue
            given[s.name] = m.id
        steps.append({"primitive": t.primitive, **given})
    if isinstance(data.get("steps"), list):
        out["steps"] = steps
    cands = []
    for c in _list(data.get("candidates")):
        p = _point(c)
        m = mark_at(scene, (p[0] * scale[0], p[1] * scale[1]), None, snap_px) if p else None
        if m is None:
            issues.append(Issue(f"candidate {short_repr(c)} is not a point on an object", slot="candidates", value=c))
        else:
            cands.append(m.id)
    if isinstance(data.get("candidates"), list):
        out["candidates"] = cands
    if issues:
        raise InstanceValidationError(issues, payload=data)
    return out
