import ast
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from semkin.core.errors import ConfigError, SemkinError
from semkin.core.frames import FrameTree
from semkin.core.palette import PALETTE
from semkin.core.se3 import SE3
from semkin.perception import PerceptionConfig, facts_markdown, perceive, publish_marks
from semkin.perception.colors import color_model
from semkin.perception.export import mask_from_rle, mask_to_rle, rle_counts, write_scene
from semkin.perception.pipeline import make_segmenter

SRC = Path(__file__).resolve().parents[2] / "src" / "semkin" / "perception"


def test_perception_never_imports_the_simulator_or_the_bench():
    for f in SRC.rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            for n in names:
                assert not n.startswith(("semkin.sim", "semkin.bench")), f"{f.name} imports {n}"


def test_publish_marks_into_the_frame_tree(render):
    obs, _ = render("pegboard_3x3")
    scene = perceive(obs)
    tree = FrameTree()
    tree.set("base", "world", SE3.identity())
    names = publish_marks(tree, scene)
    assert names == [f"mark_{m.id}" for m in scene.marks]
    for m in scene.marks:
        T = tree.lookup("world", m.frame)
        assert np.allclose(T.matrix(), m.world_T_mark.matrix(), atol=1e-9)
    publish_marks(tree, scene, parent="base")  # replaces the earlier marks
    assert sum(f.startswith("mark_") for f in tree.frames()) == len(scene.marks)
    assert tree.parent("mark_1") == "base"


def test_write_scene_and_rle_round_trip(render, tmp_path):
    obs, _ = render("open_world")
    scene = perceive(obs)
    paths = write_scene(scene, tmp_path)
    assert [p.name for p in paths] == ["observation.png", "som.png", "marks.json", "scene_facts.md"]
    data = json.loads((tmp_path / "marks.json").read_text())
    assert len(data["marks"]) == len(scene.marks)
    for row, m in zip(data["marks"], scene.marks, strict=True):
        assert np.array_equal(mask_from_rle(row["mask_rle"]), m.mask)
        assert row["label"] == str(m.id)
    assert (tmp_path / "scene_facts.md").read_text() == facts_markdown(scene)
    m = np.zeros((3, 4), bool)
    m[0, 0] = m[2, 3] = True
    assert np.array_equal(mask_from_rle(mask_to_rle(m)), m)


def test_colour_names_of_the_calibration_are_the_palette():
    cm = color_model()
    data = json.loads((SRC / "data" / "palette_calibration.json").read_text())
    for name in PALETTE:
        assert cm.name(data["colors"][name]["top_rgb"]) == name


def test_region_of_interest_excludes_what_is_outside(render):
    obs, _ = render("open_world")
    everything = perceive(obs)
    near = perceive(obs, PerceptionConfig(roi={"x_m": (0.1, 0.5)}))
    assert 0 < len(near.marks) < len(everything.marks)
    assert all(m.position[0] < 0.5 for m in near.marks)


def test_missing_fastsam_extra_gives_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "ultralytics", None)  # import fails as if not installed
    with pytest.raises(ConfigError, match=r"pip install semkin\[fastsam\]"):
        make_segmenter(PerceptionConfig(segmenter="fastsam"))


def test_config_is_locked():
    with pytest.raises(ValueError):
        PerceptionConfig(labels="roman")
    with pytest.raises(ValueError):
        PerceptionConfig(colour="red")  # type: ignore[call-arg]


def test_shipped_colour_lookup_matches_the_calibration():
    from semkin.perception.colors import CALIBRATION_FILE, build_lut

    assert np.array_equal(build_lut(json.loads(CALIBRATION_FILE.read_text())), color_model().lut)


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # pycocotools and numpy 2's copy keyword
def test_rle_is_what_pycocotools_reads() -> None:
    """COCO's own decoder reads our masks (column-major runs, compressed counts), both forms."""
    from pycocotools import mask as coco

    rng = np.random.default_rng(0)
    for shape in [(3, 4), (1, 1), (48, 64), (37, 5)]:
        for p in (0.0, 0.05, 0.5, 1.0):
            m = rng.random(shape) < p
            m[0, 0] = p >= 0.5  # masks starting with a 1 need a leading zero run
            rle = mask_to_rle(m)
            assert isinstance(rle["counts"], str) and rle["size"] == list(shape)
            ours = {"size": rle["size"], "counts": rle["counts"].encode()}
            assert np.array_equal(coco.decode(ours).astype(bool), m)
            assert coco.area(ours) == m.sum()
            theirs = coco.encode(np.asfortranarray(m.astype(np.uint8)))
            assert theirs["counts"].decode() == rle["counts"]
            uncompressed = {"size": list(shape), "counts": rle_counts(m)}
            assert np.array_equal(coco.decode(coco.frPyObjects(uncompressed, *shape)).astype(bool), m)
            assert np.array_equal(mask_from_rle(uncompressed), m)
            assert np.array_equal(mask_from_rle(theirs), m)


def test_bad_rle_is_refused() -> None:
    with pytest.raises(SemkinError, match="counts cover 5 pixels, size 2x3"):
        mask_from_rle({"size": [2, 3], "counts": [2, 3]})
    with pytest.raises(SemkinError, match="expected"):
        mask_from_rle({"counts": [6]})
