"""The CLI's choices come from the registries: --help lists them, a typo names the valid ones."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from semkin.cli import app
from semkin.execution import BACKENDS
from semkin.perception import SEGMENTERS
from semkin.semantics.router import ROUTERS


def _error(args: list[str]) -> str:
    r = CliRunner().invoke(app, args)
    assert r.exit_code != 0
    return str(r.exception or "") + r.output


def test_help_lists_the_registered_names() -> None:
    out = CliRunner().invoke(app, ["run", "--help"], terminal_width=200).output
    for name in (*ROUTERS.names(), *BACKENDS.names()):
        assert f"{name}:" in out, name
    out = CliRunner().invoke(app, ["perceive", "--help"], terminal_width=200).output
    assert all(f"{name}:" in out for name in SEGMENTERS.names())


@pytest.mark.parametrize(("args", "message"), [
    (["run", "--backend", "nope", "go home"], "unknown backend 'nope'; backends: 'sim'"),
    (["run", "--router", "rulez", "go home"], "unknown router 'rulez' (did you mean 'rules'?); routers: 'rules', 'openai'"),
    (["run", "--scene", "open_wrld", "go home"], "shipped scenes: 'open_world', 'pegboard_3x3'"),
    (["perceive", "--scene", "open_world", "--segmenter", "sgm"], "unknown segmenter 'sgm'; segmenters: 'rgbd', 'fastsam'"),
    (["bench", "paper", "--router", "gpt", "--trials", "1"], "unknown router 'gpt'; routers: 'rules', 'openai'"),
])
def test_a_typo_lists_the_valid_names(args: list[str], message: str) -> None:
    assert message in _error(args)


def test_scene_commands_take_a_shipped_scene_name() -> None:
    r = CliRunner().invoke(app, ["scene", "check", "pegboard_3x3", "--json"])
    assert r.exit_code == 0 and '"valid": true' in r.stdout
