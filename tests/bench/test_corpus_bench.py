"""The command corpus loads and is well formed; goal conditions, bystanders and refusals are scored right.

Held entries are loaded but never shown: assertions on them report counts only.
"""

from __future__ import annotations

import json
import shutil
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from semkin.bench.corpus_bench import (
    CLASSES,
    CONDITIONS,
    CORPUS_DIR,
    CorpusError,
    Entry,
    _condition,
    goal_why,
    load_corpus,
    observe_scene,
    run_corpus_bench,
    scene_path,
    score_entry,
    summarize,
)
from semkin.bench.paper import GroundTruthWorld
from semkin.library import Event
from semkin.semantics import TaskInstance, make_router
from semkin.sim import SimWorld, load_scene
from semkin.sim.scene_file import parse_scene


# --- the corpus ----------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def corpus() -> dict[str, list[Entry]]:
    return {s: load_corpus(s) for s in ("dev", "held")}


def test_every_scene_passes_scene_check() -> None:
    files = sorted((CORPUS_DIR / "scenes").glob("*.yaml"))
    assert len(files) >= 20
    for f in files:
        spec = load_scene(f)  # validates and runs the scene check
        assert spec.name == f.stem


def test_corpus_entries_are_well_formed(corpus: dict[str, list[Entry]]) -> None:
    dev, held = corpus["dev"], corpus["held"]
    assert len(dev) > 500 and len(held) > 200
    ids = Counter(e.id for e in dev + held)
    assert max(ids.values()) == 1, "ids repeat across dev and held"
    for split, entries in corpus.items():
        assert {e.cls for e in entries} == set(CLASSES), f"{split}: not every class is present"
        unknown = sum(_condition(c)[0] not in CONDITIONS for e in entries for c in e.goal)
        assert unknown == 0, f"{split}: {unknown} goal conditions of unknown kind"
        assert all(e.goal for e in entries if e.expect == "ok")
        assert all(not e.goal for e in entries if e.expect != "ok")
        refusals = sum(e.expect != "ok" for e in entries) / len(entries)
        assert 0.10 <= refusals <= 0.30, f"{split}: refusal share {refusals:.2f}"
        phrasings = Counter(e.intent for e in entries)
        few = sum(n < 10 for n in phrasings.values())
        assert few == 0, f"{split}: {few} of {len(phrasings)} intents have fewer than 10 phrasings"
    shared = {e.intent for e in dev} & {e.intent for e in held}
    assert not shared, f"{len(shared)} intents appear in both dev and held"


def test_a_malformed_entry_is_refused_by_name(tmp_path: Path) -> None:
    (tmp_path / "dev").mkdir()
    (tmp_path / "scenes").mkdir()
    shutil.copy(scene_path("a_buttons_07"), tmp_path / "scenes")
    entry = {"id": "t-1", "class": "basic", "intent": "x", "scene": "a_buttons_07", "command": "press red",
             "expect": "ok", "goal": [{"pressed": {"button": "red_button", "times": 1}}]}
    for bad, field in [({"class": "basics"}, "class"), ({"expect": "maybe"}, "expect"),
                       ({"goal": [{"pushed": {"object": "yellow_cube", "direction": "north", "distance_m": 0.05}}]},
                        "direction"), ({"goal": [{"pressed": {"button": "purple_button", "times": 1}}]}, "purple_button"),
                       ({"colour": "red"}, "colour")]:
        (tmp_path / "dev" / "t.yaml").write_text(yaml.safe_dump([{**entry, **bad}]))
        with pytest.raises(CorpusError, match=field):
            load_corpus("dev", tmp_path)
    # held errors name the place, never the entry's text
    (tmp_path / "held").mkdir()
    (tmp_path / "held" / "t.yaml").write_text(yaml.safe_dump([{**entry, "class": "secret-class"}]))
    with pytest.raises(CorpusError) as err:
        load_corpus("held", tmp_path)
    assert "secret" not in str(err.value) and "held/t.yaml entry 1" in str(err.value)


