"""The backends and cameras by ``type`` name (``semkin run --backend NAME --camera NAME``). Each
factory imports its implementation when called, so a real robot's or camera's driver stays an
optional dependency."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from semkin.core.observation import RobotState
from semkin.core.registry import Registry
from semkin.execution.base import Backend, Camera
from semkin.execution.config import (
    FileCameraConfig,
    RealSenseCameraConfig,
    SimBackendConfig,
    SimCameraConfig,
    UrBackendConfig,
)

BACKENDS: Registry[Backend] = Registry("backend")
CAMERAS: Registry[Camera] = Registry("camera")


def _sim(config: SimBackendConfig, *, world: Any) -> Backend:
    from semkin.execution.sim import SimBackend

    return SimBackend(world, config)


def _ur(config: UrBackendConfig, **context: Any) -> Backend:
    from semkin.execution.ur import UrBackend

    return UrBackend(config, **context)


BACKENDS.register("sim", _sim, SimBackendConfig, "the embedded MuJoCo workcell, built from the scene file")
BACKENDS.register("ur", _ur, UrBackendConfig, "a UR5e + Robotiq Hand-E over RTDE and the gripper URCap (--host)")


def default_hand_eye() -> Path:
    """The simulated wrist camera's mount, as a hand-eye file (``examples/rgbd/hand_eye.yaml``)."""
    return Path(__file__).resolve().parents[1] / "examples" / "rgbd" / "hand_eye.yaml"


def _sim_camera(config: SimCameraConfig, *, world: Any, **_: Any) -> Camera:
    from semkin.execution.sim import SimCamera

    return SimCamera(world, config.camera)


def _file_camera(config: FileCameraConfig, *, robot_state: Callable[[], RobotState], **_: Any) -> Camera:
    from semkin.execution.cameras import FileCamera, WristCamera, read_hand_eye

    he = read_hand_eye(config.hand_eye or default_hand_eye())
    return WristCamera(FileCamera.from_dir(config.path), robot_state, he.tool0_T_camera(), f"files {config.path}")


def _realsense_camera(config: RealSenseCameraConfig, *, robot_state: Callable[[], RobotState], **_: Any) -> Camera:
    from semkin.execution.cameras import RealSenseCamera, WristCamera, read_hand_eye

    he = read_hand_eye(config.hand_eye)
    rs = RealSenseCamera(None, config.width_px, config.height_px, config.fps, config.serial, config.warmup_frames,
                         config.timeout_s)
    return WristCamera(rs, robot_state, he.tool0_T_camera(), "RealSense")


CAMERAS.register("sim", _sim_camera, SimCameraConfig, "the scene's simulated wrist camera (needs a scene)")
CAMERAS.register("file", _file_camera, FileCameraConfig,
                 "recorded RGB-D frames (--camera-path DIR), posed from the robot's joints and --hand-eye")
CAMERAS.register("realsense", _realsense_camera, RealSenseCameraConfig,
                 "an Intel RealSense on the flange (extra realsense), posed from the joints and --hand-eye")

__all__ = ["BACKENDS", "CAMERAS", "default_hand_eye"]
