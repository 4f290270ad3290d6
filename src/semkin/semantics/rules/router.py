"""The built-in router: deterministic rules, no model.

A command is read first by the grammar (:mod:`semkin.semantics.rules.compose`, ``grammar.lark``:
table positions, put back, towers, rows, corners, colour matching); what it does not cover
(:class:`~semkin.semantics.rules.compose.NoParse`) is read by the pattern rules below, the fallback.

A command is split into clauses (";", ".", "then", "after that", "first ... finally", commas and
"and" before a verb); each clause is one of

- home: "start from home", "go (back) home", "return to the home position", "home";
- press: press / hit / tap / push the X [twice | N times];
- push: push / slide / shove / nudge / shift / move X left | right | forward | back [by] N cm|mm|m;
- pick and place: pick / grab / take X, then put / place / drop / move / insert it on | onto | in |
  into Y (or in one clause: put X on Y; "it" refers to the last object named);
- pegboard: fill REGION [with PEGS], or put / insert PEGS in REGION; loose pegs are assigned to
  the holes (the nearest overall), the holes taken in the order asked for.

Noun phrases are resolved by :mod:`semkin.semantics.rules.refs`, pegboard regions by
:mod:`semkin.semantics.rules.pegboard`. The router keeps a symbolic copy of the scene while it
reads, so "then fill the top row" sees the pegs already used and the holes already filled.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from scipy.optimize import linear_sum_assignment

from semkin.library import Primitive, SymbolicError, SymbolicWorld, SymObject, as_library
from semkin.perception.types import PerceivedScene
from semkin.semantics.instance import Step, TaskInstance
from semkin.semantics.rules.compose import Command, Evaluator, NoParse, read
from semkin.semantics.rules.conditions import evaluate, split_conditional
from semkin.semantics.rules.lexicon import DIRECTION_WORDS, NUMBERS, base_vocabulary, correct_typos
from semkin.semantics.rules.pegboard import (
    FOUR_SIDES,
    Region,
    board_kind,
    holes_of,
    is_region,
    needs,
    number_base,
    parse_region,
    select_holes,
    without_start,
)
from semkin.semantics.rules.pegboard_forms import rewrite as pegboard_forms
from semkin.semantics.rules.refs import (
    NounPhrase,
    Refusal,
    Resolver,
    _ranked,
    describe,
    describe_all,
    parse_np,
)
from semkin.semantics.rules.synonyms import canonical
from semkin.semantics.schema import InstanceSchema, InstanceValidationError

log = logging.getLogger(__name__)

_NUMBER_WORDS = {"one": "1", "two": "2", "three": "3", "four": "4", "five": "5", "six": "6", "seven": "7", "eight": "8",
                 "nine": "9", "ten": "10", "eleven": "11", "twelve": "12", "fifteen": "15", "twenty": "20",
                 "twenty five": "25", "twenty-five": "25", "thirty": "30", "half a": "0.5"}
_GERUND = {"pressing": "press", "putting": "put", "placing": "place", "dropping": "drop", "moving": "move",
           "taking": "take", "pushing": "push", "going": "go", "returning": "return", "heading": "head",
           "filling": "fill", "inserting": "insert", "hitting": "hit", "grabbing": "grab", "picking": "pick",
           "sliding": "slide", "stacking": "stack"}
#: Surface forms read before the rewrites below: synonyms, gerunds after "start by" / "finish by",
#: discourse markers that only sequence ("once that's done"), and pegboard paraphrases.
_SURFACE: list[tuple[str, str]] = [
    (r"\bknobs?\b", "button"), (r"\bbtns?\b", "button"), (r"\bdis[ck]s?\b", "plate"),
    (r"(?:,?\s*\band\s+)?\b(?:start|begin|finish|end) (?:off )?by (pressing|putting|placing|dropping|moving|taking|pushing|going|"
     r"returning|heading|filling|inserting|hitting|grabbing|picking|sliding|stacking)\b",
     lambda m: "; " + _GERUND[m.group(1)]),  # type: ignore[list-item]
    (r"^\s*after (pressing|putting|placing|dropping|moving|taking|pushing|filling|inserting|hitting) (.+?),",
     lambda m: f"{_GERUND[m.group(1)]} {m.group(2)};"),  # type: ignore[list-item]
    (r",?\s*\b(?:once|when|after) (?:that's|that is|that has been|it's|it is|you're|you are|this is|you've|you have)"
     r"(?: been)? (?:done|there|in|finished|complete|completed|placed|in place|arrived|it)\b,?", "; then "),
    (r"^\s*(?:second|third|fourth|last|next|lastly|finally|before anything else|to finish|in the end),\s*", ""),
    (r"(?<=[.;!?])\s*(?:second|third|fourth|last|next|lastly|finally|before anything else|to finish|in the end),?\s+",
     " "),
    (r"\b(?:as well|too)(?=\s*(?:[,.;!?]|$))", ""), (r"\banother one\b", "one"),
    # A fronted topic: "The large red cube: put it in the tray", "Blue cylinder: push right 5 cm" -> the verb first.
    (r"(^|[.;!?]\s*)([^:.;!?]+?):\s*(push|press|put|place|move|drop|set|slide|shove|nudge|hit|take|stack|insert)\s+"
     r"(?:(?:it|them)\b\s*)?(?!its\b|the\b|a\b|an\b|all\b|every\b|each\b|one\b)", r"\1\3 \2 "),
    # "a peg in X, then one in Y": "one" after an indefinite is another of the same kind (not "that one").
    (r"(\b(?:a|an) (peg|cube|block|ball|pin)\b[^.;]*?(?:[.;]|\bthen\b|\bnext\b)\s*(?:then\s+)?"
     r"(?:(?:put|insert|place|drop|add|stick)\s+)?)one\b(?!\s+(?:of\b|o'clock\b))", r"\1a \2"),
    (r"\b(them|they) both\b", r"\1"), (r"\bboth of them\b", "them"),
    (r",?\s*\b(?:thanks|thank you|cheers|for me)\b\s*!?", " "),
    (r"\bright[- ]hand\b", "right"), (r"\bleft[- ]hand\b", "left"),
    # repetition
    (r"\b(one|two|three|four|five|six|seven|eight|nine|ten) (?:times|presses|pushes)\b",
     lambda m: f"{_NUMBER_WORDS[m.group(1)]} times"),  # type: ignore[list-item]
    (r"\b(\d+) ?(?:x|presses|pushes)(?=\s|[,.;!?]|$)", r"\1 times"), (r"\bone time\b", "once"),
    # "give X a press / a single press / two presses / a push (to the left)": the verb the noun names.
    (r"\bgive ((?:the|each of the|all the|every|each|both)\b[^,.;!?]*?) (?:a (?:single |quick |short )?|one )(press|push)\b",
     lambda m: f"{m.group(2)} {m.group(1)}{' once' if m.group(2) == 'press' else ''}"),  # type: ignore[list-item]
    (r"\bgive ((?:the|each of the|all the|every|each|both)\b[^,.;!?]*?) (\d+ times)", r"press \1 \2"),
    (r"\bdouble[- ]press (.+?)(?=\s*(?:[,.;!?]|$))", r"press \1 twice"),
    (r"(?<!\bdo )\b(it|them|that one)( all)? (?:again|once more|one more time|a second time)\b", r"\1\2"),
    (r"\b(?:and )?repeat (?:that|it|this)(?: once)?(?: more)?\b", "and again"),
    (r"\bin a row\b", ""),
    # relative clauses and filters
    (r"\b(?:that|which|who) (?:are|is|sit|sits|lie|lies)\s+(?=(?:to the |on the )?(?:left|right) of\b|"
     r"(?:further|farther|more) (?:left|right)\b|above\b|below\b|next to\b|closest\b|nearest\b)", ""),
    (r"\b(?:lying|sitting|resting|standing|located|placed)\s+(?=(?:to the |on the )?(?:left|right) of\b)", ""),
    (r"\bon the (left|right) side of\b", r"\1 of"), (r"\b(?:further|farther|more) (left|right) than\b", r"\1 of"),
    (r"\b(?:that is |that's |which is )?(?:the )?(?:farthest|furthest|most) (?:to the )?(left|right|top|bottom)\b"
     r"(?: (?:in|of) the (?:picture|image))?", r"\1most"),
    (r"\bsecond[- ](lowest|bottommost)\b", "second from the bottom"),
    (r"\bnext[- ]to[- ](lowest|bottommost)\b", "second from the bottom"),
    (r"\bsecond[- ](highest|topmost)\b", "second from the top"),
    # pegboards
    # A fronted start ("Starting at 9 o'clock, fill four holes ...", "Clockwise from the filled hole: fill three",
    # "Begin at the top hole and fill ...") goes after the clause it qualifies.
    (r"^\s*((?:(?:starting|beginning|going|moving|counting)\s+(?:(?:counter)?clockwise\s+)?(?:at|from|with)|"
     r"(?:counter)?clockwise\s+from)\s+[^,:;.]+?)\s*[,:]\s*(fill|put|insert|place|peg)\b([^;.]*)", r"\2\3 \1"),
    # (The start is a place on the board: never "home", never across "then" into the next clause.)
    (r"^\s*(?:begin|start)\s+(at|from|with)\s+(?!home\b)((?:(?!\bthen\b)[^,:;.])+?)\s*,?\s+and\s+(fill|put|insert|place)\b([^;.]*)",
     r"\3\4 starting \1 \2"),
    (r"^\s*(?:on|for|with|using|in) (the [\w\s-]*?(?:pegboard|board|grid|ring|circle)),\s*([^;]+?)\s*[.!]?\s*$", r" \2 of \1 "),
    (r"\b(?:the )?(column|row) (?:on|at) the (left|right|top|bottom)(?: side| edge)?\b", r"the \2 \1"),
    (r"\blowest row\b", "bottom row"), (r"\bhighest row\b", "top row"), (r"\blower edge\b", "bottom edge"),
    (r"\bupper edge\b", "top edge"), (r"\b(?:counting )?from the (top|bottom|left|right) edge\b", r"from the \1"),
    (r"\bcounting from the (top|bottom|left|right)\b", r"from the \1"),
    (r"\bpegged (one|hole)\b", r"filled \1"), (r"\boccupied (one|hole)\b", r"filled \1"),
    (r"\b(?:directly|immediately|right) (around|next to|adjacent to|beside)\b", r"\1"),
    (r"\(not diagonally\)|,? not diagonally\b", ""),
    (r"\ball four corner(s| holes)\b", r"all corner\1"), (r"\bthe four corner(s| holes)\b", r"the corner\1"),
    (r"\b(?<!the )(?<!a )peg(?= (?:the|all|every|each|both|row|column|holes?)\b)", "fill"),
    (r"\b(one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve) ?o'? ?clock\b",
     lambda m: f"{_NUMBER_WORDS[m.group(1)]} o'clock"),  # type: ignore[list-item]
    (r"\b(\d+) ?o'? ?clock\b", r"\1 o'clock"), (r"\b(\d+)\s*oclock\b", r"\1 o'clock"),
]
_REWRITES: list[tuple[str, str]] = [
    (r"[’‘`]", "'"), (r"[\"“”]", " "), (r"\bo ?'? ?clock\b", "o'clock"),
    (r"\b(?:counter|anti)[- ]?clockwise\b", "counterclockwise"), (r"\bclock-wise\b", "clockwise"),
    (r"\bcent(?:er|re)\b", "centre"), (r"\bcenter\b", "centre"), (r"\bpeg[- ]board\b", "pegboard"),
    (r"\bpush[- ]button\b", "button"), (r"\bneighbor", "neighbour"),
    (r"\b(pick|lift|scoop|grab) up\b", r"\1"), (r"\b(put|set|place|lay) (it |them )?down\b", r"\1 \2"),
    (r"\bdrop off\b", "drop"), (r"\bon top of\b", "onto"), (r"\bin to\b", "into"), (r"\binside of\b", "into"),
    (r"\bto the (left|right) of\b", r"\1 of"), (r"\bleft-?most\b", "leftmost"), (r"\bright-?most\b", "rightmost"),
    (r"\bcentimet(?:er|re)s?\b|\bcms\b", "cm"), (r"\bmillimet(?:er|re)s?\b", "mm"), (r"\bmet(?:er|re)s?\b", "m"),
    (r"(\d)\s*(cm|mm|m)\b", r"\1 \2"), (r"\b(\d+),(\d+)\b", r"\1.\2"),
    # "the one with a peg", "the hole that already has a peg": a filled hole (a relative clause, not the pegs to use).
    (r"\b(one) with (?:a |the )?peg(?: in it)?\b", r"filled \1"),
    (r"\b(one|hole) (?:(?:that|which) (?:already )?(?:has|holds|contains) (?:a |the )?peg"
     r"(?: in it)?|(?:already )?(?:holding|containing) (?:a |the )?peg)\b", r"filled \1"),
    (r"\b(please|kindly|carefully|gently|slowly|quickly)\b", " "), (r"\b(?:up|down) to\b", "to"),
]
_SEQ = re.compile(r"\s*(?:;|\.(?!\d)|!|\?|,?\s*\band then\b|,?\s*\band (?:afterwards|after that|next|finally|lastly)\b,?|,?\s*\bthen\b|,?\s*\bafter that\b|,?\s*\bafterwards\b|"
                  r",?\s*\bnext,|,?\s*\bfinally\b|,?\s*\blastly\b|,?\s*\bat the end\b,?|^\s*first\b,?|,\s*first\b,?|"
                  r"^\s*to (?:begin|start)(?: with)?\b,?|,?\s*\band finally\b)\s*")
_LEAD = re.compile(r"^(?:and|also|now|then|next|first|finally|lastly|ok|okay|robot|can you|could you|would you|"
                   r"will you|i want you to|i'd like you to|i would like you to|you should|go ahead and|try to|"
                   r"make sure to|you need to|now,)\b[\s,]*")
_HOME = re.compile(r"(?:(?:start|begin|go|return|move|come|head|get|finish|end|stay|be|drive|travel|go back|come back|"
                   r"move back|get back|head back)\s+)?(?:(?:back|out)\s+)?(?:(?:from|at|to|in|into|towards?)\s+)?"
                   r"(?:the\s+|your\s+|its\s+)?(?:home|homing|start|starting|initial|rest)"
                   r"(?:\s+(?:position|pose|configuration|state))?(?:\s+again)?|home the (?:robot|arm)|go back|return")
_DIST = re.compile(r"\s*\b(?:by|for|about|around|roughly|approximately|some|exactly)?\s*(\d+(?:\.\d+)?)\s*(cm|mm|m)\b")
_DIR = re.compile(r"\s*\b(?:to(?:wards?)?\s+)?(?:the\s+)?(left|right|forwards?|ahead|backwards?|back|upwards?|up|downwards?|"
                  r"down|away(?:\s+from\s+(?:the robot|me|you|the base))?|towards?\s+(?:the robot|me|you|the base))"
                  r"(?:\s+(?:hand side|side|direction|way))?\b")
#: Diagonal image directions: "forward left", "up and to the left", "diagonally back-right", "top-left".
_DIAG = re.compile(r"\s*\b(?:diagonally\s+)?(?:to(?:wards?)?\s+)?(?:the\s+)?(forwards?|ahead|upwards?|up|top|upper|front|"
                   r"backwards?|back|downwards?|down|bottom|lower)(?:\s*-\s*|\s+)(?:and\s+)?(?:to\s+the\s+)?(left|right)"
                   r"(?:\s+(?:diagonally|diagonal))?(?:\s+(?:hand side|side|direction|way))?\b")
_DIAG_VERTICAL = {"top": "forward", "upper": "forward", "front": "forward", "bottom": "back", "lower": "back"}
#: ``place_at`` phrases (with "put", "place", "move", ...): a corner, an edge or the centre of the
#: table or workspace, "N cm (to the) DIRECTION of Y", "between A and B".
_V = r"(?:top|upper|far|front|forwards?|bottom|lower|near|back)"
_PA_CORNER = re.compile(r"^(?P<obj>.*?)\s*\b(?:in|at|to|into|onto)\s+(?:the\s+)?(?P<v>" + _V + r")[\s-]+(?P<h>left|right)"
                        r"(?:[\s-]+hand)?\s+corner(?P<table>\s+of\s+the\s+(?:workspace|table))?$")
_PA_EDGE = re.compile(r"^(?P<obj>.*?)\s*\b(?:in|at|to|onto|on)\s+the\s+(?P<e>" + _V + r"|left|right)(?:[\s-]+hand)?\s+"
                      r"(?:edge|side|end)\s+of\s+the\s+(?:workspace|table)$")
_PA_CENTRE = re.compile(r"^(?P<obj>.*?)\s*\b(?:in|at|to|into|onto|on)\s+the\s+(?:centre|center|middle)\s+of\s+the\s+"
                        r"(?:workspace|table)$")
_PA_OFFSET = re.compile(r"^(?P<obj>.*?)\s+(?P<n>\d+(?:\.\d+)?)\s*(?P<u>cm|mm|m)\s+(?:to\s+the\s+)?"
                        r"(?:(?P<d>(?:" + _V + r"[\s-]+(?:and\s+)?(?:to\s+the\s+)?)?(?:left|right)|forwards?|ahead|back(?:wards?)?)"
                        r"\s+of\s+|(?P<ud>above|below|under|beneath|underneath)\s+)(?P<ref>.+)$")
_PA_BETWEEN = re.compile(r"^(?P<obj>.*?)\s+(?:midway\s+|halfway\s+)?between\s+(?P<a>.+?)\s+and\s+(?P<b>.+)$")
_PA_VERTICAL = {"top": "forward", "upper": "forward", "far": "forward", "front": "forward", "forward": "forward",
                "forwards": "forward", "ahead": "forward", "bottom": "back", "lower": "back", "near": "back",
                "back": "back", "backward": "back", "backwards": "back", "above": "forward", "below": "back",
                "under": "back", "beneath": "back", "underneath": "back"}
_TIMES = re.compile(r"\s*\b(?:(once)|(twice)|(thrice)|(\d+)\s+times)\b")
_PLACE_PREP = re.compile(r"\b(onto|into|on|in|inside|to|over)\b")
_PROTECT = re.compile(r"\b(?:on|at|in|to) the (?:far |very )?(?:left|right|top|bottom|middle|centre)(?: side)?\b"
                      r"(?!\s*(?:of\b|-|rows?\b|columns?\b|cols?\b|half\b|corners?\b|edges?\b|holes?\b|left\b|right\b|"
                      r"diagonal|two\b|three\b|\d))|"
                      r"\b(?:closest|nearest|closer|nearer|next|close|near) to\b|\bfrom the\b|"
                      r"\b(?:that is|which is|that's|sitting|lying|resting|standing) (?:on|in|inside)\b|\bleft of\b|\bright of\b|"
                      r"\b(?:in|to) (?:the )?front of\b|\bin colou?r\b")
_REGION_PREP = re.compile(r"\b(onto|into|on|in|inside|to|over|at|along|across|around|adjacent to|next to|beside|surrounding|"
                          r"neighbou?ring)\b")
#: "put X in Y and Z on W", "put A in B, C in D and E in F": placements sharing one verb (gapping).
_TWO_PLACES = re.compile(r"(.+?\b(?:on|onto|in|into|inside|to)\b.+?)\s*(?:,\s*(?:and\s+)?|\s+and\s+)"
                         r"(.+?\b(?:on|onto|in|into|inside|to)\b.+)$")
_AGAIN_WORDS = r"(?:again|once more|one more time|a second time|repeat(?: (?:it|that|this))?(?: once more| again)?)"
_AGAIN = re.compile(rf"(?:and\s+)?(?:then\s+)?(?:do (?:it|that|this|so)\s+|(?:the )?same (?:thing )?)?{_AGAIN_WORDS}")
_AGAIN_TAIL = re.compile(rf",?\s*\band\s+((?:then\s+)?(?:do (?:it|that|this|so)\s+)?{_AGAIN_WORDS})(?=\s*(?:[,.;!?]|$))")
_PLACES = r"(?:place|position|spot|location|places|positions|spots|locations)"
_START = rf"(?:(?:its|their|the) (?:original|starting|old|previous|initial|first|own|same) {_PLACES}|(?:its|their) {_PLACES})"
_WHERE = r"where (?:it|they) (?:was|were|started|came from|stood|began|had been)"
#: "put it back (where it was)", "return the cube to its original place", "move it back to where it started".
_PUT_BACK = re.compile(rf"(?:put|place|set|move|bring|take|return|carry|get|drop)\s+(?P<obj>.+?)\s+"
                       rf"(?:back(?:\s+(?:(?:to |in |into |at |on )?{_START}|(?:to )?{_WHERE}|in place|again))?"
                       rf"|(?:to|in|into|at|on) {_START}|(?:to )?{_WHERE})")
_REVERSE = re.compile(r"(?:do )?(?:the reverse|the opposite|the other way (?:a)?round|vice versa|reverse it|swap them)(?: if not)?")
_AGAIN_END = re.compile(r"(?<!\bdo )\b(cm|mm|it|them|once|twice|times|button|cube|block|ball|peg|left|right|forward|back|up|down)"
                        r"\s+(?:again|once more|one more time|a second time)(?=\s*(?:[,.;!?]|$))")
#: "(and then) twice more", "three more times": the clause before, that many times again.
_COUNT = r"\d+|two|three|four|five|six|seven|eight|nine|ten"
_MORE = re.compile(r"(?:and\s+)?(?:then\s+)?(?:(?:press|push|hit|do) (?:it|that|them|so)\s+)?"
                   rf"(?:(once|twice|thrice)|({_COUNT}) times) more|(?:and\s+)?(?:then\s+)?({_COUNT}) more times")
_WITH = re.compile(r"\s+\bwith\s+(.+)$")


@dataclass(frozen=True)
class _Clause:
    text: str
    verb: str | None  # verb class
    verb_word: str | None


class RulesRouter:
    """Deterministic command interpreter over the scene's marks. ``route`` never guesses: it answers
    ``clarify`` (with candidate marks) or ``infeasible`` (with the reason) instead."""

    name = "rules"

    def __init__(self, library: Mapping[str, Primitive] | None = None) -> None:
        self.library = as_library(library)

    def route(self, command: str, scene: PerceivedScene) -> TaskInstance:
        schema = InstanceSchema(scene, self.library)
        command, para = canonical(command)
        try:
            form, notes = read(command, schema.library)
            notes = para + notes
        except NoParse as e:
            log.debug("rules router: grammar: %s; the pattern rules read it", e)
        else:
            try:
                return self._evaluate(form, notes, scene, schema)
            except NoParse as e:
                log.debug("rules router: grammar reading set aside (%s); the pattern rules read it", e)
        run = _Run(SymbolicWorld.from_scene(scene), schema)
        run.ref.notes.extend(para)
        try:
            steps = run.command(command)
        except Refusal as r:
            log.info("rules router: %s: %s", r.status, r.reason)
            return TaskInstance(status=r.status, reason=r.reason, reasoning=run.reasoning(),  # type: ignore[arg-type]
                                candidates=list(r.candidates))
        inst = TaskInstance(status="ok", steps=steps, reasoning=run.reasoning())
        # A plan that contradicts the scene (placing the box on the cube resting on it) is refused, not raised.
        contradictions = schema.contradictions(inst.steps)
        if contradictions:
            log.info("rules router: infeasible: %s", contradictions[0])
            return TaskInstance.infeasible(f"{contradictions[0]}", reasoning=run.reasoning())
        # Held to the same schema as a model's answer.
        return schema.validate(inst)


    def _evaluate(self, form: Command, notes: list[str], scene: PerceivedScene, schema: InstanceSchema) -> TaskInstance:
        """The grammar's reading, bound to the scene by :class:`~semkin.semantics.rules.compose.Evaluator`."""
        ev = Evaluator(SymbolicWorld.from_scene(scene), schema.library, notes=["grammar", *notes])
        try:
            steps = ev.run(form)
        except Refusal as r:
            log.info("rules router (grammar): %s: %s", r.status, r.reason)
            return TaskInstance(status=r.status, reason=r.reason, reasoning="; ".join(ev.notes),  # type: ignore[arg-type]
                                candidates=list(r.candidates))
        ev.notes.append("steps: " + ", ".join(str(s) for s in steps))
        inst = TaskInstance(status="ok", steps=steps, reasoning="; ".join(ev.notes))
        contradictions = schema.contradictions(inst.steps)
        if contradictions:
            return TaskInstance.infeasible(f"{contradictions[0]}", reasoning=inst.reasoning)
        try:
            return schema.validate(inst)
        except InstanceValidationError as e:
            # e.g. place_at's 'start of N' (put it back) before positions.py reads that form.
            return TaskInstance.infeasible(f"the library cannot take this plan: {str(e)[:300]}",
                                           reasoning=inst.reasoning)


