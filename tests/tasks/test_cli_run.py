"""`semkin run` as a user runs it: files, JSON on stdout, exit codes."""

import json
from pathlib import Path

from typer.testing import CliRunner

from semkin.cli import app
from semkin.examples import scene_path

SCENE = scene_path("open_world")


def test_run_writes_its_files_and_exits_0(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["run", "--scene", str(SCENE), "--out", str(tmp_path), "--json", "press the blue button"])
    assert r.exit_code == 0, r.output
    report = json.loads(r.stdout)
    assert report["status"] == "succeeded" and report["evaluation"]["after"]["buttons"]["blue_button"]["presses"] == 1
    for f in ("observation.png", "som.png", "scene_facts.md", "marks.json", "plan.yaml", "stage_tree.txt",
              "trajectory.png", "report.json"):
        assert (tmp_path / f).is_file(), f
    assert json.loads((tmp_path / "report.json").read_text())["command"] == "press the blue button"


def test_refusal_exits_3_and_unknown_router_is_a_clear_error(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["run", "--scene", str(SCENE), "--out", str(tmp_path), "--json", "press the paint brush"])
    assert r.exit_code == 3, r.output
    assert json.loads(r.stdout)["plan"]["status"] in ("infeasible", "clarify")
    r = CliRunner().invoke(app, ["run", "--scene", str(SCENE), "--router", "gpt", "go home"])
    assert r.exit_code != 0 and "unknown router 'gpt'; routers: 'rules', 'openai'" in str(r.exception or r.output)


def test_exit_codes_are_distinct_from_the_usage_error() -> None:
    from semkin.app.report import EXIT_CODES

    r = CliRunner().invoke(app, ["run", "--no-such-option", "go home"])
    assert r.exit_code == 2  # click's usage error
    assert EXIT_CODES == {"succeeded": 0, "failed": 1, "refused": 3, "running": 1}
    assert 2 not in EXIT_CODES.values()