# --- goal conditions on a small ground-truth world ----------------------------------------------------
SCENE = {
    "name": "corpus_bench_test",
    "objects": [
        {"id": "red_cube", "kind": "box", "color": "red", "size": [0.035, 0.035, 0.035], "pose": [0.40, 0.10, 0.0, 0.0]},
        {"id": "blue_cube", "kind": "box", "color": "blue", "size": [0.03, 0.03, 0.03], "pose": [0.40, 0.0, 0.0, 0.0]},
        {"id": "green_cube", "kind": "box", "color": "green", "size": [0.03, 0.03, 0.03], "pose": [0.35, -0.10, 0.0, 0.0]},
        {"id": "plate", "kind": "plate", "color": "white", "size": [0.12, 0.12, 0.006], "pose": [0.55, 0.15, 0.0, 0.0]},
        {"id": "bowl", "kind": "bowl", "color": "gray", "size": [0.10, 0.10, 0.05], "pose": [0.55, -0.05, 0.0, 0.0]},
        {"id": "red_button", "kind": "button", "color": "red", "size": [0.05, 0.05, 0.03], "pose": [0.30, 0.25, 0.0, 0.0]},
        {"id": "blue_button", "kind": "button", "color": "blue", "size": [0.05, 0.05, 0.03], "pose": [0.30, -0.25, 0.0, 0.0]},
        {"id": "board", "kind": "pegboard", "color": "brown", "layout": {"type": "grid", "rows": 2, "cols": 2, "pitch": 0.04},
         "filled": [[0, 0]], "pose": [0.62, -0.22, 0.0, 0.0]},
        {"id": "peg_1", "kind": "peg", "color": "red", "size": [0.015, 0.015, 0.04], "pose": [0.45, -0.25, 0.0, 0.0]},
        {"id": "peg_2", "kind": "peg", "color": "red", "size": [0.015, 0.015, 0.04], "pose": [0.45, -0.30, 0.0, 0.0]},
    ],
}
KEYS = ["red_cube", "blue_cube", "green_cube", "plate", "bowl", "red_button", "blue_button", "board", "peg_1", "peg_2",
        "board#0,0", "board#0,1", "board#1,0", "board#1,1", "board_peg_0_0"]
M = {k: i for i, k in enumerate(KEYS, start=1)}  # hand-made mark ids: what a perfect perception would give


@pytest.fixture(scope="module")
def truth() -> tuple[Any, dict[str, Any]]:
    spec = parse_scene(SCENE)
    world = SimWorld(spec)
    try:
        return spec, world.world_state()
    finally:
        world.close()


def _gt(truth: tuple[Any, dict[str, Any]], steps: list[dict[str, Any]]) -> GroundTruthWorld:
    spec, before = truth
    gt = GroundTruthWorld(spec, before, {i: k for k, i in M.items()})
    if steps:
        assert gt.apply(steps) is None
    return gt


def _place_on_table(gt: GroundTruthWorld, obj: str, xy: Any) -> None:
    """What a place_at step (not a primitive yet) leaves: ``obj`` on the table at ``xy``."""
    mid = M[obj]
    gt.world.lift(mid)
    o = gt.world.objects[mid]
    o.position = np.array([xy[0], xy[1], o.extents[2]])
    gt.world.events.append(Event("place_at", mid))


def pp(a: str, b: str) -> dict[str, Any]:
    return {"primitive": "pick_and_place", "pick_frame": M[a], "place_frame": M[b]}


def press(b: str) -> dict[str, Any]:
    return {"primitive": "button_press", "press": M[b]}


def push(o: str, d: str, m: float) -> dict[str, Any]:
    return {"primitive": "push", "object": M[o], "direction": d, "distance": m}


HOME = {"primitive": "home"}


def check(truth: Any, goal: list[dict[str, Any]], steps: list[dict[str, Any]], ordered: bool = False,
          place: tuple[tuple[str, Any], ...] = ()) -> Any:
    gt = _gt(truth, steps)
    for obj, xy in place:
        _place_on_table(gt, obj, xy)
    return goal_why(goal, ordered, gt)


