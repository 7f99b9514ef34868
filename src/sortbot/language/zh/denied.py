"""A command denied at the opening of the utterance (issue 9 §2, as English's "don't put the
orange in the box" is read): 不要把大苹果放左边, 别把绿苹果拿走 move nothing, the robot says it will
not; 不要把大苹果放左边，放右边 / …，把它放右边 is the same object, put where the clause after it
says. A negation is never dropped so that the command under it is carried out.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sortbot.language.zh.labels import L, Label

#: What may stand before the negator (请, 你, 千万 as words of their own).
_BEFORE = frozenset({L.QUAL, L.FUNC})
#: What an object phrase between 把 and the verb is made of (大苹果, 左边那个红的, 这俩).
_OBJECT = frozenset({L.WORD, L.DE, L.DEM, L.MW, L.NUM, L.DEG, L.POST, L.ALL, L.QUAL})


@dataclass(frozen=True)
class Denied:
    """The denied command's object phrase and what is said after its clause."""

    obj: str
    after: str


def denied_command(texts: Sequence[str], labels: Sequence[Label]) -> Denied | None:
    """The command the utterance opens by denying (a negator, 把 and an object phrase, a
    sorting verb, up to the clause's end), or None.

    >>> from sortbot.language.zh.labels import Label as B
    >>> said = ["不要", "把", "大", "苹果", "放", "左边", "，", "放", "右边"]
    >>> marks = [L.NEG, L.BA, L.WORD, L.WORD, L.PUT, L.WORD, L.PUNCT, L.PUT, L.WORD]
    >>> denied_command(said, [B(m) for m in marks])
    Denied(obj='大苹果', after='放右边')
    """
    i = 0
    while i < len(labels) and labels[i].label in _BEFORE:
        i += 1
    if i + 2 >= len(labels) or labels[i].label is not L.NEG or labels[i + 1].label is not L.BA:
        return None
    start = j = i + 2
    while j < len(labels) and labels[j].label in _OBJECT:
        j += 1
    if j == start or j >= len(labels) or labels[j].label not in (L.PUT, L.PICK):
        return None
    end = j
    while end < len(labels) and labels[end].label is not L.PUNCT:
        end += 1
    return Denied("".join(texts[start:j]), "".join(texts[end + 1 :]).strip())
