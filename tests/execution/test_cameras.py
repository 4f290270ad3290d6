"""Cameras outside the simulator: the shipped RGB-D example through `semkin perceive`, file formats,
guards and the RealSense extra's error."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from semkin.cli import app
from semkin.core.errors import ConfigError
from semkin.core.rgbd_files import read_depth, read_intrinsics
from semkin.execution.cameras import CameraError, FileCamera, RealSenseCamera

DATA = Path(__file__).resolve().parents[2] / "src" / "semkin" / "examples" / "rgbd"
FILES = {"rgb": DATA / "rgb.png", "depth": DATA / "depth.png", "intrinsics": DATA / "intrinsics.yaml",
         "camera_pose": DATA / "camera_pose.yaml"}


def _args(files: dict[str, Path]) -> list[str]:
    return [a for k, p in files.items() for a in (f"--{k.replace('_', '-')}", str(p))]


def test_example_dataset_is_small() -> None:
    assert sum(p.stat().st_size for p in DATA.iterdir()) < 1_000_000


def _check_marks(stdout: str) -> None:
    out = json.loads(stdout)
    truth = json.loads((DATA / "ground_truth.json").read_text())["objects"]
    assert len(out["marks"]) == len(truth)
    for m in out["marks"]:
        x, y, _ = m["pose"]["position"]
        near = min(truth.values(), key=lambda o: np.hypot(o["position"][0] - x, o["position"][1] - y))
        assert np.hypot(near["position"][0] - x, near["position"][1] - y) < 0.004, m
        assert m["shape"] == near["kind"]


def test_perceive_the_example_frame_from_files(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["perceive", *_args(FILES), "--out", str(tmp_path / "png"), "--json"])
    assert r.exit_code == 0, r.output
    _check_marks(r.stdout)
    assert (tmp_path / "png" / "marks.json").is_file() and (tmp_path / "png" / "som.png").is_file()
    # The same frame as float32 metres (.npy) and JSON intrinsics/pose reads the same.
    npy = tmp_path / "depth.npy"
    np.save(npy, read_depth(FILES["depth"]))
    for k in ("intrinsics", "camera_pose"):
        (tmp_path / f"{k}.json").write_text(json.dumps(yaml.safe_load(FILES[k].read_text())))
    files = {**FILES, "depth": npy, "intrinsics": tmp_path / "intrinsics.json", "camera_pose": tmp_path / "camera_pose.json"}
    r2 = CliRunner().invoke(app, ["perceive", *_args(files), "--out", str(tmp_path / "npy"), "--json"])
    assert r2.exit_code == 0, r2.output
    assert [m["pose"] for m in json.loads(r2.stdout)["marks"]] == [m["pose"] for m in json.loads(r.stdout)["marks"]]


def test_file_camera_observation_and_guards() -> None:
    cam = FileCamera(**FILES)
    with pytest.raises(CameraError, match="call connect"):
        cam.observe()
    with cam:
        obs = cam.observe()
    assert obs.rgb.shape == (480, 640, 3) and obs.rgb.dtype == np.uint8
    assert obs.depth.dtype == np.float32 and np.nanmax(obs.depth) < 1.0 and np.isfinite(obs.depth).mean() > 0.99
    intr = read_intrinsics(FILES["intrinsics"])
    # OpenCV's principal point (integer pixel centres) -> the observation's half-integer convention.
    assert obs.camera.cx == pytest.approx(intr.cx + 0.5) and obs.camera.cx == pytest.approx(320.0)
    assert np.allclose(obs.world_T_camera.t, [0.48, 0.0, 0.62], atol=1e-3)
    with pytest.raises(CameraError, match="call connect"):
        cam.observe()


def test_bad_files_are_refused_with_the_file_named(tmp_path: Path) -> None:
    bad = tmp_path / "intrinsics.yaml"
    bad.write_text(yaml.safe_dump({**yaml.safe_load(FILES["intrinsics"].read_text()), "focal": 3}))
    with pytest.raises(ConfigError, match="intrinsics file .*intrinsics.yaml.*focal"):
        FileCamera(**{**FILES, "intrinsics": bad}).connect()
    small = tmp_path / "small.yaml"
    small.write_text(yaml.safe_dump({**yaml.safe_load(FILES["intrinsics"].read_text()), "width": 320}))
    with pytest.raises(ConfigError, match="is 640x480 px, the intrinsics .* say 320x480"):
        FileCamera(**{**FILES, "intrinsics": small}).connect()
    (tmp_path / "d.tif").write_bytes(b"x")
    with pytest.raises(ConfigError, match="unknown format '.tif'"):
        read_depth(tmp_path / "d.tif")
    with pytest.raises(ConfigError, match="expected a one-channel 16-bit PNG"):
        read_depth(FILES["rgb"])
    r = CliRunner().invoke(app, ["perceive", "--rgb", str(FILES["rgb"]), "--depth", str(FILES["depth"])])
    assert r.exit_code != 0 and "missing --intrinsics, --camera-pose" in str(r.exception)


def test_realsense_without_the_extra_names_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pyrealsense2", None)  # import fails as if not installed
    with pytest.raises(CameraError, match=r'pip install -e "\.\[realsense\]"'):
        RealSenseCamera().connect()
