"""Discourse beyond the paper (issue 9 §2), read before the slots: undo, questions about what
the robot did, exclusion ("all the apples except the big one", 除了大的…), and several commands
in one utterance ("…, then …", "…，再把…").

The markers are data (``data/lexicon/discourse.json``, per language); English ones match whole
words, Chinese ones as substrings. What a marker splits is parsed by the language layer as
usual, so this module never reads slots itself.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import cache

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.dialogue.errors import DialogueError

_KEYS = (
    "leave_first",
    "stays",
    "wish",
    "in_place",
    "leave_said",
    "undo",
    "what_did_you_do",
    "where_did_you_put",
    "except",
    "all_words",
    "then",
    "then_not",
    "pointed_landmark",
    "pointers",
    "and",
    "and_not",
    "other",
    "unhandled",
    "unhandled_ok",
    "other_side",
    "gap_not_before",
    "gap_not_after",
    "except_after",
    "follow_up",
    "cancel",
    "same_place",
    "same_container",
    "if_absent",
    "undo_particle",
    "contrast",
    "each_after",
    "together_after",
    "one_more",
    "restrict",
    "withdraw",
    "only",
    "where_goes",
    "repair",
    "narrow",
    "tag",
    "pointed_goal",
    "goal_into",
    "also_after",
    "one_each",
    "frame_close",
    "disposal",
    "all_after",
    "hedge",
    "aside_joins",
    "aside_subjects",
    "addressee",
    "reason_verbs",
    "answer_subjects",
    "purposes",
    "habitual",
    "rest",
    "rest_not",
    "own",
    "held_in",
    "believed",
    "denials",
    "suggest",
    "suggest_not",
    "wish_open",
    "wish_close",
    "wish_not_within",
)
#: A marker's gap ("put … back"): one to this many words.
GAP_WORDS = 6
#: Languages written without spaces between words (markers match as substrings there).
UNSPACED = frozenset({"zh", "ja"})


@dataclass(frozen=True)
class Markers:
    """One language's discourse markers, longest first in each list."""

    spaced: bool
    undo: tuple[str, ...]
    what_did_you_do: tuple[str, ...]
    where_did_you_put: tuple[str, ...]
    excepts: tuple[str, ...]
    all_words: tuple[str, ...]
    then: tuple[str, ...]
    ands: tuple[str, ...]
    others: tuple[str, ...]  # "the other basket": the one not meant so far
    #: words that change the meaning and that the robot does not act on ("or", "unless"),
    #: and the phrases where they change nothing ("or rather", "if you could")
    unhandled: tuple[str, ...] = ()
    unhandled_ok: tuple[str, ...] = ()
    other_side: tuple[str, ...] = ()  # "it's on the other side": the opposite direction
    #: a gapped marker ("put … back") does not match when its gap ends with one of these
    #: words ("put the pear at the back") or one of the others follows it ("… back left")
    gap_not_before: tuple[str, ...] = ()
    gap_not_after: tuple[str, ...] = ()
    #: said after what is left out, closing its clause: 中间那个不要, 大的除外
    except_after: tuple[str, ...] = ()
    #: words that open a fragment asking the question just answered again ("and cubes?")
    follow_up: tuple[str, ...] = ()
    #: said with nothing else about a task, they call it off ("none of them", "forget it")
    cancel: tuple[str, ...] = ()
    #: the container used last ("in the same basket", "there too", 放那儿, 同一个篮子)
    same_place: tuple[str, ...] = ()
    #: the same, said with a container's name ("the same basket", 同一个篮子)
    same_container: tuple[str, ...] = ()
    #: a condition on the table ("if there are no pears, …", 如果没有梨，…): checked, not ignored
    if_absent: tuple[str, ...] = ()
    #: undo verbs whose object follows ("put back the red ones")
    undo_particle: tuple[str, ...] = ()
    #: words that set two commands against each other ("… but B in Y", "…，而…")
    contrast: tuple[str, ...] = ()
    #: said after two joined objects, of each of them (苹果和梨都放…): the first one's too
    each_after: tuple[str, ...] = ()
    #: said after two joined objects, a count of the two together ("the clam and the
    #: cockle, both into …"): each keeps its own number
    together_after: tuple[str, ...] = ()
    #: one more of what was just moved, to the same place (再来一个, 再拿两个)
    one_more: tuple[str, ...] = ()
    #: a contrast that narrows what was said, not one that leaves something out ("the
    #: cherries, but only the red ones"): the last word stays, the contrast goes
    restrict: tuple[str, ...] = ()
    #: said with a part of a request, they take that part back ("forget the block",
    #: "never mind the banana", 积木不要了, 不要积木了, 积木就算了)
    withdraw: tuple[str, ...] = ()
    #: "only" before what is wanted (只要绿球): nothing else of the request stays
    only: tuple[str, ...] = ()
    #: a question of where something goes ("where should the mask go", "where do I want
    #: it", 口罩放哪儿): answered by the user in the same breath, it is their request
    where_goes: tuple[str, ...] = ()
    #: words that hold an "and" marker and are no "and" (同一个 "the same", 不同, 跟前)
    and_not: tuple[str, ...] = ()
    #: editing terms said right after an interruption point that start a self-repair
    #: ("how many baskets— no, sorry, how many plums"), and the words after them that keep
    #: only the repair of a list being said ("the pear and the fig... no, just the fig")
    repair: tuple[str, ...] = ()
    narrow: tuple[str, ...] = ()
    #: the editing term said in place of none ("... just the fig": "..., sorry, the fig")
    repair_said: str = ""
    #: question tags that close a remark ("they're green, aren't they.")
    tags: tuple[str, ...] = ()
    #: a destination pointing at a container said before the clause ("the tray— put the
    #: cheese on it"): its last word stands for that container
    pointed_goal: tuple[str, ...] = ()
    #: said after an object as a sentence of its own ("… into the box. The splint too."):
    #: one more object of the command said before it
    also_after: tuple[str, ...] = ()
    #: words that hold a "then" marker and are no "then" ("next to": a place, not "next")
    then_not: tuple[str, ...] = ()
    #: a clause opening the utterance with one of them and no destination leaves its object
    #: where it is ("leave the white mug, put the red ones in the box"): what the command
    #: after it leaves out
    leave_first: tuple[str, ...] = ()
    #: said after a thing, a sentence after a command that leaves it where it is ("the black
    #: ones can stay where they are"); read as ``leave_said`` and the thing
    stays: tuple[str, ...] = ()
    #: a wish said before the thing a ``stays`` word leaves ("I want the big one to stay"):
    #: the thing is what follows it, and it opens a sentence of its own after a command
    #: said without a pause ("… in the brown box i want the big one to stay")
    wish: tuple[str, ...] = ()
    leave_said: str = ""
    #: ending what a ``leave_first`` word leaves, where it leaves it ("leave the big one where
    #: it is", "… alone"): no more of the thing
    in_place: tuple[str, ...] = ()
    #: a landmark said as a pointer ("next to it", "beside that one") and the pointers it
    #: ends with ("it", "that one"): in "A and B next to it", the pointer is A
    pointed_landmark: tuple[str, ...] = ()
    pointers: tuple[str, ...] = ()
    #: where nouns say no number (Chinese), the count that gives each of two joined objects
    #: one when a count of the two together follows them (鸭子和梨，两个都…: 一个 each)
    one_each: tuple[str, ...] = ()
    #: what closes the frame a one-character exclusion marker opens (除…以外: without it 除
    #: is no exclusion, 删除, 除非); said with no opener (红丝带以外的丝带), it leaves out what
    #: comes before it
    frame_close: tuple[str, ...] = ()
    #: words that put the object before the verb (把红的放…): a phrase left out before a
    #: ``frame_close`` marker starts after them
    disposal: tuple[str, ...] = ()
    #: words after an excluded phrase that belong to the rest (除了杯子都…, 除了大的全…,
    #: 除了柠檬还有什么, 除了红的其他都要, 除了柠檬桌上还有什么)
    all_after: tuple[str, ...] = ()
    #: the word said before a container said before the clause where the pointer is a
    #: place word alone ("the tray at the front, put the jam there": "… the jam into the
    #: tray at the front")
    goal_into: str = ""
    #: a clause opened by one of them that names nothing of the scene is courtesy, not a
    #: condition ("if it isn't too much bother", "if I may ask"): ``dialogue.asides``
    hedges: tuple[str, ...] = ()
    #: words that join a remark to the request after a pause ("…, so could you …")
    aside_joins: tuple[str, ...] = ()
    #: the speaker as the subject that opens a clause after a pause ("The secateurs, please,
    #: dear, I've finished pruning for today"): a remark may start there
    aside_subjects: tuple[str, ...] = ()
    #: the words for the robot as a subject ("you"): a statement about it is no remark
    addressee: tuple[str, ...] = ()
    #: the lemmas of a statement's verb that give a reason beside an answer ("the left one's
    #: for the ice", "one's already in the other bucket"): ``dialogue.asides``
    reason_verbs: tuple[str, ...] = ()
    #: a statement's subjects that point at the answer itself ("it's the one on the left",
    #: "they're all at the back"): such a statement names more of it, no reason beside it
    answer_subjects: tuple[str, ...] = ()
    #: the words that say what something is for after its verb ("the left one's for
    #: fabric"): said of nothing of the scene, a reason beside a request (``dialogue.asides``)
    purposes: tuple[str, ...] = ()
    #: a statement with one of them says what is done as a rule ("It always goes in a
    #: basket."): a remark beside the request, whatever it names
    habitual: tuple[str, ...] = ()
    #: words for the speaker's own ("my eyes", "our tomatoes"): what they tell is the user's,
    #: no thing of the table unless the table has that kind (``dialogue.asides``)
    own: tuple[str, ...] = ()
    #: the words before a container that say a thing lies in it ("not the one in the
    #: basket"), not that it goes there ("into")
    held_in: tuple[str, ...] = ()
    #: what opens a statement of what the user thought or thinks they see ("I could have
    #: sworn it was silver", "It looks red to me"): beside a request, the value the robot has
    #: just said is not there, remembered, never one more thing wanted (``dialogue.asides``)
    believed: tuple[str, ...] = ()
    #: the word lemmas that deny a statement's verb ("I don't like to get up", "they won't be
    #: needing them"): what the speaker does not do or want is told, not asked for
    denials: tuple[str, ...] = ()
    #: the objects said as what is left ("the others", "the rest", 剩下的, 其他的): every loose
    #: thing of the kind said, or of the kind of what it is set against, but that
    #: (``dialogue.remainder``); ``rest_not`` are words that hold one and are none (特别的)
    rest: tuple[str, ...] = ()
    rest_not: tuple[str, ...] = ()
    #: the opener of a suggestion, said first and once (要不把…放…吧, 不如…): the request it
    #: opens (``dialogue.frames``); ``suggest_not`` are words that hold one and are none (要不然)
    suggest: tuple[str, ...] = ()
    suggest_not: tuple[str, ...] = ()
    #: a condition (``wish_open``) whose clause ends in a ``wish_close`` ("it would be good")
    #: and holds no ``wish_not_within`` (a consequence: 就) is a wish: the request it frames
    wish_open: tuple[str, ...] = ()
    wish_close: tuple[str, ...] = ()
    wish_not_within: tuple[str, ...] = ()

    def opens_with(self, text: str, phrases: Sequence[str]) -> bool:
        """``text`` starts with one of the phrases (as whole words where words are spaced)."""
        return any(s == 0 for s, _ in self.find(text.strip(), phrases))

    def find(self, text: str, phrases: Sequence[str]) -> list[tuple[int, int]]:
        """Where the phrases occur in ``text`` (lower-cased), left to right, not overlapping."""
        return [(s, e) for s, e, _ in self.matches(text, phrases)]

    def gaps(self, text: str, phrases: Sequence[str]) -> list[tuple[int, int]]:
        """The gaps of the gapped markers found ("the big pear" in "put the big pear back")."""
        return [g for _, _, g in self.matches(text, phrases) if g is not None]

    def matches(
        self, text: str, phrases: Sequence[str]
    ) -> list[tuple[int, int, tuple[int, int] | None]]:
        """Where the phrases occur (start, end, and the gap of a gapped one), left to right,
        not overlapping."""
        low = text.lower()
        spans: list[tuple[int, int, tuple[int, int] | None]] = []
        for p in phrases:
            gapped = GAP in p
            if not gapped and p not in low:
                continue  # (most phrases: no regex run for them)
            if gapped and not self.spaced:
                continue  # (no gapped markers where words are not spaced)
            found: Iterable[tuple[int, int, tuple[int, int] | None]]
            if gapped:
                found = self._gapped(low, p)
            elif self.spaced:
                found = ((m.start(), m.end(), None) for m in _whole_word(p).finditer(low))
            else:
                found = ((s, e, None) for s, e in _occurrences(low, p))
            for start, end, gap in found:
                if not any(s < end and start < e for s, e, _ in spans):
                    spans.append((start, end, gap))
        return sorted(spans, key=lambda m: m[:2])

    def _gapped(self, low: str, phrase: str) -> Iterable[tuple[int, int, tuple[int, int]]]:
        head, _, tail = (part.strip() for part in phrase.partition(GAP))
        if head not in low or tail.split()[0] not in low:
            return
        for m in _gapped_pattern(head, tail).finditer(low):
            words = m.group("gap").split()
            after = low[m.end() :].split()
            if words[-1] in self.gap_not_before or (after and after[0] in self.gap_not_after):
                continue
            yield m.start(), m.end(), m.span("gap")

    def object_after_particle(self, text: str) -> str:
        """ "put back the red ones" -> "put the red ones back": an undo verb's object said
        after its particle moves into the gap the undo markers read."""
        for s, e in self.find(text, self.undo_particle):
            verb, _, particle = text[s:e].rpartition(" ")
            tail = text[e:]
            cut = re.search(r"[,;.!?]|\b(?:and|then)\b", tail)
            obj = tail[: cut.start()] if cut else tail
            if obj.strip():
                rest = tail[len(obj) :]
                return f"{text[:s]}{verb} {obj.strip()} {particle}{rest}"
        return text

    def restricted(self, text: str) -> str:
        """ "the cherries, but only the red ones" -> "the cherries, only the red ones": a
        contrast that narrows the phrase before it is no exclusion; what follows it says
        more about the same objects.

        >>> markers("en").restricted("the cherries but only the red ones, in the basket")
        'the cherries, only the red ones, in the basket'
        """
        for s, e in reversed(self.find(text, self.restrict)):
            word = text[s:e].split()[-1] if self.spaced else text[s:e]
            text = f"{text[:s].rstrip(' ,')}, {word}{text[e:]}" if self.spaced else text
        return text

    def rest_said(self, text: str) -> list[tuple[int, int]]:
        """Where ``text`` says the objects as what is left ("the others", 剩下的)."""
        not_rest = self.find(text, self.rest_not)
        return [
            (s, e)
            for s, e in self.find(text, self.rest)
            if not any(ns <= s and e <= ne for ns, ne in not_rest)
        ]

    def says(self, text: str, phrases: Sequence[str]) -> bool:
        return bool(self.find(text, phrases))

    def unhandled_word(self, text: str) -> str | None:
        """The first meaning-changing word the robot does not act on ("unless"), if any."""
        fine = self.find(text, self.unhandled_ok)
        for s, e in self.find(text, self.unhandled):
            if not any(fs <= s and e <= fe for fs, fe in fine):
                return text[s:e]
        return None


