"""Where a bench's trials run: a local process pool or Ray tasks (``--executor local|ray``).

Both run each trial in a fresh process (the local pool: one task per child; Ray: ``max_calls=1``),
because OMPL's random generator can be seeded only once per process: a trial's record then does not
depend on the executor or on the number of workers. Both yield ``(key, result)`` pairs in
completion order.

Ray is an optional extra (``pip install 'semkin[ray]'``), imported only when ``--executor ray`` is
chosen. Without ``--address`` a local Ray instance is started (``num_cpus`` = workers) and shut
down at the end; with one (``ray://host:10001`` or ``host:6379`` / ``auto``) the trials run on that
cluster, whose nodes must have semkin installed (the same version: the tasks import it by name).
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

from semkin.core.errors import ConfigError, SemkinError, choices

log = logging.getLogger(__name__)

EXECUTORS = ("local", "ray")
#: Environment variables a trial's process must see on every executor (the renderer's backend).
WORKER_ENV = ("MUJOCO_GL",)


class Executor:
    """Runs ``fn(*args)`` for each job; ``map_unordered`` yields ``(key, result)`` as jobs finish."""

    name = "base"

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise ConfigError(f"--workers {workers}: need at least 1")
        self.workers = workers
        #: Seconds spent starting and stopping the engine (Ray: ``ray.init``, ``ray.shutdown``).
        self.startup_s = 0.0
        self.shutdown_s = 0.0

    def map_unordered(self, fn: Callable[..., Any], jobs: Sequence[tuple[Any, tuple[Any, ...]]]) -> Iterator[tuple[Any, Any]]:
        raise NotImplementedError

    def info(self) -> dict[str, Any]:
        return {"executor": self.name, "workers": self.workers, "executor_startup_s": round(self.startup_s, 2)}


class LocalExecutor(Executor):
    """A pool of ``workers`` spawned processes, one job per process."""

    name = "local"

    def map_unordered(self, fn: Callable[..., Any], jobs: Sequence[tuple[Any, tuple[Any, ...]]]) -> Iterator[tuple[Any, Any]]:
        if not jobs:
            return
        ctx = mp.get_context("spawn")
        pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx, max_tasks_per_child=1)
        try:
            futures = {pool.submit(fn, *args): key for key, args in jobs}
            for fut in as_completed(futures):
                yield futures[fut], fut.result()
        finally:  # also on an error or Ctrl-C: queued jobs are dropped, running ones end first
            pool.shutdown(wait=True, cancel_futures=True)


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise SemkinError("--executor ray needs Ray: pip install 'semkin[ray]' (the `ray` extra)") from None
    return ray


class RayExecutor(Executor):
    """Ray tasks (one CPU each, one task per worker process). ``address`` None: a local instance with
    ``workers`` CPUs; else the cluster at ``address``, with at most ``workers`` trials in flight."""

    name = "ray"

    def __init__(self, workers: int, address: str | None = None) -> None:
        super().__init__(workers)
        self.address = address
        self._ray = _import_ray()

    def info(self) -> dict[str, Any]:
        return {**super().info(), "address": self.address}

    def map_unordered(self, fn: Callable[..., Any], jobs: Sequence[tuple[Any, tuple[Any, ...]]]) -> Iterator[tuple[Any, Any]]:
        if not jobs:
            return
        ray = self._ray
        env = {k: os.environ[k] for k in WORKER_ENV if k in os.environ}
        started = not ray.is_initialized()
        if started:
            t0 = time.perf_counter()
            kw: dict[str, Any] = {"runtime_env": {"env_vars": env}, "log_to_driver": False,
                                  "include_dashboard": False, "configure_logging": False}
            try:
                if self.address is None:
                    ray.init(num_cpus=self.workers, **kw)
                else:
                    ray.init(address=self.address, **kw)
            except Exception as e:  # an unreachable address, a version mismatch, ...
                where = "a local Ray instance" if self.address is None else f"the Ray cluster at {self.address!r}"
                raise SemkinError(f"--executor ray: could not start {where}: {type(e).__name__}: {e}") from None
            self.startup_s = time.perf_counter() - t0
            log.info("ray started in %.1f s (%s)", self.startup_s, self.address or "local")
        remote = ray.remote(num_cpus=1, max_calls=1, max_retries=0)(fn)
        pending = list(jobs)
        in_flight: dict[Any, Any] = {}
        try:
            while pending or in_flight:
                while pending and len(in_flight) < self.workers:
                    key, args = pending.pop(0)
                    in_flight[remote.remote(*args)] = key
                done, _ = ray.wait(list(in_flight), num_returns=1)
                for ref in done:
                    key = in_flight.pop(ref)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayTaskError as e:
                        raise e.as_instanceof_cause() from None
                    yield key, result
        finally:
            for ref in in_flight:
                ray.cancel(ref, force=True)
            if started:
                t0 = time.perf_counter()
                ray.shutdown()
                self.shutdown_s = time.perf_counter() - t0


def make_executor(name: str, workers: int = 2, address: str | None = None) -> Executor:
    """``--executor NAME [--address ADDR] [--workers N]`` -> an executor; bad input is a clear error."""
    if name not in EXECUTORS:
        raise ConfigError(f"--executor {name!r}: executors are {choices(EXECUTORS)}")
    if name == "local":
        if address is not None:
            raise ConfigError("--address is an option of --executor ray (a Ray cluster to run the trials on)")
        return LocalExecutor(workers)
    return RayExecutor(workers, address)


def run_jobs(fn: Callable[..., dict[str, Any]], jobs: Sequence[tuple[str, tuple[Any, ...]]], executor: Executor,
             stream: Any = None, progress: Callable[[int, int, dict[str, Any] | None], None] | None = None,
             ) -> dict[str, dict[str, Any]]:
    """Run each job ``(trial_id, args)`` as ``fn(*args)`` on ``executor``; return trial id -> record
    (each record gets ``trial_id`` first). ``stream`` (a :class:`semkin.bench.stream.TrialStream`):
    jobs it already holds are skipped (resume) and each new record is appended to it as it
    finishes. ``progress(done, total, record)`` is called once at the start (record None; ``done``
    counts resumed trials) and after each trial."""
    ids = [k for k, _ in jobs]
    if len(set(ids)) != len(ids):
        raise ValueError("run_jobs: trial ids must be unique")
    out: dict[str, dict[str, Any]] = {}
    if stream is not None:
        out.update({k: stream.done[k] for k in ids if k in stream.done})
    todo = [(k, a) for k, a in jobs if k not in out]
    if progress:
        progress(len(out), len(jobs), None)
    for key, rec in executor.map_unordered(fn, todo):
        rec = {"trial_id": key, **rec}
        out[key] = stream.add(key, rec) if stream is not None else rec
        if progress:
            progress(len(out), len(jobs), out[key])
    return out
