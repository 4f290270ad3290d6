"""English paraphrases read before both of the rules router's readers (the grammar and the patterns).

Each rule is a general construct of English mapped onto the one form the readers know, not a
phrasing of one command: a verb's synonyms, politeness and hedges, adverbs of direction, possessives,
predicative relative clauses, spatial prepositions of the robot's view, fronted partitives and
counts. :func:`canonical` applies them in order and says what it rewrote (the router puts that in
``reasoning``). Nothing here resolves a reference or decides an ambiguity: it only rewords.

=====================================  ===================================================================
said                                   read as
=====================================  ===================================================================
pack / stow / load / pop / plop /      put (a placement verb: "pack A and B in the tray")
stick / gather / relocate / pile
"would you mind placing", "pls",       the bare imperative ("placing" -> place); hedges dropped
"just", "or so", "about", "exactly"
"leftwards", "rightwards"              left, right ("towards the left", "to the left hand side" stay)
"X by pushing it" / "move X ... by     push X ... (the means names the primitive)
pushing it"
"press down on X", "press on X"        press X
"the bowl that's red", "the cube       the red bowl, the smaller cube (a predicate adjective after the
that is smaller", "which is big"       noun is the same filter before it)
"whichever cubes are left of X"        the cubes left of X
"the board's top left hole", "the      the top left hole of the board (a possessive is an of-phrase);
green cube's bigger"                   "'s" before an adjective is "is"
"tinier", "less big", "less small"     smaller, smaller, bigger
"N cm behind Y" / "N cm in front of Y" N cm above Y / N cm below Y (behind = farther from the robot =
                                       image up, DESIGN.md)
"the middle of the left side of the    the left edge of the table (the middle of an edge, a named
table", "the top middle of the table"  location)
"of the two orange cubes, VERB the     VERB the small orange cube (a fronted partitive restricts the
small one ..."                         noun phrase it names)
"twice: push X ..."                    push X ... twice (a fronted count)
"line up A, B and C in a row, with B   put B between A and C (the middle one of three named: the others
in the middle"                         keep their places)
"once they're both in", "when you're     then (a clause boundary); "A before you B": A, then B
done with them", "after it, B"
"start with X: into Y", "X follows it   put X into Y
into Y"
"stack C on B after putting B on A"    put B on A; then stack C on B (the order done, not said)
"the bowl should get A first and B     put A in the bowl; then put B in the bowl
second", "the plate gets A"
"gather A and B, place them in Y"      pick A and B, place them in Y (without a later placement, gather = put)
"A > B > C" (no comparison around)     A; then B; then C
"(any order)", "in that order"         dropped (steps run in the order said)
"both of them, A and B, go in Y"       A and B go in Y
"X: tray"                              put X in the tray
"stack the yellow cube on top"         ... onto it (the object just placed)
mug, banana, L-shaped block, ...       the mesh objects' nouns (``lexicon.NOUNS``)
=====================================  ===================================================================
"""

from __future__ import annotations

import re

_ADJ = (r"(?:red|green|blue|yellow|orange|purple|pink|white|black|gray|grey|brown|cyan|violet|magenta|big|bigger|biggest|"
        r"large|larger|largest|small|smaller|smallest|little|tiny|tall|taller|short|shorter|long|longer|wide|thin)")
_NOUN = r"(?:cube|block|box|bowl|plate|tray|button|ball|cylinder|can|peg|pen|dish|rod|object|thing|one|mug|bottle)"

#: Where a verb stands (a clause's start): "stick it in the hole" is a verb, "the stick" a noun.
_VERB_AT = r"(^|[,;.:!?]\s*|\b(?:and|then|please|you|to|first|next|now|also|finally|lastly|just)\s+)"

