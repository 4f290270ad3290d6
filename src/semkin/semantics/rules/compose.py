"""The compositional front of the rules router: surface -> tokens -> parse -> logical form -> steps.

1. :func:`surface`: lower case, quotes, hyphens, British/American spelling, filler ("please",
   "could you"), number words and units (``ten centimetres`` -> ``10 cm``), typos within one edit of
   a grammar word (:func:`semkin.semantics.rules.lexicon.correct_typos`).
2. :func:`lex`: each word becomes one token of its word class (``COLOR``, ``NOUN``, ``SIZE``,
   ``NUM``, ``UNIT``, ``PUTV`` / ``PICKV`` from the primitives' ``ROUTER`` hooks, ...) or, for a
   function word of the grammar, its own capitalised type. A word of no class: :class:`NoParse`.
3. ``grammar.lark`` (Earley): the structure; :class:`_ToForm` turns the tree into the logical form
   (the dataclasses below).
4. :class:`Evaluator`: binds the logical form to the perceived scene (noun phrases through
   :class:`~semkin.semantics.rules.refs.Resolver`, which clarifies on ties and refuses what is not
   there), keeps a symbolic copy of the scene while it goes, and writes every decision into the
   notes that become the instance's ``reasoning``.

A command the grammar does not cover raises :class:`NoParse` and goes to the pattern fallback
(``rules/router.py``); a command it covers is answered here, refusals included.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from semkin.core.directions import canonical, direction_xy
from semkin.core.errors import SemkinError
from semkin.library import Primitive, SymbolicError, SymbolicWorld, SymObject
from semkin.library.positions import OFFSET_RANGE_M
from semkin.semantics.instance import Step
from semkin.semantics.rules.lexicon import COLORS, NOUNS, SIZE_WORDS, correct_typos
from semkin.semantics.rules.refs import Refusal, Resolver, describe, describe_all, parse_np

GRAMMAR_PATH = Path(__file__).with_name("grammar.lark")


class NoParse(SemkinError):
    """The grammar does not cover the command (``word``: the first word of no class, if any)."""

    def __init__(self, reason: str, word: str | None = None) -> None:
        super().__init__(reason)
        self.word = word


# --- the logical form ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Entity:
    """A description of marks: the noun phrase as said (``text``), read by
    :func:`~semkin.semantics.rules.refs.parse_np` (colours, kind, size and position words, counts,
    quantifiers, coordination); ``pronoun`` for it / them / that (the last objects named)."""

    text: str
    pronoun: bool = False


@dataclass(frozen=True)
class Named:
    """A named workspace location: ``centre`` or an image direction (``forward_left`` ...)."""

    name: str


@dataclass(frozen=True)
class Offset:
    """``distance_m`` in image ``direction`` from ``ref`` (None: the last object named, "to its left");
    ``more``: "another 7 cm below that" (from where ``ref`` was put)."""

    direction: str
    distance_m: float
    ref: Entity | None
    more: bool = False


@dataclass(frozen=True)
class Between:
    """Midway between two objects."""

    a: Entity
    b: Entity


Where = Named | Offset | Between


@dataclass(frozen=True)
class PlaceAt:
    """Put ``obj`` at a table position (``place_at``)."""

    obj: Entity
    where: Where


@dataclass(frozen=True)
class PlaceOn:
    """Put ``obj`` onto / into ``target`` (``pick_and_place``); ``target`` None: the last target
    ("the same bowl", "there", "into it too"); ``prep`` as said (into a box means a tray first)."""

    obj: Entity
    target: Entity | None
    prep: str
    again: bool = False  # "too" / "as well" was said


@dataclass(frozen=True)
class Pick:
    """Pick ``obj`` up: the next clause says where it goes."""

    obj: Entity


@dataclass(frozen=True)
class PutBack:
    """Put ``obj`` back where it was at the start (``place_at`` at ``start of N``)."""

    obj: Entity


@dataclass(frozen=True)
class Member:
    """One object of an explicit tower; ``role`` bottom / middle / top when said."""

    obj: Entity
    role: str | None = None


@dataclass(frozen=True)
class Tower:
    """A tower: ``whole`` (all of them, ordered by ``order``: ``big_down`` / ``big_up`` / ``by_size``)
    or explicit ``members`` bottom-up."""

    whole: Entity | None
    members: tuple[Member, ...] = ()
    order: tuple[str, ...] = ()
    top_down: bool = False


@dataclass(frozen=True)
class Row:
    """Objects in a line through ``anchor`` (which stays): ``items`` in order along ``direction``
    (the image direction from one item to the next), ``spacing_m`` between neighbours."""

    items: tuple[Entity, ...]
    direction: str | None
    spacing_m: float
    anchor: Entity | None = None
    anchor_first: bool = False  # the anchor precedes items[0] (it is not among them)


@dataclass(frozen=True)
class Intro:
    """"Make a row below the red cube:" — names the anchor the next clauses refer to (no step)."""

    anchor: Entity


@dataclass(frozen=True)
class Corners:
    """One object per workspace corner: the biggest (``big_first``) or smallest at ``start``, going
    clockwise (``clockwise``) by size."""

    objects: Entity
    start: str | None
    clockwise: bool | None
    big_first: bool | None


@dataclass(frozen=True)
class Match:
    """Each of ``objects`` into the one ``targets`` mark of its own colour (distributive)."""

    objects: Entity
    targets: Entity
    sort: bool = False  # "sort the blocks onto the plates by colour": those of a colour no target has stay


Action = PlaceAt | PlaceOn | Pick | PutBack | Tower | Row | Intro | Corners | Match


@dataclass(frozen=True)
class Command:
    """A sequence of actions, in the order said."""

    actions: tuple[Action, ...]


# --- surface ---------------------------------------------------------------------------------------
_NUMBER_WORDS = {"two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
                 "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16,
                 "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40,
                 "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90, "hundred": 100}
_UNITS = {"cm": 0.01, "mm": 0.001, "m": 1.0}
_SURFACE: list[tuple[str, str]] = [
    (r"[’‘`]", "'"), (r"[\"“”()]", " "),
    (r"\b(?:centimet(?:re|er)s?|cms)\b", "cm"), (r"\b(?:millimet(?:re|er)s?|mms)\b", "mm"),
    (r"\bmet(?:re|er)s?\b", "m"),
    (r"(\d)(cm|mm|m)\b", r"\1 \2"),
    (r"\bcent(?:er|re)\b", "centre"), (r"\bneighbors?\b", "neighbours"), (r"\bneighbour\b", "neighbours"),
    (r"\bgray\b", "grey"), (r"\bdis[ck]s?\b", "plate"), (r"\bcolor", "colour"),
    (r"\b(?:counter|anti)[- ]?clockwise\b", "counterclockwise"),
    (r"\bit's (colou?r)\b", r"its \1"), (r"\bit's\b", "it is"), (r"\bdon't\b", "do not"), (r"\bthat's\b", "that is"),
    (r"^\s*(?:please\s+)?(?:could|can|would|will) you(?: please)?\s+", " "),
    (r"^\s*(?:i'd|i would) like (?:you to )?", " "), (r"^\s*i want (?:you to )?", " "),
    (r"\bplease\b", " "), (r",?\s*\b(?:thanks|thank you|for me)\b", " "),
    (r"\?", " "), (r"!", " "),
    (r"(?<=\d)-(?=[a-z])", " "), (r"(?<=[a-z])-(?=[a-z])", " "),
    (r"\s*([,;:.])(?!\d)\s*", r" \1 "),
]


def surface(text: str, vocabulary: set[str]) -> tuple[str, list[str]]:
    """The command in the grammar's surface form, and notes on what was rewritten."""
    notes: list[str] = []
    t = " " + text.lower().strip() + " "
    for a, b in _SURFACE:
        t = re.sub(a, b, t)
    # Number words before typos ("seventy" is not a misspelt "seventh").
    words = t.split()
    out: list[str] = []
    i = 0
    while i < len(words):
        w = words[i]
        if w in _NUMBER_WORDS:
            n = _NUMBER_WORDS[w]
            if n >= 20 and i + 1 < len(words) and words[i + 1] in _NUMBER_WORDS and _NUMBER_WORDS[words[i + 1]] < 10:
                n += _NUMBER_WORDS[words[i + 1]]
                i += 1
            out.append(str(n))
        elif w == "one" and i + 1 < len(words) and words[i + 1] in _UNITS:
            out.append("1")
        else:
            out.append(w)
        i += 1
    t = " ".join(out)
    fixed, typo_notes = correct_typos(t, vocabulary)
    notes.extend(typo_notes)
    return " ".join(fixed.split()), notes


