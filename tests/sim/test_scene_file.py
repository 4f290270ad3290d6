"""Bad scene files fail with an error naming the object and the field; good ones load."""

import copy
from pathlib import Path

import pytest

from semkin.core.errors import SceneError
from semkin.examples import scene_files
from semkin.sim import load_scene, parse_scene

EXAMPLES = scene_files()

BASE = {
    "name": "t",
    "objects": [
        {"id": "cube", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04], "pose": [0.5, 0.0, 0.0, 0.0]},
        {"id": "board", "kind": "pegboard", "layout": {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045},
         "filled": [[1, 1]], "pose": [0.5, -0.2, 0.0, 0.0]},
    ],
}


def with_change(i: int, **fields) -> dict:  # noqa: ANN003
    d = copy.deepcopy(BASE)
    d["objects"][i].update(fields)
    return d


def test_examples_load() -> None:
    assert len(EXAMPLES) >= 4
    for f in EXAMPLES:
        assert load_scene(f).objects


@pytest.mark.parametrize(
    ("data", "pattern"),
    [
        (with_change(0, kind="cube"), r"object 'cube' \(objects\[0\]\), field 'kind': unknown kind 'cube'; kinds: 'box'"),
        (with_change(0, colour="red"), r"object 'cube' \(objects\[0\]\), field 'colour': unknown key"),
        (with_change(0, color="mauve"), r"object 'cube'.*field 'color'.*unknown colour 'mauve'; palette: 'red'"),
        (with_change(0, size=[0.04, 0.04]), r"object 'cube'.*field 'size'"),
        (with_change(0, pose=[0.5, -0.2, 0.0, 0.0]), r"object 'board', field 'pose': overlaps object 'cube'"),
        (with_change(0, pose=[1.5, 0.0, 0.0, 0.0]), r"object 'cube', field 'pose': footprint leaves the table"),
        (with_change(0, pose=[0.9, 0.4, 0.0, 0.0]), r"object 'cube', field 'pose': out of the arm's reach"),
        (with_change(1, filled=[[3, 0]]), r"object 'board', field 'filled': \[3, 0\] is out of range; expected \[row, col\] with row 0..2"),
        (with_change(1, filled=[[1, 1], [1, 1]]), r"object 'board', field 'filled': \[1, 1\] is listed twice"),
        (with_change(1, peg={"size": [0.03, 0.03, 0.05]}), r"object 'board', field 'peg.size': pegs 0.03 m wide do not fit"),
        (with_change(1, layout={"type": "hexagon"}), r"object 'board'.*field 'layout'.*'grid', 'circle'"),
        (with_change(0, filled=[[0, 0]]), r"field 'filled' is only for kind 'pegboard'"),
        (with_change(0, id="cube", kind="sphere", size=[0.04, 0.04, 0.05]), r"object 'cube', field 'size': a sphere's extents"),
    ],
)
def test_errors_name_object_and_field(data: dict, pattern: str) -> None:
    with pytest.raises(SceneError, match=pattern):
        parse_scene(data)


def test_duplicate_ids_and_unknown_top_level_key() -> None:
    d = copy.deepcopy(BASE)
    d["objects"].append(dict(d["objects"][0], pose=[0.35, 0.2, 0.0, 0.0]))
    with pytest.raises(SceneError, match="object 'cube', field 'id': duplicate id"):
        parse_scene(d)
    with pytest.raises(SceneError, match="objects_list.*unknown key"):
        parse_scene({"name": "x", "objects_list": []})


def test_touching_objects_are_allowed_and_stacking_is_not_overlap() -> None:
    d = copy.deepcopy(BASE)
    d["objects"].append({"id": "cube2", "kind": "box", "color": "blue", "size": [0.04, 0.04, 0.04], "pose": [0.54, 0.0, 0.0, 0.0]})
    d["objects"].append({"id": "cube3", "kind": "box", "color": "green", "size": [0.03, 0.03, 0.03], "pose": [0.5, 0.0, 0.04, 0.0]})
    assert len(parse_scene(d).objects) == 4


def test_missing_file_and_bad_yaml(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="does not exist"):
        load_scene(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects: [ {id: a\n")
    with pytest.raises(SceneError, match="not valid YAML"):
        load_scene(bad)
