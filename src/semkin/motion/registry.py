"""The stage type registry: names used by templates -> stage classes (one source of truth)."""

from __future__ import annotations

from semkin.core.errors import ConfigError, choices
from semkin.motion.containers import Alternatives, Fallbacks, SerialContainer
from semkin.motion.stage import Stage
from semkin.motion.stages import (
    ComputeIK,
    Connect,
    CurrentState,
    FixedState,
    GenerateGraspPose,
    GeneratePlacePose,
    GeneratePose,
    Gripper,
    ModifyPlanningScene,
    MoveRelative,
    MoveTo,
)

STAGE_TYPES: dict[str, type[Stage]] = {
    cls.type_name: cls
    for cls in (CurrentState, FixedState, GeneratePose, GenerateGraspPose, GeneratePlacePose, ComputeIK, MoveTo,
                MoveRelative, Gripper, ModifyPlanningScene, Connect, SerialContainer, Alternatives, Fallbacks)
}


def stage_type(name: str) -> type[Stage]:
    """The stage class registered as ``name``; the error lists the valid names."""
    try:
        return STAGE_TYPES[name]
    except KeyError:
        raise ConfigError(f"unknown stage type {name!r}; stage types: {choices(STAGE_TYPES)}") from None
