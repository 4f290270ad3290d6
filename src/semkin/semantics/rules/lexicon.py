"""The words the rules router knows. This is the documented lexicon; anything else is refused.

Shape nouns map to the shapes perception reports (``Mark.shape``):

========================  =========================================================
shape                     nouns
========================  =========================================================
rod                       rod, stylus, pen, pencil, marker, screwdriver, stick, bar, wand, chopstick, baton
object (a mesh)           mug, banana, L-shaped block ("lblock"), screwdriver and bottle (also rod / cylinder)
box                       cube, block, brick, box (a box something goes *into* is a tray first)
cylinder                  cylinder, can, tin, bottle, jar, tube, puck, canister ("cylinder" also names a peg,
                          a small cylinder: where no cylinder fits, and when ranking: "the smallest white cylinder")
sphere                    ball, sphere, marble, orb
plate                     plate, board, pad, mat, coaster, tile, sheet, platform
board (pegboard)          pegboard, board (a "board" is a plate where a plate fits, a pegboard where holes do)
bowl                      bowl, basin, dish, cup
tray                      tray, bin, dustpan, container, basket, crate, box (when something goes into it)
button                    button, switch, buzzer, key
peg                       peg, pin, dowel
hole                      hole, socket
any                       object, thing, item, one, toy, piece
========================  =========================================================

Numbers are read as people count: "row 1" / "column 1" is the first (index 0), "row five" the
fifth; a command that names a row or column 0 counts from 0 throughout (the router notes which
reading it took). "The green one" is a pro-noun, not a count; "the two cubes" are two particular
ones (more than two fit: clarify), "two cubes" any two. Surface forms the router also reads
(``rules/router.py``'s ``_SURFACE``): knob / btn = button, disc = plate, "start by pressing" =
press, "once that's done" = then, "N times" / "2x" / "double-press", "again" / "once more" /
"repeat that" (presses and pushes only), "that are left of", "furthest right" = rightmost,
"I'd like X in Y" / "X goes in Y" / "X -> Y" = put X in Y.

Typos: a word that is neither in this lexicon nor ordinary English (``PLAIN_WORDS``) and lies within
one edit (``rapidfuzz`` OSA distance: insert, delete, substitute, swap) of exactly one lexicon word
of four or more letters with the same first letter is read as that word; where several fit, the one
a slip of the finger explains (a letter dropped, added or swapped, a neighbouring key: "gren" is green,
not grey; "buton" is button, not baton) is taken, and a tie still stays unknown. A three-letter word is
corrected only to a colour by a swap ("rde": red). Every correction lands in the reasoning.

Size words compare extents: big/large (volume), small/little/tiny, tall/short (height; for rods
"short"/"long" is the length), long, wide/thick, thin/narrow. Position words follow DESIGN.md's
image conventions: left = +y, right = -y, top/upper/far = +x, bottom/lower/near = -x.
"""

from __future__ import annotations

import re

from semkin.core.palette import PALETTE

