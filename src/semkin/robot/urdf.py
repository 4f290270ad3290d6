"""The robot description as URDF: the arm (ROS's UR joint and frame names) and the gripper.

Written from the same DH parameters, limits and geometry as the MJCF, so its forward kinematics
is ours (tested against an independent URDF library). Tree::

    world -> base_link (180 deg about z) -> base
                       -> shoulder_link -> ... -> wrist_3_link -> flange -> tool0
                                                                   tool0 -> tcp, camera_color_optical_frame,
                                                                            gripper_base -> finger_left, finger_right

``world`` is the DH base frame (semkin's world), so ``world`` and ``base`` coincide. The link frames
``shoulder_link`` .. ``wrist_3_link`` are DH frames 0..5 (each joint turns about its link's z), not
ur_description's mesh frames. Geometry: primitives only (a capsule becomes a cylinder and two
spheres), as visual and collision; inertials from the MJCF.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

import numpy as np
from numpy.typing import NDArray

from semkin.core.se3 import SE3
from semkin.robot.description import (
    _LINK_GEOMS,
    _LINK_MASSES,
    DEFAULT_ROBOT,
    LINK_NAMES,
    RobotDescription,
    _com,
    _inertia,
)
from semkin.robot.kinematics import DH_A, DH_ALPHA, DH_D

#: Link velocity/effort figures written into the URDF's joint limits (effort from the MJCF actuators, N m).
_EFFORT_NM = (150.0, 150.0, 150.0, 28.0, 28.0, 28.0)


def _n(v: float) -> str:
    """Shortest text that reads back as the same double (angles like pi/2 stay exact)."""
    x = float(v)
    if abs(x) < 1e-15:
        return "0"
    return repr(x)


def _v(xs: tuple[float, ...] | NDArray[np.float64] | list[float]) -> str:
    return " ".join(_n(x) for x in xs)


def _rpy(R: NDArray[np.float64]) -> tuple[float, float, float]:
    """URDF's fixed-axis roll, pitch, yaw of ``R`` (``R = Rz(yaw) Ry(pitch) Rx(roll)``)."""
    pitch = float(np.arcsin(np.clip(-R[2, 0], -1.0, 1.0)))
    if abs(np.cos(pitch)) > 1e-9:
        roll = float(np.arctan2(R[2, 1], R[2, 2]))
        yaw = float(np.arctan2(R[1, 0], R[0, 0]))
    else:  # gimbal lock: put it all in yaw
        roll = 0.0
        yaw = float(np.arctan2(-R[0, 1], R[1, 1]))
    return roll, pitch, yaw


def _origin(T: SE3) -> str:
    return f'<origin xyz="{_v(T.t)}" rpy="{_v(_rpy(T.R))}"/>'