def test_on_and_bystanders(truth: Any) -> None:
    goal = [{"on": {"object": "red_cube", "target": "plate"}}]
    assert check(truth, goal, [pp("red_cube", "plate")]) is None
    assert "not on/in 'plate'" in check(truth, goal, [pp("red_cube", "bowl")])
    assert "'blue_cube' moved" in check(truth, goal, [pp("red_cube", "plate"), pp("blue_cube", "bowl")])
    assert "'green_cube' moved" in check(truth, goal, [pp("red_cube", "plate"), push("green_cube", "left", 0.05)])
    assert "pressed though" in check(truth, goal, [pp("red_cube", "plate"), press("blue_button")])
    yaml_on = [{True: {"object": "red_cube", "target": "plate"}}]  # a bare `on:` key read by YAML 1.1
    assert check(truth, yaml_on, [pp("red_cube", "plate")]) is None


def test_stacked(truth: Any) -> None:
    goal = [{"stacked": ["red_cube", "blue_cube", "green_cube"]}]
    assert check(truth, goal, [pp("blue_cube", "red_cube"), pp("green_cube", "blue_cube")]) is None
    assert "not on 'red_cube'" in check(truth, goal, [pp("green_cube", "red_cube"), pp("blue_cube", "green_cube")])
    assert "not on 'blue_cube'" in check(truth, goal, [pp("blue_cube", "red_cube")])


def test_pressed_exactly_n_times(truth: Any) -> None:
    goal = [{"pressed": {"button": "red_button", "times": 2}}]
    assert check(truth, goal, [press("red_button"), press("red_button")]) is None
    assert "pressed 1 times, expected 2" in check(truth, goal, [press("red_button")])
    assert "pressed 3 times" in check(truth, goal, [press("red_button")] * 3)
    assert "'blue_button' was pressed" in check(truth, goal, [press("red_button"), press("red_button"), press("blue_button")])


def test_filled_exact_holes_and_order(truth: Any) -> None:
    goal = [{"filled": {"board": "board", "holes": [[0, 1], [1, 0]]}}]
    plan = [pp("peg_1", "board#0,1"), pp("peg_2", "board#1,0")]
    assert check(truth, goal, plan) is None
    assert check(truth, goal, plan[::-1]) is None  # order free unless the entry is ordered
    assert "in order" in check(truth, goal, [pp("peg_1", "board#1,0"), pp("peg_2", "board#0,1")], ordered=True)
    assert check(truth, goal, plan, ordered=True) is None
    assert "missing [(1, 0)]" in check(truth, goal, plan[:1])
    assert "unexpected [(1, 1)]" in check(truth, goal, [*plan[:1], pp("peg_2", "board#1,1")])
    assert "emptied [(0, 0)]" in check(truth, goal, [*plan, pp("board_peg_0_0", "plate")])
    circle = [{"filled": {"board": "board", "holes": [[0, 1]]}}]
    assert "'peg_2' moved" in check(truth, circle, [pp("peg_1", "board#0,1"), pp("peg_2", "plate")])


def test_pushed_in_the_eight_image_directions(truth: Any) -> None:
    for d, canonical in [("left", "left"), ("right", "right"), ("up", "forward"), ("down", "back"),
                         ("up_left", "forward_left"), ("up_right", "forward_right"), ("down_left", "back_left"),
                         ("down_right", "back_right")]:
        goal = [{"pushed": {"object": "red_cube", "direction": d, "distance_m": 0.05}}]
        # The symbolic push effect takes any canonical direction (the template's enum has only four).
        assert check(truth, goal, [push("red_cube", canonical, 0.05)]) is None, d
        assert check(truth, goal, [push("red_cube", canonical, 0.03)]) is not None, d
    goal = [{"pushed": {"object": "red_cube", "direction": "up_left", "distance_m": 0.05}}]
    assert "expected" in check(truth, goal, [push("red_cube", "forward", 0.05)])
    twice = [{"pushed": {"object": "red_cube", "direction": "left", "distance_m": 0.08}}]
    assert check(truth, twice, [push("red_cube", "left", 0.04), push("red_cube", "left", 0.04)]) is None
    # two pushes of one object, each a condition: they add up
    two = [{"pushed": {"object": "red_cube", "direction": "left", "distance_m": 0.05}},
           {"pushed": {"object": "red_cube", "direction": "up", "distance_m": 0.03}}]
    assert check(truth, two, [push("red_cube", "left", 0.05), push("red_cube", "forward", 0.03)], ordered=True) is None
    assert "plus its other pushes" in check(truth, two, [push("red_cube", "left", 0.05)])


