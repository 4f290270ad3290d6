"""Hand-built perceived scenes for the semantics tests (synthetic marks, no renderer)."""

from __future__ import annotations

from semkin.semantics.synthetic import ObjectSpec as O
from semkin.semantics.synthetic import build_scene


def demo_scene(filled=((0, 0),), pegs: int = 6):
    """The demo: a red button, a pen, a white board (plate), a 5x5 pegboard and loose pegs."""
    objs = [
        O("button", "red", (0.45, 0.15), (0.05, 0.05, 0.03)),
        O("rod", "blue", (0.40, 0.28), (0.14, 0.012, 0.012)),
        O("plate", "white", (0.60, 0.12), (0.15, 0.15, 0.01)),
        O("board", "brown", (0.62, -0.18), (), layout={"type": "grid", "rows": 5, "cols": 5, "pitch": 0.04},
          filled=list(filled)),
    ]
    objs += [O("peg", "yellow", (0.32 + 0.035 * i, -0.40), (0.015, 0.015, 0.04)) for i in range(pegs)]
    return build_scene(objs)


def tabletop_scene():
    """Many objects for references: ids are given in the comments (1-based, in this order)."""
    objs = [
        O("button", "red", (0.35, 0.35), (0.05, 0.05, 0.03)),      # 1
        O("button", "green", (0.35, 0.25), (0.05, 0.05, 0.03)),    # 2
        O("box", "red", (0.50, 0.30), (0.03, 0.03, 0.03)),         # 3 small red cube, left
        O("box", "red", (0.50, 0.10), (0.05, 0.05, 0.05)),         # 4 big red cube
        O("box", "blue", (0.50, -0.05), (0.04, 0.04, 0.04)),       # 5 blue cube
        O("sphere", "green", (0.40, 0.05), (0.04, 0.04, 0.04)),    # 6 green ball
        O("rod", "blue", (0.30, -0.10), (0.14, 0.012, 0.012)),     # 7 pen
        O("rod", "yellow", (0.30, -0.25), (0.18, 0.01, 0.01)),     # 8 pencil (longer)
        O("plate", "white", (0.70, 0.25), (0.15, 0.15, 0.01)),     # 9 white plate
        O("bowl", "gray", (0.70, 0.0), (0.12, 0.12, 0.06)),        # 10 bowl
        O("tray", "black", (0.70, -0.25), (0.20, 0.14, 0.05)),     # 11 tray
        O("cylinder", "orange", (0.58, -0.02), (0.04, 0.04, 0.08)),  # 12 orange can, next to the bowl
    ]
    return build_scene(objs)


def circle_scene(holes: int = 12, filled=(0,), pegs: int = 5):
    objs = [O("board", "white", (0.60, 0.0), (), layout={"type": "circle", "holes": holes, "radius": 0.08},
              filled=list(filled))]
    objs += [O("peg", "red", (0.35 + 0.035 * i, -0.35), (0.015, 0.015, 0.04)) for i in range(pegs)]
    return build_scene(objs)
