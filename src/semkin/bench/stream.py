"""trials.jsonl as a stream: one JSON line per trial, appended and flushed as each trial finishes
(completion order), so an interrupted run keeps every trial it finished; ``--resume`` reads them
back and runs only the others.

Each line carries ``trial_id`` (unique in the run: e.g. ``open_world/0/3`` = family, seed, index)
and ``options``: the run's options that change a record (seed, router and its config, marks,
sensor, ...; and the semkin version, as the gates change with it). Resuming with other options is refused (the error names each option that differs),
so one file never mixes records made differently. A last line cut short by a kill is dropped (and
that trial runs again). At the end :meth:`TrialStream.finish` rewrites the file atomically in the
run's trial order (records of trials outside this run's set, e.g. after ``--trials`` was lowered,
are kept after them).
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import IO, Any

from semkin import __version__
from semkin.core.errors import ConfigError

log = logging.getLogger(__name__)

FILE = "trials.jsonl"


def _canonical(v: Any) -> Any:
    return json.loads(json.dumps(v, sort_keys=True, default=str))


class TrialStream:
    """Streams records to ``out/trials.jsonl``; with ``resume``, ``done`` holds the records it found."""

    def __init__(self, out: Path, options: dict[str, Any], resume: bool = False,
                 default: Callable[[Any], Any] | None = None) -> None:
        self.path = Path(out) / FILE
        self.options = _canonical({**options, "semkin": __version__})
        self.default = default
        #: trial id -> record, of trials finished by an earlier run (resume) or by this one.
        self.done: dict[str, dict[str, Any]] = {}
        self.resumed = 0
        Path(out).mkdir(parents=True, exist_ok=True)
        if resume and self.path.exists():
            self.done = self._read()
            self.resumed = len(self.done)
            log.info("resuming: %d finished trials in %s", self.resumed, self.path)
        elif resume:
            log.info("--resume: no %s yet, starting afresh", self.path)
        # Rewrite what was kept (drops a truncated last line), then append.
        self._write_all(list(self.done.values()))
        self._f: IO[str] | None = self.path.open("a")

    def _read(self) -> dict[str, dict[str, Any]]:
        done: dict[str, dict[str, Any]] = {}
        lines = self.path.read_text().splitlines()
        for n, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                if n == len(lines):  # the line a kill cut short: that trial runs again
                    log.warning("%s: dropping the unfinished last line %d", self.path, n)
                    continue
                raise ConfigError(f"--resume: {self.path} line {n} is not JSON; remove the file or run without --resume") from None
            if not isinstance(rec, dict) or "trial_id" not in rec or "options" not in rec:
                raise ConfigError(f"--resume: {self.path} line {n} has no trial_id/options (written by an older "
                                  f"semkin?); remove the file or run without --resume")
            theirs = rec["options"]
            if theirs != self.options:
                keys = sorted(set(theirs) | set(self.options))
                diff = "; ".join(f"{k}: {json.dumps(theirs.get(k))} in the file, {json.dumps(self.options.get(k))} now"
                                 for k in keys if theirs.get(k) != self.options.get(k))
                raise ConfigError(f"--resume: {self.path} was made with other options ({diff}); rerun with the "
                                  f"file's options, or choose another --out, or drop --resume to start afresh")
            done[rec["trial_id"]] = rec
        return done

    def _line(self, rec: dict[str, Any]) -> str:
        return json.dumps(rec, default=self.default) + "\n"

    def _write_all(self, records: Iterable[dict[str, Any]]) -> None:
        tmp = self.path.with_suffix(".jsonl.tmp")
        with tmp.open("w") as f:
            for r in records:
                f.write(self._line(r))
        os.replace(tmp, self.path)

    def add(self, trial_id: str, rec: dict[str, Any]) -> dict[str, Any]:
        """Stamp ``rec`` with its id and the options, append it as one flushed line; return it."""
        rec = {"trial_id": trial_id, **rec, "options": self.options}
        self.done[trial_id] = rec
        assert self._f is not None, "add() after finish()"
        self._f.write(self._line(rec))
        self._f.flush()
        return rec

    def finish(self, order: list[str]) -> list[dict[str, Any]]:
        """Close the stream and rewrite the file in ``order`` (then any other records); return the
        records of ``order``."""
        self.close()
        ours = [self.done[k] for k in order if k in self.done]
        rest = [r for k, r in self.done.items() if k not in set(order)]
        if rest:
            log.info("%s keeps %d records of trials outside this run", self.path, len(rest))
        self._write_all(ours + rest)
        return ours

    def close(self) -> None:
        if self._f is not None:
            self._f.close()
            self._f = None

    def __enter__(self) -> TrialStream:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