# --- tokens ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Tok:
    type: str
    value: str


def _grammar_text() -> str:
    return GRAMMAR_PATH.read_text()


@functools.lru_cache(maxsize=1)
def function_words() -> frozenset[str]:
    """The grammar's function words (its capitalised terminals that are not word classes)."""
    names = set(re.findall(r"\b[A-Z][A-Z_]*\b", re.sub(r"//[^\n]*", "", _grammar_text())))
    return frozenset(n.lower() for n in names - set(WORD_CLASSES))


WORD_CLASSES = ("COLOR", "NOUN", "NOUNS", "SIZEADJ", "NUM", "UNIT", "DIR", "PUTV", "PICKV")
_DIR_WORDS = {"forward", "forwards", "ahead", "backward", "backwards", "upward", "upwards", "downward", "downwards"}
_PLURALS = {"boxes": "box", "dishes": "dish", "switches": "switch", "brushes": "brush", "pencils": "pencil"}


@functools.lru_cache(maxsize=8)
def _verbs(library_key: tuple[tuple[str, tuple[str, ...]], ...]) -> tuple[frozenset[str], frozenset[str]]:
    put: set[str] = set()
    pick: set[str] = set()
    for cls, words in library_key:
        if cls == "place":
            put.update(words)
        elif cls == "pick":
            pick.update(words)
    put |= {"move", "carry"}
    pick |= {"raise", "lift"}
    own = set(function_words())
    return frozenset(put - {"stack", "insert", "plug"}), frozenset(pick - own)


def verb_words(library: Mapping[str, Primitive]) -> tuple[frozenset[str], frozenset[str]]:
    """(place verbs, pick verbs) from the primitives' ``ROUTER`` hooks."""
    key = tuple(sorted((cls, tuple(ws)) for p in library.values() for cls, ws in p.router.verbs.items()))
    return _verbs(key)


def vocabulary(library: Mapping[str, Primitive]) -> set[str]:
    put, pick = verb_words(library)
    nouns = {n for n in NOUNS if n != "one"}
    return (set(function_words()) | set(COLORS) | nouns | {n + "s" for n in nouns} | set(_PLURALS) | set(SIZE_WORDS)
            | set(_UNITS) | _DIR_WORDS | put | pick | {",", ";", ":", "."})


def lex(text: str, library: Mapping[str, Primitive]) -> list[Tok]:
    """One token per word; :class:`NoParse` naming the first word the grammar has no class for."""
    put, pick = verb_words(library)
    fw = function_words()
    nouns = {n for n in NOUNS if n != "one"}
    punct = {",": "COMMA", ";": "SEMI", ":": "COLON", ".": "STOP"}
    out: list[Tok] = []
    for w in text.split():
        if w in punct:
            out.append(Tok(punct[w], w))
        elif re.fullmatch(r"\d+(?:\.\d+)?", w):
            out.append(Tok("NUM", w))
        elif w in _UNITS:
            out.append(Tok("UNIT", w))
        elif w in COLORS:
            out.append(Tok("COLOR", w))
        elif w in SIZE_WORDS and w not in fw:
            out.append(Tok("SIZEADJ", w))
        elif w in nouns:
            out.append(Tok("NOUN", w))
        elif w in _PLURALS or (w.endswith("s") and w[:-1] in nouns):
            out.append(Tok("NOUNS", w))
        elif w in put:
            out.append(Tok("PUTV", w))
        elif w in pick:
            out.append(Tok("PICKV", w))
        elif w in fw:
            out.append(Tok(w.upper(), w))
        elif w in _DIR_WORDS:
            out.append(Tok("DIR", w))
        else:
            raise NoParse(f"the grammar has no word {w!r}", w)
    return out


