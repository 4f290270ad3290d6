from __future__ import annotations

import json

import numpy as np
import pytest

from semkin.core.errors import ConfigError
from semkin.core.se3 import SE3
from semkin.motion import (
    STAGE_TYPES,
    Alternatives,
    ComputeIK,
    Connect,
    CurrentState,
    Fallbacks,
    FixedState,
    GeneratePose,
    Gripper,
    MoveRelative,
    MoveTo,
    PlanningError,
    PlanningFailure,
    SerialContainer,
    State,
    Task,
    stage_type,
)
from semkin.motion.stages import top_down
from tests.motion.recipes import pick_and_place_task

from .conftest import HOME

Q_A = HOME + np.array([0.3, 0.0, 0.0, 0.0, 0.0, 0.0])
Q_B = HOME + np.array([-0.4, 0.1, 0.0, 0.0, 0.0, 0.0])
FAR = SE3(top_down(0.0), [1.6, 0.0, 0.2])


def test_fallbacks_moves_on_only_after_the_first_fails(home_state: State) -> None:
    bad = MoveTo("unreachable", goal=FAR)
    good = MoveTo("joint goal", goal=list(Q_A), solver="joint")
    task = Task("fallbacks", [CurrentState(), Fallbacks("either", [bad, good])])
    sol = task.plan(home_state)[0]
    assert bad.stats.calls == 1 and bad.stats.solutions == 0
    assert good.stats.calls == 1 and sol.parts[-1].stage == "joint goal"

    first = MoveTo("first", goal=list(Q_A), solver="joint")
    second = MoveTo("second", goal=list(Q_B), solver="joint")
    task = Task("fallbacks ok", [CurrentState(), Fallbacks("either", [first, second])])
    sols = task.plan(home_state, max_solutions=5)
    assert [s.parts[-1].stage for s in sols] == ["first"]
    assert second.stats.calls == 0


def test_alternatives_keeps_every_childs_solutions(home_state: State) -> None:
    a = MoveTo("to a", goal=list(Q_A), solver="joint")
    b = MoveTo("to b", goal=list(Q_B), solver="joint")
    task = Task("alternatives", [CurrentState(), Alternatives("both", [a, b])])
    sols = task.plan(home_state, max_solutions=5)
    assert sorted(s.parts[-1].stage for s in sols) == ["to a", "to b"]
    assert sols[0].cost <= sols[1].cost
    assert np.allclose(sols[0].end.q, Q_A if sols[0].parts[-1].stage == "to a" else Q_B)


def test_unreachable_target_names_stage_and_reason(home_state: State) -> None:
    task = Task("reach", [CurrentState(), MoveTo("reach far", goal=FAR)])
    with pytest.raises(PlanningFailure, match=r"MoveTo 'reach far': goal pose .* no valid IK: out of reach") as e:
        task.plan(home_state)
    assert e.value.tree["stages"]["children"][1]["failures"]

    far_place = pick_and_place_task("cube", SE3.from_xyz_yaw(1.4, 0.0, 0.0, 0.0))
    with pytest.raises(PlanningFailure, match=r"ComputeIK 'place pose IK': 0 of 4 place poses reachable for 'cube' "
                                              r"\(4 out of reach\)"):
        far_place.plan(home_state, timeout_s=5.0)
    assert "✗ ComputeIK 'place pose IK'" in far_place.describe()


def test_compute_ik_reports_collisions(home_state: State) -> None:
    # tcp inside the table: every IK solution is in collision and the report names what touches.
    gen = ComputeIK("ik", GeneratePose("in table", pose=SE3(top_down(0.0), [0.5, 0.2, -0.05]), angle_delta_rad=np.pi))
    task = Task("ik", [CurrentState(), Connect("go"), SerialContainer("there", [gen])])
    with pytest.raises(PlanningFailure, match=r"ComputeIK 'ik': 0 of 2 poses reachable \(\d+ in collision: .*table"):
        task.plan(home_state)


def test_pick_and_place_plans_and_explains_itself(home_state: State) -> None:
    task = pick_and_place_task("cube", SE3.from_xyz_yaw(0.45, -0.2, 0.0, 0.0), home=True)
    sol = task.plan(home_state, timeout_s=5.0)[0]
    stages = [p.stage for p in sol.parts]
    for name in ("open", "move to pick", "approach", "close", "attach", "lift", "move to place", "lower", "release",
                 "detach", "retreat", "home"):
        assert name in stages
    attach = next(p for p in sol.parts if p.stage == "attach")
    assert "cube" in attach.end.scene.attached
    detach = next(p for p in sol.parts if p.stage == "detach")
    placed = detach.end.scene.objects["cube"].world_T_object
    assert np.linalg.norm(placed.t[:2] - [0.45, -0.2]) < 1e-6 and abs(placed.t[2] - 0.003) < 1e-6
    assert np.allclose(sol.end.q, HOME)
    text = task.describe()
    assert "✓ ComputeIK 'grasp pose IK'" in text and "✓ Connect 'move to place'" in text
    exported = json.loads(task.to_json())
    assert exported["solutions"] == 1 and exported["solution_list"][0]["parts"][0]["stage"] == "current"[:0] + "open"


