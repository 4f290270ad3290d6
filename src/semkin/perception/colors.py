"""Colour: per-pixel colour classes (to split touching objects) and colour names.

**Names** (default ``PerceptionConfig.color_naming = "reflectance"``, no calibration to the
renderer or the scene): the table's colour is known (``semkin.core.palette.TABLE_RGB``, a workcell
constant), so the table around an object measures the light falling there, times exposure and
white balance, per channel: ``light = table_pixel / TABLE_RGB`` (a local, table-referenced white
balance: an upper quantile of the table ring round the object, so shadows cast by the arm count and
the object's own shadow does not). Each palette colour ``p`` would then look like
``clip(p * light, 0, 255)`` (saturation included); the name is the palette entry nearest to the
object's median up-facing pixel in CIELAB with lightness weighted by one half (like CMC l:c = 2:1:
shading changes lightness far more than hue and chroma), allowing each palette colour a shading
factor against the table ring at a small cost (``name_by_reflectance``). ``name_confidence = 1 - d1 / d2`` (nearest
and second-nearest distances): 1 on a palette colour, 0 half way between two. Any RGB gets the
nearest documented name.

**Classes** (to split touching objects by colour) and the optional ``"calibrated"`` naming come from
a calibration table shipped as data (``data/palette_calibration.json``): how each palette colour of
``semkin.core.palette`` looks under the workcell's default lights. Pixels are white balanced to the
calibration's table colour first (``table_gains``), so exposure and white-balance drift do not move
them across classes. Perception never asks the simulator; the bench package's
``palette_calibration`` module regenerates the table (run it as a module with ``python -m``).
"""

from __future__ import annotations

import functools
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from semkin.core.errors import ConfigError
from semkin.core.palette import PALETTE, TABLE_RGB

CALIBRATION_FILE = Path(__file__).with_name("data") / "palette_calibration.json"
#: The per-pixel lookup built from it, cached next to it (rebuilt when the calibration changes).
LUT_FILE = CALIBRATION_FILE.with_name("palette_lut.npz")

#: Colour classes that shading alone cannot tell apart: they form one group when splitting regions.
NEUTRAL = ("white", "gray", "black", "table", "hole", "button_base")
#: Workcell (non-object) colour families in the calibration, besides the palette.
WORKCELL = ("table", "hole", "button_base")


#: sRGB (linear) -> CIE XYZ, each row divided by the D65 white's coordinate.
_XYZ_N = (np.array([[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.0721750],
                    [0.0193339, 0.1191920, 0.9503041]]) / np.array([0.95047, 1.0, 1.08883])[:, None]).T


def srgb_to_lab(rgb: ArrayLike) -> NDArray[np.float64]:
    """CIELAB (D65) of sRGB colours in 0..255, shape (..., 3)."""
    c = np.asarray(rgb, dtype=np.float64) / 255.0
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    xyz = lin @ _XYZ_N
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    L = 116 * f[..., 1] - 16
    a = 500 * (f[..., 0] - f[..., 1])
    b = 200 * (f[..., 1] - f[..., 2])
    return np.stack([L, a, b], axis=-1)


@dataclass(frozen=True, eq=False)
class ColorModel:
    """``classes``: palette names then workcell families; ``lut`` (32, 32, 32) -> class index of a
    pixel (RGB >> 3); ``group`` class index -> split group (all neutral classes share one group);
    ``top_lab`` (n_palette, 3) Lab of each palette colour's up-facing rendered surfaces."""

    classes: tuple[str, ...]
    lut: NDArray[np.uint8]
    group: NDArray[np.uint8]
    top_lab: NDArray[np.float64]
    #: The table's median rendered colour in the calibration (0..255): the white-balance reference.
    table_rgb: NDArray[np.float64] | None = None

    def classify(self, rgb: NDArray[np.uint8], gains: NDArray[np.floating] | None = None) -> NDArray[np.uint8]:
        """Colour class index per pixel of a (..., 3) uint8 array: an image or a list of pixels
        (white balanced by ``gains`` per channel first, if given)."""
        lut = self.lut.reshape(-1)
        if gains is not None:
            # The white balance folded into the class lookup: each 8-level bin's centre, scaled.
            centre = np.arange(32) * 8 + 4
            q = [np.clip(centre * float(gains[k]), 0, 255).astype(np.intp) >> 3 for k in range(3)]
            lut = lut[((q[0][:, None, None] << 10) | (q[1][None, :, None] << 5) | q[2][None, None, :]).reshape(-1)]
        r, g, b = (rgb[..., k].astype(np.uint16) >> 3 for k in range(3))
        return lut[(r << 10) | (g << 5) | b]

    def name(self, rgb: ArrayLike) -> str:
        """The palette name nearest (CIELAB) to a rendered up-facing surface colour (0..255)."""
        lab = srgb_to_lab(rgb)
        d = np.linalg.norm(self.top_lab - lab, axis=1)
        return list(PALETTE)[int(np.argmin(d))]

    def is_neutral(self, cls: int) -> bool:
        return self.classes[cls] in NEUTRAL


