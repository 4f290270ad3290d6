"""The router seam: ``route(command, scene) -> TaskInstance``, and the registry of routers by name."""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from semkin.core.errors import ConfigError, SemkinError, choices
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


ROUTERS = ("rules", "openai")


def make_router(name: str = "rules", **config: Any) -> Router:
    """A router by name: ``rules`` (built in, the default) or ``openai`` (an OpenAI-compatible VLM
    server; ``config`` are :class:`semkin.semantics.vlm.VLMConfig` fields)."""
    if name == "rules":
        from semkin.semantics.rules import RulesRouter

        if config:
            raise ConfigError(f"router 'rules' takes no options, got {choices(sorted(config))}")
        return RulesRouter()
    if name == "openai":
        from pydantic import ValidationError

        from semkin.semantics.vlm import VLMConfig, VLMRouter

        try:
            cfg = VLMConfig(**config)
        except ValidationError as e:
            bad = "; ".join(f"{'.'.join(map(str, err['loc']))}: {err['msg']}" for err in e.errors())
            raise ConfigError(f"router 'openai': {bad}; options: {choices(sorted(VLMConfig.model_fields))}") from None
        return VLMRouter(cfg)
    raise ConfigError(f"unknown router {name!r}; routers: {choices(ROUTERS)}")
