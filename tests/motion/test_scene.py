from __future__ import annotations

import numpy as np
import pytest

from semkin.core.se3 import SE3
from semkin.motion import CollisionObject, PlanningError, PlanningScene, State, checker_for
from semkin.robot import DEFAULT_ROBOT

from .conftest import HOME, OPEN

DOWN = np.array([2.75, -1.2, 1.9, -2.27, -1.5708, -0.39])


def test_home_is_free_and_base_on_table_is_not_a_collision(table_scene: PlanningScene) -> None:
    chk = checker_for(table_scene)
    assert chk.is_free(HOME, OPEN)
    assert chk.contacts(HOME, OPEN) == []


def test_arm_into_the_table_collides_and_names_bodies(table_scene: PlanningScene) -> None:
    q = HOME.copy()
    q[1] = 0.6  # upper arm pitched down through the table
    chk = checker_for(table_scene)
    assert not chk.is_free(q, OPEN)
    names = {n for c in chk.contacts(q, OPEN) for n in (c.a, c.b)}
    assert "table" in names


def test_allowed_pair_and_attached_object_move_with_the_tcp(table_scene: PlanningScene) -> None:
    state = State(HOME, OPEN, table_scene)
    tcp = state.world_T_tcp
    # A box right at the tcp collides with the fingers until the pair is allowed.
    # 46 mm wide between the open fingers (50 mm): within the 5 mm padding of both.
    box = CollisionObject.box("held", (0.046, 0.046, 0.03), SE3.from_translation(tcp.t - [0, 0, 0.015]))
    scene = table_scene.with_object(box)
    chk = checker_for(scene)
    assert not chk.is_free(HOME, OPEN)
    allowed = scene.allow("gripper", "held")
    assert checker_for(allowed).is_free(HOME, OPEN)
    # Attached to the tcp, contacts with the gripper holding it are not collisions.
    attached = scene.attach("held", tcp)
    assert checker_for(attached).is_free(HOME, OPEN)
    assert "held" in attached.attached and "held" not in attached.objects
    back = attached.detach("held", tcp)
    assert np.allclose(back.objects["held"].world_T_object.t, box.world_T_object.t)


def test_attached_object_collides_with_world_objects(table_scene: PlanningScene) -> None:
    state = State(HOME, OPEN, table_scene)
    tcp = state.world_T_tcp
    # A 40 cm long rod hanging below the tcp reaches the table (tcp is 31.5 cm up).
    rod = CollisionObject.box("rod", (0.02, 0.02, 0.40), SE3.from_translation(tcp.t - [0, 0, 0.39]))
    scene = table_scene.with_object(rod).attach("rod", tcp)
    cs = checker_for(scene).contacts(HOME, OPEN)
    assert any({c.a, c.b} == {"rod", "table"} for c in cs)


def test_errors_name_the_value_and_the_choices(table_scene: PlanningScene) -> None:
    with pytest.raises(PlanningError, match="unknown name 'nope'.*'cube'"):
        table_scene.allow("gripper", "nope")
    with pytest.raises(PlanningError, match="unknown object 'ghost'.*'table'"):
        table_scene.object("ghost")
    with pytest.raises(PlanningError, match="unknown shape"):
        CollisionObject("x", "cone", (1, 1, 1))  # type: ignore[arg-type]


def test_collision_checks_are_repeatable(table_scene: PlanningScene) -> None:
    # Speed is measured by `semkin bench motion` (checks per second), not by a timed test.
    chk = checker_for(table_scene)
    assert all(chk.is_free(HOME, OPEN) for _ in range(50))
    assert DEFAULT_ROBOT.gripper.max_opening_m == OPEN


def test_remove_then_add_moves_an_object() -> None:
    from semkin.core import SE3
    from semkin.motion import CollisionObject, ModifyPlanningScene, PlanningScene

    scene = PlanningScene.from_objects([CollisionObject.box("b", (0.04, 0.04, 0.04), SE3.from_xyz_yaw(0.5, 0.0, 0.0, 0.0))])
    moved = CollisionObject.box("b", (0.04, 0.04, 0.04), SE3.from_xyz_yaw(0.5, 0.1, 0.0, 0.0))
    out, _ = ModifyPlanningScene("move b", remove=["b"], add=[moved]).static(scene, 0.05)
    assert list(out.objects) == ["b"] and abs(out.objects["b"].world_T_object.t[1] - 0.1) < 1e-12
