"""StopSignals with real signals sent to this process: the stop comes first, the interrupt is
raised where the run is, or at the end of a deferred section; later signals only stop again."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest

from semkin.app.interrupts import RunInterrupted, StopSignals
from semkin.app.report import ReportFile, RunReport


def test_a_signal_stops_first_then_interrupts_and_the_handlers_are_restored() -> None:
    old = signal.getsignal(signal.SIGTERM)
    stops: list[str] = []
    with StopSignals([lambda: stops.append("stop")]) as sig:
        assert sig.installed
        with pytest.raises(RunInterrupted) as e:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(5)  # the handler runs at once and cuts this short
        assert stops == ["stop"] and e.value.signal is signal.SIGTERM and e.value.exit_code == 143
    assert signal.getsignal(signal.SIGTERM) is old


def test_a_deferred_section_is_not_cut_and_a_second_signal_only_stops() -> None:
    stops: list[int] = []
    with StopSignals([lambda: stops.append(1)]) as sig:
        done = []
        with pytest.raises(RunInterrupted) as e, sig.deferred():
            os.kill(os.getpid(), signal.SIGINT)
            done.append("recorded")  # runs: the section finishes first
            os.kill(os.getpid(), signal.SIGINT)  # a second one: stops again, raises nothing more
            done.append("still")
        assert done == ["recorded", "still"] and stops == [1, 1] and e.value.exit_code == 130
        assert not sig.pending


def test_report_file_is_replaced_whole(tmp_path: Path) -> None:
    f = ReportFile(tmp_path / "run" / "report.json")
    r = RunReport(command="c", router="rules", status="running")
    f.write(r)
    r.interrupt(signal.SIGINT, "interrupted by SIGINT during plan; the arm was stopped")
    f.write(r)
    back = RunReport.model_validate_json(f.path.read_text())
    assert back.failure is not None and back.failure.gate == "interrupted" and back.exit_code == 130
    assert sorted(p.name for p in f.path.parent.iterdir()) == ["report.json"]  # no temporary file left


class _SignalWhileRouting:
    """A router that receives SIGINT while it thinks (as a user's Ctrl-C lands during a VLM call)."""

    name = "rules"

    def route(self, command: str, scene: object) -> object:
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)  # cut short by the handler
        raise AssertionError("not interrupted")


def test_a_signal_while_routing_ends_the_run_with_its_record(tmp_path: Path) -> None:
    from semkin.app.session import run_in_sim
    from semkin.examples import scene_path

    old = signal.getsignal(signal.SIGINT)
    with pytest.raises(RunInterrupted) as e:
        run_in_sim(scene_path("open_world"), "press the red button", _SignalWhileRouting(), tmp_path)  # type: ignore[arg-type]
    assert signal.getsignal(signal.SIGINT) is old and e.value.exit_code == 130
    report = RunReport.model_validate_json((tmp_path / "report.json").read_text())
    assert e.value.report is not None and e.value.report.failure == report.failure
    assert report.failure is not None and report.failure.gate == "interrupted" and report.failure.signal == "SIGINT"
    assert "during route" in report.failure.message and report.exit_code == 130
    assert report.steps == [] and report.marks and report.evaluation["after"]  # perceived, nothing planned
    assert {"observation.png", "som.png", "report.json"} <= {p.name for p in tmp_path.iterdir()}
