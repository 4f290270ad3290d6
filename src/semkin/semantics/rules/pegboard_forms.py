"""Pegboard clause forms: the ways a person says "fill REGION" without that word order.

Applied by the rules router to the whole normalised command before its own rewrites
(``router.normalise``); each form ends as a clause that starts with a verb (``fill REGION``,
``put PEGS in REGION``) for :mod:`semkin.semantics.rules.pegboard` to read. A form whose subject
is not a pegboard region (``pegboard.is_region``) is left as typed, so these never rewrite a
command about other objects. The forms (general, not tied to one phrasing):

- predicates: "REGION need(s) / get(s) / should (all) get / must have (a) peg(s)", "make sure /
  ensure REGION has a peg", "make REGION full";
- a topic, then the action on a pronoun: "REGION: fill it / them", "REGION, fill it up",
  "REGION, all pegs", "find REGION and fill it", "which / whichever REGION is X(?) fill it / that one";
- a scope or a board first: "in the top row, fill every other hole" (the hole region inside the
  row), "top row: every second hole" (no verb), "BOARD: REGION", "BOARD, REGION, fill it",
  "on the round one fill ...", possessives ("the round board's 2 o'clock hole", "the top row's
  columns 1 and 3"); "the square / round one" after a region word is that board;
- the pegs named first: "use the loose pegs to fill X" = "fill X with the loose pegs";
- shapes: "surround X with pegs" (its 4 neighbours), "make an X (across the board)" (both
  diagonals), "make a plus" (the centre and its neighbours), "a cross" (asked: X or plus?),
  "skip-fill X", "X: peg, gap, peg, gap" (every other hole of X);
- how the order is said: "starting / beginning with X" = "starting at X", "move / go clockwise and
  fill ...", "from X, fill ...", "go round BOARD clockwise from X and fill ...";
- synonyms where the command is about a pegboard: slot / spot -> hole, stick / pin -> peg, "the
  plate with holes" -> the pegboard, "row no. 2" / "row #2" -> row 2, "the outer ring" -> the border;
- references to the filled hole: "the hole with the peg", "the one that's (already) filled",
  "the peg (that's) in the board" (as a place) are "the filled hole".
"""

from __future__ import annotations

import re
from collections.abc import Callable

from semkin.semantics.rules.pegboard import is_region

_END = r"(?=\s*(?:[.;!?]|$))"
_START = r"(^\s*|[.;!?]\s*)"
_PEGS = r"(?:a |one |some |the |their |its )?(?:pegs?|pins?|sticks?)"
_ADJ = (r"(?:square|round|circular|rectangular|big|bigger|biggest|large|larger|largest|small|smaller|smallest|little|"
        r"white|brown|black|grey|red|blue|green|yellow|orange|purple|wooden|left|right|near|far|\d+ ?x ?\d+|\w+[- ]by[- ]\w+|peg)")
_BOARD = rf"(?:the |this |that )?(?:{_ADJ} ){{0,2}}(?:pegboard|board|grid|ring|circle)"
_VERB = r"(?:fill|put|insert|place|peg|stick|plug)"
#: Relations whose object is a hole ("from the hole with the peg", "around the peg that's in the board").
_REL = (r"from|after|of|beside|around|near|opposite|facing|bordering|surrounding|touching|neighbouring|next to|adjacent to|"
        r"across from|following")
#: Words that make a phrase a clause, not a region: a topic is never one.
_CLAUSE_WORD = re.compile(r"\b(?:pick|take|grab|put|place|move|press|push|fill|insert|stack|drop|lift|get|bring|set|is|are|was|"
                          r"were|has|have|if|when|unless|whether|does|do)\b")
_PRONOUN = r"(?:it|them|those|these|that(?: one)?|this(?: one)?|all of them|each of them|every one of them|those holes)"


def _if_region(group: int, build: Callable[[re.Match[str]], str], clause_ok: bool = False) -> Callable[[re.Match[str]], str]:
    """The rewrite when group ``group`` names a pegboard region (or the filled hole) and, unless
    ``clause_ok``, is no clause (no verb, no "is" / "if")."""
    def repl(m: re.Match[str]) -> str:
        subj = m.group(group)
        if clause_ok:
            return build(m) if is_region(subj) else m.group(0)
        if not (is_region(subj) or re.search(r"\bfilled\b", subj)) or _CLAUSE_WORD.search(subj):
            return m.group(0)
        return build(m)
    return repl


