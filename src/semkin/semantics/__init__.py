"""Semantic interpretation: a command plus the marked scene -> a task instance.

- :class:`TaskInstance` / :class:`Step`: what a router emits (scene-independent).
- :class:`InstanceSchema`: the live scene's schema (JSON Schema export, validation naming step,
  slot, bad value and the valid ones).
- :class:`Router` and :func:`make_router`: ``rules`` (built in, deterministic) or ``openai``
  (:class:`VLMRouter`, any OpenAI-compatible server).
- :class:`SymbolicWorld`: applies an instance symbolically, to check a plan reaches a goal.

This package sees only perception's output (marks, SoM image, observation), never the simulator.
"""

from semkin.library import SymbolicError, SymbolicWorld, check_goal, reaches
from semkin.semantics.instance import STATUSES, Status, Step, TaskInstance
from semkin.semantics.router import ROUTERS, Router, RouterError, make_router
from semkin.semantics.rules import RulesRouter
from semkin.semantics.schema import InstanceSchema, InstanceValidationError, Issue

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
