"""`semkin bench screen` runs and scores what it reads."""

from __future__ import annotations

from semkin.bench.screen_bench import run_screen_bench


def test_screen_bench_reads_the_shown_command():
    res = run_screen_bench(seed=3, trials=2)
    assert res["bench"] == "screen" and res["seed"] == 3 and res["trials"] == 2
    assert res["read_exactly"] == 1.0, res["failures"]
    assert res["no_display_without_screen"] is True
    assert res["read_ms_median"] > 0
