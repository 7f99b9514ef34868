"""Chinese modifiers under negation (issue 9 §2): 不是白色的罐子 "the jars that are not white",
有几个不是红的杯子, 把非白色的罐子放进盒子. The negated colour or size before 的 and a noun of the
scene is cut out of the text and read as what the phrase leaves out, as English's "the jars
that aren't white" is (``language.en.negated``): the jars, never the white ones, and never
every jar as if 不是 were not said.

Said at the opening of a clause that asks nothing (不是白色的罐子，是红色的: a correction), the
negation is left to the slot reader; so is one with no noun after 的 (罐子不是白色的, 不是大的那个).

A word the robot said echoed after 什么 / 啥 as a clause of its own, with more said after it
(什么红的，银的 / Tianjin 嘛红的，银的 "red? no: silver"), rejects that word: it reads as 不是红的,
never as a question about red things.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from sortbot.language.base import Mention

#: 不是 / 并非 / 非 + a short attribute + 的, before what follows.
_NEGATED = re.compile(r"(?:不是|并非|非)(?P<what>[^\s，。,.？?！!、；;的]{1,4})的")
#: A sentence that asks (a question mark or a question word).
_ASKS = re.compile(r"[？?]|几|多少|哪|什么|啥")
_OPENS = "，。,.；;！!？?：:"

#: 什么 / 啥 + a short word + 的 and maybe a particle, as the utterance's first clause.
_ECHOED = re.compile(
    r"^(?P<q>什么|啥子|啥)(?P<what>[^\s，。,.？?！!、；;的]{1,4})(?P<de>的)?(?:呀|啊|呢)?[，,、]\s*(?=\S)"
)

#: What an attribute word says: its colour and size (None: it is no attribute).
Attributes = Callable[[str], Mention | None]


def cut_negated_modifiers(
    text: str, attributes: Attributes, names_thing: Callable[[str], bool]
) -> tuple[str, tuple[Mention, ...]]:
    """The text without its negated modifiers, and what each leaves out.

    >>> def attrs(w):
    ...     return Mention(color="white") if w in ("白", "白色") else None
    >>> def thing(w):
    ...     return w.startswith("罐子")
    >>> cut_negated_modifiers("有几个不是白色的罐子？", attrs, thing)
    ('有几个罐子？', (Mention(...color='white'...),))
    >>> cut_negated_modifiers("不是白色的罐子，是红色的", attrs, thing)[1]
    ()
    >>> cut_negated_modifiers("罐子不是白色的", attrs, thing)[1]
    ()
    """
    asks = bool(_ASKS.search(text))
    out, found, cut = "", [], 0
    for m in _NEGATED.finditer(text):
        before = text[: m.start()].rstrip()
        if not asks and (not before or before[-1] in _OPENS):
            continue  # 不是白色的罐子，是红色的: what was said is corrected, not described
        what = attributes(m.group("what"))
        rest = text[m.end() :]
        if what is None or not any(names_thing(rest[:n]) for n in range(1, 5)):
            continue
        out += text[cut : m.start()]
        found.append(what)
        cut = m.end()
    if not found:
        return text, ()
    return out + text[cut:], tuple(found)


def echoes_rejected(text: str, attribute: Callable[[str], bool]) -> str:
    """``text`` with an echoed word rejected at its opening read as 不是 (什么红的，银的 ->
    不是红的，银的); any other text as it is.

    >>> def attr(w):
    ...     return w in ("红", "大", "左边")
    >>> echoes_rejected("什么红的，银的，小的那个", attr)
    '不是红的，银的，小的那个'
    >>> echoes_rejected("啥大的呀，小的", attr)
    '不是大的，小的'
    >>> echoes_rejected("什么红的？", attr)
    '什么红的？'
    >>> echoes_rejected("什么东西，放盒子里", attr)
    '什么东西，放盒子里'
    """
    m = _ECHOED.match(text)
    if m is None or not attribute(m.group("what")):
        return text
    return f"不是{m.group('what')}的，{text[m.end() :]}"
