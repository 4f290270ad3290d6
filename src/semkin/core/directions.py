"""Image directions: the one table of them (DESIGN.md "Spatial words").

The observation image looks straight down with image-up = world +x (away from the robot) and
image-right = world -y, so "left" is +y. Canonical names are the four sides and the four diagonals;
``up``/``top`` and ``down``/``bottom`` are accepted for ``forward`` and ``back``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError, choices

_R = math.sqrt(0.5)

#: Canonical image directions as world xy unit vectors.
DIRECTIONS: dict[str, tuple[float, float]] = {
    "left": (0.0, 1.0), "right": (0.0, -1.0), "forward": (1.0, 0.0), "back": (-1.0, 0.0),
    "forward_left": (_R, _R), "forward_right": (_R, -_R), "back_left": (-_R, _R), "back_right": (-_R, -_R),
}
#: The four sides only (what ``push`` took before diagonals).
SIDES: tuple[str, ...] = ("left", "right", "forward", "back")

ALIASES: dict[str, str] = {
    "up": "forward", "top": "forward", "down": "back", "bottom": "back",
    **{f"{a}_{s}": f"{b}_{s}" for a, b in (("up", "forward"), ("top", "forward"), ("down", "back"), ("bottom", "back"))
       for s in ("left", "right")},
}


def canonical(name: str) -> str:
    """The canonical name of an image direction (``top_left`` -> ``forward_left``)."""
    n = str(name).strip().lower().replace("-", "_").replace(" ", "_")
    n = ALIASES.get(n, n)
    if n not in DIRECTIONS:
        raise ConfigError(f"unknown image direction {str(name)[:40]!r}; directions: {choices(DIRECTIONS)}")
    return n


def direction_xy(name: str) -> NDArray[np.float64]:
    """The world xy unit vector of an image direction."""
    return np.array(DIRECTIONS[canonical(name)], dtype=float)


def direction_xyz(name: str) -> NDArray[np.float64]:
    """The world xyz unit vector (z = 0) of an image direction."""
    return np.array([*DIRECTIONS[canonical(name)], 0.0], dtype=float)
