"""`semkin robot urdf`: an independent URDF library (yourdfpy) computes our forward kinematics."""

from __future__ import annotations

import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from semkin.cli import app
from semkin.core.se3 import rot_x, rot_z
from semkin.robot import DEFAULT_ROBOT, fk
from semkin.robot.urdf import robot_urdf

yourdfpy = pytest.importorskip("yourdfpy")
R = DEFAULT_ROBOT


@pytest.fixture(scope="module")
def urdf(tmp_path_factory: pytest.TempPathFactory):
    path = tmp_path_factory.mktemp("urdf") / "robot.urdf"
    r = CliRunner().invoke(app, ["robot", "urdf", "--out", str(path)])
    assert r.exit_code == 0, r.output
    u = yourdfpy.URDF.load(str(path), load_meshes=False, build_collision_scene_graph=False)
    assert u.validate()
    return u


def _T(u, frame: str, q, opening_m: float = 0.0) -> np.ndarray:
    cfg = {j: 0.0 for j in u.actuated_joint_names}
    cfg.update(dict(zip(R.joint_names, q, strict=True)))
    cfg.update({"finger_left_joint": opening_m / 2, "finger_right_joint": opening_m / 2})
    u.update_cfg([cfg[j] for j in u.actuated_joint_names])
    return u.get_transform(frame_to=frame, frame_from="world")


def test_urdf_names_follow_ur_description(urdf) -> None:
    assert set(urdf.actuated_joint_names) == {*R.joint_names, "finger_left_joint", "finger_right_joint"}
    for name in ("world", "base_link", "base", "flange", "tool0", "tcp", "camera_color_optical_frame"):
        assert name in urdf.link_map
    assert urdf.base_link == "world"
    for i, j in enumerate(R.joint_names):
        lim = urdf.joint_map[j].limit
        assert np.isclose(lim.lower, R.lower[i]) and np.isclose(lim.upper, R.upper[i])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False), min_size=6, max_size=6))
def test_urdf_forward_kinematics_is_ours(urdf, q) -> None:
    T = fk(q)
    assert np.allclose(_T(urdf, "tool0", q), T.matrix(), atol=1e-9)
    assert np.allclose(_T(urdf, "tcp", q), (T @ R.tool0_T_tcp).matrix(), atol=1e-9)
    assert np.allclose(_T(urdf, "camera_color_optical_frame", q), (T @ R.tool0_T_camera).matrix(), atol=1e-9)
    assert np.allclose(_T(urdf, "flange", q), (T @ R.tool0_T_flange).matrix(), atol=1e-9)
    assert np.allclose(_T(urdf, "base", q), np.eye(4), atol=1e-12)


def test_frames_match_ur_description_conventions(urdf) -> None:
    q = np.zeros(6)
    # base_link is turned 180 deg about z from base (ur_description's base_link-base_fixed_joint).
    assert np.allclose(_T(urdf, "base_link", q)[:3, :3], rot_z(np.pi))
    # ur_description: flange -> tool0 is rpy (pi/2, 0, pi/2): tool0's z is the flange's x.
    flange_R_tool0 = rot_z(np.pi / 2) @ rot_x(np.pi / 2)
    assert np.allclose(R.tool0_T_flange.R, flange_R_tool0.T)
    # The MJCF carries the same frames as sites.
    p = R.mjcf()
    m = mujoco.MjModel.from_xml_string(f"""<mujoco><compiler angle="radian" autolimits="true"/>
        <default>{p.default}</default><worldbody>{p.worldbody}</worldbody></mujoco>""")
    d = mujoco.MjData(m)
    qs = np.array([0.3, -1.2, 1.1, -0.4, 0.7, 2.0])
    d.qpos[:6] = qs
    mujoco.mj_kinematics(m, d)
    for site, frame in (("base", "base"), ("tool0", "tool0"), ("flange", "flange")):
        T = _T(urdf, frame, qs)
        assert np.allclose(d.site(site).xpos, T[:3, 3], atol=1e-4), site
        assert np.allclose(d.site(site).xmat.reshape(3, 3), T[:3, :3], atol=1e-6), site
    assert np.allclose(d.body("base_link").xmat.reshape(3, 3), rot_z(np.pi), atol=1e-9)


def test_urdf_fingers_open_symmetrically(urdf) -> None:
    q = R.named_pose("home")
    tool0 = _T(urdf, "tool0", q)
    left = np.linalg.inv(tool0) @ _T(urdf, "finger_left", q, 0.04)
    right = np.linalg.inv(tool0) @ _T(urdf, "finger_right", q, 0.04)
    assert np.allclose(left[:3, 3], [0, 0.02, R.gripper.palm_length_m]) and np.allclose(right[:3, 3], [0, -0.02, R.gripper.palm_length_m])


def test_urdf_to_stdout_is_the_same_text(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["robot", "urdf"])
    assert r.exit_code == 0 and r.stdout == robot_urdf()
