"""A task: a serial container of stages planned as a whole, before anything moves.

``Task.plan`` returns complete solutions ordered by cost, or raises ``PlanningFailure`` whose
message names the stage and the reason and whose ``tree`` holds every stage's attempts and
failures. ``describe()`` prints an MTC-like tree; ``to_dict()`` is the JSON export.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from semkin.motion.containers import Container, SerialContainer
from semkin.motion.errors import PlanningFailure
from semkin.motion.solution import Solution, State
from semkin.motion.stage import Chain, Context, Stage

log = logging.getLogger(__name__)


class Task:
    """Named stages in sequence (a root ``SerialContainer``) with task-wide properties."""

    def __init__(self, name: str = "task", stages: Sequence[Stage] = (), properties: Mapping[str, Any] | None = None,
                 max_connect_attempts: int = 8) -> None:
        self.name = name
        self.root = SerialContainer(name, stages, properties)
        self.max_connect_attempts = max_connect_attempts
        self.solutions: list[Solution] = []
        self.plan_time_s = 0.0
        self.timed_out = False

    def add(self, *stages: Stage) -> Task:
        self.root.add(*stages)
        return self

    def stages(self) -> list[Stage]:
        return self.root.children()

    def plan(self, start: State, max_solutions: int = 1, timeout_s: float = 10.0) -> list[Solution]:
        """Complete solutions (at most ``max_solutions``), cheapest first; raises PlanningFailure if none."""
        self.root.reset_stats()
        t0 = time.perf_counter()
        ctx = Context(start=start, scene=start.scene, gripper_m=start.gripper_m, seed=start,
                      deadline=t0 + timeout_s, max_connect_attempts=self.max_connect_attempts)
        found: list[Chain] = []
        if self.root.kind != "generator":
            from semkin.motion.errors import PlanningError

            raise PlanningError(f"Task {self.name!r}: no generator stage (start with CurrentState)")
        for chain in self.root.generate(ctx):
            found.append(chain)
            if len(found) >= max_solutions:
                break
        self.plan_time_s = time.perf_counter() - t0
        self.timed_out = time.perf_counter() > ctx.deadline
        self.solutions = sorted((Solution.of(c.parts, f"{len(c.parts)} parts") for c in found), key=lambda s: s.cost)
        log.info("task %r: %d solution(s) in %.3f s", self.name, len(self.solutions), self.plan_time_s)
        if not self.solutions:
            raise PlanningFailure(self.failure_message(), self.report())
        return self.solutions

    # --- explanation --------------------------------------------------------------------------
    def failure_message(self) -> str:
        """The first stage (in order) that never succeeded, with its most frequent reasons."""
        culprit = _first_failed(self.root)
        head = f"Task {self.name!r} found no solution"
        if self.timed_out:
            head += f" (timed out after {self.plan_time_s:.2f} s)"
        if culprit is None:
            return head
        reasons = [f"{r} (x{n})" if n > 1 else r for r, n in culprit.stats.failures.most_common(3)]
        msg = "; ".join(reasons) or "no solution"
        return f"{head}: {msg}" if msg.startswith(culprit.label) else f"{head}: {culprit.label}: {msg}"

    def report(self) -> dict[str, Any]:
        return {"task": self.name, "plan_time_s": round(self.plan_time_s, 4), "timed_out": self.timed_out,
                "solutions": len(self.solutions), "stages": self.root.report()}

    def describe(self) -> str:
        """An MTC-like tree: per stage, its kind, solutions/calls and failure reasons."""
        lines = [f"Task {self.name!r}: {len(self.solutions)} solution(s), {self.plan_time_s * 1000:.0f} ms"
                 + (" (timed out)" if self.timed_out else "")]

        def walk(s: Stage, depth: int) -> None:
            st = s.stats
            mark = "✓" if st.solutions else ("✗" if st.calls or st.failures else "·")
            lines.append(f"{'  ' * depth}{mark} {s.label} [{s.kind}] {st.solutions} solution(s) / {st.calls} call(s)")
            for r, n in st.failures.most_common(3):
                lines.append(f"{'  ' * depth}    ! {r}" + (f"  (x{n})" if n > 1 else ""))
            for c in s.children():
                walk(c, depth + 1)

        for c in self.root.children():
            walk(c, 1)
        return "\n".join(lines)

    def to_dict(self, with_solutions: bool = True) -> dict[str, Any]:
        out = self.report()
        if with_solutions:
            out["solution_list"] = [s.as_dict() for s in self.solutions]
        return out

    def to_json(self, with_solutions: bool = True) -> str:
        return json.dumps(self.to_dict(with_solutions), default=_default)


def _first_failed(stage: Stage) -> Stage | None:
    """Depth-first: the first leaf-most stage that was tried and never produced a solution."""
    for c in stage.children():
        if c.stats.failures and c.stats.solutions == 0:
            deeper = _first_failed(c) if isinstance(c, Container) or c.children() else None
            return deeper or c
    for c in stage.children():
        deeper = _first_failed(c)
        if deeper is not None:
            return deeper
    # Every stage produced something, but the combinations failed: blame the busiest failure.
    worst: Stage | None = None
    for c in stage.children():
        if c.stats.failures and (worst is None or sum(c.stats.failures.values()) > sum(worst.stats.failures.values())):
            worst = c
    return worst


def _default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, tuple | set | frozenset):
        return list(o)
    return str(o)
