"""Execution backends: run a planned motion Solution on a robot (``sim``: the MuJoCo workcell).

Backends are imported lazily so that a real-robot backend's dependencies stay optional::

    from semkin.execution import SimBackend
    with SimBackend(world) as robot:
        report = robot.execute(solution)
"""

from __future__ import annotations

from typing import Any

from semkin.execution.base import Backend, Camera, ExecutionError, ExecutionReport, RobotState, SegmentReport

__all__ = ["Backend", "Camera", "ExecutionError", "ExecutionReport", "RobotState", "SegmentReport", "SimBackend"]


def __getattr__(name: str) -> Any:
    if name == "SimBackend":
        from semkin.execution.sim import SimBackend

        return SimBackend
    raise AttributeError(name)