@functools.lru_cache(maxsize=1)
def parser() -> Any:
    """The Earley parser of ``grammar.lark`` over :func:`lex`'s tokens."""
    from lark import Lark
    from lark.lexer import Lexer, Token

    class _Lexer(Lexer):
        def __init__(self, lexer_conf: Any) -> None:
            pass

        def lex(self, data: Any) -> Any:  # type: ignore[override]
            for t in data:
                yield Token(t.type, t.value)

    text = _grammar_text()
    used = set(re.findall(r"\b[A-Z][A-Z_]*\b", re.sub(r"//[^\n]*", "", text)))
    return Lark(text + "\n%declare " + " ".join(sorted(used)) + "\n", parser="earley", lexer=_Lexer,
                ambiguity="resolve", start=["start", *(f"s_{f}" for f in FAMILIES)])


#: Clause families and the words that call for each (besides placements, always in).
FAMILIES: dict[str, frozenset[str]] = {
    "place": frozenset(),
    "tower": frozenset({"TOWER", "STACK", "PILE"}),
    "row": frozenset({"ROW", "LINE", "COLUMN", "FLANK", "EITHER"}),
    "corners": frozenset({"CORNERS", "PER", "EACH", "EVERY"}),
    "match": frozenset({"COLOUR", "MATCHING", "MATCHES", "SORT", "MATCH", "THERE", "TOO", "WELL"}),
}


def start_symbol(toks: Sequence[Tok]) -> str:
    """The start symbol for these tokens: the one family their words call for, else the whole grammar."""
    types = {t.type for t in toks}
    fams = [f for f, words in FAMILIES.items() if words & types]
    if "corners" in fams and not ({"CORNER", "CORNERS"} & types):
        fams.remove("corners")
    if not fams:
        return "s_place"
    return f"s_{fams[0]}" if len(fams) == 1 else "start"


# --- tree -> logical form --------------------------------------------------------------------------
def _words(node: Any) -> list[str]:
    from lark import Token, Tree

    if isinstance(node, Token):
        return [str(node)]
    if isinstance(node, Tree):
        return [w for c in node.children for w in _words(c)]
    return []


def _sub(node: Any, name: str) -> list[Any]:
    from lark import Tree

    return [c for c in node.children if isinstance(c, Tree) and c.data == name]


def _first(node: Any, name: str) -> Any:
    from lark import Tree

    for c in node.iter_subtrees_topdown():
        if isinstance(c, Tree) and c.data == name:
            return c
    return None


def _entity(node: Any) -> Entity:
    ws = _words(node)
    text = " ".join(ws).replace(" ,", ",")
    if node.data == "pron":
        return Entity(text, pronoun=True)
    # A bare colour or size is "the red one".
    if not any(w in NOUNS or w.rstrip("s") in NOUNS or w in _PLURALS for w in ws):
        text = text + " one"
    return Entity(text)


_DIRS = {"left": "left", "right": "right", "up": "forward", "down": "back", "forward": "forward",
         "forwards": "forward", "ahead": "forward", "backward": "back", "backwards": "back", "upward": "forward",
         "upwards": "forward", "downward": "back", "downwards": "back", "below": "back", "under": "back",
         "beneath": "back", "underneath": "back", "above": "forward", "over": "forward", "lower": "back",
         "higher": "forward"}
_VERT = {"top": "forward", "upper": "forward", "far": "forward", "bottom": "back", "lower": "back", "near": "back"}


def _dist(node: Any) -> tuple[float, bool]:
    ws = _words(node)
    return float(ws[-2]) * _UNITS[ws[-1]], node.data == "dist_more"


def _dir_of(node: Any) -> str:
    for w in _words(node):
        if w in _DIRS:
            return _DIRS[w]
    raise NoParse(f"no direction in {' '.join(_words(node))!r}")


def _corner(node: Any) -> str:
    ws = _words(node)
    v = next((_VERT[w] for w in ws if w in _VERT), "")
    h = next((w for w in ws if w in ("left", "right")), "")
    return canonical("_".join(x for x in (v, h) if x))


def _position(node: Any) -> Where:
    d = node.data
    if d == "named_centre":
        return Named("centre")
    if d in ("named", "named_split"):
        return Named(_corner(node))
    if d in ("offset", "offset_its", "offset_open"):
        dist, more = _dist(_first(node, "dist") or node.children[0])
        if d == "offset":
            ref_node = next(c for c in node.children if getattr(c, "data", None) in ("np", "pron"))
            return Offset(_dir_of(_first(node, "reldir")), dist, _entity(ref_node), more)
        if d == "offset_its":
            return Offset(_dir_of(_first(node, "dir")), dist, None, more)
        raise NoParse("an offset without 'of X'")
    if d == "between":
        a, b = [c for c in node.children if getattr(c, "data", None) == "np"]
        return Between(_entity(a), _entity(b))
    raise NoParse(f"position {d!r}")


_POSITIONS = ("named", "named_split", "named_centre", "offset", "offset_its", "offset_open", "between")


def _nps(node: Any) -> list[Any]:
    return [c for c in node.children if getattr(c, "data", None) in ("np", "pron")]


