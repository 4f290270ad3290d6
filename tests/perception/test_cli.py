"""`semkin perceive` as a user runs it."""

import json
from pathlib import Path

from typer.testing import CliRunner

from semkin.cli import app
from semkin.examples import scene_path

SCENE = scene_path("open_world")


def test_perceive_writes_its_four_files(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["perceive", "--scene", str(SCENE), "--out", str(tmp_path), "--json"])
    assert r.exit_code == 0, r.output
    assert {p.name for p in tmp_path.iterdir()} == {"observation.png", "som.png", "marks.json", "scene_facts.md"}
    marks = json.loads((tmp_path / "marks.json").read_text())["marks"]
    assert len(marks) == 9
    assert "| id | shape |" in (tmp_path / "scene_facts.md").read_text()
