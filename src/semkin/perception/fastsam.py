"""FastSAM backend (optional extra ``semkin[fastsam]``: ultralytics, which pulls torch).

Everything mode by default; with ``roi.image_box_xyxy`` set, a box prompt for that region of
interest. FastSAM's masks are then reconciled with depth exactly like the embedded segmenter's
regions: only what stands above the table plane inside the region of interest is kept, each pixel
belongs to the smallest mask covering it, and buttons are re-joined. Weights come from
``PerceptionConfig.fastsam.weights``; nothing is ever downloaded.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError
from semkin.core.observation import Observation
from semkin.perception.colors import color_model
from semkin.perception.config import PerceptionConfig
from semkin.perception.geometry import SceneGeometry
from semkin.perception.segment import Region, _join_buttons

log = logging.getLogger(__name__)

INSTALL_HINT = "pip install semkin[fastsam]"


def _import_fastsam() -> Any:
    try:
        from ultralytics import FastSAM
    except ImportError as e:
        raise ConfigError(
            f"the FastSAM segmenter needs the optional 'fastsam' extra (ultralytics): {INSTALL_HINT} "
            f"(it installs torch; the embedded segmenter='rgbd' needs nothing) [{e}]"
        ) from None
    return FastSAM


class FastSAMSegmenter:
    """``Segmenter`` backed by an ultralytics FastSAM model loaded from a local weights file."""

    def __init__(self, config: PerceptionConfig | None = None) -> None:
        self.config = config or PerceptionConfig(segmenter="fastsam")
        FastSAM = _import_fastsam()
        w = self.config.fastsam.weights
        if w is None:
            raise ConfigError("fastsam.weights is not set: give the path of a FastSAM .pt file "
                              "(e.g. FastSAM-s.pt); semkin never downloads weights")
        if not Path(w).is_file():
            raise ConfigError(f"fastsam.weights {str(w)!r} does not exist; semkin never downloads weights")
        self.model = FastSAM(str(w))

    def segment(self, observation: Observation, geometry: SceneGeometry) -> list[Region]:
        fs = self.config.fastsam
        kw: dict[str, Any] = {"device": fs.device, "retina_masks": True, "imgsz": fs.imgsz, "conf": fs.conf,
                              "iou": fs.iou, "verbose": False}
        box = self.config.roi.image_box_xyxy
        if box is not None:
            kw["bboxes"] = [list(box)]
        bgr = np.ascontiguousarray(observation.rgb[..., ::-1])
        results = self.model.predict(bgr, **kw)
        masks_t = results[0].masks
        if masks_t is None:
            return []
        masks = masks_t.data.cpu().numpy() > 0.5
        return masks_to_regions(masks, observation, geometry, self.config)


def masks_to_regions(masks: NDArray[np.bool_], observation: Observation, geometry: SceneGeometry,
                     config: PerceptionConfig) -> list[Region]:
    """Reconcile class-agnostic masks (N, H, W) with depth: foreground only, smallest mask wins."""
    h, w = geometry.height.shape
    if masks.ndim != 3 or masks.shape[1:] != (h, w):
        import cv2

        masks = np.stack([cv2.resize(m.astype(np.uint8), (w, h), interpolation=cv2.INTER_NEAREST) > 0 for m in masks]) \
            if len(masks) else np.zeros((0, h, w), bool)
    with np.errstate(invalid="ignore"):
        fg = geometry.roi & (geometry.height > config.min_height_m)
    owner = np.zeros((h, w), dtype=np.int32)
    areas = masks.reshape(len(masks), -1).sum(axis=1)
    for k in np.argsort(-areas):  # large first, so smaller masks overwrite them
        m = masks[k]
        if areas[k] == 0 or (m & fg).sum() < 0.5 * areas[k]:
            continue  # mostly table or background
        owner[m & fg] = k + 1
    colors = color_model()
    cls = colors.classify(observation.rgb)
    out = []
    for k in np.unique(owner[owner > 0]):
        m = owner == k
        if int(m.sum()) < config.fastsam.min_area_px:
            continue
        counts = np.bincount(cls[m], minlength=len(colors.classes))
        out.append(Region.from_mask(m, color_class=int(np.argmax(counts))))
    return _join_buttons(out, geometry, colors.is_neutral)
