"""UR5e kinematics from the vendor's standard DH parameters.

Frame i is reached from frame i-1 by ``Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``. Frame 0 is
``base`` (= ``world`` in the embedded workcell; ROS's ``base_link`` is turned 180 deg about z from
it), frame 6 is ``tool0`` (z out of the flange).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from semkin.core.se3 import SE3

#: Vendor DH parameters of the UR5e (metres, radians).
DH_D = np.array([0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996])
DH_A = np.array([0.0, -0.425, -0.3922, 0.0, 0.0, 0.0])
DH_ALPHA = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])

JOINT_NAMES = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)


def dh_transform(q: float, d: float, a: float, alpha: float) -> NDArray[np.float64]:
    """4x4 ``Rz(q) Tz(d) Tx(a) Rx(alpha)``."""
    cq, sq, ca, sa = np.cos(q), np.sin(q), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [cq, -sq * ca, sq * sa, a * cq],
            [sq, cq * ca, -cq * sa, a * sq],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def fk_all(q: ArrayLike) -> list[NDArray[np.float64]]:
    """base_T_frame_i for i = 0..6 as 4x4 matrices."""
    qa = np.asarray(q, dtype=float).reshape(6)
    T = np.eye(4)
    out = [T]
    for i in range(6):
        T = T @ dh_transform(qa[i], DH_D[i], DH_A[i], DH_ALPHA[i])
        out.append(T)
    return out


def fk(q: ArrayLike) -> SE3:
    """base_T_tool0 for joint positions ``q`` (6,)."""
    return SE3.from_matrix(fk_all(q)[-1])
