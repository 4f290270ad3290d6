"""The segmenters by ``type`` name (``PerceptionConfig.segmenter``, ``semkin perceive --segmenter``).

Each factory is called as ``factory(options, perception=PerceptionConfig)`` and imports its
implementation then, so FastSAM's torch is needed only when FastSAM is chosen.
"""

from __future__ import annotations

from semkin.core.registry import Registry
from semkin.perception.config import FastSAMConfig, PerceptionConfig, RGBDConfig
from semkin.perception.segment import Segmenter

SEGMENTERS: Registry[Segmenter] = Registry("segmenter")


def _rgbd(options: RGBDConfig, *, perception: PerceptionConfig) -> Segmenter:
    from semkin.perception.segment import RGBDSegmenter

    return RGBDSegmenter(perception)


def _fastsam(options: FastSAMConfig, *, perception: PerceptionConfig) -> Segmenter:
    from semkin.perception.fastsam import FastSAMSegmenter

    return FastSAMSegmenter(perception.model_copy(update={"segmenter": "fastsam", "fastsam": options}))


SEGMENTERS.register("rgbd", _rgbd, RGBDConfig, "the embedded RGB-D segmenter (no weights)")
SEGMENTERS.register("fastsam", _fastsam, FastSAMConfig,
                    "FastSAM masks reconciled with depth (extra 'fastsam'; --weights FILE)")

__all__ = ["SEGMENTERS"]
