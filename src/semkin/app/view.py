"""The browser view of a run (viser): the workcell, the robot, every mark with its frame and label,
the planning scene, the planned / executed / measured trajectories with a time slider that moves
the robot, and the Set-of-Mark image beside it.

It reads only the run folder (``semkin run --out DIR``): ``marks.json`` (marks, camera),
``trajectory.json`` (trajectories, planning scene), ``report.json`` (command, status),
``som.png`` / ``after_som.png``. The robot's geometry is the robot description's own MJCF
(capsules, cylinders, boxes), placed by forward kinematics. The server binds to 127.0.0.1 unless
told otherwise.

Scene tree: ``/workcell/...``, ``/robot/<body>/g<k>``, ``/marks/mark_<id>`` (frame) with
``/label`` and ``/body``, ``/planning_scene/<id>``, ``/trajectories/<name>``, ``/camera``.
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
import threading
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.app.records import link_poses, mark_rgb
from semkin.core.errors import SemkinError, choices
from semkin.core.se3 import SE3, matrix_to_quat
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription
from semkin.robot.kinematics import fk

log = logging.getLogger(__name__)

Array = NDArray[np.float64]
TRAJECTORIES = ("executed", "planned", "measured")


# --- the run folder --------------------------------------------------------------------------
@dataclass
class Timeline:
    """One trajectory to play: ``times_s`` (N,) from 0, ``q`` (N, 6), ``gripper_m`` (N,)."""

    times_s: Array
    q: Array
    gripper_m: Array

    @property
    def duration_s(self) -> float:
        return float(self.times_s[-1]) if len(self.times_s) else 0.0

    def at(self, t_s: float) -> tuple[Array, float]:
        q = np.array([np.interp(t_s, self.times_s, self.q[:, j]) for j in range(self.q.shape[1])])
        k = int(np.clip(np.searchsorted(self.times_s, t_s, side="right") - 1, 0, len(self.times_s) - 1))
        return q, float(self.gripper_m[k])


@dataclass
class RunData:
    run_dir: Path
    report: dict[str, Any]
    marks: list[dict[str, Any]]
    world_T_camera: SE3 | None
    K: Array | None
    images: dict[str, NDArray[np.uint8]]
    timelines: dict[str, Timeline]
    planning_scene: list[dict[str, Any]]


def _parts_timeline(parts: list[dict[str, Any]]) -> Timeline | None:
    ts: list[Array] = []
    qs: list[Array] = []
    gs: list[Array] = []
    t0 = 0.0
    for p in parts:
        t = np.asarray(p["times_s"], float)
        if len(t) == 0:
            continue
        ts.append(t0 + t)
        qs.append(np.asarray(p["q"], float))
        gs.append(np.full(len(t), float(p.get("gripper_m", 0.0))))
        t0 += float(t[-1])
    if not ts:
        return None
    return Timeline(np.concatenate(ts), np.concatenate(qs), np.concatenate(gs))


def load_run(run_dir: str | Path) -> RunData:
    """Read a run folder; a missing or unreadable file is an error naming it."""
    d = Path(run_dir)
    if not d.is_dir():
        raise SemkinError(f"run folder {str(d)!r} does not exist (write one with `semkin run --out DIR`)")

    def read_json(name: str, required: bool) -> dict[str, Any] | None:
        p = d / name
        if not p.is_file():
            if required:
                raise SemkinError(f"run folder {str(d)!r} has no {name} (written by `semkin run --out DIR`)")
            return None
        try:
            data = json.loads(p.read_text())
        except json.JSONDecodeError as e:
            raise SemkinError(f"{p}: not valid JSON: {e}") from None
        if not isinstance(data, dict):
            raise SemkinError(f"{p}: expected a JSON object")
        return data

    report = read_json("report.json", required=True) or {}
    marks_file = read_json("marks.json", required=False) or {}
    traj = read_json("trajectory.json", required=False) or {}
    cam = marks_file.get("camera", {})
    camera_image = "observation.png"
    if marks_file.get("views"):  # a fused scan: the image is top-down; show the first wrist view's camera
        cam = marks_file["views"][0].get("camera", {})
        camera_image = str(marks_file["views"][0].get("image", "view_0.png"))
    world_T_camera = None
    if "world_T_camera" in cam:
        world_T_camera = SE3.from_quat(cam["world_T_camera"]["position"], cam["world_T_camera"]["quaternion"])
    images: dict[str, NDArray[np.uint8]] = {}
    for name in dict.fromkeys(("som.png", "after_som.png", "observation.png", camera_image)):
        if (d / name).is_file():
            import imageio.v3 as iio

            images[name] = np.asarray(iio.imread(d / name))[..., :3]
    timelines: dict[str, Timeline] = {}
    for name in ("executed", "planned"):
        tl = _parts_timeline(traj.get(name) or [])
        if tl is not None:
            timelines[name] = tl
    m = traj.get("measured")
    if m and m.get("times_s"):
        t = np.asarray(m["times_s"], float)
        timelines["measured"] = Timeline(t - t[0], np.asarray(m["q"], float), np.asarray(m["gripper_m"], float))
    if camera_image in images:
        images["camera"] = images[camera_image]
    return RunData(d, report, list(marks_file.get("marks", [])), world_T_camera,
                   np.asarray(cam["K"], float) if "K" in cam else None, images, timelines,
                   list(traj.get("planning_scene") or []))


# --- the robot's geometry, from its MJCF ------------------------------------------------------
@dataclass(frozen=True)
class Geom:
    """A primitive in its body's frame: ``box`` (half sizes), ``cylinder`` (radius, half height,
    along z), ``capsule`` (radius, from, to)."""

    kind: str
    body_T_geom: SE3
    size: tuple[float, ...]
    rgb: tuple[int, int, int]


def _floats(s: str | None) -> list[float]:
    return [float(v) for v in (s or "").split()]


def _z_to(direction: Array) -> Array:
    """A rotation taking +z to ``direction`` (unit)."""
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, direction)
    c = float(np.dot(z, direction))
    if np.linalg.norm(v) < 1e-9:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx * (1 / (1 + c))


def robot_geoms(robot: RobotDescription = DEFAULT_ROBOT) -> dict[str, list[Geom]]:
    """Body name -> its geoms (capsules, cylinders, boxes), read from the robot description's MJCF."""
    root = ET.fromstring(f"<root>{robot.mjcf(with_actuators=False).worldbody}</root>")
    out: dict[str, list[Geom]] = {}
    for body in root.iter("body"):
        geoms: list[Geom] = []
        for g in body.findall("geom"):
            kind = g.get("type", "sphere")
            rgba = _floats(g.get("rgba")) or [0.7, 0.7, 0.7, 1.0]
            rgb = (int(255 * rgba[0]), int(255 * rgba[1]), int(255 * rgba[2]))
            size = _floats(g.get("size"))
            pos = np.array(_floats(g.get("pos")) or [0.0, 0.0, 0.0])
            if kind == "capsule" and g.get("fromto"):
                a = np.array(_floats(g.get("fromto")))
                p0, p1 = a[:3], a[3:]
                d = p1 - p0
                length = float(np.linalg.norm(d))
                T = SE3(_z_to(d / max(length, 1e-12)), (p0 + p1) / 2)
                geoms.append(Geom("capsule", T, (size[0], length / 2), rgb))
            elif kind in ("cylinder", "box"):
                geoms.append(Geom(kind, SE3.from_translation(pos), tuple(size), rgb))
        out[body.get("name", "")] = geoms
    return out


