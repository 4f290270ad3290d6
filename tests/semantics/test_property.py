"""Property: random scenes x generated commands -> the rules router's plan, applied symbolically,
reaches the intended goal (or the intended refusal)."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from semkin.bench.router_bench import FAMILIES, GENERATORS, random_scene, run_router_bench, score
from semkin.semantics import RulesRouter
from semkin.semantics.synthetic import TopDownCamera

ROUTER = RulesRouter()
SMALL = TopDownCamera(width=320, height=240, f_px=260.0)  # masks still exact enough, 4x cheaper


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31 - 1), family=st.sampled_from(FAMILIES))
def test_generated_commands_reach_their_goal(seed, family):
    _check_generated(seed, family)


def test_start_from_home_before_a_later_place_is_not_a_pegboard_start():
    # Found by the property above (seed 323): "start from home and then push ... and then take the pink
    # cube and place it on ..." was read as the pegboard form "begin at X and place ...", X spanning
    # the clauses between.
    _check_generated(323, "sequence")


def _check_generated(seed: int, family: str) -> None:
    rng = np.random.default_rng(seed)
    gen, kind = GENERATORS[family]
    scene = random_scene(rng, "board" if kind == "board" or (kind == "any" and rng.random() < 0.5) else "table", SMALL)
    for _ in range(5):
        case = gen(scene, rng)
        if case is None:
            continue
        inst = ROUTER.route(case.command, scene)
        why = score(case, inst, scene)
        assert why is None, f"{case.command!r}: {why}\n{inst.to_yaml()}"


def test_bench_reports_every_family():
    res = run_router_bench(seed=3, per_family=4, n_scenes=3)
    assert set(res["families"]) == set(FAMILIES)
    assert res["seed"] == 3 and res["router"] == "rules"
    assert res["translation_accuracy"] == 1.0 and res["refusal_accuracy"] == 1.0, res["failures"]
    assert all(f["latency_ms"]["median"] > 0 for f in res["families"].values() if f["n"])
