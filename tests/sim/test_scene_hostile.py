"""Issue 14: `scene check` rejects everything the simulator cannot build (each example literal),
and a hypothesis test: whatever the validator accepts builds in MuJoCo and steps without NaN."""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from semkin.core.errors import SceneError
from semkin.core.polygons import penetration
from semkin.sim import SimWorld
from semkin.sim.scene_file import MAX_OBJECTS, SceneObject, _Grid, footprint, load_scene, parse_scene

BOARD = {"id": "board", "kind": "pegboard", "layout": {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045},
         "filled": [[0, 0]], "pose": [0.5, -0.1, 0.0, 0.0]}
BOX = {"id": "box", "kind": "box", "color": "red", "size": [0.05, 0.05, 0.04], "pose": [0.45, 0.2, 0.0, 0.0]}


def _bad(objects: list[dict[str, Any]], pattern: str) -> str:
    with pytest.raises(SceneError, match=pattern) as e:
        parse_scene({"objects": objects})
    return str(e.value)


def _file(tmp_path: Path, data: str | bytes) -> Path:
    p = tmp_path / "scene.yaml"
    p.write_bytes(data if isinstance(data, bytes) else data.encode())
    return p


def test_nan_and_inf_anywhere_are_rejected(tmp_path: Path) -> None:
    # A pose z of .nan passed `z < 0 or z > 0.3`.
    p = _file(tmp_path, "objects:\n  - {id: a, kind: box, pose: [0.5, 0.0, .nan, 0.0]}\n")
    with pytest.raises(SceneError, match=r"object 'a'.*field 'pose'.*finite"):
        load_scene(p)
    _bad([{**BOX, "size": [float("inf"), 0.05, 0.05]}], r"field 'size'.*finite")
    _bad([{**BOARD, "peg": {"size": [float("nan"), 0.02, 0.05]}}], r"field 'peg.size'.*finite")
    _bad([{**BOARD, "layout": {"type": "grid", "rows": 3, "cols": 3, "pitch": float("nan")}}], r"layout.*finite")
    _bad([{**BOX, "color": [0.5, float("nan"), 0.5]}], r"field 'color'")


def test_negative_or_zero_sizes_are_rejected() -> None:
    _bad([{**BOARD, "peg": {"size": [-0.02, -0.02, 0.05]}}], r"field 'peg.size'.*between 0.003 and 0.6")
    _bad([{**BOX, "size": [0.0, 0.05, 0.05]}], r"field 'size'.*between 0.003 and 0.6")


def test_unknown_colours_at_any_depth() -> None:
    _bad([{**BOARD, "peg": {"color": "sparkly"}}], r"object 'board'.*field 'peg.color'.*unknown colour 'sparkly'")
    _bad([{**BOX, "color": "[/x]"}], r"unknown colour '\[/x\]'")
    msg = _bad([{**BOX, "color": "x" * 5_000_000}], r"unknown colour")
    assert len(msg) < 1000


def test_bools_and_strings_are_not_numbers() -> None:
    _bad([{**BOARD, "filled": [True]}], r"field 'filled': True is not a hole index")  # was hole 1
    _bad([{**BOARD, "layout": {"type": "circle", "holes": 12, "radius": 0.085}, "filled": [True]}], r"not a hole index")
    _bad([{**BOX, "pose": [0.5, 0.0, False, 0.0]}], r"field 'pose'")
    _bad([{**BOX, "pose": ["0.5", 0.0, 0.0, 0.0]}], r"field 'pose'")
    _bad([{**BOARD, "layout": {"type": "grid", "rows": True, "cols": 3}}], r"layout")


def test_ids_that_clash_with_generated_ids_are_rejected() -> None:
    _bad([BOARD, {**BOX, "id": "board_peg_0_0"}], r"object 'board_peg_0_0', field 'id': clashes with the id the "
                                                  r"simulator gives the peg seated in hole \[0, 0\]")
    _bad([BOARD, {**BOX, "id": "board_peg_2_2"}], r"clashes")  # an empty hole: a later run may seat a peg there
    _bad([{**BOX, "id": "shoulder_link"}], r"'shoulder_link' is reserved")