def normalise(text: str) -> str:
    t = " " + text.lower().strip() + " "
    t = re.sub(r"[’‘`]", "'", t)
    t = pegboard_forms(t)
    for a, b in _SURFACE:
        t = re.sub(a, b, t)  # type: ignore[call-overload]
    for a, b in _REWRITES:
        t = re.sub(a, b, t)
    for w, d in sorted(_NUMBER_WORDS.items(), key=lambda kv: -len(kv[0])):
        t = re.sub(rf"\b{w}\s+(cm|mm|m)\b", rf"{d} \1", t)
    return " ".join(t.split())


def verb_table(library: Mapping[str, Primitive] | None = None) -> dict[str, tuple[str, str]]:
    """Verb word -> (verb class, primitive), from the primitives' router hooks."""
    out: dict[str, tuple[str, str]] = {}
    for p in as_library(library).values():
        for cls, words in p.router.verbs.items():
            for w in words:
                out.setdefault(w, (cls, p.primitive))
    return out


def split_clauses(text: str, verbs_table: Mapping[str, Any] | None = None) -> list[str]:
    out: list[str] = []
    verbs = "|".join(sorted(verbs_table if verbs_table is not None else verb_table(), key=len, reverse=True))
    before_verb = re.compile(rf"\s*(?:,\s*(?:and\s+)?|\band\s+)(?=(?:{verbs}|go|return|come|head|finish|end|start|begin|home)\b)")
    for chunk in _SEQ.split(text):
        if not chunk or not chunk.strip(" ,"):
            continue
        for c in before_verb.split(chunk):
            c = c.strip(" ,")
            if not out:
                c = re.sub(r"\s+first(?: of all)?$", "", c)  # "go home first, then ...": already first
            while True:
                c2 = _LEAD.sub("", c).strip(" ,")
                if c2 == c:
                    break
                c = c2
            if c:
                out.append(c)
    return out


