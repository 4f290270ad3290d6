"""The robot description (UR5e + Hand-E-like gripper + wrist camera), shared by motion and sim."""

from semkin.robot.description import DEFAULT_ROBOT, CameraSpec, GripperSpec, MjcfParts, RobotDescription
from semkin.robot.kinematics import JOINT_NAMES, fk

__all__ = ["DEFAULT_ROBOT", "RobotDescription", "CameraSpec", "GripperSpec", "MjcfParts", "JOINT_NAMES", "fk"]
