"""A pick-and-place built from motion stages by hand: a fixture for the motion layer's own tests.

The product has one pick-and-place, the library's template (``semkin.library.primitives``); this
fixture exercises the motion stages below that layer without it."""

from __future__ import annotations

import math
from typing import Any

from semkin.motion import (
    ComputeIK,
    Connect,
    CurrentState,
    GenerateGraspPose,
    GeneratePlacePose,
    Gripper,
    ModifyPlanningScene,
    MoveRelative,
    MoveTo,
    SerialContainer,
    Stage,
    Task,
)


def pick(object: str, support: str = "table", approach_m: tuple[float, float] = (0.06, 0.12),
         lift_m: tuple[float, float] = (0.05, 0.12), force_n: float = 60.0, angle_delta_rad: float = math.pi / 4,
         tcp_speed_mps: float = 0.15, name: str = "pick") -> SerialContainer:
    """approach (down), grasp (IK), close, attach, lift (up): a generator container."""
    return SerialContainer(name, [
        ModifyPlanningScene("allow gripper-object", allow=[("gripper", object)]),
        MoveRelative("approach", direction=(0, 0, -1), min_distance_m=approach_m[0], max_distance_m=approach_m[1],
                     tcp_speed_mps=tcp_speed_mps),
        ComputeIK("grasp pose IK", GenerateGraspPose("grasp poses", object=object, angle_delta_rad=angle_delta_rad)),
        Gripper("close", action="close", force_n=force_n, object=object),
        ModifyPlanningScene("attach", attach=[object], allow=[(object, support)]),
        MoveRelative("lift", direction=(0, 0, 1), min_distance_m=lift_m[0], max_distance_m=lift_m[1],
                     tcp_speed_mps=tcp_speed_mps),
        ModifyPlanningScene("forbid object-support", forbid=[(object, support)]),
    ])


def place(object: str, world_T_place: Any, support: str = "table", lower_m: tuple[float, float] = (0.05, 0.12),
          retreat_m: tuple[float, float] = (0.05, 0.10), angle_delta_rad: float = math.pi / 2,
          tcp_speed_mps: float = 0.15, name: str = "place") -> SerialContainer:
    """lower (down), place (IK), open, detach, retreat (up): a generator container."""
    return SerialContainer(name, [
        ModifyPlanningScene("allow object-support", allow=[(object, support)]),
        MoveRelative("lower", direction=(0, 0, -1), min_distance_m=lower_m[0], max_distance_m=lower_m[1],
                     tcp_speed_mps=tcp_speed_mps),
        ComputeIK("place pose IK", GeneratePlacePose("place poses", object=object, pose=world_T_place,
                                                     angle_delta_rad=angle_delta_rad)),
        Gripper("release", action="open"),
        ModifyPlanningScene("detach", detach=[object]),
        MoveRelative("retreat", direction=(0, 0, 1), min_distance_m=retreat_m[0], max_distance_m=retreat_m[1],
                     tcp_speed_mps=tcp_speed_mps),
        ModifyPlanningScene("forbid gripper-object", forbid=[("gripper", object), (object, support)]),
    ])


def pick_and_place_task(object: str, world_T_place: Any, support: str = "table", place_support: str | None = None,
                        home: bool = False, name: str = "pick_and_place", **kw: Any) -> Task:
    """current state → open → move to pick → pick → move to place → place [→ home]."""
    stages: list[Stage] = [
        CurrentState("current"),
        Gripper("open", action="open"),
        Connect("move to pick"),
        pick(object, support),
        Connect("move to place"),
        place(object, world_T_place, place_support or support),
    ]
    if home:
        stages.append(MoveTo("home", goal="home"))
    return Task(name, stages, **kw)
