"""Set-of-Mark labels: inside their masks, never overlapping, never leaving the image."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.perception import PerceptionConfig, perceive
from semkin.perception.som import boxes_overlap, label_size, label_text, place_labels


def _check(scene):
    H, W = scene.observation.rgb.shape[:2]
    boxes = [scene.label_boxes[m.id] for m in scene.marks]
    for m in scene.marks:
        x, y = m.label_xy
        assert m.mask[y, x], f"label of mark {m.id} outside its mask"
        x0, y0, x1, y1 = scene.label_boxes[m.id]
        assert 0 <= x0 < x1 <= W and 0 <= y0 < y1 <= H
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            assert not boxes_overlap(boxes[i], boxes[j])


@pytest.mark.parametrize("name", ["open_world", "pegboard_3x3", "pegboard_5x5", "pegboard_circle12"])
def test_labels_inside_masks_and_disjoint(render, name):
    obs, _ = render(name)
    scene = perceive(obs)
    assert [m.id for m in scene.marks] == list(range(1, len(scene.marks) + 1))
    _check(scene)
    assert scene.som_image.shape == obs.rgb.shape and not np.array_equal(scene.som_image, obs.rgb)


def test_letters(render):
    obs, _ = render("pegboard_5x5")
    scene = perceive(obs, PerceptionConfig(labels="letters"))
    _check(scene)
    assert scene.label(1) == "A" and scene.label(27) == "AA"
    assert [label_text(i, "letters") for i in (1, 26, 27, 52, 53)] == ["A", "Z", "AA", "AZ", "BA"]


rects = st.lists(st.tuples(st.integers(0, 600), st.integers(0, 440), st.integers(4, 120), st.integers(4, 100)),
                 min_size=1, max_size=25)


@settings(max_examples=60, deadline=None)
@given(rects=rects)
def test_placement_property(rects):
    W, H = 640, 480
    crops, sizes = [], []
    for k, (x, y, w, h) in enumerate(rects):
        w, h = min(w, W - x), min(h, H - y)
        crops.append((np.ones((h, w), bool), (y, x)))
        sizes.append(label_size(label_text(k + 1), 0.45, 2))
    pls = place_labels(crops, sizes, (W, H))
    for (crop, (r0, c0)), pl in zip(crops, pls, strict=True):
        x, y = pl.point
        assert crop[y - r0, x - c0]
        x0, y0, x1, y1 = pl.box
        assert 0 <= x0 < x1 <= W and 0 <= y0 < y1 <= H
        assert x0 <= x < x1 and y0 <= y < y1
    free = [pl for pl in pls if not pl.overlaps]
    for i in range(len(free)):
        for j in range(i + 1, len(free)):
            assert not boxes_overlap(free[i].box, free[j].box)
