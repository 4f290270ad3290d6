"""The robot description: UR5e arm + Hand-E-like gripper + wrist RGB-D camera, as MJCF parts.

Like a ROS ``robot_description``, it is shared by the planner (``semkin.motion``) and the
simulator (``semkin.sim``); neither sees the other's world. The MJCF is generated from the DH
parameters, so forward kinematics of the model equals the DH model exactly.

Frames, named as in ROS's UR description (``ur_description``):

* ``base``: the DH base frame (= the UR controller's base, = ``world`` in the embedded workcell);
* ``base_link``: the root link, turned 180 deg about z from ``base`` (``base_T_base_link``);
* ``flange``: the flange, x out of it (the ROS-Industrial convention), y = tool0's x;
* ``tool0``: DH frame 6, z out of the flange (what the controller reports with no tcp offset);
* ``tcp`` (between the fingertips, 10 mm inside them) and ``camera_color_optical_frame``
  (z forward, x right, y down; here parallel to tool0): semkin's own.

Where they differ from ``ur_description``: the arm's link frames (``shoulder_link`` ..
``wrist_3_link``) are the DH frames 0..5, each turning about its own z, not ur_description's link
frames (its meshes' frames). The joint names and ``base``, ``base_link``, ``flange`` and ``tool0``
agree with it. ``semkin robot urdf`` writes this description as URDF.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from semkin.core.errors import ConfigError, choices
from semkin.core.se3 import SE3, matrix_to_quat, rot_z
from semkin.robot.kinematics import DH_A, DH_ALPHA, DH_D, JOINT_NAMES

#: Link bodies of the arm in MJCF, base to flange.
LINK_NAMES = ("shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link")

#: Collision geometry per link, in the link body's frame (= DH frame i-1, rotating about its z).
#: (type, from/pos, to/size, radius) -- capsules "fromto" and cylinders along z; metres.
_LINK_GEOMS: dict[str, list[tuple[str, tuple[float, ...], float]]] = {
    "shoulder_link": [("cylinder_z", (0.0, 0.0, 0.07, 0.165), 0.062)],
    "upper_arm_link": [
        ("cylinder_z", (0.0, 0.0, -0.06, 0.19), 0.062),
        ("capsule", (-0.05, 0.0, 0.138, -0.38, 0.0, 0.138), 0.054),
        ("cylinder_z", (-0.425, 0.0, 0.02, 0.19), 0.05),
    ],
    "forearm_link": [
        ("capsule", (-0.04, 0.0, 0.01, -0.36, 0.0, 0.01), 0.04),
    ],
    "wrist_1_link": [("cylinder_z", (0.0, 0.0, -0.045, 0.175), 0.042)],
    "wrist_2_link": [("cylinder_z", (0.0, 0.0, 0.045, 0.14), 0.042)],
    "wrist_3_link": [("cylinder_z", (0.0, 0.0, -0.045, 0.0996), 0.042)],
}

_LINK_MASSES = (3.761, 8.058, 2.846, 1.37, 1.3, 0.365)
_LINK_RGBA = ("0.45 0.6 0.75 1", "0.8 0.8 0.82 1", "0.8 0.8 0.82 1", "0.45 0.6 0.75 1", "0.45 0.6 0.75 1", "0.3 0.3 0.32 1")


@dataclass(frozen=True)
class CameraSpec:
    """A pinhole RGB-D camera. ``fovy_deg`` is the vertical field of view; pixels are square."""

    name: str = "wrist_camera"
    width: int = 640
    height: int = 480
    fovy_deg: float = 42.0
    near_m: float = 0.05
    far_m: float = 3.0

    @property
    def fx(self) -> float:
        return self.height / 2 / np.tan(np.radians(self.fovy_deg) / 2)

    @property
    def fovx_deg(self) -> float:
        return float(np.degrees(2 * np.arctan(self.width / 2 / self.fx)))

    def K(self) -> NDArray[np.float64]:
        """3x3 intrinsics: principal point at the image centre, fx = fy."""
        f = self.fx
        return np.array([[f, 0, self.width / 2], [0, f, self.height / 2], [0, 0, 1.0]])


@dataclass(frozen=True)
class GripperSpec:
    """A Hand-E-like parallel gripper: two prismatic fingers, symmetric."""

    max_opening_m: float = 0.050
    max_force_n: float = 130.0
    speed_mps: float = 0.150
    finger_length_m: float = 0.045
    palm_length_m: float = 0.100
    #: tool0 -> tcp along z: palm + finger length - 10 mm.
    tcp_offset_m: float = 0.135
    #: Clearance kept on each side of a grasped object when the fingers approach or let go (m).
    side_clearance_m: float = 0.002

    @property
    def usable_opening_m(self) -> float:
        """The widest object the gripper takes: the full opening less the clearance on both sides (m)."""
        return self.max_opening_m - 2 * self.side_clearance_m


@dataclass(frozen=True)
class MjcfParts:
    """MJCF fragments to be placed in a model's sections by whoever composes the world."""

    default: str
    worldbody: str
    actuator: str
    contact: str