@cache
def _whole_word(phrase: str) -> re.Pattern[str]:
    """The phrase as whole words; a phrase that starts or ends with a mark (", not") is bounded
    by that mark on that side."""
    before = r"(?<![\w'])" if re.match(r"[\w']", phrase) else ""
    after = r"(?![\w'])" if re.search(r"[\w']$", phrase) else ""
    return re.compile(before + re.escape(phrase) + after)


#: Where a marker has a gap of words ("put … back").
GAP = "…"


def without_spans(text: str, spans: Sequence[tuple[int, int]]) -> str:
    """``text`` without the parts at ``spans`` (left to right, not overlapping)."""
    out, at = [], 0
    for s, e in spans:
        out.append(text[at:s])
        at = e
    out.append(text[at:])
    joined = "".join(out)
    return " ".join(joined.split()) if " " in text else joined


@cache
def _gapped_pattern(head: str, tail: str) -> re.Pattern[str]:
    gap = rf"(?P<gap>[\w'-]+(?:\s+[\w'-]+){{0,{GAP_WORDS - 1}}}?)"
    return re.compile(rf"(?<![\w']){re.escape(head)}\s+{gap}\s+{re.escape(tail)}(?![\w'])")


def _occurrences(text: str, phrase: str) -> list[tuple[int, int]]:
    """Where ``phrase`` occurs in ``text``, left to right, not overlapping."""
    out, at = [], text.find(phrase)
    while at >= 0 and phrase:
        out.append((at, at + len(phrase)))
        at = text.find(phrase, at + len(phrase))
    return out


