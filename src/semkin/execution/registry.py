"""The backends by ``type`` name (``semkin run --backend NAME``). Each factory imports its
implementation when called, so a real robot's driver stays an optional dependency."""

from __future__ import annotations

from typing import Any

from semkin.core.registry import Registry
from semkin.execution.base import Backend
from semkin.execution.config import SimBackendConfig, UrBackendConfig

BACKENDS: Registry[Backend] = Registry("backend")


def _sim(config: SimBackendConfig, *, world: Any) -> Backend:
    from semkin.execution.sim import SimBackend

    return SimBackend(world, config)


def _ur(config: UrBackendConfig, **context: Any) -> Backend:
    from semkin.execution.ur import UrBackend

    return UrBackend(config, **context)


BACKENDS.register("sim", _sim, SimBackendConfig, "the embedded MuJoCo workcell, built from the scene file")
BACKENDS.register("ur", _ur, UrBackendConfig, "a UR5e + Robotiq Hand-E over RTDE and the gripper URCap (--host)")

__all__ = ["BACKENDS"]
