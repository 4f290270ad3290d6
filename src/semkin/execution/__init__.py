"""Execution: the robot and camera seams and their implementations (``sim``: the MuJoCo workcell).

:class:`Backend` and :class:`Camera` are base classes that own connect / disconnect, the context
manager and the "call connect() first" guard. Backends are chosen by name from :data:`BACKENDS`
and imported lazily, so a real robot's dependencies stay optional::

    from semkin.execution import SimBackend, SimCamera
    with SimBackend(world) as robot, SimCamera(world) as camera:
        report = robot.execute(solution)
"""

from __future__ import annotations

from typing import Any

from semkin.execution.base import (
    Backend,
    Camera,
    ExecutionError,
    ExecutionReport,
    FaultKind,
    NotConnectedError,
    RobotState,
    SegmentReport,
)
from semkin.execution.config import SimBackendConfig
from semkin.execution.registry import BACKENDS, CAMERAS

__all__ = ["BACKENDS", "CAMERAS", "Backend", "Camera", "ExecutionError", "ExecutionReport", "FaultKind", "NotConnectedError", "RobotState",
           "SegmentReport", "SimBackend", "SimBackendConfig", "SimCamera"]


def __getattr__(name: str) -> Any:
    if name in ("SimBackend", "SimCamera"):
        from semkin.execution import sim

        return getattr(sim, name)
    raise AttributeError(name)
