"""Immutable rigid transforms. Quaternions are (w, x, y, z), as in MuJoCo and DESIGN.md.

Naming: a pose ``a_T_b`` maps coordinates in frame b to frame a, so
``world_T_mark = world_T_camera @ camera_T_mark``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def quat_to_matrix(q: ArrayLike) -> Array:
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quat(R: ArrayLike) -> Array:
    """Rotation matrix to a unit quaternion (w, x, y, z) with w >= 0."""
    m = np.asarray(R, dtype=float)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    qa = np.array(q)
    qa /= np.linalg.norm(qa)
    return -qa if qa[0] < 0 else qa


def rot_x(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def skew(v: ArrayLike) -> Array:
    x, y, z = np.asarray(v, dtype=float)
    return np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def exp_so3(w: ArrayLike) -> Array:
    """Rotation matrix of a rotation vector (axis * angle)."""
    w = np.asarray(w, dtype=float)
    th = float(np.linalg.norm(w))
    if th < 1e-12:
        return np.eye(3) + skew(w)
    K = skew(w / th)
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * K @ K


def log_so3(R: ArrayLike) -> Array:
    """Rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix."""
    m = np.asarray(R, dtype=float)
    c = np.clip((np.trace(m) - 1) / 2, -1.0, 1.0)
    th = float(np.arccos(c))
    if th < 1e-9:
        return np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2
    if np.pi - th < 1e-6:
        # Near pi: axis from the largest diagonal of (R + I) / 2.
        B = (m + np.eye(3)) / 2
        i = int(np.argmax(np.diag(B)))
        axis = B[:, i] / np.sqrt(B[i, i])
        return axis * th
    return th / (2 * np.sin(th)) * np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])


@dataclass(frozen=True, eq=False)
class SE3:
    """An immutable rigid transform: rotation matrix ``R`` (3x3) and translation ``t`` (3,), metres."""

    R: Array  # accepts anything array-like; stored as a read-only float array
    t: Array

    def __post_init__(self) -> None:
        R = np.array(self.R, dtype=float).reshape(3, 3)
        t = np.array(self.t, dtype=float).reshape(3)
        R.flags.writeable = False
        t.flags.writeable = False
        object.__setattr__(self, "R", R)
        object.__setattr__(self, "t", t)

    # --- constructors -------------------------------------------------------------------------
    @staticmethod
    def identity() -> SE3:
        return SE3(np.eye(3), np.zeros(3))

    @staticmethod
    def from_matrix(T: ArrayLike) -> SE3:
        m = np.asarray(T, dtype=float)
        return SE3(m[:3, :3], m[:3, 3])

    @staticmethod
    def from_quat(position: ArrayLike, quat_wxyz: ArrayLike) -> SE3:
        return SE3(quat_to_matrix(quat_wxyz), np.asarray(position, dtype=float))

    @staticmethod
    def from_translation(position: ArrayLike) -> SE3:
        return SE3(np.eye(3), np.asarray(position, dtype=float))

    @staticmethod
    def from_rpy(position: ArrayLike, roll: float, pitch: float, yaw: float) -> SE3:
        """Fixed-axis roll (x), pitch (y), yaw (z): R = Rz(yaw) Ry(pitch) Rx(roll), as in ROS."""
        return SE3(rot_z(yaw) @ rot_y(pitch) @ rot_x(roll), np.asarray(position, dtype=float))

    @staticmethod
    def from_xyz_yaw(x: float, y: float, z: float, yaw: float) -> SE3:
        return SE3(rot_z(yaw), np.array([x, y, z], dtype=float))

    # --- algebra -----------------------------------------------------------------------------
    def __matmul__(self, other: SE3) -> SE3:
        return SE3(self.R @ other.R, self.R @ other.t + self.t)

    def inverse(self) -> SE3:
        return SE3(self.R.T, -self.R.T @ self.t)

    def apply(self, points: ArrayLike) -> Array:
        """Transform points (3,) or (N, 3)."""
        p = np.asarray(points, dtype=float)
        return p @ self.R.T + self.t

    def rotate(self, vectors: ArrayLike) -> Array:
        return np.asarray(vectors, dtype=float) @ self.R.T

    # --- views -------------------------------------------------------------------------------
    @property
    def quat(self) -> Array:
        """(w, x, y, z), w >= 0."""
        return matrix_to_quat(self.R)

    def matrix(self) -> Array:
        T = np.eye(4)
        T[:3, :3] = self.R
        T[:3, 3] = self.t
        return T

    def distance(self, other: SE3) -> tuple[float, float]:
        """(translation distance in m, rotation angle in rad) between two poses."""
        dR = self.R.T @ other.R
        return float(np.linalg.norm(self.t - other.t)), float(np.linalg.norm(log_so3(dR)))

    def as_dict(self) -> dict[str, list[float]]:
        return {"position": [round(float(v), 6) + 0.0 for v in self.t], "quaternion": [round(float(v), 6) + 0.0 for v in self.quat]}

    def __repr__(self) -> str:
        p = ", ".join(f"{v:.4f}" for v in self.t)
        q = ", ".join(f"{v:.4f}" for v in self.quat)
        return f"SE3(position=[{p}], quat_wxyz=[{q}])"
