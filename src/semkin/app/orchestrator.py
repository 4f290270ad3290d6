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
from semkin.app.report import Gate, RunReport, SegmentFault, StepRecord
from semkin.app.scan import ScanConfig, ScanError, Scanner
from semkin.core.errors import SemkinError
from semkin.execution.base import Backend, Camera, ExecutionReport
from semkin.library import EventContext, PipelineEvent, Primitive, StepCheck, as_library
from semkin.motion import PlanningFailure, Solution, State, Task
from semkin.motion.solution import SubSolution
from semkin.perception import PerceptionConfig, scene_facts
from semkin.perception.tracking import track
from semkin.perception.types import PerceivedScene
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription
from semkin.semantics import InstanceSchema, InstanceValidationError, Router, RouterError, TaskInstance
from semkin.tasks.binding import TABLE_ON, BindingError, Placed, planning_scene
from semkin.tasks.interpreter import BoundStep, interpret, split_by_step

log = logging.getLogger(__name__)

#: A step is executed at most this often: a failed verification is retried once from a new observation.
MAX_ATTEMPTS = 2


@dataclass
class RunOptions:
    """``plan_timeout_s``: for the whole task (and each re-plan); ``verify``: close the loop: re-perceive,
    track, verify and re-plan the remaining steps after each step (False: execute the first plan open loop);
    ``scan``: the workspace scan (``semkin.app.scan``: how many wrist views, over which rectangle)."""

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
    #: The closed loop's re-plans (``task``/``solution`` stay the first, whole-task plan): the first
    #: step (1-based) each covers, its task and its solution.
    replans: list[tuple[int, Task, Solution]] = field(default_factory=list)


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
        #: Reads a command from the screen (``run(None)``): a ``semkin.semantics.ocr.ScreenReader``, made on first use.
        self.screen_reader: Any = None
        #: Observation: the wrist views of the workspace scan, perceived and fused (one view: observe).
        scan = self.options.scan
        if not camera.live and scan.views != 1:  # recorded frames: one pose, once (the observe view)
            log.info("camera %s replays recorded frames: one view instead of the scan", camera.name)
            scan = scan.model_copy(update={"views": 1})
        self.scanner = Scanner(backend, camera, robot, scan, self.options.perception)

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
    def run(self, command: str | None, report: RunReport | None = None) -> RunReport:
        """Run ``command``; fill ``report`` (a new one if None) and return it. A signal raises
        :class:`RunInterrupted` (with the report recorded and attached) after the arm stopped.

        ``command=None``: the command is read from the designated display in the first observation
        (``semkin.semantics.ocr``, the ``ocr`` extra); text anywhere else in view is not read."""
        if report is None:
            report = RunReport(command=command or "", router=getattr(self.router, "name", type(self.router).__name__))
        if command is None:
            report.command_source, report.command = "screen", ""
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

    def _read_screen(self, scene: PerceivedScene) -> str:
        from semkin.semantics.ocr import ScreenReader

        if self.screen_reader is None:
            self.screen_reader = ScreenReader()
        return self.screen_reader.read_display(scene.observation.rgb)[0]

    def _run(self, command: str | None, report: RunReport) -> None:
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
        if command is None:
            try:
                command = str(self._timed(report, "read", lambda: self._read_screen(scene)))
            except SemkinError as e:
                report.fail("perception", f"reading the command from the screen: {e}")
                return
            report.command = command
            self._update(report)
        #: Where every mark was when the command began: what ``start of MARK`` names, for the whole run.
        start_poses = {m.id: np.asarray(m.position, float).copy() for m in scene.marks}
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
                                                                 events=declared, start=start_poses))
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
        # execute and verify, step by step; after each step re-perceive, track and re-plan the rest
        self._execute_closed_loop(report, steps, instance, scene, split_by_step(sol, len(steps)), declared, start_poses)

    def _execute_closed_loop(self, report: RunReport, steps: list[BoundStep], instance: TaskInstance,
                             first: PerceivedScene, plan: list[list[SubSolution]], declared: dict[int, dict[str, str]],
                             start: Mapping[int, np.ndarray]) -> None:
        """Execute the planned steps one at a time. With ``options.verify`` the loop is closed: after
        each executed step (but ``home``, which ends away from the observe pose and moves no object)
        the scene is re-perceived, its marks tracked (``semkin.perception.tracking``: the same object
        keeps its id), the step verified on it, and the remaining steps re-bound and re-planned in full
        from it before the next one moves. A step whose verification fails is retried once (``RETRY``
        of the primitive, ``MAX_ATTEMPTS``) from the new observation; then the run stops. Every
        decision lands in ``report.loop`` and the steps' ``attempts`` / ``planned_on``."""
        loop: dict[str, Any] = {"observations": 1, "tracking": [], "replans": [], "retries": []}
        report.loop = loop
        current, plan_obs = first, 0  # the latest perception (tracked ids), the one ``plan`` was made on
        next_id = max(m.id for m in first.marks) + 1
        expected: dict[int, np.ndarray] = {}  # where the planned steps put objects (mark id -> top xyz)
        self._expected_from(steps, current, expected)
        k = 0
        while k < len(steps):
            step, rec, parts = steps[k], report.steps[k], plan[0]
            rec.attempts += 1
            rec.planned_on = plan_obs
            with self.signals.deferred():  # a signal stops the arm at once but lets this step be recorded
                ex: ExecutionReport = self._timed(report, "execute", partial(self.backend.execute, Solution.of(parts)))
                self._record_execution(report, step, parts, rec, ex, current, declared.get(step.index, {}))
                self._update(report)
            if not ex.success:
                report.fail("execution", f"step {step.index} ({step.primitive}): {rec.message}")
                return
            if not self.options.verify:
                plan.pop(0)
                k += 1
                continue
            prim = self.library[step.primitive]
            after = None
            if step.primitive != "home":
                raw = self._timed(report, "verify", self._perceive)
                tr = track(current, raw, {i: expected[i] for i in expected}, next_id=next_id)
                next_id = max([next_id - 1, *(m.id for m in tr.scene.marks)]) + 1
                after = tr.scene
                loop["tracking"].append({"observation": loop["observations"], "after_step": step.index,
                                         "attempt": rec.attempts, **tr.summary(current)})
                loop["observations"] += 1
                self.artifacts.last = after
            verdict = prim.verify(StepCheck(slots=dict(instance.steps[k].slots), before=current, after=after,
                                            robot_state=self.backend.state(), robot=self.robot, executed_ok=ex.success,
                                            segments=tuple(ex.segments), start=start))
            rec.verified = verdict.ok
            rec.message = verdict.message
            if after is not None:
                current = after
            if not verdict.ok:
                if rec.attempts < MAX_ATTEMPTS and prim.retry:
                    loop["retries"].append({"step": step.index, "attempt": rec.attempts + 1, "reason": verdict.message})
                    log.info("step %d failed verification (%s); retrying it from observation %d", step.index,
                             verdict.message, loop["observations"] - 1)
                    why = self._replan(report, steps[k:], current, declared, start, expected, plan,
                                       f"retry of step {step.index}: {verdict.message}")
                    if why is None:
                        plan_obs = loop["observations"] - 1
                        self._update(report)
                        continue
                    report.fail("verification", f"step {step.index} ({step.primitive}): {verdict.message}; "
                                                f"its retry could not be planned: {why}")
                    return
                tried = f" (after {rec.attempts} attempts)" if rec.attempts > 1 else \
                    ("" if prim.retry else f" ({step.primitive} is not retried)")
                report.fail("verification", f"step {step.index} ({step.primitive}): {verdict.message}{tried}")
                return
            self._update(report)
            plan.pop(0)
            k += 1
            if k < len(steps) and after is not None:
                why = self._replan(report, steps[k:], current, declared, start, expected, plan,
                                   f"step {step.index} done; steps {steps[k].index}-{steps[-1].index} from the new observation")
                if why is not None:
                    # Like the first plan's: a slot the new scene cannot ground (a mark gone, no room left)
                    # is a translation failure, a motion that cannot be planned a planning one.
                    gate: Gate = "translation" if why.startswith(("BindingError", "NoRoom")) else "planning"
                    report.fail(gate, f"re-planning steps {steps[k].index}-{steps[-1].index} from observation "
                                      f"{loop['observations'] - 1}: {why}")
                    return
                plan_obs = loop["observations"] - 1
        report.status = "succeeded"

    def _replan(self, report: RunReport, steps: list[BoundStep], scene: PerceivedScene,
                declared: dict[int, dict[str, str]], start: Mapping[int, np.ndarray], expected: dict[int, np.ndarray],
                plan: list[list[SubSolution]], reason: str) -> str | None:
        """Re-bind and re-plan ``steps`` (all that remain) in full from ``scene`` and the arm's state
        now; replace ``plan`` with the new parts. None when it planned; otherwise why not (``plan`` is
        left as it was, and nothing moves)."""
        entry: dict[str, Any] = {"observation": report.loop["observations"] - 1,
                                 "steps": [s.index for s in steps], "reason": reason}
        report.loop["replans"].append(entry)
        events: dict[int, dict[str, str]] = {}
        try:
            task = self._timed(report, "bind", lambda: interpret(steps, scene, self.library, name=report.command[:60],
                                                                 events=events, start=start))
            s0 = self.backend.state()
            st = State(s0.q, s0.gripper_m, planning_scene(scene, self.robot))
            sol = self._timed(report, "plan", lambda: task.plan(st, max_solutions=1,
                                                                timeout_s=self.options.plan_timeout_s))[0]
            parts = split_by_step(sol, len(steps), first=steps[0].index)
        except (BindingError, PlanningFailure, SemkinError) as e:
            entry.update(ok=False, message=f"{type(e).__name__}: {e}")
            return f"{type(e).__name__}: {e}"
        entry.update(ok=True, plan_time_s=round(task.plan_time_s, 4))
        declared.update(events)
        expected.clear()
        self._expected_from(steps, scene, expected)
        plan[:] = parts
        self.artifacts.replans.append((steps[0].index, task, sol))
        return None

    def _expected_from(self, steps: list[BoundStep], scene: PerceivedScene, out: dict[int, np.ndarray]) -> None:
        """Where ``steps`` mean to put objects (mark id -> world xyz of the top centre), for tracking:
        the binder's record of the places it chose, re-bound here without planning."""
        planned: dict[int, Placed] = {}
        try:
            interpret(steps, scene, self.library, events=None, planned=planned)
        except SemkinError:
            return
        for mid, p in planned.items():
            try:
                m = scene.mark(mid)
            except SemkinError:
                continue
            base = 0.0
            if p.on != TABLE_ON:
                try:
                    base = float(scene.mark(p.on).position[2])
                except SemkinError:
                    base = 0.0
            out[mid] = np.array([p.xy[0], p.xy[1], base + float(m.extents_m[2])])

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