class _Run:
    def __init__(self, world: SymbolicWorld, schema: InstanceSchema) -> None:
        self.world = world
        self.schema = schema
        self.lib = schema.library
        self.verbs = verb_table(self.lib)
        self.vocabulary = base_vocabulary() | set(self.verbs) | {"go", "return", "home"}
        self.ref = Resolver(world)
        self.pending: list[SymObject] = []
        self.pending_np: NounPhrase | None = None  # the phrase the pending objects were picked by
        self.steps: list[Step] = []

    def reasoning(self) -> str:
        lines = list(self.ref.notes)
        if self.steps:
            lines.append("steps: " + ", ".join(str(s) for s in self.steps))
        return "; ".join(lines)

    # --- the command --------------------------------------------------------------------------
    def command(self, text: str) -> list[Step]:
        fixed, typo_notes = correct_typos(text, self.vocabulary)
        self.ref.notes.extend(typo_notes)
        norm = normalise(fixed)
        if norm != " ".join(text.lower().split()):
            self.ref.notes.append(f"read as {norm!r}")
        # "..., and again" / "and once more": a clause of its own that repeats the one before.
        norm = _AGAIN_TAIL.sub(r"; \1", norm)
        # "push it up 4 cm again": a clause said in full is itself; "again" only marks the repetition.
        norm = _AGAIN_END.sub(r"\1", norm)
        cond = split_conditional(norm, self._is_clause, lambda t: _verbless(t.strip(), self.verbs) is not None)
        if cond is not None:
            cnd = cond.cond
            anchor = cond.anchor or cond.then
            pron = r"it|they|one|that|that one|this|them|any|some|its"
            if (re.fullmatch(pron, cnd.subject) or re.fullmatch(pron, cnd.other or "")) and self._is_clause(anchor):
                # "press the blue button if it's left of the red one": "it" is the action's object.
                verb, _, rest = _LEAD.sub("", anchor.strip()).partition(" ")
                obj = _split_place(rest, verb)[0] if verb not in ("press", "hit", "push") else rest
                obj = _TIMES.sub("", obj).strip()
                if obj:
                    self.ref.notes.append(f"condition {cnd.text!r}: 'it' is {obj!r}")
                    cnd = replace(cnd, subject=obj) if re.fullmatch(pron, cnd.subject) else replace(cnd, other=obj)
            if cond.otherwise is not None and re.match(r"(?:into|in|onto|on|inside)\b", cond.otherwise.strip()):
                # "put X into the left bowl if ..., otherwise into the pink bowl": the then part's verb and object.
                head = self._placement_head(cond.then)
                if head:
                    cond = replace(cond, otherwise=f"{head} {cond.otherwise.strip()}")
            branches = [cond.then, cond.otherwise or ""]
            cnd = replace(cnd, subject=self._context_noun(cnd.subject, branches))
            cnd = replace(cnd, subject=self._demonstrative(cnd.subject, cond.then))
            if cnd.other:
                cnd = replace(cnd, other=self._context_noun(cnd.other, branches))
            if cnd.kind == "size" and cnd.other is None:
                cnd = replace(cnd, other=self._other_of_two(cnd, [cond.then, cond.otherwise or ""]))
            if cond.otherwise is not None and _REVERSE.fullmatch(cond.otherwise.strip(" ,.")):
                cond = replace(cond, otherwise=self._reversed(cond.then))
            ok, subject = evaluate(cnd, self.ref, self._hole_phrase)
            branch = cond.then if ok else cond.otherwise
            self.ref.notes.append(f"condition {'holds' if ok else 'does not hold'}: "
                                  + (f"doing {branch!r}" if branch else "nothing to do"))
            if branch is None:
                raise Refusal("clarify", f"the condition {cond.cond.text!r} does not hold and nothing is said for "
                              "that case: nothing to do", [o.id for o in subject])
            self.ref.last = subject
            norm = branch
        clauses = split_clauses(norm, self.verbs)
        if not clauses:
            raise Refusal("clarify", "the command is empty: say what to do")
        prev: _Clause | None = None
        last: list[Step] = []
        for c in clauses:
            back = _PUT_BACK.fullmatch(c)
            if back and "place_at" in self.lib and not _DIST.search(c):  # "move it 5 cm back" is a push
                new = self._put_back(back.group("obj"), c)
                self._commit(new)
                prev, last = _Clause(c, "place", "put"), new
                continue
            self._missing_primitive(c)
            more = None if _AGAIN.fullmatch(c) else _MORE.fullmatch(c)
            if _AGAIN.fullmatch(c) or more is not None:
                n = 1
                if more is not None:
                    k = more.group(2) or more.group(3) or ""
                    n = {"once": 1, "twice": 2, "thrice": 3}.get(more.group(1) or "") or int(NUMBERS.get(k, k) or 1)
                new = self._again(c, prev, last, n)
                self._commit(new)
                continue
            cl = self._classify(c, prev)
            new = self._clause(cl)
            self._commit(new)
            prev, last = cl, new
        if self.pending:
            raise Refusal("clarify", f"where should {describe_all(self.pending)} go? The library picks and places in one "
                          "primitive: say 'pick X and put it on Y'", [o.id for o in self.pending])
        if not self.steps:
            raise Refusal("clarify", f"{text!r} asks for nothing the robot can do")
        return self.steps

    def _missing_primitive(self, c: str) -> None:
        """Refuse, naming what is missing, a clause that needs a primitive the library lacks: an object
        put at a table position (a corner, "8 cm below the plate", "between X and Y", "back where it
        was") or a tower. Never approximated by the nearest thing the library can do."""
        if re.match(r"(?:push|slide|shove|nudge|drag|shift|press|hit|tap|fill)\b", c):
            return
        if re.match(r"move\b", c) and _DIST.search(c) and self._motion(c[4:].strip()) is not None:
            return  # "move X 3 cm towards the bottom right": a push, not a placement
        has_board = any(o.shape == "board" for o in self.world.objects.values())
        table = r"(?:table|workspace|desk|picture|image|work area|counter)"
        what = None
        if re.search(r"\b(?:back where|back to where|where it (?:was|came from|started)|(?:its|their) (?:original|starting|old|"
                     r"previous|initial) (?:place|position|spot|location)|\bput (?:it|them) back\b)", c):
            what = "back where it was"
        elif re.search(r"\bbetween\b.+\band\b", c):
            what = "between two objects"
        elif re.search(r"\d+(?:\.\d+)? (?:cm|mm|m)\b.*\b(?:below|above|under|beneath|underneath|left of|right of|lower than|"
                       r"higher than|down from|up from|away from|from|behind|in front of|beside|apart)\b", c) and \
                re.match(r"(?:put|place|set|move|drop|lay|position|bring|carry|transfer|take|get|line|make)\b", c):
            what = "at an offset from another object"
        elif re.search(rf"\b(?:corner|middle|centre|center|edge|side|top|bottom|left|right)s? (?:of|on) the {table}\b|"
                       rf"\b{table} (?:corner|centre|center|middle)\b", c) or (not has_board and not _OBJECT_TARGET.search(c) and re.search(
                           r"\b(?:in|into|to|at|towards?) (?:the )?(?:far |very )?(?:(?:top|upper|bottom|lower)[- ]?(?:left|right)|"
                           r"(?:left|right)[- ]?(?:top|bottom)|(?:top|bottom|left|right)[- ]middle|centre|center|middle)"
                           r"(?: corner)?\b|\bcorner\b", c)):
            what = "at a named table location"
        elif re.search(r"\b(?:tower|towers|pile up|stack (?:up )?(?:all|every|the (?:\w+ )?(?:cubes|blocks))(?! (?:on|onto|in|into)\b))",
                       c):
            if not re.search(r"\b(?:on|onto|on top of)\b", c) or re.search(r"\btower\b", c):
                what = "a tower"
        if what is None:
            return
        if what == "a tower":
            raise Refusal("infeasible", f"{c!r}: I cannot read this tower; say 'stack all the cubes, biggest at the "
                          "bottom', 'build a tower: red at the bottom, then green, then yellow on top' or each placement "
                          "('put the green cube on the red cube, then the yellow cube on the green cube')")
        have = "place_at" in self.lib
        if have and what != "back where it was" and self._reads_as_place_at(c):
            return  # place_at's forms: the clause is routed to it (see _place_at)
        raise Refusal("infeasible", f"{c!r}: no primitive puts an object at a table position this way ({what})"
                      + ("; place_at takes a named table location, 'N cm DIRECTION of X' or 'between A and B'" if have
                         else "; pick_and_place needs an object to put it on or in"))

    def _put_back(self, obj_text: str, c: str) -> list[Step]:
        """"put it back (where it was)", "return the cube to its original place": ``place_at`` at
        ``start of N``, where the object stood when the command began."""
        np_ = parse_np(obj_text)
        if np_.pronoun and self.pending:
            objs = self.pending
        else:
            objs = self._objects(np_, "place_at", "object", "to put back")
        self.pending, self.pending_np = [], None
        self.ref.last = objs
        self.ref.notes.append(f"{c!r} -> " + ", ".join(f"{describe(o)} back where it was at the start: "
                                                       f"'start of {o.id}'" for o in objs))
        return [Step(primitive="place_at", slots={"object": o.id, "position": f"start of {o.id}"}) for o in objs]

    def _reads_as_place_at(self, c: str) -> bool:
        """Whether ``c`` is a placement verb followed by one of place_at's position forms."""
        t = _LEAD.sub("", c.strip(" ,")).strip()
        words = t.split()
        if not words or self.verbs.get(words[0], ("", ""))[0] not in ("place", "move"):
            return False
        rest = t[len(words[0]):].strip()
        return any(p.match(rest) for p in (_PA_CORNER, _PA_EDGE, _PA_CENTRE, _PA_OFFSET, _PA_BETWEEN))

    def _is_clause(self, text: str) -> bool:
        t = _LEAD.sub("", text.strip(" ,")).strip()
        return bool(t) and (t.split()[0] in self.verbs or bool(_HOME.fullmatch(t)) or bool(_GOES.match(t)))

    def _placement_nps(self, clause: str) -> list[str]:
        """The object and target phrases of a placement clause ("put A on B", "A goes on B")."""
        t = _LEAD.sub("", clause.strip(" ,.")).strip()
        if not t:
            return []
        t = t if t.split()[0] in self.verbs else _verbless(t, self.verbs) or t
        verb, _, rest = t.partition(" ")
        if verb not in self.verbs:
            return []
        obj, _, target = _split_place(rest, verb)
        return [p for p in (obj, target or "") if p]

    def _placement_head(self, clause: str) -> str | None:
        """"put the yellow cube" of "put the yellow cube into the left bowl"."""
        t = _LEAD.sub("", clause.strip(" ,.")).strip()
        if not t or t.split()[0] not in self.verbs:
            return None
        verb, _, rest = t.partition(" ")
        obj, _, target = _split_place(rest, verb)
        return f"{verb} {obj}" if target and obj else None

    def _demonstrative(self, text: str, then: str) -> str:
        """"put X into the left bowl if that bowl is yellow": "that bowl" is the bowl the action names."""
        m = re.fullmatch(r"(?:that|this|the same) (\w+)", text.strip())
        if not m:
            return text
        named = [p for p in self._placement_nps(then) if re.search(rf"\b{m.group(1)}s?\b", p) and not p.startswith(("that", "this"))]
        if len(named) != 1:
            return text
        self.ref.notes.append(f"{text!r} in the condition: {named[0]!r}, named by the action")
        return named[0]

    def _context_noun(self, text: str, branches: list[str]) -> str:
        """"the green one" / "the green" in a condition: the kind of the objects the branches name ("if the
        green one is bigger, put the red cube on it": the green cube), where they name one kind."""
        try:
            np_ = parse_np(text)
        except Refusal:
            return text
        if np_.pronoun or np_.ids or np_.parts or np_.noun not in (None, "one"):
            return text
        nouns = set()
        for b in branches:
            for p in self._placement_nps(b):
                try:
                    n = parse_np(p)
                except Refusal:
                    continue
                nouns |= {q.noun for q in (n.parts or (n,)) if q.noun and q.noun != "one"}
        if len(nouns) != 1:
            return text
        (noun,) = nouns
        out = re.sub(r"\s+one$", "", text.strip()) + " " + noun
        self.ref.notes.append(f"{text!r}: the {noun} the command speaks of -> {out!r}")
        return out

    def _other_of_two(self, cnd: Any, branches: list[str]) -> str:
        """"if the green cube is the bigger one, ...": bigger than the one other object the branches name."""
        (a,) = self.ref.resolve(parse_np(cnd.subject))
        others: set[int] = set()
        for b in branches:
            for p in self._placement_nps(b):
                np_ = parse_np(p)
                if np_.pronoun:
                    continue
                try:
                    found = self.ref._resolve(np_, None, "", None, ())
                except Refusal:
                    continue
                # "the bigger one": bigger than the other thing of its kind (not the button the branch presses).
                others |= {o.id for o in found if o.id != a.id and o.shape == a.shape}
        if len(others) != 1:
            raise Refusal("clarify", f"condition {cnd.text!r}: {cnd.word} than what? "
                          + (f"the command names {describe_all([self.world.objects[i] for i in sorted(others)])}" if others
                             else "no other object is named"), sorted(others | {a.id}))
        self.ref.notes.append(f"condition {cnd.text!r}: compared with the other object named, mark {min(others)}")
        return f"mark {min(others)}"

    def _reversed(self, then: str) -> str:
        """"the reverse" / "vice versa" of "put A on B": "put B on A"."""
        t = _LEAD.sub("", then.strip(" ,.")).strip() or "?"
        t = t if t.split()[0] in self.verbs else _verbless(t, self.verbs) or t
        verb, _, rest = t.partition(" ")
        obj, prep, target = _split_place(rest, verb)
        if verb not in self.verbs or target is None or not obj:
            raise Refusal("clarify", f"{then!r}: the reverse of what? say the other action")
        self.ref.notes.append(f"the reverse of {then!r}: {verb} {target} {prep} {obj}")
        return f"{verb} {target} {prep} {obj}"

    def _hole_phrase(self, text: str) -> SymObject:
        """The one hole a phrase names ("the centre hole of the square board", "it")."""
        np_ = None
        try:
            np_ = parse_np(text)
        except Refusal:
            pass
        if np_ is not None and np_.pronoun and self.ref.last and all(o.shape == "hole" for o in self.ref.last):
            holes = list(self.ref.last)
        else:
            region_text, board_np = _board_phrase(text)
            region = parse_region(region_text)
            board = self._board(region, board_np)
            holes = select_holes(self.world, board, region)
        if len(holes) != 1:
            raise Refusal("clarify", f"{text!r}: which hole? {describe_all(holes)}", [h.id for h in holes])
        return holes[0]

    def _again(self, text: str, prev: _Clause | None, last: list[Step], times: int = 1) -> list[Step]:
        """"again", "once more", "repeat that": the previous clause's steps once more. Only presses and
        pushes repeat (a second pick and place of the same object means nothing new: asked, not guessed)."""
        if prev is None or not last:
            raise Refusal("clarify", f"{text!r}: repeat what? nothing was done before it")
        if any(s.primitive not in ("button_press", "push") for s in last):
            raise Refusal("clarify", f"{text!r} after {prev.text!r}: repeat which part? say the action again")
        self.ref.notes.append(f"{text!r} -> {times} more time{'s' if times > 1 else ''}: {', '.join(str(s) for s in last)}")
        return list(last) * times

    def _commit(self, steps: list[Step]) -> None:
        if not steps:
            return
        try:
            self.world = self.world.apply(steps, self.lib)
        except SymbolicError as e:  # e.g. a pen into a hole: the slot allows holes, only pegs fit
            raise Refusal("infeasible", str(e).split("): ", 1)[-1]) from None
        # The resolver sees the world after the steps (filled holes, moved objects), same objects by id.
        self.ref.world = self.world
        self.ref.last = [self.world.objects[o.id] for o in self.ref.last if o.id in self.world.objects]
        self.steps.extend(steps)

    def _classify(self, c: str, prev: _Clause | None) -> _Clause:
        if _HOME.fullmatch(c):
            return _Clause(c, "home", None)
        w = c.split()[0]
        if w in self.verbs:
            return _Clause(c, self.verbs[w][0], w)
        verbless = _verbless(c, self.verbs)
        if verbless is not None:
            self.ref.notes.append(f"{c!r} read as {verbless!r}")
            return self._classify(verbless, prev)
        bare = re.sub(r"\s+(?:first|second|third|next|last|at the end|to finish)$", "", c).strip()
        try:
            np_ = parse_np(bare)
        except Refusal:
            np_ = None
        if np_ is not None and np_.noun == "button" and not np_.pronoun:
            # A button named alone ("red button first. Next, ..."): what a button is for, a press.
            self.ref.notes.append(f"{c!r}: a button named alone -> press it")
            return _Clause("press " + bare, "press", "press")
        if np_ is not None and np_.noun == "hole" and not np_.pronoun and not np_.many and "fill" in self.verbs:
            # A hole named alone ("the 3 o'clock hole first, the 9 o'clock hole second"): a peg into it.
            self.ref.notes.append(f"{c!r}: a hole named alone -> fill it")
            return _Clause("fill " + bare, "fill", "fill")
        if prev is not None and prev.verb not in (None, "home") and prev.verb_word:
            # Ellipsis: "press the red button, the blue one" -> "press the blue one".
            return _Clause(prev.verb_word + " " + c, prev.verb, prev.verb_word)
        if "fill" in self.verbs and is_region(c) and any(o.shape == "board" for o in self.world.objects.values()):
            # "Round board: 2, 4, 8 o'clock", "four pegs, counterclockwise, the first at 9 o'clock": a region alone is filled.
            self.ref.notes.append(f"{c!r} names pegboard holes and no verb: read as 'fill {c}'")
            return _Clause("fill " + c, "fill", "fill")
        known = "go home, press X, pick X and put it on Y, push X left N cm, fill the top row (with pegs)"
        raise Refusal("infeasible", f"no primitive does {c!r}; I can: {known}")

    def _clause(self, cl: _Clause) -> list[Step]:
        if cl.verb == "home":
            self._need("home")
            self.ref.notes.append(f"{cl.text!r} -> home")
            return [Step(primitive="home")]
        rest = cl.text[len(cl.verb_word or ""):].strip()
        if self.pending and cl.verb not in ("place", "move"):
            raise Refusal("clarify", f"where should {describe_all(self.pending)} go before {cl.text!r}?",
                          [o.id for o in self.pending])
        if cl.verb == "press":
            return self._press(rest, cl.text)
        if cl.verb in ("place", "move") and "place_at" in self.lib:
            placed = self._place_at(rest, cl)
            if placed is not None:
                return placed
        if cl.verb in ("push", "move"):
            got = self._motion(rest)
            if got is not None:
                return self._push(*got, cl.text)
            if _split_place(rest, cl.verb_word or "")[2] is not None or (cl.verb == "move" and self.pending):
                return self._place(rest, cl)
            if cl.verb == "move":
                raise Refusal("clarify", f"{cl.text!r}: move it where? (onto an object, or left/right/forward/back N cm)")
            return self._push_without_direction(rest, cl.text)
        if cl.verb == "pick":
            if _split_place(rest, cl.verb_word or "")[2] is not None:
                return self._place(rest, cl)
            np_ = parse_np(rest)
            objs = self._objects(np_, "pick_and_place", "pick_frame", "to pick")
            if np_.quant == "any" and all(o.shape == "peg" for o in objs) and any(self.world.in_hole(o.id) for o in objs):
                # "take a blue peg": any one will do, so a loose one, not one pulled out of its hole
                loose = [self.world.objects[i] for i in self.world.loose_pegs()
                         if not np_.colors or self.world.objects[i].color in np_.colors]
                if len(loose) >= len(objs):
                    self.ref.notes.append(f"{np_.text!r}: a loose one, {describe_all(loose[:len(objs)])} (not a seated peg)")
                    objs = loose[:len(objs)]
            self.pending = objs
            self.pending_np = np_
            self.ref.last = objs
            return []
        if cl.verb == "place":
            return self._place(rest, cl)
        if cl.verb == "fill":
            m = _WITH.search(rest)
            if m and re.match(r"(?:the )?(?:most|fewest|least|largest|greatest|biggest|no)\b", m.group(1)):
                m = None  # "the column with the most empty holes": a relative clause, not the pegs to use
            pegs = parse_np(m.group(1)) if m else None
            region_text = rest[:m.start()] if m else rest
            return self._fill(pegs, region_text, pool=True)
        return self._generic(rest, cl)

    def _generic(self, rest: str, cl: _Clause) -> list[Step]:
        """A primitive outside the router's own grammar, said as "VERB the <noun phrase>" (its
        ``ROUTER`` hook names the verbs and the mark slot the noun phrase fills)."""
        prim = self._need(self.verbs[cl.verb_word or ""][1])
        slot = prim.router.object_slot
        if slot is None:
            if rest:
                raise Refusal("infeasible", f"{cl.text!r}: {prim.primitive} takes no object")
            self.ref.notes.append(f"{cl.text!r} -> {prim.primitive}")
            return [Step(primitive=prim.primitive)]
        rest = re.sub(r"^(?:at|to|towards?|over|above|on)\s+", "", rest)
        others = [s for s in prim.slots if s != slot]
        if others:
            raise Refusal("infeasible", f"{cl.text!r}: the built-in router cannot fill {prim.primitive}'s slots "
                          f"{', '.join(others)}")
        objs = self._objects(parse_np(rest), prim.primitive, slot, f"to {cl.verb_word}")
        return [Step(primitive=prim.primitive, slots={slot: o.id}) for o in objs]

    def _need(self, primitive: str) -> Primitive:
        if primitive not in self.lib:
            raise Refusal("infeasible", f"the template library has no {primitive!r} primitive; primitives: "
                          f"{', '.join(self.lib)}")
        return self.lib[primitive]

    def _objects(self, np_: NounPhrase, primitive: str, slot: str, role: str, prep: str | None = None,
                 exclude: tuple[int, ...] = ()) -> list[SymObject]:
        t = self._need(primitive)
        return self.ref.resolve(np_, shapes=t.slots[slot].shapes, role=f"{primitive}.{slot} ({role})", prep=prep,
                                exclude=exclude)

    # --- press and push -----------------------------------------------------------------------
    def _press(self, rest: str, text: str) -> list[Step]:
        times = 1
        m = _TIMES.search(rest)
        if m:
            times = 1 if m.group(1) else 2 if m.group(2) else 3 if m.group(3) else int(m.group(4))
            rest = (rest[:m.start()] + rest[m.end():]).strip()
        if times < 1:
            raise Refusal("infeasible", f"{text!r}: cannot press {times} times")
        buttons = self._objects(parse_np(rest), "button_press", "press", "to press")
        self.ref.last = buttons
        return [Step(primitive="button_press", slots={"press": b.id}) for b in buttons for _ in range(times)]

    def _motion(self, rest: str) -> tuple[str, str | None, float | None] | None:
        """(object text, direction, distance m) when ``rest`` names a direction."""
        dist = None
        m = _DIST.search(rest)
        if m:
            v = float(m.group(1))
            dist = v / 100 if m.group(2) == "cm" else v / 1000 if m.group(2) == "mm" else v
            rest = (rest[:m.start()] + " " + rest[m.end():]).strip()
        # "from the right", "on the left" and the like are references, not directions.
        diag = [d for d in _DIAG.finditer(rest)
                if not re.search(r"\b(?:from|of|at|on|in)\s+(?:the\s+)?(?:far\s+|very\s+)?$", rest[:d.start(1)])
                and not re.match(r"\s*(?:side\s+|hand side\s+|corner\s+)?of\b|\s+(?:one|cube|block|ball|pen|rod|can|corner)\b",
                                 rest[d.end(2):])]
        if diag:
            if dist is None and _split_place(rest, "move")[2] is not None:
                return None
            d = diag[-1]
            vert = _DIAG_VERTICAL.get(d.group(1)) or DIRECTION_WORDS[d.group(1)]
            return (rest[:d.start()] + " " + rest[d.end():]).strip(), f"{vert}_{d.group(2)}", dist
        found = [d for d in _DIR.finditer(rest)
                 if not re.search(r"\b(?:from|of|at|on|in)\s+(?:the\s+)?(?:far\s+|very\s+)?$", rest[:d.start(1)])
                 and not re.match(r"\s*(?:side\s+|hand side\s+)?of\b|\s+(?:one|cube|block|ball|pen|rod|can)\b",
                                  rest[d.end(1):])]
        if dist is None and found and _split_place(rest, "move")[2] is not None:
            return None  # "move X to the left of Y"-like phrases are placements
        if not found:
            if dist is not None:
                raise Refusal("clarify", f"push {rest!r} {dist * 100:g} cm in which direction? (left, right, forward, back or a diagonal such as forward left)")
            return None
        d = found[-1]
        word = d.group(1).split()[0]
        direction = "back" if word.startswith("toward") else DIRECTION_WORDS[word]
        obj = (rest[:d.start()] + " " + rest[d.end():]).strip()
        return obj, direction, dist

    def _push(self, obj_text: str, direction: str | None, dist: float | None, text: str) -> list[Step]:
        t = self._need("push")
        times = 1
        m = _TIMES.search(obj_text)
        if m:
            times = 1 if m.group(1) else 2 if m.group(2) else 3 if m.group(3) else int(m.group(4))
            obj_text = (obj_text[:m.start()] + obj_text[m.end():]).strip()
            self.ref.notes.append(f"{text!r}: the push {times} times")
        if times < 1:
            raise Refusal("infeasible", f"{text!r}: cannot push {times} times")
        np_ = parse_np(obj_text)
        objs = self._objects(np_, "push", "object", "to push")
        self.ref.last = objs
        if dist is None:
            raise Refusal("clarify", f"{text!r}: how far? (e.g. '{direction} 5 cm')", [o.id for o in objs])
        s = t.slots["distance"]
        if (s.min is not None and dist < s.min) or (s.max is not None and dist > s.max):
            raise Refusal("infeasible", f"{text!r}: {dist:g} m is outside push's range [{s.min:g}, {s.max:g}] m")
        return [Step(primitive="push", slots={"object": o.id, "direction": direction or "", "distance": dist})
                for o in objs for _ in range(times)]

    def _push_without_direction(self, rest: str, text: str) -> list[Step]:
        np_ = parse_np(_TIMES.sub("", rest).strip())
        objs = self.ref.resolve(np_, shapes=None, role="to push")
        if all(o.shape == "button" for o in objs):
            self.ref.notes.append(f"{text!r}: push a button = press it")
            return self._press(rest, text)  # "push the red button twice": the presses counted as for "press"
        raise Refusal("clarify", f"{text!r}: push {describe_all(objs)} which way and how far? (e.g. 'left 5 cm')",
                      [o.id for o in objs])

    # --- pick and place -----------------------------------------------------------------------
    def _not_itself(self, np_t: NounPhrase, objs: list[SymObject], prep: str | None) -> None:
        """Refuse a target that, read on its own, means the picked object ("pick the small cube and
        place it on the small cube"): excluding the object would silently pick another one."""
        if np_t.pronoun:
            return
        shapes = self._need("pick_and_place").slots["place_frame"].shapes
        try:
            alone = self.ref._resolve(np_t, shapes, "the place to put it", prep, ())
        except Refusal:
            return  # ambiguous or nothing on its own: "the cube" then means another cube
        ids = {o.id for o in objs}
        if len(alone) == 1 and alone[0].id in ids:
            raise Refusal("infeasible", f"{np_t.text!r} is {describe(alone[0])}, the object being moved: "
                          "cannot put an object on itself")

    def _place_at(self, rest: str, cl: _Clause) -> list[Step] | None:
        """``place_at`` steps when ``rest`` names a table position (None when it names none)."""
        position, obj_text, refs = None, "", []
        if (m := _PA_CORNER.match(rest)) and (m.group("table") or not any(o.shape == "board" for o in
                                                                             self.world.objects.values())):
            # With a pegboard in the scene, "the top left corner" alone is the board's (a region).
            position, obj_text = f"{_PA_VERTICAL[m.group('v')]}_{m.group('h')}", m.group("obj")
        elif m := _PA_EDGE.match(rest):
            e = m.group("e")
            position, obj_text = _PA_VERTICAL.get(e, e), m.group("obj")
        elif m := _PA_CENTRE.match(rest):
            position, obj_text = "centre", m.group("obj")
        elif m := _PA_OFFSET.match(rest):
            v = float(m.group("n"))
            dist = v / 100 if m.group("u") == "cm" else v / 1000 if m.group("u") == "mm" else v
            words = re.sub(r"\b(?:and|to|the)\b", " ", m.group("d") or m.group("ud")).replace("-", " ").split()
            vert = next((_PA_VERTICAL[w] for w in words if w in _PA_VERTICAL), "")
            side = next((w for w in words if w in ("left", "right")), "")
            direction = f"{vert}_{side}" if vert and side else vert or side
            obj_text, refs = m.group("obj"), [m.group("ref")]
            position = f"{direction} {dist:g} of {{0}}"
        elif m := _PA_BETWEEN.match(rest):
            obj_text, refs, position = m.group("obj"), [m.group("a"), m.group("b")], "between {0} {1}"
        if position is None:
            return None
        np_obj = parse_np(obj_text) if obj_text.strip() else None
        if np_obj is None or np_obj.pronoun:
            if not self.pending and np_obj is None:
                raise Refusal("clarify", f"{cl.text!r}: put what? say which object")
            objs = self.pending or self._objects(np_obj, "place_at", "object", "to move")  # type: ignore[arg-type]
        else:
            objs = self._objects(np_obj, "place_at", "object", "to move")
        ids = []
        for r in refs:
            found = self.ref.resolve(parse_np(r), shapes=None, role="the reference")
            if len(found) != 1:
                raise Refusal("clarify", f"{r!r}: which one?", [o.id for o in found])
            ids.append(found[0].id)
        position = position.format(*ids)
        self.pending = []
        self.ref.last = objs
        self.ref.notes.append(f"{cl.text!r} -> place_at {position!r}")
        return [Step(primitive="place_at", slots={"object": o.id, "position": position}) for o in objs]

    def _place(self, rest: str, cl: _Clause) -> list[Step]:
        m = _TWO_PLACES.match(rest)
        if m and _split_place(m.group(1), cl.verb_word or "")[2] is not None:
            # "put X in Y and Z on W", "move A to B, C to D": placements sharing one verb.
            first = self._place(m.group(1), cl)
            self._commit(first)
            return self._clause(_Clause(f"{cl.verb_word} {m.group(2)}", cl.verb, cl.verb_word))
        obj_text, prep, target = _split_place(rest, cl.verb_word or "")
        if target is None:
            if not obj_text and self.pending:
                raise Refusal("clarify", f"where should {describe_all(self.pending)} go?", [o.id for o in self.pending])
            raise Refusal("clarify", f"{cl.text!r}: put it where? (on / in / into something)")
        np_obj = parse_np(obj_text) if obj_text else None
        if np_obj is None or np_obj.pronoun:
            if self.pending:
                objs = self.pending
                if self.pending_np is not None and self.pending_np.quant == "any":
                    np_obj = self.pending_np  # "take a peg and stick it in X": still any (loose) peg
            elif np_obj is not None:
                objs = self._objects(np_obj, "pick_and_place", "pick_frame", "to pick")
            else:
                raise Refusal("clarify", f"{cl.text!r}: put what? say which object")
        else:
            objs = None
        if is_region(target) and not re.fullmatch(r"(?:the |a |an )?(?:\w+ )?(?:mark|#)\s*\d+", target):
            if objs is not None and not (np_obj is not None and np_obj.quant == "any"):
                pegs_np: NounPhrase | list[SymObject] | None = objs
            else:
                pegs_np = np_obj
            self.pending, self.pending_np = [], None
            return self._fill(pegs_np, target)
        if objs is None:
            assert np_obj is not None
            objs = self._objects(np_obj, "pick_and_place", "pick_frame", "to pick")
        self.pending = []
        np_t = parse_np(target)
        if np_t.many:
            raise Refusal("clarify", f"{target!r}: put {describe_all(objs)} on one place, not several")
        if np_t.pronoun and prep in ("in", "into", "inside") and self.ref.last and \
                not all(o.shape in ("bowl", "tray", "hole") for o in self.ref.last):
            # "put X in the bowl, then put Y in it": "it" is the object just moved or the bowl it went into.
            cands = [o.id for o in self.ref.last] + ([int(self.steps[-1].slots["place_frame"])]
                                                     if self.steps and "place_frame" in self.steps[-1].slots else [])
            raise Refusal("clarify", f"{target!r}: into {describe_all(self.ref.last)} or into what it was put in? "
                          "say which", cands)
        self._not_itself(np_t, objs, prep)
        (dest,) = self._objects(np_t, "pick_and_place", "place_frame", "the place to put it", prep=prep,
                                exclude=tuple(o.id for o in objs))
        if dest.shape == "hole" and np_obj is not None and np_obj.quant == "any" and not np_obj.count and \
                not (np_obj.ids or np_obj.position or np_obj.size or np_obj.near or np_obj.side_of) and \
                all(o.shape == "peg" for o in objs):
            # "a peg" for a hole: a loose one (a seated peg is not free to take), the nearest.
            loose = [self.world.objects[i] for i in self.world.loose_pegs()]
            loose = [p for p in loose if not np_obj.colors or p.color in np_obj.colors]
            if not loose:
                raise Refusal("infeasible", f"{np_obj.text!r}: no loose peg to put in {describe(dest)}")
            objs = [_assign(loose, [dest])[0][0]]
            self.ref.notes.append(f"{np_obj.text!r} -> the loose peg nearest {describe(dest)}: {describe(objs[0])}")
        self.ref.last = objs
        steps = []
        for o in objs:
            if o.id == dest.id:
                raise Refusal("infeasible", f"cannot put {describe(o)} on itself")
            steps.append(Step(primitive="pick_and_place", slots={"pick_frame": o.id, "place_frame": dest.id}))
        if dest.shape == "hole" and len(objs) > 1:
            raise Refusal("infeasible", f"{describe(dest)} takes one peg, not {len(objs)}")
        return steps

    # --- pegboards ----------------------------------------------------------------------------
    def _fill(self, pegs: NounPhrase | list[SymObject] | None, region_text: str, pool: bool = False) -> list[Step]:
        """Pegs into the holes of a region. With ``pool`` ("fill X with the red pegs") the pegs named are
        where pegs come from and the region says how many; otherwise ("put the red pegs in X") the
        pegs named are the ones to insert."""
        self._need("pick_and_place")
        region_text, board_np = _board_phrase(region_text)
        ctx_board = None
        last_holes = [o for o in self.ref.last if o.shape == "hole"]
        if last_holes and len(last_holes) == len(self.ref.last) and len({h.board for h in last_holes}) == 1:
            # "it" / "its neighbours" / "that hole" after a hole was named: that hole; "its corner": its board.
            ctx_board = self.world.objects.get(last_holes[0].board if last_holes[0].board is not None else -1)
            marks = " and ".join(f"mark@{h.id}" for h in last_holes)
            t2 = re.sub(r"\bits (?:four |4 )?(neighbou?rs|adjacent holes)\b", rf"the \1 of {marks}", region_text)
            t2 = re.sub(r"^\s*(?:it|that(?: hole| one)?|there|this(?: hole| one)?)\s*$", marks, t2)
            t2 = re.sub(r"\b(around|next to|adjacent to|touching|beside|surrounding|neighbou?ring|of) it\b", rf"\1 {marks}", t2)
            t2 = re.sub(r"\bits\b", "the", t2)
            if t2 != region_text:
                self.ref.notes.append(f"{region_text!r}: 'it' is {describe_all(last_holes)}")
                region_text = t2
        region = parse_region(region_text)
        if _line_numbered(region):
            base = number_base(region.text)
            self.ref.notes.append(f"{region.text!r}: row and column numbers counted from {base}"
                                  + (" (as people count: row 1 is the top row)" if base == 1 else " (a 0 was named)"))
        board = self._board(region, board_np) if board_np is not None or ctx_board is None else ctx_board
        targets = select_holes(self.world, board, region)
        where = f"{region.text or 'the board'} of board {board.id}"
        if not targets:
            raise Refusal("infeasible", f"{where} has no holes")
        if region.literal and region.count is not None and any(h.filled for h in targets[:region.count]):
            span = targets[:region.count]
            first_empty = [h for h in targets if not h.filled][:region.count]
            raise Refusal("clarify", f"{where} are {describe_all(span)}: fill just the empty ones of those, or the "
                          f"first {region.count} empty holes ({describe_all(first_empty)})?",
                          sorted({h.id for h in span if not h.filled} | {h.id for h in first_empty}))
        empty = [h for h in targets if not h.filled]
        if not empty:
            raise Refusal("infeasible", f"{where}: {'the hole is' if len(targets) == 1 else f'all {len(targets)} holes are'} "
                          f"already filled ({describe_all(targets)})")
        head = re.split(r"\b(?:adjacent|next to|around|neighbou|surrounding|beside|bordering|touching|near)",
                        FOUR_SIDES.sub(" adjacent to ", region_text))[0]
        singular_definite = bool(re.search(r"\bthe\b(?:\s+\w+)*\s+hole\b(?!s)", " " + without_start(head) + " ")) and not region.count \
            and len(region.parts) <= 1
        loose = [self.world.objects[i] for i in self.world.loose_pegs()]
        explicit: list[SymObject] | None = None
        want = None
        if isinstance(pegs, list):
            explicit = pegs
        elif pegs is not None:
            generic = not (pegs.ids or pegs.pronoun or pegs.parts or pegs.size or pegs.position or pegs.near or pegs.same_color
                           or pegs.side_of or pegs.middle) and (pegs.plural or pegs.quant or pegs.count)
            if generic and pegs.noun in (None, "peg", "pin", "dowel", "one", "thing", "object"):
                avail = [p for p in loose if not pegs.colors or p.color in pegs.colors]
                if pegs.colors and not avail:
                    raise Refusal("infeasible", f"there are no loose {' or '.join(pegs.colors)} pegs; loose pegs: "
                                  f"{describe_all(loose) or 'none'}")
                loose = avail
                want = pegs.count if pegs.count else (1 if pegs.quant == "any" else None)
                if want == 1 and (re.search(r"\b(?:each|every|all)\b", region_text)
                                  or not pegs.count and (region.count or len(region.parts) > 1)):
                    # "a peg in each hole of X", "a peg in three holes", "a peg in A, B and C": one peg per hole.
                    want = None
                    self.ref.notes.append(f"{pegs.text!r} in {region_text!r}: one peg per hole (distributive)")
                if not pool and (pegs.quant == "all" or (pegs.colors and pegs.plural and not pegs.count)):
                    want = len(avail)
                self.ref.notes.append(f"{pegs.text!r} -> loose pegs {describe_all(avail)}")
            else:
                explicit = self.ref.resolve(pegs, shapes=("peg",), role="pegs for the holes")
        if explicit is not None:
            bad = [o for o in explicit if o.shape != "peg"]
            if bad:
                raise Refusal("infeasible", f"only pegs go into holes, not {describe_all(bad)}")
            loose = explicit
            want = None if pool and len(explicit) > 1 else len(explicit)
        if region.count is not None:
            if want is not None and want != region.count:
                raise Refusal("clarify", f"{region.count} holes but {want} pegs: which?")
            want = region.count
        if want is None:
            if singular_definite:
                if len(empty) > 1:
                    raise Refusal("clarify", f"{where}: which hole? {len(empty)} empty ones fit: {describe_all(empty)}",
                                  [h.id for h in empty])
                want = 1
            elif region.indefinite:
                want = 1
            else:
                want = len(empty)
        if want > len(empty):
            raise Refusal("infeasible", f"{where}: {want} pegs asked, but only {len(empty)} empty holes "
                          f"({describe_all(empty)}); filled: {describe_all([h for h in targets if h.filled]) or 'none'}")
        if want > len(loose):
            raise Refusal("infeasible", f"{where}: needs {want} pegs, only {len(loose)} loose pegs"
                          + (f" ({describe_all(loose)})" if loose else ""))
        holes = empty[:want][::-1] if region.last else empty[:want]  # "the last two holes": in the order, not from its end
        if want < len(empty):
            self.ref.notes.append(f"{where}: {want} of {len(empty)} empty holes, taking the first in "
                                  f"{region.order} order")
        if len(targets) > len(empty):
            self.ref.notes.append(f"{where}: already filled {describe_all([h for h in targets if h.filled])}")
        assign = _assign(loose, holes)
        self.ref.notes.append(f"{where} -> holes {describe_all(holes)}; pegs " +
                              ", ".join(f"{p.id}->{h.id}" for p, h in assign))
        self.ref.last = [p for p, _ in assign]
        return [Step(primitive="pick_and_place", slots={"pick_frame": p.id, "place_frame": h.id}) for p, h in assign]

    def _board(self, region: Region, board_np: NounPhrase | None) -> SymObject:
        boards = [o for o in self.world.objects.values() if o.shape == "board"]
        if board_np is not None and _BOARD_ADJ.search(board_np.text):
            kind, dims, size, rest = _board_kinds(board_np.text)
            if re.sub(r"\b(?:the|peg|pegboard|board|grid)\b", " ", rest).strip():
                raise Refusal("infeasible", f"I do not understand {rest.strip()!r} in the board {board_np.text!r}")
            fit = [b for b in boards if kind is None or board_kind(self.world, b) == kind]
            if dims is not None:
                fit = [b for b in fit if board_kind(self.world, b) == "grid" and _grid_dims(self.world, b) == dims]
            if size is not None and len(fit) > 1:
                fit = _ranked(board_np.text, fit, lambda o: float(o.extents[0] * o.extents[1]), size, 1, relative=True)
            if len(fit) != 1:
                raise Refusal("infeasible" if not fit else "clarify", f"{board_np.text!r}: "
                              + (f"no such board; boards: {describe_all(boards)}" if not fit else
                                 f"which board? {describe_all(fit)}"), [b.id for b in fit])
            self.ref.notes.append(f"{board_np.text!r} -> board {describe(fit[0])}")
            return fit[0]
        if board_np is not None:
            (b,) = self.ref.resolve(board_np, shapes=("board",), role="the pegboard")
            return b
        if not boards:
            raise Refusal("infeasible", "there is no pegboard in the scene")
        need = needs(region)
        fit = [b for b in boards if need is None or board_kind(self.world, b) == need]
        if len(fit) == 1:
            return fit[0]
        if not fit:
            if len(boards) == 1:
                return boards[0]  # select_holes explains why the region does not exist there
            raise Refusal("infeasible", f"no {need} board for {region.text!r}; boards: {describe_all(boards)}")
        raise Refusal("clarify", f"which board? {describe_all(fit)}", [b.id for b in fit])


