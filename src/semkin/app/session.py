"""One ``semkin run`` in the embedded simulator: world + backend + orchestrator, the pictures, and
the evaluation (what only the simulator knows, kept apart in ``report.evaluation``).

The orchestrator sees only the backend and camera seams; this module is the one place that also
reads the SimWorld's ground truth, after the fact, for the report's ``evaluation`` section.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from semkin.app.artifacts import plot_trajectory, write_video
from semkin.app.orchestrator import Orchestrator, RunOptions
from semkin.app.records import JOINT_LOG_DT_S, JointLog, write_record, write_trajectory_json
from semkin.app.report import RunReport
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


def run_in_sim(scene_file: str | Path, command: str, router: Router, out: Path | None = None, video: bool = False,
               options: RunOptions | None = None, on_phase: Callable[[str], None] | None = None,
               library: Library | None = None, record: Path | None = None, sensor: str | None = None,
               sensor_seed: int | None = None) -> RunReport:
    """Run ``command`` on the scene; write the run's files to ``out`` (if given) and a ROS 2 record
    (MCAP) to ``record`` (if given); return the report. ``sensor``: the wrist camera's model (default:
    the scene file's, else ideal)."""
    from semkin.sim.sensor import sensor_config

    spec = load_scene(scene_file)
    world = SimWorld(spec, sensor=sensor_config(sensor if sensor is not None else spec.sensor, seed=sensor_seed))
    frames: list[np.ndarray] = []
    joints = JointLog()  # what the robot reports: joint states on its clock
    world.add_step_hook(lambda w: joints.add(w.time, w.arm_q(), w.arm_qd(), w.gripper_opening()), JOINT_LOG_DT_S)
    if video:
        world.add_step_hook(lambda w: frames.append(w.render_rgb("overview", size=VIDEO_SIZE)), 1.0 / VIDEO_FPS)
    before = world.world_state()
    backend, camera = SimBackend(world), SimCamera(world)
    orch = Orchestrator(backend, camera, router, library=library, options=options, on_phase=on_phase)
    with backend, camera:
        report = orch.run(command)
    report.scene = str(scene_file)
    world.flush_events()
    report.evaluation = {"before": before, "after": world.world_state(), "events": list(world.events)}
    if out is not None:
        try:
            write_run_files(out, report, orch, frames, joints)
        except Exception as e:  # the report must land even if a picture fails
            log.exception("writing the run's pictures failed")
            report.files.append(f"(pictures failed: {e})")
        (out / "report.json").write_text(report.model_dump_json(indent=2))
    if record is not None:
        write_record(record, report, orch.artifacts, orch.robot, joints)
    world.close()
    return report


def write_run_files(out: Path, report: RunReport, orch: Orchestrator, frames: list[np.ndarray],
                    joints: JointLog | None = None) -> None:
    out.mkdir(parents=True, exist_ok=True)
    art = orch.artifacts
    files: list[str] = []
    if art.first is not None:
        written = write_scene(art.first, out)
        files += [p.name for p in written]
    if art.last is not None:
        write_png(out / "after_som.png", art.last.som_image)
        files += ["after_som.png"]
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
    report.files = files


def summary(report: RunReport) -> dict[str, Any]:
    ev = report.evaluation
    after = ev.get("after", {})
    return {"status": report.status, "failure": report.failure.model_dump() if report.failure else None,
            "steps": len(report.steps), "events": len(report.events),
            "presses": {k: v["presses"] for k, v in after.get("buttons", {}).items()},
            "pegboards": after.get("pegboards", {}), "at_home": after.get("robot", {}).get("at_home"),
            "timings_ms": report.timings_ms}


__all__ = ["run_in_sim", "summary"]
