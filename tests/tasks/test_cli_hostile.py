"""Issue 14: the `semkin` command under hostile input, run as a user runs it (a subprocess)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from semkin.examples import scene_path
from tests.semantics.test_vlm_hostile import KEY, Server, echo_key

SCENE = scene_path("open_world")


def semkin(*args: str, env: dict[str, str] | None = None, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    e = {**os.environ, "MUJOCO_GL": "egl", "COLUMNS": "200", **(env or {})}
    return subprocess.run([sys.executable, "-m", "semkin.cli", *args], capture_output=True, text=True, timeout=timeout,
                          env=e)


def test_markup_in_a_command_is_printed_not_parsed(tmp_path: Path) -> None:
    r = semkin("run", "--scene", str(SCENE), "--out", str(tmp_path), "press the [/red] button")
    assert r.returncode == 3, r.stderr  # refused: no such word; the printer did not crash on "[/red]"
    assert "Traceback" not in r.stderr and "'press the [/red] button'" in r.stderr


def _scene(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "s.yaml"
    p.write_text(text)
    return p


def test_scene_errors_are_one_escaped_line_exit_1_and_json_with_json(tmp_path: Path) -> None:
    p = _scene(tmp_path, "objects:\n  - {id: a, kind: box, color: '[/x]', pose: [0.5, 0.0, 0.0, 0.0]}\n")
    r = semkin("scene", "check", str(p))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "unknown colour '[/x]'" in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    r = semkin("scene", "check", "--json", str(p))
    err = json.loads(r.stdout)
    assert r.returncode == 1 and err["error"] == "SceneError" and "[/x]" in err["message"]
    # An `inf` size keeps its value in the message (it was eaten as markup).
    p = _scene(tmp_path, "objects:\n  - {id: a, kind: box, size: [.inf, 0.05, 0.05], pose: [0.5, 0.0, 0.0, 0.0]}\n")
    r = semkin("scene", "check", str(p))
    assert r.returncode == 1 and "got inf" in r.stderr and "size" in r.stderr, r.stderr
    # -v shows the traceback.
    r = semkin("-v", "scene", "check", str(p))
    assert r.returncode == 1 and "Traceback" in r.stderr


def test_a_semkin_error_logged_during_a_run_has_no_traceback_unless_verbose() -> None:
    code = ("import logging, semkin.cli as c\n"
            "c._main(verbose={v})\n"
            "try:\n    raise c.SemkinError('boom [/red]')\n"
            "except c.SemkinError:\n    logging.getLogger('semkin.app.orchestrator').exception('run failed')\n")
    quiet = subprocess.run([sys.executable, "-c", code.format(v=False)], capture_output=True, text=True, timeout=60)
    assert "run failed" in quiet.stderr and "Traceback" not in quiet.stderr
    loud = subprocess.run([sys.executable, "-c", code.format(v=True)], capture_output=True, text=True, timeout=60)
    assert "Traceback" in loud.stderr


def test_api_key_echoed_by_the_server_is_in_no_file_and_no_output(tmp_path: Path) -> None:
    with Server([echo_key(401)]) as srv:
        r = semkin("run", "--scene", str(SCENE), "--out", str(tmp_path), "--router", "openai", "--base-url", srv.url,
                   "--deadline-s", "20", "--json", "press the red button", env={"SEMKIN_VLM_API_KEY": KEY})
    assert srv.requests and srv.requests[0]["headers"]["Authorization"] == f"Bearer {KEY}"
    assert r.returncode == 1, r.stderr
    report = json.loads(r.stdout)
    assert report["failure"]["gate"] == "translation" and "[REDACTED]" in report["failure"]["message"]
    written = "".join(f.read_text(errors="replace") for f in tmp_path.iterdir() if f.suffix in (".json", ".yaml", ".md"))
    assert KEY not in r.stdout + r.stderr + written


def test_deadline_s_is_an_openai_option(tmp_path: Path) -> None:
    r = semkin("run", "--scene", str(SCENE), "--out", str(tmp_path), "--deadline-s", "5", "go home")
    assert r.returncode == 1 and "--deadline-s are options of --router openai" in r.stderr
    from semkin.cli import _make_router

    assert _make_router("openai", "http://127.0.0.1:9/v1", None, deadline_s=2.5).config.deadline_s == 2.5
