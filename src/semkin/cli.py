"""The ``semkin`` command. The CLI owns the terminal (rich); the library only logs.

Every command that measures or reports takes ``--json`` (machine-readable output on stdout).
User and model text is printed escaped (never read as rich markup) and with secrets redacted; a
SemkinError prints one line (``-v``: the traceback) and exits 1, as JSON on stdout under ``--json``.
"""

from __future__ import annotations

import json
import logging
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Any

os.environ.setdefault("MUJOCO_GL", "egl")

import typer  # noqa: E402
from rich.console import Console  # noqa: E402
from rich.markup import escape  # noqa: E402
from rich.table import Table  # noqa: E402

from semkin import __version__  # noqa: E402
from semkin.core.errors import SemkinError  # noqa: E402
from semkin.core.secrets import redact  # noqa: E402
from semkin.examples import resolve_scene, scene_names, scene_path  # noqa: E402
from semkin.execution.registry import BACKENDS, CAMERAS  # noqa: E402
from semkin.perception.registry import SEGMENTERS  # noqa: E402
from semkin.semantics.router import ROUTERS  # noqa: E402

app = typer.Typer(help="semkin: language-guided manipulation with Set-of-Mark perception and MTC-style planning.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
scene_app = typer.Typer(help="Scene files: validate and render.", no_args_is_help=True)
robot_app = typer.Typer(help="The robot description: kinematics and named poses.", no_args_is_help=True)
bench_app = typer.Typer(help="Benchmarks: each prints JSON with medians and the seed.", no_args_is_help=True)
app.add_typer(scene_app, name="scene")
app.add_typer(robot_app, name="robot")
app.add_typer(bench_app, name="bench")

console = Console(stderr=True)
SCENE_HELP = f"Scene file (YAML), or the name of a shipped scene: {', '.join(scene_names())}."
ROUTER_HELP = f"The router. {ROUTERS.help()}."
JsonOpt = Annotated[bool, typer.Option("--json", help="Print machine-readable JSON on stdout.")]
SensorOpt = Annotated[str | None, typer.Option(
    "--sensor", help="Wrist camera model: ideal | realistic (a seeded D435 model); default: the scene file's, else ideal.")]
SensorSeedOpt = Annotated[int | None, typer.Option("--sensor-seed", help="Seed of the sensor model (default: its config's, 0).")]
ViewsOpt = Annotated[str, typer.Option("--views", help="Wrist views of the workspace scan: auto (the fewest that "
                                       "cover the workspace, + the centre: 5), 1 (the observe view alone, no fusion), 2, "
                                       "3, 4, 5, 6, 8 or 9 (semkin.app.scan).")]


_VERBOSE = False


def emit_json(obj: Any) -> None:
    sys.stdout.write(redact(json.dumps(obj, indent=None, default=_json_default)) + "\n")


def _t(v: Any) -> str:
    """User, file or model text for the terminal: secrets redacted, markup escaped."""
    return escape(redact(str(v)))


class _LogFilter(logging.Filter):
    """Library log lines on the terminal: secrets redacted; tracebacks only with ``-v``."""

    def filter(self, record: logging.LogRecord) -> bool:
        msg = record.getMessage()
        clean = redact(msg)
        if clean != msg:
            record.msg, record.args = clean, None
        if not _VERBOSE and record.exc_info:
            record.exc_info, record.exc_text = None, None
        return True


def _json_default(o: Any) -> Any:
    import numpy as np

    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, tuple | set):
        return list(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def _print_version(value: bool) -> None:
    if value:
        sys.stdout.write(f"semkin {__version__}\n")
        raise typer.Exit()


@app.callback()
def _main(verbose: Annotated[bool, typer.Option("--verbose", "-v", help="Log at INFO level.")] = False,
          version: Annotated[bool, typer.Option("--version", callback=_print_version, is_eager=True,
                                                help="Print the version and exit.")] = False) -> None:
    global _VERBOSE
    _VERBOSE = verbose
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    for h in logging.getLogger().handlers:
        if not any(isinstance(f, _LogFilter) for f in h.filters):
            h.addFilter(_LogFilter())


# --- scene ------------------------------------------------------------------------------------
@scene_app.command("check")
def scene_check(file: Annotated[str, typer.Argument(help=SCENE_HELP)], json_out: JsonOpt = False) -> None:
    """Validate a scene file and print a summary of its objects."""
    from semkin.sim.scene_file import load_scene

    spec = load_scene(resolve_scene(file))
    rows: list[dict[str, Any]] = [{"id": o.id, "kind": o.kind, "color": o.color if isinstance(o.color, str) else list(o.color),
             "size": [round(v, 4) for v in o.extents], "pose": list(o.pose),
             **({"layout": o.layout.model_dump() if o.layout else None, "filled": spec.filled_holes(o)} if o.kind == "pegboard" else {})}
            for o in spec.objects]
    if json_out:
        emit_json({"scene": spec.name, "valid": True, "objects": rows})
        return
    t = Table(title=f"scene {_t(repr(spec.name))}: valid, {len(rows)} objects")
    for col in ("id", "kind", "color", "size (m)", "pose (x, y, z, yaw)", "board"):
        t.add_column(col)
    for r in rows:
        board = f"{r['layout']} filled={r['filled']}" if "layout" in r else ""
        t.add_row(*(_t(r[k]) for k in ("id", "kind", "color", "size", "pose")), _t(board))
    Console().print(t)


@scene_app.command("render")
def scene_render(
    file: Annotated[str, typer.Argument(help=SCENE_HELP)],
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("out/render"),
    camera: Annotated[str, typer.Option("--camera", help="wrist | overview")] = "wrist",
    pose: Annotated[str, typer.Option("--pose", help="Named arm pose to render from.")] = "observe",
    sensor: SensorOpt = None,
    sensor_seed: SensorSeedOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Render a scene: rgb.png, depth.png (colourised), depth.npy, state.json (the wrist camera
    through the sensor model), and depth_mm.png, intrinsics.yaml, camera_pose.yaml (what
    `semkin perceive --rgb ...` reads)."""
    from semkin.sim.render_files import render_scene_files
    from semkin.sim.scene_file import load_scene
    from semkin.sim.sensor import sensor_config

    scene_file = resolve_scene(file)
    cfg = sensor_config(sensor if sensor is not None else load_scene(scene_file).sensor, seed=sensor_seed)
    written = render_scene_files(scene_file, out, camera=camera, pose=pose, sensor=cfg)
    if json_out:
        emit_json({"out": str(out), "files": [str(p) for p in written]})
    else:
        console.print(f"[green]wrote[/green] {_t(', '.join(p.name for p in written))} to {_t(out)}")


# --- robot ------------------------------------------------------------------------------------
@robot_app.command("fk", context_settings={"allow_interspersed_args": True, "ignore_unknown_options": True})
def robot_fk(
    q: Annotated[list[float], typer.Argument(help="Six joint positions, rad (negative values are fine: fk 0 -1.57 1.57 ...).")],
    json_out: JsonOpt = False,
) -> None:
    """Forward kinematics: base_T_tool0 (and base_T_tcp) for six joint positions."""
    from semkin.robot import DEFAULT_ROBOT, fk

    if len(q) != 6:
        raise SemkinError(f"robot fk needs 6 joint positions, got {len(q)}")
    T = fk(q)
    tcp = T @ DEFAULT_ROBOT.tool0_T_tcp
    tool0_d, tcp_d = T.as_dict(), tcp.as_dict()
    if json_out:
        emit_json({"q": q, "base_T_tool0": tool0_d, "base_T_tcp": tcp_d})
    else:
        console.print(f"base_T_tool0 position {tool0_d['position']} quaternion (w,x,y,z) {tool0_d['quaternion']}")
        console.print(f"base_T_tcp   position {tcp_d['position']} quaternion (w,x,y,z) {tcp_d['quaternion']}")


@robot_app.command("poses")
def robot_poses(json_out: JsonOpt = False) -> None:
    """The named joint configurations (home, observe)."""
    from semkin.robot import DEFAULT_ROBOT

    poses = {k: list(v) for k, v in DEFAULT_ROBOT.named_poses.items()}
    if json_out:
        emit_json(poses)
    else:
        for k, v in poses.items():
            console.print(f"{k}: {v}")


@robot_app.command("urdf")
def robot_urdf_cmd(out: Annotated[Path | None, typer.Option("--out", help="Write the URDF here (default: stdout).")] = None
                   ) -> None:
    """The arm and gripper as URDF (ROS's UR frame and joint names; forward kinematics equals ours)."""
    from semkin.robot.urdf import robot_urdf

    text = robot_urdf()
    if out is None:
        sys.stdout.write(text)
        return
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    console.print(f"[green]wrote[/green] {out}")


# --- run and demo ------------------------------------------------------------------------------
DEMO_COMMANDS = (
    ("open_world", "open_world.yaml",
     "start from home, then press the red button, then pick the pen and place it on the white board, then return home"),
    ("pegboard_5x5", "pegboard_5x5.yaml", "fill the middle row"),
)


def _make_router(router: str, base_url: str | None, model: str | None, deadline_s: float | None = None,
                 **openai_options: Any) -> Any:
    """A router from CLI options; ``openai_options`` (api, marks, ...) apply to ``--router openai`` only."""
    from semkin.semantics import make_router

    cfg: dict[str, Any] = {}
    if router == "openai":
        cfg = {**openai_options, **({"base_url": base_url} if base_url else {}), **({"model": model} if model else {}),
               **({"deadline_s": deadline_s} if deadline_s is not None else {})}
    elif base_url or model or deadline_s is not None:
        raise SemkinError("--base-url, --model and --deadline-s are options of --router openai")
    return make_router(router, **cfg)


@app.command("run")
def run_cmd(
    command: Annotated[str | None, typer.Argument(help="The command, e.g. \"press the red button, then go home\" "
                                                  "(or --from-screen).")] = None,
    scene: Annotated[str | None, typer.Option("--scene", help=SCENE_HELP + " Default open_world; with --backend ur "
                                              "only for --host loopback or --camera sim.")] = None,
    from_screen: Annotated[bool, typer.Option("--from-screen", help="Read the command from the display in view (the "
                                              "largest bright panel framed by a dark bezel; signs and labels are "
                                              "never read) with the ocr extra, instead of COMMAND.")] = False,
    router: Annotated[str, typer.Option("--router", help=ROUTER_HELP)] = ROUTERS.names()[0],
    backend: Annotated[str, typer.Option("--backend", help=f"The robot. {BACKENDS.help()}.")] = BACKENDS.names()[0],
    camera: Annotated[str, typer.Option("--camera", help=f"The wrist camera. {CAMERAS.help()}.")] = "sim",
    camera_path: Annotated[Path | None, typer.Option("--camera-path", help="--camera file: the folder of recorded "
                                                     "frames (one frame's files, or sub-folders of frames).")] = None,
    hand_eye: Annotated[Path | None, typer.Option("--hand-eye", help="--camera file|realsense: the hand-eye file "
                                                  "(tool0_T_camera, YAML/JSON; README 'A real UR5e').")] = None,
    base_url: Annotated[str | None, typer.Option(help="openai router: server base URL, e.g. http://127.0.0.1:8000/v1.")] = None,
    model: Annotated[str | None, typer.Option(help="openai router: model name.")] = None,
    deadline_s: Annotated[float | None, typer.Option("--deadline-s", help="openai router: the most seconds routing may "
                                                     "take, re-asks and retries included (default 180).")] = None,
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("out/run"),
    video: Annotated[bool, typer.Option("--video", help="Also write video.gif of the overview camera.")] = False,
    record: Annotated[Path | None, typer.Option("--record", help="Also write a ROS 2 record (MCAP) to this .mcap file.")] = None,
    view: Annotated[bool, typer.Option("--view", help="Then serve the 3D browser view of the run (Ctrl-C ends it).")] = False,
    host: Annotated[str, typer.Option("--host", help="--backend ur: the controller's address, or 'loopback' (the "
                                      "scene's simulated arm behind a local RTDE + Hand-E controller); "
                                      "--view: address to bind (127.0.0.1 with --backend ur).")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", help="--view: port.")] = 8080,
    dry_run: Annotated[bool, typer.Option("--dry-run", help="--backend ur: check everything and write the commands "
                                          "to OUT/backend.json; nothing moves.")] = False,
    confirm: Annotated[bool, typer.Option("--confirm", help="--backend ur: ask before each step moves.")] = False,
    speed_scale: Annotated[float, typer.Option("--speed-scale", help="--backend ur: fraction of the planned speed "
                                               "(0 < s <= 1).")] = 0.25,
    sensor: SensorOpt = None,
    sensor_seed: SensorSeedOpt = None,
    views: ViewsOpt = "auto",
    json_out: JsonOpt = False,
) -> None:
    """Observe, perceive, route, plan the whole task, execute and verify it in the simulator
    (or on a UR5e + Hand-E: --backend ur --host ADDR).

    Writes observation.png, som.png, scene_facts.md, marks.json, plan.yaml, stage_tree.txt,
    trajectory.png, trajectory.json, video.gif (--video), backend.json (--backend ur) and report.json
    to OUT, and FILE.mcap (--record). report.json exists from the start and is rewritten at every
    phase and step. Exit code: 0 succeeded, 1 failed, 3 refused (2 is a usage error), 130 SIGINT,
    143 SIGTERM (the arm is stopped first)."""
    from semkin.app.orchestrator import RunOptions
    from semkin.app.scan import ScanConfig, parse_views
    from semkin.app.session import run_in_sim

    if (command is None) == (not from_screen):
        raise SemkinError("give a COMMAND or --from-screen (one of the two)")
    scan = ScanConfig(views=parse_views(views))
    BACKENDS.entry(backend)  # a typo lists the backends
    CAMERAS.entry(camera)
    if backend not in ("sim", "ur"):  # every registered backend needs its run session
        raise SemkinError(f"--backend {backend!r}: semkin run has sessions for 'sim' and 'ur' only")
    if backend == "sim" and (dry_run or confirm or speed_scale != 0.25):
        raise SemkinError("--dry-run, --confirm and --speed-scale are options of --backend ur")
    if backend == "sim" and camera != "sim":
        raise SemkinError(f"--camera {camera!r} needs --backend ur: the sim backend sees through its scene's "
                          "simulated wrist camera (--camera sim)")
    cam_cfg = _camera_config(camera, camera_path, hand_eye)
    if backend == "ur":
        if video or record is not None or sensor is not None or sensor_seed is not None or from_screen:
            raise SemkinError("--video, --record, --sensor, --sensor-seed and --from-screen are options of --backend sim")
        assert command is not None
        loopback = host == "loopback"
        if scene is not None and not loopback and camera != "sim":
            raise SemkinError(f"--scene {scene!r}: with --backend ur a scene is the loopback arm's world (--host "
                              f"loopback) or the stand-in camera's (--camera sim); --host {host!r} --camera {camera!r} "
                              "uses neither")
        scene_file = resolve_scene(scene or "open_world") if loopback or camera == "sim" else None
        r = _make_router(router, base_url, model, deadline_s=deadline_s)
        cfg = BACKENDS.config("ur", host="127.0.0.1" if loopback else host, speed_scale=speed_scale,
                              dry_run=dry_run)
        with console.status("starting") as status:
            report = _run_on_ur(scene_file, command, r, out, cfg, loopback=loopback, confirm=confirm,
                                on_phase=lambda p: status.update(f"{p} ..."), pause=status, camera=(camera, cam_cfg), scan=scan)
        if json_out:
            sys.stdout.write(redact(report.model_dump_json()) + "\n")
        else:
            _print_run(report, out)
        if view:
            _serve_view(out, "127.0.0.1", port)
        raise typer.Exit(report.exit_code)
    scene_file = resolve_scene(scene or "open_world")
    if deadline_s is not None and not (0 < deadline_s < float("inf")):
        raise SemkinError(f"--deadline-s must be a positive number of seconds, got {deadline_s}")
    if record is not None and record.suffix != ".mcap":
        raise SemkinError(f"--record {str(record)!r}: the file name must end in .mcap")
    r = _make_router(router, base_url, model, deadline_s=deadline_s)
    from semkin.app.interrupts import RunInterrupted

    interrupted: RunInterrupted | None = None
    try:
        with console.status("starting") as status:
            report = run_in_sim(scene_file, command, r, out, video=video, on_phase=lambda p: status.update(f"{p} ..."),
                                record=record, sensor=sensor, sensor_seed=sensor_seed, options=RunOptions(scan=scan))
    except RunInterrupted as e:  # the arm was stopped and report.json finalised; say so and exit 130 / 143
        if e.report is None:
            raise
        interrupted, report = e, e.report
    if json_out:
        sys.stdout.write(redact(report.model_dump_json()) + "\n")
    else:
        _print_run(report, out)
        if record is not None:
            console.print(f"  ROS 2 record: {record}")
    if interrupted is not None:
        raise typer.Exit(interrupted.exit_code)
    if view:
        _serve_view(out, host, port)
    raise typer.Exit(report.exit_code)


def _camera_config(camera: str, path: Path | None, hand_eye: Path | None) -> Any:
    """The camera's config from the CLI options; an option of another camera is an error."""
    if camera != "file" and path is not None:
        raise SemkinError(f"--camera-path is an option of --camera file (got --camera {camera!r})")
    if camera == "sim":
        if hand_eye is not None:
            raise SemkinError("--hand-eye is an option of --camera file|realsense: the simulated camera's mount is "
                              "the robot description's")
        return CAMERAS.config("sim")
    if camera == "file":
        if path is None:
            raise SemkinError("--camera file needs --camera-path DIR (a folder of recorded frames; README 'RGB-D files')")
        return CAMERAS.config("file", path=path, hand_eye=hand_eye)
    if hand_eye is None:
        raise SemkinError(f"--camera {camera} needs --hand-eye FILE: where the camera sits on the flange "
                          "(tool0_T_camera; README 'A real UR5e')")
    return CAMERAS.config(camera, hand_eye=hand_eye)


def _run_on_ur(scene_file: Path | None, command: str, router: Any, out: Path, cfg: Any, loopback: bool, confirm: bool,
               on_phase: Any, pause: Any, camera: tuple[str, Any] = ("sim", None), scan: Any = None) -> Any:
    """One run with the ``ur`` backend.

    The camera (``camera``: its registry name and config): ``file`` or ``realsense`` is a
    :class:`~semkin.execution.cameras.WristCamera`, each frame posed from the joints the
    controller reports and the hand-eye calibration, no scene needed; ``sim`` is the scene file's
    simulated wrist camera (with ``loopback`` and not a dry run: the loopback arm's own world; else a
    stand-in posed at the reported joints, in a dry run where the arm would be). ``loopback``: the
    scene's SimWorld runs behind a local RTDE + script + Hand-E controller (real time). A real
    controller runs only with --dry-run or --confirm, unless the camera is a live one (realsense)."""
    import numpy as np

    from semkin.app.orchestrator import Orchestrator, RunOptions
    from semkin.app.session import write_run_files
    from semkin.execution.base import Camera

    kind, cam_cfg = camera
    if not loopback and kind != "realsense" and not (cfg.dry_run or confirm):
        why = "recorded frames do not see the arm's world now" if kind == "file" else \
            "the camera is the scene file's stand-in"
        raise SemkinError(f"--host {cfg.host!r} --camera {kind}: a real arm runs only with --dry-run or --confirm "
                          f"({why}); see README, 'A real UR5e'")
    world = None
    ctrl = None
    if scene_file is not None:
        from semkin.sim.scene_file import load_scene
        from semkin.sim.world import SimWorld

        spec = load_scene(scene_file)
        world = SimWorld(spec)  # the loopback arm's world, and the sim camera's (in a dry run: posed where the arm would be)
        if loopback:
            from semkin.execution.ur_sim import LoopbackController

            ctrl = LoopbackController(world if not cfg.dry_run else SimWorld(spec)).start()
            cfg = cfg.model_copy(update={"rtde_port": ctrl.ports["rtde"], "script_port": ctrl.ports["script"],
                                         "gripper_port": ctrl.ports["gripper"]})

    def ask(summary: str) -> bool:
        pause.stop()
        try:
            return bool(typer.confirm(f"next step: {summary}. Move?", default=False, err=True))
        finally:
            pause.start()

    robot = BACKENDS.create("ur", cfg, confirm=ask if confirm else None)
    cam: Camera
    if kind != "sim":
        cam = CAMERAS.create(kind, cam_cfg, robot_state=robot.state)
    elif loopback and not cfg.dry_run:
        cam = CAMERAS.create("sim", cam_cfg, world=world)
    else:
        assert world is not None
        w = world

        class _StandIn(Camera):
            """The scene's wrist camera at the arm's reported joints (nothing in the scene moves)."""

            name = "scene-stand-in"

            def _connect(self) -> None: ...

            def _disconnect(self) -> None: ...

            def _observe(self) -> Any:
                q = robot.state().q
                if float(np.abs(w.arm_q() - q).max()) > 1e-6:
                    w.reset(q=q)
                return w.observation()

        cam = _StandIn()
    orch = Orchestrator(robot, cam, router, options=RunOptions(verify=not cfg.dry_run, **({"scan": scan} if scan else {})), on_phase=on_phase)
    try:
        with robot, cam:
            report = orch.run(command)
    finally:
        if ctrl is not None:
            ctrl.close()
            if ctrl.world is not world:
                ctrl.world.close()
        if world is not None:
            world.close()
    report.scene = None if scene_file is None else str(scene_file)
    out.mkdir(parents=True, exist_ok=True)
    try:
        write_run_files(out, report, orch, [])
    except Exception as e:  # the report must land even if a picture fails
        report.files.append(f"(pictures failed: {e})")
    ur = robot  # the UrBackend: what it sent (or would have sent) and what the controller reported
    (out / "backend.json").write_text(json.dumps({
        "backend": "ur", "host": "loopback" if loopback else cfg.host, "dry_run": cfg.dry_run,
        "speed_scale": cfg.speed_scale, "camera": kind,
        **({"camera_config": cam_cfg.model_dump(mode="json")} if cam_cfg is not None else {}),
        "commands": getattr(ur, "commands", []),
        "executions": [r.as_dict() for r in getattr(ur, "reports", [])]}, indent=2))
    report.files.append("backend.json")
    (out / "report.json").write_text(report.model_dump_json(indent=2))
    return report


@app.command("view")
def view_cmd(
    run_dir: Annotated[Path, typer.Argument(help="A run folder written by `semkin run` (report.json, marks.json, ...).")],
    host: Annotated[str, typer.Option("--host", help="Address to bind (127.0.0.1: this machine only).")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", help="Port.")] = 8080,
) -> None:
    """Serve a 3D browser view (viser) of a run: robot, marks, planning scene, trajectories, SoM image."""
    _serve_view(run_dir, host, port)


def _serve_view(run_dir: Path, host: str, port: int) -> None:
    from semkin.app.view import serve

    handle = serve(run_dir, host=host, port=port)
    console.print(f"view of {run_dir}: http://{host}:{handle.port}/ ({len(handle.mark_nodes())} marks, "
                  f"{len(handle.nodes)} scene nodes; Ctrl-C ends it)")
    try:
        handle.wait()
    except KeyboardInterrupt:
        pass
    finally:
        handle.stop()


def _print_run(report: Any, out: Path) -> None:
    colour = {"succeeded": "green", "refused": "yellow", "failed": "red"}.get(report.status, "yellow")
    source = " (read from the screen)" if report.command_source == "screen" else ""
    console.print(f"[bold {colour}]{report.status}[/bold {colour}]: {_t(repr(report.command))}{source}")
    if report.failure:
        console.print(f"  failed at [bold]{_t(report.failure.gate)}[/bold]: {_t(report.failure.message)}")
    if report.plan and report.plan.get("status") != "ok":
        console.print(f"  router: {_t(report.plan.get('status'))}: {_t(report.plan.get('reason'))}")
    for i, s in enumerate(report.steps, 1):
        slots = ", ".join(f"{k}={v}" for k, v in s.slots.items())
        mark = "[green]ok[/green]" if s.verified else ("[red]x[/red]" if s.verified is False else "-")
        if s.execution == "partial":
            mark = "[yellow]partly executed[/yellow]"
        console.print(f"  {i}. {_t(s.primitive)}({_t(slots)}) {mark} {_t(s.message)}")
    t = ", ".join(f"{k} {v:.0f} ms" for k, v in report.timings_ms.items())
    console.print(f"  timings: {_t(t)}")
    console.print(f"  files in {_t(out)}: {_t(', '.join(report.files))}, report.json")


@app.command("demo")
def demo(
    out: Annotated[Path, typer.Option("--out", help="Output directory for pictures and reports.")] = Path("out/demo"),
    video: Annotated[bool, typer.Option("--video/--no-video", help="Write video.gif of each run.")] = True,
    json_out: JsonOpt = False,
) -> None:
    """The main job: a multi-step open-world command and a pegboard command in the embedded simulator."""
    from semkin.app.session import run_in_sim, summary
    from semkin.semantics import make_router

    results: dict[str, Any] = {}
    for name, scene_file, command in DEMO_COMMANDS:
        with console.status(f"{name}: starting") as status:
            def phase(p: str, n: str = name) -> None:
                status.update(f"{n}: {p} ...")

            report = run_in_sim(scene_path(scene_file), command, make_router("rules"), out / name, video=video,
                                on_phase=phase)
        results[name] = {"command": command, "out": str(out / name), **summary(report)}
        if not json_out:
            _print_run(report, out / name)
    (out / "demo.json").write_text(json.dumps(results, indent=2, default=_json_default))
    if json_out:
        emit_json(results)
        return
    t = Table(title=f"semkin demo: reports and pictures in {out}")
    for col in ("scenario", "status", "steps", "what the simulator saw", "plan", "total"):
        t.add_column(col)
    for name, r in results.items():
        tm = r["timings_ms"]
        seen = [f"{b} pressed {n}x" for b, n in r["presses"].items() if n]
        seen += [f"{b}: {len(v['filled'])} holes filled" for b, v in r["pegboards"].items()]
        seen.append("arm home" if r["at_home"] else "arm not home")
        t.add_row(_t(name), _t(r["status"]), str(r["steps"]), _t(", ".join(seen)), f"{tm.get('plan', 0) / 1000:.2f} s",
                  f"{sum(tm.values()) / 1000:.1f} s")
    Console(width=max(100, Console().width)).print(t)
    if any(r["status"] != "succeeded" for r in results.values()):
        raise typer.Exit(1)


# --- perception -------------------------------------------------------------------------------
@app.command("perceive")
def perceive_cmd(
    scene: Annotated[str | None, typer.Option("--scene", help=SCENE_HELP + " Or give the four RGB-D files.")] = None,
    rgb: Annotated[Path | None, typer.Option("--rgb", help="Colour image (8-bit PNG/JPEG) instead of a scene.")] = None,
    depth: Annotated[Path | None, typer.Option("--depth", help="Depth registered to --rgb: 16-bit PNG in mm or float32 .npy in m.")] = None,
    intrinsics: Annotated[Path | None, typer.Option("--intrinsics", help="Intrinsics YAML/JSON (width, height, fx, fy, cx, cy, pixel_centers).")] = None,
    camera_pose: Annotated[Path | None, typer.Option("--camera-pose", help="world_T_camera YAML/JSON (position, quaternion w x y z).")] = None,
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("out/perceive"),
    labels: Annotated[str, typer.Option(help="Label style: numbers | letters.")] = "numbers",
    segmenter: Annotated[str, typer.Option(help=f"The segmenter. {SEGMENTERS.help()}.")] = SEGMENTERS.names()[0],
    weights: Annotated[Path | None, typer.Option(help="fastsam: path of the weights file.")] = None,
    sensor: SensorOpt = None,
    sensor_seed: SensorSeedOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Perceive one RGB-D frame and write observation.png, som.png, marks.json and scene_facts.md.

    The frame is the observe view of a scene (--scene) rendered in the simulator, or your own
    camera's: --rgb, --depth, --intrinsics and --camera-pose together (formats in the README)."""
    from semkin.perception import PerceptionConfig, perceive
    from semkin.perception.config import FastSAMConfig
    from semkin.perception.export import marks_json, write_scene

    SEGMENTERS.entry(segmenter)  # a typo lists the segmenters
    try:
        cfg = PerceptionConfig(labels=labels, segmenter=segmenter, fastsam=FastSAMConfig(weights=weights))  # type: ignore[arg-type]
    except ValueError as e:
        raise SemkinError(f"perceive: {e}") from None
    files = {"--rgb": rgb, "--depth": depth, "--intrinsics": intrinsics, "--camera-pose": camera_pose}
    given = [k for k, v in files.items() if v is not None]
    if scene is not None and given:
        raise SemkinError(f"perceive: --scene or the RGB-D files, not both (got --scene and {', '.join(given)})")
    if scene is None and len(given) != len(files):
        missing = [k for k, v in files.items() if v is None]
        raise SemkinError(f"perceive: give --scene FILE|NAME, or all of --rgb, --depth, --intrinsics, --camera-pose "
                          f"(missing {', '.join(missing)})")
    if scene is None:
        from semkin.execution.cameras import FileCamera

        assert rgb is not None and depth is not None and intrinsics is not None and camera_pose is not None
        with FileCamera(rgb, depth, intrinsics, camera_pose) as cam:
            obs = cam.observe()
        name = rgb.parent.name or rgb.stem
    else:
        from semkin.sim.scene_file import load_scene
        from semkin.sim.sensor import sensor_config
        from semkin.sim.world import SimWorld

        spec = load_scene(resolve_scene(scene))
        name = spec.name
        world = SimWorld(spec, sensor=sensor_config(sensor if sensor is not None else spec.sensor, seed=sensor_seed))
        try:
            world.reset(q=world.robot.named_pose("observe"))
            world.run_for(0.3)
            obs = world.observation()
        finally:
            world.close()
    result = perceive(obs, cfg)
    paths = write_scene(result, out)
    if json_out:
        emit_json({"scene": name, "out": str(out), "files": [str(p) for p in paths],
                   **marks_json(result, with_masks=False)})
        return
    from semkin.perception.facts import scene_facts

    t = Table(title=f"{_t(name)}: {len(result.marks)} marks in {1000 * result.timings_s['total']:.0f} ms")
    for col in ("id", "shape", "colour", "size (cm)", "position (m)", "board", "index", "filled"):
        t.add_column(col)
    for r in scene_facts(result):
        t.add_row(str(r["id"]), _t(r["shape"]), _t(r["color"]), " x ".join(f"{v:g}" for v in r["size_cm"]),
                  ", ".join(f"{v:.3f}" for v in r["position_m"]), str(r.get("board") or ""),
                  str(r.get("index") or ""), "" if "filled" not in r else ("yes" if r["filled"] else "no"))
    Console().print(t)
    console.print(f"[green]wrote[/green] {_t(', '.join(p.name for p in paths))} to {_t(out)}")


# --- bench ------------------------------------------------------------------------------------
SeedOpt = Annotated[int, typer.Option("--seed", help="Seed of every random generator.")]
BenchSensorOpt = Annotated[str, typer.Option("--sensor", help="Wrist camera model: ideal | realistic (seeded per scene from --seed).")]


def _sensor_name(name: str) -> str:
    from semkin.sim.sensor import sensor_config

    sensor_config(name)  # a clear error for an unknown name
    return name


@bench_app.command("sim")
def bench_sim(json_out: JsonOpt = False, seed: SeedOpt = 0,
              repeats: Annotated[int, typer.Option(help="Repetitions per measurement.")] = 20,
              sensor: BenchSensorOpt = "ideal") -> None:
    """Scene build time, wrist observation (RGB + depth through the sensor model) time, physics real-time factor."""
    from semkin.bench.sim_bench import run_sim_bench

    res = run_sim_bench(seed=seed, repeats=repeats, sensor=_sensor_name(sensor))
    if json_out:
        emit_json(res)
    else:
        _print_bench(res)


@bench_app.command("screen")
def bench_screen(json_out: JsonOpt = False, seed: SeedOpt = 0,
                 trials: Annotated[int, typer.Option(help="Rendered scenes with a random command on a turned screen.")] = 12,
                 sensor: BenchSensorOpt = "ideal") -> None:
    """Reading the command on a screen (--from-screen): exact reads, no display without the screen, ms per frame."""
    from semkin.bench.screen_bench import run_screen_bench

    res = run_screen_bench(seed=seed, trials=trials, sensor=_sensor_name(sensor))
    if json_out:
        emit_json(res)
    else:
        _print_bench(res)


@bench_app.command("router")
def bench_router(json_out: JsonOpt = False, seed: SeedOpt = 0,
                 per_family: Annotated[int, typer.Option(help="Generated commands per family.")] = 30,
                 router: Annotated[str, typer.Option(help=ROUTER_HELP)] = ROUTERS.names()[0],
                 base_url: Annotated[str | None, typer.Option(help="openai: server root, e.g. http://127.0.0.1:8000/v1")] = None,
                 model: Annotated[str | None, typer.Option(help="openai: model name")] = None,
                 api: Annotated[str, typer.Option(help="openai: openai | ollama")] = "openai",
                 marks: Annotated[bool, typer.Option("--marks/--no-marks", help="openai: Set-of-Mark ids, or points")] = True,
                 corpus: Annotated[str | None, typer.Option(
                     help="dev | held: score on the independent command corpus (simulated, perceived scenes) "
                          "instead of generated commands")] = None,
                 failures: Annotated[int, typer.Option(
                     help="--corpus dev: how many failures to list (taken in turn from each class)")] = 30,
                 views: Annotated[str, typer.Option(
                     help="--corpus: how each scene is observed: auto (the workspace scan, as semkin run) | 1 (the "
                          "observe view) | N")] = "auto",
                 ) -> None:
    """Routers on generated commands per family (or on the command corpus with --corpus): translation
    accuracy (symbolic goal reached), refusals, wrong ok, latency."""
    r = _make_router(router, base_url, model, api=api, marks=marks)
    if corpus is not None:
        from semkin.app.scan import parse_views
        from semkin.bench.corpus_bench import SPLITS, run_corpus_bench, table_rows

        if corpus not in SPLITS:
            raise SemkinError(f"--corpus {corpus!r}: splits are {', '.join(SPLITS)}")
        res = run_corpus_bench(corpus, router=r, seed=seed, max_failures=failures, views=parse_views(views))
        if json_out:
            emit_json(res)
            return
        t = Table(title=f"router {res['router']} on the {corpus} corpus ({res['entries']} entries, seed {res['seed']})")
        for col in ("class", "n", "translation", "refusal", "exact status", "wrong ok", "perception failures",
                    "latency ms (median / p95)"):
            t.add_column(col)
        for row in table_rows(res):
            t.add_row(*row)
        Console().print(t)
        b = Table(title="budgets (issue 13, binding on held)")
        for col in ("budget", "target", "measured", "met"):
            b.add_column(col)
        for name, v in res["budgets"].items():
            b.add_row(name, v["budget"], json.dumps(v.get("measured", v.get("below"))), "yes" if v["met"] else "NO")
        Console().print(b)
        for f in res.get("failures", []):
            Console().print(f"[bold]{f['id']}[/bold] ({f['class']}, expect {f['expect']}{', WRONG OK' if f['wrong_ok'] else ''}): "
                            f"{f['command']!r}\n    router: {f['answer']}\n    why: {f['why']}")
        return
    from semkin.bench.router_bench import run_router_bench

    res = run_router_bench(seed=seed, per_family=per_family, router=r)
    if json_out:
        emit_json(res)
    else:
        _print_bench(res)


@bench_app.command("motion")
def bench_motion(json_out: JsonOpt = False, seed: SeedOpt = 0,
                 queries: Annotated[int, typer.Option(help="Random joint-space queries in a cluttered scene.")] = 200,
                 trials: Annotated[int, typer.Option(help="Random pick-and-place tasks (planned and executed).")] = 50,
                 execute: Annotated[bool, typer.Option("--execute/--no-execute",
                                                       help="Execute pick-and-place plans in physics.")] = True,
                 task_trials: Annotated[int, typer.Option(help="Whole runs per task family (0 skips the tasks "
                                                               "section).")] = 10,
                 task_families: Annotated[str, typer.Option(help="Comma-separated task families to run (default: "
                                                                 "all).")] = "",
                 views: ViewsOpt = "auto") -> None:
    """Joint-space planning in clutter; pick-and-place planned as one task and executed in physics;
    whole task runs in physics (45 mm cubes, three objects into a bowl, pushes, place_at, towers,
    recovery under injected faults), observed by the workspace scan (--views)."""
    from semkin.app.scan import parse_views
    from semkin.bench.motion_bench import run_motion_bench

    only = tuple(f.strip() for f in task_families.split(",") if f.strip())
    res = run_motion_bench(seed=seed, queries=queries, trials=trials, execute=execute, task_trials=task_trials,
                           task_families=only, views=parse_views(views))
    if json_out:
        emit_json(res)
    else:
        _print_bench(res)


@bench_app.command("perception")
def bench_perception(json_out: JsonOpt = False, seed: SeedOpt = 0,
                     scenes: Annotated[int, typer.Option(help="Random scenes besides the examples.")] = 50,
                     boards: Annotated[int, typer.Option(help="Random board scenes (any colour, yaw, layout) besides those.")] = 30,
                     meshes: Annotated[int, typer.Option(help="Random scenes with irregular (mesh) objects besides those.")] = 10,
                     workspace: Annotated[int, typer.Option(help="Random scenes over the whole workspace (edges, "
                                                            "partial objects) besides those.")] = 20,
                     sensor: BenchSensorOpt = "ideal", views: Annotated[str, typer.Option(
                         "--views", help="1: the observe view alone; auto, 2, 3, 4, 5, 6, 8, 9: a fused workspace scan.")] = "1") -> None:
    """Perception against the simulator's ground truth: detection and IoU, position and size error,
    colour and shape accuracy, hole indices, time per frame on one core; per-kind and per-family
    breakdowns; with --views N also duplicates and partial objects of the fused scan."""
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    import cv2

    cv2.setNumThreads(1)
    from semkin.app.scan import parse_views
    from semkin.bench.perception_bench import run_perception_bench

    res = run_perception_bench(seed=seed, n_random=scenes, sensor=_sensor_name(sensor), n_boards=boards, n_meshes=meshes,
                               views=parse_views(views), n_workspace=workspace)
    if json_out:
        emit_json(res)
        return
    per_kind = res.pop("per_kind")
    hole_groups = {g: res.pop(f"holes_per_{g}") for g in ("layout", "board_color", "yaw_bucket")}
    _print_bench(res)
    t = Table(title="perception per kind")
    cols = ("objects", "detected_frac", "mean_iou", "position_error_median_mm", "size_error_median_mm",
            "color_accuracy", "shape_accuracy")
    t.add_column("kind")
    for c in cols:
        t.add_column(c)
    for k, v in per_kind.items():
        t.add_row(k, *[str(v[c]) for c in cols])
    Console().print(t)
    for g, holes in hole_groups.items():
        t = Table(title=f"holes per {g.replace('_', ' ')}")
        for c in (g, "holes", "index_accuracy", "filled_accuracy", "position_error_median_mm"):
            t.add_column(c)
        for k, v in holes.items():
            t.add_row(k, str(v["holes"]), str(v["index_accuracy"]), str(v["filled_accuracy"]), str(v["position_error_median_mm"]))
        Console().print(t)


ExecutorOpt = Annotated[str, typer.Option("--executor", help="Where trials run: local (a process pool) | ray "
                                           "(Ray tasks; needs the `ray` extra). Records do not depend on it.")]
AddressOpt = Annotated[str | None, typer.Option("--address", help="--executor ray: the Ray cluster (e.g. ray://HOST:10001, "
                                                "auto); default: a local Ray instance with --workers CPUs.")]
ResumeOpt = Annotated[bool, typer.Option("--resume", help="Skip the trials already in OUT/trials.jsonl (refused if it "
                                         "was made with other options).")]
ProgressOpt = Annotated[bool | None, typer.Option("--progress/--no-progress", help="Progress bar with ETA on stderr "
                                                  "(default: when stderr is a terminal).")]


@contextmanager
def _progress(label: str, enabled: bool | None) -> Iterator[Any]:
    """A ``progress(done, total, record)`` callback drawing a bar with ETA on stderr (``enabled``
    None: when stderr is a terminal), or None."""
    if enabled is None:
        enabled = sys.stderr.isatty()
    if not enabled:
        yield None
        return
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                   TextColumn("ETA"), TimeRemainingColumn(), TextColumn("{task.fields[last]}"),
                   console=Console(stderr=True, force_terminal=True), transient=False)
    task: list[Any] = []

    def progress(done: int, total: int, rec: dict[str, Any] | None) -> None:
        if not task:  # the first call: resumed trials count as done, not into the rate
            task.append(bar.add_task(label, total=total, completed=done, last=""))
            return
        last = "" if rec is None else escape(f"{rec.get('trial_id', '')}: {rec.get('category', '')}")
        bar.update(task[0], completed=done, last=last)

    with bar:
        yield progress


@bench_app.command("paper")
def bench_paper(
    json_out: JsonOpt = False,
    seed: SeedOpt = 0,
    trials: Annotated[int, typer.Option(help="Trials per scenario family (the paper: 30).")] = 30,
    workers: Annotated[int, typer.Option(help="Worker processes; --executor ray: its CPUs / trials in flight (results do not depend on it).")] = 2,
    router: Annotated[str, typer.Option(help=ROUTER_HELP)] = ROUTERS.names()[0],
    base_url: Annotated[str | None, typer.Option(help="openai router: server base URL.")] = None,
    model: Annotated[str | None, typer.Option(help="openai router: model name.")] = None,
    marks: Annotated[bool, typer.Option("--marks/--no-marks", help="Ablation: send the VLM the unmarked image.")] = True,
    out: Annotated[Path, typer.Option(help="Output directory: trials.jsonl, report.md, gates.png, summary.json.")] = Path("out/bench_paper"),
    sensor: BenchSensorOpt = "ideal",
    record: Annotated[bool, typer.Option("--record", help="Failed trials also write a ROS 2 record (MCAP) to OUT/records/.")] = False,
    executor: ExecutorOpt = "local",
    address: AddressOpt = None,
    resume: ResumeOpt = False,
    progress_bar: ProgressOpt = None,
    families: Annotated[str, typer.Option(help="'paper' (open_world, pegboard), 'all', 'wide' (all but the paper's "
                                                "two), or a comma-separated list of family names.")] = "paper",
    commands: Annotated[str, typer.Option(help="Wording: 'template' (the generators') or 'corpus' (the dev corpus's, "
                                                "where an entry matches the family).")] = "template",
    views: Annotated[str, typer.Option("--views", help="'family' (the workspace scan for the families whose objects or "
                                       "targets lie outside the observe view: corners, positions, offsets, spread; "
                                       "the observe view for the others), or 1, auto, 2-9 for every trial.")] = "family",
) -> None:
    """The paper's study: open-world and pegboard scenarios (and the wider families) with
    perception, translation, execution and pipeline gates; prints the per-family table."""
    from semkin.bench.executor import make_executor
    from semkin.bench.paper import parse_families, run_paper

    ROUTERS.entry(router)  # a typo lists the routers before any worker starts
    cfg = {k: v for k, v in {"base_url": base_url, "model": model}.items() if v}
    ex = make_executor(executor, workers=workers, address=address)
    with _progress("bench paper", progress_bar) as progress:
        res = run_paper(seed=seed, trials=trials, workers=workers, router=router, router_config=cfg, marks=marks,
                        out=out, progress=progress, sensor=_sensor_name(sensor), record=record, executor=ex,
                        resume=resume, families=parse_families(families), commands=commands,
                        views=views)
    if json_out:
        emit_json(res)
        return
    t = Table(title=f"semkin bench paper (seed {seed}, {trials} per family, {res['wall_s']} s)")
    for col in ("family", "end to end", "95% CI", "perception", "translation", "execution", "pipeline ok",
                "paper end to end"):
        t.add_column(col)
    for k, row in res["table"].items():
        paper = res["paper"].get(k)
        ci = row["end_to_end_ci95"]
        t.add_row(k, f"{row['end_to_end_count']}", f"{100 * ci[0]:.0f}-{100 * ci[1]:.0f}%" if ci else "n/a",
                  row["perception_count"], row["translation_count"], row["execution_count"], row["pipeline_count"],
                  f"{paper['end_to_end'][0]}/{paper['end_to_end'][1]}" if paper else "")
    Console().print(t)
    console.print(f"report: {_t(out / 'report.md')}, chart: {_t(out / 'gates.png')}")


def _csv(option: str, text: str, kind: type) -> tuple[Any, ...]:
    try:
        vals = tuple(kind(v.strip()) for v in text.split(",") if v.strip())
    except ValueError:
        raise SemkinError(f"{option} {text!r}: a comma-separated list of {kind.__name__} values") from None
    if not vals:
        raise SemkinError(f"{option} {text!r}: give at least one value")
    return vals


@bench_app.command("executor")
def bench_executor(json_out: JsonOpt = False, seed: SeedOpt = 0,
                   jobs: Annotated[int, typer.Option(help="No-op jobs per executor and repeat.")] = 8,
                   workers: Annotated[int, typer.Option(help="Worker processes / Ray CPUs.")] = 2,
                   repeats: Annotated[int, typer.Option(help="Repetitions (medians are reported).")] = 2) -> None:
    """What --executor local|ray costs around a trial: Ray's start-up and shutdown, per-job overhead of
    a fresh process per job on each (needs the `ray` extra)."""
    from semkin.bench.executor_bench import run_executor_bench

    res = run_executor_bench(jobs=jobs, workers=workers, repeats=repeats, seed=seed)
    if json_out:
        emit_json(res)
    else:
        _print_bench(res)


@bench_app.command("sweep")
def bench_sweep(
    json_out: JsonOpt = False,
    levels: Annotated[str, typer.Option(help="Sensor noise levels, comma-separated (0 = ideal, 1 = realistic, "
                                             "L = L x the realistic model's magnitudes).")] = "0,0.5,1,2,3",
    seeds: Annotated[str, typer.Option(help="Trial seeds, comma-separated (10 was never used for debugging).")] = "10",
    families: Annotated[str | None, typer.Option(help="Trial families, comma-separated (default: all).")] = None,
    trials: Annotated[int, typer.Option(help="Trials per family and seed (the same ones at every level).")] = 3,
    workers: Annotated[int, typer.Option(help="Worker processes / Ray CPUs (results do not depend on it).")] = 2,
    router: Annotated[str, typer.Option(help=ROUTER_HELP)] = ROUTERS.names()[0],
    out: Annotated[Path, typer.Option(help="Output directory: trials.jsonl, sweep.json, sweep.png.")] = Path("out/bench_sweep"),
    executor: ExecutorOpt = "local",
    address: AddressOpt = None,
    resume: ResumeOpt = False,
    progress_bar: ProgressOpt = None,
) -> None:
    """Robustness: end-to-end success of the paper trials against the sensor's noise level
    (levels x seeds x families); writes sweep.json and the plot sweep.png."""
    from semkin.bench.executor import make_executor
    from semkin.bench.scenarios import FAMILIES
    from semkin.bench.sweep import run_sweep

    ROUTERS.entry(router)
    fams = FAMILIES if families is None else _csv("--families", families, str)
    ex = make_executor(executor, workers=workers, address=address)
    with _progress("bench sweep", progress_bar) as progress:
        res = run_sweep(levels=_csv("--levels", levels, float), seeds=_csv("--seeds", seeds, int), families=fams,
                        trials=trials, router=router, executor=ex, out=out, resume=resume, progress=progress)
    if json_out:
        emit_json(res)
        return
    t = Table(title=f"semkin bench sweep (seeds {seeds}, {trials} per family and seed, {res['wall_s']} s)")
    for col in ("noise level", *[f.replace("_", " ") for f in fams], "overall", "overall 95% interval"):
        t.add_column(col)
    for lv, row in res["by_level"].items():
        lo, hi = row["overall"]["end_to_end_wilson95"]
        t.add_row(lv, *[row[f]["end_to_end_count"] for f in fams], row["overall"]["end_to_end_count"], f"{lo:.2f}-{hi:.2f}")
    Console().print(t)
    console.print(f"sweep: {_t(out / 'sweep.json')}, plot: {_t(out / 'sweep.png')}")


def _print_bench(res: dict[str, Any]) -> None:
    t = Table(title=res.get("bench", "bench"))
    t.add_column("metric")
    t.add_column("value")
    for k, v in res.items():
        t.add_row(_t(k), _t(json.dumps(v, default=_json_default) if not isinstance(v, str) else v))
    Console().print(t)


def main() -> None:
    """Entry point. A SemkinError is one line on stderr (``-v``: with the traceback), JSON on stdout
    under ``--json``, and exit code 1."""
    from semkin.app.interrupts import RunInterrupted

    try:
        app()
    except RunInterrupted as e:  # e.g. Ctrl-C in `semkin demo`: the arm was stopped, the run recorded
        console.print(f"[red]interrupted[/red] by {e.signal.name}", soft_wrap=True)
        raise SystemExit(e.exit_code) from None
    except SemkinError as e:
        msg = redact(str(e))
        if "--json" in sys.argv[1:]:
            emit_json({"error": type(e).__name__, "message": msg})
        if _VERBOSE:
            import traceback

            sys.stderr.write(redact(traceback.format_exc()))
        line = " | ".join(ln.strip() for ln in msg.splitlines() if ln.strip())
        console.print(f"[red]error:[/red] {_t(type(e).__name__)}: {_t(line)}", markup=True, soft_wrap=True)
        raise SystemExit(1) from None


if __name__ == "__main__":
    main()
