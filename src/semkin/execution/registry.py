"""The backends by ``type`` name (``semkin run --backend NAME``). Each factory imports its
implementation when called, so a real robot's driver stays an optional dependency."""

from __future__ import annotations

from typing import Any

from semkin.core.registry import Registry
from semkin.execution.base import Backend
from semkin.execution.config import SimBackendConfig

BACKENDS: Registry[Backend] = Registry("backend")


def _sim(config: SimBackendConfig, *, world: Any) -> Backend:
    from semkin.execution.sim import SimBackend

    return SimBackend(world, config)


BACKENDS.register("sim", _sim, SimBackendConfig, "the embedded MuJoCo workcell, built from the scene file")

__all__ = ["BACKENDS"]