@cache
def markers(lang: str) -> Markers:
    """The markers of ``lang`` (an unknown language has none: nothing is split)."""
    raw = read_json_object(
        data_dir() / "lexicon" / "discourse.json", "discourse markers", DialogueError
    )
    entry = raw.get(lang, {})
    if not isinstance(entry, dict):
        raise DialogueError(f"discourse markers for {lang!r} must be an object")
    lists: dict[str, tuple[str, ...]] = {}
    for key in _KEYS:
        words = entry.get(key, [])
        if not isinstance(words, list) or not all(isinstance(w, str) for w in words):
            raise DialogueError(f"discourse markers {lang}.{key} must be a list of strings")
        lists[key] = tuple(sorted((w.lower() for w in words), key=len, reverse=True))
    return Markers(
        lang not in UNSPACED,
        lists["undo"],
        lists["what_did_you_do"],
        lists["where_did_you_put"],
        lists["except"],
        lists["all_words"],
        lists["then"],
        lists["and"],
        lists["other"],
        lists["unhandled"],
        lists["unhandled_ok"],
        lists["other_side"],
        lists["gap_not_before"],
        lists["gap_not_after"],
        lists["except_after"],
        lists["follow_up"],
        lists["cancel"],
        lists["same_place"],
        lists["same_container"],
        lists["if_absent"],
        lists["undo_particle"],
        lists["contrast"],
        lists["each_after"],
        lists["together_after"],
        lists["one_more"],
        lists["restrict"],
        lists["withdraw"],
        lists["only"],
        lists["where_goes"],
        lists["and_not"],
        lists["repair"],
        lists["narrow"],
        str((entry.get("repair") or [""])[0]),
        lists["tag"],
        lists["pointed_goal"],
        lists["also_after"],
        goal_into=str((entry.get("goal_into") or [""])[0]),
        then_not=lists["then_not"],
        leave_first=lists["leave_first"],
        stays=lists["stays"],
        wish=lists["wish"],
        in_place=lists["in_place"],
        leave_said=str((entry.get("leave_said") or [""])[0]),
        pointed_landmark=lists["pointed_landmark"],
        pointers=lists["pointers"],
        one_each=lists["one_each"],
        frame_close=lists["frame_close"],
        disposal=lists["disposal"],
        all_after=lists["all_after"],
        hedges=lists["hedge"],
        aside_joins=lists["aside_joins"],
        aside_subjects=lists["aside_subjects"],
        addressee=lists["addressee"],
        reason_verbs=lists["reason_verbs"],
        answer_subjects=lists["answer_subjects"],
        purposes=lists["purposes"],
        habitual=lists["habitual"],
        rest=lists["rest"],
        rest_not=lists["rest_not"],
        own=lists["own"],
        held_in=lists["held_in"],
        believed=lists["believed"],
        denials=lists["denials"],
        suggest=lists["suggest"],
        suggest_not=lists["suggest_not"],
        wish_open=lists["wish_open"],
        wish_close=lists["wish_close"],
        wish_not_within=lists["wish_not_within"],
    )