def _size_sign(node: Any) -> int:
    w = next(w for w in _words(node) if w in SIZE_WORDS)
    return SIZE_WORDS[w][1]


def _order(piece: Any) -> str:
    kind = piece.data
    sizes = [_size_sign(n) for n in _sub(piece, "np_size")]
    if kind in ("big_down", "big_up"):
        s = sizes[0] if sizes else 1
        down = (kind == "big_down") == (s > 0)
        return "big_down" if down else "big_up"
    if kind == "from_to":
        return "big_down" if sizes[0] > 0 else "big_up"
    if kind == "sits_on":
        return "big_down" if "bigger" in _words(piece) or "larger" in _words(piece) else "big_up"
    return "by_size"


def _items(node: Any) -> tuple[Entity, ...]:
    return tuple(_entity(n) for n in _nps(node))


def _spacing(node: Any) -> float:
    d = _first(node, "dist")
    return _dist(d)[0]


def _row_dir(node: Any) -> str | None:
    if node is None:
        return None
    ws = _words(node)
    if "to" in ws and "left" in ws and "right" in ws:
        return "right" if ws.index("left") < ws.index("right") else "left"
    if "down" in ws:
        return "back"
    if "across" in ws:
        return "right"
    return _dir_of(node)


def to_form(tree: Any) -> Command:
    """The logical form of a parse tree."""
    actions: list[Action] = []
    top = _sub(tree, "clauses")[0] if tree.data == "start" else tree
    for c in top.children:
        if getattr(c, "data", None) in (None, "sep", "tail", "lead_o"):
            continue
        actions.extend(_action(c))
    actions = [a for i, a in enumerate(actions)
               if not (isinstance(a, Corners) and a.start is None and a.clockwise is None and a.big_first is None
                       and any(isinstance(b, PlaceAt) for b in actions[i + 1:]))]
    return Command(tuple(actions))


def _action(c: Any) -> list[Action]:
    d = c.data
    if d == "place_at":
        np_ = _nps(c)[0]
        pos = next(x for x in c.children if getattr(x, "data", None) in _POSITIONS)
        return [PlaceAt(_entity(np_), _position(pos))]
    if d == "place_on":
        obj = _entity(_nps(c)[0])
        prep = _words((_sub(c, "inprep") or _sub(c, "inprep_on"))[0])[0]
        t = _sub(c, "target")[0]
        again = bool(_sub(c, "too"))
        tw = _words(t)
        if tw[0] in ("there",) or tw[:2] == ["the", "same"] or (tw[0] == "that" and _sub(t, "kind")):
            return [PlaceOn(obj, None, prep, again=True)]
        tn = _nps(t)[0]
        target = _entity(tn)
        if target.pronoun and again:
            return [PlaceOn(obj, None, prep, again=True)]
        return [PlaceOn(obj, target, prep, again)]
    if d == "pick":
        return [Pick(_entity(_nps(c)[0]))]
    if d == "back":
        return [PutBack(_entity(_nps(c)[0]))]
    if d == "tower_all":
        order = tuple(_order(o.children[-1]) for o in _sub(c, "order"))
        return [Tower(_entity(_nps(c)[0]), order=order)]
    if d == "tower_members":
        whole = [n for n in c.children if getattr(n, "data", None) == "np"]
        mems = _sub(c, "members")[0]
        members: list[Member] = []
        for m in _sub(mems, "member"):
            role_node = _sub(m, "role")
            role = None
            if role_node:
                ws = _words(role_node[0])
                role = ("bottom" if {"bottom", "base", "first"} & set(ws) else
                        "top" if {"top", "last"} & set(ws) else "middle")
            members.append(Member(_entity(_nps(m)[0]), role))
        top_down = any("down" in _words(b) for b in _sub(mems, "bottom_up"))
        return [Tower(_entity(whole[0]) if whole else None, tuple(members), top_down=top_down)]
    if d in ("row_after", "row_keep", "row_going", "row_flank", "row_either", "row_intro"):
        return [_row(c)]
    if d == "match":
        kind = " ".join(_words(_sub(c, "kind")[0]))
        return [Match(_entity(_nps(c)[0]), Entity("every " + kind.removesuffix("es" if kind.endswith("xes") else "s")),
                      sort="sort" in _words(c))]
    if d == "corners":
        if not _nps(_sub(c, "corner_head")[0]):
            return []  # "Corners: red top left, ...": the placements that follow say it all
        return [_corners(c)]
    raise NoParse(f"clause {d!r}")


def _row(c: Any) -> Action:
    d = c.data
    if d == "row_intro":
        return Intro(_entity(_nps(c)[0]))
    if d == "row_after":
        items = _items(_sub(c, "items")[0])
        anchor = _entity(_nps(c)[0])
        return Row(items, _dir_of(_first(c, "reldir")), _spacing(_sub(c, "spacing")[0]), anchor, anchor_first=True)
    if d == "row_going":
        items = _items(_sub(c, "items")[0])
        anchor = _entity(_nps(c)[0])
        return Row(items, _dir_of(_sub(c, "going")[0]), _spacing(_sub(c, "spacing")[0]), anchor, anchor_first=True)
    if d == "row_keep":
        items = _items(_sub(c, "items")[0])
        keep = _sub(c, "keep")
        sp = _sub(c, "spacing")[0]
        kept: Entity | None = _entity(_nps(keep[0])[0]) if keep else (_entity(_nps(sp)[0]) if _nps(sp) else None)
        rd = _sub(c, "row_dir") or [x for s in _sub(c, "row_shape") for x in _sub(s, "row_dir")]
        direction = _row_dir(rd[0]) if rd else None
        if direction is None:
            ws = _words(_sub(c, "row_shape")[0]) if _sub(c, "row_shape") else []
            direction = "back" if "vertical" in ws or "column" in ws else "right" if "horizontal" in ws else None
        return Row(items, direction, _spacing(sp), kept)
    if d == "row_flank":
        mid, left, right = (_entity(n) for n in _nps(c))
        return Row((left, mid, right), "right", _dist(_first(c, "dist"))[0], mid)
    # row_either: "the green and yellow cubes either side of the cylinder, 6 cm away, green on the left"
    items_np, mid, first = _nps(_sub(c, "items")[0]), _nps(c)[0], _nps(c)[1]
    parts = [_entity(n) for n in items_np]
    side = _words(_sub(c, "horiz")[0])[0]
    return _either(parts, _entity(mid), _entity(first), side, _dist(_first(c, "dist"))[0])


