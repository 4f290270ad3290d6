"""Pegboard regions: which holes "the middle row", "the corners", "3 holes of the border clockwise" mean.

Indices come from the hole marks (perception computed them: grid (row, col) from the image's
top-left, circle (k,) clockwise from the hole nearest 12 o'clock); the words follow DESIGN.md
(wordings are first rewritten to the canonical ones by :mod:`~semkin.semantics.rules.pegboard_words`,
clause forms by :mod:`~semkin.semantics.rules.pegboard_forms`):

- rows: top / bottom / middle / first..last (counted from the top; "from the bottom" counts up),
  "the top two rows", "the middle two rows", penultimate / second-to-last, "the Nth line from the
  top", the row nearest the robot (the bottom row). ``row N`` / ``column N`` are read as people
  count: 1-based, "row 1" is the top row (index 0), "column 1" the leftmost; number words too ("row
  five"), lists ("columns 1, 3 and 5"). A command that names a row or column 0 counts from 0
  throughout ("row 0 column 4" = index (0, 4)), and the reasoning says which reading was taken.
  "Row 3, column 2" (with or without the comma or "and") is one hole, the intersection;
- columns: left / right / middle / first..last (from the left), ``column N``, "the Nth line from the left";
  a bare "line" is asked (row or column?);
- a line by what it holds: "the row with the peg", "the row that has a peg in its fifth column"
  (two such lines: asked); the Nth / middle / last hole of a line ("the second hole from the right
  in the top row"; an even line's middle is asked);
- halves: upper / lower / left / right half (an odd board's middle row or column is in neither),
  quadrants; "the left holes": the left half when that is one column, else asked; "both holes ..."
  must be two holes (else asked);
- diagonals: "the diagonal" is the main one (top-left to bottom-right), "the other / anti diagonal",
  "both / either diagonals", by their ends ("from A to B", "the A-to-B diagonal", "through A",
  rising / falling; corners that are not a diagonal's ends: infeasible), square boards only;
- corners: "the corners", "the top left corner"; border / edge / perimeter ("around the edge" is
  along it); inner holes; the centre;
- the holes adjacent to (4-neighbourhood; on a circle the two neighbours) the filled one / a region
  ("the peg in the third row" is the filled hole there; "the holes next to the peg in the top row",
  when the two attachments give different holes, is asked); one step ("the hole above / left of X",
  "either side of X": its row neighbours); "X and its neighbours";
- circles: "N o'clock", "every other hole" (from the order's start), "top / bottom / left / right
  hole", halves by position, the holes strictly between two hours (the shorter arc; opposite hours
  need a half: "on the right");
- "N holes", "N empty holes", "the first / last N empty holes", "the next N holes" take the first
  (last) N *empty* holes in the order asked for: reading order (row by row from the top-left;
  clockwise from 12 o'clock on a circle; "from right to left", "bottom up" reverse a line's
  direction; a list of parts in the order said) unless "clockwise" / "counter-clockwise" (around the
  board's centre, from 12 o'clock or "starting at / from N o'clock"); the steps insert the pegs in
  that order. An order may start at any one hole: "from the top hole / the filled one / the 9
  o'clock peg", "the first at 1 o'clock", "X and the three after it" (X included; "after X",
  "excluding it": X left out), "X onwards"; on a grid only round its border. "The first N holes"
  are the first N holes themselves: when some of them are already filled, that and "the first N
  empty holes" differ, and the router asks which;
- o'clock on a circle of N holes: k o'clock is the hole within half a hole spacing of k * 30 deg,
  on the ring as perceived (indices clockwise from the hole nearest 12 o'clock, the ring's measured
  turn taken into account); within 5 % of a spacing of half way between two holes is a clarify.
  Lists: "the holes at 3, 6 and 9 o'clock".
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from semkin.library import SymbolicWorld, SymObject
from semkin.semantics.rules.lexicon import ORDINALS
from semkin.semantics.rules.pegboard_words import NUM as _NUM
from semkin.semantics.rules.pegboard_words import ORD as _ORD
from semkin.semantics.rules.pegboard_words import number as _num
from semkin.semantics.rules.pegboard_words import phrases
from semkin.semantics.rules.refs import Refusal, describe_all

Atom = tuple  # ("row", k), ("col", k), ("half", side), ("diag", kind), ("corner", which), ...

REGION_WORDS = re.compile(r"\b(rows?|columns?|cols?|half|halves|diagonals?|corners?|border|edges?|perimeter|rim|"
                          r"outer|inner|interior|holes?|o'clock|clockwise|counterclockwise|centre|middle hole|"
                          r"adjacent|neighbou?rs?|neighbou?ring|surrounding)\b")
_FILLER = {"the", "of", "hole", "holes", "in", "on", "at", "all", "every", "each", "empty", "remaining", "free", "open",
           "rest", "a", "an", "peg", "pegs", "with", "and", "board", "pegboard", "whole", "entire", "one", "ones",
           "other", "that", "are", "is", "still", "spots", "positions", "places", "fill", "up", "into", "to", ",",
           "position", "going", "moving", "working", "round", "along", "within", "across"}


@dataclass(frozen=True)
class Region:
    text: str
    parts: tuple[tuple[Atom, ...], ...]  # a union of intersections
    count: int | None = None
    order: str = "reading"  # reading | clockwise | counterclockwise
    start_clock: int | None = None  # o'clock the order starts from
    indefinite: bool = False  # "a hole", "a corner": any one will do
    literal: bool = False  # "the first N holes": ``count`` names the first N holes, filled ones included
    every_start: str | None = None  # "every other hole ... from the left": the end a grid line's alternation starts at
    start_at: tuple[Atom, ...] | None = None  # "clockwise from the top hole / the filled one": the hole the order starts at
    start_after: bool = False  # "after X", "excluding it": the order starts at the hole after the start
    both: bool = False  # "both holes on the left": the region must be two holes
    flip: tuple[bool, bool] = (False, False)  # reading order with rows bottom-up / columns right-to-left ("right to left")
    every_from: int | None = None  # on a circle, the index "every other hole" counts from (the order's start)
    last: bool = False  # "the last N (empty) holes": taken from the end of the order (select_holes gives it reversed)


def is_region(text: str) -> bool:
    return bool(REGION_WORDS.search(text))


_LINE_NUM = re.compile(rf"\b(rows?|columns?|cols?)\s+(?:number\s+)?({_NUM})\b")


def number_base(text: str) -> int:
    """How ``row N`` / ``column N`` count in ``text``: 1 (as people count: row 1 = the top row) unless
    a row or column 0 is named, then 0 (the speaker counts from 0, as the scene facts do)."""
    return 0 if re.search(r"\b(?:rows?|columns?|cols?)\s+(?:number\s+)?0\b", text) else 1


_TARGET = (r"(?:the\s+)?(?:(?:hole|one|spot|position|peg)\s+at\s+)?(?:\d+ o'clock(?: hole| peg| position| one| spot)?|"
           r"(?:top|bottom|leftmost|rightmost|topmost|bottommost|lowest|highest|left|right)(?:most)? (?:hole|one|peg)|"
           r"filled (?:one|hole|peg)|peg(?:ged hole)?|hole (?:number )?\d+|"
           r"(?:top|upper|bottom|lower)[- ](?:left|right)(?: corner)?(?: hole)?)")
#: Where an order starts: "from / at / after X", "clockwise of X", "the first (one) at X", "X (and) onwards",
#: "X and the N after it" / "X and the next N" (X and N more).
_START_AT = re.compile(rf"(?:\b(?:start(?:ing)?|beginning|begin|going|moving|counting|working)\s+((?:counter)?clockwise\s+)?"
                       rf"(at|from|after|with)|\b((?:counter)?clockwise\s+)?(from|after|of))\s+({_TARGET})(?=\W|$)")
_START_FIRST = re.compile(rf"\bthe first (?:one |hole |peg )?(?:at|in)\s+({_TARGET})(?=\W|$)")
_START_ONWARDS = re.compile(rf"(?:\b(?:from|starting (?:at|from))\s+)?({_TARGET})\s+(?:and\s+)?onwards?\b")
_START_PLUS = re.compile(rf"({_TARGET})\s+and\s+the\s+(?:next\s+({_NUM})(?:\s+holes?)?(?:\s+(?:after|following)\s+(?:it|that one))?|"
                         rf"({_NUM})\s+(?:holes?\s+)?(?:after|following|beyond)\s+(?:it|that one|that))\b")


def without_start(text: str) -> str:
    """``text`` without the phrase that says where an order starts ("starting at the leftmost hole"):
    the hole it names is not one of the holes asked for."""
    return _START_AT.sub(" ", _START_FIRST.sub(" ", text))


def _start(t: str) -> tuple[str, tuple[Atom, ...] | None, int | None, bool, int | None, str]:
    """(text without the start phrase, start atoms, start o'clock, start after it, a count it implies, full match)."""
    extra = None
    after = False
    m = _START_PLUS.search(t)
    if m:
        target, n = m.group(1), m.group(2) or m.group(3)
        extra = _num(n) + 1
    else:
        m = _START_FIRST.search(t) or _START_ONWARDS.search(t)
        if m:
            target = m.group(1)
        else:
            # a corner starts an order only round the board ("clockwise from the top left corner"), not a diagonal
            m = next((x for x in _START_AT.finditer(t) if (x.group(4) != "of" or x.group(3))
                      and (re.search(r"\bclockwise\b|\bcounterclockwise\b", t) or not re.search(r"(?:left|right)\b", x.group(5)))),
                     None)
            if m is None:
                return t, None, None, False, None, ""
            target = m.group(5)
            after = (m.group(2) or m.group(4)) == "after"
    rest = t[:m.start()] + " " + ((m.group(1) or m.group(3) or "") if m.re is _START_AT else "") + " " + t[m.end():]
    target = re.sub(r"\b(?:hole|one|spot|position)\s+at\b", " ", target)
    target = re.sub(r"\bpeg\s+at\b", "peg", target)  # "the peg at 6 o'clock": the filled hole there
    clock = re.fullmatch(r"\s*(?:the\s+)?(\d+) o'clock(?: hole| position| one| spot)?\s*", target)
    if clock:
        return rest, None, int(clock.group(1)) % 12, after, extra, m.group(0)
    return rest, _atoms_plain(target, target, allow_filled=True), None, after, extra, m.group(0)


def parse_region(text: str) -> Region:
    t = " " + " ".join(text.split()) + " "
    t = phrases(t)
    # Number words after row / column: "row five" -> "row 5".
    t = _LINE_NUM.sub(lambda m: f"{m.group(1)} {_num(m.group(2))}", t)
    base = number_base(t)
    t = re.sub(r"\b(rows?|columns?|cols?)\s+(?:number\s+)?(\d+)\b", lambda m: f"{m.group(1)} {m.group(2)}@{base}", t)
    # "row 3, column 2" / "row 3 and column 2" is one hole (the intersection), not a union.
    t = re.sub(r"\b(row \d+@\d)\s*(?:,\s*)?(?:and\s+)?(col(?:umn)?\s+\d+@\d)", r"\1 \2", t)
    t = re.sub(r"\b(col(?:umn)? \d+@\d)\s*(?:,\s*)?(?:and\s+)?(row\s+\d+@\d)", r"\1 \2", t)
    t = _CLOCK_LIST.sub(_expand_clock_list, t)
    # "between 12 and 6 o'clock": the holes strictly inside that arc (one token, before "and" splits parts).
    t = re.sub(r"\bbetween (?:the )?(\d+) o'clock (?:hole )?and (?:the )?(\d+) o'clock(?: holes?| positions?)?",
               r" arc@\1@\2 ", t)
    # "the holes above, below, left and right of X" (the four sides, any order) = the holes adjacent to X;
    # "the four neighbours", "(not the diagonals)", "instead" add nothing to the 4-neighbourhood.
    t = FOUR_SIDES.sub(" adjacent to ", t)
    t = re.sub(r"\(?\s*\bnot (?:the )?diagonal(?:ly|s)?\b\s*\)?|\binstead\b", " ", t)
    t = re.sub(r"\b(?:four|4)\s+(?=(?:neighbou?rs|neighbou?ring holes|adjacent holes|holes (?:adjacent|next|touching|around|"
               r"bordering|surrounding|beside)))", "", t)
    # "the other diagonal, from the top right to the bottom left": the comma adds, it does not list.
    t = re.sub(r"\bdiagonal\s*,\s*(?=(?:going\s+|running\s+)?from\b)", "diagonal ", t)
    # "including that one" is the default (an order from X starts at X); "excluding it" starts after X.
    t, n_excl = re.subn(r",?\s*\b(?:excluding (?:that one|it|that hole)|(?:that one|it) excluded|not counting (?:it|that one))\b", " ", t)
    t = re.sub(r",?\s*\b(?:including (?:that one|it|that hole|the first)|(?:that one|it) included|inclusive)\b", " ", t)
    # "both holes on the left": both says two.
    both = bool(re.search(r"\bboth\s+(?:the\s+|of the\s+)?(?:[\w-]+\s+){0,2}?(?:holes|spots|positions)\b", t))
    t = re.sub(r"\bboth\b(?!\s+diagonals)", " ", t)
    # every other hole "starting at the left / from the top-left corner / beginning with the left end"
    m = re.search(r",?\s*\b(?:starting|beginning|counting|going)?\s*(?:at|from|with)\s+the\s+(?:(top|bottom|upper|lower)[- ])?"
                  r"(left|right|top|bottom)(?:most)?(?:[- ](?:corner|end|hole|side|most hole))?(?: hole)?\b", t)
    every_start = None
    if m and re.search(r"\bevery\s+(?:other|second)\b|\balternat|\bodd[- ]numbered\b|\bcheckerboard\b", t):
        v = {"upper": "top", "lower": "bottom"}.get(m.group(1) or "", m.group(1))
        every_start = m.group(2) if v is None or (v == "top" and m.group(2) == "left") else f"{v}_{m.group(2)}"
        t = t[:m.start()] + " " + t[m.end():]
    # Where the order starts: "from the top hole", "clockwise of the 12 o'clock peg", "the first at 1 o'clock".
    start_at: tuple[Atom, ...] | None = None
    start = None
    t, start_at, start, start_after, implied, _ = _start(t) if not _OPPOSITE.search(t) else (t, None, None, False, None, "")
    start_after = start_after or bool(n_excl)
    m = re.search(r"\b(?:(?:that|which)\s+)?follows?\s+(?:the\s+)?filled (?:one|hole)\b", t)
    if m and start_at is None and start is None and not _OPPOSITE.search(t):
        start_at = (("filled",),)
        t = t[:m.start()] + " " + t[m.end():]
    count = implied
    literal = last = False
    m = _FIRST_N.search(t)
    if m and (m.group(2) or not m.group(4).endswith("s")):
        count = _num(m.group(2)) if m.group(2) else 1
        literal = m.group(1) in ("first", "last") and not m.group(3)
        last = m.group(1) == "last"
        t = t[:m.start()] + " holes " + t[m.end():]
    else:
        m = re.search(rf"\b({_NUM})\s+(?:(?:more|{_EMPTY}|of the)\s+)?(?:holes?|pegs?|spots?)\b", t)
        if m:
            count = _num(m.group(1))
            t = t[:m.start()] + " holes " + t[m.end():]
    # "from right to left", "bottom to top", "from the bottom up": reading order with that line direction reversed.
    flip = [False, False]
    for m in list(re.finditer(r",?\s*\b(?:going\s+|working\s+)?(?:from\s+(?:the\s+)?)?(left|right|top|bottom)\s+(?:to\s+(?:the\s+)?"
                              r"(left|right|top|bottom)|up(?:wards)?\b|down(?:wards)?\b)", t))[::-1]:
        if re.search(r"(?:top|bottom|upper|lower)[- ]$", t[:m.start(1)]) or re.match(r"[- ](?:left|right)\b", t[m.end(1):]) or \
                (m.group(2) and re.match(r"[- ](?:left|right)\b", t[m.end(2):])):
            continue  # a corner ("from top-left to bottom-right"), not a line direction
        a, b = m.group(1), m.group(2) or ("top" if "up" in m.group(0).split()[-1] else "bottom")
        if {a, b} not in ({"left", "right"}, {"top", "bottom"}):
            raise Refusal("infeasible", f"{m.group(0).strip(' ,')!r} in {text.strip()!r}: not a direction along a row or column")
        flip[0 if a in ("top", "bottom") else 1] = a in ("bottom", "right")
        t = t[:m.start()] + " " + t[m.end():]
    order = "reading"
    if re.search(r"\bcounterclockwise\b", t):
        order = "counterclockwise"
    elif re.search(r"\bclockwise\b", t):
        order = "clockwise"
    t = re.sub(r"\b(?:in (?:a |the )?)?(?:counterclockwise|clockwise)(?: order| direction)?\b", " ", t)
    m = re.search(r"\b(?:start(?:ing)?|beginning)\s+(?:at|from)\s+the (top|bottom|left|right)( hole)?\b(?![- ](?:left|right))", t)
    if start is None and start_at is None and m:
        start = {"top": 0, "right": 3, "bottom": 6, "left": 9}[m.group(1)]  # "starting at the bottom": 6 o'clock
        t = t[:m.start()] + " " + t[m.end():]
    # A bare number after the order is the count: "clockwise from the filled hole: fill three", "three of them".
    if count is None:
        m = re.search(rf"^\s*({_NUM})\b(?!\s*(?:o'clock|@))|[,:]\s*({_NUM})(?:\s+of them)?\s*(?=[,:]|$)", t)
        if m:
            count = _num(m.group(1) or m.group(2))
            t = t[:m.start()] + " " + t[m.end():]
    # "the column with the most empty holes", "the emptiest row", "the column with no pegs at all"
    t = re.sub(r"\b(?:the )?(?:one )?(column|row) (?:with|that has|having) (?:the )?(?:most|largest number of|greatest number of|"
               r"biggest number of) (?:empty|free|open|unfilled) holes\b", r"the emptiest \1", t)
    t = re.sub(r"\b(?:the )?(?:one )?(column|row) (?:with|that has|having) (?:the )?(?:fewest|least) pegs\b", r"the emptiest \1", t)
    t = re.sub(r"\b(?:the )?(?:one )?(column|row) (?:with|that has|having) no pegs(?: at all| in it)?\b|"
               r"\b(?:the )?(?:one )?(column|row) (?:that is|that's|which is) (?:still )?(?:completely|totally|entirely) empty\b",
               lambda m: f"the wholly empty {m.group(1) or m.group(2)}", t)
    # "the half (of the board) that's on the right (in the picture)", "the holes on the right side": a half.
    t = re.sub(r"\bhalf(?: of the (?:round |circular |square )?(?:pegboard|board|ring|circle))?\s+(?:that's |that is |which is )?"
               r"(?:on the\s+)?(left|right|top|bottom)\b(?:\s+(?:in|of) the (?:picture|image))?", r"\1 half", t)
    t = re.sub(r"\b(?:on the\s+)?(left|right|top|bottom|upper|lower)\s+(?:side|semicircle|semi-circle)\b", r"\1 half", t)
    # "the holes on the left / at the top": the side's holes (a half when that is one line, else asked).
    t = re.sub(r"\bholes\s+(?:on|at)\s+the\s+(left|right|top|bottom)\b(?!\s+(?:of|half|side|row|column|corner|edge|hole))",
               r"\1 holes", t)
    t = re.sub(r"\b(arc@\d+@\d+)\s+(?:on|at)\s+the\s+(left|right|top|bottom)\b(?:\s+(?:side|half))?", r"\1 \2 half", t)
    t = re.sub(r"\b(holes?)\s+(?:on the\s+)?(left|right)\s*$", r"\1 \2 half", t)
    t = re.sub(r"\bodd[- ]numbered holes\b", "every other hole", t)
    t = re.sub(r"\bin a checkerboard pattern\b", "every other hole", t)
    indefinite = bool(re.match(r"\s*(?:a|an|any|one)\s", t))
    pieces = [p for p in re.split(r"\s*(?:,|\band\b|\bplus\b|\bas well as\b)\s*", t) if p.strip()]
    # "columns 1, 3 and 5 in the top row": a scope at the end of a list holds for every item of it.
    scope: tuple[Atom, ...] = ()
    if len(pieces) > 1:
        m = re.search(r"^(.*?)\s+\b(?:in|of|along|on|within|across)\s+((?:the\s+)?(?:[\w-]+\s+){0,2}?(?:row|column|half|diagonal|"
                      r"edge|border)(?:\s+\d+@\d)?)\s*$", pieces[-1])
        if m and _atoms_plain(m.group(1), text):
            pieces[-1] = m.group(1)
            scope = _atoms_plain(m.group(2), text)
    parts = [(*_atoms(p, text), *scope) for p in pieces]
    if any(parts):
        parts = [p for p in parts if p]  # "the bottom row, all of them": a piece of filler words adds nothing
    return Region(text=text.strip(), parts=tuple(parts), count=count, order=order, start_clock=start,
                  indefinite=indefinite, literal=literal, every_start=every_start, start_at=start_at,
                  start_after=start_after, both=both, flip=(flip[0], flip[1]), last=last)


_SIDE = r"(?:(?:directly|immediately|just)\s+)?(?:(?:to|on)\s+the\s+)?(?:above|below|left|right|over|under|beneath)"
#: "above, below, to the left and to the right of" (the four sides in any order) before "of X" / "it".
FOUR_SIDES = re.compile(rf"\b{_SIDE}(?:\s*,\s*(?:and\s+)?{_SIDE}|\s+and\s+{_SIDE}){{3}}\s*(?:of\b|(?=\s*mark@))")
_EMPTY = r"empty|free|open|unfilled|vacant|remaining"
#: "the first 3 empty holes", "the next two holes", "the first hole"
_FIRST_N = re.compile(rf"\b(first|next|last)\s+(?:({_NUM})\s+)?(?:({_EMPTY})\s+)?(holes?|spots?)\b")
_HOUR = r"\d{1,2}|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve"
#: "3, 6 and 9 o'clock", "3 and 9 o'clock", "two, four and eight o'clock", "2, 4, 8 o'clock"
_HOUR_FIRST = r"(?<!the )(?<!filled )one|\d{1,2}|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve"
_CLOCK_LIST = re.compile(rf"\b((?:{_HOUR_FIRST})(?:(?:\s*,\s*(?:and\s+|&\s+)?|\s+(?:and|&)\s+)(?:{_HOUR}))+)\s+o'clock\b")


def _expand_clock_list(m: re.Match[str]) -> str:
    nums = [str(_num(w)) for w in re.findall(rf"\b(?:{_HOUR})\b", m.group(1))]
    return ", ".join(f"{n} o'clock" for n in nums[:-1]) + f" and {nums[-1]} o'clock"


_ATOMS: list[tuple[re.Pattern[str], object]] = []


def _rx(pattern: str):  # noqa: ANN202
    def deco(fn):  # noqa: ANN001, ANN202
        _ATOMS.append((re.compile(pattern), fn))
        return fn
    return deco


@_rx(rf"\b(top|bottom|first|last)\s+({_NUM})\s+rows\b")
def _rows_n(m: re.Match[str]) -> Atom:
    n = _num(m.group(2))
    return ("rows", tuple(range(n)) if m.group(1) in ("top", "first") else tuple(-1 - i for i in range(n)))


@_rx(rf"\b(left|right|first|last)\s+({_NUM})\s+columns\b")
def _cols_n(m: re.Match[str]) -> Atom:
    n = _num(m.group(2))
    return ("cols", tuple(range(n)) if m.group(1) in ("left", "first") else tuple(-1 - i for i in range(n)))


@_rx(rf"\b(top|bottom|middle|centre|central|{_ORD})\s+row(?:\s+from the (top|bottom))?\b")
def _row(m: re.Match[str]) -> Atom:
    return _line("row", m.group(1), m.group(2), ("top", "bottom"))


@_rx(rf"\b(left|right|leftmost|rightmost|middle|centre|central|{_ORD})\s+col(?:umn)?(?:\s+from the (left|right))?\b")
def _col(m: re.Match[str]) -> Atom:
    return _line("col", m.group(1), m.group(2), ("left", "right"))


def _line(kind: str, word: str, frm: str | None, ends: tuple[str, str]) -> Atom:
    if word in ("middle", "centre", "central"):
        return (kind, "mid")
    if word in (ends[0], "leftmost") or word == ends[0]:
        return (kind, 0)
    if word in (ends[1], "rightmost"):
        return (kind, -1)
    k = ORDINALS[word]
    if frm == ends[1]:
        return (kind, -k if k > 0 else 0)
    return (kind, k - 1 if k > 0 else -1)


@_rx(r"\brow\s+(\d+)@(\d)")
def _row_n(m: re.Match[str]) -> Atom:
    return ("row_index", int(m.group(1)), int(m.group(2)))


@_rx(r"\bcol(?:umn)?\s+(\d+)@(\d)")
def _col_n(m: re.Match[str]) -> Atom:
    return ("col_index", int(m.group(1)), int(m.group(2)))


@_rx(r"\b(upper|top|lower|bottom|left|right)\s+half\b")
def _half(m: re.Match[str]) -> Atom:
    return ("half", {"upper": "top", "lower": "bottom"}.get(m.group(1), m.group(1)))


@_rx(r"\b(?:both|the two|two|all)\s+diagonals\b|\bdiagonals\b")
def _diags(m: re.Match[str]) -> Atom:
    return ("diag", "both")


_CORNER_AT = r"(?:the\s+)?(top|upper|bottom|lower)[ -](left|right)(?:\s+corner)?"
_ANTI_ADJ = ("anti", "other", "second", "secondary", "counter")


@_rx(r"\b(?:(anti|other|second|secondary|counter|main|leading|principal|first)[ -]?)?diagonal\s+"
     rf"(?:(?:going|running|that goes|that runs|which goes|which runs)\s+)?from\s+{_CORNER_AT}(?:\s+to\s+{_CORNER_AT})?")
def _diag_from(m: re.Match[str]) -> Atom:
    """"the diagonal from the top right to the bottom left", "the other diagonal, from the top right ..."."""
    adj, v1, h1, v2, h2 = m.groups()
    top1 = v1 in ("top", "upper")
    kind = "main" if top1 == (h1 == "left") else "anti"
    if v2 is not None and ((v2 in ("top", "upper")) == top1 or h2 == h1):
        raise Refusal("infeasible", f"{m.group(0)!r}: those corners are not the two ends of a diagonal")
    if adj is not None and ("anti" if adj in _ANTI_ADJ else "main") != kind:
        raise Refusal("clarify", f"{m.group(0)!r}: the {adj} diagonal does not run from the {v1} {h1}; which diagonal? "
                      "(top left to bottom right, or top right to bottom left)")
    return ("diag", kind)


@_rx(r"\b(?:anti|other|second|secondary|counter)[ -]?diagonal\b|\bdiagonal from (?:the )?top[ -]right(?: to (?:the )?bottom[ -]left)?"
     r"|\bdiagonal from (?:the )?bottom[ -]left(?: to (?:the )?top[ -]right)?")
def _anti(m: re.Match[str]) -> Atom:
    return ("diag", "anti")


@_rx(r"\b(?:main|leading|principal|first)\s+diagonal\b|\bdiagonal from (?:the )?top[ -]left(?: to (?:the )?bottom[ -]right)?"
     r"|\bdiagonal from (?:the )?bottom[ -]right(?: to (?:the )?top[ -]left)?|\bdiagonal\b")
def _main(m: re.Match[str]) -> Atom:
    return ("diag", "main")


@_rx(r"\b(top|upper|bottom|lower)[ -](left|right)(?:\s+corner)?\b|\b(left|right)[ -](top|bottom)(?:\s+corner)?\b")
def _corner(m: re.Match[str]) -> Atom:
    v = m.group(1) or m.group(4)
    h = m.group(2) or m.group(3)
    return ("corner", ("top" if v in ("top", "upper") else "bottom") + "_" + h)


@_rx(r"\b(?:four\s+|all\s+|the\s+)?corners\b|\bcorner holes\b")
def _corners(m: re.Match[str]) -> Atom:
    return ("corner", "all")


@_rx(r"\bcorner\b")
def _corner_any(m: re.Match[str]) -> Atom:
    return ("corner", "one")


@_rx(r"\b(top|bottom|left|right)\s+edge\b")
def _edge(m: re.Match[str]) -> Atom:
    side = m.group(1)
    return ("row", 0) if side == "top" else ("row", -1) if side == "bottom" else ("col", 0) if side == "left" else ("col", -1)


@_rx(r"\b(?:border|perimeter|rim|frame|edges|edge|outer\s+(?:ring|holes|edge)|outside\s+holes|outer)\b")
def _border(m: re.Match[str]) -> Atom:
    return ("border",)


@_rx(r"\b(?:inner|interior|inside)\b")
def _inner(m: re.Match[str]) -> Atom:
    return ("inner",)


@_rx(r"\b(?:centre|middle|central)\s+hole\b|\bcentre of the (?:peg)?board\b|\bcentre\b")
def _centre(m: re.Match[str]) -> Atom:
    return ("centre",)


@_rx(r"\b(\d+)\s+o'clock\b")
def _clock(m: re.Match[str]) -> Atom:
    return ("clock", int(m.group(1)) % 12)


@_rx(r"\b(?:the )?(wholly empty|emptiest)\s+(column|row)\b")
def _emptiest(m: re.Match[str]) -> Atom:
    return ("emptiest", "col" if m.group(2) == "column" else "row", m.group(1) == "wholly empty")


@_rx(r"\bevery\s+(?:other|second)(?:\s+hole)?\b|\balternate\b|\balternating\b")
def _every_other(m: re.Match[str]) -> Atom:
    return ("every_other",)


@_rx(r"\b(top|bottom|leftmost|rightmost|left|right|topmost|bottommost|lowest|highest)\s+hole\b")
def _extreme(m: re.Match[str]) -> Atom:
    return ("extreme", {"leftmost": "left", "rightmost": "right", "topmost": "top", "bottommost": "bottom",
                        "lowest": "bottom", "highest": "top"}.get(
        m.group(1), m.group(1)))


@_rx(r"\b(left|right|top|bottom)(?:[- ]hand)? holes\b")
def _side_holes(m: re.Match[str]) -> Atom:
    """"the left holes": the left half when that is one column (row), else asked (column or half?)."""
    return ("side_holes", m.group(1))


@_rx(r"\bmidlines@(\d+)@(row|col)")
def _mid_lines(m: re.Match[str]) -> Atom:
    return ("mid_lines", m.group(2), int(m.group(1)))


@_rx(r"\bnth@(-?\d+)@(\w+)")
def _nth(m: re.Match[str]) -> Atom:
    return ("nth", int(m.group(1)), m.group(2))


@_rx(r"\barc@(\d+)@(\d+)")
def _arc(m: re.Match[str]) -> Atom:
    return ("arc", int(m.group(1)) % 12, int(m.group(2)) % 12, bool(re.search(r"\bhalf\b", m.string)))


@_rx(r"\bcross\b")
def _cross(m: re.Match[str]) -> Atom:
    raise Refusal("clarify", "a cross: an X (both diagonals) or a plus (the centre and its four neighbours)?")


def _line_of(m: re.Match[str]) -> Atom:
    """"the row that has a peg in its fifth column": the line through the filled hole(s) there."""
    inner = _atoms_plain(m.group(2), m.group(2)) if m.group(2) else ()
    return ("line_of", "row" if m.group(1) == "row" else "col", inner)


@_rx(r"\bmark@(\d+)")
def _mark(m: re.Match[str]) -> Atom:
    """A hole the router resolved from "it" / "that hole" (its mark id)."""
    return ("ids", int(m.group(1)))


@_rx(r"\bhole\s+(?:number\s+|index\s+)?(\d+)\b")
def _hole_index(m: re.Match[str]) -> Atom:
    return ("index", int(m.group(1)))


# Before the ordinal rows / columns: "the row that has a peg in its fifth column" names the row, not the column.
_ATOMS.insert(0, (re.compile(r"\b(row|column)\s+(?:that|which)\s+(?:already\s+)?(?:has|contains|holds)\s+(?:a|the|one)\s+peg"
                             r"(?:\s+(?:in|at)\s+(?:it|its|the)\s+(.*?))?\s*$"), _line_of))

_OPPOSITE = re.compile(r"\b(?:(?:directly|diametrically|right)\s+)?(?:opposite(?:\s+(?:to|of))?|across from|facing|"
                       r"on the other side of the (?:round |circular )?(?:pegboard|board|ring|circle) from)\s+(.*?)"
                       r"(?:\s+across the (?:round |circular )?(?:pegboard|board|ring|circle))?\s*$")


def _atoms(part: str, full: str) -> tuple[Atom, ...]:
    p = " " + part + " "
    m = _OPPOSITE.search(p)
    if m:
        inner_text = m.group(1)
        return (*_atoms_plain(p[:m.start()], full), ("opposite", _atoms_plain(inner_text, full, allow_filled=True)))
    m = re.search(r"\bbeside@\s*(.*)$|\b(?:(?:directly|just|immediately|right)\s+)?(above|below|under|over|beneath|"
                  r"(?:on the |to the )?(?:left|right) of)\s+(.*)$", p)
    if m:
        plural = bool(re.search(r"\bholes\b", p[:m.start()]))
        inner_text = m.group(1) if m.group(1) is not None else m.group(3)
        inner = _atoms_plain(inner_text, full, allow_filled=True)
        side = "beside" if m.group(1) is not None else re.sub(r"^(?:on|to) the ", "", m.group(2)).replace(" of", "")
        side = {"under": "below", "beneath": "below", "over": "above"}.get(side, side)
        if side != "beside" and plural:
            raise Refusal("clarify", f"{full.strip()!r}: the hole just {side} it, or every hole {side} it in that line?")
        return (*_atoms_plain(p[:m.start()], full), ("step", side, inner, _plural_ref(inner_text)))
    m = re.search(r"\b(?:adjacent to|next to|around|neighbou?ring|surrounding|beside|bordering|touching|near)\s+(.*)$|"
                  r"\bneighbou?rs of\s+(.*)$", p)
    if m:
        inner_text = m.group(1) or m.group(2)
        p = p[:m.start()]
        inner = _atoms_plain(inner_text, full, allow_filled=True)
        alt: tuple[Atom, ...] = ()
        q = re.search(r"\b(?:filled|peg|pegs|occupied)\b.*?\s(?:in|on|along|of)\s+(the\s+(?:[\w@-]+\s+){0,3}?"
                      r"(?:row|column|half|edge|border|diagonal)\S*)\s*$", inner_text)
        if q:
            alt = _atoms_plain(q.group(1), full)
        return (*_atoms_plain(p, full), ("adjacent", inner, _plural_ref(inner_text), alt))
    return _atoms_plain(p, full)


def _plural_ref(text: str) -> bool:
    return bool(re.search(r"\b(?:ones|holes|pegs|filled ones)\b", text)) and not re.search(r"\bone\b", text)


def _atoms_plain(part: str, full: str, allow_filled: bool = False) -> tuple[Atom, ...]:
    p = " " + part + " "
    out: list[Atom] = []
    for rx, fn in _ATOMS:
        while True:
            m = rx.search(p)
            if not m:
                break
            out.append(fn(m))  # type: ignore[operator]
            p = p[:m.start()] + " " + p[m.end():]
    if any(a[0] == "half" for a in out):  # "between 12 and 6 o'clock on the right": the half says which arc
        out = [(*a[:3], True) if a[0] == "arc" else a for a in out]
    if allow_filled and re.search(r"\b(?:filled|occupied|full)\b|\bpegs?\b", p):
        out.append(("filled",))
        p = re.sub(r"\b(?:filled|occupied|full)\b", " ", p)
    left = [re.sub(r"@\d$", "", w) for w in p.split() if w not in _FILLER]
    if "line" in left or "lines" in left:
        raise Refusal("clarify", f"{full.strip()!r}: a line of holes is a row or a column: which? (say 'row' or 'column', "
                      "or 'the Nth line from the top' / 'from the left')")
    if left:
        raise Refusal("infeasible", f"I do not understand {' '.join(left)!r} in the pegboard region {full.strip()!r}; "
                      "regions: rows, columns, halves, diagonals, corners, border, centre, holes adjacent to ..., "
                      "N o'clock (or a list: 3, 6 and 9 o'clock), every other hole, the first N (empty) holes "
                      "clockwise from N o'clock")
    return tuple(out)


# --- evaluation on one board --------------------------------------------------------------------------
GRID_ONLY = {"row", "rows", "col", "cols", "row_index", "col_index", "diag", "corner", "inner", "centre", "line_of", "nth", "mid_lines"}
CIRCLE_ONLY = {"clock", "index", "arc"}


def needs(region: Region) -> str | None:
    """'grid' or 'circle' when the region only makes sense on that kind of board."""
    kinds = {a[0] for part in region.parts for a in part}
    kinds |= {b[0] for part in region.parts for a in part if a[0] in ("adjacent", "opposite") for b in a[1]}
    kinds |= {b[0] for part in region.parts for a in part if a[0] == "step" for b in a[2]}
    if kinds & GRID_ONLY:
        return "grid"
    if kinds & CIRCLE_ONLY:
        return "circle"
    return None


def board_kind(world: SymbolicWorld, board: SymObject) -> str:
    lay = board.layout or {}
    if lay.get("type") in ("grid", "circle"):
        return str(lay["type"])
    holes = holes_of(world, board)
    return "circle" if holes and len(holes[0].index or ()) == 1 else "grid"


def holes_of(world: SymbolicWorld, board: SymObject) -> list[SymObject]:
    return sorted((o for o in world.objects.values() if o.shape == "hole" and o.board == board.id),
                  key=lambda o: tuple(o.index or ()))


def _dims(holes: Sequence[SymObject]) -> tuple[int, int]:
    return max(h.index[0] for h in holes) + 1, max(h.index[1] for h in holes) + 1  # type: ignore[index]


def select_holes(world: SymbolicWorld, board: SymObject, region: Region) -> list[SymObject]:
    """The holes of ``board`` in ``region``, in the order asked for (filled ones included)."""
    holes = holes_of(world, board)
    if not holes:
        raise Refusal("infeasible", f"board {board.id} has no hole marks")
    kind = board_kind(world, board)
    start_index = _start_index(region, world, board, holes, kind)
    if kind == "circle" and any(a[0] == "every_other" for part in region.parts for a in part):
        n = len(holes)
        by_k = {h.index[0]: h.id for h in holes}  # type: ignore[index]
        first = start_index if start_index is not None else (
            clock_index(region.start_clock, n, f"board {board.id}", by_k, ring_offset(holes, board))
            if region.start_clock is not None else 0)
        region = replace(region, every_from=first)
    chosen: set[int] = set()
    first_part: dict[int, int] = {}  # hole id -> the first part of the list naming it
    for n_part, part in enumerate(region.parts):
        s = {h.id for h in holes}
        for atom in part:
            if not (kind == "grid" and atom[0] in _WITHIN):
                s &= _eval(atom, world, board, holes, kind, region)
        for atom in part:
            if kind == "grid" and atom[0] in _WITHIN:
                s = _within(atom, s, holes, region, f"board {board.id}")
        for i in s:
            first_part.setdefault(i, n_part)
        chosen |= s
    if not region.parts:
        chosen = {h.id for h in holes}
    picked = [h for h in holes if h.id in chosen]
    if region.both and len(picked) != 2:
        raise Refusal("clarify", f"'{region.text}' says both, but {len(picked)} holes of board {board.id} fit: "
                      f"{describe_all(picked)}", [h.id for h in picked])
    ordered = _ordered(picked, board, holes, kind, region, start_index)
    if len(region.parts) > 1 and region.order == "reading" and region.start_clock is None and start_index is None:
        # "the 6 o'clock hole and the 12 o'clock hole": a list is filled in the order said
        ordered.sort(key=lambda h: first_part.get(h.id, 0))
    return ordered[::-1] if region.last else ordered


#: Atoms read inside the rest of their part on a grid: "every other hole of the second row" alternates
#: along that row, "the third hole of the top row" counts along it.
_WITHIN = {"every_other", "nth"}


def _within(atom: Atom, ids: set[int], holes: list[SymObject], region: Region, where: str) -> set[int]:
    cells = {h.id: (h.index[0], h.index[1]) for h in holes if h.id in ids}  # type: ignore[index]
    if not cells:
        return set()
    rows, cols = {r for r, _ in cells.values()}, {c for _, c in cells.values()}
    if atom[0] == "nth":
        k, frm = atom[1], atom[2]
        if frm == "mid" and (len(rows) == 1 or len(cols) == 1):
            line = sorted(cells, key=lambda i: cells[i])
            if len(line) % 2 == 0:
                raise Refusal("clarify", f"'{region.text}': that line has {len(line)} holes, no single middle one; which?",
                              line[len(line) // 2 - 1:len(line) // 2 + 1])
            return {line[len(line) // 2]}
        if len(rows) == 1 and frm in ("s", "left", "right"):
            line = sorted(cells, key=lambda i: cells[i][1], reverse=frm == "right")
        elif len(cols) == 1 and frm in ("s", "top", "bottom"):
            line = sorted(cells, key=lambda i: cells[i][0], reverse=frm == "bottom")
        else:
            raise Refusal("clarify", f"'{region.text}': the {_ordinal(k) if frm != 'mid' else 'middle'} hole of which row or column"
                          + (f", counted from the {frm}?" if frm not in ("s", "mid") else "?"), sorted(cells))
        if not -len(line) <= (k - 1 if k > 0 else k) < len(line):
            raise Refusal("infeasible", f"'{region.text}' on {where}: that line has {len(line)} holes")
        return {line[k - 1 if k > 0 else k]}
    # every other hole, from the end named: a checkerboard anchored at that end's hole
    # (row sign, column sign, which first): the end's hole is the first in that order ("top_left": nearest that corner)
    signs = {"left": (1, 1, 1), "right": (1, -1, 1), "top": (1, 1, 0), "bottom": (-1, 1, 0), "top_right": (1, -1, 2),
             "bottom_left": (-1, 1, 2), "bottom_right": (-1, -1, 2)}

    def from_end(end: str) -> set[int]:
        sr, sc, first = signs[end]

        def key(i: int) -> tuple[int, int]:
            r, c = sr * cells[i][0], sc * cells[i][1]
            return (r + c, r) if first == 2 else (c, r) if first == 1 else (r, c)
        r0, c0 = cells[min(cells, key=key)]
        return {i for i, (r, c) in cells.items() if (r - r0 + c - c0) % 2 == 0}

    if region.every_start is not None:
        return from_end(region.every_start)
    ends = ("top", "bottom") if len(cols) == 1 and len(rows) > 1 else ("left", "right")
    a, b = from_end(ends[0]), from_end(ends[1])
    if a != b:
        raise Refusal("clarify", f"{where}: every other hole starting from which end? ({ends[0]} or {ends[1]})", sorted(cells))
    return a


def _ordinal(k: int) -> str:
    return "last" if k == -1 else next((w for w, v in ORDINALS.items() if v == k and w.isalpha()), str(k))


def _eval(atom: Atom, world: SymbolicWorld, board: SymObject, holes: list[SymObject], kind: str,
          region: Region) -> set[int]:
    k = atom[0]
    where = f"board {board.id}"
    if kind == "circle" and k in GRID_ONLY:
        what = {"row": "rows", "rows": "rows", "row_index": "rows", "col": "columns", "cols": "columns",
                "col_index": "columns", "diag": "diagonals", "corner": "corners", "inner": "inner holes",
                "centre": "centre hole", "line_of": "rows or columns",
                "nth": "rows or columns", "mid_lines": "rows or columns"}[k]
        raise Refusal("infeasible", f"{where} is a circle of {len(holes)} holes: it has no {what}")
    if kind == "grid" and k in CIRCLE_ONLY:
        raise Refusal("infeasible", f"{where} is a grid: '{region.text}' needs a circular board")
    if k == "adjacent":
        base = _base_holes(atom[1], world, board, holes, kind, region, "adjacent to", plural=atom[2])
        got = _neighbours(base, holes, kind) - base
        if len(atom) > 3 and atom[3]:
            # "the holes next to the filled one in the top row": the filled one there, or the top row's holes
            # next to it? Asked when the two readings differ.
            try:
                pegged = _base_holes((("filled",),), world, board, holes, kind, region, "adjacent to", plural=True)
            except Refusal:
                return got
            scope = set.intersection(*[_eval(a, world, board, holes, kind, region) for a in atom[3]])
            other = (_neighbours(pegged, holes, kind) - pegged) & scope
            if other != got:
                raise Refusal("clarify", f"{where}: the holes next to the filled hole there "
                              f"({describe_all([h for h in holes if h.id in got]) or 'none'}), or the holes there next "
                              f"to a filled hole ({describe_all([h for h in holes if h.id in other]) or 'none'})?",
                              sorted(got | other))
        return got
    if k == "step":
        # "the hole above X" (one step in the image), "the holes either side of X" (left and right; on a ring,
        # its two neighbours)
        base = _base_holes(atom[2], world, board, holes, kind, region, f"{atom[1]} of", plural=atom[3])
        if kind == "circle":
            if atom[1] != "beside":
                raise Refusal("clarify", f"{where} is a ring: '{atom[1]}' a hole names no one hole; say clockwise or "
                              "counterclockwise of it")
            return _neighbours(base, holes, kind) - base
        by_id = {h.id: h for h in holes}
        steps = {"above": [(-1, 0)], "below": [(1, 0)], "left": [(0, -1)], "right": [(0, 1)], "beside": [(0, -1), (0, 1)]}[atom[1]]
        cells = {(by_id[i].index[0] + dr, by_id[i].index[1] + dc) for i in base for dr, dc in steps}  # type: ignore[index]
        got = {h.id for h in holes if tuple(h.index or ()) in cells}
        if not got:
            raise Refusal("infeasible", f"{where}: no hole {atom[1]} {describe_all([by_id[i] for i in base])}")
        return got
    if k == "opposite":
        base = _base_holes(atom[1], world, board, holes, kind, region, "opposite")
        return _opposite(base, holes, kind, where)
    if k == "filled":
        return {h.id for h in holes if h.filled}
    if k == "ids":
        return {h.id for h in holes if h.id == atom[1]}
    if kind == "circle":
        return _eval_circle(atom, board, holes, where, region.every_from)
    R, C = _dims(holes)
    idx = {h.id: h.index for h in holes}

    def where_rc(pred) -> set[int]:  # noqa: ANN001
        return {i for i, (r, c) in idx.items() if pred(r, c)}  # type: ignore[misc]

    if k in ("row", "col", "rows", "cols", "row_index", "col_index"):
        n = R if k.startswith("row") else C
        name = "rows" if k.startswith("row") else "columns"
        if k in ("rows", "cols"):
            if len(atom[1]) > n:
                raise Refusal("infeasible", f"{where} has {n} {name}, not {len(atom[1])}")
            ks = {v % n for v in atom[1]}
        elif atom[1] == "mid":
            if n % 2 == 0:
                raise Refusal("clarify", f"{where} has {n} {name}: no single middle one (the middle two are "
                              f"{name[:-1]}s {n // 2 - 1} and {n // 2}, counting from 0)")
            ks = {n // 2}
        else:
            v = int(atom[1])
            if k.endswith("index"):
                first = int(atom[2])
                if not first <= v < n + first:
                    raise Refusal("infeasible", f"{name[:-1]} {v} does not exist: {where} has {n} {name} "
                                  f"({first}..{n - 1 + first}, counting from {first})")
                v -= first
            elif not -n <= v < n:
                raise Refusal("infeasible", f"{where} has only {n} {name}")
            ks = {v % n}
        j = 0 if k.startswith("row") else 1
        return {i for i, rc in idx.items() if rc[j] in ks}  # type: ignore[index]
    if k == "half":
        side = atom[1]
        if side == "top":
            return where_rc(lambda r, c: r < R // 2)
        if side == "bottom":
            return where_rc(lambda r, c: r >= R - R // 2)
        if side == "left":
            return where_rc(lambda r, c: c < C // 2)
        return where_rc(lambda r, c: c >= C - C // 2)
    if k == "diag":
        if R != C:
            raise Refusal("infeasible", f"{where} is {R}x{C}, not square: it has no diagonal")
        main = where_rc(lambda r, c: r == c)
        anti = where_rc(lambda r, c: r + c == C - 1)
        return main if atom[1] == "main" else anti if atom[1] == "anti" else main | anti
    if k == "corner":
        corners = {"top_left": (0, 0), "top_right": (0, C - 1), "bottom_left": (R - 1, 0), "bottom_right": (R - 1, C - 1)}
        if atom[1] == "all":
            return where_rc(lambda r, c: (r, c) in corners.values())
        if atom[1] == "one":
            if region.indefinite or region.count or re.search(r"\b(?:each|every|all)\b", region.text):
                return where_rc(lambda r, c: (r, c) in corners.values())
            ids = sorted(where_rc(lambda r, c: (r, c) in corners.values()))
            raise Refusal("clarify", f"which corner of {where}? top left, top right, bottom left or bottom right", ids)
        return where_rc(lambda r, c: (r, c) == corners[atom[1]])
    if k == "border":
        return where_rc(lambda r, c: r in (0, R - 1) or c in (0, C - 1))
    if k == "emptiest":
        j = 1 if atom[1] == "col" else 0
        n_lines = C if j == 1 else R
        empties = [len([h for h in holes if h.index[j] == v and not h.filled]) for v in range(n_lines)]  # type: ignore[index]
        best = max(empties)
        tied = [v for v in range(n_lines) if empties[v] == best]
        name = "column" if j == 1 else "row"
        if atom[2] and best < (R if j == 1 else C):
            raise Refusal("infeasible", f"{where} has no wholly empty {name}: empty holes per {name} {empties}")
        if len(tied) > 1:
            ids = sorted(h.id for h in holes if h.index[j] in tied)  # type: ignore[index]
            raise Refusal("clarify", f"{where}: {name}s {', '.join(str(v + 1) for v in tied)} (counting from 1) have "
                          f"{best} empty holes each; which?", ids)
        return {h.id for h in holes if h.index[j] == tied[0]}  # type: ignore[index]
    if k == "inner":
        return where_rc(lambda r, c: 0 < r < R - 1 and 0 < c < C - 1)
    if k == "mid_lines":
        n, name = (R, "rows") if atom[1] == "row" else (C, "columns")
        want = atom[2]
        if want > n:
            raise Refusal("infeasible", f"{where} has {n} {name}, not {want}")
        if (n - want) % 2:
            raise Refusal("clarify", f"{where} has {n} {name}: no middle {want} (they would sit off centre); which?")
        j = 0 if atom[1] == "row" else 1
        lo = (n - want) // 2
        return {i for i, rc in idx.items() if lo <= rc[j] < lo + want}  # type: ignore[index]
    if k == "side_holes":
        half = _eval(("half", atom[1]), world, board, holes, kind, region)
        j = 1 if atom[1] in ("left", "right") else 0
        lines = sorted({idx[i][j] for i in half})  # type: ignore[index]
        if len(lines) > 1:
            name = "column" if j else "row"
            raise Refusal("clarify", f"the {atom[1]} holes of {where} ({R}x{C}): the {atom[1]} {name} or the {atom[1]} "
                          f"half ({len(lines)} {name}s)?", sorted(half))
        return half
    if k == "line_of":
        j = 0 if atom[1] == "row" else 1
        inner = set.intersection(*[_eval(a, world, board, holes, kind, region) for a in atom[2]]) if atom[2] else set(idx)
        seated = [h for h in holes if h.filled and h.id in inner]
        lines = sorted({h.index[j] for h in seated})  # type: ignore[index]
        name = "row" if j == 0 else "column"
        if not lines:
            raise Refusal("infeasible", f"no {name} of {where} has a peg there")
        if len(lines) > 1:
            raise Refusal("clarify", f"{where}: {len(lines)} {name}s have a peg there ({name}s "
                          f"{', '.join(str(v + 1) for v in lines)}, counting from 1); which?", [h.id for h in seated])
        return where_rc(lambda r, c: (r, c)[j] == lines[0])
    if k == "centre":
        if R % 2 == 0 or C % 2 == 0:
            mids = where_rc(lambda r, c: r in {(R - 1) // 2, R // 2} and c in {(C - 1) // 2, C // 2})
            raise Refusal("clarify", f"{where} is {R}x{C}: no single centre hole; the central ones are "
                          f"{describe_all([h for h in holes if h.id in mids])}", sorted(mids))
        return where_rc(lambda r, c: (r, c) == (R // 2, C // 2))
    if k == "extreme":
        return _extreme_hole(atom[1], board, holes, where)
    raise Refusal("infeasible", f"region {atom!r} is not known")  # pragma: no cover


def _base_holes(inner: tuple[Atom, ...], world: SymbolicWorld, board: SymObject, holes: list[SymObject], kind: str,
                region: Region, what: str, plural: bool = False) -> set[int]:
    """The holes a relation ("opposite X", "adjacent to X") is taken from: the region X (its atoms
    intersected: "the peg in the third row" is the filled hole there), by default the one filled hole."""
    sets = [_eval(a, world, board, holes, kind, region) for a in inner if a[0] != "filled"]
    base = set.intersection(*sets) if sets else {h.id for h in holes}
    if any(a[0] == "filled" for a in inner) or not inner:
        filled = [h for h in holes if h.filled and h.id in base]
        if not filled:
            raise Refusal("infeasible", f"board {board.id} has no filled hole {'there ' if sets else ''}to be {what}")
        if len(filled) > 1 and not plural:
            raise Refusal("clarify", f"board {board.id} has {len(filled)} filled holes{' there' if sets else ''}: {what} "
                          f"which? {describe_all(filled)}", [h.id for h in filled])
        base = {h.id for h in filled}
    if not base:
        raise Refusal("infeasible", f"board {board.id}: no hole to be {what}")
    return base


def _opposite(base: set[int], holes: list[SymObject], kind: str, where: str) -> set[int]:
    """The holes across the board's centre: on a circle of an even number of holes, index + n/2; on a
    grid, the cell mirrored through the centre."""
    by_id = {h.id: h for h in holes}
    if kind == "circle":
        n = len(holes)
        if n % 2:
            raise Refusal("infeasible", f"{where} has {n} holes (an odd number): no hole is exactly opposite another")
        by_k = {h.index[0]: h.id for h in holes}  # type: ignore[index]
        return {by_k[(by_id[i].index[0] + n // 2) % n] for i in base}  # type: ignore[index]
    R, C = _dims(holes)
    cells = {(R - 1 - by_id[i].index[0], C - 1 - by_id[i].index[1]) for i in base}  # type: ignore[index]
    return {h.id for h in holes if tuple(h.index or ()) in cells}


def _eval_circle(atom: Atom, board: SymObject, holes: list[SymObject], where: str, every_from: int | None = None) -> set[int]:
    n = len(holes)
    by_k = {h.index[0]: h.id for h in holes}  # type: ignore[index]
    k = atom[0]
    if k == "clock":
        return {by_k[clock_index(atom[1], n, where, by_k, ring_offset(holes, board))]}
    if k == "index":
        if not 0 <= atom[1] < n:
            raise Refusal("infeasible", f"hole {atom[1]} does not exist: {where} has holes 0..{n - 1}")
        return {by_k[atom[1]]}
    if k == "every_other":
        s0 = every_from or 0  # from the order's start; an odd ring stops before the hole next to it
        return {by_k[(s0 + i) % n] for i in range(0, n - 1, 2)}
    if k == "side_holes":
        return _eval_circle(("half", atom[1]), board, holes, where)
    if k == "arc":
        a, b = 30.0 * atom[1], 30.0 * atom[2]
        span = (b - a) % 360
        if span == 0:
            raise Refusal("infeasible", f"between {atom[1] or 12} and {atom[2] or 12} o'clock: the same hour")
        arcs = [(a, span)] if span < 180 else [(b, 360 - span)] if span > 180 else [(a, span), (b, span)]
        if len(arcs) == 2 and not atom[3]:
            raise Refusal("clarify", f"between {atom[1] or 12} and {atom[2] or 12} o'clock on {where}: on which side? "
                          "(the two arcs are as long; say which half, e.g. 'on the right' or 'at the top')")
        return {by_k[i] for i in range(n) for s, w in arcs if 1e-6 < (360.0 * i / n - s) % 360 < w - 1e-6}
    if k == "border":
        return set(by_k.values())
    if k == "half":
        axis, sign = {"top": (0, 1), "bottom": (0, -1), "left": (1, 1), "right": (1, -1)}[atom[1]]
        return {h.id for h in holes if sign * (h.position[axis] - board.position[axis]) > 1e-4}
    if k == "extreme":
        return _extreme_hole(atom[1], board, holes, where)
    raise Refusal("infeasible", f"region {atom!r} is not known")  # pragma: no cover


def clock_index(clock: int, n: int, where: str, by_k: dict[int, int] | None = None, offset_deg: float = 0.0) -> int:
    """The index of the hole at ``clock`` o'clock on a circle of ``n`` holes (hole 0 nearest 12 o'clock,
    indices clockwise, the ring turned ``offset_deg`` clockwise from hole 0 at 12 exactly): the one
    within half a hole spacing; (within 5 % of a spacing of) half way between two holes is a clarify."""
    pos = ((clock % 12) * 30.0 - offset_deg) % 360.0 * n / 360.0  # in hole spacings from hole 0
    lo = math.floor(pos + 1e-9)
    if abs(pos - lo - 0.5) < 0.05:
        pair = [lo % n, (lo + 1) % n]
        raise Refusal("clarify", f"{where} has {n} holes: {clock or 12} o'clock is half way between holes {pair[0]} and "
                      f"{pair[1]}; say which", [by_k[i] for i in pair] if by_k else ())
    return int(round(pos)) % n


def ring_offset(holes: Sequence[SymObject], board: SymObject) -> float:
    """How far (degrees, clockwise) a ring is turned from hole 0 exactly at 12 o'clock: the circular
    mean of each hole's measured angle minus its nominal one (perception indexes from the hole nearest
    image-up, so this lies within half a spacing); o'clock words are read on the turned ring."""
    n = len(holes)
    d = [math.radians(math.degrees(clockwise_angle(h, board)) - 360.0 * h.index[0] / n) for h in holes]  # type: ignore[index]
    return math.degrees(math.atan2(sum(math.sin(x) for x in d), sum(math.cos(x) for x in d)))


def _extreme_hole(side: str, board: SymObject, holes: list[SymObject], where: str) -> set[int]:
    axis, sign = {"top": (0, 1), "bottom": (0, -1), "left": (1, 1), "right": (1, -1)}[side]
    vals = [sign * h.position[axis] for h in holes]
    best = max(vals)
    tied = [h for h, v in zip(holes, vals, strict=True) if best - v < 0.005]
    if len(tied) > 1:
        raise Refusal("clarify", f"{len(tied)} holes of {where} are at the {side}: {describe_all(tied)}",
                      [h.id for h in tied])
    return {tied[0].id}


def _neighbours(base: set[int], holes: list[SymObject], kind: str) -> set[int]:
    by_id = {h.id: h for h in holes}
    if kind == "circle":
        n = len(holes)
        by_k = {h.index[0]: h.id for h in holes}  # type: ignore[index]
        return {by_k[(by_id[i].index[0] + d) % n] for i in base for d in (-1, 1)}  # type: ignore[index]
    cells = {tuple(by_id[i].index or ()) for i in base}
    return {h.id for h in holes if any(abs(h.index[0] - r) + abs(h.index[1] - c) == 1 for r, c in cells)}  # type: ignore[index]


def clockwise_angle(h: SymObject, board: SymObject, start_clock: int = 0) -> float:
    """Angle of a hole around the board centre, clockwise (seen from above) from ``start_clock`` o'clock."""
    dx, dy = h.position[0] - board.position[0], h.position[1] - board.position[1]
    a = math.atan2(-dy, dx) - 2 * math.pi * start_clock / 12
    return a % (2 * math.pi)


def _start_index(region: Region, world: SymbolicWorld, board: SymObject, holes: list[SymObject], kind: str) -> int | None:
    """The one hole an order starts at ("from the top hole", "after the filled one"): its index on a
    circle, its id on a grid (where the order goes round the board's centre from it)."""
    if region.start_at is None:
        return None
    what = "the filled hole" if region.start_at == (("filled",),) else "a hole"
    ids = set.intersection(*[_eval(a, world, board, holes, kind, region) for a in region.start_at]) if region.start_at else set()
    found = [h for h in holes if h.id in ids]
    if not found:
        raise Refusal("infeasible", f"board {board.id} has no {'filled hole' if what == 'the filled hole' else 'such hole'} "
                      "to start from")
    if len(found) > 1:
        raise Refusal("clarify", f"board {board.id}: start from which hole? {len(found)} fit: {describe_all(found)}",
                      [h.id for h in found])
    if kind == "grid":
        h = found[0]
        on_ring = all(any(a[0] == "border" for a in part) for part in region.parts) and region.parts
        if region.order == "reading" or not on_ring or float(np.hypot(*(h.position[:2] - board.position[:2]))) < 0.005:
            raise Refusal("infeasible", f"board {board.id} is a grid: going round from {what} needs a circular board "
                          "(on a grid: round its border, clockwise or counterclockwise)")
        return int(h.id)
    return int(found[0].index[0])  # type: ignore[index]


def _ordered(picked: list[SymObject], board: SymObject, holes: list[SymObject], kind: str,
             region: Region, start_index: int | None = None) -> list[SymObject]:
    start = region.start_clock or 0
    if region.start_after and kind == "grid":
        raise Refusal("clarify", f"board {board.id} is a grid: after which hole, in which order? name the holes")
    if region.order == "reading" and kind == "grid":
        fr, fc = (-1 if f else 1 for f in region.flip)
        return sorted(picked, key=lambda h: (fr * h.index[0], fc * h.index[1]))  # type: ignore[index]
    if any(region.flip):
        raise Refusal("clarify", f"board {board.id}: '{region.text}' gives two orders (a direction along the lines, and "
                      f"{region.order if kind == 'grid' else 'round the ring'}): which?")
    if kind == "circle":
        # Round the board by index from the hole at the start (hole 0 is 12 o'clock, indices clockwise).
        n = len(holes)
        by_k = {h.index[0]: h.id for h in holes}  # type: ignore[index]
        s = start_index if start_index is not None else 0 if region.start_clock is None else \
            clock_index(start, n, f"board {board.id}", by_k, ring_offset(holes, board))
        sign = -1 if region.order == "counterclockwise" else 1
        if region.start_after:
            picked = [h for h in picked if h.index[0] != s]  # type: ignore[index]
        return sorted(picked, key=lambda h: sign * (h.index[0] - s) % n)  # type: ignore[index]

    base = 0.0
    if start_index is not None:  # a grid's start hole (its id): the order goes round from its angle
        base = clockwise_angle(next(h for h in holes if h.id == start_index), board, start)

    def ang(h: SymObject) -> tuple[float, float]:
        a = round((clockwise_angle(h, board, start) - base) % (2 * math.pi), 6)
        if region.order == "counterclockwise":
            a = (2 * math.pi - a) % (2 * math.pi)
        return (a, float((h.position[0] - board.position[0]) ** 2 + (h.position[1] - board.position[1]) ** 2))

    return sorted(picked, key=ang)
