"""Executors and the streamed trials.jsonl: the same trial gives the same record on 1 or 2 local
workers and on Ray; trials.jsonl is written as trials finish; --resume skips finished trials,
also after a killed run, and refuses a file made with other options."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from semkin import __version__
from semkin.bench import goals as G
from semkin.bench.executor import LocalExecutor, RayExecutor, make_executor, run_jobs
from semkin.bench.paper import run_paper, run_trial
from semkin.bench.scenarios import Trial
from semkin.bench.stream import TrialStream
from semkin.core.errors import ConfigError, SemkinError

#: Fields that measure time, not what the trial did: the only ones allowed to differ between runs.
TIMING = ("wall_s", "timings_ms")


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()]


def _strip(rs: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in TIMING} for r in rs]


RED = {"id": "red_button", "kind": "button", "color": "red", "pose": [0.55, 0.15, 0.0, 0.0]}
BLUE = {"id": "blue_button", "kind": "button", "color": "blue", "pose": [0.55, -0.05, 0.0, 0.0]}


def _press(index: int, button: dict, other: dict) -> Trial:
    goal = [G.Pressed(button["id"], 1), G.Pressed(other["id"], 0)]
    return Trial("open_world", index, 0, {"name": "hand_made", "objects": [RED, BLUE]},
                 f"press the {button['color']} button", [button["id"]], goal)


@pytest.mark.slow
@pytest.mark.flaky(reruns=2)  # planning has time limits: a heavily loaded machine can change a plan
def test_ray_and_local_executors_give_identical_records() -> None:
    # Two short trials (a button press each), whole pipeline and physics, on three executors.
    trials = [_press(0, RED, BLUE), _press(1, BLUE, RED)]
    jobs = [(f"t{t.index}", (t, {"name": "rules"})) for t in trials]
    runs = {name: run_jobs(run_trial, jobs, ex) for name, ex in
            (("local1", LocalExecutor(1)), ("local2", LocalExecutor(2)), ("ray2", RayExecutor(2)))}
    recs = {name: _strip([got[k] for k, _ in jobs]) for name, got in runs.items()}
    assert recs["local1"] == recs["local2"] == recs["ray2"]
    assert all(r["end_to_end"] and r["plan"]["steps"] for r in recs["ray2"])  # real trials, not empty records


def _square(x: int) -> dict:
    return {"x": x, "y": x * x, "pid": os.getpid()}


def test_run_jobs_streams_each_record_and_resume_skips_the_finished(tmp_path: Path) -> None:
    opts = {"seed": 0}
    jobs = [(f"t{i}", (i,)) for i in range(4)]
    seen: list[tuple[int, int, str | None]] = []
    with TrialStream(tmp_path, opts) as stream:
        got = run_jobs(_square, jobs[:2], LocalExecutor(2), stream,
                       lambda n, total, r: seen.append((n, total, r and r["trial_id"])))
    assert seen[0] == (0, 2, None) and [s[0] for s in seen[1:]] == [1, 2]
    assert {k: v["y"] for k, v in got.items()} == {"t0": 0, "t1": 1}
    assert len(_records(tmp_path)) == 2 and len({r["pid"] for r in got.values()}) == 2  # one process per job
    first = {r["trial_id"]: r for r in _records(tmp_path)}
    stream = TrialStream(tmp_path, opts, resume=True)
    assert stream.resumed == 2
    seen.clear()
    got = run_jobs(_square, jobs, LocalExecutor(2), stream, lambda n, total, r: seen.append((n, total, None)))
    stream.finish([k for k, _ in jobs])
    assert seen[0] == (2, 4, None) and len(seen) == 3  # two resumed, two run
    recs = _records(tmp_path)
    assert [r["trial_id"] for r in recs] == ["t0", "t1", "t2", "t3"]
    assert recs[0] == first["t0"] and recs[1] == first["t1"]  # not run again (same worker pid)
    assert all(r["options"] == {**opts, "semkin": __version__} for r in recs)


def test_resume_refuses_other_options_and_drops_a_cut_last_line(tmp_path: Path) -> None:
    with TrialStream(tmp_path, {"seed": 0, "sensor": "ideal"}) as s:
        s.add("a", {"v": 1})
        s.add("b", {"v": 2})
    with pytest.raises(ConfigError, match=r'sensor: "ideal" in the file, "realistic" now'):
        TrialStream(tmp_path, {"seed": 0, "sensor": "realistic"}, resume=True)
    assert len(_records(tmp_path)) == 2  # the refusal changed nothing
    path = tmp_path / "trials.jsonl"
    path.write_text(path.read_text() + '{"trial_id": "c", "v"')  # a kill in the middle of a line
    s = TrialStream(tmp_path, {"seed": 0, "sensor": "ideal"}, resume=True)
    s.close()
    assert sorted(s.done) == ["a", "b"] and len(_records(tmp_path)) == 2
    path.write_text('not json\n{"trial_id": "a"}\n')
    with pytest.raises(ConfigError, match="line 1 is not JSON"):
        TrialStream(tmp_path, {}, resume=True)
    # Without --resume the file starts afresh.
    TrialStream(tmp_path, {}).close()
    assert path.read_text() == ""


def test_executor_choices_are_checked() -> None:
    with pytest.raises(ConfigError, match="executors are 'local', 'ray'"):
        make_executor("dask")
    with pytest.raises(ConfigError, match="--address is an option of --executor ray"):
        make_executor("local", address="auto")
    with pytest.raises(ConfigError, match="at least 1"):
        make_executor("local", workers=0)


def test_ray_missing_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` now fails
    with pytest.raises(SemkinError, match=r"semkin\[ray\]"):
        make_executor("ray")


@pytest.mark.slow
def test_a_killed_run_resumes(tmp_path: Path) -> None:
    out = tmp_path / "run"
    code = ("from pathlib import Path; from semkin.bench.paper import run_paper; "
            f"run_paper(seed=5, trials=2, workers=1, families=('open_world',), out=Path({str(out)!r}))")
    env = {**os.environ, "MUJOCO_GL": "egl"}
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = out / "trials.jsonl"
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if path.exists() and path.read_text().count("\n") >= 1:
                break
            time.sleep(0.1)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the run and its worker, as a kill -9 would
        proc.wait()
    before = _records(out)
    assert len(before) == 1, "the run finished before it could be killed"
    assert not (out / "summary.json").exists()
    res = run_paper(seed=5, trials=2, workers=2, families=("open_world",), out=out, resume=True)
    after = _records(out)
    assert res["resumed"] == len(before)
    assert [r["trial_id"] for r in after] == [f"open_world/5/{i}" for i in range(2)]
    by_id = {r["trial_id"]: r for r in after}
    assert all(by_id[r["trial_id"]] == r for r in before)  # finished trials were not run again
    assert res["table"]["overall"]["trials"] == 2
    with pytest.raises(ConfigError, match="other options"):
        run_paper(seed=5, trials=2, families=("open_world",), out=out, resume=True, sensor="realistic")


def test_progress_bar_with_eta_on_stderr_only_when_asked_or_a_terminal(capsys: pytest.CaptureFixture[str]) -> None:
    from semkin.cli import _progress

    with _progress("bench paper", None) as cb:  # stderr is not a terminal here
        assert cb is None
    with _progress("bench paper", True) as cb:
        cb(1, 4, None)  # one resumed trial
        cb(2, 4, {"trial_id": "open_world/0/3", "category": "passed"})
    err = capsys.readouterr().err
    assert "2/4" in err and "ETA" in err and "open_world/0/3: passed" in err


@pytest.mark.parametrize(("args", "message"), [
    (["bench", "paper", "--executor", "dask", "--trials", "1"], "executors are 'local', 'ray'"),
    (["bench", "paper", "--address", "auto", "--trials", "1"], "--address is an option of --executor ray"),
    (["bench", "sweep", "--levels", "0,high"], "--levels '0,high': a comma-separated list of float values"),
    (["bench", "sweep", "--levels", "0,-1"], "noise level -1.0"),
    (["bench", "sweep", "--families", "kitchen"], "unknown families ['kitchen']"),
])
def test_cli_checks_the_executor_and_sweep_options(args: list[str], message: str, tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from semkin.cli import app

    r = CliRunner().invoke(app, [*args, "--out", str(tmp_path / "o")])
    assert r.exit_code != 0
    assert message in str(r.exception or "") + r.output
    assert not (tmp_path / "o").exists()  # nothing ran, nothing was written
