"""The generic registry: names in order, errors that list the valid names, locked configs, lazy factories."""

from __future__ import annotations

import pytest
from pydantic import BaseModel, ConfigDict, Field

from semkin.core.errors import ConfigError
from semkin.core.registry import Registry


class WaveConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    height_m: float = Field(default=0.1, gt=0)


class Loose(BaseModel):  # unknown keys would pass silently: refused
    height_m: float = 0.1


class NoOptions(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _registry() -> Registry[tuple[str, float, dict]]:
    reg: Registry[tuple[str, float, dict]] = Registry("waver")
    reg.register("wave", lambda c, **ctx: ("wave", c.height_m, ctx), WaveConfig, "waves the tcp")
    reg.register("still", lambda c, **ctx: ("still", 0.0, ctx), NoOptions, "does nothing")
    return reg


def test_names_help_and_create() -> None:
    reg = _registry()
    assert reg.names() == ("wave", "still") and list(reg) == ["wave", "still"] and len(reg) == 2
    assert "wave" in reg and "nope" not in reg
    assert reg.help() == "wave: waves the tcp; still: does nothing"
    assert reg.create("wave") == ("wave", 0.1, {})
    assert reg.create("wave", reg.config("wave", height_m=0.3), world="w") == ("wave", 0.3, {"world": "w"})


def test_unknown_name_lists_the_valid_names_and_the_closest() -> None:
    reg = _registry()
    with pytest.raises(ConfigError, match=r"unknown waver 'wav' \(did you mean 'wave'\?\); wavers: 'wave', 'still'"):
        reg.create("wav")
    with pytest.raises(ConfigError, match=r"unknown waver 'zzz'; wavers: 'wave', 'still'$"):
        reg.config("zzz")


def test_bad_options_name_the_field_and_list_the_options() -> None:
    reg = _registry()
    with pytest.raises(ConfigError, match=r"waver 'wave': hieght_m: Extra inputs are not permitted; options: 'height_m'"):
        reg.config("wave", hieght_m=0.2)
    with pytest.raises(ConfigError, match=r"waver 'wave': height_m: Input should be greater than 0"):
        reg.config("wave", height_m=-1)
    with pytest.raises(ConfigError, match=r"waver 'still' takes no options, got 'speed'"):
        reg.config("still", speed=1)
    with pytest.raises(ConfigError, match=r"waver 'wave' takes a WaveConfig, got a NoOptions"):
        reg.create("wave", NoOptions())


def test_registering_checks_name_uniqueness_and_a_locked_config() -> None:
    reg = _registry()
    with pytest.raises(ConfigError, match=r"waver 'wave' is registered already; wavers: 'wave', 'still'"):
        reg.register("wave", lambda c: None, WaveConfig, "again")
    with pytest.raises(ConfigError, match=r"Loose must set extra='forbid'"):
        reg.register("loose", lambda c: None, Loose, "accepts typos")
    with pytest.raises(ConfigError, match=r"config_cls must be a pydantic model class"):
        reg.register("plain", lambda c: None, dict, "not a model")  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match=r"waver name 'two words'"):
        reg.register("two words", lambda c: None, WaveConfig, "bad name")
    assert reg.names() == ("wave", "still")  # nothing changed


def test_factories_run_only_when_a_part_is_made() -> None:
    calls: list[str] = []
    reg: Registry[str] = Registry("thing")
    reg.register("lazy", lambda c: calls.append("made") or "x", NoOptions, "imports on call")
    reg.names(), reg.config("lazy"), reg.help()
    assert calls == []
    assert reg.create("lazy") == "x" and calls == ["made"]


def test_the_shipped_registries() -> None:
    from semkin.execution import BACKENDS, SimBackendConfig
    from semkin.perception import SEGMENTERS
    from semkin.perception.config import FastSAMConfig
    from semkin.semantics.config import VLMConfig
    from semkin.semantics.router import ROUTERS

    assert SEGMENTERS.names() == ("rgbd", "fastsam") and SEGMENTERS.entry("fastsam").config_cls is FastSAMConfig
    assert ROUTERS.names() == ("rules", "openai") and ROUTERS.entry("openai").config_cls is VLMConfig
    assert BACKENDS.names() == ("sim", "ur") and BACKENDS.entry("sim").config_cls is SimBackendConfig
    with pytest.raises(ConfigError, match=r"unknown backend 'ur5' \(did you mean 'ur'\?\); backends: 'sim', 'ur'"):
        BACKENDS.entry("ur5")
    assert BACKENDS.config("sim", settle_s=0.5).settle_s == 0.5  # type: ignore[attr-defined]
