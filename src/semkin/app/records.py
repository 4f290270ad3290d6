"""ROS 2 records of a run: an MCAP file with ROS 2 message encodings (CDR, ``ros2msg`` schemas),
which Foxglove opens and ``ros2 bag play`` replays, and ``trajectory.json`` for the browser view.

Topics of ``semkin run --record FILE.mcap`` (stamps: the recording's start + the robot's clock):

| topic | type | what |
|---|---|---|
| ``/tf_static`` | tf2_msgs/msg/TFMessage | ``world`` -> ``base_link``, ``tool0`` -> ``tcp``, ``tool0`` -> ``camera_color_optical_frame`` |
| ``/tf`` | tf2_msgs/msg/TFMessage | at every joint state: the arm's links, ``tool0`` and the fingers from forward kinematics, and ``world`` -> ``mark_<id>`` of the latest observation |
| ``/joint_states`` | sensor_msgs/msg/JointState | six arm joints and two finger joints, as the robot reported them (``JointLog``) |
| ``/camera/color/image_raw``, ``/camera/color/som`` | sensor_msgs/msg/Image | ``rgb8``: each observation (every view of a workspace scan), and its Set-of-Mark picture |
| ``/workspace/som`` | sensor_msgs/msg/Image | ``rgb8``, frame ``world``: a scan's fused top-down Set-of-Mark image (``semkin.perception.fusion``) |
| ``/camera/depth/image_raw`` | sensor_msgs/msg/Image | ``16UC1``, millimetres, 0 = no return (REP 118), aligned to colour |
| ``/camera/color/camera_info``, ``/camera/depth/camera_info`` | sensor_msgs/msg/CameraInfo | pinhole intrinsics, ``plumb_bob`` with zero distortion |
| ``/marks`` | visualization_msgs/msg/MarkerArray | per mark a box or cylinder of its extents and a text label ``"<id>: <color> <shape>"`` |
| ``/plan`` | trajectory_msgs/msg/JointTrajectory | the whole planned task, ``time_from_start`` including gripper pauses |
| ``/task_instance`` | std_msgs/msg/String | the router's task instance (YAML) |
| ``/report`` | std_msgs/msg/String | ``report.json`` |
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from semkin.app.msgdefs import msgdef
from semkin.app.orchestrator import RunArtifacts
from semkin.app.report import RunReport
from semkin.core.errors import SemkinError
from semkin.core.se3 import SE3, rot_z
from semkin.motion.solution import Solution, SubSolution
from semkin.perception.types import Mark, PerceivedScene
from semkin.robot.description import LINK_NAMES, RobotDescription
from semkin.robot.kinematics import fk_all
from semkin.tasks.binding import planning_scene
from semkin.tasks.interpreter import split_by_step

log = logging.getLogger(__name__)

FINGER_JOINTS = ("finger_left_joint", "finger_right_joint")
#: Joint states are logged every this many seconds of robot time (100 Hz).
JOINT_LOG_DT_S = 0.01

TOPIC_TYPES: dict[str, str] = {
    "/tf_static": "tf2_msgs/msg/TFMessage",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/joint_states": "sensor_msgs/msg/JointState",
    "/camera/color/image_raw": "sensor_msgs/msg/Image",
    "/camera/color/som": "sensor_msgs/msg/Image",
    "/workspace/som": "sensor_msgs/msg/Image",
    "/camera/color/camera_info": "sensor_msgs/msg/CameraInfo",
    "/camera/depth/image_raw": "sensor_msgs/msg/Image",
    "/camera/depth/camera_info": "sensor_msgs/msg/CameraInfo",
    "/marks": "visualization_msgs/msg/MarkerArray",
    "/plan": "trajectory_msgs/msg/JointTrajectory",
    "/task_instance": "std_msgs/msg/String",
    "/report": "std_msgs/msg/String",
}

#: rosbag2's offered QoS per channel (YAML in the channel metadata): /tf_static is latched
#: (transient local), so a subscriber that joins a replay late still gets it.
_QOS = ("- history: 1\n  depth: {depth}\n  reliability: 1\n  durability: {durability}\n"
        "  deadline:\n    sec: 0\n    nsec: 0\n  lifespan:\n    sec: 0\n    nsec: 0\n  liveliness: 1\n"
        "  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n  avoid_ros_namespace_conventions: false\n")


@dataclass
class JointLog:
    """Joint states as the robot reports them, on its clock: ``times_s`` (N,), ``q``/``qd`` (N, 6)
    in rad and rad/s, ``gripper_m`` (N,) the opening between the fingers."""

    times_s: list[float] = field(default_factory=list)
    q: list[NDArray[np.float64]] = field(default_factory=list)
    qd: list[NDArray[np.float64]] = field(default_factory=list)
    gripper_m: list[float] = field(default_factory=list)

    def add(self, time_s: float, q: NDArray[np.float64], qd: NDArray[np.float64], gripper_m: float) -> None:
        self.times_s.append(float(time_s))
        self.q.append(np.asarray(q, float).copy())
        self.qd.append(np.asarray(qd, float).copy())
        self.gripper_m.append(float(gripper_m))

    def __len__(self) -> int:
        return len(self.times_s)

    def as_dict(self) -> dict[str, Any]:
        return {"dt_s": JOINT_LOG_DT_S, "times_s": [round(t, 4) for t in self.times_s],
                "q": [[round(float(v), 5) for v in q] for q in self.q],
                "gripper_m": [round(g, 5) for g in self.gripper_m]}


# --- the robot's frames ------------------------------------------------------------------------
def link_poses(q: NDArray[np.float64], gripper_m: float, robot: RobotDescription) -> dict[str, SE3]:
    """world_T_<frame> for the arm's link bodies (each turned by its joint), tool0 and the fingers."""
    Ts = fk_all(q)
    out: dict[str, SE3] = {"base_link": SE3.identity()}
    for i, link in enumerate(LINK_NAMES):
        out[link] = SE3.from_matrix(Ts[i]) @ SE3(rot_z(float(q[i])), np.zeros(3))
    tool0 = SE3.from_matrix(Ts[6])
    out["tool0"] = tool0
    palm = robot.gripper.palm_length_m
    for side, sign in (("left", 1.0), ("right", -1.0)):
        out[f"finger_{side}"] = tool0 @ SE3.from_translation([0.0, sign * gripper_m / 2, palm])
    return out


