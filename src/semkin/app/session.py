"""One ``semkin run`` in the embedded simulator: world + backend + orchestrator, the pictures, and
the evaluation (what only the simulator knows, kept apart in ``report.evaluation``).

The orchestrator sees only the backend and camera seams; this module is the one place that also
reads the SimWorld's ground truth, after the fact, for the report's ``evaluation`` section.
"""

from __future__ import annotations

import logging
import signal
from collections.abc import Callable
from contextlib import nullcontext
from pathlib import Path
from typing import Any

import numpy as np

from semkin.app.artifacts import plot_trajectory, write_video
from semkin.app.interrupts import RunInterrupted, StopSignals
from semkin.app.orchestrator import Orchestrator, RunOptions
from semkin.app.records import JOINT_LOG_DT_S, JointLog, write_record, write_trajectory_json
from semkin.app.report import ReportFile, RunReport
from semkin.execution.sim import SimBackend, SimCamera
from semkin.library import Library
from semkin.perception.export import write_scene
from semkin.semantics import Router
from semkin.sim.render_files import write_png
from semkin.sim.scene_file import load_scene
from semkin.sim.world import SimWorld

log = logging.getLogger(__name__)

VIDEO_SIZE = (480, 360)
VIDEO_FPS = 10.0


def run_in_sim(scene_file: str | Path, command: str | None, router: Router, out: Path | None = None, video: bool = False,
               options: RunOptions | None = None, on_phase: Callable[[str], None] | None = None,
               library: Library | None = None, record: Path | None = None, sensor: str | None = None,
               sensor_seed: int | None = None, handle_signals: bool = True,
               make_backend: Callable[[SimWorld], SimBackend] | None = None) -> RunReport:
    """Run ``command`` on the scene (None: read it from the scene's screen, see ``Orchestrator.run``);
    write the run's files to ``out`` (if given) and a ROS 2 record
    (MCAP) to ``record`` (if given); return the report. ``sensor``: the wrist camera's model (default:
    the scene file's, else ideal).

    ``out/report.json`` exists from the start (status ``running``) and is rewritten atomically at
    every phase and every executed step, then finalised whatever ends the run. With
    ``handle_signals`` (main thread only) SIGINT and SIGTERM stop the arm at once, the run ends,
    the files are written on the way out where possible, and :class:`RunInterrupted` (carrying the
    report) goes on up: the caller exits 130 or 143. Another exception is recorded
    (``failure.gate: internal``) and goes on up too. ``make_backend``: makes the arm's backend from the
    world (default ``SimBackend``; the recovery bench's fault-injecting wrapper)."""
    from semkin.sim.sensor import sensor_config

    spec = load_scene(scene_file)
    report = RunReport(command=command or "", router=getattr(router, "name", type(router).__name__), scene=str(scene_file),
                       status="running", command_source="argument" if command is not None else "screen")
    writer = ReportFile(out / "report.json") if out is not None else None

    def update(r: RunReport) -> None:
        if writer is not None:
            try:
                writer.write(r)
            except OSError:  # keep the arm's run going; the final write tries again and raises
                log.exception("writing %s failed", writer.path)

    update(report)  # the run folder and its report exist from the start
    signals = StopSignals()
    frames: list[np.ndarray] = []
    joints = JointLog()  # what the robot reports: joint states on its clock
    world: SimWorld | None = None
    orch: Orchestrator | None = None
    before: dict[str, Any] = {}
    ended: BaseException | None = None
    with signals if handle_signals else nullcontext(signals):
        try:
            world = SimWorld(spec, sensor=sensor_config(sensor if sensor is not None else spec.sensor, seed=sensor_seed))
            w = world
            w.add_step_hook(lambda w: joints.add(w.time, w.arm_q(), w.arm_qd(), w.gripper_opening()), JOINT_LOG_DT_S)
            if video:
                w.add_step_hook(lambda w: frames.append(w.render_rgb("overview", size=VIDEO_SIZE)), 1.0 / VIDEO_FPS)
            before = w.world_state()
            backend, camera = (make_backend or SimBackend)(w), SimCamera(w)
            orch = Orchestrator(backend, camera, router, library=library, options=options, on_phase=on_phase,
                                on_update=update, signals=signals)
            with backend, camera:
                orch.run(command, report)
        except RunInterrupted as e:
            ended = e
            if report.failure is None or report.failure.gate != "interrupted":  # cut outside the orchestrator's run
                report.interrupt(e.signal, f"interrupted by {e.signal.name} " + (
                    "while starting; nothing moved" if orch is None else
                    f"during {report.phase or 'the start'}; the arm was stopped"))
        except BaseException as e:
            ended = e
            if report.failure is None or report.status == "running":
                report.fail("internal", f"{type(e).__name__}: {e}")
        with signals.deferred(check=False):  # a first signal now ends nothing before the report is written
            late, error = _finish(report, out, writer, signals, world, orch, before, frames, joints, record, on_phase)
        ended = ended or late or error
    if isinstance(ended, RunInterrupted):
        ended.report = report
    if ended is not None:
        raise ended
    return report


