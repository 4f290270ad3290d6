"""The orchestrator: observe -> perceive -> route -> validate -> bind -> interpret -> plan the whole
task -> execute step by step -> verify each step. Nothing moves unless the whole task planned.

It talks to the world only through the backend and camera seams (what a real robot offers), so
the same code drives the simulator and, later, a UR. Every decision lands in the ``RunReport``,
which is handed to ``on_update`` (the run session writes it atomically) at the start, at every
phase and after every executed step. Execution stops at the first fault: the step is recorded as
partly executed (the segments that ran, the faulted one with its tracking error) and the events of
the segments that ran are reported. With :class:`~semkin.app.interrupts.StopSignals`, SIGINT and
SIGTERM stop the arm at once and end the run with ``failure.gate: interrupted``; an unexpected
exception stops the arm too (``failure.gate: internal``) and goes on up.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np

from semkin.app.interrupts import RunInterrupted, StopSignals
from semkin.app.report import RunReport, SegmentFault, StepRecord
from semkin.app.scan import ScanConfig, ScanError, Scanner
from semkin.core.errors import SemkinError
from semkin.execution.base import Backend, Camera, ExecutionReport
from semkin.library import EventContext, PipelineEvent, Primitive, StepCheck, as_library
from semkin.motion import PlanningFailure, Solution, State, Task
from semkin.motion.solution import SubSolution
from semkin.perception import PerceptionConfig, scene_facts
from semkin.perception.types import PerceivedScene
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription
from semkin.semantics import InstanceSchema, InstanceValidationError, Router, RouterError, TaskInstance
from semkin.tasks.binding import BindingError, planning_scene
from semkin.tasks.interpreter import BoundStep, interpret, split_by_step

log = logging.getLogger(__name__)


@dataclass
class RunOptions:
    """``plan_timeout_s``: for the whole task; ``verify``: re-perceive after each step; ``scan``: the
    workspace scan (``semkin.app.scan``: how many wrist views, over which rectangle)."""

    plan_timeout_s: float = 30.0
    verify: bool = True
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    scan: ScanConfig = field(default_factory=ScanConfig)


@dataclass
class RunArtifacts:
    """What the run produced besides the report, for pictures (kept in memory)."""

    first: PerceivedScene | None = None
    last: PerceivedScene | None = None
    task: Task | None = None
    solution: Solution | None = None
    #: Executed arm motions, with the step (1-based) each belongs to and its label.
    executed: list[tuple[int, str, SubSolution]] = field(default_factory=list)


class Orchestrator:
    def __init__(self, backend: Backend, camera: Camera, router: Router, robot: RobotDescription = DEFAULT_ROBOT,
                 library: Mapping[str, Primitive] | None = None, options: RunOptions | None = None,
                 on_phase: Callable[[str], None] | None = None,
                 on_update: Callable[[RunReport], None] | None = None, signals: StopSignals | None = None) -> None:
        self.backend = backend
        self.camera = camera
        self.router = router
        self.robot = robot
        self.library = as_library(library)
        self.options = options or RunOptions()
        self.on_phase = on_phase or (lambda _p: None)
        self.on_update = on_update
        #: Signals stop the arm first (the backend's stop() is registered), then end the run.
        self.signals = signals or StopSignals()
        self.signals.add_stop(backend.stop)
        self.artifacts = RunArtifacts()
        #: Observation: the wrist views of the workspace scan, perceived and fused (one view: observe).
        self.scanner = Scanner(backend, camera, robot, self.options.scan, self.options.perception)

    # --- helpers ------------------------------------------------------------------------------
    def _update(self, report: RunReport, check: bool = True) -> None:
        """Hand the report on (it is written at once); a signal does not cut the write."""
        if self.on_update is not None:
            with self.signals.deferred(check=check):
                self.on_update(report)

    def _stop_arm(self) -> None:
        try:
            self.backend.stop()
        except Exception:
            log.exception("stopping the arm failed")

    def _timed(self, report: RunReport, phase: str, fn: Callable[[], Any]) -> Any:
        self.on_phase(phase)
        report.phase = phase
        self._update(report)
        t = time.perf_counter()
        try:
            return fn()
        finally:
            report.timings_ms[phase] = round(report.timings_ms.get(phase, 0.0) + 1000 * (time.perf_counter() - t), 2)

    def _perceive(self) -> PerceivedScene:
        """The scene: the views :meth:`_move_to_observe` captured, perceived and fused; a later call
        (verification) scans the whole workspace again (one view: perceive the observe view)."""
        return self.scanner.perceive()

    def _move_to_observe(self) -> ExecutionReport | None:
        """Move through the scan's views, observing at each (one view: go to the observe pose unless
        there). The route is planned whole first, against the table and the objects of the last
        scan; when it does not plan, :class:`ScanError` is raised and nothing moved."""
        return self.scanner.capture()

    # --- the run ------------------------------------------------------------------------------
    def run(self, command: str, report: RunReport | None = None) -> RunReport:
        """Run ``command``; fill ``report`` (a new one if None) and return it. A signal raises
        :class:`RunInterrupted` (with the report recorded and attached) after the arm stopped."""
        if report is None:
            report = RunReport(command=command, router=getattr(self.router, "name", type(self.router).__name__))
        report.status, report.failure = "running", None
        self._update(report)
        try:
            self._run(command, report)
        except SemkinError as e:  # the backend reports faults in motion; nothing moves when one of these is raised
            log.exception("run failed")
            if report.failure is None:
                report.fail("execution", f"{type(e).__name__}: {e}")
        except RunInterrupted as e:
            self._stop_arm()
            where = f"during {report.phase}" if report.phase else "before the first phase"
            report.interrupt(e.signal, f"interrupted by {e.signal.name} {where}; the arm was stopped")
            e.report = report
            self._update(report, check=False)
            raise
        except Exception as e:
            self._stop_arm()
            report.fail("internal", f"{type(e).__name__}: {e}")
            self._update(report, check=False)
            raise
        if report.status == "running":
            report.fail("internal", "the run ended without a verdict")
        self._update(report)
        return report

    def _run(self, command: str, report: RunReport) -> None:
        # observe + perceive
        report.scan = {"plan": self.scanner.plan.describe()}
        try:
            with self.signals.deferred():  # a signal stops the arm at once; the move's report comes back first
                ex0: ExecutionReport | None = self._timed(report, "observe", self._move_to_observe)
        except ScanError as e:
            report.fail("planning", str(e))
            return
        if ex0 is not None and not ex0.success:
            report.fail("execution", f"going to the observe pose: {ex0.message}; the arm is held")
            return
        scene = self._timed(report, "perceive", self._perceive)
        report.scan["observations"] = self.scanner.log  # the same list: re-observations add to it
        self.artifacts.first = scene
        report.marks = {str(f["id"]): f for f in scene_facts(scene)}
        if not scene.marks:
            report.fail("perception", "perception found no objects in the workspace")
            return
        # route + validate
        try:
            instance: TaskInstance = self._timed(report, "route", lambda: self.router.route(command, scene))
        except RouterError as e:
            report.fail("translation", f"router failed: {e}")
            return
        report.plan = instance.to_dict()
        try:
            instance = InstanceSchema(scene, self.library).validate(instance.to_dict())
        except InstanceValidationError as e:
            report.fail("translation", f"the router's plan is invalid for this scene: {e}")
            return
        if instance.status != "ok":
            report.status = "refused"
            report.failure = None
            report.steps = []
            return
        steps = [BoundStep(i + 1, s.primitive, dict(s.slots)) for i, s in enumerate(instance.steps)]
        report.steps = [StepRecord(primitive=s.primitive, slots=dict(s.slots)) for s in steps]
        # bind + interpret + plan the whole task
        declared: dict[int, dict[str, str]] = {}
        try:
            task = self._timed(report, "bind", lambda: interpret(steps, scene, self.library, name=command[:60],
                                                                 events=declared))
        except BindingError as e:
            report.fail("translation", str(e))
            return
        self.artifacts.task = task
        s0 = self.backend.state()
        start = State(s0.q, s0.gripper_m, planning_scene(scene, self.robot))
        try:
            solutions = self._timed(report, "plan", lambda: task.plan(start, max_solutions=1,
                                                                     timeout_s=self.options.plan_timeout_s))
        except PlanningFailure as e:
            report.planning = {"solutions": 0, "stage_tree": task.describe(), "message": str(e)}
            report.fail("planning", str(e))
            return
        sol = solutions[0]
        self.artifacts.solution = sol
        report.planning = {"solutions": len(solutions), "cost": round(sol.cost, 4), "duration_s": round(sol.duration, 3),
                           "plan_time_s": round(task.plan_time_s, 4), "stage_tree": task.describe()}
        # execute and verify, step by step
        per_step = split_by_step(sol, len(steps))
        before = scene
        for step, parts, rec, inst_step in zip(steps, per_step, report.steps, instance.steps, strict=True):
            with self.signals.deferred():  # a signal stops the arm at once but lets this step be recorded
                ex: ExecutionReport = self._timed(report, "execute", partial(self.backend.execute, Solution.of(parts)))
                self._record_execution(report, step, parts, rec, ex, before, declared.get(step.index, {}))
                self._update(report)
            if not ex.success:
                report.fail("execution", f"step {step.index} ({step.primitive}): {rec.message}")
                return
            if not self.options.verify:
                continue
            prim = self.library[step.primitive]
            after = None
            if prim.observe:
                after = self._timed(report, "verify", self._perceive)
                self.artifacts.last = after
            verdict = prim.verify(StepCheck(slots=dict(inst_step.slots), before=before, after=after,
                                            robot_state=self.backend.state(), robot=self.robot, executed_ok=ex.success,
                                            segments=tuple(ex.segments)))
            rec.verified = verdict.ok
            rec.message = verdict.message
            if not verdict.ok:
                report.fail("verification", f"step {step.index} ({step.primitive}): {verdict.message}")
                return
            self._update(report)
        report.status = "succeeded"

    def _record_execution(self, report: RunReport, step: BoundStep, parts: list[SubSolution], rec: StepRecord,
                          ex: ExecutionReport, before: PerceivedScene, declared: Mapping[str, str]) -> None:
        """What of the step ran, as the backend reports it: the segments that ran in full, the one a
        fault cut (with its tracking error), the pipeline events of the segments that ran."""
        done = len(parts) if ex.success else min(ex.parts_done or 0, len(parts))
        self.artifacts.executed += [(step.index, f"{step.index}: {step.primitive}", p) for p in parts[:done]
                                    if p.trajectory is not None]
        rec.executed = ex.success
        rec.segments = [s.stage for s in ex.segments]
        moved = bool(ex.segments) or (ex.fault is not None and ex.fault.duration_s > 0)
        rec.execution = "full" if ex.success else ("partial" if moved else "none")
        if ex.segments or ex.fault is not None:
            rec.max_tracking_error_rad = _finite(ex.max_tracking_error_rad)
        if ex.fault is not None:
            f = ex.fault
            rec.fault = SegmentFault(stage=f.stage, kind=f.kind, reason=ex.fault_kind or "exception",
                                     duration_s=round(f.duration_s, 4), max_tracking_error_rad=_finite(f.max_tracking_error_rad),
                                     note=f.note)
        if not ex.success:
            ran = ", ".join(repr(s) for s in rec.segments[-3:])
            rec.message = (f"{ex.message}; the arm is held; {len(rec.segments)} segment(s) ran in full"
                           + (f" (the last: {ran})" if ran else "") + f", {len(ex.skipped)} did not start")
        report.events += _pipeline_events(self.library[step.primitive], step, ex, before, declared)


def _finite(v: float) -> float | None:
    """A tracking error for the report: rounded; None when it is not finite (physics blew up)."""
    return round(float(v), 5) if np.isfinite(v) else None


def _pipeline_events(prim: Primitive, step: BoundStep, ex: ExecutionReport, scene: PerceivedScene,
                     declared: Mapping[str, str]) -> list[PipelineEvent]:
    """The events of the executed segments whose stages declared one (``emits`` in the template)."""
    ctx = EventContext(step=step.index, slots=step.slots, scene=scene)
    out: list[PipelineEvent] = []
    for seg in ex.segments:
        kind = declared.get(seg.stage)
        if kind is not None:
            ev = prim.event(kind, seg, ctx)
            if ev is not None:
                out.append(ev)
    return out