_PEGBOARD_TALK = re.compile(r"\b(?:pegs?|pins?|pegboard|board|rows?|columns?|o'clock|holes?|ring)\b")


def _synonyms(m: re.Match[str]) -> str:
    """slot / spot -> hole, stick -> peg, "the plate with holes" -> the pegboard, "stick X into" -> put."""
    t = m.group(0)
    if not _PEGBOARD_TALK.search(t) and not re.search(r"\bslots?\b|\bplate with holes\b", t):
        return t
    t = re.sub(r"\bslot(s?)\b", r"hole\1", t)
    t = re.sub(r"(?<!same )(?<!its )(?<!their )(?<!original )(?<!old )(?<!starting )(?<!previous )\bspot(s?)\b", r"hole\1", t)
    t = re.sub(r"\b(?:the |a )?(?:plate|board|panel) with (?:the )?holes(?: in it)?\b", "the pegboard", t)
    t = re.sub(r"\bsticks\b", "pegs", t)
    t = re.sub(r"\bstick (?=(?:the |a |an |all |every |each |one |two |three |four |five |six )?(?:\w+ )?(?:pegs?|pins?|them|it)\b)",
               "put ", t)
    return re.sub(r"\b(?:a|one) stick\b", "a peg", t)


def _its(text: str) -> str:
    return re.sub(r"\bits\b", "the", text)


def _board_one(m: re.Match[str]) -> str:
    return m.group(0).replace(" one", " board") if is_region(m.string) else m.group(0)


