"""Configs of the backends (locked: unknown keys fail; units in the field names).

Kept apart from the implementations so that choosing a backend by name imports nothing heavy.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class SimBackendConfig(BaseModel):
    """The MuJoCo workcell (``--backend sim``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    start_tolerance_rad: float = Field(default=0.03, gt=0,
                                       description="how far the arm may be from a solution's start, rad")
    tracking_tolerance_rad: float = Field(default=0.05, gt=0,
                                          description="the largest tracking error still counted as success, rad")
    settle_s: float = Field(default=0.2, ge=0, description="time to hold the last target after a solution, s")


__all__ = ["SimBackendConfig"]
