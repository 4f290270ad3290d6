"""The workspace scan: the plan covers the rectangle, the views fuse into one mark per object (edges,
seams, partial objects), one view is exactly the former observe + perceive, and a scan whose motion
does not plan moves nothing. Real MuJoCo scenes, real IK and planning, real perception."""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

import math  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402

from semkin.app.orchestrator import Orchestrator, RunOptions  # noqa: E402
from semkin.app.scan import GRIDS, ScanConfig, ScanError, Scanner, ScanPlan, parse_views  # noqa: E402
from semkin.execution.sim import SimBackend, SimCamera  # noqa: E402
from semkin.library.positions import WORKSPACE_X_M, WORKSPACE_Y_M  # noqa: E402
from semkin.motion import CollisionObject, PlanningScene  # noqa: E402
from semkin.motion.collision import checker_for  # noqa: E402
from semkin.perception import perceive  # noqa: E402
from semkin.perception.fusion import FusionConfig, fuse  # noqa: E402
from semkin.perception.types import PerceivedScene  # noqa: E402
from semkin.robot.description import DEFAULT_ROBOT  # noqa: E402
from semkin.robot.kinematics import fk  # noqa: E402
from semkin.semantics import RulesRouter  # noqa: E402
from semkin.sim.scene_file import SceneSpec  # noqa: E402
from semkin.sim.scene_file import parse_scene as _parse  # noqa: E402
from semkin.sim.world import SimWorld  # noqa: E402

#: Objects at both y edges of the workspace, at its far and near x edges, and one on the seams of all
#: four views (at the rectangle's centre).
EDGES = """
name: scan_edges
objects:
  - {id: left_box, kind: box, color: red, size: [0.04, 0.04, 0.04], pose: [0.50, 0.38, 0.0, 0.3]}
  - {id: right_cyl, kind: cylinder, color: blue, size: [0.05, 0.05, 0.05], pose: [0.50, -0.38, 0.0, 0.0]}
  - {id: far_box, kind: box, color: green, size: [0.05, 0.03, 0.03], pose: [0.73, 0.05, 0.0, 0.0]}
  - {id: near_plate, kind: plate, color: white, size: [0.10, 0.08, 0.006], pose: [0.28, -0.20, 0.0, 0.0]}
  - {id: centre_cyl, kind: cylinder, color: yellow, size: [0.06, 0.06, 0.04], pose: [0.50, 0.0, 0.0, 0.0]}
"""
#: A cylinder beyond the scan's reach at its left edge: cut by the border of every view that sees it.
PARTIAL = """
name: scan_partial
objects:
  - {id: cut_cyl, kind: cylinder, color: orange, size: [0.06, 0.06, 0.05], pose: [0.45, 0.475, 0.0, 0.0]}
  - {id: whole_box, kind: box, color: purple, size: [0.04, 0.04, 0.04], pose: [0.45, 0.30, 0.0, 0.0]}
"""


def parse_scene(text: str) -> SceneSpec:
    return _parse(yaml.safe_load(text))


def _scan_by_teleport(text: str, views: int | str = "auto") -> tuple[PerceivedScene, SimWorld]:
    """Each view of the plan, the arm put there (fusion is under test here, not motion)."""
    world = SimWorld(parse_scene(text))
    world.run_for(0.1)
    plan = ScanPlan.build(ScanConfig(views=views))  # type: ignore[arg-type]
    pairs = []
    for v in plan.views:
        world.reset(q=v.q)
        obs = world.observation()
        pairs.append((obs, perceive(obs)))
    if plan.single:
        return pairs[0][1], world
    return fuse(pairs, plan.config.fusion()), world


def _nearest(scene: PerceivedScene, xy: tuple[float, float]) -> list[int]:
    return [m.id for m in scene.marks if m.shape != "hole" and math.dist(m.world_T_mark.t[:2], xy) < 0.02]


