"""Bounds on what a router may send back (documented defaults; README, "Limits")."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class RouterLimits(BaseModel):
    """Sizes an answer may have before it is refused (a validation error, re-asked for a model)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    max_steps: int = Field(default=64, ge=1, le=10_000, description="steps per task instance")
    max_answer_bytes: int = Field(default=65_536, ge=256, description="bytes of one answer (UTF-8), refused unparsed")
    max_text_chars: int = Field(default=8_000, ge=16, description="characters of 'reasoning' and of 'reason'")
    max_candidates: int = Field(default=64, ge=1, description="mark ids in 'candidates'")
    reask_answer_chars: int = Field(default=2_000, ge=0, description="characters of an invalid answer sent back "
                                    "to the model with the re-ask (the rest is cut)")
    reask_error_chars: int = Field(default=4_000, ge=200, description="characters of the validation error sent back")