def _finish(report: RunReport, out: Path | None, writer: ReportFile | None, signals: StopSignals,
            world: SimWorld | None, orch: Orchestrator | None, before: dict[str, Any], frames: list[np.ndarray],
            joints: JointLog, record: Path | None,
            on_phase: Callable[[str], None] | None) -> tuple[RunInterrupted | None, Exception | None]:
    """The way out, whatever ended the run: the evaluation, the pictures and the record where possible,
    then the final report, written whole. Returns a signal that came during it and the record's error
    (the caller hears of them once the report is on disk)."""
    late: RunInterrupted | None = None

    error: Exception | None = None

    def attempt(what: str, fn: Callable[[], object], keep_error: bool = False) -> None:
        nonlocal late, error
        try:
            fn()
        except RunInterrupted as e:
            late = late or e
            report.files.append(f"({what} cut short by {e.signal.name})")
        except Exception as e:  # the report must land even if a picture fails
            log.exception("%s failed", what)
            report.files.append(f"({what} failed: {e})")
            if keep_error:
                error = error or e

    if report.status == "running":
        report.fail("internal", "the run ended without a verdict")
    report.phase = "write"
    if on_phase is not None:
        attempt("progress", lambda: on_phase("write"))
    if world is not None:
        w = world

        def evaluate() -> None:
            w.flush_events()
            report.evaluation = {"before": before, "after": w.world_state(), "events": list(w.events)}

        attempt("evaluation", evaluate)
    if out is not None and orch is not None:
        o = orch
        attempt("pictures", lambda: write_run_files(out, report, o, frames, joints))
    if record is not None and orch is not None:
        o = orch
        attempt("record", lambda: write_record(record, report, o.artifacts, o.robot, joints), keep_error=True)
    if writer is not None:
        writer.write(report)
    if world is not None:
        attempt("closing the world", world.close)
    if signals.pending:
        late = late or RunInterrupted(signals.received or signal.SIGINT)
    return late, error


def write_run_files(out: Path, report: RunReport, orch: Orchestrator, frames: list[np.ndarray],
                    joints: JointLog | None = None) -> None:
    out.mkdir(parents=True, exist_ok=True)
    art = orch.artifacts
    files: list[str] = []
    report.files = files  # what was written so far, if a picture fails or a signal cuts it short
    if art.first is not None:
        written = write_scene(art.first, out)
        files += [p.name for p in written]
    if art.last is not None:
        write_png(out / "after_som.png", art.last.som_image)
        files += ["after_som.png"]
        for k, v in enumerate(art.last.views):  # a fused scan: each view's marks too
            write_png(out / f"after_view_{k}_som.png", v.som_image)
            files.append(f"after_view_{k}_som.png")
    if report.plan is not None:
        from semkin.semantics import TaskInstance

        try:
            text = TaskInstance.model_validate(report.plan).to_yaml()
        except Exception:  # an invalid plan is written as it came
            import yaml

            text = yaml.safe_dump(report.plan, sort_keys=False)
        (out / "plan.yaml").write_text(text)
        files.append("plan.yaml")
    tree = report.planning.get("stage_tree")
    if tree:
        (out / "stage_tree.txt").write_text(tree + "\n")
        files.append("stage_tree.txt")
    if art.executed:
        times: list[np.ndarray] = []
        q: list[np.ndarray] = []
        qd: list[np.ndarray] = []
        spans: list[tuple[float, float, str]] = []
        t = 0.0
        for _k, label, part in art.executed:
            tr = part.trajectory
            assert tr is not None
            times.append(tr.times + t)
            q.append(tr.q)
            qd.append(tr.qd)
            if spans and spans[-1][2] == label:
                spans[-1] = (spans[-1][0], t + tr.duration, label)
            else:
                spans.append((t, t + tr.duration, label))
            t += tr.duration
        robot = orch.robot
        plot_trajectory(out / "trajectory.png", np.concatenate(times), np.concatenate(q), np.concatenate(qd),
                        robot.joint_names, robot.max_velocity_rps, spans)
        files.append("trajectory.png")
    if art.executed or art.solution is not None:
        write_trajectory_json(out / "trajectory.json", report, art, orch.robot, joints)
        files.append("trajectory.json")
    if frames:
        p = write_video(out / "video.gif", frames, VIDEO_FPS)
        files.append(p.name)


def summary(report: RunReport) -> dict[str, Any]:
    ev = report.evaluation
    after = ev.get("after", {})
    return {"status": report.status, "failure": report.failure.model_dump() if report.failure else None,
            "steps": len(report.steps), "events": len(report.events),
            "presses": {k: v["presses"] for k, v in after.get("buttons", {}).items()},
            "pegboards": after.get("pegboards", {}), "at_home": after.get("robot", {}).get("at_home"),
            "timings_ms": report.timings_ms}


__all__ = ["run_in_sim", "summary"]
