"""Regenerates ``semkin/perception/data/palette_calibration.json``: how each palette colour looks
when rendered by the simulator's lights, from the observe pose.

Run ``python -m semkin.bench.palette_calibration`` after changing the palette, the lights or the
materials. Perception reads only the JSON it writes (never the simulator): per colour, the median
colour of up-facing surfaces (``top_rgb``, used to *name* a region's colour in CIELAB) and a
histogram of all its rendered pixel colours (``samples``, used to split touching objects by colour).
Workcell colours get families too: ``table``, ``hole`` (board base plate) and ``button_base``.
"""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from semkin.core.palette import PALETTE  # noqa: E402
from semkin.perception.colors import CALIBRATION_FILE, write_lut  # noqa: E402
from semkin.perception.config import PerceptionConfig  # noqa: E402
from semkin.perception.geometry import compute_geometry  # noqa: E402
from semkin.sim.scene_file import parse_scene  # noqa: E402
from semkin.sim.world import SimWorld  # noqa: E402

log = logging.getLogger(__name__)

BIN = 8  # quantisation of the sample histogram, per channel (0..255)


def _scene(color: str) -> dict[str, Any]:
    other = "yellow" if color != "yellow" else "blue"
    return {
        "name": f"calibration_{color}",
        "objects": [
            {"id": "box", "kind": "box", "color": color, "size": [0.05, 0.05, 0.05], "pose": [0.34, 0.22, 0, 0.2]},
            {"id": "cyl", "kind": "cylinder", "color": color, "size": [0.05, 0.05, 0.05], "pose": [0.48, 0.22, 0, 0]},
            {"id": "sph", "kind": "sphere", "color": color, "size": [0.05, 0.05, 0.05], "pose": [0.62, 0.22, 0, 0]},
            {"id": "rod", "kind": "rod", "color": color, "size": [0.12, 0.016, 0.016], "pose": [0.34, 0.02, 0, 0.4]},
            {"id": "bowl", "kind": "bowl", "color": color, "size": [0.11, 0.11, 0.05], "pose": [0.49, 0.0, 0, 0]},
            {"id": "btn", "kind": "button", "color": color, "size": [0.06, 0.06, 0.03], "pose": [0.64, 0.04, 0, 0]},
            {"id": "tray", "kind": "tray", "color": color, "size": [0.12, 0.09, 0.04], "pose": [0.34, -0.2, 0, 0]},
            {"id": "board", "kind": "pegboard", "color": color, "layout": {"type": "grid", "rows": 2, "cols": 2, "pitch": 0.04},
             "peg": {"color": other}, "pose": [0.52, -0.21, 0, 0]},
            {"id": "plate", "kind": "plate", "color": color, "size": [0.08, 0.06, 0.006], "pose": [0.66, -0.2, 0, 0]},
        ],
    }


def calibrate() -> dict[str, Any]:
    cfg = PerceptionConfig()
    hist: dict[str, dict[tuple[int, int, int], int]] = {}
    tops: dict[str, list[np.ndarray]] = {}

    def add(name: str, rgb: np.ndarray) -> None:
        h = hist.setdefault(name, {})
        q = (rgb // BIN).astype(int)
        keys, counts = np.unique(q, axis=0, return_counts=True)
        for k, c in zip(keys, counts, strict=True):
            t = (int(k[0]), int(k[1]), int(k[2]))
            h[t] = h.get(t, 0) + int(c)

    for color in PALETTE:
        spec = parse_scene(_scene(color), source=f"calibration {color}")
        world = SimWorld(spec)
        try:
            world.reset(q=world.robot.named_pose("observe"))
            obs = world.observation()
            seg, ids = world.segmentation()
        finally:
            world.close()
        geom = compute_geometry(obs, cfg)
        kernel = np.ones((3, 3), np.uint8)
        for k, oid in enumerate(ids, start=1):
            m = cv2.erode((seg == k).astype(np.uint8), kernel).astype(bool)
            if oid == "btn":
                cap = m & (geom.height > 0.0305)
                base = m & (geom.height <= 0.0305) & (geom.height > 0.003)
                add("button_base", obs.rgb[base])
                m = cap
            if oid == "board":
                hole = m & (geom.height < 0.0045)
                add("hole", obs.rgb[hole])
                m = m & (geom.height > 0.0045)
            if oid.startswith("board_peg") or not m.any():
                continue
            add(color, obs.rgb[m])
            rows, cols = np.nonzero(m)
            up = geom.up_facing(rows, cols)
            tops.setdefault(color, []).append(obs.rgb[rows[up], cols[up]])
        table = cv2.erode((seg == 0).astype(np.uint8), kernel).astype(bool) & geom.valid & (np.abs(geom.height) < 0.001)
        add("table", obs.rgb[table][::7])
        log.info("calibrated %s", color)
    out: dict[str, Any] = {
        "about": "rendered palette colours at the observe pose; regenerate with the bench package's palette_calibration module",
        "bin": BIN,
        "colors": {},
    }
    for name in [*PALETTE, "table", "hole", "button_base"]:
        h = hist[name]
        total = sum(h.values())
        keep = sorted(((k, c) for k, c in h.items() if c >= max(3, total * 2e-4)), key=lambda kc: -kc[1])
        if name in ("hole", "button_base", "table"):
            # Workcell families are grey: drop the odd anti-aliased pixel tinted by a neighbour.
            keep = [(k, c) for k, c in keep if max(k) - min(k) <= 3]
        entry: dict[str, Any] = {"samples": [[*k, c] for k, c in keep]}
        if name in tops:
            entry["top_rgb"] = [round(float(v), 1) for v in np.median(np.concatenate(tops[name]), axis=0)]
        out["colors"][name] = entry
    return out


def main() -> None:
    logging.basicConfig(level=logging.INFO)
    data = calibrate()
    Path(CALIBRATION_FILE).write_text(json.dumps(data, separators=(",", ":")) + "\n")
    log.info("wrote %s and %s", CALIBRATION_FILE, write_lut(CALIBRATION_FILE))


if __name__ == "__main__":
    main()