def _split_place(rest: str, verb: str) -> tuple[str, str | None, str | None]:
    """(object text, preposition, target text) at the first unprotected place preposition; failing
    that, at the first preposition (or "around", "next to", ...) whose target is a pegboard region."""
    protected = [m.span() for m in _PROTECT.finditer(rest)]
    for m in _PLACE_PREP.finditer(rest):
        if any(a <= m.start() < b for a, b in protected):
            continue
        if m.group(1) == "to" and verb not in ("move", "bring", "carry", "transfer", "take", "get", "fetch"):
            continue
        obj = rest[:m.start()].strip()
        target = rest[m.end():].strip()
        if target:
            return obj, m.group(1), target
    for m in _REGION_PREP.finditer(rest):
        keep = m.group(1) not in ("onto", "into", "on", "in", "inside", "to", "over", "at", "along", "across")
        target = rest[m.start() if keep else m.end():].strip()
        if is_region(target):
            return rest[:m.start()].strip(), m.group(1), target
    return rest.strip(), None, None


#: A placement onto a named object ("on the plate in the middle": "in the middle" picks the plate).
_OBJECT_TARGET = re.compile(r"\b(?:on|onto|in|into|inside) (?:the|a|an) (?:[\w-]+ )?(?:plate|plates|bowl|bowls|tray|box|dish|bin|"
                            r"basket|container|cube|block|pad|mat|crate|cup)\b")