_FORMS: list[tuple[str, str | Callable[[re.Match[str]], str]]] = [
    # spellings the forms below rely on (the router's own rewrites come later)
    (r"\b(?:counter|anti)[- ]?clockwise\b", "counterclockwise"), (r"\bclock-wise\b", "clockwise"),
    (r"\bo ?'? ?clock\b", "o'clock"), (r"\bpeg[- ]board\b", "pegboard"), (r"\bcent(?:er|re)\b", "centre"),
    # pegboard synonyms, where the command is about a pegboard
    (r"^.*$", _synonyms),
    (r"\b(row|column|col|hole)s? (?:#|no\.?|nr\.?|num\.?) ?(\d+)\b", r"\1 \2"),
    (r"\b(?:the )?(?:outside|outer) (?:ring|circle|edge)(?: of holes)?\b", "the border"),
    # references to the filled hole and how an order starts
    # (after a relation only: "fill the hole with a peg" names the peg to use)
    (rf"\b({_REL}) (?:the )?(hole|one|spot|position) (?:with|holding|containing) (?:a|the) (?:peg|pin)(?: in it)?\b",
     r"\1 the filled \2"),
    (r"\b(?:the )?(one|hole|spot) (?:that's|that is|which is|which's) (?:already )?(?:filled|pegged|occupied|full)\b", r"the filled \1"),
    (rf"\b({_REL}|surround) (?:the|a) (?:peg|pin) (?:that's |that is |which is |already |sitting |standing |seated |stuck )+"
     r"(?:in|on) the (?:peg)?board\b", r"\1 the filled hole"),
    (r"\b(start(?:ing)?|begin(?:ning)?|end(?:ing)?) with\b(?=(?:\s+[\w'-]+){1,5}?\s+(?:holes?|corner|end|o'clock|spot|position)\b)",
     r"\1 at"),
    (r"\bforth\b(?= (?:row|column|col|line|hole))", "fourth"),
    # relations with "with", before the router reads "with X" as the pegs to use
    (r"\b(?:that |which )?(?:shares?|sharing) (?:a side|an edge|a border) with\b", "adjacent to"),
    (r"\b(row|column) (?:with|containing|holding) (?:a|the|one) (?:peg|pin)(?: in it)?\b", r"\1 that has a peg"),
    (r"\b(?:of|on|in|for) the (?:square|round|circular|rectangular|grid|ring) one\b", _board_one),
    (r"^\s*(?:on|for|in|with|using) (the (?:square|round|circular|rectangular) one)\b", _board_one),
    # possessives: "the round board's 2 o'clock hole, its 4 o'clock hole", "the top row's columns 1 and 3"
    (rf"\b({_BOARD})'s ([^.;!?]+)", lambda m: f"{_its(m.group(2))} of {m.group(1)}"),
    (r"\b(the (?:[\w-]+ ){0,2}?(?:row|column|diagonal|half|edge|border))'s ([^.;!?]+)", r"\2 in \1"),
    # a board first: "the square pegboard: fill its middle row", "round board: 2, 4, 8 o'clock",
    # "square board, middle row, fill it", "on the round board fill three holes"
    (rf"{_START}(?:on |for |in |with |using )?({_BOARD})\s*[:,]\s*([^.;!?]+?){_END}",
     _if_region(3, lambda m: f"{m.group(1)}{_its(m.group(3))} of {m.group(2)}", clause_ok=True)),
    (rf"{_START}(?:on|for|in|with|using) ({_BOARD})\s+({_VERB}\b[^.;!?]*?){_END}",
     _if_region(3, lambda m: f"{m.group(1)}{_its(m.group(3))} of {m.group(2)}", clause_ok=True)),
    (r",?\s*\b(?:both|all|each) of them(?=\s*(?:[.;!?]|$))", ""),
    (r"\b(?:the |all the |all )?(?:loose|spare|free|remaining|unused|available|lying) (pegs|pins)\b", r"the \1"),
    # a region, then the holes inside it, no verb: "top row: every second hole from the left end"
    (rf"{_START}([^.;!?:]+?)\s*:\s*([^.;!?:]+?){_END}",
     lambda m: (f"{m.group(1)}fill {m.group(3)} in {m.group(2)}" if is_region(m.group(2)) and is_region(m.group(3))
                and re.match(r"\s*(?:the\s+)?(?:[\w-]+\s+){0,2}(?:row|column|half|diagonal|edge|border|ring|circle)\s*$", m.group(2))
                and not re.match(rf"\s*{_VERB}\b", m.group(3)) else m.group(0))),
    (r"\b(?:the )?(?:whole|entire|complete|full) (pegboard|board|grid|ring|circle)\b", r"all holes of the \1"),
    # the pegs named first; shapes
    (rf"\buse ({_PEGS}|(?:the |all the |all )?(?:loose |spare |free |remaining )?(?:pegs|pins)) to ({_VERB})\b([^.;!?]*?){_END}",
     r"\2\3 with \1"),
    (r"\bmake (the (?:[\w-]+ ){0,2}?(?:pegboard|board|grid|ring|circle|row|column)) (?:full|complete)\b", r"fill \1"),
    (rf"\bsurround ([^.;!?]+?) with {_PEGS}(?:\s+(?:on|at) (?:all )?(?:four |4 )?sides)?(?:[^.;!?]*?\bof (?:it|them))?{_END}",
     r"fill the holes adjacent to \1"),
    (r"\b(?:make|form|draw|create|do) an? x(?: shape| pattern)?(?: with (?:the )?(?:pegs|pins))?"
     r"(?: (?:across|on|over|in|through) the (?:whole |entire )?(?:pegboard|board|grid))?\b", "fill both diagonals"),
    (r"\b(?:make|form|draw|create|do) a plus(?: sign| shape| pattern)?(?: with (?:the )?(?:pegs|pins))?"
     r"(?: (?:in|at|on|around) the (?:centre|middle)(?: of the (?:pegboard|board|grid))?)?\b",
     "fill the centre and the holes adjacent to the centre"),
    (r"\b(?:make|form|draw|create|do) a cross(?: shape| pattern)?(?: with (?:the )?(?:pegs|pins))?\b", "fill the cross"),
    (r"\bskip[- ]fill\b", "fill every other hole of"),
    (r"\s*[:,]?\s*\b(?:peg|filled|full)\s*,\s*(?:gap|empty|skip|blank)(?:\s*,\s*(?:peg|filled|full)\s*,\s*(?:gap|empty|skip|blank))*"
     r"(?:\s*,?\s*(?:and so on|and so forth|etc|\.\.\.))?", ""),
    # the order said as a motion
    (r"\b(?:move|go|going|head|work|proceed|continue)\s+((?:counter)?clockwise)\s*,?\s*(?:and\s+)?" + _VERB + r"\b", r"fill"),
    (rf"^\s*(?:go|move|work|travel) (?:a)?round ({_BOARD}) ((?:counter)?clockwise) (?:from|starting (?:at|from)|beginning at) "
     rf"([^,;.]+?),? and ({_VERB}\b[^.;!?]*?){_END}", r"\4 \2 starting at \3 of \1"),
    (rf"^\s*(from|after)\s+([^,:;.]+?)\s*[,:]\s*((?:then\s+)?{_VERB}\b[^;.]*)", _if_region(2, lambda m: f"{m.group(3)} starting {m.group(1)} {m.group(2)}")),
    # a scope first: "in the top row, (starting at X,) fill every other hole"
    (rf"{_START}(?:in|along|on|across) (the [^,:;.]+?)\s*[,:]\s*((?:starting|beginning) [^,:;.]+?\s*[,:]\s*)?({_VERB}\b[^.;!?]*?){_END}",
     _if_region(2, lambda m: f"{m.group(1)}{m.group(4)} in {m.group(2)} {(m.group(3) or '').strip(' ,:')}")),
    # predicates
    (rf"{_START}(?:make sure|ensure|see to it|check) (?:that )?([^.;!?:]+?) (?:has|have|gets?|contains?|holds?|is filled with) "
     rf"{_PEGS}(?: in (?:it|them|each))?(?: each)?{_END}", _if_region(2, lambda m: f"{m.group(1)}fill {m.group(2)}")),
    (rf"{_START}([^.;!?:]+?) (?:needs?|wants?|should (?:all )?(?:get|have|receive)|must (?:all )?(?:get|have)|(?:all )?gets?|"
     rf"(?:has|have) to get|are to get|is to get) {_PEGS}(?: each| in (?:it|them)| as well| too)?{_END}",
     _if_region(2, lambda m: f"{m.group(1)}fill {m.group(2)}")),
    (rf"{_START}(?:find|take|pick|look for|locate|get) ([^.;!?:]+?) and (?:then )?fill (?:it|them|that one)(?: up| in)?{_END}",
     _if_region(2, lambda m: f"{m.group(1)}fill {m.group(2)}")),
    (rf"{_START}(?:which|whichever) (row|column|col) (is|has) ([^.;!?,]+?)\s*[?,.;]?\s*(?:then\s+)?"
     rf"fill (?:it|that one|that|this one|that \w+)(?: up| in)?{_END}",
     lambda m: f"{m.group(1)}fill the {m.group(2)} that {m.group(3)} {m.group(4)}"),
    # a topic, then the action on a pronoun: "REGION: fill them", "REGION, fill it up", "REGION, all pegs"
    (rf"{_START}([^.;!?:]+?)\s*(?:[:,]|-+)\s*(?:and\s+)?(?:then\s+)?(?:please\s+)?(?:fill|peg|plug|{_VERB} (?:pegs|pins|a peg) "
     rf"(?:in|into))\s+{_PRONOUN}(?:\s+(?:up|in|all|with pegs))*"
     rf"(\s+(?:of|on|in)\s+[^.;!?]*)?{_END}", _if_region(2, lambda m: f"{m.group(1)}fill {m.group(2)}{m.group(3) or ''}")),
    (rf"{_START}([^.;!?:]+?)\s*[:,]\s*(?:with\s+)?(?:all\s+)?(?:the\s+)?(?:pegs|pins)"
     rf"(?: (?:in|into|for|throughout) (?:all of |each of |every one of |all )?(?:it|them|each|every hole|all|there))?"
     rf"(\s+(?:of|on|in)\s+[^.;!?]*)?{_END}",
     _if_region(2, lambda m: f"{m.group(1)}fill {m.group(2)}{m.group(3) or ''}")),
]
FORMS: list[tuple[re.Pattern[str], str | Callable[[re.Match[str]], str]]] = [(re.compile(a), b) for a, b in _FORMS]


def rewrite(text: str) -> str:
    """``text`` (lower case, normalised spacing) with the pegboard clause forms rewritten."""
    for rx, repl in FORMS:
        text = rx.sub(repl, text)
    return text
