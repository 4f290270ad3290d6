"""The simulated workcell: physics, rendering, ground-truth state and the simulator's event log.

``SimWorld`` is the only place that knows the truth. The pipeline gets ``observation()`` (what a
real robot has); ``world_state()``, ``events`` and ``segmentation()`` are for evaluation only.
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from numpy.typing import NDArray  # noqa: E402

from semkin.core.errors import ConfigError, choices  # noqa: E402
from semkin.core.observation import CameraInfo, Observation  # noqa: E402
from semkin.core.se3 import SE3, rot_x  # noqa: E402
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription  # noqa: E402
from semkin.sim.builder import (  # noqa: E402
    BOARD_BASE_M,
    BUTTON_STROKE_M,
    build_assets,
    build_mjcf,
    hole_world_xy,
    seated_peg_id,
)
from semkin.sim.scene_file import SceneObject, SceneSpec  # noqa: E402
from semkin.sim.sensor import SensorConfig, SensorModel, sensor_config  # noqa: E402

log = logging.getLogger(__name__)

PRESS_THRESHOLD = 0.7  # of the stroke: a press counts past this ...
RELEASE_THRESHOLD = 0.3  # ... and the button must come back above this before the next one
CHECK_EVERY_STEPS = 10  # 20 ms at the default timestep: far shorter than any press or grasp
AT_HOME_TOL_RAD = 0.02


@dataclass
class _Obj:
    id: str
    kind: str
    body: int
    geoms: set[int]
    spec: SceneObject | None  # None for pegs seated by a board's ``filled``
    qpos_adr: int = -1


@dataclass
class _Button:
    id: str
    qpos_adr: int
    down: bool = False
    presses: int = 0
    press_times: list[float] = field(default_factory=list)


@dataclass
class _Board:
    id: str
    spec: SceneObject
    holes: dict[tuple[int, ...], tuple[float, float]]
    filled: set[tuple[int, ...]] = field(default_factory=set)

    def __post_init__(self) -> None:
        self.hole_index = list(self.holes)
        self.hole_xy = np.array([self.holes[i] for i in self.hole_index], dtype=float)


class SimWorld:
    """A MuJoCo model of the workcell around ``scene``; the robot starts at ``home``, gripper open.

    ``sensor`` (a preset name, a mapping of overrides or a ``SensorConfig``; default: the scene
    file's ``sensor``, else ``ideal``) is the wrist camera's error model, applied in ``observation()``
    (``semkin.sim.sensor``)."""

    def __init__(self, scene: SceneSpec, robot: RobotDescription = DEFAULT_ROBOT, timestep: float = 0.002,
                 sensor: str | dict[str, Any] | SensorConfig | None = None) -> None:
        self.scene = scene
        self.robot = robot
        self.xml = build_mjcf(scene, robot, timestep)
        self.model = mujoco.MjModel.from_xml_string(self.xml, build_assets(scene))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.sensor = SensorModel(sensor_config(sensor if sensor is not None else scene.sensor))
        self._apply_lights()
        self._arm_qpos = np.array([m.jnt_qposadr[m.joint(j).id] for j in robot.joint_names])
        self._arm_qvel = np.array([m.jnt_dofadr[m.joint(j).id] for j in robot.joint_names])
        self._arm_act = np.array([m.actuator(j).id for j in robot.joint_names])
        self._finger_qpos = np.array([m.jnt_qposadr[m.joint(f"finger_{s}_joint").id] for s in ("left", "right")])
        self._finger_act = np.array([m.actuator(f"finger_{s}").id for s in ("left", "right")])
        self._finger_geoms = {m.geom("finger_left").id: "left", m.geom("finger_right").id: "right"}
        self._kv_over_kp = np.array([m.actuator_gainprm[a, 0] and -m.actuator_biasprm[a, 2] / m.actuator_gainprm[a, 0]
                                     for a in self._arm_act])
        self._tcp_site = m.site("tcp").id
        self._cam_site = m.site("camera_color_optical_frame").id
        self._renderers: dict[tuple[int, int], mujoco.Renderer] = {}
        self._build_registry()
        self.reset()

    # --- setup -------------------------------------------------------------------------------
    def _apply_lights(self) -> None:
        """The sensor's per-run lights: key light direction and intensity, ambient, shadow map (set
        before any renderer exists: the shadow map is sized when its context is made)."""
        c, s, m = self.sensor.config, self.sensor, self.model
        key = m.light("key").id
        if c.randomize_light_direction:
            m.light_dir[key] = s.light_dir
        m.light_diffuse[key] *= s.light_gain
        m.vis.headlight.ambient[:] = np.asarray(m.vis.headlight.ambient) * s.ambient_gain
        if c.shadows:
            m.light_castshadow[key] = 1
            m.vis.quality.shadowsize = c.shadow_size_px
            m.vis.map.shadowclip = 0.35  # a 4096 map over ~1.5 m round the workcell, not the whole floor: no shadow acne

    def _build_registry(self) -> None:
        m = self.model
        self.objects: dict[str, _Obj] = {}
        self.buttons: dict[str, _Button] = {}
        self.boards: dict[str, _Board] = {}
        body_root: dict[int, str] = {}
        specs: list[tuple[str, str, SceneObject | None]] = []
        for o in self.scene.objects:
            specs.append((o.id, o.kind, o))
            if o.kind == "pegboard":
                for idx in self.scene.filled_holes(o):
                    specs.append((seated_peg_id(o.id, idx), "peg", None))
        for oid, kind, spec in specs:
            b = m.body(oid).id
            obj = _Obj(oid, kind, b, set(), spec)
            jadr = m.body_jntadr[b]
            if jadr >= 0 and m.jnt_type[jadr] == mujoco.mjtJoint.mjJNT_FREE:
                obj.qpos_adr = int(m.jnt_qposadr[jadr])
            self.objects[oid] = obj
            body_root[b] = oid
            if kind == "button":
                cap = m.body(f"{oid}/cap").id
                body_root[cap] = oid
                self.buttons[oid] = _Button(oid, int(m.jnt_qposadr[m.joint(f"{oid}/press").id]))
            if kind == "pegboard":
                assert spec is not None
                self.boards[oid] = _Board(oid, spec, hole_world_xy(spec))
        self._geom_object: dict[int, str] = {}
        for gid in range(m.ngeom):
            root = body_root.get(int(m.geom_bodyid[gid]))
            if root is not None:
                self._geom_object[gid] = root
                self.objects[root].geoms.add(gid)
        self._table_geom = m.geom("table").id
        # Cameras do not render geom group 3 (the convex collision parts of mesh objects).
        self._scene_option = mujoco.MjvOption()
        self._scene_option.geomgroup[3] = 0
        self._peg_bodies = np.array([o.body for o in self.objects.values() if o.kind == "peg" and o.qpos_adr >= 0], dtype=int)
        self._object_ids = list(self.objects)

    def reset(self, q: NDArray[np.float64] | None = None, gripper_opening_m: float | None = None) -> None:
        """Back to the scene's initial state; the arm at ``q`` (default ``home``)."""
        mujoco.mj_resetData(self.model, self.data)
        q0 = self.robot.named_pose("home") if q is None else np.asarray(q, float)
        w = self.robot.gripper.max_opening_m if gripper_opening_m is None else gripper_opening_m
        self.data.qpos[self._arm_qpos] = q0
        self.data.qpos[self._finger_qpos] = w / 2
        self.data.ctrl[self._arm_act] = q0
        self.data.ctrl[self._finger_act] = w / 2
        self._gripper_target = w / 2
        self.set_gripper_force(self.robot.gripper.max_force_n)
        mujoco.mj_forward(self.model, self.data)
        self.events: list[dict[str, Any]] = []
        self.holding: str | None = None
        self._pending_release: dict[str, float] = {}
        for b in self.buttons.values():
            b.down, b.presses, b.press_times = False, 0, []
        for bd in self.boards.values():
            bd.filled = self._seated_holes(bd)
        self._step_count = 0
        self._t0 = float(self.data.time)
        self.step_hooks: list[tuple[int, Callable[[SimWorld], None]]] = []

    def place_arm(self, q: NDArray[np.float64]) -> None:
        """Put the arm at ``q`` (and hold it there) without stepping physics or touching anything else:
        for benches and tests that take views of a settled scene (a real scan moves the arm)."""
        q = np.asarray(q, float)
        self.data.qpos[self._arm_qpos] = q
        self.data.qvel[self._arm_qvel] = 0.0
        self.data.ctrl[self._arm_act] = q
        mujoco.mj_forward(self.model, self.data)

    def add_step_hook(self, fn: Callable[[SimWorld], None], every_s: float) -> None:
        """Call ``fn(world)`` every ``every_s`` simulated seconds (e.g. to record video frames)."""
        self.step_hooks.append((max(1, round(every_s / self.model.opt.timestep)), fn))

    # --- control -----------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated seconds since the last reset."""
        return float(self.data.time) - self._t0

    def arm_q(self) -> NDArray[np.float64]:
        return self.data.qpos[self._arm_qpos].copy()

    def arm_qd(self) -> NDArray[np.float64]:
        return self.data.qvel[self._arm_qvel].copy()

    def set_arm_target(self, q: NDArray[np.float64], qd: NDArray[np.float64] | None = None) -> None:
        """Position target with velocity feed-forward: the actuator's PD then tracks (q, qd)."""
        u = np.asarray(q, float)
        if qd is not None:
            u = u + self._kv_over_kp * np.asarray(qd, float)
        self.data.ctrl[self._arm_act] = u

    def set_gripper(self, opening_m: float, force_n: float | None = None) -> None:
        """Command an opening (0..max); the fingers move at the gripper's speed, pushing with at most
        ``force_n`` each."""
        g = self.robot.gripper
        if not 0.0 <= opening_m <= g.max_opening_m + 1e-9:
            raise ConfigError(f"gripper opening {opening_m} m out of range 0..{g.max_opening_m}")
        self._gripper_target = opening_m / 2
        if force_n is not None:
            self.set_gripper_force(force_n)

    def set_gripper_force(self, force_n: float) -> None:
        g = self.robot.gripper
        if not 0.0 < force_n <= g.max_force_n + 1e-9:
            raise ConfigError(f"gripper force {force_n} N out of range (0, {g.max_force_n}]")
        for a in self._finger_act:
            self.model.actuator_forcerange[a] = (-force_n, force_n)

    def gripper_opening(self) -> float:
        return float(self.data.qpos[self._finger_qpos].sum())

    def step(self, n: int = 1) -> None:
        """Advance physics by ``n`` steps, updating button, grasp and pegboard bookkeeping."""
        dt = self.model.opt.timestep
        max_dq = self.robot.gripper.speed_mps / 2 * dt
        for _ in range(n):
            cur = self.data.ctrl[self._finger_act[0]]
            self.data.ctrl[self._finger_act] = cur + np.clip(self._gripper_target - cur, -max_dq, max_dq)
            mujoco.mj_step(self.model, self.data)
            self._step_count += 1
            if self._step_count % CHECK_EVERY_STEPS == 0:
                self._update_bookkeeping()
            for every, fn in self.step_hooks:
                if self._step_count % every == 0:
                    fn(self)

    def run_for(self, seconds: float) -> None:
        self.step(max(1, round(seconds / self.model.opt.timestep)))

    def follow(self, times: NDArray[np.float64], q: NDArray[np.float64], qd: NDArray[np.float64] | None = None,
               settle_s: float = 0.1) -> float:
        """Track a timed joint trajectory (samples at ``times``, from 0); returns the max tracking error (rad)."""
        times = np.asarray(times, float)
        q = np.asarray(q, float)
        dt = self.model.opt.timestep
        n = int(math.ceil(times[-1] / dt))
        err = 0.0
        for k in range(1, n + 1):
            t = min(k * dt, times[-1])
            qt = np.array([np.interp(t, times, q[:, j]) for j in range(q.shape[1])])
            qdt = None if qd is None else np.array([np.interp(t, times, qd[:, j]) for j in range(q.shape[1])])
            self.set_arm_target(qt, qdt)
            self.step()
            err = max(err, float(np.abs(self.arm_q() - qt).max()))
        self.set_arm_target(q[-1])
        self.run_for(settle_s)
        return err

    # --- bookkeeping: what the simulator records for evaluation -------------------------------
    def _update_bookkeeping(self) -> None:
        t = round(self.time, 4)
        for b in self.buttons.values():
            depth = -float(self.data.qpos[b.qpos_adr]) / BUTTON_STROKE_M
            if not b.down and depth > PRESS_THRESHOLD:
                b.down = True
                b.presses += 1
                b.press_times.append(t)
                self.events.append({"t": t, "type": "press", "object": b.id})
            elif b.down and depth < RELEASE_THRESHOLD:
                b.down = False
        held = self._held_object()
        if held != self.holding:
            if self.holding is not None:
                self._pending_release[self.holding] = t
            if held is not None:
                self._pending_release.pop(held, None)
                self.events.append({"t": t, "type": "grasp", "object": held, "position": self._pos(held)})
            self.holding = held
        for oid, t_rel in list(self._pending_release.items()):
            settled = np.linalg.norm(self.data.qvel[self._dof(oid)][:3]) < 0.01 and t - t_rel > 0.1
            if settled or t - t_rel > 2.0:
                self._finish_release(oid, t_rel)
        for bd in self.boards.values():
            now = self._seated_holes(bd)
            for idx in sorted(now - bd.filled):
                peg = self._peg_in(bd, idx)
                self.events.append({"t": t, "type": "insert", "object": peg, "position": self._pos(peg) if peg else None,
                                    "on": bd.id, "hole": list(idx)})
            bd.filled = now

    def _finish_release(self, oid: str, t_rel: float) -> None:
        del self._pending_release[oid]
        self.events.append({"t": t_rel, "type": "release", "object": oid, "position": self._pos(oid), "on": self.resting_on(oid)})
        self.events.sort(key=lambda e: e["t"])

    def flush_events(self) -> None:
        """Finish pending release events (their resting place) before reading the log."""
        for oid, t_rel in list(self._pending_release.items()):
            self._finish_release(oid, t_rel)

    def _dof(self, oid: str) -> slice:
        o = self.objects[oid]
        jadr = self.model.body_jntadr[o.body]
        if jadr < 0:
            return slice(0, 0)
        d = int(self.model.jnt_dofadr[jadr])
        return slice(d, d + 6)

    def _pos(self, oid: str) -> list[float]:
        return [round(float(v), 4) + 0.0 for v in self.data.xpos[self.objects[oid].body]]

    def _contacts(self) -> list[tuple[int, int, NDArray[np.float64]]]:
        c = self.data.contact
        n = self.data.ncon
        if n == 0:
            return []
        keep = np.nonzero(c.dist[:n] < 1e-3)[0]
        geom = c.geom[:n]
        frame = c.frame[:n]
        return [(int(geom[i, 0]), int(geom[i, 1]), frame[i, :3]) for i in keep]

    def _held_object(self) -> str | None:
        touching: dict[str, set[str]] = {}
        for g1, g2, _ in self._contacts():
            for a, b in ((g1, g2), (g2, g1)):
                if a in self._finger_geoms and b in self._geom_object:
                    touching.setdefault(self._geom_object[b], set()).add(self._finger_geoms[a])
        both = [o for o, s in touching.items() if len(s) == 2 and self.objects[o].qpos_adr >= 0]
        return both[0] if both else None

    def resting_on(self, oid: str) -> str | None:
        """What ``oid`` rests on: the object (or 'table') touching it from below; None if nothing does."""
        geoms = self.objects[oid].geoms
        best: tuple[float, str] | None = None
        for g1, g2, n in self._contacts():
            if g1 in geoms and g2 not in geoms:
                other, normal_up = g2, -n[2]
            elif g2 in geoms and g1 not in geoms:
                other, normal_up = g1, n[2]
            else:
                continue
            name = "table" if other == self._table_geom else self._geom_object.get(other)
            if name is None or normal_up < 0.3:
                continue
            if best is None or normal_up > best[0]:
                best = (normal_up, name)
        return None if best is None else best[1]

    def _seated_holes(self, bd: _Board) -> set[tuple[int, ...]]:
        """Holes with a peg physically in them: the peg's axis inside the hole square, its bottom below
        half the board's depth."""
        if len(self._peg_bodies) == 0:
            return set()
        o = bd.spec
        bottom = o.pose[2] + BOARD_BASE_M
        top = o.pose[2] + o.extents[2]
        p = self.data.xpos[self._peg_bodies]
        low = p[:, 2] < (top + bottom) / 2
        if not low.any():
            return set()
        c, s = math.cos(o.pose[3]), math.sin(o.pose[3])
        d = p[low, None, :2] - bd.hole_xy[None, :, :]  # (pegs, holes, 2)
        lx = c * d[..., 0] + s * d[..., 1]
        ly = -s * d[..., 0] + c * d[..., 1]
        inside = (np.abs(lx) < o.hole_size / 2) & (np.abs(ly) < o.hole_size / 2)
        return {bd.hole_index[j] for j in np.nonzero(inside.any(axis=0))[0]}

    def _peg_in(self, bd: _Board, idx: tuple[int, ...]) -> str | None:
        hx, hy = bd.holes[idx]
        best = None
        for obj in self.objects.values():
            if obj.kind == "peg":
                p = self.data.xpos[obj.body]
                d = math.hypot(p[0] - hx, p[1] - hy)
                if d < bd.spec.hole_size and (best is None or d < best[0]):
                    best = (d, obj.id)
        return None if best is None else best[1]

    # --- ground truth (evaluation only) -------------------------------------------------------
    def object_pose(self, oid: str) -> SE3:
        if oid not in self.objects:
            raise ConfigError(f"unknown object {oid!r}; objects: {choices(self.objects)}")
        b = self.objects[oid].body
        return SE3(self.data.xmat[b].reshape(3, 3), self.data.xpos[b])

    def tcp_pose(self) -> SE3:
        return SE3(self.data.site_xmat[self._tcp_site].reshape(3, 3), self.data.site_xpos[self._tcp_site])

    def world_state(self) -> dict[str, Any]:
        """The world-state export of DESIGN.md: evaluation only."""
        objects = {}
        for oid, o in self.objects.items():
            objects[oid] = {"kind": o.kind, **self.object_pose(oid).as_dict()}
        q = self.arm_q()
        home = self.robot.named_pose("home")
        return {
            "time": round(self.time, 4),
            "objects": objects,
            "buttons": {b.id: {"presses": b.presses, "press_times": list(b.press_times)} for b in self.buttons.values()},
            "pegboards": {bd.id: {"filled": sorted([list(i) if len(i) > 1 else i[0] for i in bd.filled],
                                                   key=lambda v: v if isinstance(v, list) else [v])}
                          for bd in self.boards.values()},
            "robot": {
                "q": [round(float(v), 5) for v in q],
                "tcp": self.tcp_pose().as_dict(),
                "gripper_opening": round(self.gripper_opening(), 5),
                "holding": self._held_object(),
                "at_home": bool(np.abs(q - home).max() < AT_HOME_TOL_RAD),
            },
        }

    # --- rendering ---------------------------------------------------------------------------
    def _renderer(self, width: int, height: int) -> mujoco.Renderer:
        key = (width, height)
        if key not in self._renderers:
            self._renderers[key] = mujoco.Renderer(self.model, height=height, width=width)
        return self._renderers[key]

    def camera_info(self, camera: str = "wrist") -> CameraInfo:
        cam = self._camera_id(camera)
        w, h = (int(v) for v in self.model.cam_resolution[cam])
        if camera == "overview":
            w, h = 960, 720
        f = h / 2 / math.tan(math.radians(float(self.model.cam_fovy[cam])) / 2)
        return CameraInfo(w, h, np.array([[f, 0, w / 2], [0, f, h / 2], [0, 0, 1.0]]))

    def _camera_id(self, camera: str) -> int:
        names = {"wrist": self.robot.camera.name, "overview": "overview"}
        if camera not in names:
            raise ConfigError(f"unknown camera {camera!r}; cameras: {choices(names)}")
        return int(self.model.camera(names[camera]).id)

    def world_T_camera(self, camera: str = "wrist") -> SE3:
        """Pose of the camera's optical frame (z forward, x right, y down)."""
        cam = self._camera_id(camera)
        R = self.data.cam_xmat[cam].reshape(3, 3) @ rot_x(math.pi)
        return SE3(R, self.data.cam_xpos[cam])

    def _update(self, camera: str, r: mujoco.Renderer, shadows: bool = False) -> None:
        r.update_scene(self.data, camera=self._camera_id(camera), scene_option=self._scene_option)
        # Shadows are most of the CPU render cost: only the realistic sensor's colour image has them.
        r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = shadows
        r.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False

    def render_rgb(self, camera: str = "wrist", size: tuple[int, int] | None = None,
                   shadows: bool = False) -> NDArray[np.uint8]:
        """RGB of ``camera`` at its own resolution, or at ``size`` = (width, height)."""
        info = self.camera_info(camera)
        r = self._renderer(*(size or (info.width, info.height)))
        self._update(camera, r, shadows)
        return r.render().copy()

    def render_depth(self, camera: str = "wrist") -> NDArray[np.float32]:
        """Depth in metres along the optical axis; NaN where nothing was hit (the far plane)."""
        info = self.camera_info(camera)
        r = self._renderer(info.width, info.height)
        r.enable_depth_rendering()
        try:
            self._update(camera, r)
            depth = r.render().astype(np.float32)
        finally:
            r.disable_depth_rendering()
        far = self.model.vis.map.zfar * self.model.stat.extent
        depth[depth >= 0.999 * far] = np.nan
        return depth

    def segmentation(self, camera: str = "wrist") -> tuple[NDArray[np.int32], list[str]]:
        """Ground-truth object map (evaluation only): pixel value k > 0 is ``ids[k - 1]``, 0 is anything else."""
        info = self.camera_info(camera)
        r = self._renderer(info.width, info.height)
        r.enable_segmentation_rendering()
        try:
            self._update(camera, r)
            seg = r.render()
        finally:
            r.disable_segmentation_rendering()
        lut = np.zeros(self.model.ngeom + 1, dtype=np.int32)
        for gid, oid in self._geom_object.items():
            lut[gid] = self._object_ids.index(oid) + 1
        geom_ids = np.where(seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), seg[..., 0], -1)
        return lut[geom_ids], list(self._object_ids)

    def observation(self, camera: str = "wrist") -> Observation:
        """What a real robot has: RGB-D, intrinsics, camera pose, joint and gripper state. The wrist
        camera's frames pass through the sensor model: noisy RGB-D, the *reported* (calibrated, not
        true) intrinsics and camera pose."""
        info, pose = self.camera_info(camera), self.world_T_camera(camera)
        if camera != "wrist" or self.sensor.config.ideal:
            rgb, depth = self.render_rgb(camera), self.render_depth(camera)
        else:
            s = self.sensor
            clean = self.render_rgb(camera, shadows=s.config.shadows)
            depth = s.depth(self.render_depth(camera), clean, info.fx)
            rgb = s.rgb(clean)
            info, pose = s.reported_info(info), s.reported_pose(pose)
        return Observation(
            rgb=rgb,
            depth=depth,
            camera=info,
            world_T_camera=pose,
            joint_positions=self.arm_q(),
            gripper_opening_m=self.gripper_opening(),
            time_s=self.time,
        )

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