#: An interruption point a self-repair follows: a dash, a trailing pause, a comma, the end
#: of a sentence ("The pink coral. No, the pink shell").
_INTERRUPTION = re.compile(r"\s*(?:\u2014|\u2013|--+|\s-\s|\.\.+|\u2026|,|[.!](?=\s))[\s,]*")
#: The stronger ones (no comma): a repair may follow them with no editing term.
_BREAK_OFF = re.compile(r"\u2014|\u2013|--|\s-\s|\.\.|\u2026")


@dataclass(frozen=True)
class RepairPoint:
    """One self-repair inside an utterance: the reparandum ends at ``cut`` (where the
    interruption starts), the repair starts at ``at`` (after the editing terms); ``narrow``
    when a ``narrow`` word ("just") came before the repair."""

    cut: int
    at: int
    narrow: bool
    term: str = ""  # the last editing term said ("sorry" in "no, sorry,")


def repair_points(text: str, m: Markers) -> tuple[RepairPoint, ...]:
    """Where ``text`` breaks off and starts again: an interruption point, then one or more
    editing terms ("no, sorry,", "well,", "er,", "I mean—"), then the repair; a ``narrow`` word
    alone ("... just the fig") counts after a dash or a trailing pause. Words only, where words
    are spaced (no markers: nothing).

    >>> repair_points("how many pears— no, sorry, how many figs?", markers("en"))
    (RepairPoint(cut=14, at=27, narrow=False, term='sorry'),)
    >>> repair_points("the pear and the fig... just the fig", markers("en"))
    (RepairPoint(cut=20, at=29, narrow=True, term=''),)
    >>> repair_points("the red one, the big one", markers("en"))
    ()
    """
    if not m.spaced or not m.repair:
        return ()
    low = text.lower()
    out: list[RepairPoint] = []
    for brk in _INTERRUPTION.finditer(low):
        if brk.start() == 0 or (out and brk.start() < out[-1].at):
            continue
        at, edits, said = brk.end(), 0, ""
        while (term := _term_at(low, at, m.repair)) is not None:
            edits, said, at = edits + 1, text[at:term], term
            after = _INTERRUPTION.match(low, at)
            at = after.end() if after else len(low) - len(low[at:].lstrip())
        narrow = _term_at(low, at, m.narrow)
        if narrow is not None:
            at = len(low) - len(low[narrow:].lstrip())
        strong = _BREAK_OFF.search(low, brk.start(), brk.end()) is not None
        if (edits or (narrow is not None and strong)) and low[at:].strip(" ,.!?"):
            out.append(RepairPoint(brk.start(), at, narrow is not None, said))
    return tuple(out)


