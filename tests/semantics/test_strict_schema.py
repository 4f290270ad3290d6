"""The VLM router's JSON schema: OpenAI's strict rules (structurally) and a real constrained decoder.

llguidance is the engine: the Rust grammar engine behind OpenAI's own Structured Outputs (JSON
Schema), vLLM, SGLang and llama.cpp; it installs with no dependencies (no torch), so it runs in CI.
The schema is compiled, then a byte-level tokenizer feeds answers through the matcher: a valid
instance is accepted to the end, and a mark outside the slot's enum, an unknown key or a missing
key is refused at the byte where it goes wrong.
"""

from __future__ import annotations

import json

import llguidance as llg
import pytest

from semkin.library import as_library
from semkin.library.positions import FORMS, NAMED_LOCATIONS
from semkin.semantics.prompts import library_text, load_prompt
from semkin.semantics.schema import InstanceSchema
from semkin.semantics.strict import strict_issues
from semkin.semantics.synthetic import build_scene
from semkin.semantics.vlm import POINT_SCHEMA
from tests.semantics.scenes import circle_scene, demo_scene, tabletop_scene

SCENES = {"demo": demo_scene, "tabletop": tabletop_scene, "circle": circle_scene}


def _schemas():
    for name, make in SCENES.items():
        yield name, InstanceSchema(make()).json_schema()
    yield "points", InstanceSchema(demo_scene()).json_schema(POINT_SCHEMA)
    yield "no marks", InstanceSchema(build_scene([])).json_schema()


@pytest.mark.parametrize(("name", "schema"), list(_schemas()), ids=[n for n, _ in _schemas()])
def test_schema_meets_openai_strict_rules(name, schema):
    assert strict_issues(schema) == []
    # the round trip OpenAI's server does: plain JSON
    assert json.loads(json.dumps(schema)) == schema


def _obj(props, **kw):
    return {"type": "object", "properties": props, "required": list(props), "additionalProperties": False, **kw}


@pytest.mark.parametrize(("schema", "why"), [
    ({"anyOf": [_obj({"a": {"type": "string"}})]}, "root must be an object"),
    ({"type": "object", "properties": {"a": {"type": "string"}}, "required": ["a"]}, "additionalProperties"),
    ({**_obj({"a": {"type": "string"}, "b": {"type": "string"}}), "required": ["a"]}, r"missing \['b'\]"),
    (_obj({"a": {"type": "string", "minLength": 1}}), "'minLength' is not supported"),
    (_obj({"a": {"oneOf": [{"type": "string"}, {"type": "null"}]}}), "'oneOf' is not supported"),
    (_obj({"a": {"type": "string", "default": "x"}}), "'default' is not supported"),
    (_obj({"a": {"type": "integer", "enum": []}}), "enum must be a non-empty list"),
    (_obj({"a": {"type": "integer", "enum": [1, "2"]}}), "enum value '2' is not of type"),
    (_obj({"a": {"type": "array"}}), "an array needs 'items'"),
    (_obj({"a": {"type": "array", "items": {"type": "object", "properties": {}}}}), "additionalProperties"),
    (_obj({"a": {"type": "string", "format": "url"}}), "format 'url'"),
    (_obj({"a": {"type": "text"}}), "type 'text'"),
])
def test_strict_checker_finds_each_breach(schema, why):
    issues = strict_issues(schema)
    assert issues and any(__import__("re").search(why, i) for i in issues), issues


def test_strict_checker_limits_nesting_depth():
    node = {"type": "string"}
    for _ in range(11):
        node = _obj({"x": node})
    assert any("nesting depth" in i for i in strict_issues(node))


# --- a real constrained decoder ------------------------------------------------------------------
class _ByteTokenizer:
    """256 byte tokens and an end-of-sequence token: every answer is tokenised byte by byte."""

    eos_token_id = 256
    bos_token_id = None
    tokens = [bytes([i]) for i in range(256)] + [b"</s>"]
    special_token_ids = [256]

    def __call__(self, s: bytes) -> list[int]:
        return list(s)


TOKENIZER = llg.LLTokenizer(llg.TokenizerWrapper(_ByteTokenizer()))


