"""Real physics: pegs drop into holes, buttons count presses, grasps hold by friction."""

import numpy as np

from semkin.sim import SimWorld, parse_scene
from semkin.sim.builder import hole_world_xy
from tests.helpers import ik_tcp, move_linear


def test_peg_released_above_a_hole_ends_seated_and_filled() -> None:
    board = {"id": "board", "kind": "pegboard", "layout": {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045},
             "filled": [[0, 0]], "pose": [0.5, -0.1, 0.0, 0.0]}
    spec0 = parse_scene({"objects": [board]})
    hx, hy = hole_world_xy(spec0.object("board"))[(2, 1)]
    # Released 3 mm off the hole centre, 4 cm above the board: it must find the hole and stand up.
    peg = {"id": "peg", "kind": "peg", "color": "yellow", "pose": [hx + 0.003, hy - 0.002, 0.065, 0.0]}
    world = SimWorld(parse_scene({"objects": [board, peg]}, allow_floating=True))  # dropped on purpose
    assert world.world_state()["pegboards"]["board"]["filled"] == [[0, 0]]
    world.run_for(1.5)
    state = world.world_state()
    assert state["pegboards"]["board"]["filled"] == [[0, 0], [2, 1]]
    pose = world.object_pose("peg")
    assert pose.R[2, 2] > 0.99, "peg stands upright"
    assert pose.t[2] < 0.01, "peg is down in the hole"
    inserts = [e for e in world.events if e["type"] == "insert"]
    assert [(e["object"], e["hole"]) for e in inserts] == [("peg", [2, 1])]


def test_scripted_press_counts_exactly_one_press() -> None:
    world = SimWorld(parse_scene({"objects": [{"id": "b", "kind": "button", "color": "red", "pose": [0.45, 0.15, 0, 0]}]}))
    q = world.arm_q()
    cap_top = 0.03 + 0.012
    above = ik_tcp([0.45, 0.15, 0.10], q)
    down = ik_tcp([0.45, 0.15, cap_top - 0.0075], above)  # the fingertips 2.5 mm past the travel
    world.set_gripper(0.0)
    move_linear(world, q, above, 1.5)
    assert world.world_state()["buttons"]["b"]["presses"] == 0
    move_linear(world, above, down, 0.8)
    move_linear(world, down, above, 0.8)
    world.run_for(0.3)
    b = world.world_state()["buttons"]["b"]
    assert b["presses"] == 1 and len(b["press_times"]) == 1
    assert [e["type"] for e in world.events] == ["press"]


def test_cube_squeezed_between_fingers_lifts_10cm_and_holds_2s() -> None:
    world = SimWorld(parse_scene({"objects": [{"id": "cube", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04],
                                               "pose": [0.5, 0.0, 0.0, 0.0]}]}))
    q = world.arm_q()
    above = ik_tcp([0.5, 0, 0.15], q)
    grasp = ik_tcp([0.5, 0, 0.02], above)
    lift = ik_tcp([0.5, 0, 0.12], grasp)
    move_linear(world, q, above, 1.5)
    move_linear(world, above, grasp, 0.8)
    world.set_gripper(0.0, force_n=60.0)
    world.run_for(0.6)
    assert world.world_state()["robot"]["holding"] == "cube"
    move_linear(world, grasp, lift, 1.0)
    rel0 = world.tcp_pose().inverse() @ world.object_pose("cube")
    world.run_for(2.0)
    rel1 = world.tcp_pose().inverse() @ world.object_pose("cube")
    cube = world.object_pose("cube")
    assert cube.t[2] > 0.095, "lifted 10 cm"
    assert np.linalg.norm(rel1.t - rel0.t) < 0.002, "no slip while held"
    assert world.world_state()["robot"]["holding"] == "cube"
    world.set_gripper(0.05)
    world.run_for(1.0)
    world.flush_events()
    types = [e["type"] for e in world.events]
    assert types == ["grasp", "release"]
    assert world.events[-1]["on"] == "table"


def test_lying_rods_settle_in_a_bowl_and_on_the_table() -> None:
    """A rod (a lying peg) in a bowl and one on the table come to rest: no rolling on for ever, no
    launch from a degenerate cylinder contact (both happened: a rod put in a bowl jumped out of it,
    one on the table slid off it)."""
    objs = [
        {"id": "bowl", "kind": "bowl", "color": "orange", "size": [0.11, 0.11, 0.031], "pose": [0.5518, -0.0403, 0, 0.8079]},
        {"id": "in_bowl", "kind": "rod", "color": "gray", "size": [0.059, 0.0183, 0.0183],
         "pose": [0.5491, -0.0389, 0.0337, -0.2172]},
        {"id": "on_table", "kind": "rod", "color": "black", "size": [0.1078, 0.0186, 0.0186],
         "pose": [0.3868, 0.15, 0.0, 0.5862]},
    ]
    world = SimWorld(parse_scene({"objects": objs}, allow_floating=True))
    world.run_for(0.5)
    settled = {o: world.object_pose(o) for o in ("in_bowl", "on_table")}
    world.run_for(2.0)
    for o, before in settled.items():
        after = world.object_pose(o)
        assert np.linalg.norm(after.t - before.t) < 0.002, o
        assert float(before.R[:, 2] @ after.R[:, 2]) > np.cos(np.radians(3.0)), o
    assert world.object_pose("in_bowl").t[2] < 0.015, "the rod stays in the bowl"


def test_rod_dropped_into_a_bowl_comes_to_rest_on_its_floor() -> None:
    # The scene of towers trial 0, seed 500: a lying rod (a cylinder) dropped 5 cm into a bowl sank
    # through a cylinder base and sent both flying; the base is a convex prism now.
    bowl = {"id": "bowl", "kind": "bowl", "color": "white", "size": [0.0986, 0.0986, 0.0562], "pose": [0.4616, 0.1264, 0.0, 0.8447]}
    rod = {"id": "rod", "kind": "rod", "color": "orange", "size": [0.0483, 0.018, 0.018], "pose": [0.4572, 0.1222, 0.0592, 0.7702]}
    world = SimWorld(parse_scene({"objects": [bowl, rod]}))
    world.run_for(1.0)
    assert np.allclose(world.object_pose("bowl").t, [0.4616, 0.1264, 0.0], atol=0.003)
    rod_t = world.object_pose("rod").t
    assert np.allclose(rod_t[:2], [0.4572, 0.1222], atol=0.01) and rod_t[2] < 0.012, rod_t
    assert world.resting_on("rod") == "bowl"
