"""What a real robot sees: the only input perception and routing get."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semkin.core.se3 import SE3


@dataclass(frozen=True)
class CameraInfo:
    """Pinhole intrinsics (pixels) of an image of ``width`` x ``height``."""

    width: int
    height: int
    K: NDArray[np.float64]

    @property
    def fx(self) -> float:
        return float(self.K[0, 0])

    @property
    def fy(self) -> float:
        return float(self.K[1, 1])

    @property
    def cx(self) -> float:
        return float(self.K[0, 2])

    @property
    def cy(self) -> float:
        return float(self.K[1, 2])


@dataclass(frozen=True)
class Observation:
    """One RGB-D frame with camera pose and robot state.

    ``depth`` is float32 metres along the optical axis; invalid pixels (no return) are NaN.
    ``world_T_camera`` is the pose of ``camera_color_optical_frame`` (z forward, x right, y down).
    """

    rgb: NDArray[np.uint8]
    depth: NDArray[np.float32]
    camera: CameraInfo
    world_T_camera: SE3
    joint_positions: NDArray[np.float64]
    gripper_opening_m: float
    time_s: float = 0.0


@dataclass(frozen=True)
class RobotState:
    """What the robot reports: arm joints (rad), gripper opening (m), backend time (s)."""

    q: NDArray[np.float64]
    gripper_m: float
    time_s: float
