"""button_press: press a button once with the closed gripper, straight down, and come back up.

The press is planned ``PLANNED_DEPTH_M`` (12 mm) below the cap's perceived top: a full stroke
(``STROKE_M``, 8 mm) plus the sensing budget (``SENSING_BUDGET_M``, 4 mm: how far the perceived cap top
may be off; measured: the perceived top of a button is 1.6-3 mm high with the ideal and the realistic
D435 model, depth quantised to 1 mm; hand-eye translation cancels since heights are measured from the
fitted table plane). A cap perceived up to 4 mm too high is still pressed past its press point; one
perceived too low stops the fingers on the housing, 12 mm under the cap top, a stall the position
controller holds within its tracking tolerance (measured at 4 mm too low: 0.004 rad, 3x the free
motion's joint torque).

Verification reads the robot's own record, never the simulator's counter: the joint positions the
backend reported at the end of ``push down`` give (forward kinematics) the fingertips' height at the
bottom of the press, compared with the cap's perceived top, the lower of its heights before and after
the press. The press counts only if the fingertips went ``PRESS_POINT_M`` (6 mm, 75 % of the stroke) +
``SENSING_BUDGET_M`` below it: then the cap was pressed whatever the perception error within the budget.
A press whose motion was cut short or stalled early, or planned on a cap perceived too high, fails. An
error beyond the budget (a cap persistently perceived more than 4 mm too high) cannot be seen from
joint positions alone (it would need a wrist force sensor).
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
#: A button's stroke (m) and its press point below the cap's top (m, 75 % of the stroke).
STROKE_M = 0.008
PRESS_POINT_M = 0.006
#: How far the cap's perceived top may be off (m): the measured perception bias (+1.6..+3 mm) with margin.
SENSING_BUDGET_M = 0.004
#: The template's press depth below the perceived cap top (m): a full stroke plus the sensing budget.
PLANNED_DEPTH_M = STROKE_M + SENSING_BUDGET_M
#: The fingertips must reach this far (m) below the cap's perceived top for the press to count.
MIN_PRESS_DEPTH_M = PRESS_POINT_M + SENSING_BUDGET_M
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
    # Any button within FOUND_NEAR_M (3 cm) of it: buttons are wider than that, so it is the same one,
    # whatever colour name the realistic sensor's light gives it this time.
    seen = [m for m in after.marks if m.shape == "button" and float(np.linalg.norm(xy(m) - xy(button))) < FOUND_NEAR_M]
    if not seen:
        return Verdict(False, f"mark {button.id} ({button.color} button) is no longer seen after the press")
    cap = min(seen, key=lambda m: float(np.linalg.norm(xy(m) - xy(button))))
    # The stricter of the two estimates: a plan made on a cap seen too high does not excuse itself.
    cap_z = min(float(cap.world_T_mark.t[2]), float(button.world_T_mark.t[2]))
    tips = fingertip_z_m(bottom[-1].q_end, check)
    depth = cap_z - tips
    ok = depth >= MIN_PRESS_DEPTH_M
    return Verdict(ok, f"fingertips reached {depth * 1000:.1f} mm below the {button.color} button's cap "
                       f"(cap top seen at {cap_z * 1000:.1f} mm, fingertips at {tips * 1000:.1f} mm; "
                       f"a press needs {MIN_PRESS_DEPTH_M * 1000:.0f} mm: the press point "
                       f"{PRESS_POINT_M * 1000:.0f} mm + the sensing budget {SENSING_BUDGET_M * 1000:.0f} mm)")