def test_positions_named_offset_between(truth: Any) -> None:
    goal = [{"at_location": {"object": "red_cube", "location": "top_left"}}]
    assert check(truth, goal, [], place=(("red_cube", (0.70, 0.33)),)) is None
    assert "(centre), not at top_left" in check(truth, goal, [], place=(("red_cube", (0.50, 0.0)),))
    assert "not on the table" in check(truth, goal, [pp("red_cube", "plate")])
    centre = [{"at_location": {"object": "red_cube", "location": "centre"}}]
    assert check(truth, centre, [], place=(("red_cube", (0.50, 0.0)),)) is None
    # the plate's start is (0.55, 0.15); 8 cm to its right (image) is -y
    off = [{"at_offset": {"object": "red_cube", "from": "plate", "direction": "right", "distance_m": 0.08}}]
    assert check(truth, off, [], place=(("red_cube", (0.55, 0.07)),)) is None
    assert "at offset point" in check(truth, off, [], place=(("red_cube", (0.55, 0.23)),))
    below = [{"at_offset": {"object": "red_cube", "from": "plate", "direction": "down", "distance_m": 0.1}}]
    assert check(truth, below, [], place=(("red_cube", (0.45, 0.15)),)) is None
    mid = [{"between": {"object": "red_cube", "a": "blue_cube", "b": "bowl"}}]  # (0.40, 0) and (0.55, -0.05)
    assert check(truth, mid, [], place=(("red_cube", (0.475, -0.025)),)) is None
    assert "between point" in check(truth, mid, [], place=(("red_cube", (0.40, -0.1)),))
    assert "'green_cube' moved" in check(truth, mid, [], place=(("red_cube", (0.475, -0.025)), ("green_cube", (0.3, 0.3)),))


def test_returned(truth: Any) -> None:
    goal = [{"returned": {"object": "red_cube"}}]
    assert check(truth, goal, [pp("red_cube", "plate")], place=(("red_cube", (0.40, 0.10)),)) is None
    assert "from where it was" in check(truth, goal, [pp("red_cube", "plate")])
    assert "never moved" in check(truth, goal, [press("red_button")])


def test_home_first_last_and_order(truth: Any) -> None:
    first = [{"home": "first"}, {"pressed": {"button": "red_button", "times": 1}}]
    assert check(truth, first, [HOME, press("red_button")], ordered=True) is None
    assert "home first" in check(truth, first, [press("red_button"), HOME], ordered=True)
    last = [{"pressed": {"button": "red_button", "times": 1}}, {"home": "last"}]
    assert check(truth, last, [press("red_button"), HOME], ordered=True) is None
    assert "home last" in check(truth, last, [HOME, press("red_button")])
    seq = [{"pressed": {"button": "red_button", "times": 1}}, {"on": {"object": "red_cube", "target": "plate"}}]
    assert check(truth, seq, [press("red_button"), pp("red_cube", "plate")], ordered=True) is None
    assert "not after condition 1" in check(truth, seq, [pp("red_cube", "plate"), press("red_button")], ordered=True)
    assert check(truth, seq, [pp("red_cube", "plate"), press("red_button")], ordered=False) is None


def test_an_unknown_condition_fails_its_entry(truth: Any) -> None:
    assert check(truth, [{"juggle": {"object": "red_cube"}}], [press("red_button")]) == "unsupported goal condition juggle"


