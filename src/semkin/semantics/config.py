"""Configs of the routers (locked: unknown keys fail; times in seconds).

Kept apart from the routers so that choosing one by name (``--router``) imports neither the VLM
client nor the built-in parser.
"""

from __future__ import annotations

import os
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from semkin.semantics.limits import RouterLimits


class RulesConfig(BaseModel):
    """The built-in deterministic router takes no options (its lexicon is in ``semantics/rules``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class VLMConfig(BaseModel):
    """Where the model is and how patient to be. Times in seconds."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    base_url: str = Field(default="http://127.0.0.1:8000/v1", description="server root: '.../v1' for the OpenAI API; "
                          "Ollama's root (http://127.0.0.1:11434) for api='ollama'")
    model: str = Field(default="Qwen/Qwen2.5-VL-7B-Instruct", description="model name as the server knows it")
    api: Literal["openai", "ollama"] = "openai"
    api_key_env: str | None = Field(default="SEMKIN_VLM_API_KEY", description="environment variable holding the API key "
                                    "(sent as a Bearer token when set)")
    structured: Literal["json_schema", "json_object", "none"] = Field(default=
        "json_schema", description="response_format sent: the scene's JSON schema, plain JSON mode, or nothing")
    marks: bool = Field(default=True, description="False: no Set-of-Mark; send the plain image and ask for points")
    point_units: Literal["px", "permille"] = Field(default="px", description="units of points in marks=False mode")
    prompt: str | None = Field(default=None, description="prompt file path (default: the shipped grounding prompt)")
    connect_timeout_s: float = Field(default=5.0, gt=0)
    read_timeout_s: float = Field(default=60.0, gt=0, description="longest wait for the next bytes of an answer")
    deadline_s: float = Field(default=180.0, gt=0, description="longest a whole route() may take, retries included")
    max_reasks: int = Field(default=2, ge=0, description="times a validation error is sent back to the model")
    max_retries: int = Field(default=3, ge=0, description="retries of one request on 429, 5xx, timeouts, connection errors")
    backoff_s: float = Field(default=0.5, ge=0, description="first retry delay, doubled each retry")
    backoff_max_s: float = Field(default=8.0, ge=0)
    temperature: float = 0.0
    max_tokens: int = Field(default=1024, gt=0)
    point_snap_px: float = Field(default=12.0, ge=0, description="marks=False: a point this close to a mark counts as on it")
    limits: RouterLimits = Field(default_factory=RouterLimits, description="sizes of answers, steps and re-asks")

    def api_key(self) -> str | None:
        return os.environ.get(self.api_key_env) if self.api_key_env else None

    @property
    def max_response_bytes(self) -> int:
        """The most bytes of one HTTP response read: the answer limit, JSON-escaped, plus the envelope."""
        return 6 * self.limits.max_answer_bytes + 65_536


__all__ = ["RulesConfig", "VLMConfig"]
