"""``semkin bench router --corpus dev|held``: a router scored on the independent command corpus.

The corpus (``semkin/bench/corpus/``, format in its README) holds commands written by people who
never read the router, each with its scene file and its symbolic goal or expected refusal. For
each scene the simulator builds the table, the arm goes to the observe pose and objects settle
(as in the paper study), and the real perception pipeline sees the wrist frame; its marks are
matched to ground truth as in the paper study's perception gate (IoU >= 0.5 against the
simulator's segmentation, holes by position and index). Each entry is then routed against that
perceived scene and scored:

- ``expect: ok``: the router answered ok, the instance validates against the scene
  (:class:`~semkin.semantics.InstanceSchema`), and, applied to the ground-truth symbolic world
  (:class:`~semkin.bench.paper.GroundTruthWorld`, with the primitives' own effects), every goal
  condition holds and nothing else changed (no object the goal does not name moved, no button the
  goal does not name was pressed, no other hole filled). An entry whose referred objects
  perception did not match (no mark, or a mark of the wrong shape or colour name) is a
  *perception failure*, counted apart (not in the router's score);
  one whose referred marks matched but whose frames are more than 1 cm off (the paper study's
  stricter gate, which matters for execution) is scored and counted in ``frame_errors``.
- ``expect: clarify | infeasible``: the refusal is correct when the router answers clarify or
  infeasible; whether the exact status matched is reported beside it.
- **wrong ok**: the router said ok and the goal is not met, or said ok where a refusal was
  expected. The worst outcome, counted separately.

Goal conditions whose primitive does not exist yet (``place_at``: at_location, at_offset,
between, returned) are still evaluated on the symbolic state, so a router cannot pass them today:
that is the measurement. A condition this module does not know fails its entry with "unsupported
goal condition X"; nothing is skipped.

Held entries are never printed: only aggregate figures (counts, rates per class) are reported for
``held``; loading errors there name the file and the entry's position, never its text.
"""

from __future__ import annotations

import logging
import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from semkin.bench import goals as G
from semkin.bench.goals import LOCATIONS
from semkin.core.directions import canonical
from semkin.core.errors import SemkinError, choices

log = logging.getLogger(__name__)

CORPUS_DIR = Path(__file__).parent / "corpus"
SPLITS = ("dev", "held")
CLASSES = ("basic", "quantified", "arrangements", "positions", "filters", "repetition", "conditionals", "discourse",
           "pegboard")
EXPECTS = ("ok", "clarify", "infeasible")
ENTRY_KEYS = ("id", "class", "intent", "scene", "command", "expect", "goal", "ordered", "note")
REQUIRED_KEYS = ("id", "class", "intent", "scene", "command", "expect")
CONDITIONS = ("on", "stacked", "pressed", "filled", "pushed", "at_location", "at_offset", "between", "returned", "home")
#: Image directions of the corpus (up = world +x, right = world -y).
DIRECTIONS = ("left", "right", "up", "down", "up_left", "up_right", "down_left", "down_right")
#: The named table locations and the tolerances are those of the benches' one goal vocabulary
#: (:mod:`semkin.bench.goals`): a push within max(1 cm, 15 %) along and 1 cm sideways, a place at an
#: offset or between within 2 cm, "put it back" within 1 cm, bystanders within 2 cm and 15 deg.
#: Issue 13's budgets (held split).
BUDGETS = {"translation_accuracy_min": 0.95, "translation_per_class_min": 0.90, "wrong_ok_max": 0,
           "refusal_correctness_min": 0.98, "median_latency_ms_max": 10.0}


class CorpusError(SemkinError):
    """A corpus file or entry is malformed (names the file, the entry and the field)."""


