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
from semkin.execution.registry import BACKENDS  # noqa: E402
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
    command: Annotated[str, typer.Argument(help="The command, e.g. \"press the red button, then go home\".")],
    scene: Annotated[str, typer.Option("--scene", help=SCENE_HELP)] = "open_world",
    router: Annotated[str, typer.Option("--router", help=ROUTER_HELP)] = ROUTERS.names()[0],
    backend: Annotated[str, typer.Option("--backend", help=f"The robot. {BACKENDS.help()}.")] = BACKENDS.names()[0],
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

    scan = ScanConfig(views=parse_views(views))
    BACKENDS.entry(backend)  # a typo lists the backends
    if backend not in ("sim", "ur"):  # every registered backend needs its run session
        raise SemkinError(f"--backend {backend!r}: semkin run has sessions for 'sim' and 'ur' only")
    if backend == "sim" and (dry_run or confirm or speed_scale != 0.25):
        raise SemkinError("--dry-run, --confirm and --speed-scale are options of --backend ur")
    scene_file = resolve_scene(scene)
    if backend == "ur":
        if video or record is not None or sensor is not None or sensor_seed is not None:
            raise SemkinError("--video, --record, --sensor and --sensor-seed are options of --backend sim")
        r = _make_router(router, base_url, model, deadline_s=deadline_s)
        cfg = BACKENDS.config("ur", host="127.0.0.1" if host == "loopback" else host, speed_scale=speed_scale,
                              dry_run=dry_run)
        with console.status("starting") as status:
            report = _run_on_ur(scene_file, command, r, out, cfg, loopback=host == "loopback", confirm=confirm,
                                on_phase=lambda p: status.update(f"{p} ..."), pause=status, scan=scan)
        if json_out:
            sys.stdout.write(redact(report.model_dump_json()) + "\n")
        else:
            _print_run(report, out)
        if view:
            _serve_view(out, "127.0.0.1", port)
        raise typer.Exit(report.exit_code)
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