#: child -> parent of the robot's moving frames (the kinematic tree).
PARENTS: dict[str, str] = {
    "shoulder_link": "base_link", "upper_arm_link": "shoulder_link", "forearm_link": "upper_arm_link",
    "wrist_1_link": "forearm_link", "wrist_2_link": "wrist_1_link", "wrist_3_link": "wrist_2_link",
    "tool0": "wrist_3_link", "finger_left": "tool0", "finger_right": "tool0",
}


# --- message builders (plain dicts in the ROS 2 field layout) -----------------------------------
def _stamp(ns: int) -> dict[str, int]:
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def _header(ns: int, frame_id: str) -> dict[str, Any]:
    return {"stamp": _stamp(ns), "frame_id": frame_id}


def _pose(T: SE3) -> tuple[dict[str, float], dict[str, float]]:
    w, x, y, z = (float(v) for v in T.quat)
    tx, ty, tz = (float(v) for v in T.t)
    return {"x": tx, "y": ty, "z": tz}, {"x": x, "y": y, "z": z, "w": w}


def _transform(ns: int, parent: str, child: str, T: SE3) -> dict[str, Any]:
    p, r = _pose(T)
    return {"header": _header(ns, parent), "child_frame_id": child, "transform": {"translation": p, "rotation": r}}


def _image(ns: int, frame: str, img: NDArray[Any], encoding: str) -> dict[str, Any]:
    img = np.ascontiguousarray(img)
    h, w = img.shape[:2]
    return {"header": _header(ns, frame), "height": h, "width": w, "encoding": encoding,
            "is_bigendian": 0, "step": int(img.strides[0]), "data": img.tobytes()}


def depth_mm(depth_m: NDArray[np.floating[Any]]) -> NDArray[np.uint16]:
    """REP 118 ``16UC1``: millimetres, 0 where there is no return (NaN, <= 0) or beyond 65.535 m."""
    d = np.asarray(depth_m, dtype=np.float64)
    mm = np.where(np.isfinite(d) & (d > 0), np.round(d * 1000.0), 0.0)
    mm[mm > 65535] = 0
    return mm.astype(np.uint16)


def _camera_info(ns: int, frame: str, scene: PerceivedScene) -> dict[str, Any]:
    cam = scene.observation.camera
    K = np.asarray(cam.K, float)
    P = np.zeros((3, 4))
    P[:, :3] = K
    return {"header": _header(ns, frame), "height": cam.height, "width": cam.width, "distortion_model": "plumb_bob",
            "d": [0.0] * 5, "k": K.reshape(-1).tolist(), "r": np.eye(3).reshape(-1).tolist(),
            "p": P.reshape(-1).tolist(), "binning_x": 0, "binning_y": 0,
            "roi": {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0, "do_rectify": False}}


