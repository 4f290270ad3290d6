"""A registry of interchangeable parts keyed by a ``type`` string, each with a locked config class.

One per seam (segmenters, routers, backends), as lerobot chooses cameras and robots by ``type`` and
mujoco_playground loads environments by name::

    ROUTERS = Registry("router")
    ROUTERS.register("openai", make_vlm_router, VLMConfig, "an OpenAI-compatible VLM server")
    router = ROUTERS.create("openai", ROUTERS.config("openai", base_url="http://127.0.0.1:8000/v1"))

A factory is called as ``factory(config, **context)``: ``config`` is an instance of the entry's
config class (pydantic v2, ``extra='forbid'``, units in field names); ``context`` are the live
resources a part needs that are not configuration (the SimWorld a sim backend drives). Factories
import their implementation when called, so a registry costs nothing until a part is made and an
optional dependency is needed only by the part that uses it.

Errors name the registry, the bad value and the valid choices: an unknown name lists the names
registered (with the closest one), a bad option lists the config class's fields.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ValidationError

from semkin.core.errors import ConfigError, choices

T = TypeVar("T")


@dataclass(frozen=True)
class RegistryEntry(Generic[T]):
    """One registered part: ``factory(config, **context) -> T``, its config class and a one-line help."""

    name: str
    factory: Callable[..., T]
    config_cls: type[BaseModel]
    help: str


class Registry(Generic[T]):
    """Parts of one kind (``kind`` is the word used in messages: "router", "segmenter", "backend")."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, RegistryEntry[T]] = {}

    # --- registering ----------------------------------------------------------------------------
    def register(self, name: str, factory: Callable[..., T], config_cls: type[BaseModel], help: str) -> None:
        """Add a part. Names are unique; the config class must forbid unknown keys."""
        if not name or not name.replace("_", "").replace("-", "").isalnum():
            raise ConfigError(f"{self.kind} name {name!r}: use letters, digits, '_' or '-'")
        if name in self._entries:
            raise ConfigError(f"{self.kind} {name!r} is registered already; {self.kind}s: {choices(self.names())}")
        if not (isinstance(config_cls, type) and issubclass(config_cls, BaseModel)):
            raise ConfigError(f"{self.kind} {name!r}: config_cls must be a pydantic model class, got {config_cls!r}")
        if config_cls.model_config.get("extra") != "forbid":
            raise ConfigError(f"{self.kind} {name!r}: {config_cls.__name__} must set extra='forbid' "
                              "(a misspelled option has to fail)")
        self._entries[name] = RegistryEntry(name, factory, config_cls, help)

    # --- looking up -----------------------------------------------------------------------------
    def names(self) -> tuple[str, ...]:
        """The registered names, in registration order (the first is the default)."""
        return tuple(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def entry(self, name: str) -> RegistryEntry[T]:
        """The entry called ``name``; an unknown name is an error listing the valid ones."""
        try:
            return self._entries[name]
        except KeyError:
            close = difflib.get_close_matches(str(name), self.names(), n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ConfigError(f"unknown {self.kind} {name!r}{hint}; {self.kind}s: {choices(self.names())}") from None

    def help(self, sep: str = "; ") -> str:
        """``name: help`` for every entry, for ``--help`` texts."""
        return sep.join(f"{e.name}: {e.help}" for e in self._entries.values())

    # --- making ---------------------------------------------------------------------------------
    def config(self, name: str, **values: Any) -> BaseModel:
        """The validated config of ``name`` from ``values``; a bad option names it and lists the options."""
        cls = self.entry(name).config_cls
        fields = sorted(cls.model_fields)
        if values and not fields:
            raise ConfigError(f"{self.kind} {name!r} takes no options, got {choices(sorted(values))}")
        try:
            return cls(**values)
        except ValidationError as e:
            bad = "; ".join(f"{'.'.join(map(str, err['loc']))}: {err['msg']}" for err in e.errors())
            raise ConfigError(f"{self.kind} {name!r}: {bad}; options: {choices(fields)}") from None

    def create(self, name: str, config: BaseModel | None = None, /, **context: Any) -> T:
        """Make the part ``name`` from its ``config`` (its defaults when None) and ``context``."""
        e = self.entry(name)
        if config is None:
            config = e.config_cls()
        elif not isinstance(config, e.config_cls):
            raise ConfigError(f"{self.kind} {name!r} takes a {e.config_cls.__name__}, "
                              f"got a {type(config).__name__}")
        return e.factory(config, **context)

    def __repr__(self) -> str:
        return f"Registry({self.kind!r}, names={list(self.names())})"


__all__ = ["Registry", "RegistryEntry"]
