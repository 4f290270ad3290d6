"""Conditionals: "if C, A; otherwise B", evaluated on the perceived scene before any step is chosen.

Surface forms (after :func:`semkin.semantics.rules.router.normalise`):

- ``if|when|should|in case|assuming|provided (that)|only if C[,| then] A[;,.] otherwise|else|or else|if not|
  failing that|if it isn't|... B`` (the else part is optional);
- ``A if C[,;] otherwise B`` and ``A, but only if C. Otherwise B``;
- ``A unless C, in which case B`` (= if C then B else A);
- ``check whether C. If so A ...``, ``check for X: if there is one, A ...``, ``compare X with Y: if C ...``
  (the check adds nothing to the condition); ``whichever of A and B is smaller, put it on the other`` (= if A
  is smaller than B, put A on B, otherwise B on A); ``..., the reverse if not`` / ``otherwise vice versa``
  (the else part is the then part's placement turned round: the router);
- questions: ``is|are|does C? (if so|if yes|then|yes?) A. (if not|otherwise|if no|no?) B``.

Conditions (a typed form, :class:`Condition`):

- ``side``: X is (further) left / right of Y, X is left of / right of Y (image directions; within
  the position margin is a clarify, never a guess);
- ``size``: X is bigger / larger / smaller / taller / shorter than Y, ``X > Y (in size)`` (a clear relative
  margin); "X is bigger", "X is the bigger one / of the two": Y is the other object the command names
  (the router finds it; none or several: clarify);
- ``exists``: there is (a) X, you see X, X exists / is present; ``count``: there are more than N /
  at least N / fewer than N X;
- ``hole``: X (a hole: "the centre hole of the square board") is empty / free / open / filled /
  occupied / taken / has a peg / has no peg;
- ``colour``: X is COLOUR / the COLOUR one.

A phrase that does not resolve to one object (two red cubes, "the red cube") is a clarify, as
anywhere else. "It" in the branches refers to the condition's subject. The branch taken and why
lands in the reasoning.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from semkin.library import SymObject
from semkin.semantics.rules.lexicon import COLORS, NUMBERS
from semkin.semantics.rules.refs import (
    POSITION_MARGIN_M,
    SIZE_MARGIN,
    Refusal,
    Resolver,
    describe,
    describe_all,
    parse_np,
)

_IF = r"(?:if|when|whenever|should|in case|assuming(?: that)?|provided(?: that)?|only if|in the event that)"
_ELSE = (r"(?:otherwise|else|or else|if not|failing that|if it isn't|if it is not|if it's not|if it doesn't|"
         r"if there isn't|if there is not|if there's not|if there aren't|if there are not|if no|if they aren't|"
         r"when it doesn't|when it isn't|when there aren't|when there isn't|if that's not the case|not\?|no\?)")
_THEN = r"(?:if so|if yes|if it is|if there is|if there are|then|yes\?|if that's the case)"
_NUM = r"\d+|" + "|".join(k for k in NUMBERS if " " not in k)


@dataclass(frozen=True)
class Condition:
    kind: str  # side | size | exists | count | hole | colour
    subject: str
    other: str | None = None
    word: str | None = None  # left/right, bigger/smaller, empty/filled, colour
    number: int | None = None
    text: str = ""


@dataclass(frozen=True)
class Conditional:
    cond: Condition
    then: str
    otherwise: str | None
    anchor: str | None = None  # the action "it" in the condition refers to ("A unless C": A); default ``then``


#: Said before a condition and adding nothing to it: "check whether C", "compare X with Y: if ...".
_CHECK = [(re.compile(r"^(?:(?:could|can|would|will) you\s+)?(?:first\s+)?(?:check|see|look|find out|tell me)\s+(?:whether|if)\s+(.+?)\s*[.?:;,]\s*"
                      rf"(?:{_THEN}|if it is|if they are)?[,.]?\s*(.+)$"), r"if \1, \2"),
          (re.compile(r"^(?:(?:could|can|would|will) you\s+)?(?:check|look)\s+for\s+(.+?)\s*[:.;,]\s*if there is one,?\s*(.+)$"), r"if there is \1, \2"),
          (re.compile(r"\s*[;,.]\s*(?:and\s+)?(the reverse|vice versa|the opposite|the other way (?:a)?round) if not$"),
           r"; otherwise \1"),
          (re.compile(r"^(?:(?:could|can|would|will) you\s+)?(?:check|look at|take a look at)\s+(the [^:.;?]+?)\s*[:.;?]\s*if "
                      r"(?:it is|it's)\s+"), r"if \1 is "),
          (re.compile(r"^compare\s+.+?\s+(?:with|and|to|against)\s+.+?\s*[:.;,]\s*(?=if\b|when\b)"), "")]
#: "whichever of A and B is smaller, put it on (top of) the other (one)".
_WHICHEVER = re.compile(r"^whichever of (.+?) and (.+?) is (?:the )?(bigger|larger|smaller|taller|shorter)(?: one)?,?\s+"
                        r"(\w+) it (on|onto|on top of|in|into) the other(?: one)?$")


def split_conditional(text: str, is_clause: Callable[[str], bool],
                      is_placement: Callable[[str], bool] | None = None) -> Conditional | None:
    """The parts of a conditional command, or None when ``text`` is not one. ``is_clause`` tells
    whether a text starts with an action (a verb the router knows), to find where C ends without a comma;
    ``is_placement`` whether a whole text is a verbless placement ("small red cube on the green one"), taken
    as the action of "A if C"."""
    t = text.strip(" .!")
    for pat, rep in _CHECK:
        t = pat.sub(rep, t)
    m = _WHICHEVER.fullmatch(t)
    if m:
        a, b, adj, verb, prep = m.groups()
        return Conditional(parse_condition(f"{a} is {adj} than {b}"), f"{verb} {a} {prep} {b}", f"{verb} {b} {prep} {a}")
    # A unless C, in which case B  ->  if C: B else A
    m = re.fullmatch(r"(.+?),?\s+unless\s+(.+?),\s*in which case\s+(.+)", t)
    if m:
        return Conditional(parse_condition(m.group(2)), m.group(3), m.group(1), anchor=m.group(1))
    # question: is C? then A. if not, B
    m = re.fullmatch(rf"(is|are|does|do)\s+(.+?)\?\s*{_THEN}?[,.]?\s*(.+?)(?:[.;!,]\s*|\s+){_ELSE}[,.]?\s*(.+)", t)
    if m:
        return Conditional(parse_condition(declarative(m.group(1), m.group(2))), m.group(3), m.group(4))
    # if C, A; otherwise B
    m = re.fullmatch(rf"{_IF}\s+(.+?)(?:[;.!,]\s*|\s+){_ELSE}[,.]?\s*(.+)", t)
    body: tuple[str, str | None] | None = None
    if m:
        body = (m.group(1), m.group(2))
    else:
        m = re.fullmatch(rf"{_IF}\s+(.+)", t)
        if m:
            body = (m.group(1), None)
    if body is not None:
        cond_text, action = _cut(body[0], is_clause)
        return Conditional(parse_condition(cond_text), action, body[1])
    # A if C, otherwise B  /  A, but only if C. otherwise B
    m = re.fullmatch(rf"(.+?),?\s+(?:but\s+)?(?:only\s+)?if\s+(.+?)(?:[;.!,]\s*|\s+){_ELSE}[,.]?\s*(.+)", t) or \
        re.fullmatch(r"(.+?),?\s+(?:but\s+)?(?:only\s+)?if\s+(.+)", t)
    if m and (is_clause(m.group(1)) or (is_placement is not None and is_placement(m.group(1)))):
        return Conditional(parse_condition(m.group(2)), m.group(1), m.group(3) if m.lastindex == 3 else None)
    return None


def _cut(text: str, is_clause: Callable[[str], bool]) -> tuple[str, str]:
    """Split "C, A" / "C then A" / "C A" (A starting with a verb) into the condition and the action."""
    m = re.match(r"(.+?)(?:,\s*|\s+then\s+|\?\s*(?:then\s+|if so,?\s+)?|\s*->\s*)(.+)$", text)
    if m and is_clause(m.group(2)):
        return m.group(1), m.group(2)
    words = text.split()
    for i in range(1, len(words)):
        rest = " ".join(words[i:])
        if is_clause(rest):
            return " ".join(words[:i]).rstrip(","), rest
    raise Refusal("infeasible", f"{text!r}: I cannot tell where the condition ends and the action starts; "
                  "say 'if ..., press ...'")


_PREDICATE = re.compile(r"\b(?:(?:further|farther|more)\s+)?(?:left|right)\s+(?:of|than)\b|"
                        r"\b(?:bigger|larger|smaller|taller|shorter)\b|"
                        r"\b(?:(?:already|still)\s+)?(?:empty|free|open|unfilled|vacant|filled|full|occupied|taken|pegged)\s*$|"
                        rf"\b(?:the\s+)?(?:{'|'.join(sorted(COLORS, key=len, reverse=True))})(?:\s+one)?\s*$")


def declarative(aux: str, rest: str) -> str:
    """A yes/no question's statement: "is there a X" -> "there is a X", "is the left bowl yellow" -> "the
    left bowl is yellow" ("is" goes before the predicate: a side, a size, a hole state or a colour).
    ``do`` / ``does`` questions ("does X have a peg") keep their verb's statement form."""
    rest = rest.strip()
    if aux in ("is", "are") and rest.startswith("there "):
        return f"there {aux} {rest[6:]}"
    if aux in ("does", "do"):
        return re.sub(r"\bhave\b", "has" if aux == "does" else "have", rest, count=1)
    m = _PREDICATE.search(rest)
    if m and m.start() > 0:
        return f"{rest[:m.start()].strip()} {aux} {rest[m.start():]}"
    return rest


