"""Cameras outside the simulator: RGB-D frames from files, and an Intel RealSense.

Each speaks the camera seam's verbs: ``connect()``, ``observe() -> Observation``,
``disconnect()``, and is a context manager; ``observe()`` before ``connect()`` is an error.
File formats: ``semkin.core.rgbd_files`` (and the README).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any, Literal, Protocol, Self

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field

from semkin.core.errors import ConfigError, SemkinError
from semkin.core.observation import CameraInfo, Observation, RobotState
from semkin.core.rgbd_files import read_camera_pose, read_depth, read_intrinsics, read_rgb, read_validated
from semkin.core.se3 import SE3
from semkin.execution.base import Camera

log = logging.getLogger(__name__)


class CameraError(SemkinError):
    """A camera could not deliver a frame (not connected, no device, a frame that does not fit)."""


class _CameraBase:
    """connect/disconnect guards and the context manager shared by the cameras here."""

    _connected = False

    def connect(self) -> None:
        self._connected = True

    def disconnect(self) -> None:
        self._connected = False

    def _require_connected(self) -> None:
        if not self._connected:
            raise CameraError(f"{type(self).__name__}: call connect() first (or use it as a context manager)")

    def __enter__(self) -> Self:
        self.connect()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.disconnect()


@dataclass(frozen=True)
class RgbdFrame:
    """What a camera itself knows of one frame: colour, depth (float32 m, NaN = no return) registered
    to it, the intrinsics and the time (s). Its pose is the mount's business (:class:`WristCamera`)."""

    rgb: NDArray[np.uint8]
    depth: NDArray[np.float32]
    camera: CameraInfo
    time_s: float = 0.0


#: The files of one frame in a folder: the first name that exists of each.
FRAME_FILES: dict[str, tuple[str, ...]] = {
    "rgb": ("rgb.png", "rgb.jpg"), "depth": ("depth.png", "depth.npy"),
    "intrinsics": ("intrinsics.yaml", "intrinsics.json"), "camera_pose": ("camera_pose.yaml", "camera_pose.json")}


def _frame_paths(folder: Path) -> dict[str, Path | None]:
    out: dict[str, Path | None] = {}
    for key, names in FRAME_FILES.items():
        found = [folder / n for n in names if (folder / n).is_file()]
        if not found and key != "camera_pose":
            raise ConfigError(f"camera folder {str(folder)!r}: no {key} file (one of {', '.join(names)})")
        out[key] = found[0] if found else None
    return out


