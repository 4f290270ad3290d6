"""Write a scene's renders to disk: rgb.png, depth.png (colourised), depth.npy, state.json, and the
RGB-D files ``semkin perceive --rgb ...`` reads: depth_mm.png, intrinsics.yaml, camera_pose.yaml."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from semkin.core.rgbd_files import write_camera_pose, write_depth_png, write_intrinsics
from semkin.sim.scene_file import load_scene
from semkin.sim.sensor import SensorConfig
from semkin.sim.world import SimWorld


def colorize_depth(depth: NDArray[np.float32]) -> NDArray[np.uint8]:
    """Near = warm, far = cool; invalid (NaN) pixels black."""
    import cv2

    valid = np.isfinite(depth)
    out = np.zeros((*depth.shape, 3), dtype=np.uint8)
    if not valid.any():
        return out
    lo, hi = np.percentile(depth[valid], [1, 99])
    norm = np.clip((depth - lo) / max(hi - lo, 1e-6), 0, 1)
    norm[~valid] = 0
    col = cv2.applyColorMap((255 * (1 - norm)).astype(np.uint8), cv2.COLORMAP_TURBO)[..., ::-1]
    out[valid] = col[valid]
    return out


def write_png(path: Path, rgb: NDArray[np.uint8]) -> None:
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), np.ascontiguousarray(rgb[..., ::-1])):
        raise OSError(f"could not write {path}")


def render_scene_files(scene_file: str | Path, out: str | Path, camera: str = "wrist", pose: str = "observe",
                       settle_s: float = 0.3, sensor: str | SensorConfig | None = None) -> list[Path]:
    """``sensor``: the wrist camera's model (default: the scene file's, else ideal)."""
    spec = load_scene(scene_file)
    world = SimWorld(spec, sensor=sensor)
    try:
        world.reset(q=world.robot.named_pose(pose))
        world.run_for(settle_s)
        return write_renders(world, Path(out), camera)
    finally:
        world.close()


def write_renders(world: SimWorld, out: Path, camera: str = "wrist", prefix: str = "") -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    obs = world.observation(camera)  # through the sensor model for the wrist camera
    rgb, depth = obs.rgb, obs.depth
    paths = [out / f"{prefix}rgb.png", out / f"{prefix}depth.png", out / f"{prefix}depth.npy", out / f"{prefix}state.json"]
    write_png(paths[0], rgb)
    write_png(paths[1], colorize_depth(depth))
    np.save(paths[2], depth)
    world.flush_events()
    state = world.world_state()
    state["events"] = world.events
    # The reported (calibrated) K and pose, as the pipeline gets them; the true ones beside them.
    state["camera"] = {"name": camera, "K": obs.camera.K.tolist(), "world_T_camera": obs.world_T_camera.as_dict(),
                       "true_K": world.camera_info(camera).K.tolist(),
                       "true_world_T_camera": world.world_T_camera(camera).as_dict(),
                       "sensor": world.sensor.config.model_dump(mode="json")}
    paths[3].write_text(json.dumps(state, indent=2))
    paths.append(write_depth_png(out / f"{prefix}depth_mm.png", depth))
    paths.append(write_intrinsics(out / f"{prefix}intrinsics.yaml", world.camera_info(camera)))
    q = world.arm_q() if camera == "wrist" else None
    paths.append(write_camera_pose(out / f"{prefix}camera_pose.yaml", world.world_T_camera(camera), q,
                                   world.gripper_opening() if camera == "wrist" else None))
    return paths
