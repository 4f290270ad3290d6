"""The primitive registry: a primitive added from outside the package (one YAML file and one module)
is picked up by the schema, the prompt, the built-in router, the symbolic world, verification, the
pipeline's events and the benchmark's ground-truth check; a primitive missing a part fails at load."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from semkin.core.errors import ConfigError
from semkin.library import PRIMITIVES_DIR, SymbolicWorld, default_library, load_library
from semkin.semantics import InstanceSchema, RulesRouter
from semkin.semantics.prompts import library_text
from tests.semantics.scenes import tabletop_scene

WAVE_YAML = """\
primitive: wave
description: Move the tcp above a mark, 10 cm over its top, and back to the observe pose.
slots:
  target: {type: mark, shapes: [box, cylinder, sphere, button], doc: what to wave at}
stages:
  - {type: Connect, name: move above target, emits: wave}
  - type: ComputeIK
    name: hover IK
    generator: {type: GeneratePose, name: hover pose, pose: {above: $target, fingertips_m: 0.10}, angle_delta_rad: 1.5708}
"""

WAVE_PY = '''\
"""wave: move the tcp above a mark and back (a primitive written outside semkin)."""

from semkin.library import RouterHook, Verdict
from semkin.library.symbolic import Event

OBSERVE = False
ROUTER = RouterHook(verbs={"wave": ("wave", "greet")}, object_slot="target")


def effect(world, step):
    t = step.mark(world, "target")
    world.events.append(Event("wave", t.id))


def verify(check):
    moved = [s for s in check.segments if s.stage == "move above target"]
    return Verdict(check.executed_ok and bool(moved), f"{len(moved)} wave motion(s) executed")
'''


def _wave_dir(tmp_path: Path, module: str = WAVE_PY) -> Path:
    d = tmp_path / "my_primitives"
    d.mkdir()
    (d / "wave.yaml").write_text(WAVE_YAML)
    (d / "wave.py").write_text(module)
    return d


def test_shipped_library_loads_every_part() -> None:
    lib = default_library()
    assert set(lib) == {"home", "button_press", "pick_and_place", "push", "place_at"}
    for p in lib.values():
        assert p.module.startswith("semkin.library.primitives.")
        assert callable(p.effect_fn) and callable(p.verify_fn)


def test_outside_primitive_reaches_schema_prompt_router_and_symbolic_world(tmp_path: Path) -> None:
    lib = load_library(PRIMITIVES_DIR, _wave_dir(tmp_path))
    assert "wave" in lib and len(lib) == 6
    scene = tabletop_scene()
    schema = InstanceSchema(scene, lib)
    assert "wave" in schema.primitives
    assert "wave" in str(schema.json_schema())
    assert "- wave [target: mark of a box | cylinder | sphere | button" in library_text(lib)
    inst = RulesRouter(lib).route("wave at the blue cube", scene)
    assert inst.status == "ok", inst.reason
    assert [(s.primitive, dict(s.slots)) for s in inst.steps] == [("wave", {"target": 5})]
    after = SymbolicWorld.from_scene(scene).apply(inst.steps, lib)
    assert [str(e) for e in after.events] == ["wave 5"]
    # The shipped router without the primitive refuses the word rather than guessing.
    assert RulesRouter().route("wave at the blue cube", scene).status == "infeasible"


MISSING = [
    ("verify", "missing verify\\(check\\) -> Verdict: the verification of its effect"),
    ("effect", "missing effect\\(world, step\\) -> None"),
    ("ROUTER", "missing ROUTER: RouterHook"),
]


@pytest.mark.parametrize(("part", "message"), MISSING)
def test_a_primitive_missing_a_part_fails_at_load(tmp_path: Path, part: str, message: str) -> None:
    lines = WAVE_PY.splitlines(keepends=True)
    if part == "ROUTER":
        module = "".join(line for line in lines if not line.startswith("ROUTER"))
    else:
        start = next(i for i, line in enumerate(lines) if line.startswith(f"def {part}("))
        module = "".join(lines[:start] + lines[start + 3:])
    with pytest.raises(ConfigError, match=f"primitive 'wave' .*wave.py\\): {message}"):
        load_library(PRIMITIVES_DIR, _wave_dir(tmp_path, module))


def test_a_template_without_its_module_or_events_fails_at_load(tmp_path: Path) -> None:
    d = _wave_dir(tmp_path)
    (d / "wave.py").unlink()
    with pytest.raises(ConfigError, match="primitive 'wave' .*missing its module wave.py"):
        load_library(d)
    (d / "wave.py").write_text(WAVE_PY)
    (d / "wave.yaml").write_text(WAVE_YAML.replace(", emits: wave", ""))
    with pytest.raises(ConfigError, match="no stage declares the event"):
        load_library(d)


SCENE = textwrap.dedent("""\
    name: wave_test
    objects:
      - {id: blue_cube, kind: box, color: blue, size: [0.04, 0.04, 0.04], pose: [0.50, 0.10, 0.0, 0.0]}
      - {id: red_cube, kind: box, color: red, size: [0.04, 0.04, 0.04], pose: [0.55, -0.15, 0.0, 0.0]}
    """)


@pytest.mark.slow
def test_outside_primitive_runs_end_to_end_and_in_the_ground_truth_check(tmp_path: Path) -> None:
    from semkin.app.session import run_in_sim
    from semkin.bench.paper import GroundTruthWorld
    from semkin.sim.scene_file import load_scene

    lib = load_library(PRIMITIVES_DIR, _wave_dir(tmp_path))
    scene_file = tmp_path / "wave.yaml"
    scene_file.write_text(SCENE)
    report = run_in_sim(scene_file, "wave at the red cube", RulesRouter(lib), library=lib)
    assert report.status == "succeeded", report.failure
    assert [e.type for e in report.events] == ["wave"]
    assert report.steps[0].verified and "1 wave motion(s) executed" in report.steps[0].message
    # The benchmark's ground-truth check applies the same plan with the same effect.
    mark = report.plan["steps"][0]["target"]
    gt = GroundTruthWorld(load_scene(scene_file), report.evaluation["before"], {mark: "red_cube"}, library=lib)
    assert gt.apply(report.plan["steps"]) is None
    assert [e.kind for e in gt.world.events] == ["wave"]