class FileCamera(_CameraBase):
    """RGB-D frames from files: colour image, depth (16-bit PNG in mm or float32 .npy in m),
    intrinsics and, optionally, the camera pose (YAML or JSON). ``connect()`` reads and checks them
    all; each ``observe()`` (or :meth:`grab`) returns the next frame, the last one repeating.

    One frame: ``FileCamera(rgb, depth, intrinsics, camera_pose)``. A recording:
    :meth:`from_dir` (a folder with one frame's files, or numbered sub-folders each with one).
    Without a camera pose file the frames are for a :class:`WristCamera`, which poses them from the
    robot's joints and the hand-eye calibration; ``observe()`` alone then fails."""

    live = False  # recorded frames: one pose, once

    def __init__(self, rgb: str | Path, depth: str | Path, intrinsics: str | Path,
                 camera_pose: str | Path | None = None) -> None:
        self.frames: list[dict[str, Path | None]] = [
            {"rgb": Path(rgb), "depth": Path(depth), "intrinsics": Path(intrinsics),
             "camera_pose": None if camera_pose is None else Path(camera_pose)}]
        self._obs: list[tuple[RgbdFrame, Observation | None]] = []
        self._next = 0

    @property
    def paths(self) -> dict[str, Path | None]:
        """The first frame's files."""
        return self.frames[0]

    @staticmethod
    def from_dir(folder: str | Path) -> FileCamera:
        """The frames in ``folder``: its own files (``rgb.png``, ``depth.png`` or ``depth.npy``,
        ``intrinsics.yaml``, ``camera_pose.yaml`` optional), else each sub-folder's in name order."""
        d = Path(folder)
        if not d.is_dir():
            raise ConfigError(f"camera folder {str(d)!r} does not exist (or is not a folder)")
        if any((d / n).is_file() for n in FRAME_FILES["rgb"]):
            frames = [_frame_paths(d)]
        else:
            subs = sorted(p for p in d.iterdir() if p.is_dir())
            if not subs:
                raise ConfigError(f"camera folder {str(d)!r}: neither frame files ({', '.join(FRAME_FILES['rgb'])}) "
                                  "nor sub-folders of frames")
            frames = [_frame_paths(s) for s in subs]
        cam = FileCamera(frames[0]["rgb"], frames[0]["depth"], frames[0]["intrinsics"])  # type: ignore[arg-type]
        cam.frames = frames
        return cam

    def connect(self) -> None:
        loaded = []
        for p in self.frames:
            assert p["rgb"] is not None and p["depth"] is not None and p["intrinsics"] is not None
            rgb = read_rgb(p["rgb"])
            depth = read_depth(p["depth"])
            intr = read_intrinsics(p["intrinsics"])
            size = (intr.height, intr.width)
            for name, img in (("rgb", rgb), ("depth", depth)):
                if img.shape[:2] != size:
                    raise ConfigError(f"{name} image {str(p[name])!r} is {img.shape[1]}x{img.shape[0]} px, the "
                                      f"intrinsics {str(p['intrinsics'])!r} say {intr.width}x{intr.height}")
            frame = RgbdFrame(rgb, depth, intr.camera_info())
            obs = None
            if p["camera_pose"] is not None:
                pose = read_camera_pose(p["camera_pose"])
                q = np.full(6, np.nan) if pose.joint_positions_rad is None else np.asarray(pose.joint_positions_rad, float)
                obs = Observation(rgb=rgb, depth=depth, camera=frame.camera, world_T_camera=pose.world_T_camera(),
                                  joint_positions=q, gripper_opening_m=math.nan if pose.gripper_opening_m is None
                                  else pose.gripper_opening_m)
            loaded.append((frame, obs))
        self._obs, self._next = loaded, 0
        super().connect()

    def _advance(self) -> tuple[RgbdFrame, Observation | None]:
        self._require_connected()
        item = self._obs[min(self._next, len(self._obs) - 1)]
        self._next += 1
        return item

    def grab(self) -> RgbdFrame:
        """The next frame's images and intrinsics (the pose files are not read here)."""
        return self._advance()[0]

    def observe(self) -> Observation:
        """The next frame with its recorded camera pose (it needs a camera pose file)."""
        frame, obs = self._advance()
        if obs is None:
            raise CameraError(f"FileCamera: frame {min(self._next, len(self._obs)) - 1} ({str(self.frames[0]['rgb'])!r}"
                              ", ...) has no camera pose file; give one, or mount it as a WristCamera (the pose from "
                              "the robot's joints and the hand-eye calibration)")
        return obs

    def disconnect(self) -> None:
        self._obs = []
        super().disconnect()


def _realsense() -> Any:
    try:
        import pyrealsense2 as rs  # type: ignore[import-not-found]
    except ImportError as e:
        raise CameraError("RealSenseCamera needs pyrealsense2: pip install -e \".[realsense]\"") from e
    return rs


