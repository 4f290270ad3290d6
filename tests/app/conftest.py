"""One real recorded run (pick and place, two observations), shared by the record and view tests."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from semkin.app.session import run_in_sim
from semkin.semantics import RulesRouter

SCENES = Path(__file__).parents[2] / "examples" / "scenes"
COMMAND = "put the blue box on the white plate"


@pytest.fixture(scope="session")
def recorded_run(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = tmp_path_factory.mktemp("run")
    scene = tmp_path_factory.mktemp("scene") / "scene.yaml"
    scene.write_text(
        "name: record_test\nobjects:\n"
        "  - {id: blue_box, kind: box, color: blue, size: [0.035, 0.035, 0.035], pose: [0.45, 0.15, 0.0, 0.0]}\n"
        "  - {id: plate, kind: plate, color: white, size: [0.16, 0.12, 0.006], pose: [0.55, -0.15, 0.0, 0.0]}\n"
        "  - {id: red_button, kind: button, color: red, size: [0.06, 0.06, 0.03], pose: [0.62, 0.22, 0.0, 0.0]}\n")
    record = out / "run.mcap"
    report = run_in_sim(scene, COMMAND, RulesRouter(), out, record=record)
    assert report.status == "succeeded", report.failure
    return {"out": out, "record": record, "report": report}
