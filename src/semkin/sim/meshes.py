"""Irregular objects (scene kind ``mesh``): a visual triangle mesh generated with trimesh at build
time (nothing downloaded) and a collision model of hand-placed convex parts.

Every shape fills its ``size`` [x, y, z] (m) at yaw 0, its origin at the centre of its bottom face
(as every scene object). The collision model is a union of boxes, cylinders and capsules placed by
hand per shape (the honest stand-in for a convex decomposition: trimesh's needs an optional
native library). The visual mesh does not collide (``contype=0``); the convex parts are in geom
group 3, which the cameras do not render.

Shapes (``MESH_SHAPES``):

- ``mug``: an open cylinder (wall 4 mm, floor 5 mm) of diameter y with a C-shaped handle on +x;
- ``bottle``: a cylinder of diameter y, a cone shoulder and a neck (a third of the diameter);
- ``banana``: a curved tube lying on the table, bent in the x-y plane (x = chord, y = sag + thickness);
- ``l_block``: an L of two boxes (the long arm along x, the short arm along y at -x);
- ``ring``: a torus lying flat (outer diameter x = y, tube thickness z);
- ``screwdriver``: lying along x, a thick handle (40 % of x, diameter z) and a thin shaft.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

MESH_SHAPES = ("mug", "bottle", "banana", "l_block", "ring", "screwdriver")
#: Default size [x, y, z] per shape (m).
MESH_DEFAULT_SIZE: dict[str, tuple[float, float, float]] = {
    "mug": (0.105, 0.08, 0.095),
    "bottle": (0.06, 0.06, 0.16),
    "banana": (0.16, 0.06, 0.035),
    "l_block": (0.10, 0.07, 0.03),
    "ring": (0.08, 0.08, 0.016),
    "screwdriver": (0.18, 0.03, 0.03),
}


@dataclass(frozen=True)
class Part:
    """A convex collision part in the object frame: ``type`` box (half sizes), cylinder (radius,
    half length) or capsule (radius, half length), its axis along the part's z."""

    type: str
    pos: tuple[float, float, float]
    size: tuple[float, ...]
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)


