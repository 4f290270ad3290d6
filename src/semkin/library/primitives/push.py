"""push: slide an object along the table in an image direction (four sides, four diagonals), gripper
closed and low; a box in at most two legs square to its faces (``semkin.tasks.binding.push_legs``)."""

from __future__ import annotations

import numpy as np

from semkin.core.directions import DIRECTIONS, canonical, direction_xy
from semkin.core.errors import ConfigError, choices
from semkin.library.events import EventContext, PipelineEvent
from semkin.library.registry import RouterHook
from semkin.library.symbolic import Event, SymbolicWorld, SymStep
from semkin.library.verification import StepCheck, Verdict, candidates, xy

#: How far (m) from where the push should take it the object may be seen: pushes land within 1 cm
#: (``semkin bench motion``'s tasks section), perception adds a few millimetres.
PUSH_TOLERANCE_M = 0.015

#: A pushed object whose perceived height changed by more than this (m, and 15 %) fell over.
FELL_OVER_M = 0.006

OBSERVE = True
#: A failed push is not retried: its goal is relative to where the object was, and a second push
#: from the new observation would push it further (the closed loop stops with the report instead).
RETRY = False
ROUTER = RouterHook(verbs={"push": ("push", "slide", "shove", "nudge", "drag", "shift"), "move": ("move",)},
                    object_slot="object")


def effect(world: SymbolicWorld, step: SymStep) -> None:
    o = step.mark(world, "object")
    try:
        d = canonical(str(step.slots["direction"]))
    except ConfigError:
        raise step.fail(f"direction {step.slots['direction']!r}; directions: {choices(DIRECTIONS)}") from None
    dist = float(step.slots["distance"])
    world.lift(o.id)
    o.position = o.position + np.array([*direction_xy(d), 0.0]) * dist
    world.events.append(Event("push", o.id, direction=str(step.slots["direction"]), distance=dist))


def verify(check: StepCheck) -> Verdict:
    obj = check.mark("object")
    expect = xy(obj) + direction_xy(str(check.slots["direction"])) * float(check.slots["distance"])
    cands = candidates(obj, check.observed())
    if not cands:
        return Verdict(False, f"mark {obj.id} ({obj.color} {obj.shape}) is no longer seen")
    best = min(cands, key=lambda m: float(np.linalg.norm(xy(m) - expect)))
    err = float(np.linalg.norm(xy(best) - expect))
    h0, h1 = float(obj.extents_m[2]), float(best.extents_m[2])
    if abs(h1 - h0) > max(FELL_OVER_M, 0.15 * h0):
        return Verdict(False, f"the {obj.color} {obj.shape} fell over: {h1 * 100:.1f} cm high after the push, "
                              f"{h0 * 100:.1f} cm before")
    return Verdict(err < PUSH_TOLERANCE_M, f"{obj.color} {obj.shape} {err * 100:.1f} cm from where the push should take it "
                                          f"({canonical(str(check.slots['direction'])).replace('_', ' ')} "
                                          f"{float(check.slots['distance']) * 100:.1f} cm; tolerance "
                                          f"{PUSH_TOLERANCE_M * 100:.1f} cm)")


def event(kind: str, segment: object, ctx: EventContext) -> PipelineEvent:
    return PipelineEvent(t=round(float(segment.end_time_s), 3), type=kind, step=ctx.step,  # type: ignore[attr-defined]
                         mark=int(ctx.slots["object"]), direction=str(ctx.slots["direction"]),
                         distance_m=float(ctx.slots["distance"]))