_COLOURS = {"red": (0.85, 0.1, 0.1), "orange": (1.0, 0.55, 0.0), "yellow": (0.95, 0.85, 0.1),
            "green": (0.1, 0.7, 0.2), "cyan": (0.0, 0.8, 0.85), "blue": (0.1, 0.3, 0.9),
            "purple": (0.5, 0.2, 0.7), "pink": (1.0, 0.5, 0.7), "brown": (0.5, 0.3, 0.15),
            "gray": (0.5, 0.5, 0.5), "white": (0.95, 0.95, 0.95), "black": (0.1, 0.1, 0.1)}


def mark_rgb(mark_color: str) -> tuple[float, float, float]:
    """A display colour (0..1) for a perceived colour name (grey for anything else)."""
    return _COLOURS.get(mark_color, (0.6, 0.6, 0.6))


def mark_label(mark: Mark, scene: PerceivedScene) -> str:
    return f"{scene.label(mark.id)}: {mark.color} {mark.shape}"


def _marker(ns: int, ident: int, mtype: int, T: SE3, scale: Sequence[float], rgba: Sequence[float],
            text: str = "", namespace: str = "marks", action: int = 0) -> dict[str, Any]:
    p, r = _pose(T)
    return {"header": _header(ns, "world"), "ns": namespace, "id": ident, "type": mtype, "action": action,
            "pose": {"position": p, "orientation": r},
            "scale": {"x": float(scale[0]), "y": float(scale[1]), "z": float(scale[2])},
            "color": {"r": float(rgba[0]), "g": float(rgba[1]), "b": float(rgba[2]), "a": float(rgba[3])},
            "lifetime": {"sec": 0, "nanosec": 0}, "frame_locked": False, "points": [], "colors": [],
            "texture_resource": "", "texture": {"header": _header(0, ""), "format": "", "data": b""},
            "uv_coordinates": [], "text": text, "mesh_resource": "", "mesh_file": {"filename": "", "data": b""},
            "mesh_use_embedded_materials": False}


CUBE, CYLINDER, TEXT_VIEW_FACING, DELETEALL = 1, 3, 9, 3


def marker_array(ns: int, scene: PerceivedScene) -> dict[str, Any]:
    """DELETEALL, then per mark its body (box, or cylinder for round shapes) and its text label."""
    markers = [_marker(ns, 0, CUBE, SE3.identity(), (1, 1, 1), (0, 0, 0, 0), action=DELETEALL)]
    for m in scene.marks:
        length, width, height = (max(float(v), 1e-3) for v in m.extents_m)
        body = m.world_T_mark @ SE3.from_translation([0.0, 0.0, -height / 2])
        round_ = m.shape in ("cylinder", "peg", "bowl", "sphere")
        rgb = mark_rgb(m.color)
        markers.append(_marker(ns, 2 * m.id, CYLINDER if round_ else CUBE, body, (length, width, height),
                               (*rgb, 0.6), namespace="mark_bodies"))
        label_at = SE3.from_translation(m.world_T_mark.t + np.array([0.0, 0.0, 0.04]))
        markers.append(_marker(ns, 2 * m.id + 1, TEXT_VIEW_FACING, label_at, (0.0, 0.0, 0.03), (1, 1, 1, 1),
                               text=mark_label(m, scene), namespace="mark_labels"))
    return {"markers": markers}


def _duration(t_s: float) -> dict[str, int]:
    ns = int(round(t_s * 1e9))
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def timed_parts(parts: Sequence[SubSolution]) -> list[tuple[float, SubSolution]]:
    """Each part with its start time when the parts run back to back (gripper commands take their time)."""
    out: list[tuple[float, SubSolution]] = []
    t = 0.0
    for p in parts:
        out.append((t, p))
        t += p.duration
    return out


def plan_message(ns: int, solution: Solution, robot: RobotDescription) -> dict[str, Any]:
    """The whole planned solution as one JointTrajectory (samples of every arm motion, in order)."""
    points: list[dict[str, Any]] = []
    last_t = -1.0
    for t0, p in timed_parts(solution.parts):
        tr = p.trajectory
        if tr is None:
            continue
        for k in range(len(tr.times)):
            t = t0 + float(tr.times[k])
            if t <= last_t + 1e-9:  # the joint sample of two parts that meet
                continue
            points.append({"positions": tr.q[k].tolist(), "velocities": tr.qd[k].tolist(),
                           "accelerations": tr.qdd[k].tolist(), "effort": [], "time_from_start": _duration(t)})
            last_t = t
    return {"header": _header(ns, "base_link"), "joint_names": list(robot.joint_names), "points": points}