def _term_at(low: str, at: int, terms: Sequence[str]) -> int | None:
    """Where one of ``terms`` (whole words, longest first) said at ``at`` ends, if one is."""
    for t in terms:
        if low.startswith(t, at) and not re.match(r"[\w']", low[at + len(t) : at + len(t) + 1]):
            return at + len(t)
    return None


def after_tagged_remark(text: str, m: Markers) -> tuple[str, str] | None:
    """The first sentence of ``text`` closed by a question tag ("oh, they're green, aren't
    they.", "it's blue, is it —") and what follows it, when something does; None otherwise.

    >>> after_tagged_remark("Oh, they're green, aren't they. Where are the figs?", markers("en"))
    ("Oh, they're green, aren't they.", 'Where are the figs?')
    >>> after_tagged_remark("Where are the figs, then?", markers("en")) is None
    True
    """
    if not m.tags or not m.spaced:
        return None
    for end in _TAG_END.finditer(text):
        said = text[: end.start()].rstrip().lower()
        rest = text[end.end() :].strip()
        if not rest:
            return None
        for tag in m.tags:
            if said.endswith(tag) and said[: -len(tag)].rstrip().endswith(","):
                return text[: end.end()].strip(), rest
    return None


#: Where a sentence ends (a trailing pause is no end).
_SENTENCE = re.compile(r"(?<!\.)[.!?](?!\.)\s+")
#: Where a statement ends and another starts, not at a question mark (a trailing pause is no
#: end): "Put the jam on the tray. The honey too."
SENTENCE_BREAK = re.compile(r"(?<!\.)[.!](?!\.)\s+")
#: A dash that sets a part of the utterance off ("— the blue tray", " -- ").
DASH = re.compile(r"\s*[\u2014\u2013]\s*|\s+--?\s+")
#: Where a tagged remark may end: a sentence's end or a dash ("oh, it's blue, is it — the
#: blue tray, then").
_TAG_END = re.compile(rf"{_SENTENCE.pattern}|{DASH.pattern}")