def parse_condition(text: str) -> Condition:
    t = " ".join(text.strip(" ?,.").split())
    t = re.sub(r"\bon the (left|right) of\b", r"\1 of", t)
    t = re.sub(r"\bto the (left|right) of\b", r"\1 of", t)
    t = re.sub(r"\bit's\b", "it is", t)
    # "the blue button is to its left": left of it (the action's object, bound by the router).
    t = re.sub(r"\b(?:to|on|at) (?:its|their) (left|right)(?: side)?$", r"\1 of it", t)
    # "X > Y in size", "X < Y": bigger / smaller than.
    t = re.sub(r"\s*>\s*", " is bigger than ", t)
    t = re.sub(r"\s*<\s*", " is smaller than ", t)
    t = re.sub(r"\s+in size$", "", t)
    # "X is the bigger of the two", "X is the bigger one", "X is bigger": compared with the other object the
    # command names (``other`` unset; the router finds it).
    t = re.sub(r"\bis (?:the )?(bigger|larger|smaller|taller|shorter)(?: one| of the two| of them| of both)?$", r"is \1", t)
    # "three or more cubes" = at least three; "there be" (after "should"); "the table has N X" = there are N X.
    t = re.sub(rf"\b({_NUM})\s+or\s+more\b", r"at least \1", t)
    t = re.sub(r"\bthere be\b", "there are", t)
    t = re.sub(r"^(?:the )?(?:table|desk|counter|scene|workspace)\s+(?:has|holds|shows)\s+", "there are ", t)
    # "the square board has an empty centre": its centre is empty.
    t = re.sub(r"^(the .+?) (?:has|shows) an? (empty|free|open|filled|occupied) (.+)$", r"the \3 of \1 is \2", t)
    # "there is a peg in X" / "there's no peg in X": the hole X is filled / empty.
    m = re.fullmatch(r"(?:there (?:is|are)|there's|theres)\s+(a|no|any)\s+peg\s+(?:in|at)\s+(.+)", t)
    if m:
        return Condition("hole", m.group(2), word="empty" if m.group(1) == "no" else "filled", text=t)
    m = re.fullmatch(rf"(?:there (?:is|are)|there's|theres|you (?:can )?see|you find|you spot)\s+"
                     rf"(more than|over|at least|fewer than|less than)\s+({_NUM})\s+(.+?)"
                     r"(?:\s+(?:on|in) the (?:table|desk|counter|scene|workspace)|\s+around|\s+here)?", t) or \
        re.fullmatch(rf"(more than|over|at least|fewer than|less than)\s+({_NUM})\s+(.+?)\s+(?:are|is)"
                     r"(?:\s+(?:on|in) the (?:table|desk|counter|scene|workspace)|\s+around|\s+here)?", t)
    if m:
        n = int(m.group(2)) if m.group(2).isdigit() else NUMBERS[m.group(2)]
        return Condition("count", m.group(3), word=m.group(1), number=n, text=t)
    m = re.fullmatch(r"(?:there (?:is|are)|there's|theres|you (?:can )?see|you find|you spot)\s+(.+?)"
                     r"(?:\s+(?:on|in) the (?:table|desk|counter|scene|workspace)|\s+around|\s+here)?", t) or \
        re.fullmatch(r"(.+?)\s+(?:exists|is present|is there|is in the scene|is on the (?:table|desk))", t)
    if m:
        return Condition("exists", m.group(1), text=t)
    m = re.fullmatch(r"(.+?)\s+(?:is\s+|lies\s+|sits\s+|be\s+|is lying\s+|is sitting\s+)?(?:further\s+|farther\s+|more\s+)?"
                     r"(left|right)\s+(?:of|than)\s+(.+)", t)
    if m:
        return Condition("side", m.group(1), m.group(3), m.group(2), text=t)
    m = re.fullmatch(r"(.+?)\s+(?:is\s+|be\s+)?(bigger|larger|smaller|taller|shorter)\s+than\s+(.+)", t)
    if m:
        return Condition("size", m.group(1), m.group(3), m.group(2), text=t)
    m = re.fullmatch(r"(.+?)\s+(?:is|be)\s+(bigger|larger|smaller|taller|shorter)", t)
    if m:
        return Condition("size", m.group(1), None, m.group(2), text=t)
    m = re.fullmatch(r"(.+?)\s+(?:is\s+|be\s+|has been\s+)?(?:already\s+|still\s+)?(empty|free|open|unfilled|vacant|filled|"
                     r"full|occupied|taken|pegged)", t)
    if m:
        return Condition("hole", m.group(1), word=m.group(2), text=t)
    m = re.fullmatch(r"(.+?)\s+(?:already\s+)?(has|holds|has got)\s+(a|no)\s+peg(?:\s+in it)?", t)
    if m:
        return Condition("hole", m.group(1), word="filled" if m.group(3) == "a" else "empty", text=t)
    m = re.fullmatch(r"(.+?)\s+(?:is|be|looks?)\s+(?:the\s+)?(\w+)(?:\s+one)?", t)
    if m and m.group(2) in COLORS:
        return Condition("colour", m.group(1), word=COLORS[m.group(2)], text=t)
    raise Refusal("infeasible", f"I do not understand the condition {t!r}; conditions: X is left/right of Y, X is "
                  "bigger/smaller than Y, there is a X, there are more than N X, the hole ... is empty/filled, X is COLOUR")