def test_plan_covers_the_workspace_with_overlap() -> None:
    plan = ScanPlan.build()
    assert plan.grid == (2, 2) and len(plan.views) == 5  # 2x2 and the centre
    assert plan.views[-1].target_xy_m == (0.5, 0.0)
    assert min(plan.overlap_m) >= ScanConfig().whole_size_m
    K = DEFAULT_ROBOT.camera.K()
    w, h = DEFAULT_ROBOT.camera.width, DEFAULT_ROBOT.camera.height
    xs = np.linspace(WORKSPACE_X_M[0] - 0.03, WORKSPACE_X_M[1] + 0.03, 25)
    ys = np.linspace(WORKSPACE_Y_M[0] - 0.03, WORKSPACE_Y_M[1] + 0.03, 33)
    seen = np.zeros((len(xs), len(ys)), bool)
    for v in plan.views:
        T = fk(v.q) @ DEFAULT_ROBOT.tool0_T_camera  # the IK round trip: the camera where the plan says
        assert np.allclose(T.t, v.world_T_camera.t, atol=1e-6) and np.allclose(T.R, v.world_T_camera.R, atol=1e-6)
        for i, x in enumerate(xs):
            for j, y in enumerate(ys):
                p = T.inverse().apply([x, y, 0.0])
                u, vv = K[0, 0] * p[0] / p[2] + K[0, 2], K[1, 1] * p[1] / p[2] + K[1, 2]
                seen[i, j] |= bool(0 <= u < w and 0 <= vv < h)
    assert seen.all()
    one = ScanPlan.build(ScanConfig(views=1))
    assert np.array_equal(one.views[0].q, DEFAULT_ROBOT.named_pose("observe"))
    for n, grid in GRIDS.items():
        assert ScanPlan.build(ScanConfig(views=n)).grid == grid


def test_views_option_errors_name_the_choices() -> None:
    assert parse_views("auto") == "auto" and parse_views("6") == 6
    with pytest.raises(ScanError, match="one of 'auto', 1, 2, 3, 4, 5, 6, 8, 9"):
        parse_views("7")


def test_objects_at_the_edges_and_on_the_seams_give_one_mark_each() -> None:
    scene, world = _scan_by_teleport(EDGES)
    state = world.world_state()["objects"]
    world.close()
    objects = [m for m in scene.marks if m.shape != "hole"]
    assert len(objects) == len(state), [(m.id, m.shape, m.color, m.world_T_mark.t.round(3)) for m in objects]
    for oid, st in state.items():
        ids = _nearest(scene, tuple(st["position"][:2]))
        assert len(ids) == 1, (oid, ids)
        m = scene.mark(ids[0])
        assert not m.partial, oid
    centre = scene.mark(_nearest(scene, (0.50, 0.0))[0])
    assert centre.shape == "cylinder" and centre.color == "yellow"
    assert len(scene.sources[centre.id]) == 5  # seen in all five views, one mark
    assert scene.mark(_nearest(scene, (0.50, 0.38))[0]).shape == "box"
    assert scene.mark(_nearest(scene, (0.50, -0.38))[0]).shape == "cylinder"
    # the single observe view does not see the y edges
    one, w1 = _scan_by_teleport(EDGES, views=1)
    w1.close()
    assert not _nearest(one, (0.50, 0.38)) and not _nearest(one, (0.50, -0.38))
    assert one.views == () and one.ortho is None


def test_two_views_of_one_object_give_one_mark() -> None:
    scene, world = _scan_by_teleport(EDGES, views=2)
    world.close()
    centre = _nearest(scene, (0.50, 0.0))
    assert len(centre) == 1
    assert {v for v, _ in scene.sources[centre[0]]} == {0, 1}


def test_a_partial_object_stays_partial_and_gets_no_shape() -> None:
    scene, world = _scan_by_teleport(PARTIAL)
    world.close()
    cut = [m for m in scene.marks if m.color == "orange"]
    assert len(cut) == 1
    assert cut[0].partial and cut[0].shape == "partial"
    whole = scene.mark(_nearest(scene, (0.45, 0.30))[0])
    assert not whole.partial and whole.shape == "box"
    from semkin.perception.facts import mark_facts

    assert mark_facts(cut[0])["partial"] is True and "partial" not in mark_facts(whole)


