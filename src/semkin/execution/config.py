"""Configs of the backends (locked: unknown keys fail; units in the field names).

Kept apart from the implementations so that choosing a backend by name imports nothing heavy.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class SimBackendConfig(BaseModel):
    """The MuJoCo workcell (``--backend sim``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    start_tolerance_rad: float = Field(default=0.03, gt=0,
                                       description="how far the arm may be from a solution's start, rad")
    tracking_tolerance_rad: float = Field(default=0.05, gt=0,
                                          description="the largest tracking error still counted as success, rad")
    settle_s: float = Field(default=0.2, ge=0, description="time to hold the last target after a solution, s")


class UrBackendConfig(BaseModel):
    """A real UR5e + Hand-E (``--backend ur``): RTDE on 30004, the script on 30002, the Hand-E
    URCap socket on 63352. Motions are streamed as servoJ targets through RTDE input registers."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    host: str = Field(default="127.0.0.1", min_length=1, description="the controller's address")
    rtde_port: int = Field(default=30004, ge=1, le=65535, description="RTDE port")
    script_port: int = Field(default=30002, ge=1, le=65535,
                             description="the port the URScript program is sent to (30002 secondary, 30003 real-time)")
    gripper_port: int = Field(default=63352, ge=1, le=65535, description="Robotiq Grippers URCap socket port")
    speed_scale: float = Field(default=0.25, gt=0, le=1.0,
                               description="the planned trajectories run at this fraction of their speed (time "
                                           "stretched by 1/scale); 0.25 for a first run")
    frequency_hz: float = Field(default=125.0, ge=10, le=500, description="servoJ streaming and RTDE output rate, Hz")
    tracking_tolerance_rad: float = Field(default=0.05, gt=0,
                                          description="a joint further than this from its target stops the run, rad")
    start_tolerance_rad: float = Field(default=0.03, gt=0,
                                       description="how far the arm may be from a solution's start, rad")
    settle_tolerance_rad: float = Field(default=0.002, gt=0, description="at rest when this close to the end, rad")
    settle_s: float = Field(default=0.5, ge=0, description="the most time to wait for the arm to settle, s")
    stop_deceleration_rps2: float = Field(default=3.0, gt=0, le=40, description="stopJ deceleration, rad/s^2")
    lookahead_s: float = Field(default=0.1, ge=0.03, le=0.2, description="servoJ lookahead time, s")
    gain: float = Field(default=300.0, ge=100, le=2000, description="servoJ proportional gain")
    gripper_speed_mps: float = Field(default=0.150, gt=0, le=0.150, description="Hand-E finger speed, m/s")
    gripper_timeout_s: float = Field(default=3.0, gt=0, description="the most time a gripper move may take, s")
    timeout_s: float = Field(default=2.0, gt=0, description="no answer or data for this long = connection lost, s")
    dry_run: bool = Field(default=False, description="check and record the commands, move nothing")


class SimCameraConfig(BaseModel):
    """The simulated wrist camera of the scene's SimWorld (``--camera sim``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    camera: Literal["wrist"] = Field(default="wrist", description="the SimWorld camera")


class FileCameraConfig(BaseModel):
    """Recorded RGB-D frames replayed as the wrist camera (``--camera file --camera-path DIR``):
    DIR holds one frame's files or numbered sub-folders of frames (README, "RGB-D files"); each
    observation takes the next frame, the last one repeating, posed from the robot's joints."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    path: Path = Field(description="the folder of frames")
    hand_eye: Path | None = Field(default=None, description="hand-eye file (tool0_T_camera); default: the "
                                                            "simulated camera's mount (examples/rgbd/hand_eye.yaml)")


class RealSenseCameraConfig(BaseModel):
    """An Intel RealSense D4xx on the flange (``--camera realsense``, extra ``realsense``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    hand_eye: Path = Field(description="hand-eye file (tool0_T_camera) of this camera on this arm")
    width_px: int = Field(default=640, gt=0, description="colour and depth width, px")
    height_px: int = Field(default=480, gt=0, description="colour and depth height, px")
    fps: int = Field(default=30, gt=0, description="frame rate, 1/s")
    serial: str | None = Field(default=None, description="the camera's serial number (default: the first found)")
    warmup_frames: int = Field(default=15, ge=0, description="frames dropped while auto exposure settles")
    timeout_s: float = Field(default=5.0, gt=0, description="the most time to wait for a frame, s")


__all__ = ["FileCameraConfig", "RealSenseCameraConfig", "SimBackendConfig", "SimCameraConfig", "UrBackendConfig"]