def _string(text: str) -> dict[str, Any]:
    return {"data": text}


# --- the record ----------------------------------------------------------------------------------
def _executed_log(artifacts: RunArtifacts, robot: RobotDescription) -> JointLog:
    """Without a robot-reported log: the executed arm motions laid end to end from the first
    observation (gaps between steps are not known then)."""
    out = JointLog()
    t = artifacts.first.observation.time_s if artifacts.first is not None else 0.0
    for _k, _label, part in artifacts.executed:
        tr = part.trajectory
        assert tr is not None
        g = part.start.gripper_m
        for k in range(len(tr.times)):
            out.add(t + float(tr.times[k]), tr.q[k], tr.qd[k], g)
        t += tr.duration
    return out


def write_record(path: str | Path, report: RunReport, artifacts: RunArtifacts, robot: RobotDescription,
                 joints: JointLog | None = None, start_ns: int | None = None) -> Path:
    """Write the run as an MCAP file of the ``ros2`` profile; returns the path.

    ``joints``: the robot-reported joint states (the sim session logs them); without it the executed
    trajectories stand in. ``start_ns``: UNIX time (ns) of robot time 0 (default: now).
    """
    try:
        from mcap.writer import CompressionType
        from mcap.writer import Writer as McapWriter
        from mcap_ros2._dynamic import serialize_dynamic
    except ImportError as e:  # pragma: no cover - declared dependencies
        raise SemkinError(f"writing MCAP records needs the mcap and mcap-ros2-support packages: {e}") from e

    path = Path(path)
    if path.suffix != ".mcap":
        raise SemkinError(f"record file {str(path)!r}: the name must end in .mcap")
    if joints is None or len(joints) == 0:
        joints = _executed_log(artifacts, robot)
    base = int(time.time_ns() if start_ns is None else start_ns)

    def ns(t_s: float) -> int:
        return base + int(round(t_s * 1e9))

    msgs: list[tuple[int, str, dict[str, Any]]] = []
    t_first = artifacts.first.observation.time_s if artifacts.first is not None else 0.0
    t_end = max([joints.times_s[-1]] if len(joints) else [t_first])
    # static frames
    static = [_transform(ns(0.0), "world", "base_link", SE3.identity()),
              _transform(ns(0.0), "tool0", "tcp", robot.tool0_T_tcp),
              _transform(ns(0.0), "tool0", "camera_color_optical_frame", robot.tool0_T_camera)]
    msgs.append((ns(0.0), "/tf_static", {"transforms": static}))
    # joint states and the moving frames: the robot's links, and the marks of the latest observation
    # (re-sent with every joint state, as a perception node publishes them, so that tf lookups at
    # any later time find them)
    names = [*robot.joint_names, *FINGER_JOINTS]
    scenes = [s for s in (artifacts.first, artifacts.last) if s is not None]
    for t, q, qd, g in zip(joints.times_s, joints.q, joints.qd, joints.gripper_m, strict=True):
        stamp = ns(t)
        msgs.append((stamp, "/joint_states", {"header": _header(stamp, "base_link"), "name": names,
                                              "position": [*map(float, q), g / 2, g / 2],
                                              "velocity": [*map(float, qd), 0.0, 0.0], "effort": []}))
        poses = link_poses(q, g, robot)
        tfs = [_transform(stamp, parent, child, poses[parent].inverse() @ poses[child])
               for child, parent in PARENTS.items()]
        seen = [s for s in scenes if s.observation.time_s <= t + 1e-9]
        if seen:
            tfs += [_transform(stamp, "world", m.frame, m.world_T_mark) for m in seen[-1].marks]
        msgs.append((stamp, "/tf", {"transforms": tfs}))
    # observations: images, intrinsics, marks
    for scene in scenes:
        frame = "camera_color_optical_frame"
        for view in scene.views or (scene,):  # a fused workspace scan: every wrist view it took
            obs = view.observation
            stamp = ns(obs.time_s)
            msgs.append((stamp, "/camera/color/image_raw", _image(stamp, frame, obs.rgb, "rgb8")))
            msgs.append((stamp, "/camera/color/som", _image(stamp, frame, view.som_image, "rgb8")))
            msgs.append((stamp, "/camera/color/camera_info", _camera_info(stamp, frame, view)))
            msgs.append((stamp, "/camera/depth/image_raw", _image(stamp, frame, depth_mm(obs.depth), "16UC1")))
            msgs.append((stamp, "/camera/depth/camera_info", _camera_info(stamp, frame, view)))
        stamp = ns(scene.observation.time_s)
        if scene.views:  # and the fused top-down Set-of-Mark image the router read
            msgs.append((stamp, "/workspace/som", _image(stamp, "world", scene.som_image, "rgb8")))
        msgs.append((stamp, "/marks", marker_array(stamp, scene)))
    # the decision: task instance, plan, report
    if report.plan is not None:
        msgs.append((ns(t_first), "/task_instance", _string(yaml.safe_dump(report.plan, sort_keys=False))))
    if artifacts.solution is not None:
        msgs.append((ns(t_first), "/plan", plan_message(ns(t_first), artifacts.solution, robot)))
    msgs.append((ns(t_end), "/report", _string(report.model_dump_json(indent=2))))

    msgs.sort(key=lambda m: m[0])  # stable: equal stamps keep the order above
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as f:
        w = McapWriter(f, compression=CompressionType.ZSTD)
        w.start(profile="ros2", library="semkin")
        schemas: dict[str, int] = {}
        encoders: dict[str, Any] = {}
        channels: dict[str, int] = {}
        seq: dict[str, int] = {}
        for topic in dict.fromkeys(t for _, t, _ in msgs):
            dtype = TOPIC_TYPES[topic]
            if dtype not in schemas:
                text = msgdef(dtype)
                schemas[dtype] = w.register_schema(dtype, "ros2msg", text.encode())
                encoders[dtype] = serialize_dynamic(dtype, text)[dtype]
            latched = topic == "/tf_static"
            qos = _QOS.format(depth=1 if latched else 10, durability=1 if latched else 2)
            channels[topic] = w.register_channel(topic, "cdr", schemas[dtype], {"offered_qos_profiles": qos})
        for stamp, topic, msg in msgs:
            seq[topic] = seq.get(topic, 0) + 1
            w.add_message(channels[topic], log_time=stamp, publish_time=stamp, sequence=seq[topic],
                          data=encoders[TOPIC_TYPES[topic]](msg))
        w.add_metadata("semkin", {"command": report.command, "status": report.status,
                                  "robot_time_zero_ns": str(base)})
        w.finish()
    log.info("record: %d messages on %d topics -> %s", len(msgs), len(channels), path)
    return path