def test_properties_are_inherited_unless_set(home_state: State) -> None:
    inner = MoveRelative("up", direction=(0, 0, 1), max_distance_m=0.05)
    own = MoveRelative("own", direction=(0, 0, 1), max_distance_m=0.05, properties={"speed_scaling": 1.0})
    box = SerialContainer("slow", [inner, own], properties={"speed_scaling": 0.25})
    task = Task("props", [CurrentState(), box], properties={"timeout_s": 2.0})
    assert inner.prop("speed_scaling") == 0.25 and own.prop("speed_scaling") == 1.0
    assert inner.prop("timeout_s") == 2.0 and inner.prop("ik_frame") == "tcp"
    sol = task.plan(home_state)[0]
    slow, fast = (p.trajectory for p in sol.parts[-2:])
    assert slow is not None and fast is not None and slow.duration > 1.5 * fast.duration
    with pytest.raises(ConfigError, match="unknown property 'speed'.*'speed_scaling'"):
        MoveTo("x", goal="home", properties={"speed": 1.0})


def test_registry_maps_names_and_lists_them_on_error() -> None:
    for name in ("CurrentState", "MoveTo", "MoveRelative", "Gripper", "ModifyPlanningScene", "Connect", "ComputeIK",
                 "GenerateGraspPose", "GeneratePlacePose", "SerialContainer", "Alternatives", "Fallbacks"):
        assert stage_type(name).type_name == name
    assert all(cls.type_name == n for n, cls in STAGE_TYPES.items())
    with pytest.raises(ConfigError, match="unknown stage type 'MoveToo'.*'MoveTo'.*'Fallbacks'"):
        stage_type("MoveToo")


def test_connect_refuses_states_whose_gripper_differs(home_state: State) -> None:
    task = Task("mismatch", [CurrentState(), Connect("go"), FixedState("there", q=list(Q_A), gripper_m=0.01)])
    with pytest.raises(PlanningFailure, match="gripper opening differs"):
        task.plan(home_state)


def test_bad_structures_fail_with_a_message() -> None:
    with pytest.raises(ConfigError, match="give exactly one of action"):
        Gripper("g")
    with pytest.raises(PlanningError, match="no generator"):
        Task("empty", [MoveTo("m", goal="home")]).plan(State(HOME, 0.05, _scene()))
    with pytest.raises(ConfigError, match="unknown solver 'rrt'"):
        MoveTo("m", goal="home", solver="rrt")


def _scene():  # noqa: ANN202
    from semkin.motion import CollisionObject, PlanningScene

    return PlanningScene.from_objects([CollisionObject.table()])


def test_alternatives_of_generators_inside_a_task(home_state: State) -> None:
    left = ComputeIK("left", GeneratePose("left pose", pose=SE3(top_down(0.0), [0.45, 0.2, 0.2])))
    right = ComputeIK("right", GeneratePose("right pose", pose=SE3(top_down(0.0), [0.45, -0.2, 0.2])))
    task = Task("either side", [CurrentState(), Connect("go"), Alternatives("sides", [left, right])])
    sols = task.plan(home_state, max_solutions=10)
    ends = {round(float(s.end.world_T_tcp.t[1]), 3) for s in sols}
    assert ends == {0.2, -0.2}


def test_close_on_an_object_plans_the_fingers_at_its_width(home_state: State) -> None:
    task = pick_and_place_task("cube", SE3.from_xyz_yaw(0.45, -0.2, 0.0, 0.0))
    sol = task.plan(home_state)[0]
    close = next(p for p in sol.parts if p.stage == "close")
    assert close.gripper is not None and close.gripper.width_m == 0.0
    assert abs(close.end.gripper_m - 0.04) < 1e-6


def test_readme_snippet_runs() -> None:
    import semkin.motion as motion

    doc = motion.__doc__ or ""
    code = "\n".join(line[4:] for line in doc.split("::", 1)[1].splitlines() if line.startswith("    "))
    code = code.replace("print(task.describe())", "text = task.describe()")
    env: dict[str, object] = {}
    exec(compile(code, "semkin.motion docstring", "exec"), env)
    assert "✓" in str(env["text"])
