"""Several objects into one container: each falls to the floor, the next is let go above the contents."""

from __future__ import annotations

from semkin.library import load_library
from semkin.motion import State
from semkin.robot import DEFAULT_ROBOT
from semkin.semantics.synthetic import ObjectSpec, build_scene
from semkin.tasks.binding import CONTAINER_WALL_M, planning_scene
from semkin.tasks.interpreter import BoundStep, interpret


def _bowl_with_pegs():  # noqa: ANN202
    return build_scene([ObjectSpec("bowl", "cyan", (0.47, 0.07), (0.10, 0.10, 0.045)),
                        ObjectSpec("peg", "gray", (0.60, 0.08), (0.018, 0.018, 0.037)),
                        ObjectSpec("peg", "red", (0.39, -0.13), (0.018, 0.018, 0.037))])


def test_two_pegs_into_one_bowl_plan_and_the_first_lies_on_its_floor() -> None:
    # Seeds 500/501 (quantified): the first peg stayed where it was let go, above the rim, and the
    # second one's place poses all collided with it.
    sc = _bowl_with_pegs()
    bowl, gray, red = sc.marks[0], sc.marks[1], sc.marks[2]
    steps = [BoundStep(1, "pick_and_place", {"pick_frame": gray.id, "place_frame": bowl.id}),
             BoundStep(2, "pick_and_place", {"pick_frame": red.id, "place_frame": bowl.id})]
    task = interpret(steps, sc, load_library())
    q = DEFAULT_ROBOT.named_pose("observe")
    sol = task.plan(State(q, 0.0, planning_scene(sc)), max_solutions=1, timeout_s=30.0)[0]
    floor = float(bowl.position[2] - bowl.extents_m[2] + CONTAINER_WALL_M)
    end = sol.end.scene
    for m in (gray, red):
        o = end.objects[f"mark_{m.id}"]
        assert abs(o.world_T_object.t[2] - floor) < 1e-6, (m.id, o.world_T_object.t)
        assert frozenset((f"mark_{m.id}", f"mark_{bowl.id}")) in end.allowed


def test_the_next_object_is_let_go_above_what_already_fills_the_container() -> None:
    # A tall cylinder seen in a shallow tray: the carried cube's bottom clears its top, not just the rim.
    sc = build_scene([ObjectSpec("tray", "white", (0.5, 0.0), (0.16, 0.12, 0.03)),
                      ObjectSpec("cylinder", "red", (0.47, 0.0), (0.04, 0.04, 0.06), z_m=0.006),
                      ObjectSpec("box", "blue", (0.40, 0.20), (0.03, 0.03, 0.03))])
    tray, cyl, cube = sc.marks
    task = interpret([BoundStep(1, "pick_and_place", {"pick_frame": cube.id, "place_frame": tray.id})], sc, load_library())
    place = next(c for c in task.stages() if c.name == "place")
    gen = next(c for c in place.children() if c.type_name == "ComputeIK").children()[0]
    assert float(gen.pose.t[2]) >= float(cyl.position[2]) + 0.008 - 1e-9, gen.pose.t


def test_an_object_put_on_a_plate_by_an_earlier_step_is_lifted_off_it_again() -> None:
    # return, seed 500: "put the blue cube on the white board, then put it back": the second pick's
    # lift started in collision with the plate (the contacts it may have were those at its first place).

    sc = build_scene([ObjectSpec("plate", "white", (0.50, -0.12), (0.16, 0.12, 0.006)),
                      ObjectSpec("box", "blue", (0.42, 0.15), (0.03, 0.03, 0.03))])
    plate, cube = sc.marks
    steps = [BoundStep(1, "pick_and_place", {"pick_frame": cube.id, "place_frame": plate.id}),
             BoundStep(2, "place_at", {"object": cube.id, "position": f"start of {cube.id}"})]
    task = interpret(steps, sc, load_library(), start={cube.id: cube.position})
    q = DEFAULT_ROBOT.named_pose("observe")
    sol = task.plan(State(q, 0.0, planning_scene(sc)), max_solutions=1, timeout_s=30.0)[0]
    end = sol.end.scene.objects[f"mark_{cube.id}"].world_T_object.t
    assert abs(end[0] - 0.42) < 0.01 and abs(end[1] - 0.15) < 0.01, end