_WANT = re.compile(r"^(?:i want|i'd like|i would like|i need|we need|we want)(?: you to)?\s+(.+)$")
_GOES = re.compile(r"^(.+?)\s+(?:goes|go|should go|belongs|belong|should be|needs to go|must go|has to go|sits|should sit|"
                   r"ends up|should end up)\s+"
                   r"((?:in|into|on|onto|inside|in there)\b.*)$")
_ARROW = re.compile(r"^(.+?)\s*->\s*(.+)$")
_BARE_PLACE = re.compile(r"^(.+?)\s+(?:in|into|onto|on|inside)\s+(?:the|a|an|mark|#|it\b|every|each|all|both|row|column|"
                         r"(?:\w+\s+){0,2}(?:hole|bowl|plate|tray|box|dish|bin))\b.*$")


def _verbless(c: str, verbs: Mapping[str, Any]) -> str | None:
    """A clause without a verb that still says a placement: "I'd like the red cube in the bowl",
    "the green cube goes in the tray", "red cube -> red bowl", "both green blocks into the tray"."""
    m = _WANT.match(c)
    if m:
        rest = m.group(1)
        if rest.split()[0] in verbs:
            return rest
        rest = re.sub(r"\b(?:put|placed|moved|to be)\s+(?=(?:in|into|on|onto|inside)\b)", "", rest)
        return "put " + rest if _BARE_PLACE.match(rest) else None
    m = _GOES.match(c)
    if m:
        return f"put {m.group(1)} {m.group(2)}"
    m = _ARROW.match(c)
    if m and "->" not in m.group(2):
        return f"move {m.group(1)} to {m.group(2)}"
    if _BARE_PLACE.match(c) and not re.search(r"\b(?:if|when|unless|whether)\b", c):
        return "put " + c
    return None


