"""pick_and_place: pick an object and put it on a surface, into a container or into a pegboard hole."""

from __future__ import annotations

import numpy as np

from semkin.library.events import EventContext, PipelineEvent
from semkin.library.registry import RouterHook
from semkin.library.symbolic import Event, SymbolicWorld, SymStep
from semkin.library.verification import (
    LEFT_PLACE_M,
    MIN_NEW_PIXELS,
    StepCheck,
    Verdict,
    candidates,
    hole_after,
    inside,
    interior_points,
    xy,
)
from semkin.perception.types import CONTAINERS, Mark

#: A gripper that closed to less than this (m) holds nothing.
EMPTY_GRASP_M = 0.002
#: A mark seen after the step within this distance (m) of one seen before on the target is that one.
SAME_PLACE_M = 0.015
#: How far above a hole's top a seated peg's top stands (m), symbolically.
SEATED_PEG_TOP_M = 0.02
#: How much lower (m) than a seated peg's top a peg seen at a hole may stand and count as seated.
SEATED_TOP_TOLERANCE_M = 0.01

OBSERVE = True
ROUTER = RouterHook(
    verbs={
        "pick": ("pick", "grab", "grasp", "take", "lift", "get", "fetch", "collect", "seize"),
        "place": ("put", "place", "drop", "set", "lay", "position", "deposit", "stack", "insert", "bring", "carry",
                  "transfer", "plug", "pack"),
        "fill": ("fill", "populate", "occupy", "complete"),
    },
    object_slot="pick_frame",
)


def effect(world: SymbolicWorld, step: SymStep) -> None:
    o, t = step.mark(world, "pick_frame"), step.mark(world, "place_frame")
    if o.id == t.id:
        raise step.fail(f"cannot place mark {o.describe()} on itself")
    pickable = step.primitive.slots["pick_frame"].shapes
    if o.shape not in pickable:
        raise step.fail(f"mark {o.describe()} cannot be picked; pickable: {', '.join(pickable)}")
    if world.rests_on(t.id, o.id):
        raise step.fail(f"mark {t.describe()} rests on {o.describe()}")
    if t.shape == "hole":
        if o.shape != "peg":
            raise step.fail(f"only pegs go into holes, not {o.describe()}")
        if t.filled:
            raise step.fail(f"hole {t.describe()} is already filled")
        world.lift(o.id)
        t.filled = True
        o.position = np.array([t.position[0], t.position[1], t.position[2] + SEATED_PEG_TOP_M])
    else:
        world.lift(o.id)
        o.position = np.array([t.position[0], t.position[1], t.position[2] + o.extents[2]])
    world.support[o.id] = t.id
    world.events.append(Event("place", o.id, t.id))


def verify(check: StepCheck) -> Verdict:
    obj, target = check.mark("pick_frame"), check.mark("place_frame")
    after = check.observed()
    cands = candidates(obj, after)
    still = [m for m in cands if np.linalg.norm(xy(m) - xy(obj)) < LEFT_PLACE_M]
    if still:
        return Verdict(False, f"mark {obj.id} ({obj.color} {obj.shape}) is still at its place (mark {still[0].id} now)")
    if target.shape == "hole":
        h = hole_after(target, after)
        if h is None:
            # The board seen again without this hole's mark (with every hole filled a board shows no
            # hole and is seen as a box): the peg itself, its top where a seated peg's stands (its
            # height less the hole's depth above the hole's top, not a peg lying there), at the
            # hole's place, shows that it went in.
            top = target.position[2] + obj.extents_m[2] - target.extents_m[2] - SEATED_TOP_TOLERANCE_M
            seated = [m for m in cands if np.linalg.norm(xy(m) - xy(target)) <= SAME_PLACE_M and m.position[2] >= top]
            if seated:
                return Verdict(True, f"hole {list(target.index or ())} is not seen again, but the {obj.color} "
                                     f"{obj.shape} stands in its place (mark {seated[0].id})")
            return Verdict(False, f"hole {target.index} of board {target.board} is no longer seen")
        return Verdict(bool(h.filled), f"hole {list(target.index or ())} is {'filled' if h.filled else 'still empty'}")
    # An object like it that was on the target before (a second red cube into a bowl holding one) is not it.
    old = [m for m in check.before.marks if m.id not in (obj.id, target.id) and m.color == obj.color
           and inside(xy(m), target)]

    def new(m: Mark) -> bool:
        return all(np.linalg.norm(xy(m) - xy(o)) >= SAME_PLACE_M for o in old)

    found = [m for m in cands if new(m) and inside(xy(m), target, margin=0.01 if target.shape not in CONTAINERS else 0.0)]
    if not found and target.shape in CONTAINERS:
        # Inside a bowl or tray the object may be seen only in part: accept any new region of its colour there.
        found = [m for m in after.marks if m.color == obj.color and new(m) and inside(xy(m), target)]
    if not found:
        # A target and an object of similar colour may be one region (a red block on a red plate, in
        # a red bowl): look at the depth instead, for new surface on the target, above its top (a
        # container's floor).
        grown = interior_points(after, target, obj) - interior_points(check.before, target, obj)
        if grown >= MIN_NEW_PIXELS:
            where = "inside" if target.shape in CONTAINERS else "on"
            return Verdict(True, f"{grown} new pixels of surface {where} mark {target.id} "
                                 f"({target.color} {target.shape}) where the {obj.color} {obj.shape} went")
    if not found:
        return Verdict(False, f"no {obj.color} {obj.shape} found on mark {target.id} ({target.color} {target.shape})")
    return Verdict(True, f"{obj.color} {obj.shape} now on/in mark {target.id} (seen as mark {found[0].id})")


def event(kind: str, segment: object, ctx: EventContext) -> PipelineEvent:
    t = round(float(segment.end_time_s), 3)  # type: ignore[attr-defined]
    pick, place = int(ctx.slots["pick_frame"]), int(ctx.slots["place_frame"])
    if kind == "grasp":
        opening = float(segment.gripper_opening_m)  # type: ignore[attr-defined]
        if opening > EMPTY_GRASP_M:
            return PipelineEvent(t=t, type="grasp", step=ctx.step, mark=pick, opening_m=round(opening, 4))
        return PipelineEvent(t=t, type="grasp_missed", step=ctx.step, mark=pick)
    if kind == "insert":
        hole = ctx.scene.mark(place)
        return PipelineEvent(t=t, type="insert", step=ctx.step, mark=pick, on=place, hole=list(hole.index or ()))
    return PipelineEvent(t=t, type=kind, step=ctx.step, mark=pick, on=place)
