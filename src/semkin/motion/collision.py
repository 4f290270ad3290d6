"""Collision checking on a MuJoCo model of the planning scene.

One model per set of object geometries (ids, shapes, sizes): every object is a body on a free
joint whose pose is written into ``qpos`` (not a mocap body: MuJoCo never collides two bodies
welded to the world, which would hide an attached object hitting the table), so moving,
attaching or detaching an object only writes poses and contact bits, no recompile.
A check is ``mj_kinematics`` + ``mj_collision`` (tens of microseconds).

Contact bits: robot geoms 1/1 (from the robot description), world objects 2/1 (they touch the
robot, not each other), attached objects 4/3 (they touch the robot and world objects), objects
not in the current scene 0/0. Robot self-contacts inside the gripper and between bodies welded
to the world chain are excluded in the description; contacts between the world-welded base and
world objects, between an attached object and the gripper holding it, and the scene's allowed
pairs are ignored here.
"""

from __future__ import annotations

import os
from collections import OrderedDict
from dataclasses import dataclass

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from numpy.typing import NDArray  # noqa: E402

from semkin.core.se3 import SE3  # noqa: E402
from semkin.motion.scene import GROUPS, ROBOT_BODIES, PlanningScene  # noqa: E402
from semkin.robot.description import RobotDescription  # noqa: E402

#: Bodies rigidly fixed to the world: their contacts with world objects are not collisions.
WORLD_WELDED = ("base_link",)
_CACHE_SIZE = 8


@dataclass(frozen=True)
class Contact:
    """A disallowed contact: two names (robot body or object id) and the signed distance (m)."""

    a: str
    b: str
    dist_m: float

    def __str__(self) -> str:
        return f"{self.a} – {self.b}"


def _model_xml(robot: RobotDescription, geometry: tuple[tuple[object, ...], ...], padding_m: float) -> str:
    parts = robot.mjcf(with_actuators=False, with_camera=True)
    bodies = []
    for oid, shape, size in geometry:
        sx, sy, sz = (float(v) for v in size)  # type: ignore[attr-defined]
        if shape == "box":
            g = f'type="box" size="{sx / 2:.6f} {sy / 2:.6f} {sz / 2:.6f}"'
        elif shape == "cylinder":
            g = f'type="cylinder" size="{sx / 2:.6f} {sz / 2:.6f}"'
        else:
            g = f'type="sphere" size="{sx / 2:.6f}"'
        # The geom is offset so the body frame is the bottom centre, as in scene poses.
        bodies.append(f'<body name="obj:{oid}"><freejoint name="obj:{oid}"/><geom name="obj:{oid}" {g} pos="0 0 {sz / 2:.6f}" '
                      f'contype="2" conaffinity="1" margin="{padding_m:.6f}" group="0"/></body>')
    return f"""<mujoco model="planning_scene">
  <compiler angle="radian" autolimits="true"/>
  <option><flag gravity="disable"/></option>
  <default>{parts.default}</default>
  <worldbody>{parts.worldbody}{"".join(bodies)}</worldbody>
  <contact>{parts.contact}</contact>
</mujoco>"""