# --- the view --------------------------------------------------------------------------------
@dataclass
class ViewHandle:
    """A running view: ``nodes`` is the registry of every scene node added (name -> handle)."""

    server: Any
    run: RunData
    robot: RobotDescription
    nodes: dict[str, Any] = field(default_factory=dict)
    gui: dict[str, Any] = field(default_factory=dict)
    _stop: threading.Event = field(default_factory=threading.Event)

    @property
    def port(self) -> int:
        return int(self.server.get_port())

    def mark_nodes(self) -> list[str]:
        """Scene nodes of the marks' frames (one per mark)."""
        return sorted(n for n in self.nodes if n.count("/") == 2 and n.startswith("/marks/mark_"))

    def set_time(self, t_s: float, trajectory: str | None = None) -> None:
        """Put the robot where ``trajectory`` (default: the one chosen in the GUI) is at ``t_s``."""
        name = trajectory or (self.gui["trajectory"].value if "trajectory" in self.gui else None)
        if name is None or name not in self.run.timelines:
            q = self.robot.named_pose("home") if not self.run.timelines else None
            if q is None:
                raise SemkinError(f"unknown trajectory {name!r}; this run has {choices(self.run.timelines)}")
            self._pose_robot(q, self.robot.gripper.max_opening_m)
            return
        q, g = self.run.timelines[name].at(t_s)
        self._pose_robot(q, g)

    def _pose_robot(self, q: Array, gripper_m: float) -> None:
        for body, T in link_poses(q, gripper_m, self.robot).items():
            h = self.nodes.get(f"/robot/{body}")
            if h is not None:
                h.position = tuple(float(v) for v in T.t)
                h.wxyz = tuple(float(v) for v in T.quat)

    def wait(self) -> None:
        """Serve until ``stop``: plays the chosen trajectory while "play" is ticked."""
        last = time.perf_counter()
        while not self._stop.is_set():
            time.sleep(0.05)
            now = time.perf_counter()
            play, slider = self.gui.get("play"), self.gui.get("time")
            if play is not None and slider is not None and play.value and slider.max > 0:
                slider.value = (slider.value + (now - last)) % slider.max
            last = now

    def stop(self) -> None:
        self._stop.set()
        with _quiet():
            self.server.stop()


