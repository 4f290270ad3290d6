"""Packaging: one source for the version, ``semkin --version``, and a plain (non-editable) install
that ships the example scenes and the templates, so ``semkin run`` / ``semkin demo`` work from it."""

from __future__ import annotations

import importlib.metadata
import json
import os
import shutil
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

import semkin
from semkin.cli import app

ROOT = Path(__file__).resolve().parents[1]


def test_the_version_has_one_source() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert project["license"] == "Apache-2.0"  # an SPDX expression, not the deprecated table
    assert importlib.metadata.version("semkin") == semkin.__version__


def test_cli_version() -> None:
    r = CliRunner().invoke(app, ["--version"])
    assert r.exit_code == 0 and r.stdout == f"semkin {semkin.__version__}\n"


@pytest.mark.slow
def test_a_plain_install_ships_scenes_and_templates_and_runs(tmp_path: Path) -> None:
    # Build from a copy: setuptools writes build/ next to pyproject.toml.
    src = tmp_path / "src_copy"
    shutil.copytree(ROOT / "src", src / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    for f in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / f, src / f)
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-w", str(tmp_path / "dist"),
                    str(src)], check=True, capture_output=True, timeout=120)
    (wheel,) = (tmp_path / "dist").glob("semkin-*.whl")
    assert wheel.name.startswith(f"semkin-{semkin.__version__}-")
    names = set(zipfile.ZipFile(wheel).namelist())
    # Every file of the package is in the wheel: modules, scenes, templates, prompts, calibration data.
    package = {p.relative_to(ROOT / "src").as_posix() for p in (ROOT / "src" / "semkin").rglob("*")
               if p.is_file() and "__pycache__" not in p.parts}
    assert not package - names, f"missing from the wheel: {sorted(package - names)}"
    assert {"semkin/examples/scenes/open_world.yaml", "semkin/examples/scenes/pegboard_5x5.yaml"} <= names
    assert sum(n.endswith(".yaml") and "/examples/" not in n for n in names) >= 4  # the primitives' templates
    assert not any(n.startswith(("examples/", "tests/")) for n in names)

    # Install it (no dependencies: they are this environment's) and run the CLI from that copy only.
    site = tmp_path / "site"
    subprocess.run([*pip, "install", "--no-deps", "--no-index", "--target", str(site), str(wheel)], check=True,
                   capture_output=True, timeout=120)
    env = {**os.environ, "PYTHONPATH": str(site), "MUJOCO_GL": "egl"}
    where = subprocess.run([sys.executable, "-c", "import semkin; print(semkin.__file__)"], cwd=tmp_path, env=env,
                           capture_output=True, text=True, check=True).stdout.strip()
    assert Path(where).is_relative_to(site), where
    r = subprocess.run([sys.executable, "-m", "semkin.cli", "run", "--scene", "open_world", "--out", str(tmp_path / "run"),
                        "--json", "go home"], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    report = json.loads(r.stdout)
    assert report["status"] == "succeeded" and Path(report["scene"]).is_relative_to(site)
    assert (tmp_path / "run" / "som.png").is_file()
