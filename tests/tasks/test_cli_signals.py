"""Issue 14, item 1: a run killed by SIGINT or SIGTERM leaves its record. A real `semkin run` in a
subprocess, a real signal once report.json shows an executed step: the arm is stopped, the exit
code is what shells expect, report.json says what moved and why the run ended, and it was never
seen half-written (every read while the run went on parsed: the report is replaced by rename)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest


def _read(path: Path, torn: list[str]) -> dict[str, Any] | None:
    try:
        text = path.read_text()
    except FileNotFoundError:
        return None
    try:
        return json.loads(text)  # type: ignore[no-any-return]
    except json.JSONDecodeError:
        torn.append(text[-200:])
        return None


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_during_the_run_stops_the_arm_and_leaves_the_report(tmp_path: Path, sig: signal.Signals,
                                                                     code: int) -> None:
    out = tmp_path / "run"
    env = {**os.environ, "MUJOCO_GL": "egl", "COLUMNS": "200"}
    proc = subprocess.Popen([sys.executable, "-m", "semkin.cli", "run", "fill the middle row", "--scene", "pegboard_5x5",
                             "--out", str(out), "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env)
    torn: list[str] = []
    seen_running = False
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            r = _read(out / "report.json", torn)
            if r is not None:
                seen_running |= r["status"] == "running"
                if any(s["executed"] for s in r["steps"]):
                    break
            time.sleep(0.02)
        assert proc.poll() is None, f"the run ended before a step executed: {proc.communicate()}"
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code, stderr
    assert seen_running and not torn  # written from the start, never seen half-written
    assert not [p.name for p in out.iterdir() if p.name.endswith(".tmp")]
    report = json.loads((out / "report.json").read_text())
    assert json.loads(stdout)["failure"] == report["failure"]
    assert report["status"] == "failed"
    assert report["failure"]["gate"] == "interrupted" and report["failure"]["signal"] == sig.name
    assert f"interrupted by {sig.name}" in report["failure"]["message"] and "the arm was stopped" in report["failure"]["message"]
    # what moved: every step listed, the first executed and verified, the events of what ran
    steps = report["steps"]
    assert len(steps) == 5 and steps[0]["executed"] and steps[0]["execution"] == "full" and steps[0]["segments"]
    assert {"grasp", "insert"} <= {e["type"] for e in report["events"]}
    assert [s["execution"] for s in steps[1:]].count("partial") <= 1 and steps[-1]["execution"] == "none"
    # the simulator agrees: no more pegs seated than steps that ran (in full, or the one cut short)
    ev = report["evaluation"]
    filled = {b: len(v["filled"]) - len(ev["before"]["pegboards"][b]["filled"]) for b, v in ev["after"]["pegboards"].items()}
    full = sum(s["execution"] == "full" for s in steps)
    begun = sum(s["execution"] != "none" for s in steps)
    assert full <= sum(filled.values()) <= begun
    # the pictures were written on the way out
    assert {"observation.png", "som.png", "plan.yaml", "trajectory.json"} <= {p.name for p in out.iterdir()}
    assert "report.json" in {p.name for p in out.iterdir()}