ANY = ("box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "board", "object")

NOUNS: dict[str, tuple[str, ...]] = {
    **dict.fromkeys(["rod", "stylus", "pen", "pencil", "marker", "stick", "bar", "wand", "chopstick",
                     "baton"], ("rod",)),
    # The mesh objects: perception calls an irregular object "object"; a screwdriver may also look like a rod.
    "screwdriver": ("rod", "object"), **dict.fromkeys(["mug", "banana", "lblock"], ("object",)),
    **dict.fromkeys(["cube", "block", "brick"], ("box",)),
    "box": ("box", "tray"),
    # A peg is a small cylinder: "the cylinder" may be one that perception calls a peg (not so a can).
    "cylinder": ("cylinder", "peg"),
    **dict.fromkeys(["can", "tin", "jar", "tube", "puck", "canister"], ("cylinder",)),
    "bottle": ("cylinder", "object"),
    **dict.fromkeys(["ball", "sphere", "marble", "orb"], ("sphere",)),
    **dict.fromkeys(["plate", "pad", "mat", "coaster", "tile", "sheet", "platform"], ("plate",)),
    "board": ("plate", "board"),
    "pegboard": ("board",),
    **dict.fromkeys(["bowl", "basin", "dish", "cup"], ("bowl",)),
    **dict.fromkeys(["tray", "bin", "dustpan", "basket", "crate"], ("tray",)),
    "container": ("tray", "bowl"),
    **dict.fromkeys(["button", "switch", "buzzer", "key"], ("button",)),
    **dict.fromkeys(["peg", "pin", "dowel"], ("peg",)),
    **dict.fromkeys(["hole", "socket"], ("hole",)),
    **dict.fromkeys(["object", "thing", "item", "one", "toy", "piece"], ANY),
}
#: Nouns whose shape depends on the preposition: "into the box" means a tray first.
INTO_SHAPES: dict[str, tuple[str, ...]] = {"box": ("tray", "box"), "board": ("plate", "board")}
ONTO_SHAPES: dict[str, tuple[str, ...]] = {"box": ("box", "tray")}

COLORS: dict[str, str] = {**{c: c for c in PALETTE}, "grey": "gray", "violet": "purple", "magenta": "pink",
                          "silver": "gray", "golden": "yellow", "gold": "yellow", "turquoise": "cyan"}

#: word -> (metric, sign): +1 wants the largest value.
SIZE_WORDS: dict[str, tuple[str, int]] = {
    **dict.fromkeys(["biggest", "largest", "big", "large", "bigger", "larger", "huge", "giant"], ("volume", 1)),
    **dict.fromkeys(["smallest", "small", "smaller", "little", "tiny", "tiniest", "littlest"], ("volume", -1)),
    **dict.fromkeys(["tallest", "tall", "taller", "highest"], ("height", 1)),
    **dict.fromkeys(["shortest", "short", "shorter"], ("short", -1)),
    **dict.fromkeys(["longest", "long", "longer"], ("length", 1)),
    **dict.fromkeys(["widest", "wide", "wider", "thickest", "thick", "thicker", "fattest", "fat"], ("width", 1)),
    **dict.fromkeys(["thinnest", "thin", "thinner", "narrowest", "narrow", "slimmest", "slim"], ("width", -1)),
}

#: word -> (axis, sign); axis "x"/"y" are world axes, "dist" the distance from the robot base.
POSITION_WORDS: dict[str, tuple[str, int]] = {
    **dict.fromkeys(["leftmost", "left"], ("y", 1)),
    **dict.fromkeys(["rightmost", "right"], ("y", -1)),
    **dict.fromkeys(["topmost", "top", "uppermost", "upper"], ("x", 1)),
    **dict.fromkeys(["bottommost", "bottom", "lowermost", "lower"], ("x", -1)),
    **dict.fromkeys(["farthest", "furthest", "far"], ("dist", 1)),
    **dict.fromkeys(["nearest", "closest", "near"], ("dist", -1)),
}
SIDES: dict[str, tuple[str, int]] = {"left": ("y", 1), "right": ("y", -1), "top": ("x", 1), "bottom": ("x", -1)}

ORDINALS: dict[str, int] = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
                            "eighth": 8, "ninth": 9, "tenth": 10, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5,
                            "6th": 6, "7th": 7, "8th": 8, "9th": 9, "10th": 10, "last": -1}
NUMBERS: dict[str, int] = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                           "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "a couple of": 2, "a pair of": 2}

DETERMINERS = {"the", "a", "an", "this", "that", "these", "those", "my", "your", "some"}
FILLERS = {"of", "colored", "coloured", "up", "down", "please", "object's", "again", "same"}  # "the same bowl": that bowl

