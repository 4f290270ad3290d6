"""The simulated world: scene files -> MuJoCo model around the robot description; physics,
rendering, and ground truth for evaluation."""

from semkin.sim.scene_file import SceneObject, SceneSpec, load_scene, parse_scene
from semkin.sim.world import SimWorld

__all__ = ["SceneSpec", "SceneObject", "load_scene", "parse_scene", "SimWorld"]
