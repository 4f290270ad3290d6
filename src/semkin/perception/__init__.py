"""Perception: one observation (RGB-D, intrinsics, camera pose) -> marks and a Set-of-Mark image.

    from semkin.perception import perceive, publish_marks, PerceptionConfig

    scene = perceive(observation)                 # embedded RGB-D segmenter, numbered labels
    scene = perceive(observation, PerceptionConfig(labels="letters"))
    for m in scene.marks:
        m.id, m.shape, m.color, m.extents_m, m.world_T_mark, m.board, m.index, m.filled
    publish_marks(frame_tree, scene)              # frames mark_<id> under world

Modules: ``camera`` (pinhole model), ``geometry`` (points, table plane, heights), ``colors``
(colour classes and names from the shipped palette calibration), ``segment`` (Segmenter protocol,
embedded RGB-D segmenter), ``fastsam`` (optional backend), ``attributes`` (mark frames, extents,
shape classes), ``pegboard`` (boards, holes, indices), ``som`` (labels, drawing), ``pipeline``
(``perceive``), ``types`` and ``facts`` (the contract with routers). Perception never imports the
simulator.
"""

from semkin.perception.config import FastSAMConfig, PerceptionConfig, RegionOfInterest
from semkin.perception.facts import facts_markdown, scene_facts
from semkin.perception.pipeline import make_segmenter, perceive, publish_marks
from semkin.perception.registry import SEGMENTERS
from semkin.perception.segment import Region, RGBDSegmenter, Segmenter
from semkin.perception.types import SHAPES, Mark, PerceivedScene

__all__ = [
    "SEGMENTERS",
    "perceive",
    "publish_marks",
    "make_segmenter",
    "PerceptionConfig",
    "RegionOfInterest",
    "FastSAMConfig",
    "Segmenter",
    "RGBDSegmenter",
    "Region",
    "Mark",
    "PerceivedScene",
    "SHAPES",
    "scene_facts",
    "facts_markdown",
]
