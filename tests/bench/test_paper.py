"""The paper study: generators are deterministic and their goals honest; gates are scored right."""

import copy
import math

import pytest

from semkin.bench import goals as G
from semkin.bench.paper import GroundTruthWorld, _finish, make_trials, run_paper, run_trial, views_for, wilson
from semkin.bench.scenarios import FAMILIES, SimView, Trial, all_objects, corpus_trial, generate
from semkin.sim import SimWorld

RULES = {"name": "rules"}
RED = {"id": "red_button", "kind": "button", "color": "red", "pose": [0.55, 0.15, 0.0, 0.0]}
BLUE = {"id": "blue_button", "kind": "button", "color": "blue", "pose": [0.55, -0.05, 0.0, 0.0]}


def test_generators_are_deterministic_for_a_seed() -> None:
    for fam in ("open_world", "pegboard"):
        a = [generate(fam, i, 3).as_dict() for i in range(4)]
        b = [generate(fam, i, 3).as_dict() for i in range(4)]
        assert a == b
        assert [t["command"] for t in a] != [generate(fam, i, 4).command for i in range(4)]


@pytest.mark.parametrize("family", FAMILIES)
def test_every_family_generates_typed_goals_false_at_the_start(family: str) -> None:
    for i in range(2):
        t = generate(family, i, 0)
        assert t.as_dict() == generate(family, i, 0).as_dict(), family
        assert t.goal and all(isinstance(g, G.Goal) for g in t.goal)
        assert [G.from_dict(d) for d in t.goal_dicts()] == t.goal  # the records' form reads back
        spec = t.spec()
        world = SimWorld(spec)
        world.reset(q=world.robot.named_pose("observe"))  # the pipeline starts away from home
        state = world.world_state()
        world.close()
        view = SimView(spec, state, state, [], moved=set(), home_first=False)
        assert G.check(t.goal, view, strict=False) is not None, (family, t.command)
        assert set(t.referred) and all(r.split("#")[0] in {o.id for o in all_objects(spec)} for r in t.referred)
        for g in t.goal:
            if isinstance(g, G.Filled):
                pegs = [o for o in spec.objects if o.kind == "peg"]
                assert len(pegs) >= len(g.holes) and g.holes, t.command


def test_colour_matching_leaves_no_block_without_a_plate_of_its_colour() -> None:
    # Seed 500, trial 0 kept a green box with no green plate: "every cube on the plate that matches
    # its colour" was impossible (the router rightly answered infeasible).
    for seed in (0, 500, 501):
        for i in range(3):
            spec = generate("colour_match", i, seed).spec()
            plates = {o.color for o in spec.objects if o.kind == "plate"}
            assert all(o.color in plates for o in spec.objects if o.kind == "box"), (seed, i)


def test_quantified_offsets_and_corners_commands_are_possible_and_unambiguous() -> None:
    # Generator defects found on seeds 501/502: "both pegs" with red pegs seated in a board too; "the top
    # left corner" with a pegboard in view (a bare corner is the board's); an offset point taken by
    # another object (the goal's 2 cm cannot be met without moving it).
    import numpy as np

    from semkin.bench.scenarios import DIRECTION_XY
    from semkin.bench.wide_families import _free_at

    for seed in (0, 501, 502, 503):
        for i in range(3):
            q = generate("quantified", i, seed)
            spec = q.spec()
            named = {g.object for g in q.goal}
            target = q.goal[0].target
            kinds = {spec.object(n).kind for n in named}
            if " objects " in q.command:  # all the <colour> objects
                colour = spec.object(next(iter(named))).color
                every = {o.id for o in all_objects(spec) if o.color == colour and o.id != target
                         and o.kind not in ("plate", "bowl", "tray", "pegboard")}
            else:  # both / all the / every <kind>
                every = {o.id for o in all_objects(spec) if o.kind in kinds}
            assert every == named, (seed, i, q.command)
            c = generate("corners", i, seed)
            if any(o.kind == "pegboard" for o in c.spec().objects):
                assert c.command.endswith("of the table"), (seed, i, c.command)
            o = generate("offsets", i, seed)
            g, spec = o.goal[0], o.spec()
            point = np.asarray(spec.object(g.ref).pose[:2]) + np.asarray(DIRECTION_XY[g.direction]) * g.distance_m
            assert _free_at(spec, point, spec.object(g.object)), (seed, i, o.command)