@dataclass(frozen=True)
class Entry:
    """One corpus entry (see the corpus README)."""

    id: str
    cls: str
    intent: str
    scene: str
    command: str
    expect: str
    goal: tuple[dict[str, Any], ...] = ()
    ordered: bool = False
    note: str = ""
    split: str = "dev"
    source: str = ""

    def referred(self) -> list[str]:
        """Ground-truth objects the goal names (holes as ``"<board>#<index>"``), for the perception gate."""
        out: list[str] = []
        for cond in self.goal:
            name, arg = _condition(cond)
            if name == "stacked":
                out += list(arg)
            elif name == "filled":
                out += [f"{arg['board']}#{','.join(str(i) for i in _hole(h))}" for h in arg["holes"]]
            elif isinstance(arg, dict):
                out += [str(arg[k]) for k in ("object", "target", "button", "from", "a", "b") if k in arg]
        return list(dict.fromkeys(out))


def _condition(cond: Mapping[Any, Any]) -> tuple[str, Any]:
    """A goal condition's name and argument (YAML 1.1 reads a bare ``on`` key as ``True``)."""
    (k, v), = cond.items()
    return ("on" if k is True else str(k)), v


def _hole(v: Any) -> tuple[int, ...]:
    return tuple(int(i) for i in v) if isinstance(v, list | tuple) else (int(v),)


# --- loading ----------------------------------------------------------------------------------------
def scene_path(stem: str, root: Path = CORPUS_DIR) -> Path:
    return root / "scenes" / f"{stem}.yaml"