def _run_on_ur(scene_file: Path, command: str, router: Any, out: Path, cfg: Any, loopback: bool, confirm: bool,
               on_phase: Any, pause: Any, scan: Any = None) -> Any:
    """One run with the ``ur`` backend. The camera: semkin has no real-camera seam yet, so the scene
    file's simulated wrist camera stands in, posed at the arm's reported joints (in a dry run: where
    the arm would be). ``loopback``: the scene's SimWorld runs behind a local RTDE + script + Hand-E
    controller (real time) and, unless a dry run, the camera sees that same world. A real
    controller runs only with --dry-run or --confirm."""
    import numpy as np

    from semkin.app.orchestrator import Orchestrator, RunOptions
    from semkin.app.session import write_run_files
    from semkin.execution.base import Camera
    from semkin.execution.sim import SimCamera
    from semkin.sim.scene_file import load_scene
    from semkin.sim.world import SimWorld

    if not loopback and not (cfg.dry_run or confirm):
        raise SemkinError(f"--host {cfg.host!r}: a real arm runs only with --dry-run or --confirm (the camera is "
                          "the scene file's stand-in until a real camera seam exists); see README, 'A real UR5e'")
    spec = load_scene(scene_file)
    world = SimWorld(spec)  # the camera's world (in a dry run, posed where the arm would be)
    ctrl = None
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

    class _StandIn(Camera):
        """The scene's wrist camera at the arm's reported joints (nothing in the scene moves)."""

        name = "scene-stand-in"

        def _connect(self) -> None: ...

        def _disconnect(self) -> None: ...

        def _observe(self) -> Any:
            q = robot.state().q
            if float(np.abs(world.arm_q() - q).max()) > 1e-6:
                world.reset(q=q)
            return world.observation()

    camera: Camera = SimCamera(world) if loopback and not cfg.dry_run else _StandIn()
    orch = Orchestrator(robot, camera, router, options=RunOptions(verify=not cfg.dry_run, **({"scan": scan} if scan else {})),
                        on_phase=on_phase)
    try:
        with robot, camera:
            report = orch.run(command)
    finally:
        if ctrl is not None:
            ctrl.close()
            if ctrl.world is not world:
                ctrl.world.close()
        world.close()
    report.scene = str(scene_file)
    out.mkdir(parents=True, exist_ok=True)
    try:
        write_run_files(out, report, orch, [])
    except Exception as e:  # the report must land even if a picture fails
        report.files.append(f"(pictures failed: {e})")
    ur = robot  # the UrBackend: what it sent (or would have sent) and what the controller reported
    (out / "backend.json").write_text(json.dumps({
        "backend": "ur", "host": "loopback" if loopback else cfg.host, "dry_run": cfg.dry_run,
        "speed_scale": cfg.speed_scale, "commands": getattr(ur, "commands", []),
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
    console.print(f"[bold {colour}]{report.status}[/bold {colour}]: {_t(repr(report.command))}")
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
                 ) -> None:
    """Routers on generated commands per family (or on the command corpus with --corpus): translation
    accuracy (symbolic goal reached), refusals, wrong ok, latency."""
    r = _make_router(router, base_url, model, api=api, marks=marks)
    if corpus is not None:
        from semkin.bench.corpus_bench import SPLITS, run_corpus_bench, table_rows

        if corpus not in SPLITS:
            raise SemkinError(f"--corpus {corpus!r}: splits are {', '.join(SPLITS)}")
        res = run_corpus_bench(corpus, router=r, seed=seed)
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
                 views: ViewsOpt = "auto") -> None:
    """Joint-space planning in clutter; pick-and-place planned as one task and executed in physics;
    whole task runs in physics (45 mm cubes, three objects into a bowl, pushes, place_at), observed
    by the workspace scan (--views)."""
    from semkin.app.scan import parse_views
    from semkin.bench.motion_bench import run_motion_bench

    res = run_motion_bench(seed=seed, queries=queries, trials=trials, execute=execute, task_trials=task_trials,
                           views=parse_views(views))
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


@bench_app.command("paper")
def bench_paper(
    json_out: JsonOpt = False,
    seed: SeedOpt = 0,
    trials: Annotated[int, typer.Option(help="Trials per scenario family (the paper: 30).")] = 30,
    workers: Annotated[int, typer.Option(help="Worker processes (results do not depend on it).")] = 2,
    router: Annotated[str, typer.Option(help=ROUTER_HELP)] = ROUTERS.names()[0],
    base_url: Annotated[str | None, typer.Option(help="openai router: server base URL.")] = None,
    model: Annotated[str | None, typer.Option(help="openai router: model name.")] = None,
    marks: Annotated[bool, typer.Option("--marks/--no-marks", help="Ablation: send the VLM the unmarked image.")] = True,
    out: Annotated[Path, typer.Option(help="Output directory: trials.jsonl, report.md, gates.png, summary.json.")] = Path("out/bench_paper"),
    sensor: BenchSensorOpt = "ideal",
    record: Annotated[bool, typer.Option("--record", help="Failed trials also write a ROS 2 record (MCAP) to OUT/records/.")] = False,
) -> None:
    """The paper's study: open-world and pegboard scenarios with perception, translation and
    execution gates; prints the paper's table for this run."""
    from semkin.bench.paper import run_paper

    ROUTERS.entry(router)  # a typo lists the routers before any worker starts
    cfg = {k: v for k, v in {"base_url": base_url, "model": model}.items() if v}
    with console.status("bench paper") as status:
        def progress(n: int, total: int, rec: dict[str, Any]) -> None:
            status.update(f"bench paper: {n}/{total} trials ({rec['family']} {rec['index']}: {rec['category']})")

        res = run_paper(seed=seed, trials=trials, workers=workers, router=router, router_config=cfg, marks=marks,
                        out=out, progress=progress, sensor=_sensor_name(sensor), record=record)
    if json_out:
        emit_json(res)
        return
    t = Table(title=f"semkin bench paper (seed {seed}, {trials} per scenario, {res['wall_s']} s)")
    for col in ("scenario", "end to end", "perception", "translation", "execution", "paper end to end"):
        t.add_column(col)
    for k, row in res["table"].items():
        a, b = res["paper"][k]["end_to_end"]
        t.add_row(k, f"{row['end_to_end_count']}", row["perception_count"], row["translation_count"],
                  row["execution_count"], f"{a}/{b}")
    Console().print(t)
    console.print(f"report: {_t(out / 'report.md')}, chart: {_t(out / 'gates.png')}")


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
