import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.core import SE3, FrameTree
from semkin.core.errors import FrameError
from semkin.core.se3 import exp_so3, log_so3, matrix_to_quat, quat_to_matrix

vec3 = st.lists(st.floats(-3, 3, allow_nan=False), min_size=3, max_size=3)


def pose(rv, t) -> SE3:  # noqa: ANN001
    return SE3(exp_so3(rv), t)


@settings(max_examples=60, deadline=None)
@given(vec3, vec3, vec3, vec3)
def test_group_axioms(rv1, t1, rv2, t2) -> None:
    a, b = pose(rv1, t1), pose(rv2, t2)
    ident = a @ a.inverse()
    assert np.allclose(ident.R, np.eye(3), atol=1e-9) and np.allclose(ident.t, 0, atol=1e-9)
    p = np.array([0.1, -0.2, 0.3])
    assert np.allclose((a @ b).apply(p), a.apply(b.apply(p)))
    assert np.allclose((a @ b).inverse().matrix(), (b.inverse() @ a.inverse()).matrix(), atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(vec3)
def test_quaternion_and_log_round_trip(rv) -> None:
    R = exp_so3(rv)
    assert np.allclose(quat_to_matrix(matrix_to_quat(R)), R, atol=1e-9)
    assert np.allclose(exp_so3(log_so3(R)), R, atol=1e-6)


def test_pose_is_immutable() -> None:
    p = SE3.identity()
    with pytest.raises(ValueError):
        p.t[0] = 1.0


def test_frame_tree_lookup_and_errors() -> None:
    tree = FrameTree()
    tree.set("camera", "world", SE3.from_xyz_yaw(0.5, 0, 0.6, 0.3))
    tree.set("mark_1", "camera", SE3.from_translation([0, 0, 0.5]))
    expected = tree.root_T("camera") @ SE3.from_translation([0, 0, 0.5])
    assert np.allclose(tree.lookup("world", "mark_1").matrix(), expected.matrix())
    assert np.allclose(tree.lookup("mark_1", "mark_1").matrix(), np.eye(4))
    with pytest.raises(FrameError, match="known frames: 'world', 'camera', 'mark_1'"):
        tree.lookup("world", "mark_2")
    with pytest.raises(FrameError, match="cycle"):
        tree.set("camera", "mark_1", SE3.identity())