def _grid_dims(world: SymbolicWorld, board: SymObject) -> tuple[int, int]:
    holes = holes_of(world, board)
    return (max(h.index[0] for h in holes) + 1, max(h.index[1] for h in holes) + 1) if holes else (0, 0)  # type: ignore[index]


def _line_numbered(region: Region) -> bool:
    return any(a[0] in ("row_index", "col_index") for part in region.parts for a in part)


_BOARD_ADJ = re.compile(r"\b(?:(square|grid|rectangular)|(round|circular|circle|ring)|(\d+)\s*(?:x|by|-by-)\s*(\d+)|"
                        r"(one|two|three|four|five|six|seven|eight|nine|ten)-?\s*by-?\s*(one|two|three|four|five|six|seven|"
                        r"eight|nine|ten)|(big|bigger|large|larger|biggest|largest|small|smaller|little|smallest|tiny))\b")


def _board_kinds(text: str) -> tuple[str | None, tuple[int, int] | None, int | None, str]:
    """Board adjectives: ("grid" | "circle" | None, (rows, cols) | None, size sign | None, the rest)."""
    kind = dims = size = None
    for m in _BOARD_ADJ.finditer(text):
        if m.group(1):
            kind = "grid"
        elif m.group(2):
            kind = "circle"
        elif m.group(3):
            dims = (int(m.group(3)), int(m.group(4)))
        elif m.group(5):
            dims = (NUMBERS[m.group(5)], NUMBERS[m.group(6)])
        else:
            size = 1 if m.group(7).startswith(("big", "large")) else -1
    return kind, dims, size, _BOARD_ADJ.sub(" ", text)


