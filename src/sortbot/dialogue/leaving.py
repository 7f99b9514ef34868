"""A sentence said after a whole command that leaves a thing where it is (issue 9 §1,
heldout28: "Put all the screws in the left bin. Leave the black ones.", "… The black ones can
stay where they are."): what the command leaves out, never one more thing to move. Said when the
command already leaves that thing out ("all the screws except the black ones …"), it only says
so again.
"""

from __future__ import annotations

import re

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.discourse import Markers, split_exclusion
from sortbot.language.base import Mention

#: Where a sentence (or a clause) ends and another starts; a trailing pause is no end.
_BREAK = re.compile(r"(?<!\.)[.!?;,](?!\.)\s+")


class Leaving(SessionCore):
    """Reading a thing left where it is, said after the command."""

    def _leave_said_after(self, text: str, m: Markers) -> str:
        """ "Put all the screws in the left bin. The black ones can stay where they are." ->
        "Put all the screws in the left bin, leave the black ones": the last sentence (or
        clause), when it leaves a thing where it is (it opens with a ``leave_first`` word, or
        says the thing and then a ``stays`` word) and names nowhere else for it, after a
        whole command. When the command leaves that thing out already, the sentence goes."""
        if not m.spaced:
            return text
        # (a sentence opened by a wish, with no pause before it, starts where the wish does)
        cuts = [(c.start(), c.end()) for c in _BREAK.finditer(text)]
        cuts += [(s, s) for s, _ in m.find(text, m.wish) if s > 0]
        for start, end in sorted(cuts):
            head, rest = text[:start].strip(), text[end:].strip()
            if _BREAK.search(rest) or not self._is_command(head, whole=True):
                continue
            if self._rest_stays(rest.rstrip(" .!"), m):
                return head  # "…, the rest can stay": what the command leaves out already
            left = self._left_where_it_is(rest.rstrip(" .!"), m)
            if left is None:
                continue
            restated = split_exclusion(head, m)
            if restated is not None and _same_thing(self._lp(restated.excluded).obj, left):
                return head  # "… except the black ones …. The black ones can stay."
            thing = _stays(rest.rstrip(" .!"), m)
            said = rest.rstrip(" .!")
            said = _without_in_place(said, m) if thing is None else f"{m.leave_said} {thing}"
            return f"{head.rstrip(' .!?')}, {said[:1].lower()}{said[1:]}"
        return text

    def _rest_stays(self, said: str, m: Markers) -> bool:
        """The sentence leaves what is left where it is ("the rest can stay", "leave the
        others"): the thing it leaves is said as what is left and as nothing else."""
        thing = _thing_left(said, m)
        if thing is None or not m.rest_said(thing):
            return False
        p = self._lp(thing)
        return p.obj.empty and p.interrogative is None

    def _left_where_it_is(self, said: str, m: Markers) -> Mention | None:
        """The thing a sentence leaves where it is ("leave the black ones", "the black ones
        can stay where they are"), or None."""
        thing = _thing_left(said, m)
        if thing is None:
            return None
        p = self._lp(thing)
        if p.obj.empty or p.interrogative is not None or (not p.dest.empty and p.dest != p.obj):
            return None  # ("leave it in the box": where it goes)
        o = p.obj
        if not (o.name or o.names or o.color or o.size or o.location or o.row):
            return None  # ("… so it stays dry": no thing told apart)
        return o


def _thing_left(said: str, m: Markers) -> str | None:
    """What a sentence leaves where it is: the thing before its ``stays`` word ("the black ones
    can stay"), or all it says after a ``leave_first`` word ("leave the black ones where they
    are" -> "leave the black ones"); None when it leaves nothing."""
    thing = _stays(said, m)
    if thing is None and m.opens_with(said, m.leave_first):
        thing = _without_in_place(said, m)
    return thing


def _without_in_place(said: str, m: Markers) -> str:
    """ "leave the big one where it is" -> "leave the big one": where it is left says nothing
    more of the thing."""
    low = said.lower()
    for tail in m.in_place:  # (the longest first)
        if low.endswith(" " + tail) and len(low) > len(tail) + 1:
            return said[: len(said) - len(tail)].rstrip(" ,")
    return said


def _stays(said: str, m: Markers) -> str | None:
    """The thing said before a ``stays`` word ("the black ones" of "the black ones can stay
    where they are"), or None."""
    found = m.find(said, m.stays)
    if not found or found[0][0] == 0:
        return None
    thing = said[: found[0][0]].strip()
    wished = m.find(thing, m.wish)
    if wished and wished[0][0] == 0:
        thing = thing[wished[0][1] :].strip()  # "I want the big one to stay": the big one
    return thing or None


def _same_thing(a: Mention, b: Mention) -> bool:
    """Two phrases that tell the same things apart the same way ("the black ones", "the black
    screws"): what one of them says of its things the other says the same or not at all."""
    told = False
    for x, y in ((a.color, b.color), (a.size, b.size), (a.location, b.location),
                 (a.name, b.name), (a.rank, b.rank), (a.row, b.row)):  # fmt: skip
        if x is not None and y is not None:
            if x != y:
                return False
            told = True
    return told
