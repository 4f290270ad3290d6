"""The import graph of the whole package: layers run one way, and the pipeline never reaches the
simulator or the benchmarks (the observation boundary).

Every import counts, also the lazy ones inside functions. Layers, bottom up (a package may import
only from lower layers, or from its own):

    core <- robot <- {perception, motion, sim} <- {library, execution} <- semantics <- tasks <- app <- {bench, cli}

Only the sim adapter (``execution.sim``), the app's session set-up (``app.session``), the
benchmarks and the CLI may import ``semkin.sim``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import semkin

SRC = Path(semkin.__file__).parent

# examples: the shipped scene files (package data) and their lookup; it imports only core.
LAYER = {"core": 0, "robot": 1, "examples": 1, "perception": 2, "motion": 2, "sim": 2, "library": 3, "execution": 3,
         "semantics": 4, "tasks": 5, "app": 6, "bench": 7, "cli": 8}
# execution.ur_sim: the loopback UR controller, a simulated robot behind the real protocols (a sim adapter)
SIM_ALLOWED = ("semkin.execution.sim", "semkin.execution.ur_sim", "semkin.app.session", "semkin.bench", "semkin.cli")
PIPELINE = ("perception", "motion", "library", "semantics", "tasks")


def _module(path: Path) -> str:
    rel = path.relative_to(SRC.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    mod = _module(path)
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("semkin")}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = mod.split(".")[: len(mod.split(".")) - node.level + (1 if path.name == "__init__.py" else 0)]
                out.add(".".join(base + ([node.module] if node.module else [])))
            elif node.module and node.module.startswith("semkin"):
                out.add(node.module)
    return out


def _package(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def _graph() -> dict[str, set[str]]:
    return {_module(p): _imports(p) for p in SRC.rglob("*.py")}


def test_every_package_has_a_layer() -> None:
    packages = {_package(m) for m in _graph()} - {None}
    assert packages <= set(LAYER), f"packages without a layer: {sorted(packages - set(LAYER))}"


def test_layers_run_one_way() -> None:
    wrong = []
    for mod, deps in _graph().items():
        src = _package(mod)
        if src is None:
            continue
        for d in deps:
            dst = _package(d)
            if dst is not None and dst != src and LAYER[dst] >= LAYER[src]:
                wrong.append(f"{mod} -> {d} ({src}: layer {LAYER[src]}, {dst}: layer {LAYER[dst]})")
    assert not wrong, "imports that run up or sideways:\n" + "\n".join(sorted(wrong))


def test_no_circles_between_packages() -> None:
    edges: dict[str, set[str]] = {}
    for mod, deps in _graph().items():
        src = _package(mod)
        if src is not None:
            edges.setdefault(src, set()).update(p for d in deps if (p := _package(d)) not in (None, src))

    def reaches(a: str, b: str, seen: set[str]) -> bool:
        return any(n == b or (n not in seen and reaches(n, b, seen | {n})) for n in edges.get(a, ()))

    circles = sorted(p for p in edges if reaches(p, p, {p}))
    assert not circles, f"packages in an import circle: {circles}"


def test_only_the_adapter_the_session_and_the_benchmarks_reach_the_simulator() -> None:
    bad = sorted(f"{mod} -> {d}" for mod, deps in _graph().items() for d in deps
                 if _package(d) in ("sim", "bench") and _package(mod) not in ("sim", "bench")
                 and not (_package(d) == "sim" and mod.startswith(SIM_ALLOWED)) and mod != "semkin.cli")
    assert not bad, "the pipeline reaches the simulator or the benchmarks:\n" + "\n".join(bad)


def test_pipeline_packages_never_import_sim_or_bench() -> None:
    bad = sorted(f"{mod} -> {d}" for mod, deps in _graph().items() if _package(mod) in PIPELINE
                 for d in deps if _package(d) in ("sim", "bench"))
    assert not bad, "\n".join(bad)
