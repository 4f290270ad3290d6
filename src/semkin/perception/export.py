"""Writing a perceived scene to disk: observation.png, som.png, marks.json, scene_facts.md.

``marks.json`` keeps the mark map with the image: per mark its id and label, attributes, pose
(position, quaternion w x y z), mask bounding box and label point/box (pixels, end-exclusive), and
the mask as an uncompressed run-length code (``mask_rle``: row-major runs of 0s then 1s, starting
with 0s; decode with ``mask_from_rle``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.perception.facts import facts_markdown, mark_facts
from semkin.perception.types import PerceivedScene


def mask_to_rle(mask: NDArray[np.bool_]) -> dict[str, Any]:
    flat = mask.reshape(-1).astype(np.int8)
    change = np.nonzero(np.diff(flat))[0] + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    counts = np.diff(bounds).tolist()
    if flat.size and flat[0] == 1:
        counts = [0, *counts]
    return {"size": list(mask.shape), "counts": counts}


def mask_from_rle(rle: dict[str, Any]) -> NDArray[np.bool_]:
    h, w = rle["size"]
    vals = np.zeros(len(rle["counts"]), dtype=bool)
    vals[1::2] = True
    return np.repeat(vals, rle["counts"]).reshape(h, w)


def marks_json(scene: PerceivedScene, with_masks: bool = True) -> dict[str, Any]:
    obs = scene.observation
    marks = []
    for m in scene.marks:
        row = mark_facts(m)
        row.update({
            "label": scene.label(m.id),
            "frame": m.frame,
            "extents_m": [round(float(v), 5) for v in m.extents_m],
            "pose": m.world_T_mark.as_dict(),
            "box_xyxy": list(m.box_xyxy),
            "label_xy": list(m.label_xy),
            "label_box_xyxy": list(scene.label_boxes.get(m.id, ())),
        })
        if with_masks:
            row["mask_rle"] = mask_to_rle(m.mask)
        marks.append(row)
    return {
        "image": {"width": obs.camera.width, "height": obs.camera.height},
        "camera": {"K": obs.camera.K.tolist(), "world_T_camera": obs.world_T_camera.as_dict()},
        "label_style": scene.label_style,
        "timings_ms": {k: round(1000 * v, 2) for k, v in scene.timings_s.items()},
        "marks": marks,
    }


def write_scene(scene: PerceivedScene, out: str | Path) -> list[Path]:
    """observation.png, som.png, marks.json and scene_facts.md in ``out``; returns the paths."""
    import cv2

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    paths = [d / "observation.png", d / "som.png", d / "marks.json", d / "scene_facts.md"]
    for p, img in ((paths[0], scene.observation.rgb), (paths[1], scene.som_image)):
        if not cv2.imwrite(str(p), np.ascontiguousarray(img[..., ::-1])):
            raise OSError(f"could not write {p}")
    paths[2].write_text(json.dumps(marks_json(scene), separators=(",", ":")) + "\n")
    paths[3].write_text(facts_markdown(scene))
    return paths
