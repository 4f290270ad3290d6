"""button_press: press a button once with the closed gripper, straight down, and come back up."""

from __future__ import annotations

from semkin.library.registry import RouterHook
from semkin.library.symbolic import Event, SymbolicWorld, SymStep
from semkin.library.verification import StepCheck, Verdict

OBSERVE = False
ROUTER = RouterHook(verbs={"press": ("press", "hit", "tap", "click", "activate", "trigger", "depress", "punch")},
                    object_slot="press")


def effect(world: SymbolicWorld, step: SymStep) -> None:
    b = step.mark(world, "press")
    if b.shape != "button":
        raise step.fail(f"mark {b.describe()} is not a button")
    world.presses[b.id] = world.presses.get(b.id, 0) + 1
    world.events.append(Event("press", b.id))


def verify(check: StepCheck) -> Verdict:
    ok = check.executed_ok
    return Verdict(ok, "the press motion reached its depth" if ok else "the press motion failed")
