"""Writing a perceived scene to disk: observation.png, som.png, marks.json, scene_facts.md.

``marks.json`` keeps the mark map with the image: per mark its id and label, attributes, pose
(position, quaternion w x y z), mask bounding box and label point/box (pixels, end-exclusive), and
the mask as a COCO run-length code (``mask_rle``: ``{"size": [h, w], "counts": str}``, COCO's
compressed string of the column-major (Fortran order) runs of 0s then 1s, starting with 0s), as
``pycocotools.mask.decode`` reads it; ``mask_from_rle`` decodes it, and COCO's uncompressed form
(``counts`` a list of ints) too.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.perception.facts import facts_markdown, mark_facts
from semkin.perception.types import PerceivedScene


def rle_counts(mask: NDArray[np.bool_]) -> list[int]:
    """COCO's run lengths of ``mask`` (h, w): column-major, alternating 0s and 1s, starting with 0s."""
    flat = np.asarray(mask, dtype=bool).reshape(-1, order="F").astype(np.int8)
    change = np.nonzero(np.diff(flat))[0] + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    counts = [int(c) for c in np.diff(bounds)] if flat.size else []
    if flat.size and flat[0] == 1:
        counts = [0, *counts]
    return counts


def counts_to_string(counts: list[int]) -> str:
    """COCO's compressed counts (``rleToString`` in maskApi.c): each count, less the one two before it
    from the third on, in 5-bit little-endian groups, 0x20 marking "more", offset by 48."""
    out = []
    for i, c in enumerate(counts):
        x = c - counts[i - 2] if i > 2 else c
        more = True
        while more:
            ch = x & 0x1F
            x >>= 5
            more = (x != -1) if ch & 0x10 else (x != 0)
            if more:
                ch |= 0x20
            out.append(chr(ch + 48))
    return "".join(out)


def counts_from_string(s: str) -> list[int]:
    """The inverse of ``counts_to_string`` (``rleFrString`` in maskApi.c)."""
    counts: list[int] = []
    p = 0
    while p < len(s):
        x = k = 0
        more = True
        while more:
            c = ord(s[p]) - 48
            x |= (c & 0x1F) << (5 * k)
            more = bool(c & 0x20)
            p += 1
            k += 1
            if not more and c & 0x10:
                x |= -1 << (5 * k)
        if len(counts) > 2:
            x += counts[-2]
        counts.append(x)
    return counts


def mask_to_rle(mask: NDArray[np.bool_]) -> dict[str, Any]:
    """``mask`` (h, w) as COCO's compressed RLE: ``{"size": [h, w], "counts": str}``."""
    return {"size": [int(v) for v in mask.shape], "counts": counts_to_string(rle_counts(mask))}


def mask_from_rle(rle: dict[str, Any]) -> NDArray[np.bool_]:
    """A COCO RLE (``counts`` compressed string or uncompressed list, ``size`` [h, w]) as a mask (h, w)."""
    from semkin.core.errors import SemkinError

    try:
        h, w = (int(v) for v in rle["size"])
        raw = rle["counts"]
    except (KeyError, TypeError, ValueError) as e:
        raise SemkinError(f"mask RLE: expected {{'size': [h, w], 'counts': str | list}}, got {rle!r:.80}") from e
    counts = counts_from_string(raw.decode() if isinstance(raw, bytes) else raw) if isinstance(raw, str | bytes) \
        else [int(c) for c in raw]
    if sum(counts) != h * w or any(c < 0 for c in counts):
        raise SemkinError(f"mask RLE: counts cover {sum(counts)} pixels, size {h}x{w} has {h * w}")
    vals = np.zeros(len(counts), dtype=bool)
    vals[1::2] = True
    return np.repeat(vals, counts).reshape((h, w), order="F")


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
    out: dict[str, Any] = {
        "image": {"width": obs.camera.width, "height": obs.camera.height},
        "camera": {"K": obs.camera.K.tolist(), "world_T_camera": obs.world_T_camera.as_dict()},
        "label_style": scene.label_style,
        "timings_ms": {k: round(1000 * v, 2) for k, v in scene.timings_s.items()},
        "marks": marks,
    }
    if scene.ortho is not None:  # a fused workspace scan: the image is the top-down one
        g = scene.ortho
        out["orthographic"] = {"x_m": list(g.x_m), "y_m": list(g.y_m), "pixel_m": g.pixel_m}
        out["sources"] = {str(k): [list(s) for s in v] for k, v in scene.sources.items()}
        out["views"] = [{"index": k, "image": f"view_{k}.png", "som": f"view_{k}_som.png",
                         "camera": {"K": v.observation.camera.K.tolist(),
                                    "world_T_camera": v.observation.world_T_camera.as_dict()},
                         "joint_positions_rad": [round(float(a), 5) for a in v.observation.joint_positions],
                         "marks": len(v.marks)} for k, v in enumerate(scene.views)]
    return out


def write_scene(scene: PerceivedScene, out: str | Path, prefix: str = "") -> list[Path]:
    """observation.png, som.png, marks.json and scene_facts.md in ``out``; for a fused workspace
    scan also each view's ``view_<k>.png`` (RGB) and ``view_<k>_som.png``; every name after
    ``prefix``. Returns the paths."""
    import cv2

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    paths = [d / f"{prefix}{n}" for n in ("observation.png", "som.png", "marks.json", "scene_facts.md")]
    images = [(paths[0], scene.observation.rgb), (paths[1], scene.som_image)]
    for k, v in enumerate(scene.views):
        images += [(d / f"{prefix}view_{k}.png", v.observation.rgb), (d / f"{prefix}view_{k}_som.png", v.som_image)]
    for p, img in images:
        if not cv2.imwrite(str(p), np.ascontiguousarray(img[..., ::-1])):
            raise OSError(f"could not write {p}")
    paths[2].write_text(json.dumps(marks_json(scene), separators=(",", ":")) + "\n")
    paths[3].write_text(facts_markdown(scene))
    return paths[:2] + [p for p, _ in images[2:]] + paths[2:]