def _add(view: ViewHandle, name: str, handle: Any) -> Any:
    view.nodes[name] = handle
    return handle


def _wxyz(R: Array) -> tuple[float, float, float, float]:
    q = matrix_to_quat(R)
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


def _xyz(v: Array) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _add_geom(view: ViewHandle, name: str, g: Geom) -> None:
    s = view.server.scene
    T = g.body_T_geom
    if g.kind == "box":
        _add(view, name, s.add_box(name, color=g.rgb, dimensions=tuple(2 * v for v in g.size[:3]),
                                   position=_xyz(T.t), wxyz=_wxyz(T.R)))
    elif g.kind == "cylinder":
        _add(view, name, s.add_cylinder(name, radius=g.size[0], height=2 * g.size[1], color=g.rgb,
                                        position=_xyz(T.t), wxyz=_wxyz(T.R)))
    elif g.kind == "capsule":
        r, half = g.size[0], g.size[1]
        _add(view, name, s.add_cylinder(name, radius=r, height=2 * half, color=g.rgb, position=_xyz(T.t),
                                        wxyz=_wxyz(T.R)))
        for k, sign in enumerate((-1.0, 1.0)):
            end = T.t + sign * half * T.R[:, 2]
            _add(view, f"{name}_end{k}", s.add_icosphere(f"{name}_end{k}", radius=r, color=g.rgb, position=_xyz(end)))