@dataclass(frozen=True)
class RobotDescription:
    """Kinematic parameters, limits, named poses and MJCF of the embedded UR5e workcell robot."""

    name: str = "ur5e_hande"
    joint_names: tuple[str, ...] = JOINT_NAMES
    lower_rad: tuple[float, ...] = (-2 * np.pi, -2 * np.pi, -np.pi, -2 * np.pi, -2 * np.pi, -2 * np.pi)
    upper_rad: tuple[float, ...] = (2 * np.pi, 2 * np.pi, np.pi, 2 * np.pi, 2 * np.pi, 2 * np.pi)
    max_velocity_rps: tuple[float, ...] = (np.pi,) * 6
    #: Not a vendor figure: a conservative acceleration limit for planning, rad/s^2.
    max_acceleration_rps2: tuple[float, ...] = (6.0,) * 6
    #: Named joint configurations (like an SRDF group_state). ``observe``: the wrist camera
    #: looks straight down at the workspace centre (0.48, 0, 0) from 0.62 m, image-up = +x.
    named_poses: dict[str, tuple[float, ...]] = field(
        default_factory=lambda: {
            "home": (2.7509, -1.9779, 1.9860, -1.5789, -1.5708, -0.3907),
            "observe": (3.0080, -1.5369, 1.0819, -1.1158, -1.5708, -0.1336),
        }
    )
    camera: CameraSpec = CameraSpec()
    gripper: GripperSpec = GripperSpec()
    #: tool0 -> camera optical frame (z forward = tool z, x right = tool x, y down = tool y).
    camera_offset_m: tuple[float, float, float] = (0.07, 0.0, 0.04)

    # --- frames -------------------------------------------------------------------------------
    @property
    def tool0_T_tcp(self) -> SE3:
        return SE3.from_translation([0.0, 0.0, self.gripper.tcp_offset_m])

    @property
    def base_T_base_link(self) -> SE3:
        """base -> base_link: 180 deg about z (ur_description's ``base_link-base_fixed_joint``)."""
        return SE3(rot_z(np.pi), np.zeros(3))

    @property
    def tool0_T_flange(self) -> SE3:
        """tool0 -> flange: flange x = tool0 z, flange y = tool0 x (ur_description's ``flange-tool0``)."""
        return SE3(np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]), np.zeros(3))

    @property
    def tool0_T_camera(self) -> SE3:
        """tool0 -> camera_color_optical_frame."""
        return SE3.from_translation(self.camera_offset_m)

    def named_pose(self, name: str) -> NDArray[np.float64]:
        if name not in self.named_poses:
            raise ConfigError(f"unknown named pose {name!r}; known: {choices(self.named_poses)}")
        return np.array(self.named_poses[name], dtype=float)

    @property
    def lower(self) -> NDArray[np.float64]:
        return np.array(self.lower_rad)

    @property
    def upper(self) -> NDArray[np.float64]:
        return np.array(self.upper_rad)

    # --- MJCF ---------------------------------------------------------------------------------
    def mjcf(self, with_actuators: bool = True, with_camera: bool = True) -> MjcfParts:
        """MJCF of the robot. Classes: ``robot`` (collision+visual), geom groups: 2 = robot."""
        g = self.gripper
        default = """
    <default class="robot">
      <geom group="2" contype="1" conaffinity="1" condim="3" friction="0.8 0.02 0.001"/>
      <joint armature="0.1" damping="1.0"/>
      <default class="finger">
        <geom friction="1.6 0.05 0.002" condim="4" solref="0.004 1" solimp="0.95 0.99 0.001"/>
        <joint armature="0.05" damping="5"/>
      </default>
    </default>"""
        body_xml = []

        def geoms(link: str, rgba: str) -> str:
            out: list[str] = []
            for kind, v, r in _LINK_GEOMS[link]:
                if kind == "capsule":
                    out.append(f'<geom name="{link}_c{len(out)}" type="capsule" fromto="{_f(v)}" size="{r}" rgba="{rgba}"/>')
                else:
                    x, y, z0, z1 = v
                    out.append(
                        f'<geom name="{link}_c{len(out)}" type="cylinder" pos="{_f((x, y, (z0 + z1) / 2))}" '
                        f'size="{r} {(z1 - z0) / 2:.4f}" rgba="{rgba}"/>'
                    )
            return "\n".join(out)

        # base_link: welded to the world, turned 180 deg about z from base (= world), as in ROS.
        body_xml.append(
            '<body name="base_link" quat="0 0 0 1" childclass="robot">'
            '<site name="base" quat="0 0 0 1" size="0.005" group="4"/>'
            '<geom name="base_link_c0" type="cylinder" pos="0 0 0.04" size="0.075 0.04" rgba="0.3 0.3 0.32 1"/>'
        )
        close = ["</body>"]
        parent_pos, parent_quat = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)
        for i, link in enumerate(LINK_NAMES):
            body_xml.append(
                f'<body name="{link}" pos="{_f(parent_pos)}" quat="{_f(parent_quat)}" gravcomp="1">'
                f'<joint name="{JOINT_NAMES[i]}" axis="0 0 1" range="{self.lower_rad[i]:.6f} {self.upper_rad[i]:.6f}" '
                f'actuatorgravcomp="true"/>'
                f'<inertial pos="{_f(_com(link))}" mass="{_LINK_MASSES[i]}" diaginertia="{_f(_inertia(link, _LINK_MASSES[i]))}"/>'
                + geoms(link, _LINK_RGBA[i])
            )
            close.append("</body>")
            parent_pos = (DH_A[i], 0.0, DH_D[i])
            parent_quat = (np.cos(DH_ALPHA[i] / 2), np.sin(DH_ALPHA[i] / 2), 0.0, 0.0)
        # tool0 and the gripper hang off wrist_3_link at DH frame 6.
        half_open = g.max_opening_m / 2
        cam = ""
        if with_camera:
            c = self.camera
            cam = (
                f'<camera name="{c.name}" pos="{_f(self.camera_offset_m)}" quat="0 1 0 0" fovy="{c.fovy_deg}" '
                f'resolution="{c.width} {c.height}"/>'
                f'<site name="camera_color_optical_frame" pos="{_f(self.camera_offset_m)}" size="0.005" group="4"/>'
                f'<geom name="camera_housing" type="box" pos="{self.camera_offset_m[0]:.4f} 0 0.02" size="0.0125 0.045 0.0125" '
                'rgba="0.15 0.15 0.15 1"/>'
            )
        fl = g.finger_length_m
        palm = g.palm_length_m
        body_xml.append(
            f'<body name="tool0" pos="0 0 {DH_D[5]:.4f}" gravcomp="1">'
            '<site name="tool0" size="0.005" group="4"/>'
            f'<site name="flange" quat="{_f(matrix_to_quat(self.tool0_T_flange.R))}" size="0.005" group="4"/>'
            f'<inertial pos="0 0 0.05" mass="0.9" diaginertia="0.002 0.002 0.001"/>'
            f'<geom name="gripper_coupling" type="cylinder" pos="0 0 0.006" size="0.04 0.006" rgba="0.2 0.2 0.2 1"/>'
            f'<geom name="gripper_palm" type="box" pos="0 0 {0.012 + (palm - 0.012) / 2:.4f}" '
            f'size="0.035 0.045 {(palm - 0.012) / 2:.4f}" rgba="0.25 0.25 0.27 1"/>'
            f'<site name="tcp" pos="0 0 {g.tcp_offset_m:.4f}" size="0.004" group="4" rgba="1 0 0 1"/>'
            + cam
            + "".join(
                f'<body name="finger_{side}" pos="0 0 {palm:.4f}" gravcomp="1">'
                f'<joint name="finger_{side}_joint" class="finger" type="slide" axis="0 {sign} 0" range="0 {half_open:.4f}"/>'
                f'<inertial pos="0 {sign * 0.006} {fl / 2:.4f}" mass="0.08" diaginertia="2e-5 2e-5 1e-5"/>'
                f'<geom name="finger_{side}" class="finger" type="box" pos="0 {sign * 0.006:.4f} {fl / 2:.4f}" '
                f'size="0.011 0.006 {fl / 2:.4f}" rgba="0.12 0.12 0.12 1"/>'
                "</body>"
                for side, sign in (("left", 1), ("right", -1))
            )
            + "</body>"
        )
        worldbody = "\n".join(body_xml) + "".join(close)
        actuator = ""
        if with_actuators:
            lines = []
            for i, j in enumerate(JOINT_NAMES):
                kp, kv, f = (4000, 400, 150) if i < 3 else (800, 60, 28)
                lines.append(
                    f'<position name="{j}" joint="{j}" kp="{kp}" kv="{kv}" forcerange="-{f} {f}" '
                    f'ctrlrange="{self.lower_rad[i]:.6f} {self.upper_rad[i]:.6f}"/>'
                )
            for side in ("left", "right"):
                lines.append(
                    f'<position name="finger_{side}" joint="finger_{side}_joint" kp="8000" kv="40" '
                    f'forcerange="-{g.max_force_n} {g.max_force_n}" ctrlrange="0 {half_open:.4f}"/>'
                )
            actuator = "\n".join(lines)
        # Bodies welded to the world chain are not covered by MuJoCo's parent/child filter, and
        # the wrist links touch each other at every configuration in this simple geometry.
        pairs = [
            ("base_link", "shoulder_link"),
            ("base_link", "upper_arm_link"),
            ("shoulder_link", "forearm_link"),
            ("upper_arm_link", "wrist_1_link"),
            ("forearm_link", "wrist_2_link"),
            ("wrist_1_link", "wrist_3_link"),
            ("wrist_2_link", "tool0"),
            ("wrist_1_link", "tool0"),
            ("tool0", "finger_left"),
            ("tool0", "finger_right"),
            ("finger_left", "finger_right"),
            ("wrist_3_link", "finger_left"),
            ("wrist_3_link", "finger_right"),
        ]
        contact = "\n".join(f'<exclude body1="{a}" body2="{b}"/>' for a, b in pairs)
        return MjcfParts(default=default, worldbody=worldbody, actuator=actuator, contact=contact)


def _f(v: tuple[float, ...] | NDArray[np.float64]) -> str:
    return " ".join(f"{float(x):.6g}" for x in v)


def _com(link: str) -> tuple[float, float, float]:
    kind, v, _ = _LINK_GEOMS[link][min(1, len(_LINK_GEOMS[link]) - 1)]
    if kind == "capsule":
        return ((v[0] + v[3]) / 2, (v[1] + v[4]) / 2, (v[2] + v[5]) / 2)
    return (v[0], v[1], (v[2] + v[3]) / 2)


def _inertia(link: str, mass: float) -> tuple[float, float, float]:
    # A rough solid-rod inertia: adequate for a position-controlled, gravity-compensated arm.
    r = 0.05
    length = {"upper_arm_link": 0.425, "forearm_link": 0.392}.get(link, 0.12)
    return (mass * (3 * r * r + length * length) / 12, mass * (3 * r * r + length * length) / 12, mass * r * r / 2)


DEFAULT_ROBOT = RobotDescription()
