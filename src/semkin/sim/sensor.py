"""A seeded model of the wrist RGB-D camera (an Intel RealSense D435), applied where ``SimWorld``
makes the wrist observation. The pipeline never knows which sensor made a frame.

Two presets: ``ideal`` (exact depth, exact pose and intrinsics, shadows off: the renderer's truth)
and ``realistic``. Every parameter below is a field of ``SensorConfig``; a scene file's ``sensor:``
is a preset name or a mapping of overrides (``{preset: realistic, depth_subpixel: 0.1, seed: 3}``).

What ``realistic`` does, and where its numbers come from:

- **Depth noise** (per pixel, Gaussian): RMS error = z^2 * subpixel / (focal_px * baseline_m), the
  stereo depth-RMS model of Intel's white paper "Best-Known-Methods for Tuning Intel RealSense D400
  Depth Cameras for Best Performance" (Grunnet-Jepsen et al., rev. 1.9, section "depth RMS error")
  and the D400 datasheet (doc. 337029): D435 baseline 50 mm, subpixel ~0.08 (typical, textured
  scene with the projector on), depth focal length of the 848x480 stream ~430 px at 87 deg HFOV.
  At 0.6 m: 0.36 * 0.08 / (430 * 0.05) = 1.34 mm. Depth is then quantised to the D435's default
  depth unit (1 mm).
- **Occlusion shadows**: the right imager (``baseline_m`` to the right) cannot see background just
  left of a nearer object; those pixels have no depth (the D400's "invalid band" on the left of
  objects, white paper section "Depth shadow"). Computed by a z-buffer in the right imager.
- **Invalid pixels** with probability ``p = invalid_base + invalid_edge * edge + invalid_dark *
  clip(1 - luminance / dark_luminance, 0, 1) + invalid_shiny * [luminance >= shiny_luminance]``:
  ``edge`` is 1 within a pixel of a depth step larger than ``edge_step_m`` (stereo matching fails
  at discontinuities), ``luminance`` the rendered intensity (albedo x shading, 0..1) standing in for
  the IR return: dark surfaces return little light, saturated highlights (shiny) none usable.
- **Flying pixels**: pixels beside a depth step take, with probability ``flying_p``, a depth mixed
  between the foreground and the background (``z_fg + a (z_bg - z_fg)``, ``a ~ U(0, 1)``), as the
  stereo correlation window straddles the edge.
- **RGB**: exposure gain ``U(1 - exposure_jitter, 1 + exposure_jitter)`` and white-balance gains on
  red and blue ``U(1 - wb_jitter, 1 + wb_jitter)`` per frame (auto exposure / auto white balance
  wander), then Gaussian read noise ``rgb_noise_dn`` (DN of 255), clipped and quantised.
- **Lights** (per run): the key light's direction (azimuth uniform, elevation in
  ``light_elevation_deg``) and intensity (x ``U(1 - light_jitter, 1 + light_jitter)``, the ambient
  head light too), with **shadows on** for the wrist colour image (a ``shadow_size_px`` shadow map;
  depth and segmentation renders skip it, they do not need it).
- **Hand-eye error** (per run): the reported ``world_T_camera`` is the true one times a fixed
  error of at most ``hand_eye_max_m`` (2 mm) and ``hand_eye_max_deg`` (0.3 deg), a typical residual of a
  hand-eye calibration; **intrinsics error** (per run): each of fx, fy, cx, cy of the reported K off by
  at most ``intrinsics_max_frac`` (1%) of its value, while the image is rendered with the true K.

**Noise level** (the robustness sweep, ``semkin bench sweep``): ``noise_level(level)`` (or a
mapping ``{preset: realistic, level: L}``) is ``realistic`` with every magnitude above (``SCALED``:
depth subpixel RMS, the invalid-pixel and flying-pixel probabilities, RGB noise, exposure, white
balance and light jitter, hand-eye and intrinsics errors) multiplied by ``level``; each is clipped
to its field's bound (probabilities at 1, jitters at 0.95, intrinsics at 0.19). The sensor's
properties (1 mm depth unit, occlusion shadow, shadows, a random light direction) are on for any
level > 0. Level 0 is ``ideal`` exactly, level 1 is ``realistic`` exactly (the same config).

Randomness: one ``numpy`` generator seeded by ``seed``; per-run draws (lights, hand-eye, K) come
first, then each observation draws its noise in turn, so a run is reproducible for a seed.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from semkin.core.errors import ConfigError, choices
from semkin.core.observation import CameraInfo
from semkin.core.se3 import SE3

SENSORS = ("ideal", "realistic")


class SensorConfig(BaseModel):
    """The wrist camera's error model (see the module doc for every term and its source)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    preset: Literal["ideal", "realistic"] = "ideal"
    seed: int = Field(default=0, description="seed of the sensor's random generator")
    # --- depth ---
    depth_subpixel: float = Field(default=0.0, ge=0, description="stereo subpixel RMS (px); 0 = no depth noise")
    depth_baseline_m: float = Field(default=0.050, gt=0, description="stereo baseline, m (D435: 50 mm)")
    depth_focal_px: float = Field(default=430.0, gt=0, description="depth imager focal length, px (848x480 stream)")
    depth_unit_m: float = Field(default=0.0, ge=0, description="depth quantisation step, m (D435 default 1 mm); 0 = none")
    occlusion_shadow: bool = Field(default=False, description="no depth where the right imager is occluded")
    edge_step_m: float = Field(default=0.01, gt=0, description="a depth step this large between neighbours is an edge, m")
    invalid_base: float = Field(default=0.0, ge=0, le=1, description="probability of a missing depth pixel anywhere")
    invalid_edge: float = Field(default=0.0, ge=0, le=1, description="extra probability beside a depth edge")
    invalid_dark: float = Field(default=0.0, ge=0, le=1, description="extra probability on a black surface")
    dark_luminance: float = Field(default=0.15, gt=0, le=1, description="luminance (0..1) below which dark dropout starts")
    invalid_shiny: float = Field(default=0.0, ge=0, le=1, description="probability on a saturated (specular) pixel")
    shiny_luminance: float = Field(default=0.99, gt=0, le=1, description="luminance (0..1) counted as saturated")
    flying_p: float = Field(default=0.0, ge=0, le=1, description="probability that a pixel beside an edge flies")
    # --- colour ---
    rgb_noise_dn: float = Field(default=0.0, ge=0, description="Gaussian RGB noise, DN of 255")
    exposure_jitter: float = Field(default=0.0, ge=0, lt=1, description="exposure gain U(1 -/+ this) per frame")
    wb_jitter: float = Field(default=0.0, ge=0, lt=1, description="red and blue gains U(1 -/+ this) per frame")
    # --- lights ---
    shadows: bool = Field(default=False, description="shadows on in the wrist colour image")
    shadow_size_px: int = Field(default=4096, ge=0, description="shadow map size, px")
    light_jitter: float = Field(default=0.0, ge=0, lt=1, description="key and ambient light intensity U(1 -/+ this) per run")
    randomize_light_direction: bool = False
    light_elevation_deg: tuple[float, float] = Field(default=(50.0, 85.0), description="key light elevation range, deg")
    # --- calibration ---
    hand_eye_max_m: float = Field(default=0.0, ge=0, description="largest hand-eye translation error, m")
    hand_eye_max_deg: float = Field(default=0.0, ge=0, description="largest hand-eye rotation error, deg")
    intrinsics_max_frac: float = Field(default=0.0, ge=0, lt=0.2, description="largest relative error of fx, fy, cx, cy")

    @property
    def ideal(self) -> bool:
        return self == SensorConfig(seed=self.seed)

    def depth_rms_m(self, z_m: float | NDArray[np.floating]) -> Any:
        """The model's depth RMS error at distance ``z_m`` (m), before quantisation."""
        return np.asarray(z_m) ** 2 * self.depth_subpixel / (self.depth_focal_px * self.depth_baseline_m)