def build_view(server: Any, run: RunData, robot: RobotDescription = DEFAULT_ROBOT) -> ViewHandle:
    """Fill ``server`` (a ``viser.ViserServer``) with the run's scene and GUI."""
    view = ViewHandle(server, run, robot)
    s = server.scene
    s.set_up_direction("+z")
    server.initial_camera.position = (1.45, -1.05, 0.95)
    server.initial_camera.look_at = (0.35, 0.0, 0.12)
    server.initial_camera.up = (0.0, 0.0, 1.0)
    # the workcell: the table top is z = 0
    _add(view, "/workcell/table", s.add_box("/workcell/table", color=(200, 190, 170), dimensions=(1.2, 1.2, 0.04),
                                            position=(0.35, 0.0, -0.02)))
    _add(view, "/workcell/grid", s.add_grid("/workcell/grid", width=1.2, height=1.2, cell_size=0.1,
                                            position=(0.35, 0.0, 0.001)))
    _add(view, "/workcell/world", s.add_frame("/workcell/world", axes_length=0.12, axes_radius=0.004))
    # the robot: one frame per body, its geoms below it
    for body, geoms in robot_geoms(robot).items():
        _add(view, f"/robot/{body}", s.add_frame(f"/robot/{body}", show_axes=False))
        for k, g in enumerate(geoms):
            _add_geom(view, f"/robot/{body}/g{k}", g)
    # marks: frame, label, body
    for m in run.marks:
        name = f"/marks/mark_{m['id']}"
        pose = m.get("pose") or {"position": m["position_m"], "quaternion": [1.0, 0.0, 0.0, 0.0]}
        T = SE3.from_quat(pose["position"], pose["quaternion"])
        _add(view, name, s.add_frame(name, axes_length=0.05, axes_radius=0.002, position=_xyz(T.t), wxyz=_wxyz(T.R)))
        text = f"{m.get('label', m['id'])}: {m.get('color', '')} {m.get('shape', '')}".strip()
        _add(view, f"{name}/label", s.add_label(f"{name}/label", text, position=(0.0, 0.0, 0.03),
                                                anchor="bottom-center", font_screen_scale=0.8))
        ext = m.get("extents_m") or [v / 100 for v in m.get("size_cm", [0.02, 0.02, 0.02])]
        length, width, height = (max(float(v), 1e-3) for v in ext)
        rgb = tuple(int(255 * c) for c in mark_rgb(str(m.get("color", ""))))
        if m.get("shape") in ("cylinder", "peg", "bowl", "sphere"):
            _add(view, f"{name}/body", s.add_cylinder(f"{name}/body", radius=length / 2, height=height, color=rgb,
                                                      opacity=0.55, position=(0.0, 0.0, -height / 2)))
        else:
            _add(view, f"{name}/body", s.add_box(f"{name}/body", color=rgb, dimensions=(length, width, height),
                                                 opacity=0.55, position=(0.0, 0.0, -height / 2)))
    # the planning scene (wireframes; the table is drawn above)
    for o in run.planning_scene:
        if o["id"] == "table":
            continue
        name = f"/planning_scene/{o['id']}"
        T = SE3.from_quat(o["world_T_object"]["position"], o["world_T_object"]["quaternion"])
        sx, sy, sz = o["size"]
        centre = T @ SE3.from_translation([0.0, 0.0, sz / 2])
        kw = {"position": _xyz(centre.t), "wxyz": _wxyz(centre.R)}
        if o["shape"] == "box":
            _add(view, name, s.add_box(name, color=(40, 200, 120), dimensions=(sx, sy, sz), wireframe=True, **kw))
        elif o["shape"] == "cylinder":
            _add(view, name, s.add_cylinder(name, radius=sx / 2, height=sz, color=(40, 200, 120), wireframe=True, **kw))
        else:
            _add(view, name, s.add_icosphere(name, radius=sx / 2, color=(40, 200, 120), wireframe=True, **kw))
    # the trajectories as tcp paths
    colours = {"planned": (60, 120, 255), "executed": (255, 140, 0), "measured": (220, 40, 160)}
    for name, tl in run.timelines.items():
        pts = np.array([(fk(q) @ robot.tool0_T_tcp).t for q in tl.q[:: max(1, len(tl.q) // 400)]])
        if len(pts) >= 2:
            seg = np.stack([pts[:-1], pts[1:]], axis=1)
            _add(view, f"/trajectories/{name}", s.add_line_segments(f"/trajectories/{name}", seg,
                                                                    colors=colours[name],
                                                                    thickness=0.003 if name == "planned" else 0.006,
                                                                    visible=name != "measured"))
    # the camera of the first observation
    if run.world_T_camera is not None and run.K is not None and "camera" in run.images:
        img = run.images["camera"]
        h, w = img.shape[:2]
        fy = float(run.K[1, 1])
        T = run.world_T_camera
        _add(view, "/camera", s.add_camera_frustum("/camera", fov=float(2 * np.arctan(h / 2 / fy)), aspect=w / h,
                                                   scale=0.04, image=img[::4, ::4], position=_xyz(T.t),
                                                   wxyz=_wxyz(T.R)))
    # GUI: what ran, the time slider, the SoM picture
    rep = run.report
    gui = server.gui
    gui.add_markdown(f"**{rep.get('status', '?')}**: {rep.get('command', '')}")
    if run.timelines:
        names = [n for n in TRAJECTORIES if n in run.timelines]
        view.gui["trajectory"] = gui.add_dropdown("trajectory", tuple(names), initial_value=names[0])
        dur = run.timelines[names[0]].duration_s
        view.gui["time"] = gui.add_slider("time (s)", min=0.0, max=max(dur, 1e-3), step=0.01, initial_value=0.0)
        view.gui["play"] = gui.add_checkbox("play", initial_value=False)

        @view.gui["trajectory"].on_update
        def _(_: Any) -> None:
            tl = run.timelines[view.gui["trajectory"].value]
            view.gui["time"].max = max(tl.duration_s, 1e-3)
            view.gui["time"].value = min(view.gui["time"].value, view.gui["time"].max)
            view.set_time(view.gui["time"].value)

        @view.gui["time"].on_update
        def _(_: Any) -> None:
            view.set_time(view.gui["time"].value)

    for name, label in (("som.png", "Set-of-Mark (first observation)"), ("after_som.png", "Set-of-Mark (last)")):
        if name in run.images:
            view.gui[name] = gui.add_image(run.images[name], label=label, format="png")
    view.set_time(0.0)
    return view


def serve(run_dir: str | Path, host: str = "127.0.0.1", port: int = 8080,
          robot: RobotDescription = DEFAULT_ROBOT) -> ViewHandle:
    """Start a viser server on ``host:port`` showing the run in ``run_dir``; returns its handle."""
    run = load_run(run_dir)
    try:
        import viser
    except ImportError as e:  # pragma: no cover - a declared dependency
        raise SemkinError(f"the browser view needs viser (pip install viser): {e}") from e
    with _quiet():  # viser prints a banner on stdout; the CLI owns the terminal
        server = viser.ViserServer(host=host, port=port, label=f"semkin: {run.report.get('command', '')}",
                                   verbose=False)
    try:
        # no share button: it would ask an outside relay for a public URL
        server.gui.configure_theme(show_share_button=False, control_width="large")
        view = build_view(server, run, robot)
    except Exception:
        with _quiet():
            server.stop()
        raise
    log.info("view of %s on http://%s:%d/: %d scene nodes, %d marks", run.run_dir, host, view.port, len(view.nodes),
             len(view.mark_nodes()))
    return view


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        yield
    if buf.getvalue().strip():
        log.debug("viser: %s", buf.getvalue().strip())


__all__ = ["load_run", "build_view", "serve", "robot_geoms", "RunData", "Timeline", "ViewHandle"]