def test_an_offset_from_a_pegboard_is_worded() -> None:
    # Seed 501 drew a pegboard as the reference of an offset: the generator had no noun for it (KeyError).
    import numpy as np

    from semkin.bench.scenarios import _refer
    from semkin.sim import parse_scene

    spec = parse_scene({"objects": [{"id": "b", "kind": "pegboard", "pose": [0.5, 0.0, 0.0, 0.0],
                                     "layout": {"type": "grid", "rows": 3, "cols": 3, "pitch": 0.045}}]})
    assert "pegboard" in str(_refer(spec.object("b"), spec, np.random.default_rng(0)))


def test_corpus_commands_come_from_the_dev_part_only() -> None:
    t = corpus_trial("quantified", 0, 0)
    assert t is not None and t.source.startswith("corpus:") and t.family == "quantified"
    from semkin.bench.corpus_bench import load_corpus

    dev = {e.id: e for e in load_corpus("dev")}
    assert t.source.removeprefix("corpus:") in dev and dev[t.source.removeprefix("corpus:")].command == t.command
    assert corpus_trial("mesh", 0, 0) is None  # no entry matches: the caller uses the template
    assert [x.source for x in make_trials(0, 1, ("mesh", "towers"), "corpus")][0] == "template"


# --- the strict gates on hand-made states ------------------------------------------------------------
CUBE = {"id": "red_cube", "kind": "box", "color": "red", "size": [0.03, 0.03, 0.03], "pose": [0.45, 0.0, 0.0, 0.0]}
BLUE_CUBE = {"id": "blue_cube", "kind": "box", "color": "blue", "size": [0.03, 0.03, 0.03], "pose": [0.55, -0.15, 0.0, 0.0]}


def _states(objects: list, moves: dict) -> tuple:
    """The world state of ``objects`` before, and after ``moves`` (id -> (dx, dy) or a quaternion)."""
    from semkin.sim.scene_file import parse_scene

    spec = parse_scene({"name": "hand_made", "objects": objects})
    world = SimWorld(spec)
    before = world.world_state()
    world.close()
    after = copy.deepcopy(before)
    for oid, m in moves.items():
        o = after["objects"][oid]
        if len(m) == 4:
            o["quaternion"] = list(m)
        else:
            o["position"] = [o["position"][0] + m[0], o["position"][1] + m[1], o["position"][2]]
    return spec, before, after


def test_a_push_5_cm_short_fails_and_one_within_tolerance_passes() -> None:
    goal = [G.PushedBy("red_cube", "left", 0.08)]
    for dy, ok in ((0.03, False), (0.08, True), (0.069, True), (0.067, False), (0.092, True), (0.095, False)):
        spec, before, after = _states([CUBE], {"red_cube": (0.0, dy)})
        why = G.check(goal, SimView(spec, before, after, []))
        assert (why is None) == ok, (dy, why)
    spec, before, after = _states([CUBE], {"red_cube": (0.015, 0.08)})  # 1.5 cm sideways
    assert "sideways" in G.check(goal, SimView(spec, before, after, []))


def test_a_bystander_moved_or_tipped_fails_the_trial() -> None:
    goal = [G.PushedBy("red_cube", "left", 0.05)]
    ok = {"red_cube": (0.0, 0.05)}
    spec, before, after = _states([CUBE, BLUE_CUBE], {**ok, "blue_cube": (0.01, 0.0)})
    assert G.check(goal, SimView(spec, before, after, [])) is None  # 1 cm: still put
    spec, before, after = _states([CUBE, BLUE_CUBE], {**ok, "blue_cube": (0.03, 0.0)})
    assert "'blue_cube' moved (3.0 cm" in G.check(goal, SimView(spec, before, after, []))
    tipped = (math.cos(math.radians(10)), math.sin(math.radians(10)), 0.0, 0.0)  # 20 deg about x
    spec, before, after = _states([CUBE, BLUE_CUBE], {**ok, "blue_cube": tipped})
    assert "tipped by 20 deg" in G.check(goal, SimView(spec, before, after, []))
    # A button the command did not name must not be pressed.
    spec, before, after = _states([CUBE, RED], ok)
    after["buttons"]["red_button"]["presses"] = 1
    assert "pressed though" in G.check(goal, SimView(spec, before, after, []))


