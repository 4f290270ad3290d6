"""RGB-D frames on disk: colour, depth, intrinsics and camera pose files (read and written).

* colour: an 8-bit RGB image (PNG, JPEG: whatever OpenCV reads); grey images are expanded.
* depth: a 16-bit PNG in millimetres (0 = no return), as a RealSense or ROS ``16UC1`` image
  (REP 118), or a float32 ``.npy`` in metres (NaN or 0 = no return); registered to the colour
  image (same size, same optical frame).
* intrinsics (YAML or JSON, ``IntrinsicsFile``): ``width``, ``height``, ``fx``, ``fy``, ``cx``,
  ``cy`` in pixels of a rectified pinhole image, and ``pixel_centers``: ``integer`` (OpenCV, ROS
  ``CameraInfo``, RealSense: pixel (u, v)'s centre is at (u, v); the default) or ``half`` (OpenGL,
  the simulator: at (u + 0.5, v + 0.5)). Observations carry K in the ``half`` convention.
* camera pose (YAML or JSON, ``CameraPoseFile``): ``world_T_camera`` of the colour optical frame
  (z forward, x right, y down): ``position`` [x, y, z] m and ``quaternion`` [w, x, y, z];
  optionally the robot state when it was taken: ``joint_positions_rad`` (6) and
  ``gripper_opening_m`` (unknown: NaN).

Unknown keys fail; every error names the file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from semkin.core.errors import ConfigError
from semkin.core.observation import CameraInfo
from semkin.core.se3 import SE3

DEPTH_SUFFIXES = (".png", ".npy")


class IntrinsicsFile(BaseModel):
    """Pinhole intrinsics of a rectified image (pixels)."""

    model_config = ConfigDict(extra="forbid")

    width: int = Field(gt=0, description="image width, px")
    height: int = Field(gt=0, description="image height, px")
    fx: float = Field(gt=0, description="focal length along x, px")
    fy: float = Field(gt=0, description="focal length along y, px")
    cx: float = Field(description="principal point x, px")
    cy: float = Field(description="principal point y, px")
    pixel_centers: Literal["integer", "half"] = Field(
        default="integer", description="integer: OpenCV/ROS/RealSense; half: OpenGL/the simulator")

    def camera_info(self) -> CameraInfo:
        """As an observation's ``CameraInfo`` (K with pixel centres at half-integers)."""
        off = 0.5 if self.pixel_centers == "integer" else 0.0
        K = np.array([[self.fx, 0.0, self.cx + off], [0.0, self.fy, self.cy + off], [0.0, 0.0, 1.0]])
        return CameraInfo(self.width, self.height, K)

    @staticmethod
    def of(info: CameraInfo) -> IntrinsicsFile:
        """``info`` (half-integer pixel centres) written in the OpenCV convention."""
        return IntrinsicsFile(width=info.width, height=info.height, fx=info.fx, fy=info.fy,
                              cx=info.cx - 0.5, cy=info.cy - 0.5, pixel_centers="integer")


class CameraPoseFile(BaseModel):
    """The colour optical frame's pose in the world, and the robot state when the frame was taken."""

    model_config = ConfigDict(extra="forbid")

    frame: Literal["camera_color_optical_frame"] = "camera_color_optical_frame"
    parent: Literal["world"] = "world"
    position: tuple[float, float, float] = Field(description="world_T_camera translation, m")
    quaternion: tuple[float, float, float, float] = Field(description="world_T_camera rotation, w x y z")
    joint_positions_rad: tuple[float, float, float, float, float, float] | None = None
    gripper_opening_m: float | None = None

    def world_T_camera(self) -> SE3:
        q = np.asarray(self.quaternion, dtype=float)
        n = float(np.linalg.norm(q))
        if not 0.99 < n < 1.01:
            raise ConfigError(f"camera pose: quaternion {list(self.quaternion)} is not unit length (norm {n:.4f})")
        return SE3.from_quat(self.position, q / n)


def _load_mapping(path: Path, what: str) -> dict[str, Any]:
    if not path.is_file():
        raise ConfigError(f"{what} file {str(path)!r} does not exist")
    text = path.read_text()
    try:
        data = json.loads(text) if path.suffix.lower() == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as e:
        raise ConfigError(f"{what} file {str(path)!r} is not valid {'JSON' if path.suffix == '.json' else 'YAML'}: {e}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{what} file {str(path)!r}: expected a mapping, got {type(data).__name__}")
    return data


