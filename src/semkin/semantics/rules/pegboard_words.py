"""Pegboard region wordings read as the canonical ones of :mod:`semkin.semantics.rules.pegboard`.

Each rewrite is a general form, not one phrasing: "the 4th line from the top" is the fourth row;
the row nearest the robot is the image's bottom row (the image's up is away from the robot);
diagonals by their ends ("top-left/bottom-right", "(bottom-left up to top-right)", "through the
top-right corner", rising / falling); "the line from corner A to corner B" (a row, a column or a
diagonal); lists of line numbers ("columns 1, 3 and 5"); adjacency said as touching or sharing a
side; lines chosen by what they hold ("the row with the peg"); lines counted from the end
(penultimate, second-to-last, final); quadrants; the middle N lines; the Nth or middle hole of a
line; "either side of X"; "X and its neighbours" / "X and the holes around it".
"""

from __future__ import annotations

import re
from collections.abc import Callable

from semkin.semantics.rules.lexicon import NUMBERS, ORDINALS

#: Ordinal words and number words / digits, as regex alternatives.
ORD = "|".join(sorted(ORDINALS, key=len, reverse=True))
NUM = r"\d+|" + "|".join(k for k in NUMBERS if " " not in k)


def number(s: str) -> int:
    """A number said as digits or a word ("3", "three")."""
    return int(s) if s.isdigit() else NUMBERS[s]


_C = r"(?:top|upper|bottom|lower)[- ](?:left|right)"


def _corner_line(m: re.Match[str]) -> str:
    """"the line from the top left to the top right corner": the top row; to the bottom right: the diagonal."""
    (v1, h1), (v2, h2) = (re.split(r"[- ]", c) for c in m.groups())
    top1, top2 = v1 in ("top", "upper"), v2 in ("top", "upper")
    if top1 == top2 and h1 != h2:
        return f"{'top' if top1 else 'bottom'} row"
    if h1 == h2 and top1 != top2:
        return f"{h1} column"
    return f"diagonal from {m.group(1)} to {m.group(2)}"
