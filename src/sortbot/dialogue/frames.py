"""Request frames read before the words that would change the meaning (issue 9): a
suggestion opener said first (要不把红杯子放托盘里吧 "how about …") and a wish said as a
condition with nothing but "it would be good" after it (要是能把红杯子放进托盘就好了) are the
polite frame of the request inside them, no 'or' and no condition to say back. The words are
data (``discourse.json``: ``suggest``, ``wish_open``, ``wish_close``); a language without them
keeps its text."""

from __future__ import annotations

import re

from sortbot.dialogue.discourse import Markers

#: What ends a sentence, and what may open one before a suggestion opener.
_SENTENCE_END = re.compile(r"[。！？!?]|\.(?:\s|$)")
_LEADING = " ,，、。.!！?？~～…\u2014"
#: Particles that may close a wish after its close (就好了啊, 该多好呀).
_TRAILING = " ,，~～…啊呀啦哦嘛呢吧"


def suggestion_opened(text: str, m: Markers) -> str:
    """The request a suggestion opener said at the start and only once opens, without it;
    said twice (要么…要么…) it is "either … or", and stays.

    >>> from sortbot.dialogue.discourse import markers
    >>> suggestion_opened("要不把红杯子放托盘里吧？", markers("zh"))
    '把红杯子放托盘里吧？'
    >>> suggestion_opened("要么放篮子里，要么放盒子里", markers("zh"))
    '要么放篮子里，要么放盒子里'
    >>> suggestion_opened("要不然放盒子里", markers("zh"))
    '要不然放盒子里'
    """
    held = m.find(text, m.suggest_not)
    found = [(s, e) for s, e in m.find(text, m.suggest) if not _within((s, e), held)]
    if len(found) != 1:
        return text
    s, e = found[0]
    if text[:s].strip(_LEADING):
        return text  # (放篮子里吧，要不放盒子里: "or else", said after a request)
    return text[e:].lstrip(_LEADING)


def wish_granted(text: str, m: Markers) -> str:
    """Each wish of ``text`` (a condition whose clause ends in "it would be good" and holds
    no consequence of its own) as the request it wishes for.

    >>> from sortbot.dialogue.discourse import markers
    >>> wish_granted("要是能把红杯子放进托盘就好了。", markers("zh"))
    '把红杯子放进托盘。'
    >>> wish_granted("如果托盘是空的就把红杯子放进去就好了", markers("zh"))
    '如果托盘是空的就把红杯子放进去就好了'
    """
    for s, e in reversed(m.find(text, m.wish_open)):
        brk = _SENTENCE_END.search(text, e)
        end = brk.start() if brk else len(text)
        clause = text[e:end].rstrip(_TRAILING)
        close = next((c for c in m.wish_close if clause.endswith(c)), None)
        if close is None:
            continue
        wished = clause[: len(clause) - len(close)].rstrip(" ,，")
        if not wished or re.search(r"[,，;；]", wished) or m.find(wished, m.wish_not_within):
            continue  # (如果托盘空了，就…: a condition and what it governs)
        text = text[:s] + wished + text[end:]
    return text


def _within(span: tuple[int, int], spans: list[tuple[int, int]]) -> bool:
    return any(s <= span[0] and span[1] <= e for s, e in spans)
