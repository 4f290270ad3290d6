"""The one colour palette, shared by scene files (what to paint) and perception (what to call it).

RGB values are linear 0..1 as given to MuJoCo. Perception names a colour by the nearest
palette entry in CIELAB after mapping rendered sRGB pixels back through this table.
"""

from __future__ import annotations

from collections.abc import Sequence

from semkin.core.errors import ConfigError, choices
from semkin.core.safe_yaml import short_repr

PALETTE: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.10, 0.10),
    "orange": (0.95, 0.50, 0.05),
    "yellow": (0.95, 0.85, 0.10),
    "green": (0.15, 0.65, 0.20),
    "cyan": (0.10, 0.80, 0.85),
    "blue": (0.10, 0.25, 0.85),
    "purple": (0.50, 0.20, 0.70),
    "pink": (0.95, 0.45, 0.70),
    "brown": (0.50, 0.30, 0.12),
    "gray": (0.50, 0.50, 0.50),
    "white": (0.95, 0.95, 0.95),
    "black": (0.08, 0.08, 0.08),
}

#: Colours of the workcell itself (not objects): the table top and the bottom of pegboard holes.
TABLE_RGB = (0.30, 0.34, 0.38)
HOLE_RGB = (0.05, 0.05, 0.06)


def resolve_color(color: str | Sequence[float]) -> tuple[float, float, float]:
    """A palette name or an [r, g, b] triple in 0..1 -> (r, g, b)."""
    if isinstance(color, str):
        key = color.strip().lower()
        if key == "grey":
            key = "gray"
        if key not in PALETTE:
            raise ConfigError(f"unknown colour {short_repr(color)}; palette: {choices(PALETTE)} (or [r, g, b] in 0..1)")
        return PALETTE[key]
    rgb = tuple(float(c) for c in color)
    if len(rgb) != 3 or not all(0.0 <= c <= 1.0 for c in rgb):
        raise ConfigError(f"colour {list(color)!r} must be a palette name or [r, g, b] with each in 0..1")
    return rgb  # type: ignore[return-value]
