"""The built-in deterministic router (``--router rules``): lexicon, references, pegboard regions."""

from semkin.semantics.rules.refs import NounPhrase, Refusal, parse_np
from semkin.semantics.rules.router import RulesRouter, normalise, split_clauses

__all__ = ["NounPhrase", "Refusal", "RulesRouter", "normalise", "parse_np", "split_clauses"]
