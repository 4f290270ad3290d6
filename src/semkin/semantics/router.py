"""The router seam: ``route(command, scene) -> TaskInstance``, and the registry of routers by name."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from semkin.core.errors import SemkinError
from semkin.core.registry import Registry
from semkin.semantics.config import RulesConfig, VLMConfig

if TYPE_CHECKING:  # the seam only names them; choosing a router by name stays a light import
    from semkin.perception.types import PerceivedScene
    from semkin.semantics.instance import TaskInstance


class RouterError(SemkinError):
    """A router could not produce a valid task instance (a model kept failing, a server is down)."""


@runtime_checkable
class Router(Protocol):
    """Maps a free-form command and the perceived scene to a task instance valid for that scene.

    A router answers ``clarify`` or ``infeasible`` (with the reason) rather than guess; it raises
    :class:`RouterError` only when it cannot answer at all.
    """

    name: str

    def route(self, command: str, scene: PerceivedScene) -> TaskInstance: ...


def _rules(config: RulesConfig) -> Router:
    from semkin.semantics.rules import RulesRouter

    return RulesRouter()


def _openai(config: VLMConfig) -> Router:
    from semkin.semantics.vlm import VLMRouter

    return VLMRouter(config)


#: The routers by name (``--router NAME``); the first is the default.
ROUTERS: Registry[Router] = Registry("router")
ROUTERS.register("rules", _rules, RulesConfig, "the built-in deterministic parser (no options)")
ROUTERS.register("openai", _openai, VLMConfig,
                 "an OpenAI-compatible VLM server (vLLM, llama.cpp, Ollama; see --base-url, --model)")


def make_router(name: str = "rules", **config: Any) -> Router:
    """A router by name from :data:`ROUTERS`: ``rules`` (built in, the default) or ``openai`` (an
    OpenAI-compatible VLM server; ``config`` are :class:`semkin.semantics.config.VLMConfig` fields)."""
    return ROUTERS.create(name, ROUTERS.config(name, **config))
