"""button_press: press a button once with the closed gripper, straight down, and come back up.

Verification reads the robot's own record: the joint positions the backend reported at the end of the
``push down`` segment give (forward kinematics) the fingertips' height at the bottom of the press,
compared with the button's cap height in the re-observation after the step. A press whose motion was
cut short, or planned on a cap perceived too high, leaves the fingertips above the cap and fails.
Pressing N times is N steps (the router repeats the step), each verified on its own.
"""

from __future__ import annotations

import numpy as np

from semkin.library.registry import RouterHook
from semkin.library.symbolic import Event, SymbolicWorld, SymStep
from semkin.library.verification import FOUND_NEAR_M, StepCheck, Verdict, xy
from semkin.robot.kinematics import fk

#: The template stage whose end is the bottom of the press.
PRESS_STAGE = "push down"
#: The fingertips must reach this far (m) below the cap's perceived top: a cap travels 8 mm and the
#: press is planned 7.5 mm past the top.
MIN_PRESS_DEPTH_M = 0.004
#: The fingertips below the tcp (m): the template's tcp sits 10 mm above them.
FINGERTIP_BELOW_TCP_M = 0.010

OBSERVE = True
ROUTER = RouterHook(verbs={"press": ("press", "hit", "tap", "click", "activate", "trigger", "depress", "punch")},
                    object_slot="press")


def effect(world: SymbolicWorld, step: SymStep) -> None:
    b = step.mark(world, "press")
    if b.shape != "button":
        raise step.fail(f"mark {b.describe()} is not a button")
    world.presses[b.id] = world.presses.get(b.id, 0) + 1
    world.events.append(Event("press", b.id))


def fingertip_z_m(q: tuple[float, ...] | np.ndarray, check: StepCheck) -> float:
    """World height of the fingertips (m) of the tcp pointing down at joint positions ``q``."""
    world_T_tcp = fk(np.asarray(q, float)) @ check.robot.tool0_T_tcp
    return float(world_T_tcp.t[2]) - FINGERTIP_BELOW_TCP_M


def verify(check: StepCheck) -> Verdict:
    if not check.executed_ok:
        return Verdict(False, "the press motion failed")
    bottom = [s for s in check.segments if getattr(s, "stage", "") == PRESS_STAGE and getattr(s, "q_end", ())]
    if not bottom:
        return Verdict(False, f"the backend reported no joint positions at the end of {PRESS_STAGE!r}: "
                              "the press cannot be verified")
    button = check.mark("press")
    after = check.observed()
    seen = [m for m in after.marks if m.shape == "button" and m.color == button.color
            and float(np.linalg.norm(xy(m) - xy(button))) < FOUND_NEAR_M]
    if not seen:
        return Verdict(False, f"mark {button.id} ({button.color} button) is no longer seen after the press")
    cap = min(seen, key=lambda m: float(np.linalg.norm(xy(m) - xy(button))))
    cap_z = float(cap.world_T_mark.t[2])
    tips = fingertip_z_m(bottom[-1].q_end, check)
    depth = cap_z - tips
    ok = depth >= MIN_PRESS_DEPTH_M
    return Verdict(ok, f"fingertips reached {depth * 1000:.1f} mm below the {button.color} button's cap "
                       f"(cap top seen at {cap_z * 1000:.1f} mm, fingertips at {tips * 1000:.1f} mm; "
                       f"a press needs {MIN_PRESS_DEPTH_M * 1000:.0f} mm)")