@dataclass(frozen=True)
class Exclusion:
    """ "all the apples except the big one": what is wanted and what is left out."""

    main: str
    excluded: str


def exclusion_readings(
    text: str, m: Markers, verbs: frozenset[str] = frozenset(), plural: bool = False
) -> tuple[Exclusion, ...]:
    """Every way to end the excluded phrase, the longest first: "all the limes except the one
    on the far right go on the tray" may leave out "the one" or "the one on the far right"
    (the language layer tells which reading keeps a place for each part); ``verbs`` are the
    utterance's verbs, before which a phrase ends too; ``plural``: the phrase before the
    marker names several ("the oranges but not the big one"), as good as "all"."""
    first = split_exclusion(text, m, plural, verbs)
    if first is None or not m.spaced:
        return (first,) if first is not None else ()
    start, end = exclusion_markers(text, m)[0]
    head, tail = text[:start].strip(), text[end:]
    cuts = [c.start() for c in _PHRASE_END.finditer(tail)] + [len(tail)]
    cuts += [w.start() for w in re.finditer(r"\s+(\w+)", tail) if w.group(1).lower() in verbs]
    out = []
    for cut in sorted(set(cuts), reverse=True):
        excluded = tail[:cut].strip(" ,")
        if excluded:
            out.append(Exclusion(" ".join((head + " " + tail[cut:].strip()).split()), excluded))
    return tuple(out)


def split_exclusion(
    text: str, m: Markers, plural: bool = False, verbs: frozenset[str] = frozenset()
) -> Exclusion | None:
    """The wanted and the excluded part, when an exclusion marker follows (or, in Chinese,
    leads) a phrase of "all"; None when there is no exclusion. In Chinese the excluded part
    ends at a clause break, a word of "all the rest" (都, 其他) or one of ``verbs`` (the
    utterance's verbs: 试管除了红的放左边, the red ones are left out, the rest go left).

    >>> split_exclusion("put all the apples except the big one into the box", markers("en"))
    Exclusion(main='put all the apples into the box', excluded='the big one')
    >>> split_exclusion("除了大的，其他苹果都放到左边", markers("zh"))
    Exclusion(main='其他苹果都放到左边', excluded='大的')
    >>> split_exclusion("橙色的东西除了杯子都放进右边篮子", markers("zh"))
    Exclusion(main='橙色的东西都放进右边篮子', excluded='杯子')
    >>> split_exclusion("把绿苹果放进箱子，但不要那个大的", markers("zh"))
    Exclusion(main='把绿苹果放进箱子', excluded='那个大的')
    >>> split_exclusion("除了红的以外", markers("zh"))
    Exclusion(main='', excluded='红的')
    >>> split_exclusion("试管除了红的", markers("zh"))
    Exclusion(main='试管', excluded='红的')
    >>> split_exclusion("试管除了红的放左边", markers("zh"), verbs=frozenset({"放"}))
    Exclusion(main='试管放左边', excluded='红的')
    """
    found = exclusion_markers(text, m)
    if not found:
        return left_out_after(text, m)
    start, end = found[0]
    if not m.spaced and text[start:end] in m.frame_close:
        return _left_out_before(text, start, end, m, verbs)
    if m.spaced:
        leaving = (
            text[start:end].strip(" ,").lower().endswith(m.leave_first) if m.leave_first else False
        )
        said_all = m.says(text[:start], m.all_words) or m.rest_said(text[:start])
        if not (plural or leaving or said_all):
            # ("the rest, leave the big one" is as good as "all"; "the small caster goes in the
            # tray, leave the big one": what is left where it is is left out of one thing too)
            return None
        tail = text[end:]
        cut = _phrase_end(tail)
        return Exclusion(
            " ".join((text[:start].strip() + " " + tail[cut:].strip()).split()),
            tail[:cut].strip(" ,"),
        )
    rest = text[end:]
    close = m.find(rest, (*m.frame_close, "，", ",", "、", "；", "。"))
    keep = m.find(rest, m.all_after)  # 除了杯子都放进…: 都 ends the excluded part, and stays
    if keep and (not close or keep[0][0] < close[0][0]):
        close = [(keep[0][0], keep[0][0])]
    verb = min((at for v in verbs if (at := rest.find(v.lower())) > 0), default=None)
    if verb is not None and (not close or verb < close[0][0]):
        close = [(verb, verb)]
    leads = not text[:start].strip(" ，,。")  # 除了红的: an answer that only leaves out
    if not close:
        # to the end: 把绿苹果放进箱子，但不要那个大的; 试管除了红的 (said after what it
        # leaves out of, closing the utterance: the test tubes but the red ones)
        close = [(len(rest), len(rest))]
    cs, ce = close[0]
    excluded = rest[:cs].strip(" ，,。")
    main = (text[:start] + rest[ce:]).strip(" ，,。")
    if excluded and not main and leads:
        return Exclusion("", excluded)  # 除了红的(以外): the rest of what was meant
    return Exclusion(main.lstrip("，, "), excluded) if excluded and main else None