def _either(parts: list[Entity], mid: Entity, first: Entity, side: str, d: float) -> Row:
    # Two objects given as one phrase ("the green and yellow cubes") are split by the evaluator.
    return Row((first, mid, *parts), "right" if side == "left" else "left", d, mid)


def _corners(c: Any) -> Corners:
    head = _sub(c, "corner_head")[0]
    objs = _entity(_nps(head)[0])
    if not any(w in ("all", "every", "each", "both") or w.endswith("s") for w in objs.text.split()[-1:] + objs.text.split()[:1]):
        objs = Entity("every " + objs.text.removeprefix("a ").removeprefix("one "))  # "one cube per corner": every cube
    start: str | None = None
    clockwise: bool | None = None
    big_first: bool | None = None
    for p in c.children[1:]:
        if getattr(p, "data", "sep") == "sep":
            continue
        ws = _words(p)
        if p.data == "c_start_big":
            big_first = _size_sign(_sub(p, "np_size")[0]) > 0
            start = _corner(_sub(p, "corner_name")[0])
        elif p.data == "c_turn":
            clockwise = "clockwise" in ws
        elif p.data == "c_from":
            start = _corner(_sub(p, "corner_name")[0])
        elif p.data == "c_big_first":
            big_first = True
        elif p.data == "c_from_to":
            big_first = _size_sign(_sub(p, "np_size")[0]) > 0
        elif p.data == "c_each":
            big_first = SIZE_WORDS[next(w for w in ws if w in SIZE_WORDS)][1] < 0
    return Corners(objs, start, clockwise, big_first)


# --- evaluation -------------------------------------------------------------------------------------
#: Corners in clockwise order (image directions).
CLOCKWISE = ("forward_left", "forward_right", "back_right", "back_left")
#: Two objects whose volumes differ by less than this (relative) tie for a size order.
SIZE_TIE = 0.10