@functools.lru_cache(maxsize=2)
def color_model(path: str = str(CALIBRATION_FILE)) -> ColorModel:
    """Load the calibration table and its per-pixel lookup (cached; built in ~0.5 s if the shipped
    ``palette_lut.npz`` is missing or stale)."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"colour calibration {p} is missing; regenerate it with the bench package's palette_calibration module (python -m)")
    text = p.read_text()
    data = json.loads(text)
    colors = data["colors"]
    names = [*PALETTE, *WORKCELL]
    missing = [n for n in names if n not in colors]
    if missing:
        raise ConfigError(f"colour calibration {p} lacks {missing}; regenerate it")
    digest = hashlib.sha256(text.encode()).hexdigest()
    lut = None
    lut_file = p.with_name(LUT_FILE.name)
    if lut_file.is_file():
        with np.load(lut_file) as z:
            if str(z["digest"]) == digest and z["lut"].shape == (32, 32, 32):
                lut = z["lut"].astype(np.uint8)
    if lut is None:
        lut = build_lut(data)
    neutral_group = len(names)
    group = np.array([neutral_group if n in NEUTRAL else i for i, n in enumerate(names)], dtype=np.uint8)
    top = np.array([colors[n]["top_rgb"] for n in PALETTE], dtype=np.float64)
    t = np.asarray(colors["table"]["samples"], dtype=np.float64)
    table = ((t[:, :3] + 0.5) * int(data["bin"]) * t[:, 3:4]).sum(axis=0) / t[:, 3].sum()
    return ColorModel(tuple(names), lut, group, srgb_to_lab(top), table)


_PALETTE_LIN = np.array(list(PALETTE.values()), dtype=np.float64)
_PALETTE_NAMES = tuple(PALETTE)
_LAB_WEIGHT = np.array([0.5, 1.0, 1.0])


#: Shading factors a surface may have against the table beside it (its own tilt, a shadow on it
#: but not on the ring, a highlight) and the cost of each in Lab units per unit of |ln s|.
_SHADING = np.exp(np.linspace(np.log(0.4), np.log(1.25), 13))
_SHADING_COST = 10.0
_SHADING_COST_S = _SHADING_COST * np.abs(np.log(_SHADING))  # the cost of each factor


def name_by_reflectance(pixel_rgb: ArrayLike, light_rgb: ArrayLike) -> tuple[str, float]:
    """(palette name, confidence) of a surface whose median pixel is ``pixel_rgb`` (0..255) under
    ``light_rgb`` = table pixel / table colour per channel (see the module doc). Each palette colour
    may be seen under a shading factor ``s`` (0.4..1.25) at a cost of 10 Lab units per unit |ln s|:
    a yellow peg in a shadow the table ring does not share stays yellow, not olive or orange."""
    light = np.maximum(np.asarray(light_rgb, dtype=np.float64), 1e-3)
    predicted = np.clip(_PALETTE_LIN[:, None, :] * light * _SHADING[None, :, None], 0, 255)  # (names, s, 3)
    n, k = predicted.shape[:2]
    # One conversion for the palette's predictions and the pixel.
    labs = srgb_to_lab(np.concatenate([predicted.reshape(-1, 3), np.asarray(pixel_rgb, dtype=np.float64).reshape(1, 3)]))
    diff = (labs[:-1] - labs[-1]) * _LAB_WEIGHT
    dist = np.sqrt((diff * diff).sum(axis=1)).reshape(n, k) + _SHADING_COST_S
    d = dist.min(axis=1)
    order = np.argsort(d)
    d1, d2 = float(d[order[0]]), float(d[order[1]])
    return _PALETTE_NAMES[int(order[0])], (1.0 - d1 / d2) if d2 > 0 else 1.0


def table_light(rgb: NDArray[np.uint8], rows: NDArray[np.intp], cols: NDArray[np.intp], q: float = 0.7
                ) -> NDArray[np.float64] | None:
    """The light on the table at the given (table) pixels: an upper quantile per channel of their
    colour over the table's known colour. None with fewer than 20 pixels."""
    if len(rows) < 20:
        return None
    px = rgb[rows, cols].astype(np.float64)
    lum = px.sum(axis=1)
    k = min(max(int(round(q * (len(lum) - 1))), 0), len(lum) - 1)
    j = np.argpartition(lum, k)[k]
    ref = px[j]  # one pixel: its channels stay together
    top = px[lum >= lum[j]]
    ref = _median0(top) if len(top) >= 5 else ref
    return ref / np.array(TABLE_RGB)


def _median0(a: NDArray[np.floating]) -> NDArray[np.float64]:
    """``np.median(a, axis=0)`` by partial sort (see ``semkin.perception.geometry.median``; not
    imported from there: colours stay free of geometry)."""
    n = len(a)
    k = n // 2
    if n % 2:
        return np.partition(a, k, axis=0)[k].astype(np.float64)
    part = np.partition(a, (k - 1, k), axis=0)
    return (part[k - 1].astype(np.float64) + part[k]) / 2


def write_lut(path: str | Path = CALIBRATION_FILE) -> Path:
    """Build the lookup of a calibration file and cache it next to it (``palette_lut.npz``)."""
    p = Path(path)
    text = p.read_text()
    out = p.with_name(LUT_FILE.name)
    np.savez_compressed(out, lut=build_lut(json.loads(text)), digest=np.array(hashlib.sha256(text.encode()).hexdigest()))
    return out


def build_lut(data: dict) -> NDArray[np.uint8]:
    """(32, 32, 32) class index of every RGB bin: the class of the nearest calibration sample (CIELAB)."""
    from scipy.spatial import cKDTree

    colors = data["colors"]
    names = [*PALETTE, *WORKCELL]
    binsz = int(data["bin"])
    pts, lab_cls = [], []
    for i, n in enumerate(names):
        s = np.asarray(colors[n]["samples"], dtype=np.float64)
        pts.append((s[:, :3] + 0.5) * binsz)
        lab_cls.append(np.full(len(s), i))
    tree = cKDTree(srgb_to_lab(np.concatenate(pts)))
    cls_of_sample = np.concatenate(lab_cls)
    q = (np.arange(32) + 0.5) * 8
    grid = np.stack(np.meshgrid(q, q, q, indexing="ij"), axis=-1).reshape(-1, 3)
    _, nn = tree.query(srgb_to_lab(grid))
    return np.asarray(cls_of_sample[nn], dtype=np.uint8).reshape(32, 32, 32)
