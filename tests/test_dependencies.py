"""Packaging: every third-party module the package imports is a declared dependency (core or an
extra), every core dependency is imported, and the package ships its py.typed marker."""

from __future__ import annotations

import ast
import re
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "semkin"
#: Modules of optional extras that are not installed here: module -> distribution.
NOT_INSTALLED = {"ultralytics": "ultralytics", "rtde_control": "ur-rtde", "rtde_receive": "ur-rtde",
                 "pyrealsense2": "pyrealsense2"}


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _requirement_name(req: str) -> str:
    return _norm(re.split(r"[<>=!~\[; ]", req, maxsplit=1)[0])


def _imported_modules() -> set[str]:
    mods: set[str] = set()
    for f in SRC.rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.Import):
                mods |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                mods.add(node.module.split(".")[0])
    return {m for m in mods if m != "semkin" and m not in sys.stdlib_module_names and m != "__future__"}


def test_imports_and_declared_dependencies_agree() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    core = {_requirement_name(r) for r in project["dependencies"]}
    extras = {_requirement_name(r) for k, rs in project["optional-dependencies"].items() if k != "dev" for r in rs}
    dists = packages_distributions()
    used: set[str] = set()
    for mod in sorted(_imported_modules()):
        names = {_norm(d) for d in dists.get(mod, [])} or {_norm(NOT_INSTALLED.get(mod, mod))}
        assert names & (core | extras), f"{mod} is imported but no dependency in pyproject.toml provides it"
        used |= names
    assert core <= used, f"declared but never imported: {sorted(core - used)}"
    assert "mink" not in core


def test_package_is_typed() -> None:
    assert (SRC / "py.typed").is_file()
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]["semkin"]
    assert "py.typed" in data
