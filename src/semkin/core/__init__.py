"""Poses, frames, errors and small shared utilities."""

from semkin.core.errors import ConfigError, SceneError, SemkinError
from semkin.core.frames import FrameTree
from semkin.core.se3 import SE3

__all__ = ["SE3", "FrameTree", "SemkinError", "SceneError", "ConfigError"]