REALISTIC: dict[str, Any] = {
    "preset": "realistic",
    "depth_subpixel": 0.08, "depth_unit_m": 0.001, "occlusion_shadow": True,
    "invalid_base": 0.002, "invalid_edge": 0.3, "invalid_dark": 0.25, "invalid_shiny": 0.1, "flying_p": 0.3,
    "rgb_noise_dn": 2.0, "exposure_jitter": 0.15, "wb_jitter": 0.06,
    "shadows": True, "light_jitter": 0.2, "randomize_light_direction": True,
    "hand_eye_max_m": 0.002, "hand_eye_max_deg": 0.3, "intrinsics_max_frac": 0.01,
}


#: REALISTIC's magnitudes that a noise level scales, with the largest value each may take.
SCALED: dict[str, float] = {
    "depth_subpixel": math.inf, "invalid_base": 1.0, "invalid_edge": 1.0, "invalid_dark": 1.0, "invalid_shiny": 1.0,
    "flying_p": 1.0, "rgb_noise_dn": math.inf, "exposure_jitter": 0.95, "wb_jitter": 0.95, "light_jitter": 0.95,
    "hand_eye_max_m": math.inf, "hand_eye_max_deg": math.inf, "intrinsics_max_frac": 0.19,
}


def noise_level(level: float) -> dict[str, Any]:
    """The sensor at noise ``level`` (0 = ideal, 1 = realistic, 2 = twice its magnitudes; the module
    doc) as a mapping for :func:`sensor_config`."""
    if not isinstance(level, int | float) or not math.isfinite(level) or level < 0:
        raise ConfigError(f"sensor noise level {level!r}: a finite number >= 0 (0 = ideal, 1 = realistic)")
    if level == 0:
        return {"preset": "ideal"}
    return {**REALISTIC, **{k: min(REALISTIC[k] * level, top) for k, top in SCALED.items()}}


