"""`semkin bench sim`: scene build time, wrist RGB+depth render time, physics real-time factor."""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

from semkin.examples import scene_files, scenes_dir
from semkin.sim.scene_file import load_scene
from semkin.sim.world import SimWorld


def example_scene_files() -> list[Path]:
    files = scene_files()
    if not files:
        from semkin.core.errors import ConfigError

        raise ConfigError(f"no example scenes found in {scenes_dir()}")
    return files


def run_sim_bench(seed: int = 0, repeats: int = 20, sensor: str = "ideal") -> dict[str, Any]:
    """``sensor``: the wrist camera's model; ``render`` times a whole wrist observation through it."""
    from semkin.sim.sensor import sensor_config

    rng = np.random.default_rng(seed)
    build, render, rtf = [], [], []
    per_scene = {}
    for f in example_scene_files():
        spec = load_scene(f)
        b = []
        for _ in range(max(3, repeats // 4)):
            t = time.perf_counter()
            w = SimWorld(spec)
            b.append(time.perf_counter() - t)
            w.close()
        w = SimWorld(spec, sensor=sensor_config(sensor, seed=seed))
        w.reset(q=w.robot.named_pose("observe"))
        w.observation()  # the first frame pays for shader setup
        r = []
        for _ in range(repeats):
            t = time.perf_counter()
            w.observation()
            r.append(time.perf_counter() - t)
        # Physics: the arm moves through random targets, without rendering.
        sim_s = 2.0
        q0 = w.arm_q()
        w.set_arm_target(q0 + rng.uniform(-0.2, 0.2, 6))
        t = time.perf_counter()
        w.run_for(sim_s)
        wall = time.perf_counter() - t
        w.close()
        build += b
        render += r
        rtf.append(sim_s / wall)
        per_scene[spec.name] = {"build_s_median": round(statistics.median(b), 4),
                                "render_ms_median": round(1000 * statistics.median(r), 2),
                                "physics_realtime_factor": round(sim_s / wall, 1), "ngeom": int(w.model.ngeom)}
    return {
        "bench": "sim",
        "seed": seed,
        "sensor": sensor,
        "scenes": len(per_scene),
        "scene_build_s_median": round(statistics.median(build), 4),
        "render_rgbd_wrist_ms_median": round(1000 * statistics.median(render), 2),
        "render_rgbd_wrist_ms_p95": round(1000 * float(np.percentile(render, 95)), 2),
        "physics_realtime_factor_median": round(statistics.median(rtf), 1),
        "budgets": {"scene_build_s": 1.0, "render_ms": 60.0, "physics_realtime_factor": 10.0},
        "pass": bool(statistics.median(build) <= 1.0 and 1000 * statistics.median(render) <= 60 and statistics.median(rtf) >= 10),
        "per_scene": per_scene,
        "cpu": os.cpu_count(),
    }
