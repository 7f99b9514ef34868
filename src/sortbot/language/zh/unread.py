"""Chinese modifiers the robot cannot read, said of the object (issue 9, charter: a word that
changes the meaning is said back, never ignored): 闪亮的杯子, 那个旧杯子, 闪亮的那个. Such a
word may be what picks one thing out of several, so the dialogue says it back
(:attr:`sortbot.language.base.Parse.unread`) instead of dropping it.

A word counts when it is one the parse could not read (``unknown``) and it stands before the
object's own noun, a word for any thing (东西) or, with no noun, before 的 or a demonstrative
that ends the phrase (闪亮的那个: "the shiny one"); between the two only 的, demonstratives,
measure words, numerals, degree words and other attributes may come; a verb, or a word
right after a numeral (半打: half a dozen), is none. A word after a placing
verb or marker (放进闪亮的盒子) describes the destination, not the object.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from sortbot.language.base import Token
from sortbot.language.zh.labels import L, Label

#: Labels that may stand between a modifier and its noun (闪亮|的|那个|杯子, 旧|两个|杯子).
_BETWEEN = frozenset({L.DE, L.DEM, L.MW, L.NUM, L.DEG})
#: Parts of speech a modifier the robot cannot read may have (闪亮 ADJ, 塑料 NOUN).
_MODIFIER_POS = frozenset({"ADJ", "NOUN", "X"})
#: Labels after which a phrase names the destination (放进|闪亮的盒子, 放到|…).
_TO_DEST = frozenset({L.TO, L.PUT})


def unread_modifiers(
    tokens: Sequence[Token],
    labels: Sequence[Label],
    unknown: Sequence[str],
    heads: frozenset[str],
    attribute: Callable[[str], bool],
) -> tuple[str, ...]:
    """The words of ``unknown`` said as modifiers of the object: before a token of ``heads``
    (the object's noun as said: 杯子, 东西) or, when the object has no noun (``heads``
    empty), before a phrase-ending 的 / demonstrative.

    >>> t = [Token("把", "把", "ADP"), Token("闪亮", "闪亮", "ADJ"), Token("的", "的", "PART"),
    ...      Token("杯子", "杯子", "NOUN"), Token("放进", "放进", "VERB"), Token("盒子", "盒子", "NOUN")]
    >>> labs = [Label(L.BA), Label(L.WORD), Label(L.DE), Label(L.WORD), Label(L.PUT, dest=True),
    ...         Label(L.WORD)]
    >>> unread_modifiers(t, labs, ["闪亮"], frozenset({"杯子"}), lambda w: False)
    ('闪亮',)
    >>> unread_modifiers(t, labs, ["闪亮"], frozenset({"盒子"}), lambda w: False)
    ()
    """
    if not unknown:
        return ()
    said = set(unknown)
    out: list[str] = []
    n = len(tokens)
    for i, (t, lab) in enumerate(zip(tokens, labels, strict=True)):
        if t.text not in said or t.text in out or lab.label is not L.WORD or lab.negated:
            continue
        if t.pos not in _MODIFIER_POS or (i > 0 and _bare_numeral(tokens[i - 1], labels[i - 1])):
            continue  # 那半打晾衣夹: a verb, or the measure of a bare numeral, is no modifier
        j, bridged = i + 1, False
        while j < n and _between(tokens[j], labels[j], said, attribute):
            bridged = bridged or labels[j].label in (L.DE, L.DEM)
            j += 1
        head = tokens[j] if j < n else None
        if head is not None and labels[j].label is L.WORD:
            if not ({head.text, head.lemma} & heads):
                continue
        elif not bridged or heads:
            continue  # 闪亮放进…: no 的, no noun; 杯子轻轻的放: the object has its noun
        k = i - 1
        while k >= 0 and _between(tokens[k], labels[k], said, attribute):
            k -= 1
        if k >= 0 and labels[k].label in _TO_DEST:
            continue  # 放进闪亮的盒子: the destination's
        out.append(t.text)
    return tuple(out)


def _bare_numeral(t: Token, lab: Label) -> bool:
    """A numeral with no measure word of its own (半, 两, 十二): the word after it is its measure."""
    return lab.label is L.NUM and all(ch in _NUMERALS for ch in t.text)


_NUMERALS = frozenset("零〇一二两三四五六七八九十百千万半几0123456789")


def _between(t: Token, lab: Label, said: set[str], attribute: Callable[[str], bool]) -> bool:
    if lab.negated:
        return False
    if lab.label in _BETWEEN:
        return True
    return lab.label is L.WORD and (t.text in said or attribute(t.lemma))
