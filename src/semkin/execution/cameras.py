"""Cameras outside the simulator: RGB-D frames from files, and an Intel RealSense.

Each speaks the camera seam's verbs: ``connect()``, ``observe() -> Observation``,
``disconnect()``, and is a context manager; ``observe()`` before ``connect()`` is an error.
File formats: ``semkin.core.rgbd_files`` (and the README).
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path
from types import TracebackType
from typing import Any, Self

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError, SemkinError
from semkin.core.observation import CameraInfo, Observation
from semkin.core.rgbd_files import read_camera_pose, read_depth, read_intrinsics, read_rgb
from semkin.core.se3 import SE3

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


class FileCamera(_CameraBase):
    """One RGB-D frame from files: colour image, depth (16-bit PNG in mm or float32 .npy in m),
    intrinsics and camera pose (YAML or JSON). ``connect()`` reads and checks them all; each
    ``observe()`` returns that frame."""

    def __init__(self, rgb: str | Path, depth: str | Path, intrinsics: str | Path, camera_pose: str | Path) -> None:
        self.paths = {"rgb": Path(rgb), "depth": Path(depth), "intrinsics": Path(intrinsics),
                      "camera_pose": Path(camera_pose)}
        self._obs: Observation | None = None

    def connect(self) -> None:
        p = self.paths
        rgb = read_rgb(p["rgb"])
        depth = read_depth(p["depth"])
        intr = read_intrinsics(p["intrinsics"])
        pose = read_camera_pose(p["camera_pose"])
        size = (intr.height, intr.width)
        for name, img in (("rgb", rgb), ("depth", depth)):
            if img.shape[:2] != size:
                raise ConfigError(f"{name} image {str(p[name])!r} is {img.shape[1]}x{img.shape[0]} px, the intrinsics "
                                  f"{str(p['intrinsics'])!r} say {intr.width}x{intr.height}")
        q = np.full(6, np.nan) if pose.joint_positions_rad is None else np.asarray(pose.joint_positions_rad, float)
        self._obs = Observation(rgb=rgb, depth=depth, camera=intr.camera_info(), world_T_camera=pose.world_T_camera(),
                                joint_positions=q,
                                gripper_opening_m=math.nan if pose.gripper_opening_m is None else pose.gripper_opening_m)
        super().connect()

    def observe(self) -> Observation:
        self._require_connected()
        assert self._obs is not None
        return self._obs

    def disconnect(self) -> None:
        self._obs = None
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

    def observe(self) -> Observation:
        self._require_connected()
        if self.world_T_camera is None:
            raise CameraError("RealSenseCamera: world_T_camera is not set (pass it, or set it before observe())")
        assert self.info is not None
        frames = self._align.process(self._pipe.wait_for_frames(int(self.timeout_s * 1000)))
        color, depth = frames.get_color_frame(), frames.get_depth_frame()
        if not color or not depth:
            raise CameraError("RealSense: a frame set without colour or depth")
        rgb: NDArray[np.uint8] = np.asanyarray(color.get_data()).copy()
        z = np.asanyarray(depth.get_data())
        d = z.astype(np.float32) * np.float32(self._depth_scale_m)
        d[z == 0] = np.nan
        return Observation(rgb=rgb, depth=d, camera=self.info, world_T_camera=self.world_T_camera,
                           joint_positions=np.full(6, np.nan), gripper_opening_m=math.nan,
                           time_s=float(frames.get_timestamp()) / 1000.0 if frames.get_timestamp() else time.time())

    def disconnect(self) -> None:
        if self._pipe is not None:
            try:
                self._pipe.stop()
            finally:
                self._pipe = None
        super().disconnect()