#: Verb classes. "push" is a press for a button, a push for anything given a direction.
# Verbs come from the primitive library: each primitive's ``ROUTER`` hook lists its verb words by
# verb class (``semkin.library.RouterHook``); see ``semkin.semantics.rules.router.verb_table``.

DIRECTION_WORDS: dict[str, str] = {
    "left": "left", "right": "right", "forward": "forward", "forwards": "forward", "ahead": "forward", "away": "forward",
    "up": "forward", "upward": "forward", "upwards": "forward", "back": "back", "backward": "back",
    "backwards": "back", "down": "back", "downward": "back", "downwards": "back",
}

# --- typos -------------------------------------------------------------------------------------------
#: Words the router reads that a typo may be corrected to (besides the nouns, colours, size, position,
#: ordinal, number and direction words above and the primitives' verbs).
CONTENT_WORDS = {
    "the", "and", "then", "into", "onto", "with", "from", "first", "after", "before", "finally", "afterwards",
    "row", "rows", "column", "columns", "corner", "corners", "diagonal", "diagonals", "hole", "holes", "border", "edge",
    "edges", "half", "centre", "center", "middle", "clockwise", "counterclockwise", "anticlockwise", "adjacent",
    "neighbour", "neighbours", "neighbor", "neighbors", "remaining", "empty", "filled", "every", "each", "other",
    "second", "pegboard", "board", "home", "position", "button", "buttons", "times", "twice", "again", "centimetres",
    "centimeters", "millimetres", "millimeters", "please", "inner", "outer", "perimeter", "bottom", "right", "left",
    "top", "opposite", "o'clock", "clock", "between", "circle", "ring", "square", "round", "another",
    "already", "there", "pegged", "taken", "occupied", "circular", "colour", "coloured",
}
#: Ordinary English one edit from a lexicon word: never "corrected" ("when" is not "then", "forth"
#: not "fourth", "lies" not "lids").
PLAIN_WORDS = {
    "color", "colored", "when", "than", "that", "this", "them", "they", "there", "here", "where", "what", "which", "with", "will", "have",
    "has", "must", "need", "needs", "also", "just", "only", "some", "same", "sure", "make", "goes", "sits", "lies",
    "rest", "very", "well", "much", "more", "most", "less", "over", "under", "back", "then", "once", "onto", "into",
    "forth", "plus", "cross", "onwards", "spot", "spots", "bin", "pin", "pen", "pens", "pins", "bins", "tin", "tins", "can", "cans", "cap", "cup",
    "cups", "peg", "pegs", "leg", "beg", "ball", "bell", "tall", "call", "wall", "fall", "all", "row", "now", "how",
    "low", "lower", "power", "tower", "towers", "bowl", "bowls", "howl", "cube", "tube", "tubes", "cubes", "pad", "pads",
    "bad", "lid", "hold", "holds", "hole", "holes", "whole", "role", "pole", "side", "sides", "wide", "hide", "ride",
    "tide", "rod", "rods", "god", "nod", "red", "bed", "led", "fed", "wed", "ted", "tray", "trays", "grey", "gray",
    "pink", "link", "sink", "think", "drink", "blue", "glue", "true", "clue", "due", "green", "greed", "greet",
    "white", "write", "while", "whine", "black", "block", "blocks", "clock", "clocks", "lock", "rock", "sock",
    "plate", "place", "plane", "slate", "late", "date", "gate", "rate", "state", "left", "lift", "loft", "lefts",
    "right", "light", "might", "night", "sight", "tight", "fight", "bright", "top", "tip", "tap", "stop", "shop", "hop",
    "mop", "pop", "cop", "bottom", "middle", "riddle", "fiddle", "edge", "hedge", "ledge", "wedge", "ounce",
    "press", "dress", "mess", "guess", "push", "rush", "bush", "gush", "hush", "mush", "put", "but", "cut",
    "nut", "hut", "gut", "set", "get", "let", "bet", "met", "net", "pet", "wet", "yet", "jet", "take", "bake",
    "cake", "fake", "lake", "rake", "wake", "sake", "move", "love", "dove", "cove", "mode", "code", "made",
    "each", "beach", "reach", "teach", "peach", "other", "mother", "bother", "either", "neither", "none", "one",
    "ones", "bone", "cone", "done", "gone", "tone", "zone", "lone", "two", "too", "tho", "ten", "tan", "pan", "man",
    "fan", "ban", "ran", "van", "six", "fix", "mix", "sox", "box", "fox", "pox", "boxes", "foxes", "ring", "king",
    "wing", "sing", "thing", "things", "bring", "string", "round", "sound", "found", "bound", "pound", "wound",
    "ground", "around", "held", "help", "yellow", "fellow", "mellow", "hello", "orange", "range", "arrange",
    "purple", "brown", "crown", "drown", "frown", "town", "down", "gown", "stack", "stick", "stuck", "slack", "track",
    "shift", "shifts", "nudge", "judge", "budge", "drop", "drops", "crop", "prop", "grab", "grub", "crab", "drab",
    "fill", "fills", "full", "pull", "bull", "hill", "kill", "mill", "pill", "till", "bill", "gill", "sill",
    "tile", "tiles", "mile", "pile", "file", "mat", "bat", "cat", "fat", "hat", "pat", "rat", "sat", "vat",
    "dish", "fish", "wish", "disk", "disc", "risk", "key", "keys", "hey", "obey", "bar", "car", "far", "jar",
    "tar", "war", "star", "are", "ate", "act", "art", "its", "it's", "his", "him", "her", "hers", "our", "out", "own",
    "off", "of", "on", "in", "at", "to", "by", "up", "us", "we", "me", "my", "an", "as", "is", "be", "do", "go", "no",
    "so", "or", "if", "else", "unless", "still", "inside", "outside", "beside", "besides", "near", "next", "nearer",
    "closer", "close", "lose", "nose", "rose", "hose", "pose", "those", "these", "whose", "upon", "along", "across",
    "above", "below", "behind", "front", "first", "third", "fourth", "fifth", "last", "least", "past", "fast", "cast",
    "vast", "east", "west", "best", "test", "nest", "vest", "jest", "pest", "zest", "small", "smell", "stall",
    "shall", "large", "barge", "charge", "big", "bag", "bog", "bug", "dig", "fig", "gig", "jig", "pig", "rig",
    "wig", "tiny", "ton", "from", "form", "farm", "firm", "again", "gain", "main", "rain", "pain",
    "gap", "gaps", "map", "nap", "lap", "sap", "yap", "zap", "hit", "hot", "kit", "lit",
    "pit", "sit", "wit", "bit", "fit", "nit", "taken", "given", "size", "sized", "hand", "hands", "band", "land",
    "sand", "want", "went", "wont", "won't", "don't", "isn't", "aren't", "doesn't", "thin", "rows",
    "owns", "lows", "grid", "grip", "line", "lines", "mine", "fine", "nine", "pine", "wine", "cell", "cells", "sell",
    "tell", "dell", "fell", "shell", "spell", "bigger", "higher", "longer", "wider", "cider", "rider",
    "molds", "folds", "sold", "told", "cold", "gold", "bold", "old", "mold", "fold", "pegged",
    "legged", "begged", "tagged", "filled", "killed", "billed", "willed", "rolled", "dolled", "empty", "emptiest",
    "free", "tree", "three", "were", "hire", "fire", "wire", "tire", "sire", "dire",
    "sort", "sorts", "sorted", "sorting", "port", "part", "parts", "path", "bath", "both", "moth", "piles", "lined", "liner", "twice", "price", "slice", "nice", "mice", "dice", "rice",
    "stand", "stands", "handle", "match", "matches", "watch", "batch", "catch", "latch", "patch",
    "pair", "pairs", "hair", "fair", "chair", "stair", "gather", "rather", "father", "leather", "lather",
    "time", "tim", "dime", "lime", "open", "fame", "came", "name",
}


