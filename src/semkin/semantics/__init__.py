"""Semantic interpretation: a command plus the marked scene -> a task instance.

- :class:`TaskInstance` / :class:`Step`: what a router emits (scene-independent).
- :class:`InstanceSchema`: the live scene's schema (JSON Schema export, validation naming step,
  slot, bad value and the valid ones).
- :class:`Router` and :func:`make_router`: ``rules`` (built in, deterministic) or ``openai``
  (:class:`VLMRouter`, any OpenAI-compatible server).
- :class:`SymbolicWorld`: applies an instance symbolically, to check a plan reaches a goal.

This package sees only perception's output (marks, SoM image, observation), never the simulator.

Names are imported on first use (PEP 562), so ``semkin.semantics.router.ROUTERS`` (what the CLI
needs for its ``--router`` help) does not pull in the template library and the motion layer.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from semkin.library import SymbolicError, SymbolicWorld, check_goal, reaches
    from semkin.semantics.instance import STATUSES, Status, Step, TaskInstance
    from semkin.semantics.router import ROUTERS, Router, RouterError, make_router
    from semkin.semantics.rules import RulesRouter
    from semkin.semantics.schema import InstanceSchema, InstanceValidationError, Issue

_WHERE = {
    **dict.fromkeys(("SymbolicError", "SymbolicWorld", "check_goal", "reaches"), "semkin.library"),
    **dict.fromkeys(("STATUSES", "Status", "Step", "TaskInstance"), "semkin.semantics.instance"),
    **dict.fromkeys(("ROUTERS", "Router", "RouterError", "make_router"), "semkin.semantics.router"),
    "RulesRouter": "semkin.semantics.rules",
    **dict.fromkeys(("InstanceSchema", "InstanceValidationError", "Issue"), "semkin.semantics.schema"),
}


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        value = getattr(import_module(_WHERE[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'semkin.semantics' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))


__all__ = [
    "ROUTERS",
    "STATUSES",
    "InstanceSchema",
    "InstanceValidationError",
    "Issue",
    "Router",
    "RouterError",
    "RulesRouter",
    "Status",
    "Step",
    "SymbolicError",
    "SymbolicWorld",
    "TaskInstance",
    "check_goal",
    "make_router",
    "reaches",
]
