"""place_at: pick an object and put it down on the table at a position (``semkin.library.positions``)."""

from __future__ import annotations

import numpy as np

from semkin.core.errors import ConfigError
from semkin.library.positions import check_position, parse_position, resolve_xy
from semkin.library.registry import RouterHook
from semkin.library.symbolic import Event, SymbolicWorld, SymStep
from semkin.library.verification import FOUND_NEAR_M, LEFT_PLACE_M, StepCheck, Verdict, candidates, xy
from semkin.perception.types import PerceivedScene

#: How far (m) from the named point the object may be put (``semkin.tasks.binding.PLACE_AT_TOLERANCE_M``,
#: not imported: the library sits below the tasks layer) and be found (plus perception's error).
PLACE_AT_TOLERANCE_M = 0.08

OBSERVE = True
#: The built-in router reads place_at phrases in its own grammar (``semantics/rules/router.py``:
#: ``_place_at``, for the place and move verbs); a VLM router fills the slot from the schema.
ROUTER = RouterHook()


def effect(world: SymbolicWorld, step: SymStep) -> None:
    o = step.mark(world, "object")
    pickable = step.primitive.slots["object"].shapes
    if o.shape not in pickable:
        raise step.fail(f"mark {o.describe()} cannot be picked; pickable: {', '.join(pickable)}")
    try:
        pos = parse_position(step.slots["position"])
    except ConfigError as e:
        raise step.fail(str(e)) from None
    why = check_position(pos, frozenset(world.objects))
    if why is not None:
        raise step.fail(f"position {step.slots['position']!r}: {why}")
    if o.id in pos.marks and pos.kind != "start":
        raise step.fail(f"the position is given relative to the object it moves ({o.describe()})")
    p = resolve_xy(pos, lambda i: world.get(i, step.where).position[:2],
                   lambda i: world.start[i][:2] if i in world.start else world.get(i, step.where).position[:2])
    world.lift(o.id)
    o.position = np.array([p[0], p[1], o.extents[2]])
    world.support[o.id] = None
    world.events.append(Event("place_at", o.id))


def in_view(scene: PerceivedScene, world_xy: np.ndarray, margin_px: int = 10) -> bool:
    """Whether a table point (z = 0) projects into the observation's image."""
    obs = scene.observation
    p = obs.world_T_camera.inverse().apply([float(world_xy[0]), float(world_xy[1]), 0.0])
    if p[2] <= 0:
        return False
    u, v, w = obs.camera.K @ p
    return bool(margin_px <= u / w <= obs.camera.width - margin_px and margin_px <= v / w <= obs.camera.height - margin_px)


def verify(check: StepCheck) -> Verdict:
    obj = check.mark("object")
    after = check.observed()
    pos = parse_position(check.slots["position"])
    want = resolve_xy(pos, lambda i: xy(check.before.mark(i)), check.start_xy)
    cands = candidates(obj, after)
    if not cands:
        where = "" if in_view(after, want) else (f"; ({want[0]:.3f}, {want[1]:.3f}) m lies outside the camera's view, "
                                                  "so the step cannot be verified there")
        return Verdict(False, f"the {obj.color} {obj.shape} (mark {obj.id}) is no longer seen{where}")
    best = min(cands, key=lambda m: float(np.linalg.norm(xy(m) - want)))
    err = float(np.linalg.norm(xy(best) - want))
    moved = float(np.linalg.norm(xy(best) - xy(obj)))
    if moved < LEFT_PLACE_M and float(np.linalg.norm(xy(obj) - want)) > LEFT_PLACE_M:
        return Verdict(False, f"the {obj.color} {obj.shape} is still at its place")
    ok = err <= PLACE_AT_TOLERANCE_M + FOUND_NEAR_M / 2
    return Verdict(ok, f"the {obj.color} {obj.shape} is {err * 100:.1f} cm from ({want[0]:.3f}, {want[1]:.3f}) m "
                       f"({pos.text}); tolerance {(PLACE_AT_TOLERANCE_M + FOUND_NEAR_M / 2) * 100:.1f} cm")