def test_home_is_scored_whenever_the_command_asks_for_it() -> None:
    spec, before, after = _states([CUBE], {"red_cube": (0.0, 0.05)})
    goal = [G.Home("first"), G.PushedBy("red_cube", "left", 0.05)]
    assert "home first" in G.check(goal, SimView(spec, before, after, [], home_first=False))
    assert G.check(goal, SimView(spec, before, after, [], home_first=True)) is None
    after["robot"]["at_home"] = False
    assert "home last" in G.check([G.Home("last")], SimView(spec, before, after, []), strict=False)
    t = next(generate("open_world", i, 0) for i in range(40) if generate("open_world", i, 0).command.startswith(
        ("start from home", "first go home", "go home")))
    assert isinstance(t.goal[0], G.Home) and t.goal[0].when == "first"


def test_a_pipeline_failure_with_the_goal_met_by_chance_fails_end_to_end() -> None:
    rec = {"perception": True, "translation": True, "execution": True, "goal_met": True, "pipeline_ok": False,
           "status": "failed"}
    _finish(rec)
    assert rec["category"] == "pipeline" and not rec["end_to_end"]
    rec = {"perception": True, "translation": True, "execution": False, "goal_met": True, "bystander_why": "x moved",
           "pipeline_ok": True}
    _finish(rec)
    assert rec["category"] == "bystander" and not rec["end_to_end"]
    rec = {"perception": True, "translation": True, "execution": True, "goal_met": True, "pipeline_ok": True}
    _finish(rec)
    assert rec["category"] == "passed" and rec["end_to_end"]


def test_picking_a_seated_peg_empties_its_hole_symbolically() -> None:
    board = {"id": "board", "kind": "pegboard", "color": "brown", "layout": {"type": "grid", "rows": 2, "cols": 2,
             "pitch": 0.04}, "filled": [[0, 0]], "pose": [0.55, -0.15, 0.0, 0.0]}
    plate = {"id": "plate", "kind": "plate", "color": "white", "size": [0.12, 0.12, 0.006], "pose": [0.45, 0.15, 0.0, 0.0]}
    spec, before, _ = _states([board, plate], {})
    # Perception marked the seated peg, not its hole: the hole still empties when the peg leaves.
    gt = GroundTruthWorld(spec, before, {1: "board", 2: "plate", 3: "board_peg_0_0"})
    assert gt.filled("board") == {(0, 0)}
    assert gt.apply([{"primitive": "pick_and_place", "pick_frame": 3, "place_frame": 2}]) is None
    assert gt.filled("board") == set()
    assert "emptied [(0, 0)]" in G.check([G.Filled("board", ((1, 1),))], gt, strict=False)


def test_a_mesh_object_is_a_pickable_object_in_the_ground_truth_world() -> None:
    # Perception calls a mesh object `object`; the translation gate's world did call it `mesh`, which
    # no primitive accepts, so every plan that picked one failed translation (fresh seeds 5001, 5003).
    mug = {"id": "mug", "kind": "mesh", "shape": "mug", "color": "white", "size": [0.08, 0.06, 0.08],
           "pose": [0.5, 0.1, 0.0, 0.0]}
    plate = {"id": "plate", "kind": "plate", "color": "blue", "size": [0.14, 0.14, 0.006], "pose": [0.45, -0.12, 0.0, 0.0]}
    spec, before, _ = _states([mug, plate], {})
    gt = GroundTruthWorld(spec, before, {1: "mug", 2: "plate"})
    assert gt.apply([{"primitive": "pick_and_place", "pick_frame": 1, "place_frame": 2}]) is None
    assert G.check([G.OnTop("mug", "plate")], gt, strict=False) is None


def test_wilson_intervals() -> None:
    assert wilson(0, 0) is None
    lo, hi = wilson(37, 60)
    assert abs(lo - 0.4902) < 1e-3 and abs(hi - 0.7291) < 1e-3
    assert wilson(10, 10)[1] == 1.0 and wilson(0, 10)[0] == 0.0


def _trial(objects: list, command: str, referred: list, goal: list) -> Trial:
    return Trial("open_world", 0, 0, {"name": "hand_made", "objects": objects}, command, referred, goal)


def test_a_trial_that_passes_every_gate() -> None:
    r = run_trial(_trial([RED, BLUE], "press the red button", ["red_button"], [G.Pressed("red_button", 1)]), RULES)
    assert r["category"] == "passed" and r["end_to_end"] and r["status"] == "succeeded", r