def correct_typos(text: str, vocabulary: set[str]) -> tuple[str, list[str]]:
    """Words not in ``vocabulary`` nor ordinary English (``PLAIN_WORDS``) that lie within one edit
    (insertion, deletion, substitution or a swap of neighbours) of exactly one vocabulary word of at
    least 4 letters are replaced by it ("gren" -> "green", "hoels" -> "holes", "teh" -> "the"; of
    several, a swap wins: "holse" -> "holes", not "hole"); a word two vocabulary words fit equally stays as typed (the router then names it as unknown). Returns the
    text and one note per correction."""
    from rapidfuzz.distance import OSA

    out: list[str] = []
    notes: list[str] = []
    for tok in re.split(r"(\W+)", text):
        w = tok.lower()
        if not w.isalpha() or len(w) < 3 or w in vocabulary or w in PLAIN_WORDS:
            out.append(tok)
            continue
        if len(w) == 3:
            fits = {"teh": ["the"], "hte": ["the"], "hom": ["home"], "btn": ["button"]}.get(w, [])
            # A three-letter word is corrected only to a colour by a swap of neighbours ("rde": red).
            fits = fits or [v for v in COLORS if len(v) == 3 and sorted(v) == sorted(w) and OSA.distance(w, v) == 1]
        else:
            # A typo rarely hits the first letter: "hand" is not "wand", "taken" is not a misspelt "take" either
            # (an inflection of a known word is a word).
            fits = [v for v in vocabulary if len(v) >= 4 and v[0] == w[0] and abs(len(v) - len(w)) <= 1
                    and OSA.distance(w, v) <= 1 and not _inflection(w, v)]
        if len(fits) > 1:
            # Several words one edit away: a swap of neighbours keeps every letter typed ("holse": "holes",
            # not "hole", a letter dropped); else a slip of the finger (a letter dropped, doubled or swapped,
            # or a neighbouring key) beats a substitution of a far key ("gren": green, not grey; "buton":
            # button, not baton).
            fits = [v for v in fits if sorted(v) == sorted(w)] or [v for v in fits if _slip(w, v)]
        if len(fits) == 1:
            notes.append(f"read {tok!r} as {fits[0]!r} (one edit)")
            out.append(fits[0])
        else:
            out.append(tok)
    return "".join(out), notes