class RealSenseCamera(_CameraBase):
    """An Intel RealSense (D4xx) through ``pyrealsense2`` (the ``realsense`` extra).

    Streams colour (RGB8) and depth (Z16) at ``width`` x ``height`` and ``fps``, aligns depth to
    the colour image (``rs.align``), and reads the colour stream's intrinsics from the device.
    The camera's pose is not the camera's to know: pass ``world_T_camera`` (fixed mount), or set
    it before each ``observe()`` (a wrist camera: the robot's fk times tool0_T_camera).
    """

    def __init__(self, world_T_camera: SE3 | None = None, width: int = 640, height: int = 480, fps: int = 30,
                 serial: str | None = None, warmup_frames: int = 15, timeout_s: float = 5.0) -> None:
        self.world_T_camera = world_T_camera
        self.width, self.height, self.fps = width, height, fps
        self.serial = serial
        self.warmup_frames = warmup_frames
        self.timeout_s = timeout_s
        self._pipe: Any = None
        self._align: Any = None
        self._depth_scale_m = 0.001
        self.info: CameraInfo | None = None

    def connect(self) -> None:
        rs = _realsense()
        cfg = rs.config()
        if self.serial:
            cfg.enable_device(self.serial)
        cfg.enable_stream(rs.stream.color, self.width, self.height, rs.format.rgb8, self.fps)
        cfg.enable_stream(rs.stream.depth, self.width, self.height, rs.format.z16, self.fps)
        pipe = rs.pipeline()
        try:
            profile = pipe.start(cfg)
        except RuntimeError as e:
            raise CameraError(f"RealSense: could not start the pipeline ({e}); serial {self.serial!r}") from None
        self._pipe = pipe
        self._align = rs.align(rs.stream.color)
        self._depth_scale_m = float(profile.get_device().first_depth_sensor().get_depth_scale())
        intr = profile.get_stream(rs.stream.color).as_video_stream_profile().get_intrinsics()
        # RealSense's ppx/ppy put pixel centres at integers; observations use half-integers.
        K = np.array([[intr.fx, 0.0, intr.ppx + 0.5], [0.0, intr.fy, intr.ppy + 0.5], [0.0, 0.0, 1.0]])
        self.info = CameraInfo(int(intr.width), int(intr.height), K)
        if any(abs(c) > 1e-6 for c in intr.coeffs):
            log.warning("RealSense colour stream has distortion %s; perception assumes a rectified image",
                        list(intr.coeffs))
        for _ in range(self.warmup_frames):  # auto exposure settles
            pipe.wait_for_frames(int(self.timeout_s * 1000))
        super().connect()

    def grab(self) -> RgbdFrame:
        """The next frame set: colour, depth aligned to it (m, NaN = no return), the intrinsics."""
        self._require_connected()
        assert self.info is not None
        frames = self._align.process(self._pipe.wait_for_frames(int(self.timeout_s * 1000)))
        color, depth = frames.get_color_frame(), frames.get_depth_frame()
        if not color or not depth:
            raise CameraError("RealSense: a frame set without colour or depth")
        rgb: NDArray[np.uint8] = np.asanyarray(color.get_data()).copy()
        z = np.asanyarray(depth.get_data())
        d = z.astype(np.float32) * np.float32(self._depth_scale_m)
        d[z == 0] = np.nan
        return RgbdFrame(rgb, d, self.info,
                         float(frames.get_timestamp()) / 1000.0 if frames.get_timestamp() else time.time())

    def observe(self) -> Observation:
        """The next frame at the fixed ``world_T_camera`` (a wrist camera: :class:`WristCamera`)."""
        self._require_connected()
        if self.world_T_camera is None:
            raise CameraError("RealSenseCamera: world_T_camera is not set (pass it for a fixed mount, or mount it as "
                              "a WristCamera with a hand-eye calibration)")
        f = self.grab()
        return Observation(rgb=f.rgb, depth=f.depth, camera=f.camera, world_T_camera=self.world_T_camera,
                           joint_positions=np.full(6, np.nan), gripper_opening_m=math.nan, time_s=f.time_s)

    def disconnect(self) -> None:
        if self._pipe is not None:
            try:
                self._pipe.stop()
            finally:
                self._pipe = None
        super().disconnect()


