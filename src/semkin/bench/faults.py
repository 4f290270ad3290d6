"""Injected faults for the recovery bench (``semkin bench motion``, ``tasks``) and the closed-loop tests.

``FaultySimBackend`` is a ``SimBackend`` (the pipeline sees an ordinary backend) that, once, does to
the simulated world what a real cell does now and then:

- ``Nudge``: after the ``after_step``-th step of the task a body slides ``offset_m`` (someone bumps it);
- ``Drop``: in a pick-and-place step the gripper opens right after ``lift`` (the object slips out in
  transfer) and the rest of the step runs with an empty hand;
- ``PressMiss``: the arm stays above the button through ``push down`` / ``come up`` (the press stops
  short), so the robot's own record shows a press that never reached the cap.

It also checks, at the start of every executed step, that **no motion is planned from a stale
position**: every movable simulated object must have a collision object of the plan's start scene
within ``STALE_M`` (xy) of where it truly stands then (``stale``: the ones that did not). The move to
the observe pose before the first perception is not a step (it is planned against the table alone,
high above the workspace) and is not checked. Ground truth,
evaluation only: nothing here reaches the pipeline but the world's physics.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from semkin.execution.base import ExecutionReport
from semkin.execution.sim import SimBackend
from semkin.motion import Solution
from semkin.motion.trajectory import JointTrajectory
from semkin.robot import DEFAULT_ROBOT
from semkin.sim.world import SimWorld

log = logging.getLogger(__name__)

#: A planning scene is stale for an object when none of its objects lies within this (m, xy) of it.
STALE_M = 0.015


@dataclass
class Nudge:
    body: str
    after_step: int = 1
    offset_m: tuple[float, float] = (0.0, 0.03)
    kind: str = "nudge"


@dataclass
class Drop:
    """The first pick-and-place step (a part named ``lift`` after a grasp) drops its object."""

    settle_s: float = 0.8
    kind: str = "drop"


@dataclass
class PressMiss:
    """The first ``times`` press steps do not go down."""

    times: int = 1
    kind: str = "press_miss"


Fault = Nudge | Drop | PressMiss


@dataclass
class FaultLog:
    injected: list[str] = field(default_factory=list)
    #: One entry per executed step whose plan did not match the world: (call, object, distance m).
    stale: list[tuple[int, str, float]] = field(default_factory=list)
    calls: int = 0


def slide(world: SimWorld, body: str, offset_m: tuple[float, float], settle_s: float = 0.3) -> None:
    """Move a free body by ``offset_m`` (world xy) at rest and let physics settle."""
    obj = world.objects[body]
    if obj.qpos_adr < 0:
        raise ValueError(f"{body!r} is not a free body")
    m, d = world.model, world.data
    d.qpos[obj.qpos_adr:obj.qpos_adr + 2] += np.asarray(offset_m, float)
    jnt = int(m.body_jntadr[obj.body])
    dof = int(m.jnt_dofadr[jnt])
    d.qvel[dof:dof + 6] = 0.0
    mujoco.mj_forward(m, d)
    world.set_arm_target(world.arm_q())
    world.run_for(settle_s)


class FaultySimBackend(SimBackend):
    """A ``SimBackend`` with one injected fault and the stale-plan check (module docstring)."""

    def __init__(self, world: SimWorld, fault: Fault | None = None, log_to: FaultLog | None = None) -> None:
        super().__init__(world)
        self.fault = fault
        self.log = log_to if log_to is not None else FaultLog()
        self._done = False
        self._misses = 0

    def _execute(self, solution: Solution) -> ExecutionReport:
        done = [p.stage for p in solution.parts if p.stage.startswith("step ") and p.stage.endswith(" done")]
        if not done:  # the move to the observe pose, before anything is perceived
            return super()._execute(solution)
        self.log.calls += 1
        call = self.log.calls
        self._check_stale(call, solution)
        f = self.fault
        if isinstance(f, PressMiss) and self._misses < f.times and any(p.stage == "push down" for p in solution.parts):
            self._misses += 1
            self.log.injected.append(f"call {call}: the press stays above the button")
            return super()._execute(_press_stays_up(solution))
        if not self._done and isinstance(f, Drop):
            names = [p.stage for p in solution.parts]
            if "lift" in names and "close" in names:
                self._done = True
                k = names.index("lift") + 1
                first = super()._execute(_sub(solution, 0, k))
                if not first.success:
                    return first
                self.world.set_gripper(DEFAULT_ROBOT.gripper.max_opening_m)
                self.world.run_for(f.settle_s)
                self.log.injected.append(f"call {call}: the object slipped out after 'lift'")
                rest = super()._execute(_sub(solution, k, len(solution.parts), start_q=self.world.arm_q()))
                return dataclasses.replace(rest, segments=[*first.segments, *rest.segments],
                                           parts_done=None if rest.parts_done is None else k + rest.parts_done)
        rep = super()._execute(solution)
        if not self._done and isinstance(f, Nudge) and f"step {f.after_step} done" in done and rep.success:
            self._done = True
            slide(self.world, f.body, f.offset_m)
            self.log.injected.append(f"after step {f.after_step}: {f.body} slid {np.round(f.offset_m, 3).tolist()} m")
        return rep

    def _check_stale(self, call: int, solution: Solution) -> None:
        scene = solution.start.scene
        if scene is None:
            return
        xy = [np.asarray(o.world_T_object.t[:2]) for oid, o in scene.objects.items() if oid.startswith("mark_")]
        for oid, obj in self.world.objects.items():
            if obj.qpos_adr < 0:
                continue
            p = np.asarray(self.world.data.xpos[obj.body][:2])
            d = min((float(np.linalg.norm(p - q)) for q in xy), default=math.inf)
            if d > STALE_M:
                self.log.stale.append((call, oid, round(d, 4)))


def _sub(solution: Solution, a: int, b: int, start_q: Any = None) -> Solution:
    parts = list(solution.parts[a:b])
    if start_q is not None and parts:
        # The rest of the step starts where the arm stands (it held still while the object fell).
        p0 = parts[0]
        parts[0] = dataclasses.replace(p0, start=dataclasses.replace(p0.start, q=np.asarray(start_q, float)))
    return Solution.of(parts)


def _press_stays_up(solution: Solution) -> Solution:
    parts = []
    for p in solution.parts:
        if p.stage in ("push down", "come up") and p.trajectory is not None:
            q0 = p.trajectory.q[0] if p.stage == "push down" else p.trajectory.q[-1]
            p = dataclasses.replace(p, trajectory=JointTrajectory.hold(q0, p.trajectory.duration))
        parts.append(p)
    return Solution.of(parts)
