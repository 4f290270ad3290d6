import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from semkin.core.observation import CameraInfo
from semkin.core.se3 import SE3
from semkin.perception.camera import PinholeCamera

K = np.array([[625.2, 0, 320.0], [0, 625.2, 240.0], [0, 0, 1.0]])

angles = st.floats(-np.pi, np.pi, allow_nan=False)
pose = st.builds(lambda x, y, z, r, p, w: SE3.from_rpy([x, y, z], r, p, w),
                 st.floats(-1, 1), st.floats(-1, 1), st.floats(0, 2), angles, angles, angles)


@settings(max_examples=200, deadline=None)
@given(u=st.floats(0, 639.99), v=st.floats(0, 479.99), depth=st.floats(0.05, 5.0), world_T_camera=pose,
       offset=st.sampled_from([0.0, 0.5]))
def test_back_projection_round_trip(u, v, depth, world_T_camera, offset):
    cam = PinholeCamera(CameraInfo(640, 480, K), world_T_camera, offset)
    p = cam.back_project(u, v, depth)
    uv, z = cam.project(p)
    # project() uses the OpenCV convention: pixel centres at integers.
    assert np.allclose(uv, [u, v], atol=1e-6)
    assert np.isclose(z, depth, rtol=1e-9)


@settings(max_examples=100, deadline=None)
@given(u=st.integers(0, 639), v=st.integers(0, 479), depth=st.floats(0.1, 3.0), world_T_camera=pose)
def test_ray_meets_the_plane_through_its_point(u, v, depth, world_T_camera):
    cam = PinholeCamera(CameraInfo(640, 480, K), world_T_camera)
    p = cam.back_project(u, v, depth)
    n = np.array([0.0, 0.0, 1.0])
    q = cam.intersect_plane(u, v, n, float(p @ n))
    assert np.allclose(q, p, atol=1e-6) or abs(cam.rays_camera(u, v)[2]) < 1e-9
