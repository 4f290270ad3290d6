"""The robustness sweep: the same trials at each noise level, rates with Wilson intervals, outputs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from semkin.bench.executor import LocalExecutor
from semkin.bench.sweep import run_sweep, sensor_at, wilson
from semkin.core.errors import ConfigError
from semkin.sim.sensor import sensor_config


def test_wilson_interval() -> None:
    assert wilson(0, 0) is None
    lo, hi = wilson(8, 10)  # type: ignore[misc]
    assert (lo, hi) == pytest.approx((0.4902, 0.9433), abs=1e-4)  # the textbook value
    assert wilson(10, 10)[1] == 1.0 and wilson(0, 10)[0] == 0.0  # type: ignore[index]


def test_levels_map_to_the_sensor_presets() -> None:
    assert sensor_at(0) == "ideal"
    assert sensor_config(sensor_at(1.0), seed=3) == sensor_config("realistic", seed=3)
    with pytest.raises(ConfigError, match="noise level"):
        run_sweep(levels=(0.0, -1.0))
    with pytest.raises(ConfigError, match="unknown families"):
        run_sweep(families=("kitchen",))


@pytest.mark.slow
def test_a_small_sweep_writes_its_outputs(tmp_path: Path) -> None:
    res = run_sweep(levels=(0.0, 2.0), seeds=(10,), families=("open_world",), trials=1, executor=LocalExecutor(2),
                    out=tmp_path)
    assert res["executor"] == "local" and res["workers"] == 2 and res["out"] == str(tmp_path)
    assert {"trials.jsonl", "sweep.json", "sweep.png"} <= {p.name for p in tmp_path.iterdir()}
    recs = [json.loads(line) for line in (tmp_path / "trials.jsonl").read_text().splitlines()]
    assert [r["trial_id"] for r in recs] == ["0/open_world/10/0", "2/open_world/10/0"]
    assert recs[0]["command"] == recs[1]["command"] and [r["noise_level"] for r in recs] == [0.0, 2.0]
    saved = json.loads((tmp_path / "sweep.json").read_text())
    for lv in ("0", "2"):
        row = saved["by_level"][lv]["overall"]
        assert row["trials"] == 1 and row["end_to_end_count"] in ("0/1", "1/1")
        assert row["end_to_end"] == float(recs[int(lv) // 2]["end_to_end"])
    # Resuming a sub-sweep runs nothing and keeps the other level's records in the file.
    less = run_sweep(levels=(0.0,), seeds=(10,), families=("open_world",), trials=1, out=tmp_path, resume=True)
    assert less["resumed"] == 2 and set(less["by_level"]) == {"0"} and json.loads(json.dumps(less["by_level"]["0"])) == saved["by_level"]["0"]
    assert len((tmp_path / "trials.jsonl").read_text().splitlines()) == 2