def exclusion_markers(text: str, m: Markers) -> list[tuple[int, int]]:
    """Where the exclusion markers of ``text`` are (``Markers.find`` over ``m.excepts`` and
    the ``m.frame_close`` markers, which also exclude said alone), a one-character one only
    where its frame closes."""
    said = sorted((*m.excepts, *m.frame_close), key=len, reverse=True)
    return [(s, e) for s, e in m.find(text, said) if _framed(text, s, e, m)]


def _framed(text: str, start: int, end: int, m: Markers) -> bool:
    """A marker found at ``start``..``end`` that excludes: any marker of two characters or
    more, and a one-character one only with its frame closed in the same clause (除棕色那片以外).
    """
    if m.spaced or end - start > 1:
        return True
    clause = _CLAUSES.split(text[end:], maxsplit=1)[0]
    return any(close in clause for close in m.frame_close)


_CLAUSES = re.compile(r"[，,；;。]")


def _left_out_before(
    text: str, start: int, end: int, m: Markers, verbs: frozenset[str]
) -> Exclusion | None:
    """A closing marker with no opener (红丝带以外的丝带都放进篮子, 把红的之外的拿走) leaves out
    the phrase before it, back to a ``disposal`` word (把/将), one of ``verbs`` or a clause
    break; the rest, with the thing left out of, is what is wanted.

    >>> _left_out_before("把红丝带以外的丝带放到篮子里", 4, 6, markers("zh"), frozenset({"放"}))
    Exclusion(main='把丝带放到篮子里', excluded='红丝带')
    >>> _left_out_before("红丝带以外，都放进篮子", 3, 5, markers("zh"), frozenset({"放"}))
    Exclusion(main='都放进篮子', excluded='红丝带')
    """
    head = text[:start]
    low = head.lower()
    cuts = [low.rfind(w) + len(w) for w in (*m.disposal, *verbs) if w and w.lower() in low]
    cuts += [mm.end() for mm in _CLAUSES.finditer(head)]
    # the last cut that leaves something out (a "verb" may be the end of the phrase's own
    # noun as the segmenter split it: 红丝|带)
    cut = max((c for c in cuts if head[c:].strip(" ，,。")), default=0)
    excluded = head[cut:].strip(" ，,。")
    main = (head[:cut] + text[end:].lstrip("的").lstrip(" ，,")).strip(" ，,。")
    return Exclusion(main, excluded) if excluded and main else None


#: Any punctuation that tells clauses apart (speech-to-text types none)
PUNCTUATION = re.compile(r"[,，;；。.!！?？:：]")


def left_out_after(text: str, m: Markers, kept_for: bool = False) -> Exclusion | None:
    """红苹果都放右边，中间那个不要 / 大的除外，其他都放左边: one clause that ends with a marker
    said after what it leaves out; the other clauses are what is wanted. ``kept_for``: the
    marker may be followed by what the thing is kept for (黑的那粒我留着自己钉).

    >>> left_out_after("红苹果都放右边，中间那个不要", markers("zh"))
    Exclusion(main='红苹果都放右边', excluded='中间那个')
    >>> left_out_after("扣子都放左边，黑的那粒我留着自己钉", markers("zh"), kept_for=True)
    Exclusion(main='扣子都放左边', excluded='黑的那粒我')
    """
    if m.spaced or not m.except_after:
        return None
    clauses = [c.strip() for c in _CLAUSES.split(text) if c.strip(" !！吧")]
    if len(clauses) < 2:
        return None
    for k, clause in enumerate(clauses):
        bare = clause.rstrip(" !！吧了啊")
        for marker in m.except_after:
            at = bare.find(marker) if kept_for else -1
            if at > 0:
                bare = bare[: at + len(marker)]
            head = bare.removesuffix(marker).removesuffix("就").strip()
            if bare.endswith(marker) and head:
                rest = [c for j, c in enumerate(clauses) if j != k]
                return Exclusion("，".join(rest), head)
    return None