class CollisionChecker:
    """Checks robot configurations (arm joints + gripper opening) against one planning scene at a time."""

    def __init__(self, robot: RobotDescription, geometry_key: tuple[tuple[object, ...], ...], padding_m: float) -> None:
        self.robot = robot
        self.geometry_key = geometry_key
        self.padding_m = padding_m
        self.model = mujoco.MjModel.from_xml_string(_model_xml(robot, geometry_key, padding_m))
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._arm_qpos = np.array([m.jnt_qposadr[m.joint(j).id] for j in robot.joint_names])
        self._finger_qpos = np.array([m.jnt_qposadr[m.joint(f"finger_{s}_joint").id] for s in ("left", "right")])
        # Contiguous slices write qpos faster than index arrays (this runs once per check).
        self._arm_sl = _as_slice(self._arm_qpos)
        self._finger_sl = _as_slice(self._finger_qpos)
        self._tcp_site = m.site("tcp").id
        self.body_names: list[str] = []
        for b in range(m.nbody):
            n = m.body(b).name
            self.body_names.append(n[4:] if n.startswith("obj:") else n)
        self._geom_name = [self.body_names[int(m.geom_bodyid[g])] for g in range(m.ngeom)]
        self._obj_geom: dict[str, int] = {}
        self._obj_qpos: dict[str, int] = {}
        for oid, *_ in geometry_key:
            self._obj_geom[str(oid)] = m.geom(f"obj:{oid}").id
            self._obj_qpos[str(oid)] = int(m.jnt_qposadr[m.joint(f"obj:{oid}").id])
        self._robot_geoms = {n: [g for g in range(m.ngeom) if self._geom_name[g] == n] for n in ROBOT_BODIES}
        self._scene_key: object = None
        self._ignore = np.zeros((m.ngeom, m.ngeom), dtype=bool)
        self._attached: list[tuple[int, SE3]] = []
        self.checks = 0

    # --- scene --------------------------------------------------------------------------------
    def _geoms_of(self, name: str) -> list[int]:
        if name in GROUPS:
            return [g for n in GROUPS[name] for g in self._robot_geoms[n]]
        if name in self._robot_geoms:
            return self._robot_geoms[name]
        return [self._obj_geom[name]] if name in self._obj_geom else []

    def set_scene(self, scene: PlanningScene) -> None:
        """Make ``scene`` the one checked against (cheap when it already is)."""
        key = id(scene)
        if key == self._scene_key:
            return
        m, d = self.model, self.data
        ign = np.zeros((m.ngeom, m.ngeom), dtype=bool)
        for oid, g in self._obj_geom.items():
            adr = self._obj_qpos[oid]
            if oid in scene.objects:
                T = scene.objects[oid].world_T_object
                d.qpos[adr:adr + 3] = T.t
                d.qpos[adr + 3:adr + 7] = T.quat
                m.geom_contype[g], m.geom_conaffinity[g] = 2, 1
                for n in WORLD_WELDED:
                    ign[g, self._robot_geoms[n]] = True
            elif oid in scene.attached:
                m.geom_contype[g], m.geom_conaffinity[g] = 4, 3
                ign[g, self._geoms_of("gripper")] = True
                for n in WORLD_WELDED:
                    ign[g, self._robot_geoms[n]] = True
            else:
                m.geom_contype[g], m.geom_conaffinity[g] = 0, 0
                d.qpos[adr:adr + 7] = (0.0, 0.0, -100.0, 1.0, 0.0, 0.0, 0.0)
        for pair in scene.allowed:
            names = list(pair)
            a, b = (names[0], names[0]) if len(names) == 1 else names
            ga, gb = self._geoms_of(a), self._geoms_of(b)
            for g in ga:
                ign[g, gb] = True
        self._ignore = ign | ign.T
        # The broadphase filters body pairs by the bodies' own (compiled) bits: keep them in step.
        for g in self._obj_geom.values():
            bid = int(m.geom_bodyid[g])
            m.body_contype[bid], m.body_conaffinity[bid] = m.geom_contype[g], m.geom_conaffinity[g]
        self._attached = [(self._obj_qpos[k], att.tcp_T_object) for k, att in scene.attached.items()]
        self._scene_key = key
        self._scene = scene  # keep it alive so its id() is not reused

    # --- checks -------------------------------------------------------------------------------
    def _update(self, q: NDArray[np.float64], gripper_m: float) -> None:
        m, d = self.model, self.data
        d.qpos[self._arm_sl] = q
        d.qpos[self._finger_sl] = gripper_m / 2
        mujoco.mj_kinematics(m, d)
        if self._attached:
            # Attached objects follow the tcp: place them from this pass's tcp pose, then redo kinematics.
            world_T_tcp = SE3(d.site_xmat[self._tcp_site].reshape(3, 3), d.site_xpos[self._tcp_site])
            for adr, tcp_T_obj in self._attached:
                T = world_T_tcp @ tcp_T_obj
                d.qpos[adr:adr + 3] = T.t
                d.qpos[adr + 3:adr + 7] = T.quat
            mujoco.mj_kinematics(m, d)
        mujoco.mj_collision(m, d)
        self.checks += 1

    def is_free(self, q: NDArray[np.float64], gripper_m: float) -> bool:
        self._update(q, gripper_m)
        n = self.data.ncon
        if n == 0:
            return True
        g = self.data.contact.geom[:n]
        # MuJoCo detects a pair within the sum of both geoms' margins; padding counts once.
        near = self.data.contact.dist[:n] < self.padding_m
        return bool((self._ignore[g[:, 0], g[:, 1]] | ~near).all())

    def contacts(self, q: NDArray[np.float64], gripper_m: float) -> list[Contact]:
        """The disallowed contacts at ``q``, deepest first."""
        self._update(q, gripper_m)
        d = self.data
        out = []
        for c in d.contact[: d.ncon]:
            g1, g2 = int(c.geom[0]), int(c.geom[1])
            if not self._ignore[g1, g2] and c.dist < self.padding_m:
                out.append(Contact(self._geom_name[g1], self._geom_name[g2], float(c.dist)))
        return sorted(out, key=lambda c: c.dist_m)

    def world_T_tcp(self, q: NDArray[np.float64]) -> SE3:
        self.data.qpos[self._arm_qpos] = q
        mujoco.mj_kinematics(self.model, self.data)
        return SE3(self.data.site_xmat[self._tcp_site].reshape(3, 3), self.data.site_xpos[self._tcp_site])


def _as_slice(idx: NDArray[np.int64]) -> slice | NDArray[np.int64]:
    if len(idx) and np.all(np.diff(idx) == 1):
        return slice(int(idx[0]), int(idx[-1]) + 1)
    return idx


_checkers: OrderedDict[tuple[object, ...], CollisionChecker] = OrderedDict()


def checker_for(scene: PlanningScene) -> CollisionChecker:
    """The (cached) checker for the scene's geometry, with ``scene`` made current."""
    key = (id(scene.robot), scene.geometry_key(), round(scene.padding_m, 6))
    chk = _checkers.get(key)
    if chk is None:
        chk = CollisionChecker(scene.robot, scene.geometry_key(), scene.padding_m)
        _checkers[key] = chk
        while len(_checkers) > _CACHE_SIZE:
            _checkers.popitem(last=False)
    else:
        _checkers.move_to_end(key)
    chk.set_scene(scene)
    return chk