#: Region wordings read as the canonical ones below (each a general form, documented in the module docstring).
_PHRASES: list[tuple[str, str | Callable[[re.Match[str]], str]]] = [
    (r"\bforth\b(?= (?:row|column|col|line|hole))", "fourth"),
    (r"\b(row|column|line)s? of (?:holes|spots|positions)\b", r"\1"),
    (rf"\b(?:straight )?line (?:going |running )?from (?:the )?({_C})(?: corner)? to (?:the )?({_C})(?: corner)?", _corner_line),
    (r"\b(\S+) (?:horizontal )?line(?= from the (?:top|bottom)\b(?![- ](?:left|right)))", r"\1 row"),
    (r"\b(\S+) (?:vertical )?line(?= from the (?:left|right)\b)", r"\1 column"),
    (r"\bhorizontal (?:line|row)\b", "row"), (r"\bvertical (?:line|column)\b", "column"),
    # the row nearest the robot is the image's bottom row (the image's up is away from the robot)
    (r"\b(?:near|nearest|closest)(?= row\b)", "bottom"), (r"\b(?:far|farthest|furthest)(?= row\b)", "top"),
    (r"\brow (?:that is |that's |which is )?(?:closest|nearest) to (?:the robot|me|you|us)\b", "bottom row"),
    (r"\brow (?:that is |that's |which is )?(?:farthest|furthest) from (?:the robot|me|you|us)\b", "top row"),
    (r"\b(bottom row),? the one (?:closest|nearest) to (?:the robot|me|you|us)\b", r"\1"),
    (r"\b(top row),? the one (?:farthest|furthest) from (?:the robot|me|you|us)\b", r"\1"),
    (r"\b(row|column) in the (?:middle|centre)\b", r"middle \1"),
    # "around / along the edge" goes along it (the border), not round its neighbours
    (r"\b(?:a)?round the (?:edge|edges|border|rim|perimeter|outside|outer ring|(?:round |circular )?(?:pegboard|board|ring|circle))\b|\balong the (?:edge|edges|border|rim|perimeter)\b",
     "on the border"),
    (r"\bfinal(?= (?:row|column|col|hole)\b)", "last"),
    # "the bottom corners", "the corner holes on the right": the corners in that half
    (r"(?<![\w-])(?<!top )(?<!bottom )(?<!upper )(?<!lower )(?:the )?(?:two |2 )?(top|bottom|left|right|upper|lower)(?:[- ]hand)? "
     r"corner(?: hole)?s\b", r"corners \1 half"),
    (r"\bcorner(?: hole)?s (?:on|at) the (top|bottom|left|right)\b", r"corners \1 half"),
    # "row three's holes": the holes of row three
    (r"\b((?:the )?(?:[\w-]+ ){0,2}?(?:row|column|diagonal|half|edge|border)(?: \w+)?)'s (?:holes|spots|positions)\b", r"\1"),
    (rf"\b({ORD})[- ]to[- ]last (row|column)\b", lambda m: f"{m.group(1)} {m.group(2)} from the "
     f"{'bottom' if m.group(2) == 'row' else 'right'}"),
    (r"\b(?:penultimate|next[- ]to[- ]last) (row|column)\b|\blast (row|column) but one\b",
     lambda m: f"second {m.group(1) or m.group(2)} from the {'bottom' if (m.group(1) or m.group(2)) == 'row' else 'right'}"),
    (r"\b(top|upper|bottom|lower)[- ](left|right)(?:[- ]hand)? (?:quadrant|quarter)(?: of the (?:peg)?board)?\b", r"\1 half \2 half"),
    (rf"\b(?:middle|centre|central) ({NUM}) (rows|columns)\b|\b({NUM}) (?:middle|centre|central) (rows|columns)\b",
     lambda m: f"midlines@{number(m.group(1) or m.group(3))}@{(m.group(2) or m.group(4))[:3]}"),
    (r"\bthe holes? (?:just |immediately |directly )?((?:counter)?clockwise) (?:of|from|after) ", r"the next hole \1 after "),
    (r"\b(?:on )?(?:either|both|each) sides? of\b", "beside@"),
    # diagonals by their ends, a corner they pass through, rising / falling
    (r"\b(?:the )?(?:corner[- ]to[- ]corner|two) diagonals\b", "both diagonals"),
    (r"\b(every|each|all)( holes?)? (on|of|in) either diagonal\b", r"\1\2 \3 both diagonals"),
    (rf"\b({_C})\s*(?:-|/|to|up to|down to|through)\s*({_C})\s+diagonal\b", r"diagonal from \1 to \2"),
    (rf"\bdiagonal\s*\(\s*(?:from\s+)?({_C})\s+(?:up |down )?to\s+({_C})\s*\)", r"diagonal from \1 to \2"),
    (rf"\bdiagonal (?:that |which )?(?:through|via|passing through|going through|passes through|goes through|containing|"
     rf"contains|including|includes|touching|touches) (?:the )?({_C})(?: corner| hole)?", r"diagonal from \1"),
    (r"\b(?:rising|ascending|uphill|climbing)(?= diagonal\b)", "anti"),
    (r"\b(?:falling|descending|downhill|sinking)(?= diagonal\b)", "main"),
    (r",?\s*\bboth of them\b", " "),
    # "the middle hole of the top row", "the hole in the middle of the left column": the line's middle hole
    (r"\b(?:middle|centre|central) (?:hole|one|spot) (?=(?:of|in|along|on) (?:the )?(?:[\w-]+ ){0,3}?(?:row|column|edge)\b)",
     "nth@0@mid "),
    (r"\b(?:hole|one|spot) (?:in|at) the (?:middle|centre) of (?=(?:the )?(?:[\w-]+ ){0,3}?(?:row|column|edge)\b)", "nth@0@mid of "),
    # "the second hole (from the right) of the top row", "the 2nd and 4th holes in row 3": counted along the line
    (rf"(?<!every )(?<!each )\b({ORD})((?:\s*,\s*(?:and\s+)?(?:the\s+)?(?:{ORD})|\s+and\s+(?:the\s+)?(?:{ORD}))*)\s+(?:holes?|spots?|positions?|ones?)"
     r"(?:\s+from\s+the\s+(left|right|top|bottom))?(?=\s+(?:of|in|along|on)\s+(?:the\s+)?(?:[\w-]+\s+){0,3}?(?:row|column|edge)\b)",
     lambda m: " and ".join(f"nth@{ORDINALS[w]}@{m.group(3) or 's'}"
                            for w in re.findall(rf"\b(?:{ORD})\b", m.group(1) + m.group(2)))),
    # lists of row / column / hole numbers: "columns 1, 3 and 5"
    (rf"\b(row|column|col|hole)s\s+((?:{NUM})(?:\s*,\s*(?:and\s+)?(?:{NUM})|\s+and\s+(?:{NUM}))+)\b",
     lambda m: " and ".join(f"{m.group(1)} {n}" for n in re.findall(rf"\b(?:{NUM})\b", m.group(2)))),
    # adjacency said as touching, bordering, sharing a side
    (r"\b(?:that|which)\s+(?:touch(?:es)?|borders?|surrounds?|neighbou?rs?|are next to|is next to|are adjacent to|"
     r"sits? next to|lies? next to|shares? a side with|are beside)\s+(?:the (?:sides|edges) of\s+)?", " adjacent to "),
    (r"\btouching the (?:sides|edges) of\b", "adjacent to"),
    (r"\b(adjacent to|next to|around|touching|surrounding|neighbouring|beside|bordering|above|below|under|over|beneath|left of|"
     r"right of|opposite|across from|side of) the (?:middle|centre|central) one\b", r"\1 the centre hole"),
    # lines chosen by what they hold
    (r"\b(column|row) (?:that|which) is (?:the )?emptiest\b", r"emptiest \1"),
    (r"\b(row|column) (?:with|containing|holding) (?:a|the) peg(?: in it)?\b", r"\1 that has a peg"),
    (r"\bshape of an? x\b|\ban x shape\b", "both diagonals"),
]


_PHRASE_RX = [(re.compile(a), b) for a, b in _PHRASES]


def phrases(t: str) -> str:
    """``t`` (a region's text, padded with spaces) with its wordings rewritten to the canonical ones."""
    for rx, b in _PHRASE_RX:
        t = rx.sub(b, t)
    # "the centre hole and the holes around it", "the centre and its neighbours": "it" is the first item.
    t = re.sub(r"^(\s*.+?)\s+(and|plus|as well as)\s+(?:the\s+)?(?:(?:four|4|two|2)\s+)?(?:holes?\s+|ones\s+)?"
               r"(around|next to|adjacent to|surrounding|bordering|touching|beside|neighbou?ring)\s+(?:it|that one|that hole|this one)\b",
               r"\1 \2 the holes \3 \1", t)
    t = re.sub(r"^(\s*.+?)\s+(and|plus|as well as)\s+its\s+(?:(?:four|4|two|2)\s+)?(?:neighbou?rs|adjacent holes|neighbou?ring holes)\b",
               r"\1 \2 the holes adjacent to \1", t)
    # "the diagonal from A to B and the one from C to D": "the one" is another of the noun before it.
    return re.sub(r"\b(diagonal|row|column|corner|half|edge)\b(.*?)\b(and|,)\s*the (other )?one\b", r"\1\2\3 the \4\1", t)