# --- the wrist mount ---------------------------------------------------------------------------
class HandEyeCalibration(BaseModel):
    """An eye-in-hand calibration: ``tool0_T_camera``, the camera's colour optical frame
    (``camera_color_optical_frame``: z forward, x right, y down) in the robot's flange frame
    ``tool0`` (the UR flange: z out of the flange, as ROS's ur_description and URScript's
    ``get_actual_tool_flange_pose`` with a zero TCP offset). Translation in m, rotation as a unit
    quaternion w, x, y, z. The flange, not the TCP: the TCP offset set on the pendant changes with
    the tool, the flange does not (a TCP-relative calibration is ``tool0_T_tcp @ tcp_T_camera``)."""

    model_config = ConfigDict(extra="forbid")

    frame: Literal["camera_color_optical_frame"] = "camera_color_optical_frame"
    parent: Literal["tool0"] = "tool0"
    position: tuple[float, float, float] = Field(description="tool0_T_camera translation, m")
    quaternion: tuple[float, float, float, float] = Field(description="tool0_T_camera rotation, w x y z")

    def tool0_T_camera(self) -> SE3:
        q = np.asarray(self.quaternion, dtype=float)
        n = float(np.linalg.norm(q))
        if not 0.99 < n < 1.01:
            raise ConfigError(f"hand-eye quaternion {list(self.quaternion)} has norm {n:.3f}; expected a unit "
                              "quaternion w, x, y, z")
        return SE3.from_quat(self.position, q / n)

    @staticmethod
    def of(tool0_T_camera: SE3) -> HandEyeCalibration:
        return HandEyeCalibration(position=tuple(float(v) for v in tool0_T_camera.t),  # type: ignore[arg-type]
                                  quaternion=tuple(float(v) for v in tool0_T_camera.quat))  # type: ignore[arg-type]


def read_hand_eye(path: str | Path) -> HandEyeCalibration:
    """A hand-eye file (YAML or JSON: ``frame``, ``parent``, ``position``, ``quaternion``)."""
    out: HandEyeCalibration = read_validated(path, HandEyeCalibration, "hand-eye")
    out.tool0_T_camera()  # a quaternion that is not a rotation fails here, naming the file's values
    return out


class FrameSource(Protocol):
    """A camera that knows its images, not its pose (:class:`FileCamera`, :class:`RealSenseCamera`)."""

    def connect(self) -> None: ...

    def disconnect(self) -> None: ...

    def grab(self) -> RgbdFrame: ...


class WristCamera(Camera):
    """A camera on the robot's flange, as a real robot offers it: each frame from ``source``, posed
    at ``world_T_camera = fk(q) @ tool0_T_camera`` with ``q`` (and the gripper opening) read from the
    robot just before the frame. The world frame is the robot's base frame.

    ``robot_state`` is the backend's ``state`` (a dry run reports where the arm would be)."""

    name = "wrist"

    def __init__(self, source: FrameSource, robot_state: Callable[[], RobotState], tool0_T_camera: SE3,
                 label: str = "") -> None:
        self.source = source
        #: Recorded frames (a FileCamera) are not live: they were taken from one pose, once.
        self.live = not isinstance(source, FileCamera)
        self.robot_state = robot_state
        self.tool0_T_camera = tool0_T_camera
        self.label = label or type(source).__name__

    def _connect(self) -> None:
        self.source.connect()

    def _disconnect(self) -> None:
        self.source.disconnect()

    def _observe(self) -> Observation:
        from semkin.robot.kinematics import fk

        s = self.robot_state()
        frame = self.source.grab()
        q = np.asarray(s.q, dtype=float)
        if q.shape != (6,) or not np.isfinite(q).all():
            raise CameraError(f"WristCamera ({self.label}): the robot reported joints {q.tolist()}; cannot pose the frame")
        return Observation(rgb=frame.rgb, depth=frame.depth, camera=frame.camera,
                           world_T_camera=fk(q) @ self.tool0_T_camera, joint_positions=q.copy(),
                           gripper_opening_m=float(s.gripper_m), time_s=float(s.time_s))
