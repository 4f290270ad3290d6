"""``semkin run --backend ur``: a dry run through the loopback controller writes the commands and
moves nothing; a step declined under --confirm does not move; a real host needs --dry-run or --confirm."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from semkin.cli import app

COMMAND = "press the red button, then go home"


def test_dry_run_writes_the_commands_and_moves_nothing(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["run", COMMAND, "--backend", "ur", "--host", "loopback", "--dry-run",
                                 "--out", str(tmp_path), "--json"])
    assert r.exit_code == 0, r.output
    report = json.loads(r.output.strip().splitlines()[-1])
    assert report["status"] == "succeeded" and [s["primitive"] for s in report["steps"]] == ["button_press", "home"]
    backend = json.loads((tmp_path / "backend.json").read_text())
    assert backend["dry_run"] and backend["speed_scale"] == 0.25
    assert not any(c.startswith("upload") for c in backend["commands"])  # no program went to the controller
    assert any("push down: servoJ x" in c for c in backend["commands"])
    assert any("Hand-E SET POS 255" in c for c in backend["commands"])
    assert all(e["message"] == "dry run: nothing moved" for e in backend["executions"])
    assert "backend.json" in report["files"]


def test_confirm_declined_moves_nothing(tmp_path: Path) -> None:
    # yes to the move to the observe pose (one view: each scan leg would ask), no to step 1
    r = CliRunner().invoke(app, ["run", COMMAND, "--backend", "ur", "--host", "loopback", "--confirm",
                                 "--speed-scale", "1.0", "--views", "1", "--out", str(tmp_path)], input="y\nn\n")
    assert r.exit_code == 1, r.output
    assert r.output.count("Move? [y/N]") == 2
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["failure"]["gate"] == "execution" and "declined by the operator" in report["failure"]["message"]
    backend = json.loads((tmp_path / "backend.json").read_text())
    assert [c.split(":")[0] for c in backend["commands"] if "servoJ" in c or "Hand-E" in c] == ["observe"]
    assert [e["success"] for e in backend["executions"]] == [True, False]


def test_a_real_host_needs_dry_run_or_confirm() -> None:
    r = CliRunner().invoke(app, ["run", COMMAND, "--backend", "ur", "--host", "192.0.2.10"])
    assert r.exit_code == 1 and "runs only with --dry-run or --confirm" in str(r.exception or "") + r.output
    r = CliRunner().invoke(app, ["run", COMMAND, "--dry-run"])
    assert r.exit_code == 1 and "options of --backend ur" in str(r.exception or "") + r.output