#: Words that end an excluded English phrase ("except the big one into the box").
_PHRASE_END = re.compile(
    r"\s+(?:in|into|onto|to|on|inside|and|then|please)\b|[,.;!?]|\s*(?:-+>|=+>|[\u2192\u21d2\u27f6])"
)  # (an arrow, "the grey one -> tray", says where things go)


def _phrase_end(tail: str) -> int:
    m = _PHRASE_END.search(tail)
    return m.start() if m else len(tail)


def split_commands(text: str, m: Markers) -> tuple[str, ...]:
    """Pieces joined by a "then" marker or a clause break (", ", "；", "，"): candidates for
    several commands; the caller keeps a split only where each piece is a command.

    >>> split_commands("put the red apple left, then the green ones right", markers("en"))
    ('put the red apple left', 'the green ones right')
    """
    return tuple(p.text for p in command_pieces(text, m))


@dataclass(frozen=True)
class Piece:
    """One piece of :func:`command_pieces`; ``and_joined`` when the "then" marker before it
    holds an "and" ("A and also B into X"): put back together, the pieces are joined by "and"."""

    text: str
    and_joined: bool = False


def command_pieces(text: str, m: Markers) -> tuple[Piece, ...]:
    """The pieces of :func:`split_commands`, each with how it was joined to the one before.

    >>> command_pieces("the cup and also the mug into the box", markers("en"))[1]
    Piece(text='the mug into the box', and_joined=True)
    """
    thens = then_markers(text, m)
    cuts = [(s, e, bool(m.find(text[s:e], m.ands))) for s, e in thens]
    cuts += [(s, e, False) for s, e in _breaks(text) if not any(a <= s < b for a, b in thens)]
    cuts.sort()
    out: list[Piece] = []
    at, joined = 0, False
    for s, e, with_and in (*cuts, (len(text), len(text), False)):
        piece = text[at:s].strip(" ,，;；")
        if piece:
            out.append(Piece(piece, joined and bool(out)))
            joined = False
        joined = joined or with_and
        at = e
    return tuple(out)


def then_markers(text: str, m: Markers) -> list[tuple[int, int]]:
    """Where "then" markers join two parts of ``text``: not inside a word that holds one
    ("next to the bowl": no "next"), nor closing a phrase ("the orange one then, the fruit")."""
    held = m.find(text, m.then_not)
    return [
        (s, e)
        for s, e in m.find(text, m.then)
        if not any(a <= s < b for a, b in held) and not _closes_phrase(text, s, e, m)
    ]


def _closes_phrase(text: str, s: int, e: int, m: Markers) -> bool:
    """A "then" said at the end of a phrase, with words before it in its clause and a pause
    or the end right after it ("the orange one then, the fruit", "two then.", "the brown cake
    then — the big one"): "in that case", no second command (", after that, …" opens its
    clause: it does join two). Set off by commas after a clause of one word, it closes that
    word ("Not blue? Green, then, dear — the green stake"); after a longer clause it joins two
    ("put X in Y, then, Z in W").

    >>> _closes_phrase("Green, then, the green stake", 7, 11, markers("en"))
    True
    >>> _closes_phrase("put the cup in the box, then, the mug", 24, 28, markers("en"))
    False
    """
    if not m.spaced:
        return False
    if re.match(r"\s*(?:[,;.!?\u2014\u2013]|--?\s|$)", text[e:]) is None:
        return False
    head = text[:s].rstrip()
    before = re.split(r"[,;.!?]", head)[-1].strip()
    if before:
        return True
    if not head.endswith(","):
        return False
    return len(re.split(r"[,;.!?]", head[:-1])[-1].split()) == 1


def _breaks(text: str) -> list[tuple[int, int]]:
    return [(mm.start(), mm.end()) for mm in re.finditer(r"[,;，；]\s*(?:and\s+)?", text)]


def joined_by_and(
    text: str, m: Markers, after_thing: Callable[[str], bool] | None = None
) -> tuple[int, int] | None:
    """Where an "and" joins two phrases inside one piece (not at its start); a marker inside
    a word that is no "and" (放进同一个盒子: "the same") joins nothing, unless it opens that
    word right after a thing (``after_thing`` of the text before it: 一个苹果同一个梨, an apple
    and a pear; the same is said of what follows a verb, 放进同一个盒子).

    >>> joined_by_and("把苹果同梨放进盒子", markers("zh"))
    (3, 4)
    >>> joined_by_and("把苹果放进同一个盒子", markers("zh")) is None
    True
    >>> joined_by_and("一个苹果同一个梨", markers("zh"), lambda before: before.endswith("果"))
    (4, 5)
    """
    words = m.find(text, m.and_not)
    for s, e in m.find(text, m.ands):
        inside = [(ws, we) for ws, we in words if ws <= s and e <= we]
        opens = bool(inside) and all(ws == s for ws, _ in inside)
        if inside and not (opens and after_thing is not None and after_thing(text[:s])):
            continue
        if text[:s].strip() and text[e:].strip():
            return s, e
    return None