def _validated(model: type[BaseModel], data: dict[str, Any], path: Path, what: str) -> Any:
    try:
        return model.model_validate(data)
    except ValidationError as e:
        errs = "; ".join(f"{'.'.join(str(x) for x in err['loc']) or '(top)'}: {err['msg']}" for err in e.errors())
        raise ConfigError(f"{what} file {str(path)!r}: {errs}; keys: {', '.join(model.model_fields)}") from None


def read_validated(path: str | Path, model: type[BaseModel], what: str) -> Any:
    """A YAML or JSON mapping validated by ``model`` (errors name the file, the key and the valid keys)."""
    p = Path(path)
    return _validated(model, _load_mapping(p, what), p, what)


def read_intrinsics(path: str | Path) -> IntrinsicsFile:
    p = Path(path)
    out: IntrinsicsFile = _validated(IntrinsicsFile, _load_mapping(p, "intrinsics"), p, "intrinsics")
    return out


def read_camera_pose(path: str | Path) -> CameraPoseFile:
    p = Path(path)
    out: CameraPoseFile = _validated(CameraPoseFile, _load_mapping(p, "camera pose"), p, "camera pose")
    return out


def _dump(path: Path, data: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2) + "\n" if path.suffix.lower() == ".json"
                    else yaml.safe_dump(data, sort_keys=False))


def write_intrinsics(path: str | Path, info: CameraInfo) -> Path:
    p = Path(path)
    _dump(p, IntrinsicsFile.of(info).model_dump())
    return p


def write_camera_pose(path: str | Path, world_T_camera: SE3, joint_positions_rad: NDArray[np.float64] | None = None,
                      gripper_opening_m: float | None = None) -> Path:
    p = Path(path)
    data: dict[str, Any] = {"frame": "camera_color_optical_frame", "parent": "world",
                            "position": [float(v) for v in world_T_camera.t],
                            "quaternion": [float(v) for v in world_T_camera.quat]}
    if joint_positions_rad is not None:
        data["joint_positions_rad"] = [float(v) for v in joint_positions_rad]
    if gripper_opening_m is not None:
        data["gripper_opening_m"] = float(gripper_opening_m)
    _dump(p, data)
    return p


def read_rgb(path: str | Path) -> NDArray[np.uint8]:
    import cv2

    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"colour image {str(p)!r} does not exist")
    img = cv2.imread(str(p), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ConfigError(f"colour image {str(p)!r}: OpenCV cannot read it")
    if img.dtype != np.uint8:
        raise ConfigError(f"colour image {str(p)!r}: expected 8 bits per channel, got {img.dtype}")
    if img.ndim == 2:
        img = np.repeat(img[..., None], 3, axis=2)
    elif img.shape[2] == 4:
        img = img[..., :3]
    return np.ascontiguousarray(img[..., ::-1])


def read_depth(path: str | Path) -> NDArray[np.float32]:
    """Depth in metres (float32, NaN = no return) from a 16-bit PNG in mm or a float32 .npy in m."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"depth image {str(p)!r} does not exist")
    suffix = p.suffix.lower()
    if suffix == ".npy":
        d = np.load(p, allow_pickle=False)
        if d.ndim != 2 or d.dtype.kind != "f":
            raise ConfigError(f"depth {str(p)!r}: expected a 2-D float array in metres, got {d.dtype} {d.shape}")
        out = d.astype(np.float32)
        out[~np.isfinite(out) | (out <= 0)] = np.nan
        return out
    if suffix == ".png":
        import cv2

        d = cv2.imread(str(p), cv2.IMREAD_UNCHANGED)
        if d is None or d.dtype != np.uint16 or d.ndim != 2:
            got = "unreadable" if d is None else f"{d.dtype} {d.shape}"
            raise ConfigError(f"depth {str(p)!r}: expected a one-channel 16-bit PNG in millimetres, got {got}")
        out = d.astype(np.float32) / 1000.0
        out[d == 0] = np.nan
        return out
    raise ConfigError(f"depth {str(p)!r}: unknown format {suffix!r}; formats: '.png' (16-bit, mm), '.npy' (float32, m)")


def write_depth_png(path: str | Path, depth_m: NDArray[np.float32]) -> Path:
    """``depth_m`` (NaN = no return) as a 16-bit PNG in millimetres (0 = no return)."""
    import cv2

    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    mm = np.where(np.isfinite(depth_m), np.round(depth_m * 1000.0), 0.0)
    if mm.max(initial=0.0) > 65535:
        raise ConfigError(f"depth {str(p)!r}: {mm.max() / 1000:.1f} m does not fit a 16-bit PNG in mm")
    if not cv2.imwrite(str(p), mm.astype(np.uint16)):
        raise OSError(f"could not write {p}")
    return p


def nan_or(value: float | None) -> float:
    return math.nan if value is None else float(value)