@dataclass
class Evaluator:
    """Binds a :class:`Command` to a scene: steps over mark ids, or a :class:`Refusal`."""

    world: SymbolicWorld
    library: Mapping[str, Primitive]
    notes: list[str] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)
    pending: list[SymObject] = field(default_factory=list)
    #: where an object was put in this command: id -> (direction, distance from the reference, reference id)
    placed: dict[int, tuple[str, float, int] | None] = field(default_factory=dict)
    #: the last object a position was given from ("it" / "its" / "that" in "... 6 cm right of it"),
    #: and the last offset said (direction, distance, reference id) for "another 7 cm below that"
    last_ref: SymObject | None = None
    last_target: SymObject | None = None
    last_offset: tuple[str, float, int] | None = None

    def __post_init__(self) -> None:
        self.ref = Resolver(self.world)
        self.ref.notes = self.notes

    def run(self, cmd: Command) -> list[Step]:
        for a in cmd.actions:
            self.notes.append(f"clause: {_describe(a)}")
            self._commit(self._action(a))
        if self.pending:
            raise Refusal("clarify", f"where should {describe_all(self.pending)} go? say where to put it",
                          [o.id for o in self.pending])
        if not self.steps:
            raise Refusal("clarify", "the command asks for nothing the robot can do")
        return self.steps

    # --- binding ------------------------------------------------------------------------------
    def _marks(self, e: Entity, role: str, shapes: Sequence[str] | None = None) -> list[SymObject]:
        out = self.ref.resolve(parse_np(e.text), shapes=shapes, role=role)
        self.ref.last = list(out)
        return out

    def _one(self, e: Entity, role: str, shapes: Sequence[str] | None = None) -> SymObject:
        out = self._marks(e, role, shapes)
        if len(out) != 1:
            raise Refusal("clarify", f"{e.text!r} fits {len(out)} marks: {describe_all(out)}; which one?",
                          [o.id for o in out])
        return out[0]

    def _movable(self) -> tuple[str, ...]:
        return tuple(self.library["place_at"].slots["object"].shapes) if "place_at" in self.library else ()

    def _pickable(self) -> tuple[str, ...]:
        return tuple(self.library["pick_and_place"].slots["pick_frame"].shapes)

    def _commit(self, steps: list[Step]) -> None:
        if not steps:
            return
        try:
            self.world = self.world.apply(steps, dict(self.library))
        except SymbolicError as e:
            raise Refusal("infeasible", str(e).split("): ", 1)[-1]) from None
        self.ref.world = self.world
        self.ref.last = [self.world.objects[o.id] for o in self.ref.last if o.id in self.world.objects]
        self.steps.extend(steps)

    def _need(self, primitive: str) -> None:
        if primitive not in self.library:
            raise Refusal("infeasible", f"the library has no {primitive!r} primitive; primitives: "
                          + ", ".join(sorted(self.library)))

    # --- actions --------------------------------------------------------------------------------
    def _action(self, a: Action) -> list[Step]:
        if isinstance(a, Pick):
            self.pending = self._marks(a.obj, "to pick", self._pickable())
            self.notes.append(f"picked {describe_all(self.pending)}: waiting for where it goes")
            return []
        if isinstance(a, PlaceAt):
            return self._place_at(a)
        if isinstance(a, PlaceOn):
            return self._place_on(a)
        if isinstance(a, PutBack):
            return self._put_back(a)
        if isinstance(a, Tower):
            return self._tower(a)
        if isinstance(a, Row):
            return self._row(a)
        if isinstance(a, Match):
            return self._match(a)
        if isinstance(a, Intro):
            self.last_ref = self._one(a.anchor, "the row's anchor")
            return []
        return self._corners(a)

    def _objects_to_move(self, e: Entity) -> list[SymObject]:
        if e.pronoun and self.pending:
            objs, self.pending = self.pending, []
            return objs
        self.pending = []
        return self._marks(e, "to move", self._movable())

    def _position(self, obj: SymObject, w: Where) -> str:
        if isinstance(w, Named) and any(o.shape in ("board", "hole") for o in self.world.objects.values()):
            # "a peg in the top left corner": a pegboard's corner hole; the pattern rules read pegboards.
            raise NoParse("a corner or edge where a pegboard is in view: the pegboard reading")
        if obj.shape == "peg":
            raise NoParse("a peg goes into a hole: the pegboard reading")
        if isinstance(w, Named):
            self.notes.append(f"{describe(obj)} -> the {w.name.replace('_', ' ')} of the workspace")
            return w.name
        if isinstance(w, Between):
            a = self._one(w.a, "one end")
            b = self._one(w.b, "the other end")
            for o in (a, b):
                self._fixed(o, obj)
            if a.id == b.id or obj.id in (a.id, b.id):
                raise Refusal("infeasible", f"'between' needs two objects other than {describe(obj)}")
            self.notes.append(f"{describe(obj)} -> midway between {describe(a)} and {describe(b)}")
            return f"between {a.id} {b.id}"
        if w.ref is None or w.ref.pronoun:
            if self.last_ref is None:
                raise Refusal("clarify", f"{'its' if w.ref is None else w.ref.text!r}: from which object? say its name")
            ref = self.last_ref
            self.notes.append(f"{'its' if w.ref is None else w.ref.text!r} -> {describe(ref)} (the last reference)")
        else:
            ref = self._one(w.ref, "the reference")
        direction, dist, ref_id = w.direction, w.distance_m, ref.id
        if w.more and self.last_offset is not None and self.last_offset[0] == direction and (
                ref.id == self.last_offset[2] or ref.id in self.placed):
            dist, ref_id = self.last_offset[1] + w.distance_m, self.last_offset[2]
            self.notes.append(f"'another {w.distance_m:g} m': {dist:g} m {direction} of mark {ref_id}")
        elif ref.id in self.placed:
            put = self.placed[ref.id]
            if put is None or put[0] != direction:
                raise Refusal("infeasible", f"{describe(ref)} was moved by this command; say the distance from an "
                              "object that stays where it is")
            dist, ref_id = put[1] + dist, put[2]
            self.notes.append(f"{describe(ref)} was put {put[1]:g} m {direction} of mark {put[2]}: "
                              f"{dist:g} m from mark {put[2]}")
        elif w.more:
            raise Refusal("clarify", f"'another {w.distance_m:g} m' from {describe(ref)}: from where?")
        if ref_id == obj.id:
            raise Refusal("infeasible", f"{describe(obj)} cannot be put at an offset from itself")
        lo, hi = OFFSET_RANGE_M
        if not lo <= dist <= hi:
            raise Refusal("infeasible", f"an offset of {dist:g} m is out of place_at's range [{lo:g}, {hi:g}] m")
        self.placed[obj.id] = (direction, dist, ref_id)
        self.last_offset = (direction, dist, ref_id)
        self.last_ref = self.world.objects[ref_id]
        self.notes.append(f"{describe(obj)} -> {dist:g} m {direction} of mark {ref_id}")
        return f"{direction} {round(dist, 4):g} of {ref_id}"

    def _fixed(self, ref: SymObject, obj: SymObject) -> None:
        if ref.id in self.placed and ref.id != obj.id:
            raise Refusal("infeasible", f"{describe(ref)} was moved by this command; say a position relative to "
                          "objects that stay where they are")

    def _last_one(self) -> SymObject:
        if len(self.ref.last) != 1:
            raise Refusal("clarify", "'its' does not refer to one object named before; say which object")
        return self.ref.last[0]

    def _place_at(self, a: PlaceAt) -> list[Step]:
        self._need("place_at")
        last = list(self.ref.last)
        objs = self._objects_to_move(a.obj)
        del last
        steps = []
        for o in objs:
            pos = self._position(o, a.where)
            self.placed.setdefault(o.id, None)
            steps.append(Step(primitive="place_at", slots={"object": o.id, "position": pos}))
        self.ref.last = objs
        return steps

    def _place_on(self, a: PlaceOn) -> list[Step]:
        self._need("pick_and_place")
        if a.obj.pronoun and not self.pending and a.target is not None and a.target.pronoun:
            raise Refusal("clarify", "'it' twice: which object goes where? say their names")
        objs = self.pending if a.obj.pronoun and self.pending else self.ref.resolve(
            parse_np(a.obj.text), shapes=self._pickable(), role="to move")
        self.pending = []
        place = tuple(self.library["pick_and_place"].slots["place_frame"].shapes)
        if a.target is None:
            if self.last_target is None:
                raise Refusal("clarify", "'the same one' / 'there': nothing was put anywhere before; say where")
            target = self.last_target
            self.notes.append(f"the same place as before: {describe(target)}")
        elif a.target.pronoun:
            cands = [o for o in self.ref.last if o.id not in {x.id for x in objs}]
            if self.last_target is not None and self.last_target.id not in {o.id for o in cands}:
                cands.append(self.last_target)
            if len(cands) != 1:
                raise Refusal("clarify", f"{a.target.text!r}: into {describe_all(cands) or 'what'}? say which",
                              [o.id for o in cands])
            target = cands[0]
        else:
            got = self.ref.resolve(parse_np(a.target.text), shapes=place, role="the place", prep=a.prep)
            if len(got) != 1:
                raise Refusal("clarify", f"{a.target.text!r} fits {describe_all(got)}; put it on one of them",
                              [o.id for o in got])
            target = got[0]
        if target.id in {o.id for o in objs}:
            raise Refusal("infeasible", f"{describe(target)} cannot be put on itself")
        self.last_target = target
        self.ref.last = list(objs)
        self.notes.append(f"{describe_all(objs)} -> {a.prep} {describe(target)}")
        return [Step(primitive="pick_and_place", slots={"pick_frame": o.id, "place_frame": target.id}) for o in objs]

    def _put_back(self, a: PutBack) -> list[Step]:
        self._need("place_at")
        objs = self._objects_to_move(a.obj)
        for o in objs:
            self.notes.append(f"{describe(o)} back where it was at the start: position 'start of {o.id}'")
        self.ref.last = objs
        return [Step(primitive="place_at", slots={"object": o.id, "position": f"start of {o.id}"}) for o in objs]

    def _by_size(self, objs: list[SymObject], big_first: bool, what: str) -> list[SymObject]:
        vol = {o.id: float(np.prod(o.extents)) for o in objs}
        ranked = sorted(objs, key=lambda o: -vol[o.id] if big_first else vol[o.id])
        for p, q in zip(ranked, ranked[1:], strict=False):
            if abs(vol[p.id] - vol[q.id]) < SIZE_TIE * max(vol[p.id], vol[q.id]):
                raise Refusal("clarify", f"{what}: {describe(p)} and {describe(q)} are about the same size; "
                              "say their order", [p.id, q.id])
        self.notes.append(f"by size ({'biggest' if big_first else 'smallest'} first): "
                          + ", ".join(describe(o) for o in ranked))
        return ranked

    def _tower(self, a: Tower) -> list[Step]:
        self._need("pick_and_place")
        if a.whole is not None and a.members:
            objs = self._marks(a.whole, "to stack", self._pickable())
            roles: dict[int, str] = {}
            for m in a.members:
                o = self._one(m.obj, "in the tower", self._pickable())
                if o.id not in {x.id for x in objs}:
                    raise Refusal("clarify", f"{describe(o)} is not one of {describe_all(objs)}", [o.id])
                if m.role:
                    roles[o.id] = m.role
            bottom_up = ([o for o in objs if roles.get(o.id) == "bottom"] + [o for o in objs if roles.get(o.id) not in
                         ("bottom", "top")] + [o for o in objs if roles.get(o.id) == "top"])
            self.notes.append("the roles said (bottom / top) order the objects named, the rest as listed")
        elif a.whole is not None:
            objs = self._marks(a.whole, "to stack", self._pickable())
            if len(objs) < 2:
                raise Refusal("infeasible", f"a tower needs two objects or more; {a.whole.text!r} is "
                              f"{describe_all(objs)}")
            orders = set(a.order) - {"by_size"}
            if len(orders) > 1:
                raise Refusal("clarify", "the order asked for is contradictory: biggest at the bottom or on top?")
            if not orders:
                if "by_size" not in a.order:
                    raise Refusal("clarify", f"in which order should {describe_all(objs)} be stacked? "
                                  "(e.g. biggest at the bottom)", [o.id for o in objs])
                self.notes.append("'by size': biggest at the bottom (the stable way)")
            bottom_up = self._by_size(objs, "big_up" not in orders, "the tower's order")
        else:
            mems = list(a.members)
            objs_m = [(self._one(m.obj, "in the tower", self._pickable()), m.role) for m in mems]
            bottom = [o for o, r in objs_m if r == "bottom"]
            top = [o for o, r in objs_m if r == "top"]
            rest = [o for o, r in objs_m if r not in ("bottom", "top")]
            if len(bottom) > 1 or len(top) > 1:
                raise Refusal("clarify", "two objects are named for the same place in the tower")
            bottom_up = bottom + rest + top
            if a.top_down:
                bottom_up.reverse()
            if len({o.id for o in bottom_up}) != len(bottom_up) or len(bottom_up) < 2:
                raise Refusal("clarify", "a tower needs two different objects or more")
        self.notes.append("tower bottom-up: " + ", ".join(describe(o) for o in bottom_up))
        return [Step(primitive="pick_and_place", slots={"pick_frame": top_.id, "place_frame": below.id})
                for below, top_ in zip(bottom_up, bottom_up[1:], strict=False)]

    def _row(self, a: Row) -> list[Step]:
        self._need("place_at")
        if a.direction is None:
            raise Refusal("clarify", "a row in which direction? (e.g. from left to right, down the picture)")
        items: list[SymObject] = []
        for e in a.items:
            for o in self._marks(e, "in the row"):
                if o.id not in {i.id for i in items}:
                    items.append(o)
        anchor = self._one(a.anchor, "the row's anchor") if a.anchor is not None else None
        if anchor is None:
            raise Refusal("clarify", "which object of the row stays where it is?", [o.id for o in items])
        if a.anchor_first:
            if anchor.id in {o.id for o in items}:
                raise Refusal("infeasible", f"{describe(anchor)} cannot be both the start of the row and in it")
            items = [anchor, *items]
        if anchor.id not in {o.id for o in items}:
            raise Refusal("clarify", f"{describe(anchor)} is not one of the row's objects")
        k = [o.id for o in items].index(anchor.id)
        back = {"left": "right", "right": "left", "forward": "back", "back": "forward"}[a.direction]
        steps = []
        for i, o in enumerate(items):
            if i == k:
                continue
            d = a.direction if i > k else back
            dist = abs(i - k) * a.spacing_m
            steps.append(Step(primitive="place_at", slots={"object": o.id, "position": f"{d} {round(dist, 4):g} of {anchor.id}"}))
            self.notes.append(f"row: {describe(o)} {dist:g} m {d} of {describe(anchor)}")
            lo, hi = OFFSET_RANGE_M
            if not lo <= dist <= hi:
                raise Refusal("infeasible", f"an offset of {dist:g} m is out of place_at's range [{lo:g}, {hi:g}] m")
        return steps

    def _match(self, a: Match) -> list[Step]:
        self._need("pick_and_place")
        objs = self._marks(a.objects, "to put away", self._pickable())
        place = tuple(self.library["pick_and_place"].slots["place_frame"].shapes)
        targets = [t for t in self._marks(a.targets, "to put into", place) if t.id not in {o.id for o in objs}]
        steps = []
        # "Sort the blocks onto the plates by colour": a block of a colour no plate has stays where it is (sorting
        # ranges over what can be sorted). "Every block on the plate of its colour" presupposes a plate for each:
        # refused when one has none, as are named blocks.
        generic = a.sort and not parse_np(a.objects.text).parts and any(t.color == o.color for o in objs for t in targets)
        for o in objs:
            same = [t for t in targets if t.color == o.color]
            if not same and generic:
                self.notes.append(f"{describe(o)}: no {a.targets.text.removeprefix('every ')} is {o.color}; it stays")
                continue
            if not same:
                raise Refusal("infeasible", f"no {a.targets.text.removeprefix('every ')} is {o.color} like {describe(o)}; "
                              f"there are {describe_all(targets)}")
            if len(same) > 1:
                raise Refusal("clarify", f"{describe(o)}: {describe_all(same)} are all {o.color}; which one?",
                              [t.id for t in same])
            self.notes.append(f"{describe(o)} -> {describe(same[0])} (same colour)")
            steps.append(Step(primitive="pick_and_place", slots={"pick_frame": o.id, "place_frame": same[0].id}))
        return steps

    def _corners(self, a: Corners) -> list[Step]:
        if any(o.shape in ("board", "hole") for o in self.world.objects.values()):
            raise NoParse("corners where a pegboard is in view: the pegboard reading")
        self._need("place_at")
        objs = self._marks(a.objects, "for the corners", self._movable())
        if len(objs) != 4:
            raise Refusal("infeasible" if len(objs) < 4 else "clarify",
                          f"one per corner needs four objects; {a.objects.text!r} is {describe_all(objs)}",
                          [o.id for o in objs])
        missing = [n for n, v in (("which corner to start from", a.start), ("clockwise or counterclockwise",
                                                                           a.clockwise), ("in which size order", a.big_first)) if v is None]
        if missing:
            raise Refusal("clarify", "one object per corner: say " + ", ".join(missing), [o.id for o in objs])
        assert a.start is not None
        i = CLOCKWISE.index(a.start) if a.start in CLOCKWISE else -1
        if i < 0:
            raise Refusal("clarify", f"{a.start!r} is not a corner")
        turn = CLOCKWISE[i:] + CLOCKWISE[:i]
        if not a.clockwise:
            turn = (turn[0], *reversed(turn[1:]))
        ranked = self._by_size(objs, bool(a.big_first), "one per corner")
        steps = []
        for o, c in zip(ranked, turn, strict=True):
            self.notes.append(f"{describe(o)} -> the {c.replace('_', ' ')} corner")
            steps.append(Step(primitive="place_at", slots={"object": o.id, "position": c}))
        return steps