def test_floating_objects_are_rejected_and_stacked_ones_accepted() -> None:
    _bad([BOX, {**BOX, "id": "up", "pose": [0.6, 0.0, 0.1, 0.0]}], r"object 'up', field 'pose': z = 0.1 m but nothing "
                                                                  r"is under its centre")
    # Resting on the box (2 mm above its top) is fine; 3 cm above it is not.
    top = {"id": "top", "kind": "box", "size": [0.03, 0.03, 0.03], "pose": [0.45, 0.2, 0.042, 0.3]}
    assert parse_scene({"objects": [BOX, top]}).object("top").pose[2] == 0.042
    _bad([BOX, {**top, "pose": [0.45, 0.2, 0.07, 0.0]}], r"object 'top'.*nothing is under")


def test_non_utf8_files_get_a_clear_error(tmp_path: Path) -> None:
    p = _file(tmp_path, b"name: caf\xe9\nobjects: []\n")
    with pytest.raises(SceneError, match=r"not UTF-8 text \(byte 9"):
        load_scene(p)


def test_alias_bombs_in_scene_files_are_refused(tmp_path: Path) -> None:
    # 608 bytes of aliases in `filled` took 47 s; one level deeper, a MemoryError.
    levels = ["a: &a [[0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0]]"]
    names = ["a"]
    for i in range(1, 8):
        names.append(f"a{i}")
        levels.append(f"{names[-1]}: &{names[-1]} [" + ", ".join([f"*{names[-2]}"] * 10) + "]")
    text = "x:\n" + "\n".join("  " + lv for lv in levels) + (
        "\nobjects:\n  - {id: b, kind: pegboard, layout: {type: grid, rows: 3, cols: 3}, pose: [0.5, 0, 0, 0], "
        f"filled: *{names[-1]}}}\n")
    with pytest.raises(SceneError, match=r"aliases .* are not allowed"):
        load_scene(_file(tmp_path, text))


def test_size_limits(tmp_path: Path) -> None:
    many = [{"id": f"o{i}", "kind": "box", "pose": [0.5, 0.0, 0.0, 0.0]} for i in range(10_000)]
    _bad(many, rf"10000 objects, more than the limit of {MAX_OBJECTS}")
    with pytest.raises(SceneError, match=r"more than the limit of 1000000 bytes"):
        load_scene(_file(tmp_path, "name: x\n# " + "x" * 1_000_001 + "\nobjects: []\n"))


def test_overlap_candidates_grow_linearly_with_the_objects() -> None:
    # 10,000 1-cm cubes on a 1.2 cm grid: the uniform grid files each under a few cells, so the
    # narrow phase sees a number of pairs proportional to n, not n^2 / 2 (50 million).
    objs = [SceneObject.model_validate({"id": f"c{i}_{j}", "kind": "box", "size": [0.01, 0.01, 0.01],
                                        "pose": [-0.2 + 0.012 * i, -0.59 + 0.012 * j, 0.0, 0.0]})
            for i, j in itertools.product(range(100), range(100))]
    n_pairs = len(_Grid(objs).pairs())
    assert n_pairs < 30 * len(objs)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0.3, 0.7), st.floats(-0.3, 0.3), st.floats(0.01, 0.3), st.floats(0.01, 0.3),
                          st.floats(-3.2, 3.2)), min_size=2, max_size=12))
def test_the_grid_finds_every_overlapping_pair(boxes) -> None:
    objs = [SceneObject.model_validate({"id": f"b{k}", "kind": "box", "size": [ex, ey, 0.02], "pose": [x, y, 0.0, yaw]})
            for k, (x, y, ex, ey, yaw) in enumerate(boxes)]
    pairs = _Grid(objs).pairs()
    for i, j in itertools.combinations(range(len(objs)), 2):
        if penetration(footprint(objs[i]), footprint(objs[j])) > 0:
            assert (i, j) in pairs


# --- the property: whatever the validator accepts, MuJoCo builds and steps --------------------------------
HOSTILE = st.sampled_from([float("nan"), float("inf"), -1.0, 0.0, True, "0.05", None, [0.1], 1e300, -0.0])
SIZE = st.tuples(st.floats(0.001, 0.2), st.floats(0.001, 0.2), st.floats(0.001, 0.2)).map(list)


