"""`semkin bench screen`: reading a command shown on a screen (``--from-screen``) in rendered scenes.

Each trial renders the ``screen_command`` example from the observe pose with the screen at a random
place and yaw (within +-25 deg; wholly in view: a display cut by the image border is refused, since
its text may be cut too), showing a random command from ``COMMANDS``, beside the example's sign
and labelled box (distractors with other text), and with the sensor model chosen. Scored: the text
read from the designated display equals the command shown (case and spacing ignored), no distractor
text is read into it, and the time per frame (``read_display``: finding the display + OCR on its crop;
the OCR engine's start-up is reported apart). A scene without the screen must read nothing.
"""

from __future__ import annotations

import copy
import statistics
import time
from typing import Any

import numpy as np

from semkin.core.errors import SemkinError
from semkin.examples import scene_path
from semkin.semantics.ocr import ScreenReader, find_display
from semkin.sim.scene_file import parse_scene
from semkin.sim.world import SimWorld

COMMANDS = ("press the red button", "press the blue button", "go home", "push the green cube left",
            "press the blue button twice", "press the red button then go home", "put the green cube at the centre",
            "press the red button and the blue button")


def _norm(s: str) -> str:
    return " ".join(s.lower().split())


def _render(data: dict[str, Any], sensor: str, seed: int) -> np.ndarray:
    from semkin.sim.sensor import sensor_config

    w = SimWorld(parse_scene(data), sensor=sensor_config(sensor, seed=seed))
    try:
        w.reset(q=w.robot.named_pose("observe"))
        w.run_for(0.05)
        return w.observation().rgb
    finally:
        w.close()


def run_screen_bench(seed: int = 0, trials: int = 12, sensor: str = "ideal") -> dict[str, Any]:
    import yaml

    rng = np.random.default_rng(seed)
    base = yaml.safe_load(scene_path("screen_command.yaml").read_text())
    reader = ScreenReader()
    t0 = time.perf_counter()
    _ = reader.engine
    startup_s = time.perf_counter() - t0
    ok, times, failures = 0, [], []
    for i in range(trials):
        data = copy.deepcopy(base)
        screen = next(o for o in data["objects"] if o["kind"] == "screen")
        text = str(rng.choice(COMMANDS))
        screen["text"] = text
        for _ in range(50):  # a pose where the screen overlaps nothing
            screen["pose"] = [round(float(0.585 + rng.uniform(-0.015, 0.015)), 3),
                              round(float(rng.uniform(-0.03, 0.03)), 3), 0.0, round(float(rng.uniform(-0.44, 0.44)), 3)]
            try:
                parse_scene(data)
                break
            except SemkinError:
                continue
        rgb = _render(data, sensor, seed * 1000 + i)
        t = time.perf_counter()
        try:
            got = reader.read_display(rgb)[0]
        except SemkinError as e:
            got = f"<{e}>"
        times.append(time.perf_counter() - t)
        if _norm(got) == _norm(text):
            ok += 1
        else:
            failures.append({"shown": text, "read": got, "yaw_rad": screen["pose"][3]})
    data = copy.deepcopy(base)
    data["objects"] = [o for o in data["objects"] if o["kind"] != "screen"]
    no_screen = find_display(_render(data, sensor, seed)) is None
    return {"bench": "screen", "seed": seed, "sensor": sensor, "trials": trials, "read_exactly": ok / trials,
            "no_display_without_screen": no_screen, "ocr_startup_s": round(startup_s, 3),
            "read_ms_median": round(1000 * statistics.median(times), 1), "read_ms_max": round(1000 * max(times), 1),
            "failures": failures}
