"""`semkin bench sweep`: end-to-end success against the sensor's noise level.

The paper bench's trials (:func:`semkin.bench.paper.run_trial`, every gate as there) over noise
levels x seeds x families: level 0 is the ideal sensor, 1 the realistic D435 model, L scales every
magnitude of that model by L (:func:`semkin.sim.sensor.noise_level`). The same trial (family,
seed, index: the same scene and command) is run at every level, so the curve compares like with
like; the sensor is seeded per trial as in the paper bench.

Outputs in ``out``: ``trials.jsonl`` (streamed, resumable with ``resume``: trial ids are
``LEVEL/family/seed/index``, so a resumed run may add levels or seeds), ``sweep.json`` (the result
below) and ``sweep.png`` (end to end against level per family and overall, 95% Wilson intervals;
and the three gates overall).
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

from semkin.bench.executor import Executor, LocalExecutor, run_jobs
from semkin.bench.scenarios import FAMILIES, Trial, generate
from semkin.bench.stream import TrialStream
from semkin.core.errors import ConfigError
from semkin.sim.sensor import noise_level

#: The default sweep: about 3 minutes with 2 workers on this 2-core machine (README). Seed 10 was
#: never used to debug perception, the router or the generators (0, 1 and 2 were).
LEVELS = (0.0, 0.5, 1.0, 2.0, 3.0)
SEEDS = (10,)
TRIALS = 3
GATES = ("perception", "translation", "execution")


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float] | None:
    """95% Wilson score interval of k successes in n trials (None for n = 0)."""
    if n == 0:
        return None
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return round(max(0.0, c - h), 4), round(min(1.0, c + h), 4)


def sensor_at(level: float) -> str | dict[str, Any]:
    """The sensor spec a trial at ``level`` runs with (checked here: a bad level fails before any trial)."""
    noise_level(level)
    return "ideal" if level == 0 else {"preset": "realistic", "level": level}


def sweep_trial(trial: Trial, router_spec: dict[str, Any], level: float) -> dict[str, Any]:
    """One paper trial at a noise level; its record with ``noise_level``."""
    from semkin.bench.paper import run_trial, views_for

    return {"noise_level": level, **run_trial(trial, router_spec, sensor_at(level), views=views_for(trial.family))}


def _rates(rs: list[dict[str, Any]]) -> dict[str, Any]:
    n = len(rs)
    e = sum(bool(r.get("end_to_end")) for r in rs)
    row: dict[str, Any] = {"trials": n, "end_to_end": round(e / n, 4) if n else None, "end_to_end_count": f"{e}/{n}",
                           "end_to_end_wilson95": wilson(e, n)}
    passed = rs
    for g in GATES:  # each gate of the trials that passed the ones before, as in the paper bench
        k = [r for r in passed if r.get(g)]
        row[g] = round(len(k) / len(passed), 4) if passed else None
        row[f"{g}_count"] = f"{len(k)}/{len(passed)}"
        passed = k
    cats: dict[str, int] = {}
    for r in rs:
        cats[r.get("category", "?")] = cats.get(r.get("category", "?"), 0) + 1
    row["failures"] = cats
    return row


def summarize_sweep(records: list[dict[str, Any]], levels: tuple[float, ...], families: tuple[str, ...],
                    seeds: tuple[int, ...]) -> dict[str, Any]:
    """level -> {family..., overall, per_seed} of end-to-end rates with Wilson intervals and the gates."""
    out: dict[str, Any] = {}
    for lv in levels:
        at = [r for r in records if r["noise_level"] == lv]
        row = {f: _rates([r for r in at if r["family"] == f]) for f in families}
        row["overall"] = _rates(at)
        row["per_seed"] = {str(s): _rates([r for r in at if r["seed"] == s])["end_to_end"] for s in seeds}
        out[f"{lv:g}"] = row
    return out


def run_sweep(levels: tuple[float, ...] = LEVELS, seeds: tuple[int, ...] = SEEDS, families: tuple[str, ...] = FAMILIES,
              trials: int = TRIALS, router: str = "rules", router_config: dict[str, Any] | None = None,
              executor: Executor | None = None, out: Path | None = None, resume: bool = False,
              progress: Any = None) -> dict[str, Any]:
    """Run ``trials`` per family and seed at each noise level; summarize, and write the outputs to ``out``."""
    if not levels or not seeds or not families or trials < 1:
        raise ConfigError(f"bench sweep needs levels, seeds, families and trials >= 1 (got levels {list(levels)}, "
                          f"seeds {list(seeds)}, families {list(families)}, trials {trials})")
    bad = [f for f in families if f not in FAMILIES]
    if bad:
        raise ConfigError(f"bench sweep: unknown families {bad}; families: {', '.join(FAMILIES)}")
    for lv in levels:
        sensor_at(lv)
    if len(set(levels)) != len(levels):
        raise ConfigError(f"bench sweep: levels repeat: {list(levels)}")
    if resume and out is None:
        raise ConfigError("bench sweep --resume needs --out (it reads OUT/trials.jsonl)")
    t0 = time.perf_counter()
    spec = {"name": router, "config": router_config or {}, "marks": True}
    executor = executor or LocalExecutor(2)
    made = {(f, s, i): generate(f, i, s) for s in seeds for f in families for i in range(trials)}
    jobs = [(f"{lv:g}/{f}/{s}/{i}", (t, spec, float(lv))) for lv in levels for (f, s, i), t in made.items()]
    stream = None
    if out is not None:
        from semkin.bench.paper import _default

        stream = TrialStream(out, {"bench": "sweep", "router": spec}, resume=resume, default=_default)
    try:
        by_id = run_jobs(sweep_trial, jobs, executor, stream, progress)
    finally:
        if stream is not None:
            stream.close()
    records = [by_id[k] for k, _ in jobs]
    result = {"bench": "sweep", "levels": [float(v) for v in levels], "seeds": list(seeds), "families": list(families),
              "trials_per_family": trials, "router": router, **executor.info(),
              "resumed": stream.resumed if stream else 0, "wall_s": round(time.perf_counter() - t0, 1),
              "median_trial_s": round(sorted(r["wall_s"] for r in records)[len(records) // 2], 2),
              "by_level": summarize_sweep(records, tuple(float(v) for v in levels), families, seeds)}
    if out is not None and stream is not None:
        stream.finish([k for k, _ in jobs])
        (out / "sweep.json").write_text(json.dumps(result, indent=2))
        plot(out / "sweep.png", result)
        result["out"] = str(out)
    return result


def plot(path: Path, result: dict[str, Any]) -> None:
    """End to end against noise level (per family and overall, 95% Wilson intervals) and, beside it,
    each gate overall."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    levels = result["levels"]
    rows = [result["by_level"][f"{lv:g}"] for lv in levels]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    names = [*result["families"], "overall"]
    for k, name in enumerate(names):
        y = [r[name]["end_to_end"] for r in rows]
        lo = [y_ - r[name]["end_to_end_wilson95"][0] for y_, r in zip(y, rows, strict=True)]
        hi = [r[name]["end_to_end_wilson95"][1] - y_ for y_, r in zip(y, rows, strict=True)]
        off = 0.0 if name == "overall" else (k - (len(names) - 2) / 2) * 0.03
        style = {"color": "black", "lw": 2.2, "zorder": 3} if name == "overall" else {"lw": 1.2, "alpha": 0.85}
        ax.errorbar([lv + off for lv in levels], y, yerr=[lo, hi], marker="o", ms=4, capsize=3,
                    label=f"{name.replace('_', ' ')} (n={rows[0][name]['trials']} per level)", **style)
    for ref, txt in ((0.0, "ideal"), (1.0, "realistic")):
        if min(levels) <= ref <= max(levels):
            ax.axvline(ref, color="#999999", ls=":", lw=1)
            ax.text(ref, 0.02, f" {txt}", fontsize=8, color="#666666", rotation=90, va="bottom")
    ax.set_xlabel("sensor noise level (x the realistic D435 model's magnitudes)")
    ax.set_ylabel("end-to-end success")
    ax.set_ylim(0, 1.05)
    ax.set_title("end to end against sensor noise (95% Wilson intervals)", fontsize=10)
    ax.legend(fontsize=8, loc="best")
    for g, c in zip(GATES, ("#2a7ab9", "#e08a1e", "#3a9a4a"), strict=True):
        ax2.plot(levels, [r["overall"][g] for r in rows], marker="o", ms=4, color=c, label=f"{g} (of the previous gate's passes)")
    ax2.set_ylim(0, 1.05)
    ax2.set_xlabel("sensor noise level")
    ax2.set_title("gates, overall", fontsize=10)
    ax2.legend(fontsize=8, loc="best")
    seeds = ", ".join(str(s) for s in result["seeds"])
    fig.suptitle(f"semkin bench sweep: seeds {seeds}, {result['trials_per_family']} trials per family and seed, "
                 f"router {result['router']}", fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)
