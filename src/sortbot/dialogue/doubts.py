"""A doubt the user settles aloud in mid-sentence (issue 9 §1, heldout28: older users who
think as they speak): "the small green canister — oh, or is it blue? No, no, it's green —
could you put it …", "put the blue stencil — oh, it's green, isn't it — into the yellow box".

An interruption between two dashes, right after the thing it is about, made only of what the
user says it is ("it's green"), questions about that ("or is it blue?"), question tags and
fillers ("oh", "no, no"), says what the thing is: the last such statement restates the word
of the phrase before it that it doubted (the colour of "the small green canister"), else it is
a self-repair of that phrase ("— sorry, green —"). Its "or" asks the robot nothing.
"""

from __future__ import annotations

import re
from itertools import pairwise

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.discourse import DASH, Markers
from sortbot.dialogue.rules import has_content

#: Where a clause of the interruption ends.
_CLAUSE = re.compile(r"[,.;!?]+")
#: "it's green", "they are the blue ones": what the user says the thing is.
_STATED = re.compile(r"^(?:it|they|that)\s*(?:'s|'re|\s+is|\s+are)\s+(?P<what>.+)$")
#: "or is it blue", "is it the blue one": a question about what it is.
_ASKED = re.compile(r"^(?:or\s+)?(?:is|are)\s+(?:it|they|that)\s+.+$")


class Doubts(SessionCore):
    """Reading a doubt the user settles in mid-sentence."""

    def _doubt_settled(self, text: str, m: Markers) -> str:
        """The text with a settled doubt said as the self-repair it is ("the canister — oh,
        or is it blue? No, no, it's green — …" -> "the canister — sorry, green — …")."""
        if not m.spaced or not m.repair_said:
            return text
        dashes = list(DASH.finditer(text))
        for first, second in pairwise(dashes):
            if not text[: first.start()].strip():
                continue
            settled = self._settled(text[first.end() : second.start()], m)
            if settled is None:
                continue
            head, tail = text[: first.start()], text[second.end() :]
            said = self._doubted_word_settled(head, settled)
            if said is not None:
                return f"{said} \u2014 {tail}"  # the word it doubted, said as settled
            return f"{head} \u2014 {m.repair_said}, {settled} \u2014 {tail}"
        return text

    def _doubted_word_settled(self, head: str, settled: str) -> str | None:
        """``head`` with its last word of the settled attribute's kind (a colour, a size)
        replaced by the settled one ("the small green canister", "blue" -> "the small blue
        canister"), so the rest of the phrase stays; None when it has no such word."""
        new = self._lp(settled).obj
        words = head.split()
        for k in range(len(words) - 1, -1, -1):
            old = self._lp(words[k].strip(",;:")).obj
            if (new.color and old.color) or (new.size and old.size and not new.color):
                return " ".join([*words[:k], settled, *words[k + 1 :]])
        return None

    def _settled(self, said: str, m: Markers) -> str | None:
        """What an interruption says the thing is, when it says nothing else; or None."""
        what = None
        for clause in (c.strip() for c in _CLAUSE.split(said.lower())):
            if not clause or clause in m.tags:
                continue
            stated = _STATED.match(clause)
            if stated is not None:
                what = stated.group("what")
                p = self._lp(what)
                if not (p.obj.color or p.obj.size) or p.obj.name or p.obj.names:
                    return None  # ("it's for the drainpipe", "it's the jar": no attribute)
                if not p.dest.empty and p.dest != p.obj:
                    return None
                continue
            if _ASKED.match(clause):
                continue
            if has_content(self._lp(clause)) or self._lp(clause).sort_cue:
                return None  # ("oh, and the lid", "put it there": more of the request)
        return what
