"""Colour names from table-referenced reflectance: robust to exposure and white-balance drift."""

from __future__ import annotations

import numpy as np

from semkin.core.palette import PALETTE, TABLE_RGB
from semkin.perception.colors import name_by_reflectance, table_light


def test_every_palette_colour_is_named_under_exposure_and_white_balance_jitter() -> None:
    rng = np.random.default_rng(0)
    for _ in range(20):
        light = 255 * 1.29 * rng.uniform(0.85, 1.15) * np.array([rng.uniform(0.94, 1.06), 1.0, rng.uniform(0.94, 1.06)])
        table = np.clip(np.array(TABLE_RGB) * light, 0, 255)
        rows, cols = np.zeros(30, int), np.arange(30)
        measured = table_light(np.tile(table.astype(np.uint8), (1, 30, 1)), rows, cols)
        assert measured is not None
        for name, rgb in PALETTE.items():
            pixel = np.clip(np.array(rgb) * light + rng.normal(0, 2, 3), 0, 255)
            got, conf = name_by_reflectance(pixel, measured)
            assert got == name, (name, got, light)
            assert 0.0 <= conf <= 1.0


def test_any_rgb_gets_the_nearest_name_with_less_confidence() -> None:
    light = np.full(3, 255 * 1.2)
    on, conf_on = name_by_reflectance(np.clip(np.array(PALETTE["red"]) * light, 0, 255), light)
    off, conf_off = name_by_reflectance(np.clip(np.array([0.75, 0.2, 0.22]) * light, 0, 255), light)
    assert on == off == "red" and conf_off < conf_on
    assert name_by_reflectance(np.array([0.2, 0.2, 0.8]) * light, light)[0] == "blue"
