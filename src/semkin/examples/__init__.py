"""The example scenes shipped with semkin (package data: they come with ``pip install semkin``).

    from semkin.examples import scene_path, scene_names
    spec = load_scene(scene_path("open_world"))

``resolve_scene`` is what the CLI's ``--scene`` takes: a scene file, or the name of a shipped one.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from semkin.core.errors import ConfigError, choices


def scenes_dir() -> Path:
    """The folder of the shipped scene files."""
    d = files(__name__) / "scenes"
    if not isinstance(d, Path):  # a zipped install: semkin is always installed as files
        raise ConfigError(f"semkin's example scenes are not on the file system ({d!r}); install semkin unzipped")
    return d


def scene_files() -> list[Path]:
    """Every shipped scene file, sorted by name."""
    return sorted(scenes_dir().glob("*.yaml"))


def scene_names() -> tuple[str, ...]:
    """The shipped scenes' names (file names without ``.yaml``)."""
    return tuple(p.stem for p in scene_files())


def scene_path(name: str) -> Path:
    """The file of the shipped scene ``name`` (``open_world`` or ``open_world.yaml``)."""
    stem = name.removesuffix(".yaml")
    p = scenes_dir() / f"{stem}.yaml"
    if stem != Path(stem).name or not p.is_file():
        raise ConfigError(f"no example scene {name!r}; shipped scenes: {choices(scene_names())}")
    return p


def resolve_scene(scene: str | Path) -> Path:
    """A scene file that exists, else the shipped scene of that name; else an error naming both."""
    p = Path(scene)
    if p.is_file():
        return p
    if p.name == str(scene) and p.stem in scene_names():
        return scene_path(p.stem)
    raise ConfigError(f"scene {str(scene)!r}: no such file, and no shipped scene of that name; "
                      f"shipped scenes: {choices(scene_names())}")


__all__ = ["resolve_scene", "scene_files", "scene_names", "scene_path", "scenes_dir"]
