"""The words the rules router knows. This is the documented lexicon; anything else is refused.

Shape nouns map to the shapes perception reports (``Mark.shape``):

========================  =========================================================
shape                     nouns
========================  =========================================================
rod                       rod, stylus, pen, pencil, marker, screwdriver, stick, bar, wand, chopstick, baton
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

Size words compare extents: big/large (volume), small/little/tiny, tall/short (height; for rods
"short"/"long" is the length), long, wide/thick, thin/narrow. Position words follow DESIGN.md's
image conventions: left = +y, right = -y, top/upper/far = +x, bottom/lower/near = -x.
"""

from __future__ import annotations

from semkin.core.palette import PALETTE

ANY = ("box", "cylinder", "sphere", "rod", "plate", "bowl", "tray", "button", "peg", "board", "object")

NOUNS: dict[str, tuple[str, ...]] = {
    **dict.fromkeys(["rod", "stylus", "pen", "pencil", "marker", "screwdriver", "stick", "bar", "wand", "chopstick",
                     "baton"], ("rod",)),
    **dict.fromkeys(["cube", "block", "brick"], ("box",)),
    "box": ("box", "tray"),
    # A peg is a small cylinder: "the cylinder" may be one that perception calls a peg (not so a can).
    "cylinder": ("cylinder", "peg"),
    **dict.fromkeys(["can", "tin", "bottle", "jar", "tube", "puck", "canister"], ("cylinder",)),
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
FILLERS = {"of", "colored", "coloured", "up", "down", "please", "object's", "again"}

#: Verb classes. "push" is a press for a button, a push for anything given a direction.
# Verbs come from the primitive library: each primitive's ``ROUTER`` hook lists its verb words by
# verb class (``semkin.library.RouterHook``); see ``semkin.semantics.rules.router.verb_table``.

DIRECTION_WORDS: dict[str, str] = {
    "left": "left", "right": "right", "forward": "forward", "forwards": "forward", "ahead": "forward", "away": "forward",
    "up": "forward", "upward": "forward", "upwards": "forward", "back": "back", "backward": "back",
    "backwards": "back", "down": "back", "downward": "back", "downwards": "back",
}