def _board_phrase(text: str) -> tuple[str, NounPhrase | None]:
    """Split "the top row of the blue board" into the region and the board's phrase."""
    text = re.sub(r"\b(?:the |this )?(?:peg ?)?(?:ring|circle)(?: of holes)?\b", "the round board", text)
    m = re.search(r"\s*\b(?:of|on|in|from|at)\s+((?:the\s+)?(?:[\w-]+\s+){0,3}(?:pegboard|board|grid))\s*$", text)
    if m and _BOARD_ADJ.search(m.group(1)):
        return text[:m.start()].strip(), NounPhrase(text=m.group(1), noun="pegboard")
    m = re.search(r"\s*\b(?:of|on|in|from)\s+((?:the\s+)?(?:\w+\s+)?(?:pegboard|board)|mark\s*\d+|#\d+)\s*$", text)
    if m:
        return text[:m.start()].strip(), parse_np(m.group(1).replace("pegboard", "board").replace("board", "pegboard"))
    # "three holes of the round board clockwise from 1 o'clock": the board named inside the region.
    m = next((m for m in re.finditer(r"\s*\b(?:of|on|in)\s+((?:the\s+)?(?:[\w-]+\s+){0,3}?(?:pegboard|board|grid))\b(?!')", text)
              if not text[:m.start()].endswith("side")), None)  # "on the other side of the ring from X" is a relation
    if m:
        rest = (text[:m.start()] + " " + text[m.end():]).strip()
        board = m.group(1)
        return rest, (NounPhrase(text=board, noun="pegboard") if _BOARD_ADJ.search(board) else
                      parse_np(board.replace("pegboard", "board").replace("board", "pegboard")))
    # "the round board, clockwise, the first at 1 o'clock": the board first, the region after it.
    m = re.match(r"\s*((?:the\s+)?(?:[\w-]+\s+){0,2}?(?:pegboard|board))\s*(?:,\s*|\s+(?=(?:from|clockwise|counterclockwise|"
                 r"starting|beginning|going)\b))(.+)$", text)
    if m:
        board = m.group(1)
        return m.group(2), (NounPhrase(text=board, noun="pegboard") if _BOARD_ADJ.search(board) else
                            parse_np(board.replace("pegboard", "board").replace("board", "pegboard")))
    m = re.fullmatch(r"\s*(?:the\s+)?(?:(\w+)\s+)?(?:pegboard|board)\s*", text)
    if m:
        return "", parse_np(text.replace("pegboard", "board").replace("board", "pegboard")) if m.group(1) else None
    return text, None


def _assign(pegs: list[SymObject], holes: list[SymObject]) -> list[tuple[SymObject, SymObject]]:
    """Pegs to holes, least total distance; returned in the holes' order."""
    cost = np.array([[float(np.linalg.norm(p.position[:2] - h.position[:2])) for p in pegs] for h in holes])
    rows, cols = linear_sum_assignment(cost)
    by_hole = dict(zip(rows.tolist(), cols.tolist(), strict=True))
    return [(pegs[by_hole[i]], holes[i]) for i in range(len(holes))]
