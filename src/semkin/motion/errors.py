"""Errors of the motion layer. Messages name the stage, the check and the value."""

from __future__ import annotations

from typing import Any

from semkin.core.errors import SemkinError


class PlanningError(SemkinError):
    """A motion query or stage could not be set up or solved (bad input, unreachable goal)."""


class PlanningFailure(PlanningError):
    """A task found no complete solution. ``tree`` explains, stage by stage, what was tried and why it failed."""

    def __init__(self, message: str, tree: dict[str, Any] | None = None) -> None:
        super().__init__(message)
        self.tree = tree or {}

