"""Secrets (API keys) never leave the process in text: every message, report and log line that could
carry one is passed through :func:`redact`.

A secret is any value given explicitly, plus the value of every environment variable whose name ends
in one of :data:`SECRET_ENV_SUFFIXES` (``SEMKIN_VLM_API_KEY``, ``OPENAI_API_KEY``, ...). Values shorter
than :data:`MIN_SECRET_CHARS` are not treated as secrets (redacting "ok" would garble every message).
"""

from __future__ import annotations

import os
from collections.abc import Iterable

SECRET_ENV_SUFFIXES = ("API_KEY", "_TOKEN", "_SECRET")
MIN_SECRET_CHARS = 6
MASK = "[REDACTED]"


def configured_secrets(extra: Iterable[str | None] = ()) -> tuple[str, ...]:
    """The secrets to hide: ``extra`` and secret-looking environment variables, longest first."""
    found = {v for k, v in os.environ.items() if k.upper().endswith(SECRET_ENV_SUFFIXES)}
    found.update(v for v in extra if v)
    return tuple(sorted((v for v in found if len(v) >= MIN_SECRET_CHARS), key=len, reverse=True))


def redact(text: str, secrets: Iterable[str] | None = None) -> str:
    """``text`` with every secret replaced by :data:`MASK` (``secrets`` default: :func:`configured_secrets`)."""
    for s in configured_secrets() if secrets is None else secrets:
        if s and s in text:
            text = text.replace(s, MASK)
    return text
