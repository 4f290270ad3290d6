"""The MJCF robot agrees with the vendor DH model; named poses mean what they say."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.robot import DEFAULT_ROBOT, fk
from semkin.robot.kinematics import DH_A, DH_ALPHA, DH_D, dh_transform

joint = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)


def robot_model() -> tuple[mujoco.MjModel, mujoco.MjData]:
    p = DEFAULT_ROBOT.mjcf()
    xml = f"""<mujoco><compiler angle="radian" autolimits="true"/><default>{p.default}</default>
    <worldbody>{p.worldbody}</worldbody><actuator>{p.actuator}</actuator><contact>{p.contact}</contact></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    return m, mujoco.MjData(m)


MODEL, DATA = robot_model()
TOOL0 = MODEL.site("tool0").id


@settings(max_examples=200, deadline=None)
@given(st.lists(joint, min_size=6, max_size=6))
def test_mjcf_fk_matches_dh_to_a_tenth_of_a_millimetre(q) -> None:
    DATA.qpos[:6] = q
    mujoco.mj_kinematics(MODEL, DATA)
    # Independent DH product, written out here rather than reusing fk().
    T = np.eye(4)
    for i in range(6):
        T = T @ dh_transform(q[i], DH_D[i], DH_A[i], DH_ALPHA[i])
    assert np.abs(DATA.site_xpos[TOOL0] - T[:3, 3]).max() < 1e-4
    assert np.abs(DATA.site_xmat[TOOL0].reshape(3, 3) - T[:3, :3]).max() < 1e-6
    assert np.allclose(fk(q).matrix(), T)


def test_limits_and_speed() -> None:
    r = DEFAULT_ROBOT
    assert np.allclose(r.upper, [2 * np.pi] * 2 + [np.pi] + [2 * np.pi] * 3)
    assert np.allclose(r.lower, -r.upper)
    assert np.allclose(r.max_velocity_rps, np.pi)
    for i, j in enumerate(r.joint_names):
        assert np.allclose(MODEL.jnt_range[MODEL.joint(j).id], [r.lower[i], r.upper[i]])


def test_observe_pose_looks_straight_down_with_image_up_along_x() -> None:
    r = DEFAULT_ROBOT
    world_T_cam = fk(r.named_pose("observe")) @ r.tool0_T_camera
    z_forward, y_down = world_T_cam.R[:, 2], world_T_cam.R[:, 1]
    assert np.dot(z_forward, [0, 0, -1]) > 0.999  # looks down
    assert np.dot(-y_down, [1, 0, 0]) > 0.999  # image-up = world +x
    assert 0.55 < world_T_cam.t[2] < 0.7 and abs(world_T_cam.t[1]) < 0.01


def test_named_poses_are_collision_free() -> None:
    for name in ("home", "observe"):
        DATA.qpos[:6] = DEFAULT_ROBOT.named_pose(name)
        DATA.qpos[6:] = 0.02
        mujoco.mj_forward(MODEL, DATA)
        assert DATA.ncon == 0, name


def test_camera_intrinsics_are_d435_like() -> None:
    c = DEFAULT_ROBOT.camera
    assert (c.width, c.height) == (640, 480)
    assert abs(c.fovy_deg - 42) < 1 and 50 < c.fovx_deg < 70