#: (pattern, replacement), applied in order to the lower-cased command.
RULES: list[tuple[str, str]] = [
    # politeness, hedges
    (r"\b(?:pls|plz|please)\b", " "),
    (r"\b(?:just|simply)\s+(?=(?:once|twice|a single|one|press|put|place|push|move)\b)", ""),
    (r",?\s*\bor so\b", ""), (r"\b(by )?(?:about|around|roughly|approximately|exactly|some)\s+(?=\d|one\b|two\b|three\b|four\b|"
                              r"five\b|six\b|seven\b|eight\b|nine\b|ten\b|twenty\b|fifteen\b)", r"\1"),
    (r"\b(?:one press|one push|once) each\b", "once"), (r"\bexactly once\b", "once"), (r"\bevery single\b", "every"),
    # pronouns
    (r"\b(them|they|those|these) all\b", r"\1"), (r"\ball of (them|those|these)\b", r"\1"),
    # verbs
    # "gather / collect A and B, (and) place them in Y": picked first, placed by the next clause
    (_VERB_AT + r"(?:gather|collect)\b(?=[^,.;]*?,\s*(?:and\s+)?(?:then\s+)?(?:put|place|drop|set|move)\b)", r"\1pick"),
    (_VERB_AT + r"(?:pack|stow|load|pop|plop|stick|relocate|gather|pile)\b(?! up\b)", r"\1put"),
    (r"\bpress (?:down )?on\b|\bpress down\b(?= the\b)", "press"),
    (r"\bmove (.+?) over to\b", r"move \1 to"),
    # directions
    (r"\bleftwards?\b", "left"), (r"\brightwards?\b", "right"),
    (r"^(\s*)(?:move|shift|get) (.+?) by pushing (?:it|them)\b", r"\1push \2"),
    (r"\b(push|slide|shove|nudge|move) (.+?) by pushing (?:it|them)\b", r"push \2"),
    # possessives and predicates
    (r"\b(the [\w ]*?)(board|grid|pegboard)'s ((?:[\w-]+ ){0,3}?(?:hole|holes|row|column|corner|corners|centre|center|middle)\b)",
     r"the \3 of \1\2"),
    (rf"\b(cube|block|box|bowl|plate|one|button|ball)'s (?={_ADJ}\b|not\b)", r"\1 is "),
    (rf"\bthe ({_NOUN}) (?:that's|that is|which is|which's) ({_ADJ})(?=\s*(?:$|[,.;!?]|\b(?:into|onto|in|on|inside|to|and|then)\b))",
     r"the \2 \1"),
    (rf"\bthe ({_ADJ}(?: {_ADJ})?) ({_NOUN}) (?:that's|that is|which is) ({_ADJ})(?=\s*(?:$|[,.;!?]|\b(?:into|onto|in|on|inside|to|"
     r"and|then)\b))", r"the \3 \1 \2"),
    (r"\bwhichever (?!(?:row|column|col|line)s?\b)(\w+) (?:are|is)\s+", r"the \1 "),
    (r"\btinier\b", "smaller"), (r"\btiniest\b", "smallest"), (r"\bless big\b", "smaller"), (r"\bless small\b", "bigger"),
    # the robot's view: behind = farther (image up), in front of = nearer (image down)
    (r"(\d(?:\.\d+)? ?(?:cm|mm|m|centimetres?|centimeters?|millimetres?|millimeters?)) behind\b", r"\1 above"),
    (r"(\d(?:\.\d+)? ?(?:cm|mm|m|centimetres?|centimeters?|millimetres?|millimeters?)) in front of\b", r"\1 below"),
    # "on the right of X, 10 cm away (from its centre)": 10 cm right of X
    (r"\bon the (left|right) (?:side )?of (the [\w ]+?),? (\d+(?:\.\d+)? ?(?:cm|mm|m)) away(?: from (?:its|the) cent(?:re|er))?",
     r"\3 \1 of \2"),
    # "A 6 cm left and B 6 cm right of C (so the three make a line)": both offsets from C
    (r"\b(put|place|set|move) (.+?) (\d+(?:\.\d+)? ?(?:cm|mm|m)) (?:to the )?(left|right|above|below) and (.+?) "
     r"(\d+(?:\.\d+)? ?(?:cm|mm|m)) (?:to the )?(left|right|above|below) of (the [\w ]+?)(?=\s*(?:$|[,.;]|\bso\b))",
     r"\1 \2 \3 \4 of \8; \1 \5 \6 \7 of \8"),
    (r",?\s*\bso (?:that )?(?:the three|they|all three|the 3)(?: of them)? (?:make|form|are in|lie on|stand in) an? [\w ]*?line\b", ""),
    # the middle of an edge of the table
    (r"\bthe (?:middle|centre|center) of the (left|right|top|bottom|far|near|upper|lower)(?: hand)? (?:side|edge)"
     r"(?= of the (?:table|workspace)\b)", r"the \1 edge"),
    (r"\bthe (left|right|top|bottom|upper|lower)[- ](?:middle|centre|center)(?= of the (?:table|workspace)\b)", r"the \1 edge"),
    # sequencing: "once they're both in", "when you're done with them", "after it, ...", "A before you B"
    (r",?\s*(?:\band\s+)?\b(?:once|when|after|as soon as) (?:that's|that is|it's|it is|they're|they are|you're|you are|both are|"
     r"they've|they have|it has|that has|you've|you have|everything is|all are|that)(?: both| all)? (?:been )?(?:done|there|in|"
     r"finished|complete|completed|placed|in place|arrived|moved|in there)(?: with (?:it|them|that|this))?\b,?", "; then "),
    (r",\s*(?:and\s+)?(?:right\s+)?after (?:it|that|this)\b,?", "; then "),
    (r"\s+\bbefore (?:you |we )?(?=(?:put|place|press|push|move|go|return|take|pick|drop|set|stack|fill)\b)", "; then "),
    (r"^(?:start|begin) with (the [^:,]+?)\s*:\s*(?=(?:in|into|on|onto)\b)", r"put \1 "),
    (r"\b(the [\w ]+?) (?:follows|joins|accompanies) (?:it|them)\s+(?=(?:in|into|on|onto)\b)", r"put \1 "),
    # asides that add nothing: "(any order)", "in that order" (steps run in the order said)
    (r"\(?\s*\b(?:in )?(?:any|that|this|either) order\b\s*\)?", " "),
    # "both of them, A and B, go in Y": the apposition names them
    (r"^(?:both of them|the two of them|both|all of them|these two|those two),\s*(.+?),\s*(?=(?:go|goes|should|must|into|in|on|onto)\b)",
     r"\1 "),
    # "stack the yellow cube on top" after a placement: on top of it (the object just put down)
    (r"\b(stack|put|place|set|drop) (the [\w ]+?) on top(?=\s*(?:[.;,!]|$))", r"\1 \2 onto it"),
    # "X: tray" (a fronted topic and a bare destination)
    (r"(^|[.;]\s*)([^:.;]+?):\s*(?:the\s+)?((?:\w+\s+)?(?:tray|bowl|plate|bin|basket|dish|container))\s*(?=[.;]|$)",
     r"\1put \2 in the \3"),
    # "put a peg there", "the cube goes in there": in it (the place just spoken of)
    (r"\b(put|place|drop|insert|stick|set) ([\w ]+?) (?:in |into )?there(?=\s*(?:[,.;!?]|$))", r"\1 \2 in it"),
    (r"\b(goes|go|should go) (?:in |into )?there(?=\s*(?:[,.;!?]|$))", r"\1 in it"),
    # "start with X; after that, Y": X, then Y
    (r"^(?:start|begin) with (?=the\b)", ""),
    # "next the green cube, same bowl": into the same bowl
    (r"\b(the [\w ]+?), (?:the )?same (bowl|plate|tray|dish|bin|basket|box|container)\b", r"put \1 in the same \2"),
    # telegraphic pegs: "peg into top left hole" (pegs are a supply: any one)
    (r"(^|[.;,]\s*|\b(?:put|insert|place|stick|drop)\s+)((?:[a-z]+ )?)peg (?=(?:into|in|onto|on)\b)",
     lambda m: m.group(1) + ("" if m.group(2).strip() in ("a", "the", "one", "that", "this", "each", "every", "another", "any")
                             else "a ") + m.group(2) + "peg "),  # type: ignore[list-item]
    # a wish for a state of holes: "both diagonals need pegs", "the holes ... should all get a peg",
    # "make sure each corner hole has a peg" -> fill them; "both diagonals: fill them"
    (r"^(?:make sure (?:that )?)?((?:the|both|all|each|every)\b[^:;.]*?\bholes?\b[^:;.]*?|(?:both|all|the) [\w ]*?"
     r"(?:diagonals?|rows?|columns?|corners?))\s+(?:should (?:all )?|must (?:all )?|all )?(?:need|needs|get|gets|have|has|receive)"
     r" (?:a )?pegs?(?=\s*(?:[.;,!?]|$))", r"fill \1"),
    (r"^([^:;.]+?):\s*(fill|peg) (?:it|them)\b", r"\2 \1"),
    # gapping: "put A in B, and C too" -> put A in B; put C in B
    (r"\b(put|place|move|drop|set) (.+?) (in|into|on|onto|inside) (the [\w ]+?),? and (the [\w ]+?) (?:too|as well|also)\b",
     r"\1 \2 \3 \4; \1 \5 \3 \4"),
    # filters said after the noun, and vacuous places
    (rf"\bthe ((?:{_ADJ} )*{_NOUN}) (?:that's |that is |which is )?(?:the )?(?:furthest|farthest|most) (?:to the )?"
     r"(left|right|top|bottom)\b(?: (?:in|of) the (?:picture|image|table|scene))?", r"the \2most \1"),
    (r"\b(?:nearest|closest) (?:to )?the (left|right|top|bottom) (?:edge|side|border|end)(?: of the (?:table|picture|image|workspace))?",
     r"\1most"),
    (rf"\b({_NOUN}) (?:that's|that is|which is) (second|third|fourth|2nd|3rd|4th) from the (left|right|top|bottom)"
     r"(?: of the (?:picture|image|table))?", r"\1 \2 from the \3"),
    (r"\bnext[- ]to[- ](?:the[- ])?(lowest|bottom|bottommost)\b", "second from the bottom"),
    (r"(?:\btowards?|(?<=cm |mm | m )to) the (bottom|top)(?: of the (?:picture|image|table))?\b"
     r"(?![\s-]*(?:left|right|row|column|edge|corner|hole|middle|half|of)\b)",
     lambda m: "down" if m.group(1) == "bottom" else "up"),  # type: ignore[list-item]
    (rf"\b((?:every|each|all(?: the)?|the|both) (?:{_ADJ} )*{_NOUN}s?) (?:on|from|in) the (?:table|desk|counter|workspace|scene|picture|image)"
     r"(?! (?:corner|edge|centre|middle|side))\b", r"\1"),
    (rf"\b((?:every|each|all(?: the)?|the|both) (?:{_ADJ} )*{_NOUN}s?) (?:you (?:can )?see|in view|around(?=\s*(?:[,.;!?]|$))|here)\b", r"\1"),
    # locating, then acting: "find X and put it in Y" -> put X in Y
    (r"^(?:find|locate|look for|spot|identify|take|grab) (.+?),? (?:and|then) (put|place|move|push|press|drop|slide|set) (?:it|them)\b",
     r"\2 \1"),
    # "plug the top left hole with a peg" -> put a peg in the top left hole
    (r"\b(?:plug|stop|block|cap) (the .+? holes?) with ((?:a|an|one|the) [\w ]*?peg)\b", r"put \2 in \1"),
    # a fronted topic with a verbless destination: "every cube left of the button: into the bowl"
    (r"^([^:;.]+?):\s*(?=(?:in|into|on|onto|inside)\b)", r"put \1 "),
    # fronted partitive and count
    (rf"^\s*of the (?:two|three|four|\d+) ((?:{_ADJ} )*)({_NOUN})s,\s*(\w+) the ({_ADJ}) one\b", r"\3 the \4 \1\2"),
    (r"^\s*(twice|three times|four times|once)\s*:\s*(push|press|slide|shove|nudge|hit|tap)\b([^.;]*)", r"\2\3 \1"),
    # mesh objects
    (r"\bl[- ]?shaped (block|brick|piece|object)\b|\bl[- ](block|brick)\b", "lblock"),
]
_COMPILED = [(re.compile(a), b) for a, b in RULES]


