"""Referring expressions: parse a noun phrase, then find the marks it means.

A phrase resolves to exactly the marks it fits, or the router refuses: ``infeasible`` when nothing
fits (or only marks of a shape the slot cannot take), ``clarify`` with the candidates when several
fit equally. Superlatives and positions need a clear margin; a tie is a clarify, never a guess.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from semkin.core.errors import SemkinError, choices
from semkin.library import SymbolicWorld, SymObject
from semkin.semantics.rules.lexicon import (
    ANY,
    COLORS,
    DETERMINERS,
    FILLERS,
    INTO_SHAPES,
    NOUNS,
    NUMBERS,
    ONTO_SHAPES,
    ORDINALS,
    POSITION_WORDS,
    SIDES,
    SIZE_WORDS,
)

#: Ties: a superlative needs the winner ahead by this much.
SIZE_MARGIN = 0.15  # relative
POSITION_MARGIN_M = 0.015
INTO = {"in", "into", "inside"}


class Refusal(SemkinError):
    """The command cannot be turned into steps without guessing: ``status`` clarify | infeasible."""

    def __init__(self, status: str, reason: str, candidates: Sequence[int] = ()) -> None:
        super().__init__(reason)
        self.status = status
        self.reason = reason
        self.candidates = tuple(candidates)


@dataclass(frozen=True)
class NounPhrase:
    text: str
    pronoun: bool = False
    ids: tuple[int, ...] = ()
    colors: tuple[str, ...] = ()
    noun: str | None = None
    plural: bool = False
    quant: str | None = None  # all | both | any
    count: int | None = None
    size: tuple[str, int, int] | None = None  # metric, sign, rank
    position: tuple[str, int, int] | None = None  # axis, sign, rank
    middle: bool = False
    near: tuple[NounPhrase, int] | None = None  # landmark, -1 closest / +1 farthest
    side_of: tuple[NounPhrase, str, int] | None = None  # landmark, axis, sign
    support: NounPhrase | None = None
    same_color: tuple[NounPhrase, int] | None = None  # landmark, +1 the same colour as it / -1 a different one
    parts: tuple[NounPhrase, ...] = ()
    definite: bool = False  # "the", "those", "these": "the two cubes" are two particular ones
    demonstrative: bool = False  # "that bowl": the one just mentioned, where one fits

    @property
    def many(self) -> bool:
        return bool(self.parts) or self.quant in ("all", "both") or self.plural or (self.count or 1) > 1


_APPOSITION = re.compile(r"(?:those|these|the|all)\s+(\d+|two|three|four|five|six)(?:\s+(?:objects|things|ones|items))?"
                         r"|(both)(?:\s+of them)?")
#: "the rest", "the others", "all the other cubes", "the remaining (three) cubes", "every other cube"
_REST = re.compile(r"(?:each of |all of )?(?:the |all |all the |every )?(?:rest|others|other ones|remaining ones)(?: of the (\w+))?"
                   r"|(?:each of |all of )?(?:the |all |all the |every )?(?:other|remaining)\s+(?:(?:two|three|four|five|\d+)\s+)?(\w+)")
_PRONOUN = re.compile(r"(?:it|them|that|this|that one|this one|the same one|the same|those|these|they)")
_ID = re.compile(r"(?:(?:mark|object|item|number|no\.?)\s*#?|#)\s*(\d+)")
_ID_TAIL = re.compile(r"\s*\b(?:marked|labell?ed|numbered|with (?:the )?(?:label|mark|number))\s*#?(\d+)\b")
_LANDMARK = r"((?:the|mark|#|it\b|them\b|me\b|you\b|robot\b).*)"
_NEAR = re.compile(r"\s*\b(?:that is |which is |that's )?(?:the one )?(closest to|nearest to|closer to|nearer to|next to|"
                   r"close to|near to|nearest|closest|near|beside|by|farthest from|furthest from|farthest away from|"
                   r"furthest away from|far from)\s+" + _LANDMARK + "$")
_SIDE_OF = re.compile(r"\s*\b(?:that is |which is |that's )?(?:to the |on the )?(left|right) of\s+" + _LANDMARK + "$")
_ABOVE = re.compile(r"\s*\b(?:that is |which is |that's )?(above|below|beyond)\s+" + _LANDMARK + "$")
_SUPPORT = re.compile(r"\s*\b(?:(?:that is|which is|that's|sitting|lying|resting|standing)\s+)?(?:on top of|on|in|inside)\s+"
                      r"((?:the\s+(?!(?:far |very )?(?:left|right|top|bottom|middle|centre)\b)|mark\s*|#\s*).+)$")
_SAME_COLOR = re.compile(r"\s*\b(?:(?:that|which) (?:is|has|'s) |that's |with |of |in |having )?(?:the |a )?"
                         r"(same|different|other) colou?r (?:as|from|than|to)\s+" + _LANDMARK + "$")
#: Other ways to say "the same colour as X": "whose colour is the same as X's", "that matches X's colour",
#: "matching X in colour", "coloured like X", "that is X's colour".
_SAME_COLOR_FORMS = [
    (re.compile(r"\b(?:whose|with a) colou?r (?:is )?(?:the same as|matching|that matches) (.+?)(?:'s)?$"), r"same colour as \1"),
    (re.compile(r"\b(?:that |which )?match(?:es|ing)? (.+?)(?:'s colou?r| in colou?r)$"), r"same colour as \1"),
    (re.compile(r"\bcolou?red like (.+)$"), r"same colour as \1"),
    (re.compile(r"\b(?:that is|that's|which is) (the .+?)'s colou?r$"), r"same colour as \1"),
]
_POS_TAIL = re.compile(r"\s*\b(?:that is |which is |the one )?(?:on|at|to|in) the (?:far |very )?(left|right|top|bottom)(?: side)?$")
_MID_TAIL = re.compile(r"\s*\b(?:that is |which is |the one )?(?:in|at) the (?:middle|centre)$")
_FROM_TAIL = re.compile(r"\s*\b(?:counting )?from the (left|right|top|bottom)$")
_FROM_MID = re.compile(r"\s*\b(?:counting )?from the (left|right|top|bottom)\b")


def parse_np(text: str) -> NounPhrase:
    """Parse a noun phrase ("the second biggest red cube", "the pen closest to the bowl", "mark 3")."""
    t = " ".join(text.replace(",", " , ").split()).strip(" ,")
    if not t:
        raise Refusal("clarify", "an object is missing: say which one (e.g. 'the red cube' or 'mark 3')")
    if re.search(r"\band\b|,", t) and not (_NEAR.search(t) or _SIDE_OF.search(t) or _SUPPORT.search(t)):
        raw = [p for p in re.split(r"\s*(?:,\s*(?:and\s+)?|\band\b)\s*", t) if p.strip()]
        m = _APPOSITION.fullmatch(raw[0]) if len(raw) > 2 else None
        if m:
            # "those two, the green cube and the red one": the count announces the list that follows.
            n = 2 if m.group(2) else int(m.group(1)) if m.group(1).isdigit() else NUMBERS[m.group(1)]
            if n != len(raw) - 1:
                raise Refusal("clarify", f"{t!r}: {raw[0]!r} announces {n} objects but {len(raw) - 1} are named; which?")
            raw = raw[1:]
        if len(raw) > 1:
            parts = [parse_np(p) for p in raw]
            last_noun = next((p for p in reversed(parts) if p.noun), None)
            if last_noun is not None:
                parts = [p if p.noun or p.ids or p.pronoun else replace(p, noun=last_noun.noun) for p in parts]
            parts = [replace(p, plural=False) if p.plural and not p.quant and not p.count and last_noun is not None
                     and p.noun == last_noun.noun and p is not parts[-1] else p for p in parts]
            return NounPhrase(text=t, parts=tuple(parts))
    m = _REST.fullmatch(t)
    if m:
        noun: str | None = next((g for g in m.groups() if g), None)
        rest_noun = _noun(noun)[0] if noun else None
        if noun and rest_noun is None:
            raise Refusal("infeasible", f"I do not know the word {noun!r} in {t!r}")
        return NounPhrase(text=t, noun=rest_noun, plural=True, quant="rest")
    if _PRONOUN.fullmatch(t):
        return NounPhrase(text=t, pronoun=True, plural=t in ("them", "those", "these", "they"))
    m = _ID.fullmatch(re.sub(r"^the\s+", "", t))
    if m:
        return NounPhrase(text=t, ids=(int(m.group(1)),))
    kw: dict = {}
    ids: list[int] = []
    m = _ID_TAIL.search(t)
    if m:
        ids.append(int(m.group(1)))
        t = (t[:m.start()] + t[m.end():]).strip()
    for rx_form, repl in _SAME_COLOR_FORMS:
        t = rx_form.sub(repl, t)
    for rx, kind in ((_SAME_COLOR, "colour"), (_NEAR, "near"), (_SIDE_OF, "side"), (_ABOVE, "above"), (_SUPPORT, "support")):
        m = rx.search(t)
        if not m:
            continue
        if kind == "colour":
            kw["same_color"] = (_landmark(m.group(2)), 1 if m.group(1) == "same" else -1)
        elif kind == "near":
            word, land = m.group(1), m.group(2)
            kw["near"] = (_landmark(land), 1 if word.startswith(("far", "furth")) else -1)
        elif kind == "side":
            kw["side_of"] = (_landmark(m.group(2)), "y", 1 if m.group(1) == "left" else -1)
        elif kind == "above":
            kw["side_of"] = (_landmark(m.group(2)), "x", -1 if m.group(1) == "below" else 1)
        else:
            kw["support"] = parse_np(m.group(1))
        t = t[:m.start()].strip()
        break
    rank_side: tuple[str, int] | None = None
    m = _POS_TAIL.search(t)
    if m:
        rank_side = SIDES[m.group(1)]
        t = t[:m.start()].strip()
    elif _MID_TAIL.search(t):
        kw["middle"] = True
        t = _MID_TAIL.sub("", t).strip()
    else:
        m = _FROM_TAIL.search(t) or _FROM_MID.search(t)
        if m:
            rank_side = SIDES[m.group(1)]
            t = (t[:m.start()] + " " + t[m.end():]).strip()
    return _modifiers(text, t, kw, ids, rank_side)


def _landmark(text: str) -> NounPhrase:
    if re.fullmatch(r"(?:the )?(?:me|you|robot|the robot|robot base|the robot base|the base)", text):
        return NounPhrase(text="the robot", noun="__robot__")
    return parse_np(text)


def _modifiers(text: str, t: str, kw: dict, ids: list[int], rank_side: tuple[str, int] | None) -> NounPhrase:
    toks = t.split()
    colors: list[str] = []
    noun: str | None = None
    plural = False
    quant: str | None = None
    count: int | None = None
    rank = 1
    definite = False
    size: tuple[str, int] | None = None
    pos: tuple[str, int] | None = None
    i = 0
    while i < len(toks):
        w = toks[i]
        two = " ".join(toks[i:i + 3])
        if two in NUMBERS and len(two.split()) == 3:
            count, i = NUMBERS[two], i + 3
            continue
        if w in ("the", "those", "these", "that", "this") and count is None:
            definite = True
        if (w in ("that", "this") and i == 0) or (w == "same" and i == 1 and toks[0] == "the"):
            kw["demonstrative"] = True  # "that bowl", "the same bowl"
        if w in ("a", "an", "any", "either"):
            quant = quant or "any"
        elif w in DETERMINERS or w in FILLERS or w == ",":
            pass
        elif w in ("all", "every", "each"):
            quant = "all"
        elif w == "both":
            quant, count = "both", 2
        elif w.isdigit():
            count = int(w)
        elif w == "one" and i == len(toks) - 1:
            noun, plural = "one", False  # "the green one": the pro-noun, not a count
        elif w in NUMBERS:
            count = NUMBERS[w]
        elif w in ORDINALS:
            rank = ORDINALS[w]
        elif w in COLORS:
            colors.append(COLORS[w])
        elif w in SIZE_WORDS:
            size = SIZE_WORDS[w]
        elif w in POSITION_WORDS:
            pos = POSITION_WORDS[w]
        elif w in ("middle", "centre", "central", "center"):
            kw["middle"] = True
        elif w in ("most", "one's"):
            pass
        else:
            n, pl = _noun(w)
            if n is None or noun is not None:
                raise Refusal("infeasible", f"I do not know the word {w!r} in {text!r}; nouns include pen, cube, "
                              "ball, can, plate, board, bowl, tray, button, peg, hole (the lexicon: "
                              "semkin.semantics.rules.lexicon)")
            noun, plural = n, pl
        i += 1
    if rank_side is not None:
        pos = rank_side
    if ORDINALS.get("last") == rank and pos is None and size is None:
        raise Refusal("clarify", f"{text!r}: last in which direction? (e.g. 'the last one from the left')")
    if rank != 1 and pos is None and size is None:
        raise Refusal("clarify", f"{text!r}: counted from where? (e.g. 'the second from the left')")
    return NounPhrase(text=text, ids=tuple(ids), colors=tuple(colors), noun=noun, plural=plural, quant=quant,
                      count=count, definite=definite, size=(*size, rank) if size else None, position=(*pos, rank) if pos else None, **kw)


def _noun(w: str) -> tuple[str | None, bool]:
    if w in NOUNS:
        return w, False
    if w == "ones":
        return "one", True
    for cut in ("es", "s"):
        if w.endswith(cut) and w[: -len(cut)] in NOUNS:
            return w[: -len(cut)], True
    return None, False


# --- resolution -------------------------------------------------------------------------------------
def describe(o: SymObject) -> str:
    if o.shape == "hole":
        return f"{o.id} (hole {list(o.index or ())} of board {o.board}{', filled' if o.filled else ''})"
    return f"{o.id} ({o.color} {o.shape})"


def describe_all(objs: Sequence[SymObject], limit: int = 8) -> str:
    head = ", ".join(describe(o) for o in objs[:limit])
    return head + (f" and {len(objs) - limit} more" if len(objs) > limit else "")


@dataclass
class Resolver:
    """Resolves phrases against the current symbolic world; remembers what 'it' refers to."""

    world: SymbolicWorld
    last: list[SymObject] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    mentioned: set[int] = field(default_factory=set)  # every mark a phrase resolved to so far ("the rest" excludes them)
    last_noun: str | None = None
    recent: list[int] = field(default_factory=list)  # marks in the order phrases named them, the latest last

    def resolve(self, np_: NounPhrase, *, shapes: Sequence[str] | None = None, role: str = "", prep: str | None = None,
                exclude: Sequence[int] = ()) -> list[SymObject]:
        """The marks ``np_`` means, restricted to ``shapes`` (the slot's). Raises :class:`Refusal`."""
        out = self._resolve(np_, shapes, role, prep, exclude)
        self.notes.append(f"{np_.text!r} -> {describe_all(out)}")
        if np_.noun not in (None, "one") and np_.quant != "rest" and "the place" not in role:
            self.last_noun = np_.noun
        self.mentioned.update(o.id for o in out)
        self.recent = [i for i in self.recent if i not in {o.id for o in out}] + [o.id for o in out]
        return out

    def _resolve(self, np_: NounPhrase, shapes: Sequence[str] | None, role: str, prep: str | None,
                 exclude: Sequence[int]) -> list[SymObject]:
        if np_.parts:
            seen: dict[int, SymObject] = {}
            for p in np_.parts:
                for o in self._resolve(p, shapes, role, prep, exclude):
                    seen.setdefault(o.id, o)
            return list(seen.values())
        if np_.quant == "rest":
            noun = np_.noun or self.last_noun
            if noun is None or not self.mentioned:
                raise Refusal("clarify", f"{np_.text!r}: the rest of what? nothing was named before it")
            shapes_ = {s for g in self._shape_groups(replace(np_, noun=noun), prep) for s in g}
            rest = [o for o in self.world.objects.values() if o.shape in shapes_ and o.id not in self.mentioned
                    and o.id not in exclude and o.shape != "hole"]
            if not rest:
                raise Refusal("infeasible", f"{np_.text!r}: no other {noun} is left")
            self.notes.append(f"{np_.text!r}: every {noun} not named before: {describe_all(rest)}")
            return self._fit(np_, sorted(rest, key=lambda o: o.id), shapes, role)
        if np_.pronoun:
            if not self.last:
                raise Refusal("clarify", f"{np_.text!r} does not refer to anything mentioned before; say which object")
            return self._fit(np_, list(self.last), shapes, role)
        objs = self.world.objects
        if np_.ids:
            missing = [i for i in np_.ids if i not in objs]
            if missing:
                raise Refusal("infeasible", f"there is no mark {missing[0]}; marks: {choices(sorted(objs))}")
            return self._fit(np_, [objs[i] for i in np_.ids], shapes, role)
        if np_.demonstrative and self.last and not (np_.size or np_.position or np_.near or np_.side_of or np_.same_color):
            # "that bowl" after the bowl was named: the one mentioned, when it fits the phrase.
            shapes_ = {s for g in self._shape_groups(np_, prep) for s in g}
            back = [o for o in self.last if o.shape in shapes_ and (not np_.colors or o.color in np_.colors)]
            if len(back) == 1:
                return self._fit(np_, back, shapes, role)
        if np_.demonstrative and self.recent and not (np_.size or np_.position or np_.near or np_.side_of or np_.same_color):
            # "put X in the pink bowl, then Y in that bowl": the latest mentioned mark of the phrase's kind.
            shapes_ = {s for g in self._shape_groups(np_, prep) for s in g}
            latest = next((objs[i] for i in reversed(self.recent) if i in objs and objs[i].shape in shapes_
                           and (not np_.colors or objs[i].color in np_.colors) and i not in exclude), None)
            if latest is not None:
                self.notes.append(f"{np_.text!r}: the {np_.noun or 'one'} named last")
                return self._fit(np_, [latest], shapes, role)
        groups = self._shape_groups(np_, prep)
        cands: list[SymObject] = []
        for g in groups:
            cands = [o for o in objs.values() if o.shape in g and o.id not in exclude]
            cands = self._filters(np_, cands)
            if cands and shapes is not None and any(o.shape in shapes for o in cands):
                break
            if cands and shapes is None:
                break
        if not cands:
            raise Refusal("infeasible", self._nothing(np_, groups))
        cands = self._fit(np_, cands, shapes, role)
        cands = self._select(np_, cands)
        return self._quantity(np_, cands)

    def _shape_groups(self, np_: NounPhrase, prep: str | None) -> list[tuple[str, ...]]:
        if np_.noun is None:
            return [ANY]
        if np_.noun == "__robot__":
            raise Refusal("infeasible", "the robot is not an object in the scene")
        table = INTO_SHAPES if prep in INTO else ONTO_SHAPES
        if np_.noun in table:
            return [(s,) for s in table[np_.noun]]
        shapes = NOUNS[np_.noun]
        if len(shapes) > 1 and shapes[0] == "cylinder" and "peg" in shapes:
            # A peg is a small cylinder (perception splits them by width alone). "The cylinder" is the one
            # perception calls a cylinder when there is one, but a comparison ("the smallest white
            # cylinder", "the leftmost can") ranks every cylinder, pegs included.
            if np_.size is not None or np_.position is not None or np_.middle:
                return [shapes]
            return [("cylinder",), shapes]
        return [shapes]

    def _filters(self, np_: NounPhrase, cands: list[SymObject]) -> list[SymObject]:
        if np_.colors:
            cands = [o for o in cands if o.color in np_.colors]
        if np_.support is not None:
            (s,) = self._landmarks(np_.support)
            cands = [o for o in cands if o.id != s.id and self._rests_on(o, s)]
        if np_.side_of is not None:
            land, axis, sign = np_.side_of
            (s,) = self._landmarks(land)
            k = 0 if axis == "x" else 1
            cands = [o for o in cands if o.id != s.id and sign * (o.position[k] - s.position[k]) > POSITION_MARGIN_M]
        if np_.same_color is not None:
            land_c, sign_c = np_.same_color
            (s,) = self._landmarks(land_c)
            self.notes.append(f"{np_.text!r}: {'the same colour as' if sign_c > 0 else 'a different colour from'} "
                              f"{describe(s)} ({s.color})")
            cands = [o for o in cands if o.id != s.id and (o.color == s.color) == (sign_c > 0)]
        if np_.near is not None:
            (s,) = self._landmarks(np_.near[0])
            cands = [o for o in cands if o.id != s.id and not (o.shape == "hole" and o.board == s.id)]
        return cands

    def _rests_on(self, o: SymObject, s: SymObject) -> bool:
        if self.world.support.get(o.id) == s.id:
            return True
        d = o.position[:2] - s.position[:2]
        return bool(o.position[2] > s.position[2] and abs(d[0]) < s.extents[0] / 2 and abs(d[1]) < s.extents[0] / 2)

    def _landmarks(self, np_: NounPhrase) -> list[SymObject]:
        if np_.noun == "__robot__":
            return [SymObject(-1, "robot", "", np.zeros(3), (0.0, 0.0, 0.0))]
        if np_.many:
            raise Refusal("clarify", f"{np_.text!r}: relate to one object, not several")
        sub = Resolver(self.world, self.last)
        got = sub._resolve(np_, None, "", None, ())
        self.notes.extend(sub.notes)
        return got

    def _nothing(self, np_: NounPhrase, groups: Sequence[tuple[str, ...]]) -> str:
        shapes = {s for g in groups for s in g}
        same = [o for o in self.world.objects.values() if o.shape in shapes and o.shape != "hole"]
        what = f"there is no {np_.text.removeprefix('the ').removeprefix('a ').removeprefix('an ')} in the scene"
        if same and len(same) <= 12:
            return f"{what}; {'/'.join(sorted(shapes - {'hole'}))} marks: {describe_all(same)}"
        return what

    def _fit(self, np_: NounPhrase, cands: list[SymObject], shapes: Sequence[str] | None, role: str) -> list[SymObject]:
        if shapes is None:
            return cands
        ok = [o for o in cands if o.shape in shapes and not (o.shape == "hole" and o.filled)]
        if ok:
            return ok
        if "hole" in shapes and all(o.shape == "hole" for o in cands):
            raise Refusal("infeasible", f"{np_.text!r}: hole {describe_all(cands)} is already filled")
        raise Refusal("infeasible", f"{np_.text!r} is {describe_all(cands)}; {role} takes {' | '.join(shapes)}")

    def _select(self, np_: NounPhrase, cands: list[SymObject]) -> list[SymObject]:
        if np_.size is not None:
            metric, sign, rank = np_.size
            cands = _ranked(np_.text, cands, lambda o: _size(o, metric, cands), sign, rank, relative=True)
        if np_.position is not None:
            axis, sign, rank = np_.position
            cands = _ranked(np_.text, cands, _axis(axis), sign, rank, relative=False)
        if np_.middle:
            cands = _middle(np_.text, cands)
        if np_.same_color is not None:
            land_c, sign_c = np_.same_color
            (s,) = self._landmarks(land_c)
            self.notes.append(f"{np_.text!r}: {'the same colour as' if sign_c > 0 else 'a different colour from'} "
                              f"{describe(s)} ({s.color})")
            cands = [o for o in cands if o.id != s.id and (o.color == s.color) == (sign_c > 0)]
        if np_.near is not None:
            (s,) = self._landmarks(np_.near[0])
            cands = _ranked(np_.text, cands, lambda o: float(np.linalg.norm(o.position[:2] - s.position[:2])),
                            np_.near[1], 1, relative=False)
        return cands

    def _quantity(self, np_: NounPhrase, cands: list[SymObject]) -> list[SymObject]:
        cands = sorted(cands, key=lambda o: o.id)
        if np_.quant == "both" and len(cands) != 2:
            raise Refusal("clarify" if len(cands) > 2 else "infeasible",
                          f"{np_.text!r}: 'both' needs two, found {len(cands)}: {describe_all(cands)}", [o.id for o in cands])
        if np_.count is not None:
            if len(cands) < np_.count:
                raise Refusal("infeasible", f"{np_.text!r}: needs {np_.count}, found {len(cands)}"
                              + (f": {describe_all(cands)}" if cands else ""))
            if len(cands) > np_.count:
                if np_.quant == "all" or (np_.definite and np_.quant != "any"):
                    raise Refusal("clarify", f"{np_.text!r}: found {len(cands)}, not {np_.count}", [o.id for o in cands])
                self.notes.append(f"{np_.text!r}: any {np_.count} of {describe_all(cands)}; took the lowest ids")
                cands = cands[: np_.count]
            return cands
        if np_.quant == "all" or np_.plural:
            return cands
        if len(cands) > 1:
            if np_.quant == "any":
                self.notes.append(f"{np_.text!r}: any of {describe_all(cands)}; took the lowest id")
                return cands[:1]
            raise Refusal("clarify", f"{np_.text!r} fits {len(cands)} marks equally: {describe_all(cands)}; say which "
                          "(by colour, size, position or mark number)", [o.id for o in cands])
        return cands


def _axis(axis: str) -> Callable[[SymObject], float]:
    if axis == "x":
        return lambda o: float(o.position[0])
    if axis == "y":
        return lambda o: float(o.position[1])
    return lambda o: float(np.linalg.norm(o.position[:2]))


def _size(o: SymObject, metric: str, cands: Sequence[SymObject]) -> float:
    a, b, h = o.extents
    if metric == "volume":
        return a * b * max(h, 1e-3)
    if metric == "height":
        return h
    if metric == "length":
        return a
    if metric == "width":
        return b
    # "short": the length for rods (and when every candidate is a rod), the height otherwise
    return a if all(c.shape == "rod" for c in cands) else h


def _ranked(text: str, cands: list[SymObject], key: Callable[[SymObject], float], sign: int, rank: int,
            relative: bool) -> list[SymObject]:
    """The rank-th by ``sign * key`` (rank -1 = last), with a clear margin to its neighbours."""
    if len(cands) <= 1 and rank in (1, -1):
        return cands
    order = sorted(cands, key=lambda o: -sign * key(o))
    n = len(order)
    k = rank - 1 if rank > 0 else n + rank
    if not 0 <= k < n:
        raise Refusal("infeasible", f"{text!r}: there are only {n}: {describe_all(sorted(cands, key=lambda o: o.id))}")
    v = [key(o) for o in order]

    def close(i: int, j: int) -> bool:
        d = abs(v[i] - v[j])
        return d < (SIZE_MARGIN * max(abs(v[i]), abs(v[j]), 1e-9) if relative else POSITION_MARGIN_M)

    tied = [order[j] for j in range(n) if j == k or close(k, j)]
    if len(tied) > 1:
        raise Refusal("clarify", f"{text!r}: {describe_all(sorted(tied, key=lambda o: o.id))} are too close to tell "
                      "apart; say which", [o.id for o in tied])
    return [order[k]]


def _middle(text: str, cands: list[SymObject]) -> list[SymObject]:
    if len(cands) <= 1:
        return cands
    if len(cands) % 2 == 0:
        raise Refusal("clarify", f"{text!r}: {len(cands)} of them have no single middle one: "
                      f"{describe_all(sorted(cands, key=lambda o: o.id))}", [o.id for o in cands])
    xs = np.array([o.position[:2] for o in cands])
    axis = 1 if np.ptp(xs[:, 1]) >= np.ptp(xs[:, 0]) else 0
    return _ranked(text, cands, lambda o: float(o.position[axis]), 1, len(cands) // 2 + 1, relative=False)