def _z_to(direction: NDArray[np.float64]) -> NDArray[np.float64]:
    """A rotation taking +z to ``direction`` (unit)."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ direction)
    axis = np.cross(z, direction)
    s = float(np.linalg.norm(axis))
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / s
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * K + (1 - c) * K @ K


def _shape(T: SE3, geometry: str, rgba: str | None = None) -> str:
    mat = f'<material name="rgba {rgba}"><color rgba="{rgba}"/></material>' if rgba else ""
    body = f"{_origin(T)}<geometry>{geometry}</geometry>"
    return f"<visual>{body}{mat}</visual><collision>{body}</collision>"


def _link_shapes(link: str, rgba: str) -> list[str]:
    out = []
    for kind, v, r in _LINK_GEOMS[link]:
        if kind == "capsule":
            a, b = np.array(v[:3]), np.array(v[3:])
            d = b - a
            length = float(np.linalg.norm(d))
            out.append(_shape(SE3(_z_to(d / length), (a + b) / 2), f'<cylinder radius="{_n(r)}" length="{_n(length)}"/>', rgba))
            out += [_shape(SE3.from_translation(p), f'<sphere radius="{_n(r)}"/>', rgba) for p in (a, b)]
        else:
            x, y, z0, z1 = v
            out.append(_shape(SE3.from_translation([x, y, (z0 + z1) / 2]),
                              f'<cylinder radius="{_n(r)}" length="{_n(z1 - z0)}"/>', rgba))
    return out


def _link(name: str, shapes: list[str] | None = None, mass: float | None = None,
          com: tuple[float, ...] = (0.0, 0.0, 0.0), inertia: tuple[float, ...] = (0.0, 0.0, 0.0)) -> str:
    inertial = ""
    if mass is not None:
        ixx, iyy, izz = inertia
        inertial = (f'<inertial><origin xyz="{_v(com)}" rpy="0 0 0"/><mass value="{_n(mass)}"/>'
                    f'<inertia ixx="{_n(ixx)}" ixy="0" ixz="0" iyy="{_n(iyy)}" iyz="0" izz="{_n(izz)}"/></inertial>')
    return f'  <link name={quoteattr(name)}>{inertial}{"".join(shapes or [])}</link>'


def _fixed(name: str, parent: str, child: str, T: SE3) -> str:
    return (f'  <joint name={quoteattr(name)} type="fixed"><parent link="{parent}"/><child link="{child}"/>'
            f"{_origin(T)}</joint>")


def robot_urdf(robot: RobotDescription = DEFAULT_ROBOT) -> str:
    """The URDF (a string) of ``robot``: arm, gripper (two prismatic fingers), tcp and camera frames."""
    links = [_link("world"), _link("base_link", [_shape(SE3.from_translation([0, 0, 0.04]),
                                                          '<cylinder radius="0.075" length="0.08"/>', "0.3 0.3 0.32 1")]),
             _link("base")]
    joints = [_fixed("world_joint", "world", "base_link", robot.base_T_base_link),
              _fixed("base_link-base_fixed_joint", "base_link", "base", robot.base_T_base_link.inverse())]
    rgba = ("0.45 0.6 0.75 1", "0.8 0.8 0.82 1", "0.8 0.8 0.82 1", "0.45 0.6 0.75 1", "0.45 0.6 0.75 1", "0.3 0.3 0.32 1")
    parent, parent_T = "base_link", robot.base_T_base_link.inverse()
    for i, link in enumerate(LINK_NAMES):
        links.append(_link(link, _link_shapes(link, rgba[i]), _LINK_MASSES[i], _com(link), _inertia(link, _LINK_MASSES[i])))
        joints.append(
            f'  <joint name="{robot.joint_names[i]}" type="revolute"><parent link="{parent}"/><child link="{link}"/>'
            f'{_origin(parent_T)}<axis xyz="0 0 1"/>'
            f'<limit lower="{_n(robot.lower_rad[i])}" upper="{_n(robot.upper_rad[i])}" '
            f'velocity="{_n(robot.max_velocity_rps[i])}" effort="{_n(_EFFORT_NM[i])}"/></joint>')
        parent = link
        ca, sa = np.cos(DH_ALPHA[i]), np.sin(DH_ALPHA[i])
        parent_T = SE3(np.array([[1.0, 0, 0], [0, ca, -sa], [0, sa, ca]]), np.array([DH_A[i], 0.0, DH_D[i]]))
    # parent_T is now wrist_3_link -> DH frame 6 = tool0.
    tool0_T_flange = robot.tool0_T_flange
    g = robot.gripper
    half = g.max_opening_m / 2
    palm = g.palm_length_m
    fl = g.finger_length_m
    links += [_link("flange"), _link("tool0"), _link("tcp"), _link("camera_color_optical_frame"),
              _link("gripper_base", [
                  _shape(SE3.from_translation([0, 0, 0.006]), '<cylinder radius="0.04" length="0.012"/>', "0.2 0.2 0.2 1"),
                  _shape(SE3.from_translation([0, 0, 0.012 + (palm - 0.012) / 2]),
                         f'<box size="0.07 0.09 {_n(palm - 0.012)}"/>', "0.25 0.25 0.27 1"),
                  _shape(SE3.from_translation([robot.camera_offset_m[0], 0, 0.02]), '<box size="0.025 0.09 0.025"/>',
                         "0.15 0.15 0.15 1")], 0.9, (0.0, 0.0, 0.05), (0.002, 0.002, 0.001))]
    joints += [_fixed("wrist_3-flange", "wrist_3_link", "flange", parent_T @ tool0_T_flange),
               _fixed("flange-tool0", "flange", "tool0", tool0_T_flange.inverse()),
               _fixed("tool0-tcp", "tool0", "tcp", robot.tool0_T_tcp),
               _fixed("tool0-camera", "tool0", "camera_color_optical_frame", robot.tool0_T_camera),
               _fixed("tool0-gripper_base", "tool0", "gripper_base", SE3.identity())]
    for side, sign in (("left", 1), ("right", -1)):
        links.append(_link(f"finger_{side}", [_shape(SE3.from_translation([0, sign * 0.006, fl / 2]),
                                                     f'<box size="0.022 0.012 {_n(fl)}"/>', "0.12 0.12 0.12 1")],
                           0.08, (0.0, sign * 0.006, fl / 2), (2e-5, 2e-5, 1e-5)))
        joints.append(
            f'  <joint name="finger_{side}_joint" type="prismatic"><parent link="gripper_base"/>'
            f'<child link="finger_{side}"/><origin xyz="0 0 {_n(palm)}" rpy="0 0 0"/><axis xyz="0 {sign} 0"/>'
            f'<limit lower="0" upper="{_n(half)}" velocity="{_n(g.speed_mps / 2)}" effort="{_n(g.max_force_n)}"/></joint>')
    body = "\n".join(links + joints)
    return (f'<?xml version="1.0"?>\n<!-- semkin {robot.name}: generated by `semkin robot urdf`; frames as in '
            f"ur_description (base, base_link, flange, tool0); link frames are DH frames -->\n"
            f'<robot name="{robot.name}">\n{body}\n</robot>\n')