def canonical(text: str) -> tuple[str, list[str]]:
    """``text`` with the paraphrases above reworded, and a note when anything changed."""
    t = " ".join(text.lower().split())
    t = re.sub(r"[’‘`]", "'", t)
    t = re.sub(r"\bwould you mind (placing|putting|moving|pressing|pushing|taking|dropping|setting|stacking|filling|"
               r"inserting|sliding|going|returning)\b", lambda m: _BARE[m.group(1)], t)
    for pat, rep in _COMPILED:
        t = pat.sub(rep, t)
    t = _middle_of_three(t)
    t = _after_doing(t)
    t = _receives(t)
    if re.search(r" > ", t) and not re.search(r"\b(?:if|when|unless|whether|bigger|smaller|larger|size)\b", t):
        t = re.sub(r"\s*>\s*", "; then ", t)  # "press red button > green cube in bowl > home": a sequence
    t = " ".join(t.split())
    notes = [f"paraphrase read as {t!r}"] if t != " ".join(text.lower().split()) else []
    return t, notes


_BARE = {"placing": "place", "putting": "put", "moving": "move", "pressing": "press", "pushing": "push",
         "taking": "take", "dropping": "drop", "setting": "set", "stacking": "stack", "filling": "fill",
         "inserting": "insert", "sliding": "slide", "going": "go", "returning": "return"}


