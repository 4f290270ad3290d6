"""The perceived scene and bound task of the interpreter's golden test.

Regenerate the golden file after an intended change of templates or stages:

    python -m tests.tasks.golden_scene
"""

from __future__ import annotations

import json
from pathlib import Path

from semkin.library import load_library
from semkin.perception.types import PerceivedScene
from semkin.semantics.synthetic import ObjectSpec, build_scene
from semkin.tasks.interpreter import BoundStep, interpret, tree_spec

GOLDEN = Path(__file__).parent / "golden" / "stage_tree.json"


def scene() -> PerceivedScene:
    return build_scene([
        ObjectSpec("button", "red", (0.62, 0.2), (0.06, 0.06, 0.042)),
        ObjectSpec("rod", "purple", (0.48, 0.02), (0.14, 0.014, 0.014), yaw=0.5),
        ObjectSpec("plate", "white", (0.58, -0.16), (0.16, 0.12, 0.006)),
        ObjectSpec("box", "green", (0.36, 0.18), (0.03, 0.03, 0.03)),
        ObjectSpec("board", "white", (0.45, -0.05), (), layout={"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045}),
        ObjectSpec("peg", "yellow", (0.38, 0.25), (0.02, 0.02, 0.05)),
    ])


STEPS = [
    BoundStep(1, "home", {}),
    BoundStep(2, "button_press", {"press": 1}),
    BoundStep(3, "pick_and_place", {"pick_frame": 2, "place_frame": 3}),
    BoundStep(4, "push", {"object": 4, "direction": "left", "distance": 0.05}),
    BoundStep(5, "pick_and_place", {"pick_frame": 15, "place_frame": 6}),
    BoundStep(6, "home", {}),
]


def current_tree() -> dict:
    task = interpret(STEPS, scene(), load_library(), name="golden")
    return tree_spec(task.root)


if __name__ == "__main__":
    GOLDEN.parent.mkdir(exist_ok=True)
    GOLDEN.write_text(json.dumps(current_tree(), indent=1) + "\n")
    print(f"wrote {GOLDEN}")
