"""The wrist camera's sensor model: seeded, the D435 depth-RMS model, calibration errors in bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from semkin.core.errors import ConfigError, SceneError
from semkin.sim.scene_file import parse_scene
from semkin.sim.sensor import SensorConfig, sensor_config
from semkin.sim.world import SimWorld

SCENE = {"name": "sensor", "objects": [
    {"id": "cube", "kind": "box", "color": "red", "size": [0.05, 0.05, 0.05], "pose": [0.40, 0.15, 0.0, 0.3]},
]}


def _observe(sensor):  # noqa: ANN001, ANN202
    w = SimWorld(parse_scene(SCENE), sensor=sensor)
    try:
        w.reset(q=w.robot.named_pose("observe"))
        return w.observation(), w.camera_info(), w.world_T_camera(), w.render_depth()
    finally:
        w.close()


def test_realistic_sensor_is_deterministic_for_a_seed() -> None:
    a, _, _, _ = _observe(sensor_config("realistic", seed=7))
    b, _, _, _ = _observe(sensor_config("realistic", seed=7))
    c, _, _, _ = _observe(sensor_config("realistic", seed=8))
    assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.depth, b.depth, equal_nan=True)
    assert np.allclose(a.camera.K, b.camera.K) and np.allclose(a.world_T_camera.t, b.world_T_camera.t)
    assert not np.array_equal(a.depth, c.depth, equal_nan=True)


def test_depth_error_on_a_flat_table_patch_follows_the_d435_model() -> None:
    cfg = sensor_config("realistic", seed=3)
    obs, info, _, truth = _observe(cfg)
    # A patch of bare table below the camera (the cube stands elsewhere), about 0.6 m away.
    h, w = truth.shape
    patch = (slice(h // 2 - 40, h // 2 + 40), slice(w // 2 - 40, w // 2 + 40))
    z = float(np.nanmean(truth[patch]))
    assert 0.55 < z < 0.65
    err = obs.depth[patch] - truth[patch]
    rms_model = float(cfg.depth_rms_m(z))
    assert rms_model == pytest.approx(z**2 * 0.08 / (430 * 0.05))
    std = float(np.nanstd(err))
    assert 0.7 * rms_model <= std <= 1.3 * rms_model, (std, rms_model)
    assert abs(float(np.nanmean(err))) < 0.3 * rms_model  # unbiased
    assert np.isnan(obs.depth).mean() > 0  # some invalid pixels (edges, occlusion shadow)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_hand_eye_and_intrinsics_errors_stay_in_their_bounds(seed: int) -> None:
    cfg = sensor_config("realistic", seed=seed)
    obs, info, world_T_camera, _ = _observe(cfg)
    err = world_T_camera.inverse() @ obs.world_T_camera
    assert 0 < np.linalg.norm(err.t) <= 0.002 + 1e-9
    angle = math.degrees(math.acos(np.clip((np.trace(err.R) - 1) / 2, -1, 1)))
    assert 0 < angle <= 0.3 + 1e-9
    rel = np.abs(obs.camera.K - info.K)[[0, 1, 0, 1], [0, 1, 2, 2]] / info.K[[0, 1, 0, 1], [0, 1, 2, 2]]
    assert rel.max() <= 0.01 + 1e-12 and rel.max() > 0


def test_ideal_sensor_reports_the_truth() -> None:
    obs, info, world_T_camera, truth = _observe(None)
    assert np.allclose(obs.camera.K, info.K) and np.allclose(obs.world_T_camera.t, world_T_camera.t)
    assert np.array_equal(obs.depth, truth, equal_nan=True)


def test_scene_file_sensor_key_and_bad_values() -> None:
    spec = parse_scene({**SCENE, "sensor": {"preset": "realistic", "seed": 4, "depth_subpixel": 0.1}})
    w = SimWorld(spec)
    try:
        assert w.sensor.config.depth_subpixel == 0.1 and w.sensor.config.seed == 4 and w.sensor.config.shadows
    finally:
        w.close()
    with pytest.raises(SceneError, match="sensor"):
        parse_scene({**SCENE, "sensor": "noisy"})
    with pytest.raises(ConfigError, match="depth_subpixle"):
        sensor_config({"preset": "realistic", "depth_subpixle": 0.1})
    assert SensorConfig().ideal and not sensor_config("realistic").ideal


def test_noise_level_scales_the_realistic_model() -> None:
    from semkin.sim.sensor import REALISTIC, SCALED, noise_level

    assert sensor_config({"level": 1}) == sensor_config("realistic")  # level 1 is realistic exactly
    assert sensor_config({"level": 0, "seed": 4}) == sensor_config("ideal", seed=4)
    half, triple = sensor_config({"preset": "realistic", "level": 0.5}), sensor_config({"level": 3, "seed": 2})
    assert half.depth_subpixel == pytest.approx(0.04) and half.hand_eye_max_m == pytest.approx(0.001)
    assert triple.seed == 2 and triple.rgb_noise_dn == pytest.approx(6.0) and triple.occlusion_shadow
    assert sensor_config({"level": 100}).invalid_edge == 1.0 and sensor_config({"level": 100}).exposure_jitter == 0.95
    assert set(SCALED) <= set(REALISTIC) and noise_level(2)["depth_unit_m"] == REALISTIC["depth_unit_m"]
    # The model's depth RMS grows with the level (the same draws, scaled).
    assert half.depth_rms_m(0.6) < sensor_config("realistic").depth_rms_m(0.6) < triple.depth_rms_m(0.6)
    for bad in (-1, math.nan, "high"):
        with pytest.raises(ConfigError, match="noise level"):
            sensor_config({"level": bad})
    with pytest.raises(ConfigError, match="scales the realistic preset"):
        sensor_config({"preset": "ideal", "level": 1})