def _quat_z_to(d: np.ndarray) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z) turning +z onto the unit vector ``d``."""
    d = d / np.linalg.norm(d)
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ d)
    if c < -0.999999:
        return (0.0, 1.0, 0.0, 0.0)
    axis = np.cross(z, d)
    w = math.sqrt((1 + c) / 2)
    s = 1 / (2 * w)
    return (w, float(axis[0] * s), float(axis[1] * s), float(axis[2] * s))


def _tf(pos: tuple[float, float, float], quat: tuple[float, float, float, float]) -> np.ndarray:
    import trimesh

    m = trimesh.transformations.quaternion_matrix(quat)
    m[:3, 3] = pos
    return np.asarray(m)


def _part_mesh(p: Part) -> Any:
    import trimesh

    if p.type == "box":
        m = trimesh.creation.box(extents=[2 * s for s in p.size])
    elif p.type == "cylinder":
        m = trimesh.creation.cylinder(radius=p.size[0], height=2 * p.size[1], sections=32)
    else:
        m = trimesh.creation.capsule(radius=p.size[0], height=2 * p.size[1], count=[16, 16])
    m.apply_transform(_tf(p.pos, p.quat))
    return m


def collision_parts(shape: str, size: tuple[float, float, float]) -> list[Part]:
    """The hand-placed convex parts of ``shape`` at ``size`` (object frame, origin at the bottom centre)."""
    ex, ey, ez = size
    ax = (0.7071068, 0.0, 0.7071068, 0.0)  # z -> x
    parts: list[Part] = []
    if shape == "mug":
        r = ey / 2
        cx = -(ex - ey) / 2  # body centre; the handle spans the rest of x on +x
        wall, floor = 0.004, 0.005
        parts.append(Part("cylinder", (cx, 0, floor / 2), (r, floor / 2)))
        n = 12
        seg = 2 * r * math.tan(math.pi / n) * 1.02
        for k in range(n):
            a = 2 * math.pi * k / n
            rc = r - wall / 2
            parts.append(Part("box", (cx + rc * math.cos(a), rc * math.sin(a), ez / 2), (wall / 2, seg / 2, ez / 2),
                              (math.cos(a / 2), 0, 0, math.sin(a / 2))))
        hx0, hx1 = cx + r - wall, ex / 2
        t = min(0.008, (hx1 - hx0) / 2)
        hz0, hz1 = 0.2 * ez, 0.85 * ez
        parts.append(Part("box", ((hx0 + hx1) / 2, 0, hz1 - t / 2), ((hx1 - hx0) / 2, 0.006, t / 2)))
        parts.append(Part("box", ((hx0 + hx1) / 2, 0, hz0 + t / 2), ((hx1 - hx0) / 2, 0.006, t / 2)))
        parts.append(Part("box", (hx1 - t / 2, 0, (hz0 + hz1) / 2), (t / 2, 0.006, (hz1 - hz0) / 2)))
    elif shape == "bottle":
        r = min(ex, ey) / 2
        hb, hs = 0.62 * ez, 0.13 * ez
        hn = ez - hb - hs
        parts.append(Part("cylinder", (0, 0, hb / 2), (r, hb / 2)))
        parts.append(Part("cylinder", (0, 0, hb + hs / 2), (0.7 * r, hs / 2)))
        parts.append(Part("cylinder", (0, 0, hb + hs + hn / 2), (r / 3, hn / 2)))
    elif shape == "banana":
        rt = ez / 2
        n = 5
        sag = ey - ez
        pts = []
        for k in range(n + 1):
            s = -1 + 2 * k / n
            pts.append(np.array([s * (ex / 2 - rt), sag * (1 - s * s) - sag / 2, rt]))
        for q0, q1 in zip(pts[:-1], pts[1:], strict=True):
            seg_d = q1 - q0
            parts.append(Part("capsule", tuple((q0 + q1) / 2), (rt, float(np.linalg.norm(seg_d)) / 2), _quat_z_to(seg_d)))
    elif shape == "l_block":
        arm = 0.4 * ey
        parts.append(Part("box", (0, -ey / 2 + arm / 2, ez / 2), (ex / 2, arm / 2, ez / 2)))
        parts.append(Part("box", (-ex / 2 + arm / 2, arm / 2, ez / 2), (arm / 2, (ey - arm) / 2, ez / 2)))
    elif shape == "ring":
        rt = ez / 2
        rc = ex / 2 - rt
        n = 12
        for k in range(n):
            a0, a1 = 2 * math.pi * k / n, 2 * math.pi * (k + 1) / n
            p0 = np.array([rc * math.cos(a0), rc * math.sin(a0), rt])
            p1 = np.array([rc * math.cos(a1), rc * math.sin(a1), rt])
            parts.append(Part("capsule", tuple((p0 + p1) / 2), (rt, float(np.linalg.norm(p1 - p0)) / 2), _quat_z_to(p1 - p0)))
    elif shape == "screwdriver":
        rh = min(ey, ez) / 2
        lh = 0.4 * ex
        ls = ex - lh
        rs = max(0.25 * rh, 0.003)
        parts.append(Part("cylinder", (-ex / 2 + lh / 2, 0, rh), (rh, lh / 2), ax))
        parts.append(Part("cylinder", (-ex / 2 + lh + ls / 2, 0, rh), (rs, ls / 2), ax))
    else:
        raise AssertionError(shape)
    return [Part(p.type, tuple(float(v) for v in p.pos), tuple(float(v) for v in p.size),  # type: ignore[arg-type]
                 tuple(float(v) for v in p.quat)) for p in parts]  # type: ignore[arg-type]


def visual_mesh(shape: str, size: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (N, 3), faces (M, 3)) of the visual mesh, generated with trimesh: smooth
    surfaces (a torus for the ring, an annulus for the mug's wall, a revolved profile for the
    bottle) where trimesh makes them, else the collision parts' own surfaces."""
    try:
        import trimesh
    except ImportError as e:  # a declared dependency; only a broken install lands here
        from semkin.core.errors import ConfigError

        raise ConfigError("scene kind 'mesh' needs trimesh (pip install trimesh)") from e
    ex, ey, ez = size
    meshes = []
    if shape == "ring":
        rt = ez / 2
        m = trimesh.creation.torus(major_radius=ex / 2 - rt, minor_radius=rt, major_sections=48, minor_sections=16)
        m.apply_translation([0, 0, rt])
        meshes.append(m)
    elif shape == "mug":
        r, cx, floor = ey / 2, -(ex - ey) / 2, 0.005
        wall = trimesh.creation.annulus(r_min=r - 0.004, r_max=r, height=ez, sections=48)
        wall.apply_translation([cx, 0, ez / 2])
        meshes.append(wall)
        meshes += [_part_mesh(p) for p in collision_parts(shape, size) if p.type == "box" and p.pos[0] > cx + r - 0.01]
        base = trimesh.creation.cylinder(radius=r - 0.002, height=floor, sections=48)
        base.apply_translation([cx, 0, floor / 2])
        meshes.append(base)
    elif shape == "bottle":
        r = min(ex, ey) / 2
        hb, hs = 0.62 * ez, 0.13 * ez
        profile = np.array([[0, 0], [r, 0], [r, hb], [r / 3, hb + hs], [r / 3, ez], [0, ez]])
        meshes.append(trimesh.creation.revolve(profile, sections=48))
    else:
        meshes = [_part_mesh(p) for p in collision_parts(shape, size)]
    mesh: Any = trimesh.util.concatenate(meshes)
    return np.asarray(mesh.vertices, float), np.asarray(mesh.faces, int)