def load_corpus(split: str, root: Path = CORPUS_DIR) -> list[Entry]:
    """Every entry of ``split`` (``dev`` or ``held``), validated (fields, goal conditions, names
    against the scene). Errors in ``held`` name the file and the entry's position only."""
    if split not in SPLITS:
        raise CorpusError(f"unknown corpus split {split!r}; splits: {choices(SPLITS)}")
    files = sorted((root / split).glob("*.yaml"))
    if not files:
        raise CorpusError(f"no corpus files (*.yaml) in {str(root / split)!r}")
    from semkin.sim.scene_file import load_scene

    specs: dict[str, set[str]] = {}
    out: list[Entry] = []
    seen: set[str] = set()
    for f in files:
        data = yaml.load(f.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        if not isinstance(data, list):
            raise CorpusError(f"{split}/{f.name}: a corpus file is a list of entries, got {type(data).__name__}")
        for k, raw in enumerate(data, start=1):
            where = f"{split}/{f.name} entry {k}" + (f" ({raw.get('id')!r})" if split == "dev" and isinstance(raw, dict) else "")
            e = _entry(raw, where, split, f.name, reveal=split == "dev")
            if e.id in seen:
                raise CorpusError(f"{where}: duplicate id" + (f" {e.id!r}" if split == "dev" else ""))
            seen.add(e.id)
            if e.scene not in specs:
                p = scene_path(e.scene, root)
                if not p.is_file():
                    raise CorpusError(f"{where}: field 'scene': no scene file " + (f"{p.name!r}" if split == "dev" else "")
                                      + f" in {str(root / 'scenes')!r}")
                specs[e.scene] = _names(load_scene(p))
            for ref in e.referred():
                if ref not in specs[e.scene]:
                    raise CorpusError(f"{where}: the goal names " + (f"{ref!r}, " if split == "dev" else "an object or hole ")
                                      + "which is not in its scene")
            out.append(e)
    return out


def _entry(raw: Any, where: str, split: str, source: str, reveal: bool) -> Entry:
    def bad(field_: str, value: Any, valid: Sequence[str] | None = None) -> CorpusError:
        shown = f" {str(value)[:60]!r}" if reveal else ""
        return CorpusError(f"{where}: field {field_!r}{shown} is invalid" + (f"; valid: {choices(valid)}" if valid else ""))

    if not isinstance(raw, dict):
        raise CorpusError(f"{where}: an entry is a mapping with keys {choices(ENTRY_KEYS)}")
    for key in raw:
        if key not in ENTRY_KEYS:
            raise bad(str(key), key, ENTRY_KEYS)
    for key in REQUIRED_KEYS:
        if not isinstance(raw.get(key), str) or not raw[key].strip():
            raise CorpusError(f"{where}: missing or empty field {key!r}")
    if raw["class"] not in CLASSES:
        raise bad("class", raw["class"], CLASSES)
    if raw["expect"] not in EXPECTS:
        raise bad("expect", raw["expect"], EXPECTS)
    goal = raw.get("goal")
    if raw["expect"] == "ok":
        if not isinstance(goal, list) or not goal:
            raise CorpusError(f"{where}: an 'ok' entry needs a non-empty 'goal' list")
        for cond in goal:
            _check_condition(cond, bad)
    elif goal:
        raise CorpusError(f"{where}: a {raw['expect']!r} entry has no goal")
    ordered = raw.get("ordered", False)
    if not isinstance(ordered, bool):
        raise bad("ordered", ordered)
    note = raw.get("note") or ""
    if not isinstance(note, str):
        raise bad("note", note)
    return Entry(raw["id"], raw["class"], raw["intent"], raw["scene"], raw["command"], raw["expect"],
                 tuple(goal or ()), ordered, note, split, source)


def _check_condition(cond: Any, bad: Callable[..., CorpusError]) -> None:
    if not isinstance(cond, dict) or len(cond) != 1:
        raise bad("goal", cond)
    name, arg = _condition(cond)
    if name not in CONDITIONS:
        return  # scored as "unsupported goal condition" (a failure), never skipped

    def keys(*ks: str) -> dict[str, Any]:
        if not isinstance(arg, dict) or set(arg) != set(ks):
            raise bad(f"goal.{name}", arg, ks)
        return arg

    def direction_distance(a: dict[str, Any]) -> None:
        if a["direction"] not in DIRECTIONS:
            raise bad(f"goal.{name}.direction", a["direction"], DIRECTIONS)
        if not isinstance(a["distance_m"], int | float) or not 0 < a["distance_m"] < 1:
            raise bad(f"goal.{name}.distance_m", a["distance_m"])

    if name == "on":
        keys("object", "target")
    elif name == "stacked":
        if not isinstance(arg, list) or len(arg) < 2 or not all(isinstance(a, str) for a in arg):
            raise bad("goal.stacked", arg)
    elif name == "pressed":
        a = keys("button", "times")
        if not isinstance(a["times"], int) or a["times"] < 1:
            raise bad("goal.pressed.times", a["times"])
    elif name == "filled":
        a = keys("board", "holes")
        if not isinstance(a["holes"], list) or not a["holes"]:
            raise bad("goal.filled.holes", a["holes"])
    elif name == "pushed":
        direction_distance(keys("object", "direction", "distance_m"))
    elif name == "at_location":
        a = keys("object", "location")
        if a["location"] not in LOCATIONS:
            raise bad("goal.at_location.location", a["location"], tuple(LOCATIONS))
    elif name == "at_offset":
        direction_distance(keys("object", "from", "direction", "distance_m"))
    elif name == "between":
        keys("object", "a", "b")
    elif name == "returned":
        keys("object")
    elif name == "home" and arg not in ("first", "last"):
        raise bad("goal.home", arg, ("first", "last"))


def _names(spec: Any) -> set[str]:
    """What a goal may name in a scene: object ids (seated pegs too) and holes ``"<board>#<index>"``."""
    from semkin.bench.scenarios import all_objects, gt_holes

    return {o.id for o in all_objects(spec)} | set(gt_holes(spec))


# --- one scene, seen by the real pipeline --------------------------------------------------------------
@dataclass
class SceneTruth:
    """A corpus scene built in the simulator and perceived once: the ground truth of that frame
    and the marks matched to it."""

    spec: Any
    before: dict[str, Any]
    scene: Any  # PerceivedScene
    seg: np.ndarray
    ids: list[str]
    mapping: dict[int, str]
    perceive_ms: float
    schema: Any = None
    #: The scan's per-view ground truth (``semkin.bench.paper._TruthCamera``); None for one view.
    truth: Any = None
    _gates: dict[tuple[str, ...], str | None] = field(default_factory=dict)

    def perception_why(self, referred: Sequence[str]) -> str | None:
        """Why perception fails an entry referring to ``referred``: one of them got no matching mark,
        or its mark has the wrong shape or colour name (what a router reads it by). None: every one
        is seen as what it is, so the router can be scored."""
        from semkin.bench.paper import FRAME_TOL_M, IOU_MIN, KIND_SHAPE
        from semkin.bench.scenarios import all_objects

        by_object = {v: k for k, v in self.mapping.items()}
        objects = {o.id: o for o in all_objects(self.spec)}
        for ref in referred:
            if ref not in by_object:
                if "#" in ref:
                    return f"hole {ref.split('#')[1]} of {ref.split('#')[0]!r} got no mark within {FRAME_TOL_M * 100:.0f} cm with its index"
                return f"{ref!r} got no mark with IoU >= {IOU_MIN}"
            if "#" in ref:
                continue
            m, o = self.scene.mark(by_object[ref]), objects[ref]
            shape = KIND_SHAPE.get(o.kind, o.kind)
            color = o.color if isinstance(o.color, str) else m.color
            if m.shape != shape or m.color != color:
                return f"{ref!r} ({color} {shape}) is seen as a {m.color} {m.shape} (mark {m.id})"
        return None

    def frame_why(self, referred: Sequence[str]) -> str | None:
        """The paper study's stricter gate: also every referred mark's frame within 1 cm of the true
        top centre (reported beside the score, not part of it: the symbolic check reads ground truth)."""
        from semkin.bench.paper import _perception_gate, _sightings
        from semkin.bench.scenarios import Trial

        key = tuple(referred)
        if key not in self._gates:
            trial = Trial("corpus", 0, 0, {}, "", list(referred), [])
            self._gates[key] = _perception_gate(trial, self.spec, self.before, self.scene,
                                                    _sightings(self.scene, self.seg, self.ids, self.truth))[1]
        return self._gates[key]


#: How the corpus bench observes a scene: the product's default, the workspace scan.
CORPUS_VIEWS = "auto"


def observe_scene(path: Path, views: int | str = CORPUS_VIEWS) -> SceneTruth:
    """Build ``path`` in the simulator, settle at the observe pose, observe as ``semkin run`` does
    (``views``: the workspace scan by default; 1: the observe view's one frame), and match marks to
    ground truth (as ``semkin.bench.paper.run_trial`` does: a fused mark by its sightings on each
    view's own frame). The corpus's scenes use the whole table, so one view would miss or cut
    objects the commands name."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    from semkin.app.scan import ScanConfig, Scanner
    from semkin.bench.paper import _perception_gate, _sightings, _TruthCamera
    from semkin.bench.scenarios import Trial
    from semkin.execution.sim import SimBackend, SimCamera
    from semkin.semantics import InstanceSchema
    from semkin.sim import SimWorld, load_scene

    spec = load_scene(path)
    world = SimWorld(spec)
    try:
        world.reset(q=world.robot.named_pose("observe"))
        world.run_for(0.5)  # let objects settle before the robot looks
        seg, ids = world.segmentation()
        before = world.world_state()
        backend, camera = SimBackend(world), SimCamera(world)
        scanner = Scanner(backend, camera, config=ScanConfig(views=views))  # type: ignore[arg-type]
        truth = _TruthCamera(camera, frames=len(scanner.plan.views)) if not scanner.plan.single else None
        with backend, camera:
            t0 = time.perf_counter()
            scene = scanner.scan()
            ms = (time.perf_counter() - t0) * 1000
    finally:
        world.close()
    mapping, _ = _perception_gate(Trial("corpus", 0, 0, {}, "", [], []), spec, before, scene,
                                   _sightings(scene, seg, ids, truth))
    return SceneTruth(spec, before, scene, seg, ids, mapping, ms, InstanceSchema(scene), truth=truth)


# --- scoring a goal on the ground-truth symbolic world ----------------------------------------------------
def goal_why(goal: Sequence[Mapping[Any, Any]], ordered: bool, gt: Any) -> str | None:
    """None when the plan already applied to ``gt`` (a :class:`~semkin.bench.paper.GroundTruthWorld`)
    reaches every condition of ``goal`` (in order when ``ordered``) and moved no bystander
    (:func:`semkin.bench.goals.bystanders`); otherwise why not. The conditions are parsed into the
    benches' one typed vocabulary (:func:`semkin.bench.goals.from_corpus`) and scored by it."""
    for cond in goal:
        name, _arg = _condition(cond)
        if name not in CONDITIONS:
            return f"unsupported goal condition {name}"
    typed = [G.from_corpus(c, ordered) for c in goal]
    totals = G.push_totals(typed)
    spans: list[tuple[int, int]] = []
    for g in typed:
        if isinstance(g, G.Home) and not gt.world.events:
            return "the plan does nothing"
        why = G.why_one(g, gt, totals)
        if why:
            return why
        spans.append(_span_of(g, gt))
    if ordered:
        for k in range(1, len(spans)):
            if spans[k][0] <= spans[k - 1][1]:
                a, b = (_condition(goal[k - 1])[0], _condition(goal[k])[0])
                return (f"goal condition {k + 1} ({b}) is reached at step {spans[k][0] + 1}, not after condition {k} "
                        f"({a}, step {spans[k - 1][1] + 1})")
    return G.bystanders(typed, gt).why(gt)


def _events_of(events: Sequence[Any], mid: int | None, kinds: Sequence[str] | None = None) -> list[int]:
    return [i for i, e in enumerate(events) if (mid is None or e.object == mid) and (kinds is None or e.kind in kinds)]


def _canonical_or_none(direction: str | None) -> str | None:
    try:
        return canonical(str(direction))
    except SemkinError:
        return None


def _span(idx: list[int]) -> tuple[int, int]:
    return (idx[0], idx[-1]) if idx else (-1, -1)


def _span_of(g: G.Goal, gt: Any) -> tuple[int, int]:
    """The first and last plan step (0-based) that work towards ``g`` (for ``ordered`` entries)."""
    events = gt.world.events
    if isinstance(g, G.Home):
        return (0, 0) if g.when == "first" else (len(events) - 1, len(events) - 1)
    if isinstance(g, G.Pressed):
        return _span(_events_of(events, gt.by_key.get(g.button), ("press",)))
    if isinstance(g, G.Filled):
        holes = {gt.by_key.get(G.hole_key(g.board, h)) for h in g.holes} - {None}
        return _span([i for i, e in enumerate(events) if e.target in holes])
    if isinstance(g, G.Stacked):
        mids = [gt.by_key.get(o) for o in g.objects]
        return _span(sorted(i for lo, up in zip(mids, mids[1:], strict=False) for i in _events_of(events, up)
                            if events[i].target == lo))
    o = getattr(g, "object", None)
    mine = _events_of(events, gt.by_key.get(o)) if o is not None else []
    span = (mine[-1], mine[-1]) if mine else (-1, -1)  # at the last event that moved the object there
    if isinstance(g, G.OnTop):
        onto = [i for i in mine if events[i].target == gt.by_key.get(g.target)]
        return (onto[-1], onto[-1]) if onto else span
    if isinstance(g, G.PushedBy):  # the pushes of this condition (its direction)
        way = canonical(g.direction)
        return _span([i for i in mine if events[i].kind == "push" and _canonical_or_none(events[i].direction) == way])
    return span


# --- the bench ------------------------------------------------------------------------------------------
@dataclass
class Outcome:
    entry: Entry
    status: str | None  # the router's status (None: it raised)
    latency_ms: float
    perception_why: str | None = None
    frame_why: str | None = None  # a referred mark's frame > 1 cm off (reported, still scored)
    why: str | None = None  # None: correct
    wrong_ok: bool = False
    category: str = "passed"
    answer: str = ""
    reason: str = ""  # the router's reason when it refused

    @property
    def correct(self) -> bool:
        return self.why is None and self.perception_why is None


def score_entry(e: Entry, truth: SceneTruth, router: Any) -> Outcome:
    """Route ``e`` against its perceived scene and score it."""
    from semkin.bench.paper import GroundTruthWorld
    from semkin.semantics import InstanceValidationError

    t0 = time.perf_counter()
    try:
        inst = router.route(e.command, truth.scene)
    except Exception as ex:  # a router that raises scores as wrong; the bench goes on
        ms = (time.perf_counter() - t0) * 1000
        return Outcome(e, None, ms, why=f"router raised {type(ex).__name__}: {str(ex)[:200]}", category="router_error")
    ms = (time.perf_counter() - t0) * 1000
    answer = _answer(inst)
    out = Outcome(e, inst.status, ms, answer=answer, reason=inst.reason)
    if e.expect != "ok":
        if inst.status == "ok":
            out.why, out.wrong_ok, out.category = f"expected {e.expect}, the router answered ok", True, "wrong_ok_refusal"
        return out
    out.perception_why = truth.perception_why(e.referred())
    out.frame_why = truth.frame_why(e.referred()) if out.perception_why is None else None
    if out.perception_why is not None:
        out.why, out.category = f"perception: {out.perception_why}", "perception"
        return out
    if inst.status != "ok":
        out.why, out.category = f"router answered {inst.status}: {inst.reason[:200]}", "refused"
        return out
    out.wrong_ok = True
    try:
        valid = truth.schema.validate(inst)
    except InstanceValidationError as ex:
        out.why, out.category = f"invalid instance: {str(ex)[:200]}", "wrong_ok_invalid"
        return out
    try:
        gt = GroundTruthWorld(truth.spec, truth.before, truth.mapping)
        why = gt.apply([s.model_dump() for s in valid.steps])
        if why is None:
            why = goal_why(e.goal, e.ordered, gt)
            if why is not None and why.startswith("unsupported goal condition"):
                out.wrong_ok, out.category = False, "unsupported"
    except Exception as ex:  # a defect of this scorer: counted in its own category, never as the router's
        out.why, out.wrong_ok, out.category = f"scorer error {type(ex).__name__}: {str(ex)[:200]}", False, "scorer_error"
        return out
    if why is not None:
        out.why = why
        if out.category == "passed":
            out.category = "wrong_ok_goal"
        return out
    out.wrong_ok = False
    return out


def _answer(inst: Any) -> str:
    if inst.status != "ok":
        return f"{inst.status}: {inst.reason[:120]}"
    return "ok: " + "; ".join(str(s) for s in inst.steps)


def run_corpus_bench(split: str = "dev", router: Any = None, seed: int = 0, root: Path | None = None,
                     max_failures: int = 30, progress: Callable[[int, int], None] | None = None,
                     views: int | str = CORPUS_VIEWS) -> dict[str, Any]:
    """Route every entry of ``split`` and score it; return the summary (per class and overall).
    ``seed`` shuffles the order entries are routed in (a router must not depend on it); ``views``:
    how each scene is observed (:func:`observe_scene`)."""
    from semkin.semantics import make_router

    root = CORPUS_DIR if root is None else root
    router = router or make_router("rules")
    t0 = time.perf_counter()
    entries = load_corpus(split, root)
    truths: dict[str, SceneTruth] = {}
    for stem in sorted({e.scene for e in entries}):
        truths[stem] = observe_scene(scene_path(stem, root), views)
    perceive_s = time.perf_counter() - t0
    order = np.random.default_rng(seed).permutation(len(entries))
    outcomes: list[Outcome | None] = [None] * len(entries)
    for n, k in enumerate(order, 1):
        e = entries[int(k)]
        outcomes[int(k)] = score_entry(e, truths[e.scene], router)
        if progress:
            progress(n, len(entries))
    done = [o for o in outcomes if o is not None]
    res: dict[str, Any] = {"bench": "router_corpus", "corpus": split, "router": getattr(router, "name", str(router)),
                           "seed": seed, "views": views, "entries": len(done), "scenes": len(truths),
                           "perceive_s": round(perceive_s, 1), "wall_s": round(time.perf_counter() - t0, 1)}
    table = summarize(done)
    res["overall"] = table.pop("overall")
    res["overall"]["by_condition"] = by_condition(done)
    res["classes"] = table
    res["budgets"] = budgets(res["overall"], table)
    if split == "dev":
        res["refusal_reasons"] = refusal_reasons(done)
        res["failures"] = failures(done, max_failures)
    return res


#: Goal conditions no shipped primitive can reach yet (they need ``place_at``).
NEEDS_PLACE_AT = ("at_location", "at_offset", "between", "returned")


def by_condition(outs: Sequence[Outcome]) -> dict[str, Any]:
    """Translation per goal-condition kind: of the expect-ok entries (perception passed) whose goal
    has that kind, how many were right; ``needs_place_at``: entries with a condition only a
    ``place_at`` primitive can reach (the ceiling a router has today is 1 minus their share)."""
    seen = [o for o in outs if o.entry.expect == "ok" and o.perception_why is None]
    out: dict[str, Any] = {}
    for name in CONDITIONS:
        group = [o for o in seen if any(_condition(c)[0] == name for c in o.entry.goal)]
        if group:
            out[name] = f"{sum(o.correct for o in group)}/{len(group)}"
    out["needs_place_at"] = sum(any(_condition(c)[0] in NEEDS_PLACE_AT for c in o.entry.goal) for o in seen)
    return out


def refusal_reasons(outs: Sequence[Outcome], top: int = 12) -> dict[str, int]:
    """The most common reasons the router refused an expect-ok entry (quoted words elided; dev only)."""
    import re

    counts: dict[str, int] = {}
    for o in outs:
        if o.category == "refused":
            r = re.sub(r"'[^']*'", "'..'", o.reason).split(";")[0]
            r = f"{o.status}: " + re.sub(r"\d+", "N", r).strip()[:90]
            counts[r] = counts.get(r, 0) + 1
    return dict(sorted(counts.items(), key=lambda kv: -kv[1])[:top])


def _rate(a: int, b: int) -> float | None:
    return round(a / b, 4) if b else None


def _group(outs: Sequence[Outcome]) -> dict[str, Any]:
    ok = [o for o in outs if o.entry.expect == "ok"]
    seen = [o for o in ok if o.perception_why is None]
    ref = [o for o in outs if o.entry.expect != "ok"]
    lat = np.array([o.latency_ms for o in outs] or [math.nan])
    cats: dict[str, int] = {}
    for o in outs:
        cats[o.category] = cats.get(o.category, 0) + 1
    t_ok = sum(o.correct for o in seen)
    r_ok = sum(o.status in ("clarify", "infeasible") for o in ref)
    exact = sum(o.status == o.entry.expect for o in ref)
    return {
        "n": len(outs), "expect_ok": len(ok), "expect_refusal": len(ref),
        "translation_accuracy": _rate(t_ok, len(seen)), "translation_count": f"{t_ok}/{len(seen)}",
        "refusal_correctness": _rate(r_ok, len(ref)), "refusal_count": f"{r_ok}/{len(ref)}",
        "exact_status": _rate(exact, len(ref)), "exact_status_count": f"{exact}/{len(ref)}",
        "wrong_ok": sum(o.wrong_ok for o in outs),
        "wrong_ok_on_refusals": sum(o.wrong_ok for o in ref),
        "refused_ok": sum(o.entry.expect == "ok" and o.perception_why is None and o.status in ("clarify", "infeasible")
                          for o in ok),
        "perception_failures": len(ok) - len(seen),
        "frame_errors": sum(o.frame_why is not None for o in seen),
        "latency_ms": {"median": round(float(np.median(lat)), 3), "p95": round(float(np.percentile(lat, 95)), 3)},
        "outcomes": dict(sorted(cats.items())),
    }


def summarize(outs: Sequence[Outcome]) -> dict[str, Any]:
    table = {c: _group([o for o in outs if o.entry.cls == c]) for c in CLASSES if any(o.entry.cls == c for o in outs)}
    table["overall"] = _group(outs)
    return table


def budgets(overall: Mapping[str, Any], classes: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
    """Issue 13's budgets beside the measured figures (they bind on ``held``)."""
    per = {c: row["translation_accuracy"] for c, row in classes.items() if row["translation_accuracy"] is not None}
    low = {c: v for c, v in per.items() if v < BUDGETS["translation_per_class_min"]}
    t, r, m = overall["translation_accuracy"], overall["refusal_correctness"], overall["latency_ms"]["median"]
    return {
        "translation_accuracy": {"budget": f">= {BUDGETS['translation_accuracy_min']}", "measured": t,
                                 "met": t is not None and t >= BUDGETS["translation_accuracy_min"]},
        "translation_per_class": {"budget": f">= {BUDGETS['translation_per_class_min']}", "below": low, "met": not low},
        "wrong_ok": {"budget": f"= {BUDGETS['wrong_ok_max']}", "measured": overall["wrong_ok"],
                     "met": overall["wrong_ok"] <= BUDGETS["wrong_ok_max"]},
        "refusal_correctness": {"budget": f">= {BUDGETS['refusal_correctness_min']}", "measured": r,
                                "met": r is not None and r >= BUDGETS["refusal_correctness_min"]},
        "median_latency_ms": {"budget": f"<= {BUDGETS['median_latency_ms_max']}", "measured": m,
                              "met": m <= BUDGETS["median_latency_ms_max"]},
    }


def failures(outs: Sequence[Outcome], limit: int = 30) -> list[dict[str, Any]]:
    """Up to ``limit`` failures (dev only), wrong ok first, then taken in turn from each class."""
    bad = [o for o in outs if not o.correct]
    bad.sort(key=lambda o: not o.wrong_ok)
    by_cls: dict[str, list[Outcome]] = {}
    for o in bad:
        by_cls.setdefault(o.entry.cls, []).append(o)
    picked: list[Outcome] = []
    while len(picked) < limit and any(by_cls.values()):
        for c in list(by_cls):
            if by_cls[c] and len(picked) < limit:
                picked.append(by_cls[c].pop(0))
    return [{"id": o.entry.id, "class": o.entry.cls, "command": o.entry.command, "expect": o.entry.expect,
             "answer": o.answer[:300], "wrong_ok": o.wrong_ok, "why": (o.why or "")[:300]} for o in picked]


def table_rows(res: Mapping[str, Any]) -> list[list[str]]:
    """Rows for the CLI's table: class, n, translation, refusal, exact, wrong ok, perception failures, latency."""
    def pct(v: float | None) -> str:
        return "n/a" if v is None else f"{100 * v:.1f}%"

    rows = []
    for name, row in [*res["classes"].items(), ("overall", res["overall"])]:
        rows.append([name, str(row["n"]), f"{pct(row['translation_accuracy'])} ({row['translation_count']})",
                     f"{pct(row['refusal_correctness'])} ({row['refusal_count']})",
                     f"{pct(row['exact_status'])} ({row['exact_status_count']})", str(row["wrong_ok"]),
                     str(row["perception_failures"]),
                     f"{row['latency_ms']['median']:.2f} / {row['latency_ms']['p95']:.2f}"])
    return rows