#: QWERTY rows: a substitution by a neighbouring key is a slip of the finger.
_KEY_ROWS = ("qwertyuiop", "asdfghjkl", "zxcvbnm")
_KEY_AT = {c: (r, k) for r, row in enumerate(_KEY_ROWS) for k, c in enumerate(row)}


def _slip(w: str, v: str) -> bool:
    """Whether typed ``w`` is ``v`` with a letter dropped, added or swapped, or a neighbouring key hit."""
    if len(w) != len(v) or sorted(w) == sorted(v):
        return True
    a, b = next((x, y) for x, y in zip(w, v, strict=True) if x != y)
    (ra, ka), (rb, kb) = _KEY_AT.get(a, (9, 0)), _KEY_AT.get(b, (-9, 0))
    return abs(ra - rb) <= 1 and abs(ka - kb) <= 1


def _inflection(w: str, v: str) -> bool:
    return any(w == v + e or (v.endswith("e") and w == v[:-1] + e) for e in ("s", "n", "d", "r", "y", "es", "ed", "en", "er"))


def base_vocabulary() -> set[str]:
    """The lexicon's own words (the router adds its primitives' verbs)."""
    words = set(CONTENT_WORDS) | set(COLORS) | set(SIZE_WORDS) | set(POSITION_WORDS) | set(ORDINALS) | set(DIRECTION_WORDS)
    words |= {w for w in NUMBERS if " " not in w}
    for n in NOUNS:
        words |= {n, n + "s", n + "es"}
    return words