def sensor_config(spec: str | dict[str, Any] | SensorConfig | None, seed: int | None = None) -> SensorConfig:
    """A preset name, a mapping of overrides (``preset`` picks the base), or a config -> config;
    ``seed`` (if given) replaces the config's seed."""
    if spec is None:
        spec = "ideal"
    if isinstance(spec, SensorConfig):
        cfg = spec
    elif isinstance(spec, str):
        if spec not in SENSORS:
            raise ConfigError(f"unknown sensor {spec!r}; sensors: {choices(SENSORS)}")
        cfg = SensorConfig(**(REALISTIC if spec == "realistic" else {}))
    elif isinstance(spec, dict) and "level" in spec:
        if spec.get("preset", "realistic") != "realistic":
            raise ConfigError(f"sensor: a noise level scales the realistic preset, not {spec['preset']!r}")
        rest = {k: v for k, v in spec.items() if k not in ("level", "preset")}
        return sensor_config({**noise_level(spec["level"]), **rest}, seed=seed)
    elif isinstance(spec, dict):
        base = spec.get("preset", "ideal")
        if base not in SENSORS:
            raise ConfigError(f"unknown sensor preset {base!r}; sensors: {choices(SENSORS)}")
        try:
            cfg = SensorConfig(**{**(REALISTIC if base == "realistic" else {}), **spec})
        except ValidationError as e:
            bad = "; ".join(f"{'.'.join(str(x) for x in err['loc'])}: {err['msg']}" for err in e.errors())
            raise ConfigError(f"sensor: {bad} (fields: {', '.join(SensorConfig.model_fields)})") from None
    else:
        raise ConfigError(f"sensor must be a name ({', '.join(SENSORS)}) or a mapping, got {type(spec).__name__}")
    return cfg if seed is None else cfg.model_copy(update={"seed": seed})


def _random_rotation(rng: np.random.Generator, max_rad: float) -> NDArray[np.float64]:
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    a = rng.uniform(0, max_rad)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


