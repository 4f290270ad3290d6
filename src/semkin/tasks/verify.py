"""Verification: after each primitive, re-perceive and check its expected effect.

Checks use only what the pipeline has: the marks before and after (perception of two
observations) and the robot's own state. Marks are matched across observations by shape,
colour and size, since ids are only stable within one observation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from semkin.execution.base import RobotState
from semkin.perception.types import Mark, PerceivedScene
from semkin.robot.description import RobotDescription
from semkin.semantics.instance import Step
from semkin.tasks.binding import CONTAINERS, DIRECTIONS

#: How far (m) an object must have moved to count as gone from its place, and how close (m) to
#: its expected position it must be found.
LEFT_PLACE_M = 0.02
FOUND_NEAR_M = 0.03
SIZE_TOLERANCE = 0.35  # relative, on the two horizontal extents' sum


@dataclass(frozen=True)
class Verdict:
    ok: bool
    message: str


def _similar(a: Mark, b: Mark) -> bool:
    if a.color != b.color:
        return False
    sa, sb = a.extents_m[0] + a.extents_m[1], b.extents_m[0] + b.extents_m[1]
    return abs(sa - sb) <= SIZE_TOLERANCE * max(sa, sb)


def _candidates(obj: Mark, after: PerceivedScene) -> list[Mark]:
    return [m for m in after.marks if m.shape not in ("hole", "board") and _similar(obj, m)]


def _xy(m: Mark) -> np.ndarray:
    return np.asarray(m.world_T_mark.t[:2], dtype=float)


def _inside(p: np.ndarray, target: Mark, margin: float = 0.01) -> bool:
    T = target.world_T_mark
    local = T.R[:2, :2].T @ (p - T.t[:2])
    return bool(abs(local[0]) <= target.extents_m[0] / 2 + margin and abs(local[1]) <= target.extents_m[1] / 2 + margin)


def _hole_after(hole: Mark, after: PerceivedScene) -> Mark | None:
    """The same hole in the new observation: nearest hole mark with the same index."""
    same = [m for m in after.marks if m.shape == "hole" and m.index == hole.index]
    if not same:
        return None
    return min(same, key=lambda m: float(np.linalg.norm(_xy(m) - _xy(hole))))


MIN_NEW_PIXELS = 80


def _interior_points(scene: PerceivedScene, container: Mark, obj: Mark) -> int:
    """Pixels seen inside ``container`` (its footprint less 1 cm of wall) on a surface at least half
    the object's smallest extent above the container's floor."""
    from semkin.perception.config import PerceptionConfig
    from semkin.perception.geometry import compute_geometry

    g = compute_geometry(scene.observation, PerceptionConfig())
    X, Y, Z = g.xyz
    T = container.world_T_mark
    R2 = T.R[:2, :2]
    dx, dy = X - T.t[0], Y - T.t[1]
    u = R2[0, 0] * dx + R2[1, 0] * dy
    v = R2[0, 1] * dx + R2[1, 1] * dy
    floor = T.t[2] - container.extents_m[2] + 0.006
    with np.errstate(invalid="ignore"):
        inside = (np.abs(u) < container.extents_m[0] / 2 - 0.01) & (np.abs(v) < container.extents_m[1] / 2 - 0.01)
        raised = Z > floor + 0.5 * min(obj.extents_m)
    return int(np.count_nonzero(inside & raised & g.valid))


def verify_step(step: Step, before: PerceivedScene, after: PerceivedScene | None, robot_state: RobotState,
                robot: RobotDescription, executed_ok: bool) -> Verdict:
    """Whether ``step`` had its effect. ``after`` is None for steps that end away from ``observe``."""
    p = step.primitive
    if p == "home":
        dev = float(np.abs(robot_state.q - robot.named_pose("home")).max())
        return Verdict(dev < 0.02, f"arm {dev:.3f} rad from home")
    if p == "button_press":
        return Verdict(executed_ok, "the press motion reached its depth" if executed_ok else "the press motion failed")
    assert after is not None
    if p == "pick_and_place":
        obj = before.mark(int(step["pick_frame"]))
        target = before.mark(int(step["place_frame"]))
        cands = _candidates(obj, after)
        still = [m for m in cands if np.linalg.norm(_xy(m) - _xy(obj)) < LEFT_PLACE_M]
        if still:
            return Verdict(False, f"mark {obj.id} ({obj.color} {obj.shape}) is still at its place (mark {still[0].id} now)")
        if target.shape == "hole":
            h = _hole_after(target, after)
            if h is None:
                return Verdict(False, f"hole {target.index} of board {target.board} is no longer seen")
            return Verdict(bool(h.filled), f"hole {list(target.index or ())} is {'filled' if h.filled else 'still empty'}")
        found = [m for m in cands if _inside(_xy(m), target, margin=0.01 if target.shape not in CONTAINERS else 0.0)]
        if not found and target.shape in CONTAINERS:
            # Inside a bowl or tray the object may be seen only in part: accept any new region of its colour there.
            found = [m for m in after.marks if m.color == obj.color and _inside(_xy(m), target)]
            if not found:
                # A container and an object of similar colour may be one region: look at the depth
                # instead, for new surface inside the container, above its floor.
                grown = _interior_points(after, target, obj) - _interior_points(before, target, obj)
                if grown >= MIN_NEW_PIXELS:
                    return Verdict(True, f"{grown} new pixels of surface inside mark {target.id} "
                                         f"({target.color} {target.shape}) where the {obj.color} {obj.shape} went")
        if not found:
            return Verdict(False, f"no {obj.color} {obj.shape} found on mark {target.id} ({target.color} {target.shape})")
        return Verdict(True, f"{obj.color} {obj.shape} now on/in mark {target.id} (seen as mark {found[0].id})")
    if p == "push":
        obj = before.mark(int(step["object"]))
        d = np.asarray(DIRECTIONS[str(step["direction"])][:2])
        expect = _xy(obj) + d * float(step["distance"])
        cands = _candidates(obj, after)
        if not cands:
            return Verdict(False, f"mark {obj.id} ({obj.color} {obj.shape}) is no longer seen")
        best = min(cands, key=lambda m: float(np.linalg.norm(_xy(m) - expect)))
        err = float(np.linalg.norm(_xy(best) - expect))
        return Verdict(err < FOUND_NEAR_M, f"{obj.color} {obj.shape} {err * 100:.1f} cm from where the push should take it")
    return Verdict(False, f"no verification for primitive {p!r}")