_THREE = re.compile(r"^(?P<verb>line up|arrange|put|place|set|lay out|set out)\s+(?P<a>.+?),\s*(?P<b>.+?),?\s+and\s+(?P<c>.+?)"
                    r"(?:\s+in an? (?:row|line|straight line))?,?\s+(?:with|so that|having)\s+(?P<x>.+?)\s+(?:is\s+)?"
                    r"(?:in the middle|in the centre|between the other two|between them)$")


def _middle_of_three(t: str) -> str:
    """"line up A, B and C (in a row), with B in the middle": B goes between the other two (which stay)."""
    m = _THREE.match(t.rstrip(" .!"))
    if not m:
        return t
    names = [m.group(k).strip() for k in "abc"]
    x = m.group("x").strip()
    if names.count(x) != 1:
        return t
    others = [n for n in names if n != x]
    return f"put {x} between {others[0]} and {others[1]}"


_GERUNDS = {"putting": "put", "placing": "place", "pressing": "press", "pushing": "push", "moving": "move",
            "stacking": "stack", "setting": "set", "dropping": "drop", "sliding": "slide", "going": "go",
            "filling": "fill", "taking": "take", "picking": "pick"}
_AFTER = re.compile(r"^(?P<a>.+?)\s+after\s+(?P<g>" + "|".join(_GERUNDS) + r")\s+(?P<b>.+?)\s*[.!]?$")