def test_one_view_is_the_observe_view_exactly() -> None:
    spec = parse_scene(EDGES)
    world = SimWorld(spec)
    backend, camera = SimBackend(world), SimCamera(world)
    with backend, camera:
        scanner = Scanner(backend, camera, config=ScanConfig(views=1))
        ex = scanner.capture()
        assert ex is not None and ex.success
        assert np.abs(world.arm_q() - DEFAULT_ROBOT.named_pose("observe")).max() < 0.01
        scene = scanner.perceive()
        direct = perceive(world.observation())
    world.close()
    assert scene.views == () and scene.sources == {}
    assert [(m.id, m.shape, m.color) for m in scene.marks] == [(m.id, m.shape, m.color) for m in direct.marks]
    assert all(np.allclose(a.world_T_mark.t, b.world_T_mark.t) for a, b in zip(scene.marks, direct.marks, strict=True))
    assert np.array_equal(scene.som_image, direct.som_image)


def test_the_orchestrator_does_not_move_when_the_scan_does_not_plan(tmp_path: Path) -> None:
    world = SimWorld(parse_scene(EDGES))
    # An arm whose fingers are in the table: no motion out of it plans.
    q = DEFAULT_ROBOT.named_pose("observe").copy()
    q[1] += 0.9
    table = checker_for(PlanningScene.from_objects([CollisionObject.table()], robot=DEFAULT_ROBOT))
    assert not table.is_free(q, 0.05)
    world.reset(q=q)
    backend, camera = SimBackend(world), SimCamera(world)
    with backend, camera:
        orch = Orchestrator(backend, camera, RulesRouter(), options=RunOptions(scan=ScanConfig(views=4)))
        report = orch.run("push the red box left")
        after = world.arm_q()
    world.close()
    assert report.status == "failed" and report.failure is not None
    assert report.failure.gate == "planning"
    assert "scan's motion did not plan, nothing moved" in report.failure.message
    assert np.abs(after - q).max() < 1e-9
    assert report.steps == [] and report.scan["plan"]["views"] == 4


def test_fusion_config_rectangle_is_the_workspace() -> None:
    assert FusionConfig().x_m == WORKSPACE_X_M and FusionConfig().y_m == WORKSPACE_Y_M


def test_container_interior_points_read_a_wrist_view_of_a_fused_scan() -> None:
    from semkin.library.verification import interior_points

    text = EDGES.replace("objects:\n", "objects:\n  - {id: bowl, kind: bowl, color: pink, size: [0.12, 0.12, 0.05], "
                         "pose: [0.62, 0.25, 0.0, 0.0]}\n", 1)
    scene, world = _scan_by_teleport(text)
    world.close()
    bowl = scene.mark(_nearest(scene, (0.62, 0.25))[0])
    box = scene.mark(_nearest(scene, (0.50, 0.38))[0])
    assert bowl.shape == "bowl"
    # the fused image's virtual camera has no usable depth for it: the view above the bowl is read
    nearest = min(scene.views, key=lambda v: math.dist(v.observation.world_T_camera.t[:2], (0.62, 0.25)))
    assert interior_points(scene, bowl, box) == interior_points(nearest, bowl, box) > 0


def test_fusion_reuses_each_views_geometry_and_drops_it_after() -> None:
    """``perceive`` hands its frame geometry to the fusion, which gives what it gives when it has to
    recompute it; the fused scene's views keep no geometry (megabytes per view)."""
    from dataclasses import replace

    world = SimWorld(parse_scene(EDGES))
    world.run_for(0.1)
    plan = ScanPlan.build(ScanConfig(views=2))
    pairs = []
    for v in plan.views:
        world.reset(q=v.q)
        obs = world.observation()
        pairs.append((obs, perceive(obs)))
    world.close()
    assert all(s.geometry is not None for _, s in pairs)
    fast = fuse(pairs, plan.config.fusion())
    slow = fuse([(o, replace(s, geometry=None)) for o, s in pairs], plan.config.fusion())
    assert all(v.geometry is None for v in fast.views)
    assert [(m.id, m.shape, m.color, m.box_xyxy) for m in fast.marks] == [(m.id, m.shape, m.color, m.box_xyxy) for m in slow.marks]
    assert all(np.array_equal(a.mask, b.mask) for a, b in zip(fast.marks, slow.marks, strict=True))
    assert np.array_equal(fast.observation.rgb, slow.observation.rgb)