# --- routing and refusals, on a perceived corpus scene --------------------------------------------------
class _Answers:
    """Answers each command with a hand-made instance (to score a router's answers, not the router)."""

    name = "answers"

    def __init__(self, answers: dict[str, TaskInstance]) -> None:
        self.answers = answers

    def route(self, command: str, scene: Any) -> TaskInstance:
        return self.answers[command]


@pytest.fixture(scope="module")
def buttons() -> Any:
    return observe_scene(scene_path("a_buttons_07"))


def _entry(command: str, expect: str = "ok", goal: tuple[dict[str, Any], ...] = (), cls: str = "basic") -> Entry:
    return Entry(f"t-{command}", cls, "t", "a_buttons_07", command, expect, goal)


def test_perceived_scene_matches_ground_truth_and_rules_router_scores(buttons: Any) -> None:
    assert set(buttons.mapping.values()) == set(buttons.ids)
    rules = make_router("rules")
    press_red = ({"pressed": {"button": "red_button", "times": 1}},)
    ok = score_entry(_entry("Press the red button.", goal=press_red), buttons, rules)
    assert ok.correct and not ok.wrong_ok and ok.latency_ms > 0
    wrong = score_entry(_entry("Press the red button.", goal=({"pressed": {"button": "blue_button", "times": 1}},)),
                        buttons, rules)
    assert wrong.wrong_ok and "'blue_button' pressed 0 times" in (wrong.why or "")
    refused = score_entry(_entry("Press the red button.", expect="infeasible"), buttons, rules)
    assert refused.wrong_ok and refused.category == "wrong_ok_refusal"


def test_perception_failures_are_counted_apart(buttons: Any) -> None:
    import dataclasses

    press_red = ({"pressed": {"button": "red_button", "times": 1}},)
    red = next(m for m, k in buttons.mapping.items() if k == "red_button")
    unseen = dataclasses.replace(buttons, mapping={m: k for m, k in buttons.mapping.items() if k != "red_button"},
                                 _gates={})
    out = score_entry(_entry("Press the red button.", goal=press_red), unseen, make_router("rules"))
    assert out.category == "perception" and "no mark with IoU" in (out.perception_why or "") and not out.wrong_ok
    marks = [dataclasses.replace(m, color="black") if m.id == red else m for m in buttons.scene.marks]
    black = dataclasses.replace(buttons, scene=dataclasses.replace(buttons.scene, marks=marks), _gates={})
    assert black.perception_why(["red_button"]) == f"'red_button' (red button) is seen as a black button (mark {red})"
    row = summarize([out])["overall"]
    assert row["perception_failures"] == 1 and row["translation_count"] == "0/0" and row["translation_accuracy"] is None


def test_refusal_scoring(buttons: Any) -> None:
    red = next(m for m, k in buttons.mapping.items() if k == "red_button")
    answers = {"a": TaskInstance.clarify("which button?", [red]), "b": TaskInstance.infeasible("no juggling"),
               "c": TaskInstance(status="ok", steps=[{"primitive": "button_press", "press": red}]),
               "d": TaskInstance.infeasible("cannot"), "e": TaskInstance(status="ok", steps=[{"primitive": "button_press", "press": 999}])}
    router = _Answers(answers)
    outs = [score_entry(_entry("a", "clarify"), buttons, router),  # exact
            score_entry(_entry("b", "clarify"), buttons, router),  # refused, not the exact status
            score_entry(_entry("c", "infeasible"), buttons, router),  # wrong ok
            score_entry(_entry("d", "ok", ({"pressed": {"button": "red_button", "times": 1}},)), buttons, router),
            score_entry(_entry("e", "ok", ({"pressed": {"button": "red_button", "times": 1}},)), buttons, router)]
    assert [o.why is None for o in outs] == [True, True, False, False, False]
    assert [o.wrong_ok for o in outs] == [False, False, True, False, True]
    assert outs[3].category == "refused" and outs[4].category == "wrong_ok_invalid"
    row = summarize(outs)["overall"]
    assert row["refusal_count"] == "2/3" and row["exact_status_count"] == "1/3"
    assert row["translation_count"] == "0/2" and row["wrong_ok"] == 2 and row["wrong_ok_on_refusals"] == 1
    assert row["refused_ok"] == 1 and row["perception_failures"] == 0