@st.composite
def scene_data(draw) -> dict[str, Any]:
    n = draw(st.integers(1, 5))
    objs: list[dict[str, Any]] = []
    slots = draw(st.permutations(range(9)))
    for k in range(n):
        kind = draw(st.sampled_from(["box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg",
                                     "pegboard"]))
        # Well-separated slots in reach, so that many draws are valid.
        sx, sy = divmod(slots[k], 3)
        obj: dict[str, Any] = {"id": f"o{k}", "kind": kind, "pose": [0.38 + 0.14 * sx, -0.2 + 0.2 * sy, 0.0,
                                                                      draw(st.floats(-3.2, 3.2))]}
        if kind == "pegboard":
            obj["layout"] = draw(st.sampled_from([{"type": "grid", "rows": 2, "cols": 2, "pitch": 0.04},
                                                  {"type": "circle", "holes": 6, "radius": 0.045}]))
            obj["filled"] = draw(st.sampled_from([[], [[0, 0]], [0], [True], [[1, 1], [0, 1]], [2, 3]]))
            if draw(st.integers(0, 3)) == 0:
                obj["size"] = draw(st.sampled_from([[0.14, 0.14, 0.02], [0.2, 0.2, 0.005], [0.05, 0.05, 0.03]]))
            if draw(st.booleans()):
                obj["peg"] = {"size": draw(st.sampled_from([[0.02, 0.02, 0.05], [0.015, 0.015, 0.03], [-0.02, -0.02, 0.05],
                                                            [float("nan"), 0.02, 0.05]])),
                              "color": draw(st.sampled_from(["yellow", "sparkly", [0.2, 0.3, 0.4], "[/x]"]))}
        else:
            d, h = draw(st.floats(0.01, 0.09)), draw(st.floats(0.004, 0.12))
            if draw(st.integers(0, 4)) == 0:
                obj["size"] = draw(SIZE)  # any extents: often breaks a kind's rule
            elif kind in ("cylinder", "peg", "bowl"):
                obj["size"] = [d + (0.04 if kind == "bowl" else 0.0)] * 2 + [h]
            elif kind == "sphere":
                obj["size"] = [d, d, d]
            elif kind == "rod":
                obj["size"] = [0.12, d / 4 + 0.005, d / 4 + 0.005]
            else:
                obj["size"] = [d + 0.04, d + 0.03, h]
        obj["color"] = draw(st.sampled_from(["red", "blue", "gray", [0.9, 0.1, 0.4]]))
        if draw(st.integers(0, 14)) == 0:  # a hostile value somewhere
            field = draw(st.sampled_from(["size", "pose", "color", "mass"]))
            obj[field] = draw(st.one_of(HOSTILE, st.just("teal"), st.lists(HOSTILE, min_size=3, max_size=4)))
        objs.append(obj)
    if draw(st.booleans()):  # stack something on the first object (or leave it floating)
        base = objs[0]
        top_z = float(base.get("size", [0, 0, 0.03])[2]) if isinstance(base.get("size"), list) and \
            all(isinstance(v, float) for v in base["size"]) else 0.03
        objs.append({"id": "top", "kind": "box", "size": [0.02, 0.02, 0.02], "color": "green",
                     "pose": [0.38 + 0.14 * (slots[0] // 3), -0.2 + 0.2 * (slots[0] % 3), top_z + draw(st.sampled_from([0.0, 0.002, 0.05])), 0.0]})
    return {"name": "hypothesis", "objects": objs}


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene_data())
def test_whatever_the_validator_accepts_builds_and_steps_without_nan(data) -> None:
    try:
        spec = parse_scene(data)
    except SceneError:
        event("rejected")
        return  # rejected with a message: fine (anything else raised fails the test)
    event("accepted")
    world = SimWorld(spec)
    try:
        world.step(50)
        for arr in (world.data.qpos, world.data.qvel, world.data.xpos):
            assert np.all(np.isfinite(arr))
        assert all(math.isfinite(v) for v in world.data.qpos)
    finally:
        world.close()