def _describe(a: Action) -> str:
    return type(a).__name__ + "(" + ", ".join(f"{k}={v}" for k, v in a.__dict__.items() if v not in (None, ())) + ")"


#: Token types one of which a command in the grammar's scope has (a distance, a corner, a tower ...):
#: a command with none goes to the pattern rules without an Earley parse (which costs milliseconds).
TRIGGERS = frozenset({"UNIT", "CORNER", "CORNERS", "BETWEEN", "MIDPOINT", "BACK", "RETURN", "TOWER", "STACK", "PILE",
                      "ROW", "LINE", "COLUMN", "FLANK", "EITHER", "CENTRE", "MIDDLE", "EDGE", "SIDE", "SAME",
                      "COLOUR", "MATCHING", "MATCHES", "SORT", "MATCH", "THERE", "TOO", "WELL"})
_VERT_T = {"TOP", "UPPER", "BOTTOM", "LOWER", "FAR", "NEAR"}


#: Nouns of the pegboard language, which the pattern rules read (rules/pegboard.py).
PEGBOARD_NOUNS = frozenset(w for w, shapes in NOUNS.items() if set(shapes) <= {"peg", "hole", "board"})


def _in_scope(toks: Sequence[Tok]) -> bool:
    types = [t.type for t in toks]
    if any(t.type in ("NOUN", "NOUNS") and (t.value in PEGBOARD_NOUNS or t.value[:-1] in PEGBOARD_NOUNS) for t in toks):
        return False
    if TRIGGERS & set(types):
        return True
    return any(a in _VERT_T and b in ("LEFT", "RIGHT") or a in ("LEFT", "RIGHT") and b in _VERT_T
               for a, b in zip(types, types[1:], strict=False))


def read(text: str, library: Mapping[str, Primitive]) -> tuple[Command, list[str]]:
    """The logical form of ``text``, and notes on the surface rewrites; :class:`NoParse` when the
    grammar does not cover it."""
    from lark.exceptions import LarkError

    norm, notes = surface(text, vocabulary(library))
    toks = lex(norm, library)
    if not toks:
        raise NoParse("empty command")
    while toks and toks[-1].type in ("STOP", "COMMA", "SEMI"):
        toks.pop()
    if not _in_scope(toks):
        raise NoParse("no table position or arrangement word: outside the grammar's scope")
    earley = parser()
    try:
        tree = earley.parse(toks, start=start_symbol(toks))
    except LarkError as e:
        raise NoParse(f"no parse: {str(e).splitlines()[0][:120]}") from None
    notes.append(f"read as {norm!r}")
    return to_form(tree), notes


def direction_of(name: str) -> np.ndarray:
    return direction_xy(name)
