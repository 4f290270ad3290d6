"""The segmenter seam: any class-agnostic masks (what FastSAM returns) go through the same
depth reconciliation and the same marks; here the masks come from the simulator's ground truth,
standing in for a learned model (tests only)."""

import numpy as np

from semkin.perception import PerceptionConfig, Segmenter, perceive
from semkin.perception.fastsam import masks_to_regions


class MaskSegmenter:
    def __init__(self, masks, config):
        self.masks, self.config = masks, config

    def segment(self, observation, geometry):
        return masks_to_regions(self.masks, observation, geometry, self.config)


def test_masks_from_any_model_give_the_same_marks(render_truth):
    obs, spec, (seg, ids) = render_truth("pegboard_3x3")
    # a FastSAM-like answer: every object, plus the table (background) as one big mask
    masks = np.stack([seg == k for k in range(1, len(ids) + 1)] + [seg == 0])
    cfg = PerceptionConfig()
    seg_ = MaskSegmenter(masks, cfg)
    assert isinstance(seg_, Segmenter)
    scene = perceive(obs, cfg, segmenter=seg_)
    embedded = perceive(obs, cfg)
    assert sorted((m.shape, m.index) for m in scene.marks) == sorted((m.shape, m.index) for m in embedded.marks)
    assert sum(m.shape == "hole" for m in scene.marks) == 9
