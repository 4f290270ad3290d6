"""A real camera for ``--backend ur``: recorded RGB-D frames (FileCamera) on the flange
(WristCamera: posed from the joints the controller reports and a hand-eye file), through UrBackend
and the loopback controller; the hand-eye file format; the CLI's camera options and their errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from semkin.app.orchestrator import Orchestrator
from semkin.cli import app
from semkin.core.errors import ConfigError
from semkin.core.rgbd_files import read_camera_pose
from semkin.examples import scene_path
from semkin.execution import BACKENDS, CAMERAS
from semkin.execution.cameras import CameraError, FileCamera, WristCamera, read_hand_eye
from semkin.execution.config import UrBackendConfig
from semkin.execution.registry import default_hand_eye
from semkin.execution.ur_sim import LoopbackController
from semkin.robot import DEFAULT_ROBOT
from semkin.semantics import make_router
from semkin.sim import SimWorld
from semkin.sim.scene_file import load_scene

DATA = Path(__file__).resolve().parents[2] / "src" / "semkin" / "examples" / "rgbd"
OBSERVE = DEFAULT_ROBOT.named_pose("observe")
COMMAND = "press the red button, then go home"


def test_the_shipped_hand_eye_file_poses_the_recorded_frame_where_it_was_taken() -> None:
    he = read_hand_eye(default_hand_eye())
    assert np.allclose(he.tool0_T_camera().matrix(), DEFAULT_ROBOT.tool0_T_camera.matrix())
    recorded = read_camera_pose(DATA / "camera_pose.yaml")
    states = iter([OBSERVE, OBSERVE + 0.1])

    class _Robot:
        def __call__(self) -> object:
            from semkin.core.observation import RobotState

            return RobotState(np.array(next(states)), 0.05, 1.5)

    with WristCamera(FileCamera.from_dir(DATA), _Robot(), he.tool0_T_camera()) as cam:
        obs = cam.observe()
        moved = cam.observe()  # the same recorded images, posed at the joints reported now
    assert np.allclose(obs.world_T_camera.matrix(), recorded.world_T_camera().matrix(), atol=1e-6)
    assert np.allclose(obs.joint_positions, OBSERVE) and obs.gripper_opening_m == 0.05 and obs.time_s == 1.5
    assert np.linalg.norm(moved.world_T_camera.t - obs.world_T_camera.t) > 0.02
    assert obs.rgb.shape == (480, 640, 3) and obs.camera.width == 640


def test_hand_eye_and_frame_folders_are_checked(tmp_path: Path) -> None:
    bad = tmp_path / "he.yaml"
    bad.write_text(yaml.safe_dump({"parent": "tool0", "position": [0, 0, 0], "quaternion": [1, 0, 0, 0], "unit": "m"}))
    with pytest.raises(ConfigError, match="hand-eye file .*he.yaml.*unit"):
        read_hand_eye(bad)
    bad.write_text(yaml.safe_dump({"parent": "tcp", "position": [0, 0, 0], "quaternion": [1, 0, 0, 0]}))
    with pytest.raises(ConfigError, match="parent"):
        read_hand_eye(bad)
    bad.write_text(yaml.safe_dump({"position": [0, 0, 0], "quaternion": [2, 0, 0, 0]}))
    with pytest.raises(ConfigError, match="norm 2.000"):
        read_hand_eye(bad)
    with pytest.raises(ConfigError, match="does not exist"):
        FileCamera.from_dir(tmp_path / "nothing")
    (tmp_path / "frames" / "000").mkdir(parents=True)
    with pytest.raises(ConfigError, match="000.*no rgb file"):
        FileCamera.from_dir(tmp_path / "frames")
    # a folder without a camera pose file: frames for a WristCamera only
    for name in ("rgb.png", "depth.png", "intrinsics.yaml"):
        (tmp_path / "frames" / "000" / name).write_bytes((DATA / name).read_bytes())
    with FileCamera.from_dir(tmp_path / "frames") as cam:
        assert cam.grab().rgb.shape == (480, 640, 3)
        with pytest.raises(CameraError, match="no camera pose file"):
            cam.observe()


def test_a_run_through_ur_backend_with_recorded_frames_moves_the_loopback_arm() -> None:
    """Perception reads only the recorded frames (posed from the reported joints); the loopback arm
    (open_world, the scene the frames were recorded in) presses the button and goes home."""
    world = SimWorld(load_scene(scene_path("open_world")))
    depth_m: dict[str, float] = {b: 0.0 for b in world.buttons}  # ground truth, for the test only
    world.add_step_hook(lambda w: depth_m.update({k: max(depth_m[k], -float(w.data.qpos[b.qpos_adr]))
                                                  for k, b in w.buttons.items()}), 0.004)
    with LoopbackController(world, time_factor=2.0, lockstep=True) as ctrl:
        p = ctrl.ports
        robot = BACKENDS.create("ur", UrBackendConfig(rtde_port=p["rtde"], script_port=p["script"],
                                                      gripper_port=p["gripper"], speed_scale=1.0))
        camera = CAMERAS.create("file", CAMERAS.config("file", path=DATA), robot_state=robot.state)
        assert isinstance(camera, WristCamera)
        orch = Orchestrator(robot, camera, make_router("rules"))
        with robot, camera:
            report = orch.run(COMMAND)
    assert report.status == "succeeded", report.failure
    assert [s.primitive for s in report.steps] == ["button_press", "home"]
    # The red button's cap went down (the planned press is 7.4 mm below the cap the recorded frame
    # shows; its depth PNG is in whole mm, the simulator counts a press past 5.6 mm of its 8 mm stroke).
    assert depth_m["red_button"] > 0.004 and depth_m["blue_button"] < 0.001, depth_m
    assert np.abs(world.arm_q() - DEFAULT_ROBOT.named_pose("home")).max() < 0.01
    first = orch.artifacts.first
    assert first is not None and np.allclose(first.observation.joint_positions, OBSERVE, atol=0.01)
    world.close()


def test_cli_camera_options_and_their_errors(tmp_path: Path) -> None:
    def run(*args: str) -> str:
        r = CliRunner().invoke(app, ["run", COMMAND, *args])
        assert r.exit_code != 0
        return str(r.exception or "") + r.output

    assert "needs --backend ur" in run("--camera", "file", "--camera-path", str(DATA))
    assert "needs --camera-path" in run("--backend", "ur", "--camera", "file", "--dry-run")
    assert "option of --camera file" in run("--backend", "ur", "--camera-path", str(DATA), "--dry-run")
    assert "needs --hand-eye" in run("--backend", "ur", "--camera", "realsense", "--dry-run")
    assert "cameras: " in run("--backend", "ur", "--camera", "kinect")
    assert "uses neither" in run("--backend", "ur", "--host", "192.0.2.1", "--camera", "file", "--camera-path",
                                 str(DATA), "--scene", "open_world", "--dry-run")
    assert "runs only with --dry-run or --confirm" in run("--backend", "ur", "--host", "192.0.2.1", "--camera", "file",
                                                          "--camera-path", str(DATA))


def test_a_controller_without_a_scene_dry_run_with_recorded_frames(tmp_path: Path) -> None:
    """What `semkin run --backend ur --host ADDR --camera file --dry-run` does: no scene file is read
    (the controller here is a loopback one the test starts, as a real one would be there)."""
    from semkin.cli import _run_on_ur

    he = tmp_path / "hand_eye.json"
    he.write_text(json.dumps(read_hand_eye(default_hand_eye()).model_dump()))
    world = SimWorld(load_scene(scene_path("open_world")))
    with LoopbackController(world) as ctrl:
        p = ctrl.ports
        cfg = UrBackendConfig(rtde_port=p["rtde"], script_port=p["script"], gripper_port=p["gripper"], dry_run=True)
        cam = CAMERAS.config("file", path=DATA, hand_eye=he)

        class _Pause:
            def stop(self) -> None: ...

            def start(self) -> None: ...

        report = _run_on_ur(None, COMMAND, make_router("rules"), tmp_path / "out", cfg, loopback=False, confirm=False,
                            on_phase=lambda _: None, pause=_Pause(), camera=("file", cam))
        assert ctrl.program is None  # nothing was uploaded
    assert report.status == "succeeded" and report.scene is None
    backend = json.loads((tmp_path / "out" / "backend.json").read_text())
    assert backend["camera"] == "file" and backend["camera_config"]["hand_eye"] == str(he)
    assert any("push down: servoJ x" in c for c in backend["commands"])
    assert np.abs(world.arm_q() - OBSERVE).max() > 0.1  # nothing moved: the arm is still at home
    world.close()