def test_perception_gate_fails_for_an_object_out_of_view() -> None:
    far = {"id": "far_cube", "kind": "box", "color": "green", "size": [0.03, 0.03, 0.03], "pose": [0.76, 0.0, 0.0, 0.0]}
    r = run_trial(_trial([RED, far], "put the green cube on the table", ["far_cube"],
                         [G.PushedBy("far_cube", "left", 0.1)]), RULES)
    assert r["category"] == "perception" and not r["end_to_end"]
    assert "far_cube" in r["perception_why"] and "IoU" in r["perception_why"]


def test_the_workspace_scan_sees_and_scores_an_object_outside_the_observe_view() -> None:
    # The cube the observe view misses (above) is seen by the scan; the gate scores the fused mark
    # by its sightings on each view's own frame, and the place target outside the view is verified.
    far = {"id": "far_cube", "kind": "box", "color": "green", "size": [0.03, 0.03, 0.03], "pose": [0.70, 0.32, 0.0, 0.0]}
    r = run_trial(_trial([RED, far], "move the green cube to the bottom right corner", ["far_cube"],
                         [G.AtLocation("far_cube", "bottom_right")]), RULES, views="auto")
    assert r["views"] == "auto" and r["perception"], r["perception_why"]
    assert r["category"] == "passed", r


def test_workspace_families_observe_with_the_scan() -> None:
    assert views_for("corners") == "auto" and views_for("spread") == "auto"
    assert views_for("open_world") == 1 and views_for("pegboard") == 1
    assert views_for("pegboard", "auto") == "auto" and views_for("corners", "1") == 1
    with pytest.raises(Exception, match="--views '7'"):
        views_for("corners", "7")


def test_translation_gate_fails_when_the_plan_misses_the_goal(tmp_path) -> None:  # noqa: ANN001
    r = run_trial(_trial([RED, BLUE], "press the blue button", ["red_button"], [G.Pressed("red_button", 1)]), RULES,
                  record_dir=tmp_path, pictures_dir=tmp_path / "failed")
    assert r["perception"] and r["category"] == "translation"
    assert "pressed 0 times, expected 1" in r["translation_why"]
    # ... and its pictures: the SoM image the router saw, the final frame, the stage tree.
    pics = tmp_path / "failed" / "open_world_0"
    assert r["pictures"] == "failed/open_world_0" and {"som.png", "after.png", "stage_tree.txt"} <= {p.name for p in pics.iterdir()}
    # A failed trial leaves its ROS 2 record (read back with the mcap reader).
    from mcap.reader import make_reader

    with open(tmp_path / r["record"], "rb") as f:
        topics = {c.topic for c in make_reader(f).get_summary().channels.values()}
    assert {"/joint_states", "/tf", "/report", "/task_instance"} <= topics


def test_execution_gate_fails_when_physics_does_not_reach_the_goal() -> None:
    wide = {"id": "wide_box", "kind": "box", "color": "blue", "size": [0.07, 0.07, 0.04], "pose": [0.45, 0.15, 0.0, 0.0]}
    plate = {"id": "plate", "kind": "plate", "color": "white", "size": [0.16, 0.12, 0.006], "pose": [0.5, -0.15, 0.0, 0.0]}
    r = run_trial(_trial([wide, plate], "put the blue box on the white plate", ["wide_box", "plate"],
                         [G.OnTop("wide_box", "plate")]), RULES)
    assert r["perception"] and r["translation"] and r["category"] == "execution"
    assert "wider than the gripper" in r["execution_why"]


def test_results_do_not_depend_on_the_number_of_workers(tmp_path) -> None:  # noqa: ANN001
    import json

    def records(workers: int) -> list[dict]:
        out = tmp_path / f"w{workers}"
        run_paper(seed=5, trials=1, workers=workers, out=out)
        keep = ("family", "index", "command", "plan", "perception", "translation", "execution", "category")
        return [{k: r.get(k) for k in keep} for r in map(json.loads, (out / "trials.jsonl").read_text().splitlines())]

    one, two = records(1), records(2)
    assert len(one) == 2 and one == two
    assert {"trials.jsonl", "summary.json", "report.md", "gates.png"} <= {p.name for p in (tmp_path / "w2").iterdir()}