def _after_doing(t: str) -> str:
    """"stack C on B after putting B on A": B on A first, then C on B (the order done, not the order said)."""
    m = _AFTER.match(t)
    if not m or re.search(r"\b(?:if|when|unless|then|;)\b", m.group("a")):
        return t
    return f"{_GERUNDS[m.group('g')]} {m.group('b')}; then {m.group('a')}"


_RECEIVES = re.compile(r"^(?P<t>(?:the )?[\w ]+?) (?:should get|gets|should receive|receives|should take) (?P<objs>.+?)\s*[.!]?$")
_SEGMENTS = re.compile(r"(\s*(?:;|\.(?!\d)|,?\s*\band then\b|,?\s*\bthen\b)\s*)")


def _receives(text: str) -> str:
    """"the pink bowl should get the yellow cube first and the green cube second": each into the pink bowl,
    in the order said (in each sentence or clause)."""
    return "".join(_receives_one(seg) for seg in _SEGMENTS.split(text))


def _receives_one(t: str) -> str:
    m = _RECEIVES.match(t)
    if not m:
        return t
    parts = [re.sub(r"\s+(?:first|second|third|next|last|after that)$", "", p.strip())
             for p in re.split(r",\s*(?:and\s+)?(?:then\s+)?|\s+and\s+(?:then\s+)?", m.group("objs"))]
    if not all(p.startswith(("the ", "a ", "an ")) for p in parts):
        return t
    target = m.group("t") if m.group("t").startswith(("the ", "each ", "every ", "all ", "both ")) else "the " + m.group("t")
    return "; then ".join(f"put {p} in {target}" for p in parts)
