"""home: the arm goes to its named home configuration."""

from __future__ import annotations

import numpy as np

from semkin.library.registry import RouterHook
from semkin.library.symbolic import Event, SymbolicWorld, SymStep
from semkin.library.verification import StepCheck, Verdict

#: The joint error (rad) still counted as "at home".
HOME_TOLERANCE_RAD = 0.02

OBSERVE = False
ROUTER = RouterHook(phrases=("go home", "return home", "home"))


def effect(world: SymbolicWorld, step: SymStep) -> None:
    world.at_home = True
    world.events.append(Event("home"))


def verify(check: StepCheck) -> Verdict:
    dev = float(np.abs(check.robot_state.q - check.robot.named_pose("home")).max())
    return Verdict(dev < HOME_TOLERANCE_RAD, f"arm {dev:.3f} rad from home")
