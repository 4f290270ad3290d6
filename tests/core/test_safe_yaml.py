"""The one YAML loader (aliases refused, size and depth bounded) and bounded reprs; secrets redaction."""

from __future__ import annotations

import pytest

from semkin.core.errors import SemkinError
from semkin.core.safe_yaml import YAMLLoadError, load_yaml, short_repr
from semkin.core.secrets import MASK, configured_secrets, redact


def test_loads_plain_yaml_and_json() -> None:
    assert load_yaml("a: [1, 2.5, {b: c}]\nd: null\n") == {"a": [1, 2.5, {"b": "c"}], "d": None}
    assert load_yaml(b'{"x": [true, "y"]}') == {"x": [True, "y"]}
    assert load_yaml("&anchor_without_alias {a: 1}") == {"a": 1}


@pytest.mark.parametrize("text, pattern", [
    ("a: &a [1, 2]\nb: *a\n", r"aliases \(\*'a'\) are not allowed"),
    ("[" * 40 + "]" * 40, r"nesting deeper than 32 levels"),
    ("x: " + "1" * 5000, r"unreadable value"),  # over Python's int-string digit limit
    ("a: !!python/object/apply:os.system [echo]", r"not valid YAML"),
    ("a: [1, 2", r"not valid YAML"),
])
def test_refuses_bombs_deep_nesting_unsafe_tags_and_bad_yaml(text: str, pattern: str) -> None:
    with pytest.raises(YAMLLoadError, match=pattern) as e:
        load_yaml(text, where="test.yaml")
    assert isinstance(e.value, SemkinError) and str(e.value).startswith("test.yaml: ")


def test_size_and_encoding_limits() -> None:
    with pytest.raises(YAMLLoadError, match=r"11 bytes is more than the limit of 10 bytes"):
        load_yaml("a: 12345678", max_bytes=10)
    with pytest.raises(YAMLLoadError, match=r"not UTF-8 text \(byte 4: b'\\xff'\)"):
        load_yaml(b"a: b\xff")
    assert load_yaml("[[1]]", max_depth=2) == [[1]]
    with pytest.raises(YAMLLoadError):
        load_yaml("[[[1]]]", max_depth=2)


def test_short_repr_is_bounded_before_formatting() -> None:
    assert short_repr("abc") == "'abc'"
    s = short_repr("x" * 5_000_000, 20)
    assert len(s) < 60 and s.endswith("(5000000 chars)")
    assert short_repr(10 ** 5000) == "<an integer of about 5000 digits>"  # repr() itself raises ValueError
    assert len(short_repr([list(range(1000))] * 1000)) < 100
    assert len(short_repr({"k" * 10_000: 1})) < 100


def test_redact_replaces_configured_keys(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SOME_SERVICE_API_KEY", "sk-abcdef123456")
    assert "sk-abcdef123456" in configured_secrets()
    assert redact("Bearer sk-abcdef123456 failed") == f"Bearer {MASK} failed"
    assert redact("key=hunter22", ["hunter22"]) == f"key={MASK}"
    assert "ok" not in configured_secrets(["ok"])  # values under 6 characters are no secrets
