"""`semkin bench executor`: what each executor costs around a trial.

Runs ``jobs`` no-op jobs (each returns its process id at once) on the local pool and on Ray with
``workers`` workers, each job in a fresh process as the benches run their trials, and reports
the engine's start-up and shutdown (Ray: ``ray.init`` of a local instance, ``ray.shutdown``) and
the overhead per job ((wall time - start-up - shutdown) x workers / jobs: a process's start and its teardown, plus the
engine's scheduling). A trial's own work (a few seconds) comes on top and is the same on both.
"""

from __future__ import annotations

import os
import statistics
import time
from typing import Any

from semkin.bench.executor import LocalExecutor, RayExecutor


def _noop(k: int) -> dict[str, Any]:
    return {"k": k, "pid": os.getpid()}


def run_executor_bench(jobs: int = 8, workers: int = 2, repeats: int = 2, seed: int = 0) -> dict[str, Any]:
    """Median over ``repeats`` of each executor's start-up and per-job overhead (s)."""
    out: dict[str, Any] = {"bench": "executor", "seed": seed, "jobs": jobs, "workers": workers, "repeats": repeats,
                           "cpus": os.cpu_count(), "load_1min": round(os.getloadavg()[0], 2)}
    work = [(f"j{k}", (k,)) for k in range(jobs)]
    for name, make in (("local", lambda: LocalExecutor(workers)), ("ray", lambda: RayExecutor(workers))):
        startup, shutdown, per_job, total, pids = [], [], [], [], set()
        for _ in range(repeats):
            ex = make()
            t0 = time.perf_counter()
            got = list(ex.map_unordered(_noop, work))
            wall = time.perf_counter() - t0
            assert sorted(k for k, _ in got) == sorted(k for k, _ in work)
            pids = {r["pid"] for _, r in got}
            startup.append(ex.startup_s)
            shutdown.append(ex.shutdown_s)
            per_job.append((wall - ex.startup_s - ex.shutdown_s) * workers / jobs)
            total.append(wall)
        out[name] = {"startup_s_median": round(statistics.median(startup), 3),
                     "shutdown_s_median": round(statistics.median(shutdown), 3),
                     "per_job_overhead_s_median": round(statistics.median(per_job), 3),
                     "wall_s_median": round(statistics.median(total), 3),
                     "processes": len(pids)}
    return out