def evaluate(cond: Condition, ref: Resolver, hole: Callable[[str], SymObject]) -> tuple[bool, list[SymObject]]:
    """(truth, the subject's objects) on the resolver's world. Raises :class:`Refusal` (clarify) when
    a phrase is ambiguous or a comparison too close to call."""
    if cond.kind in ("exists", "count"):
        np_ = parse_np(cond.subject)
        try:
            found = ref._resolve(replace(np_, plural=True, quant=None, count=None),
                                 None, "", None, ())
        except Refusal as r:
            if r.status != "infeasible":
                raise
            found = []
        n = len(found)
        if cond.kind == "exists":
            ok = n > 0
        else:
            k = cond.number or 0
            ok = {"more than": n > k, "over": n > k, "at least": n >= k, "fewer than": n < k, "less than": n < k}[cond.word or ""]
        ref.notes.append(f"condition {cond.text!r}: {n} found ({describe_all(found) or 'none'}) -> {ok}")
        if cond.kind == "exists" and n > 1:
            raise Refusal("clarify", f"condition {cond.text!r}: {n} fit: {describe_all(found)}; which one?",
                          [o.id for o in found])
        return ok, found
    if cond.kind == "hole":
        h = hole(cond.subject)
        ok = bool(h.filled) == (cond.word in ("filled", "full", "occupied", "taken", "pegged"))
        ref.notes.append(f"condition {cond.text!r}: {describe(h)} -> {ok}")
        return ok, [h]
    (a,) = ref.resolve(parse_np(cond.subject))
    if cond.kind == "colour":
        ok = a.color == cond.word
        ref.notes.append(f"condition {cond.text!r}: {describe(a)} -> {ok}")
        return ok, [a]
    if cond.other is None:
        raise Refusal("clarify", f"condition {cond.text!r}: {cond.word} than what?", [a.id])
    other = cond.other
    if re.fullmatch(r"(?:the )?(?:\w+ )?one", other):
        other = re.sub(r"\bone$", "", other).strip() + " " + (parse_np(cond.subject).noun or "one")
    (b,) = ref.resolve(parse_np(other.strip()))
    if a.id == b.id:
        raise Refusal("clarify", f"condition {cond.text!r} compares {describe(a)} with itself")
    if cond.kind == "side":
        d = float(a.position[1] - b.position[1]) * (1 if cond.word == "left" else -1)
        if abs(d) < POSITION_MARGIN_M:
            raise Refusal("clarify", f"condition {cond.text!r}: {describe(a)} and {describe(b)} are too close to tell",
                          [a.id, b.id])
        ok = d > 0
    else:
        def vol(o: SymObject) -> float:
            x, y, z = o.extents
            return x * y * max(z, 1e-3) if cond.word in ("bigger", "larger", "smaller") else z
        va, vb = vol(a), vol(b)
        if abs(va - vb) < SIZE_MARGIN * max(va, vb):
            raise Refusal("clarify", f"condition {cond.text!r}: {describe(a)} and {describe(b)} are about the same size",
                          [a.id, b.id])
        ok = (va > vb) == (cond.word in ("bigger", "larger", "taller"))
    ref.notes.append(f"condition {cond.text!r}: {describe(a)} vs {describe(b)} -> {ok}")
    return ok, [a]