class SensorModel:
    """One run's sensor: the per-run draws at construction, per-frame noise in ``rgb`` and ``depth``."""

    def __init__(self, config: SensorConfig) -> None:
        self.config = c = config
        self.rng = np.random.default_rng(c.seed)
        rng = self.rng
        # Per run, in a fixed order: lights, hand-eye, intrinsics.
        az = rng.uniform(0, 2 * math.pi)
        el = math.radians(rng.uniform(*c.light_elevation_deg))
        self.light_dir = np.array([-math.cos(el) * math.cos(az), -math.cos(el) * math.sin(az), -math.sin(el)])
        self.light_gain = float(rng.uniform(1 - c.light_jitter, 1 + c.light_jitter))
        self.ambient_gain = float(rng.uniform(1 - c.light_jitter, 1 + c.light_jitter))
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        t = d * rng.uniform(0, c.hand_eye_max_m)
        #: true_T_reported: the reported camera frame expressed in the true one.
        self.camera_error = SE3(_random_rotation(rng, math.radians(c.hand_eye_max_deg)), t)
        self.k_scale = rng.uniform(-c.intrinsics_max_frac, c.intrinsics_max_frac, size=4)  # fx, fy, cx, cy

    # --- calibration ---------------------------------------------------------------------------
    def reported_pose(self, world_T_camera: SE3) -> SE3:
        return world_T_camera @ self.camera_error

    def reported_info(self, info: CameraInfo) -> CameraInfo:
        K = info.K.copy()
        K[0, 0] *= 1 + self.k_scale[0]
        K[1, 1] *= 1 + self.k_scale[1]
        K[0, 2] *= 1 + self.k_scale[2]
        K[1, 2] *= 1 + self.k_scale[3]
        return CameraInfo(info.width, info.height, K)

    # --- per frame -----------------------------------------------------------------------------
    def rgb(self, rgb: NDArray[np.uint8]) -> NDArray[np.uint8]:
        c = self.config
        if c.exposure_jitter == 0 and c.wb_jitter == 0 and c.rgb_noise_dn == 0:
            return rgb
        g = self.rng.uniform(1 - c.exposure_jitter, 1 + c.exposure_jitter)
        wb = np.array([self.rng.uniform(1 - c.wb_jitter, 1 + c.wb_jitter), 1.0,
                       self.rng.uniform(1 - c.wb_jitter, 1 + c.wb_jitter)], dtype=np.float32)
        out = rgb.astype(np.float32) * (np.float32(g) * wb)
        if c.rgb_noise_dn > 0:
            out += np.asarray(self.rng.normal(0.0, c.rgb_noise_dn, size=out.shape), dtype=np.float32)
        return np.clip(np.rint(out), 0, 255).astype(np.uint8)

    def depth(self, depth: NDArray[np.float32], rgb: NDArray[np.uint8], focal_px: float) -> NDArray[np.float32]:
        """Noisy depth from the rendered one (``rgb``: the rendered colour, before ``rgb()``; ``focal_px``:
        the colour camera's focal length, for the occlusion shadow in its pixels)."""
        c = self.config
        rng = self.rng
        z = depth.astype(np.float32, copy=True)
        valid = np.isfinite(z)
        zf = np.where(valid, z, np.float32(1e3))
        # Depth steps between 4-neighbours.
        edge = np.zeros(z.shape, dtype=bool)
        dh = np.abs(zf[:, 1:] - zf[:, :-1]) > c.edge_step_m
        dv = np.abs(zf[1:, :] - zf[:-1, :]) > c.edge_step_m
        edge[:, 1:] |= dh
        edge[:, :-1] |= dh
        edge[1:, :] |= dv
        edge[:-1, :] |= dv
        if c.flying_p > 0 and edge.any():
            # A flying pixel mixes its depth with its deepest / nearest 3x3 neighbour.
            from scipy.ndimage import maximum_filter, minimum_filter

            zmax = maximum_filter(np.where(valid, z, np.float32(0)), size=3)
            zmin = minimum_filter(zf, size=3)
            fly = edge & valid & (rng.random(z.shape) < c.flying_p)
            a = rng.random(int(fly.sum())).astype(np.float32)
            lo, hi = zmin[fly], zmax[fly]
            z[fly] = lo + a * (hi - lo)
        if c.depth_subpixel > 0:
            sigma = (z * z * np.float32(c.depth_subpixel / (c.depth_focal_px * c.depth_baseline_m))).astype(np.float32)
            z += sigma * rng.standard_normal(z.shape, dtype=np.float32)
        if c.depth_unit_m > 0:
            z = (np.rint(z / c.depth_unit_m) * c.depth_unit_m).astype(np.float32)
        drop = np.zeros(z.shape, dtype=bool)
        p = np.full(z.shape, c.invalid_base, dtype=np.float32)
        if c.invalid_edge > 0:
            p += c.invalid_edge * edge
        if c.invalid_dark > 0 or c.invalid_shiny > 0:
            lum = (rgb.astype(np.float32) @ np.array([0.2126, 0.7152, 0.0722], dtype=np.float32)) / 255.0
            p += c.invalid_dark * np.clip(1 - lum / c.dark_luminance, 0, 1)
            p += c.invalid_shiny * (lum >= c.shiny_luminance)
        if p.any():
            drop |= rng.random(z.shape, dtype=np.float32) < p
        if c.occlusion_shadow:
            drop |= occluded_in_right_imager(zf, focal_px * c.depth_baseline_m)
        z[drop | ~valid] = np.nan
        return z


def occluded_in_right_imager(z: NDArray[np.float32], focal_baseline_px_m: float) -> NDArray[np.bool_]:
    """Pixels the right imager (displaced along camera +x) cannot see: some pixel to their right
    lands left of them in the right image (it is nearer: larger disparity ``f b / z``)."""
    h, w = z.shape
    u = np.arange(w, dtype=np.float32)[None, :]
    s = u - np.float32(focal_baseline_px_m) / z  # column in the right image
    # Smallest right-image column among the pixels to the right of each pixel.
    run = np.minimum.accumulate(s[:, ::-1], axis=1)[:, ::-1]
    right_min = np.full_like(s, np.inf)
    right_min[:, :-1] = run[:, 1:]
    return np.asarray(s > right_min + 0.5, dtype=bool)