def _tiny_corpus(root: Path) -> None:
    (root / "scenes").mkdir()
    shutil.copy(scene_path("a_buttons_07"), root / "scenes")
    entries = [{"id": f"t-{k}", "class": "repetition", "intent": "secret-intent", "scene": "a_buttons_07",
                "command": f"zzsecret press the green button {n} times", "expect": "ok",
                "goal": [{"pressed": {"button": "green_button", "times": n}}]} for k, n in enumerate((1, 2))]
    entries.append({"id": "t-9", "class": "basic", "intent": "secret-refusal", "scene": "a_buttons_07",
                    "command": "zzsecret juggle the cubes", "expect": "infeasible"})
    for split in ("dev", "held"):
        (root / split).mkdir()
        (root / split / "t.yaml").write_text(yaml.safe_dump(entries))


def test_held_results_carry_no_entry_text(tmp_path: Path) -> None:
    _tiny_corpus(tmp_path)
    held = run_corpus_bench("held", seed=3, root=tmp_path)
    text = json.dumps(held)
    assert "secret" not in text and "t-9" not in text and "failures" not in held
    assert held["seed"] == 3 and held["entries"] == 3 and held["overall"]["expect_refusal"] == 1
    conds = held["overall"]["by_condition"]
    assert conds["pressed"].endswith("/2") and conds["needs_place_at"] == 0 and "scorer_error" not in held["overall"]["outcomes"]
    assert set(held["budgets"]) == {"translation_accuracy", "translation_per_class", "wrong_ok", "refusal_correctness",
                                    "median_latency_ms"}
    dev = run_corpus_bench("dev", seed=3, root=tmp_path)
    assert dev["overall"] == held["overall"] | {"latency_ms": dev["overall"]["latency_ms"]}
    assert all("secret" in f["command"] for f in dev["failures"])


def test_cli_corpus_option(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from typer.testing import CliRunner

    from semkin.bench import corpus_bench
    from semkin.cli import app
    from semkin.core.errors import SemkinError

    r = CliRunner().invoke(app, ["bench", "router", "--corpus", "nope"])
    assert isinstance(r.exception, SemkinError) and "dev, held" in str(r.exception)
    _tiny_corpus(tmp_path)
    monkeypatch.setattr(corpus_bench, "CORPUS_DIR", tmp_path)
    r = CliRunner().invoke(app, ["bench", "router", "--corpus", "held", "--json", "--seed", "5"])
    assert r.exit_code == 0, r.output
    res = json.loads(r.stdout)
    assert res["corpus"] == "held" and res["seed"] == 5 and res["entries"] == 3 and "secret" not in r.stdout
    r = CliRunner().invoke(app, ["bench", "router", "--corpus", "dev"])
    assert r.exit_code == 0 and "budgets" in r.stdout and "overall" in r.stdout


def test_corpus_scenes_are_observed_with_the_workspace_scan(tmp_path: Any) -> None:
    # A block near the workspace's left edge (y 0.37 m) is outside the observe view: the scan (the
    # product's default, and the bench's) sees and matches it; one view does not.
    import yaml

    scene = {"objects": [
        {"id": "edge_cube", "kind": "box", "color": "red", "size": [0.04, 0.04, 0.04], "pose": [0.5, 0.37, 0.0, 0.0]},
        {"id": "plate", "kind": "plate", "color": "blue", "size": [0.12, 0.12, 0.01], "pose": [0.45, -0.05, 0.0, 0.0]},
    ]}
    path = tmp_path / "edge.yaml"
    path.write_text(yaml.safe_dump(scene))
    scanned = observe_scene(path)
    assert scanned.truth is not None and len(scanned.scene.views) > 1
    assert set(scanned.mapping.values()) == {"edge_cube", "plate"}
    assert scanned.perception_why(["edge_cube", "plate"]) is None
    single = observe_scene(path, views=1)
    assert "edge_cube" not in single.mapping.values()
    assert single.perception_why(["edge_cube"]) is not None