# --- trajectory.json ------------------------------------------------------------------------------
def _part_dict(step: int, part: SubSolution) -> dict[str, Any]:
    tr = part.trajectory
    assert tr is not None
    return {"step": step, "stage": part.stage, "kind": part.kind, "gripper_m": round(part.start.gripper_m, 5),
            "times_s": [round(float(t), 4) for t in tr.times],
            "q": [[round(float(v), 5) for v in q] for q in tr.q]}


def trajectory_record(report: RunReport, artifacts: RunArtifacts, robot: RobotDescription,
                      joints: JointLog | None = None) -> dict[str, Any]:
    """``trajectory.json``: what the browser view plays (schema in the README)."""
    planned: list[dict[str, Any]] = []
    if artifacts.solution is not None and report.steps:
        try:
            per_step = split_by_step(artifacts.solution, len(report.steps))
        except SemkinError:
            per_step = [list(artifacts.solution.parts)]
        for k, parts in enumerate(per_step, 1):
            planned += [_part_dict(k, p) for p in parts if p.trajectory is not None]
    executed = [_part_dict(k, p) for k, _label, p in artifacts.executed]
    scene = planning_scene(artifacts.first, robot).as_dict()["objects"] if artifacts.first is not None else []
    return {"joint_names": list(robot.joint_names), "planned": planned, "executed": executed,
            "measured": joints.as_dict() if joints is not None else None, "planning_scene": scene}


def write_trajectory_json(path: Path, report: RunReport, artifacts: RunArtifacts, robot: RobotDescription,
                          joints: JointLog | None = None) -> Path:
    path.write_text(json.dumps(trajectory_record(report, artifacts, robot, joints)))
    return path


__all__ = ["JointLog", "JOINT_LOG_DT_S", "TOPIC_TYPES", "write_record", "trajectory_record", "write_trajectory_json",
           "link_poses", "depth_mm"]
