"""One root error type; every message names the bad value, the place and the valid choices."""

from __future__ import annotations

from collections.abc import Iterable


class SemkinError(Exception):
    """Root of every error semkin raises on purpose."""


class ConfigError(SemkinError):
    """A configuration value is missing, unknown or out of range."""


class SceneError(SemkinError):
    """A scene file is malformed or physically impossible. The message names object and field."""


class FrameError(SemkinError):
    """An unknown frame was looked up."""


def choices(values: Iterable[object]) -> str:
    """Format valid choices for an error message: 'a, b, c'."""
    return ", ".join(repr(v) if isinstance(v, str) else str(v) for v in values)
