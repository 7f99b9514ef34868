"""English landmark phrases (issue 9): a thing told by where it stands to another.

"the apple next to the blue cup", "the pear (that is) behind the bowl", "the one nearest the
basket", "the one closest to the left basket", "the apple between the two cups", "the egg
between the bowl and the tray". The relation and the landmark's noun phrase (a determiner,
then at most :data:`LONGEST` words, up to a preposition, a verb, "and" or punctuation) are cut
out of the text and read on their own; the phrase before the relation gets the landmark: the
destination's when it follows "into the basket", else the object's.

Not landmarks: the robot and the user ("closest to me", "next to you": a distance from the
robot), sides of the table ("nearest the front"), and "put the apple next to the bowl" with no
other destination, where the bowl is where it goes.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from sortbot.language.base import Landmark, Mention, Parse, Relation

_RELATIONS: tuple[tuple[str, Relation], ...] = (
    ("next to", "beside"),
    ("beside", "beside"),
    ("alongside", "beside"),
    ("close to", "beside"),
    ("near to", "beside"),
    ("near", "beside"),
    ("by", "beside"),
    ("to the left of", "left_of"),
    ("on the left of", "left_of"),
    ("left of", "left_of"),
    ("to the right of", "right_of"),
    ("on the right of", "right_of"),
    ("right of", "right_of"),
    ("in front of", "front_of"),
    ("on the near side of", "front_of"),
    ("on the far side of", "behind"),
    ("at the back of", "behind"),
    ("around", "beside"),
    ("at the side of", "beside"),
    ("behind", "behind"),
    ("in back of", "behind"),
    ("nearest to", "nearest_to"),
    ("nearest", "nearest_to"),
    ("closest to", "nearest_to"),
    ("closer to", "nearest_to"),
    ("nearer to", "nearest_to"),
    ("nearer", "nearest_to"),
    ("farthest from", "farthest_from"),
    ("furthest from", "farthest_from"),
    ("farther from", "farthest_from"),
    ("further from", "farthest_from"),
    ("between", "between"),
)
_REL = "|".join(re.escape(w) for w, _ in _RELATIONS)
#: Words that only stress a relation said right after them ("right behind", "just next to",
#: "directly in front of"): cut with it, never read as a side ("the right" is one, below).
_STRESS = "right|just|directly|immediately|dead|smack|squarely|straight"
_KIND = dict(_RELATIONS)
#: A relation, then a determiner opening the landmark's noun phrase; a relative clause
#: ("that is", "which sits") before the relation is cut with it.
_FIND = re.compile(
    rf"(?:\b(?:that|which|who)(?:\s+(?:is|are|sits|sit|lies|lie|stands|stand|'s))?\s+"
    rf"|\b(?:sitting|lying|standing)\s+)?(?:\b(?P<stress>{_STRESS})\s+)?\b(?P<rel>{_REL})\s+(?P<lm>(?:the|a|an|that|this|"
    rf"those|these|both)\b[^,.;:!?]*|it\b)",
    re.IGNORECASE,
)
#: Words that end a landmark's noun phrase (prepositions, conjunctions, verbs).
_END_WORDS = (
    "into in onto on to inside from off and then please put place drop move grab take get "
    "pick give hand with for is are was were be goes go should must can could will would "
    "needs need belongs belong has have which that so thanks thank or but instead too also"
)
_END = frozenset(_END_WORDS.split())
_SELF = frozenset({"me", "you", "us", "robot", "arm", "yourself", "myself", "gripper"})
_SIDES = frozenset({"front", "back", "left", "right", "middle", "center", "centre", "edge",
                    "side", "end", "table", "platform"})  # fmt: skip
_DET = re.compile(r"(?:the|a|an|that|this|those|these)$", re.IGNORECASE)
_DIRECTIONAL = frozenset({"into", "in", "onto", "inside", "to", "on"})
LONGEST = 5
_ONE = re.compile(r"\b(?:the|that|this) one\s*$", re.IGNORECASE)

Reader = Callable[[str], Mention]


@dataclass(frozen=True)
class EnLandmark:
    """A landmark phrase cut out of the text at character ``start`` of what is left."""

    start: int
    landmark: Landmark


#: "between the other two", "between the others", "between the other apples": no landmark of
#: its own, the one in the middle of its kind
_AMONG_OTHERS = re.compile(
    r"\bbetween\s+(?:the\s+)?(?:other\s+two|two\s+others|others|other\s+ones|other\s+\w+s)"
    r"(?:\s+of\s+them)?\b",
    re.IGNORECASE,
)


def among_others(text: str) -> str:
    """ "Between the other two" names no landmark: it is the one in the middle.

    >>> among_others("the pear between the other two, into the box")
    'the pear in the middle, into the box'
    """
    return _AMONG_OTHERS.sub("in the middle", text)


def read_landmarks(text: str, mention: Reader) -> tuple[str, tuple[EnLandmark, ...]]:
    """The text without its landmark phrases, and the landmarks.

    >>> read = lambda t: Mention(name=t.split()[-1], names=frozenset({t.split()[-1]}))
    >>> out, found = read_landmarks("put the apple next to the blue cup into the basket", read)
    >>> out, found[0].landmark.relation, found[0].landmark.what.name
    ('put the apple into the basket', 'beside', 'cup')
    """
    out, marks, cut = "", [], 0
    for m in _FIND.finditer(text):
        if m.start() < cut:
            continue
        relation = _KIND[m.group("rel").lower()]
        words = m.group("lm").split()
        if words[0].lower() == "it":
            if relation == "between":
                continue
            # "(put it in the basket) next to it", "in front of it, I mean": one said before
            out += text[cut : m.start()].rstrip() + " "
            marks.append(EnLandmark(len(out), Landmark(relation, Mention(), back=True)))
            cut = m.end()
            continue
        first, second = _noun_phrase(words, pair=relation == "between")
        if not first:
            continue
        start = m.start()
        before = text[: m.start("stress")].split() if m.group("stress") else []
        if before and _DET.fullmatch(before[-1]):
            start = m.start("rel")  # "the one on the right behind the cup": a side, then it
        noun = noun_before(text[:start], mention)
        a = _landmark(_with_noun(first, noun), mention)
        b = _landmark(_with_noun(second, noun), mention) if second else None
        if a is None or (second and b is None):
            continue
        if relation == "between" and b is None and not _two(first):
            continue  # "between the apples" names no two ends
        used = len(first) + (len(second) + 1 if second else 0)
        end = m.start("lm") + len(" ".join(words[:used]))
        out += text[cut:start].rstrip() + " "
        marks.append(EnLandmark(len(out), Landmark(relation, a, b)))
        cut = end
    if not marks:
        return text, ()
    return (out + text[cut:].lstrip()).strip(), tuple(marks)


def _noun_phrase(words: list[str], pair: bool) -> tuple[list[str], list[str]]:
    """The landmark's words (and, for "between A and B", the other end's)."""
    first: list[str] = []
    for i, w in enumerate(words):
        bare = w.lower().strip("'\"")
        after_det = i == 1 and _DET.match(words[0]) is not None  # "the can", "the hand"
        if i > 0 and bare in _END and not after_det:
            if pair and bare == "and" and i + 1 < len(words) and _DET.match(words[i + 1]):
                rest, _ = _noun_phrase(words[i + 1 :], pair=False)
                return first, rest
            break
        if len(first) >= LONGEST:
            break
        first.append(w)
    return first, []


def noun_before(text: str, mention: Reader) -> str | None:
    """The noun the user named last before the relation ("the apple" in "the apple in front
    of the big red one"), which a landmark said as "one" stands for."""
    for w in reversed(text.split()):
        what = mention(f"the {w}")
        if what.name or what.unknown_name:
            return w
    return None


def _with_noun(words: list[str], noun: str | None) -> str:
    """ "the big red one" with the noun said before: "the big red apple" (the landmark is
    another of the same kind, never the object itself read twice)."""
    if noun is not None and len(words) > 1 and words[-1].lower() in ("one", "ones"):
        return " ".join((*words[:-1], noun))
    return " ".join(words)


def _two(words: list[str]) -> bool:
    """ "the two apples", "both cups": a pair of landmarks."""
    low = [w.lower() for w in words]
    return "two" in low or "both" in low or "2" in low


def _landmark(words: str, mention: Reader) -> Mention | None:
    low = set(words.lower().split())
    if low & _SELF or (low - {"the", "a", "an", "that", "this"}) <= _SIDES:
        return None  # "closest to me", "nearest the front": a place, not a landmark
    said = words.split()
    while len(said) > 1:  # the longest start of the words that names something
        what = mention(" ".join(said))
        if what.name or what.names or what.unknown_name:
            return replace(what, near=None)
        said.pop()
    return None


def _goal_said(words: list[str], dest: Mention) -> bool:
    """The words after the last directional word before a landmark name the destination
    ("put the apple into the basket | next to the cup"), not a place of the object ("the
    cork on the right | by the foil, into the green bin": the bin is said after it)."""
    if dest.word is None:
        return True
    return dest.word.lower() in (w.strip(",.;:!?'\"") for w in words)


def with_landmarks(
    parse: Parse, text: str, marks: tuple[EnLandmark, ...], put_verbs: frozenset[str]
) -> Parse | None:
    """The parse with each landmark on its phrase; None when the landmark is where things go
    ("put the apple next to the bowl": no other destination, and the bowl is a container)."""
    obj, dest = parse.obj, parse.dest
    both = obj == dest
    qty = parse.qty
    for mark in marks:
        before = text[: mark.start].lower().split()
        directional = [i for i, w in enumerate(before) if w in _DIRECTIONAL]
        after_dest = (
            bool(directional)
            and not dest.empty
            and not both
            and _goal_said(before[directional[-1] + 1 :], dest)
        )
        if after_dest:
            back = mark.landmark.back and not obj.empty and not both
            # "put it in the basket next to it": the thing put there is the landmark
            told = replace(mark.landmark, what=replace(obj, near=None), back=False)
            dest = replace(dest, near=told if back else mark.landmark)
            continue
        what = mark.landmark.what
        said_before = [m.landmark for m in marks if m.start < mark.start and not m.landmark.back]
        if mark.landmark.back and said_before:
            # "the one behind the turmeric. not the turmeric, the thing behind it": "it" is
            # the landmark said before
            told = replace(said_before[-1], relation=mark.landmark.relation)
            mark = replace(mark, landmark=told)
            what = told.what
        # ("the headlamp next to the orange tray, put it somewhere": a verb said after the
        # landmark puts the thing told by it; the landmark is no destination)
        said_first = [w for w in before if w not in _DIRECTIONAL]
        verb_first = any(w in put_verbs for w in before) or not said_first
        placing = verb_first and dest.empty and not parse.interrogative
        if placing and mark.landmark.relation == "beside" and (what.name or what.unknown_name):
            return None
        if mark.landmark.back and (placing or parse.interrogative):
            # "put the apple next to it": where it goes; "what's next to it?": what stands
            # there, by a thing said before; neither tells the object by a landmark
            return None
        obj = replace(obj, near=mark.landmark)
        if both:
            dest = replace(dest, near=mark.landmark)
        superlative = mark.landmark.relation in ("nearest_to", "farthest_from")
        if qty is None and (superlative or _ONE.search(text[: mark.start])):
            qty = 1  # "the one nearest the basket", "the one next to the cup": one object
    return replace(parse, obj=obj, dest=dest, qty=qty)
