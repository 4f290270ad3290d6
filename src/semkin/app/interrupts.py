"""SIGINT and SIGTERM during a run: stop the arm first, then end the run with its record.

:class:`StopSignals` installs handlers for the two signals (in the main thread only; elsewhere it
does nothing) and restores the previous ones on exit. On a signal it calls its ``stop`` callbacks
at once (the backend's ``stop()``: the arm holds or decelerates), then raises
:class:`RunInterrupted` where the run is, except inside a :meth:`StopSignals.deferred` section (an
execution being recorded, a report being written): there the interrupt is raised when the section
ends, so that what ran is recorded first. A later signal sends the stop again but raises nothing:
the run is already ending, and its record is being written.

:class:`RunInterrupted` derives from ``BaseException``, as ``KeyboardInterrupt`` does: it is not
an error of the run but the user ending it, and no ``except Exception`` on the way may swallow it.
"""

from __future__ import annotations

import logging
import signal
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from types import FrameType, TracebackType
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from semkin.app.report import RunReport

log = logging.getLogger(__name__)

#: The signals a run handles, and the exit code each gives (128 + the signal number, as shells expect).
HANDLED = (signal.SIGINT, signal.SIGTERM)


def exit_code_of(sig: signal.Signals) -> int:
    return 128 + int(sig)


class RunInterrupted(BaseException):  # noqa: N818 (a signal, like KeyboardInterrupt, not an error)
    """The run was ended by ``signal``; ``report`` is the run's record when one was made."""

    def __init__(self, sig: signal.Signals, report: RunReport | None = None) -> None:
        super().__init__(f"interrupted by {sig.name}")
        self.signal = sig
        self.report = report

    @property
    def exit_code(self) -> int:
        return exit_code_of(self.signal)


class StopSignals:
    """Handle SIGINT and SIGTERM while in the ``with`` block (see the module's doc)."""

    def __init__(self, stop: Sequence[Callable[[], None]] = ()) -> None:
        self._stop = list(stop)
        self.received: signal.Signals | None = None
        self._depth = 0
        self._pending = False
        self._previous: dict[signal.Signals, Any] = {}

    # --- installing ----------------------------------------------------------------------------
    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for sig in HANDLED:
                self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def __exit__(self, et: type[BaseException] | None, ev: BaseException | None, tb: TracebackType | None) -> None:
        for sig, old in self._previous.items():
            signal.signal(sig, old)
        self._previous.clear()

    @property
    def installed(self) -> bool:
        return bool(self._previous)

    @property
    def pending(self) -> bool:
        """A signal came inside a deferred section and has not been raised yet."""
        return self._pending

    def add_stop(self, fn: Callable[[], None]) -> None:
        self._stop.append(fn)

    # --- on a signal ---------------------------------------------------------------------------
    def _handle(self, signum: int, frame: FrameType | None) -> None:
        sig = signal.Signals(signum)
        first = self.received is None
        if first:
            self.received = sig
        self._stop_now()
        if not first:  # the run is already ending: stop again, but let the record be finished
            log.warning("%s received again: the arm is stopped; the run is being recorded", sig.name)
            return
        log.warning("%s received: the arm is stopped%s", sig.name,
                    "; the run ends after recording what ran" if self._depth else "; the run ends")
        if self._depth:
            self._pending = True
            return
        raise RunInterrupted(sig)

    def _stop_now(self) -> None:
        for fn in self._stop:
            try:
                fn()
            except Exception:  # one failing stop must not keep the others from running
                log.exception("stopping on a signal failed")

    @contextmanager
    def deferred(self, check: bool = True) -> Iterator[None]:
        """A section a signal does not cut: the interrupt is raised when it ends normally (with
        ``check``; without, it stays pending)."""
        self._depth += 1
        try:
            yield
        finally:
            self._depth -= 1
        if check:
            self.check()

    def check(self) -> None:
        """Raise the pending interrupt, if any (outside deferred sections)."""
        if self._pending and self._depth == 0 and self.received is not None:
            self._pending = False
            raise RunInterrupted(self.received)


__all__ = ["HANDLED", "RunInterrupted", "StopSignals", "exit_code_of"]