def _matcher(schema) -> llg.LLMatcher:
    grammar = llg.LLMatcher.grammar_from_json_schema(schema)
    is_error, messages = llg.LLMatcher.validate_grammar_with_warnings(grammar, TOKENIZER)
    assert not is_error, messages
    m = llg.LLMatcher(TOKENIZER, grammar, log_level=0)
    assert not m.is_error(), m.get_error()
    return m


def _accepted(schema, answer: dict) -> tuple[int, int]:
    """(bytes the decoder accepts, bytes in the answer) for the compact JSON text of ``answer``."""
    text = json.dumps(answer, separators=(",", ":")).encode()
    return _matcher(schema).try_consume_tokens(list(text)), len(text)


GOOD = {"reasoning": "the red button is mark 1; the pen is mark 2; the white board is mark 3", "status": "ok",
        "reason": None, "candidates": [],
        "steps": [{"primitive": "home"}, {"primitive": "button_press", "press": 1},
                  {"primitive": "pick_and_place", "pick_frame": 2, "place_frame": 3},
                  {"primitive": "push", "object": 2, "direction": "forward_left", "distance": 0.05},
                  {"primitive": "place_at", "object": 2, "position": "left 0.10 of 1"}]}


@pytest.mark.parametrize("name", list(SCENES))
def test_schema_compiles_in_a_constrained_decoder(name):
    m = _matcher(InstanceSchema(SCENES[name]()).json_schema())
    assert m.is_accepting() is False  # an empty answer is not an instance


def test_decoder_accepts_a_valid_instance_to_the_end():
    schema = InstanceSchema(demo_scene())
    assert schema.validate(GOOD).status == "ok"  # the answer is valid for the scene, too
    m = _matcher(schema.json_schema())
    text = json.dumps(GOOD, separators=(",", ":")).encode()
    assert m.consume_tokens(list(text)) and not m.is_error(), m.get_error()
    assert m.is_accepting()


def test_clarify_with_candidates_is_accepted():
    schema = InstanceSchema(tabletop_scene())
    ans = {"reasoning": "two red cubes", "status": "clarify", "reason": "which red cube?", "candidates": [3, 4],
           "steps": []}
    assert schema.validate(ans).status == "clarify"
    n, total = _accepted(schema.json_schema(), ans)
    assert n == total


@pytest.mark.parametrize(("change", "where"), [
    (lambda a: a["steps"].__setitem__(1, {"primitive": "button_press", "press": 2}), '"press":2'),  # mark 2 is a rod
    (lambda a: a["steps"].__setitem__(1, {"primitive": "button_press", "press": 99}), '"press":9'),
    (lambda a: a["steps"][3].__setitem__("direction", "up"), '"direction":"u'),
    (lambda a: a.__setitem__("status", "maybe"), '"status":"m'),
    (lambda a: a["steps"][0].__setitem__("speed", 1), '"home",'),  # home has no slots: the step must close
])
def test_decoder_refuses_at_the_first_wrong_byte(change, where):
    ans = json.loads(json.dumps(GOOD))
    change(ans)
    text = json.dumps(ans, separators=(",", ":"))
    n, total = _accepted(InstanceSchema(demo_scene()).json_schema(), ans)
    assert n < total
    assert n == text.index(where) + len(where) - 1  # the last byte of ``where`` is the first refused


def test_decoder_refuses_a_missing_key():
    ans = {k: v for k, v in GOOD.items() if k != "candidates"}
    n, total = _accepted(InstanceSchema(demo_scene()).json_schema(), ans)
    text = json.dumps(ans, separators=(",", ":"))
    assert n == text.index(',"steps"') + 2  # after "reason":null, only "candidates" may follow


# --- the prompt keeps pace with the registry ----------------------------------------------------
def test_prompt_documents_every_primitive_slot_and_form():
    library = as_library(None)
    for prompt in ("grounding", "grounding_points"):
        system, _ = load_prompt(prompt).render(library=library_text(library), facts="", command="c", width=640,
                                               height=480, units="pixels")
        assert FORMS in system  # every position form, as positions.py lists them
        for name in NAMED_LOCATIONS:
            assert name in system
        for prim in library.values():
            assert f"- {prim.primitive} [" in system
            for s in prim.slots.values():
                assert f"{s.name}: " in system
                for v in s.values:
                    assert v in system
                for shape in s.shapes:
                    assert shape in system
                if s.type == "number" and s.min is not None and s.max is not None:
                    assert f"[{s.min:g}, {s.max:g}]" in system
