"""Fuzz: 10,000+ mutated task instances through the one validation path (issue 14).

A seeded mutator takes valid instances and swaps types, writes digits in other scripts, inserts huge
numbers, NaN and infinities, wraps values in lists and dicts, drops and adds keys and steps. Each
mutant must either raise InstanceValidationError or come back as an instance that an independent,
deliberately simple checker (below) agrees is valid. Nothing else may be raised.
"""

from __future__ import annotations

import copy
import math
import random
from typing import Any

from semkin.library import SymbolicError, SymbolicWorld
from semkin.semantics import InstanceSchema, InstanceValidationError, Step
from semkin.semantics.vlm import labels_to_ids, points_to_marks
from tests.semantics.scenes import demo_scene, tabletop_scene

SEED = 14
N = 10_500

SEEDS_BY_SCENE = {
    "demo": (demo_scene(), [
        {"status": "ok", "reason": "", "reasoning": "press then home",
         "steps": [{"primitive": "button_press", "press": 1}, {"primitive": "home"}]},
        {"status": "ok", "steps": [{"primitive": "pick_and_place", "pick_frame": 30, "place_frame": 6},
                                   {"primitive": "push", "object": 2, "direction": "left", "distance": 0.1}]},
        {"status": "clarify", "reason": "which peg?", "candidates": [30, 31], "steps": []},
        {"status": "infeasible", "reason": "no such thing", "steps": []},
    ]),
    "tabletop": (tabletop_scene(), [
        {"status": "ok", "steps": [{"primitive": "pick_and_place", "pick_frame": 3, "place_frame": 5},
                                   {"primitive": "push", "object": 12, "direction": "forward", "distance": 0.05}]},
        {"status": "ok", "steps": [{"primitive": "pick_and_place", "pick_frame": 7, "place_frame": 10}]},
    ]),
}

ODD: list[Any] = ["²", " 7", "#2", "７", "٣", "7", "", "x" * 300, True, False, None, 2.0, -1, 0, 10 ** 400, 1e400,
                  float("nan"), float("inf"), -float("inf"), 1e-300, [], [1], [[1]], {}, {"id": 1}, ("t",), 3.5,
                  "ok", "home", "left", 0.1, 0.3, 1, 5, 30, 99, 2 ** 63]


def _mutate(rng: random.Random, data: Any, depth: int = 0) -> Any:
    """One random mutation somewhere in ``data`` (returns a new object)."""
    roll = rng.random()
    if depth > 3 or roll < 0.25 or not isinstance(data, dict | list):
        if roll < 0.1 and isinstance(data, int | float) and not isinstance(data, bool) and abs(data) < 1e6:
            return rng.choice([data + 1, -data, (data * 10 ** rng.randint(1, 400) if type(data) is int else data * 1e300), str(data), [data], float(data)])
        return copy.deepcopy(rng.choice(ODD))
    out = copy.deepcopy(data)
    if isinstance(out, dict):
        op = rng.random()
        if out and op < 0.5:
            k = rng.choice(list(out))
            out[k] = _mutate(rng, out[k], depth + 1)
        elif out and op < 0.7:
            del out[rng.choice(list(out))]
        elif op < 0.85:
            out[rng.choice(["extra", "slots", "primitive", "status", "steps", "candidates", "distance", 3, "pick_frame"])] = \
                copy.deepcopy(rng.choice(ODD))
        else:
            return [out]
    else:
        op = rng.random()
        if out and op < 0.5:
            i = rng.randrange(len(out))
            out[i] = _mutate(rng, out[i], depth + 1)
        elif out and op < 0.7:
            out.pop(rng.randrange(len(out)))
        elif out and op < 0.85:
            out.append(copy.deepcopy(rng.choice(out)))
        else:
            out.append(copy.deepcopy(rng.choice(ODD)))
    return out


def _independently_valid(data: Any, schema: InstanceSchema) -> bool:
    """A plain re-statement of the contract, written without the validator's helpers."""
    if not isinstance(data, dict) or set(data) - {"reasoning", "status", "reason", "candidates", "steps"}:
        return False
    status = data.get("status", "ok")
    if status not in ("ok", "clarify", "infeasible") or type(status) is not str:
        return False
    for k in ("reason", "reasoning"):
        if data.get(k) is not None and type(data[k]) is not str:
            return False
    cands = data.get("candidates") or []
    if type(cands) is not list or any(type(c) is not int or c not in schema.mark_ids for c in cands):
        return False
    steps = data.get("steps") or []
    if type(steps) is not list or len(steps) > schema.limits.max_steps:
        return False
    if status == "ok" and not steps:
        return False
    if status != "ok" and (steps or not str(data.get("reason") or "").strip()):
        return False
    parsed = []
    for st in steps:
        if type(st) is not dict or type(st.get("primitive")) is not str or st["primitive"] not in schema.library:
            return False
        t = schema.library[st["primitive"]]
        given = st["slots"] if set(st) == {"primitive", "slots"} and type(st["slots"]) is dict else \
            {k: v for k, v in st.items() if k != "primitive"}
        if set(given) != set(t.slots):
            return False
        for name, s in t.slots.items():
            v = given[name]
            if s.type == "mark" and (type(v) is not int or v not in schema.valid_marks(t.primitive, name)):
                return False
            if s.type == "enum" and (type(v) is not str or v not in s.values):
                return False
            if s.type == "number":
                if type(v) not in (int, float) or abs(v) > 1e300 or not math.isfinite(v):
                    return False
                if (s.min is not None and v < s.min) or (s.max is not None and v > s.max):
                    return False
        parsed.append(Step(primitive=t.primitive, slots=dict(given)))
    try:
        SymbolicWorld.from_marks(schema.marks).apply(parsed)
    except SymbolicError:
        return False
    return True


def test_fuzzed_instances_only_raise_validation_errors_and_none_invalid_is_accepted():
    rng = random.Random(SEED)
    schemas = {k: (InstanceSchema(scene), seeds) for k, (scene, seeds) in SEEDS_BY_SCENE.items()}
    scenes = {id(schemas[k][0]): scene for k, (scene, _) in SEEDS_BY_SCENE.items()}
    for schema, seeds in schemas.values():
        for s in seeds:  # the seeds themselves are valid
            assert _independently_valid(s, schema), s
            schema.validate(s)
    accepted = rejected = 0
    for i in range(N):
        schema, seeds = schemas["demo" if i % 3 else "tabletop"]
        data = rng.choice(seeds)
        for _ in range(rng.randint(1, 3)):
            data = _mutate(rng, data)
        if i % 5 == 0 and isinstance(data, dict):
            # The VLM router's own pre-passes (letter labels, points) see the same mutants first.
            scene = scenes[id(schema)]
            labels_to_ids(data, scene, schema)
            try:
                points_to_marks(data, scene, schema)
            except InstanceValidationError:
                pass
        try:
            inst = schema.validate(data)
        except InstanceValidationError:
            rejected += 1
            continue  # anything else raised fails the test with the mutant in the traceback
        accepted += 1
        assert _independently_valid(data, schema), f"accepted an invalid instance (mutant {i}): {data!r:.500}"
        assert schema.validate(inst.to_dict()) == inst
    print(f"fuzz: {accepted} accepted, {rejected} rejected (seed {SEED})")
    assert accepted + rejected == N >= 10_000
    assert accepted > 100 and rejected > 5_000  # the mutator exercises both sides
