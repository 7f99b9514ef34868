"""留N个: a count said after a keeping verb (``keep_counted``: 留, 留下) leaves that many of the
things named where they are, and the rest are taken (寿司留2个，其他全部放托盘: all the sushi but
two; 恐龙留1个，其他的收一哈). The count is read apart, so it is never taken for the number to
move; the dialogue takes every one that fits but those (``Parse.keep``)."""

from __future__ import annotations

import re
from collections.abc import Collection

from sortbot.language.zh.numerals import parse_number

_NUMERAL = r"[0-9]+|[零〇一二两俩三仨四五六七八九十百]+"
#: Words before a keeping verb that deny it (不留, 别留下, 一个都不留 is every one).
_DENIED = ("不", "别", "没", "莫", "甭")


def read_kept(
    text: str, keep_words: Collection[str], measure_words: Collection[str]
) -> tuple[str, int] | None:
    """``text`` without the kept count, and the count; ``None`` when none is said.

    >>> read_kept("寿司留2个，其他全部放托盘头。", {"留", "留下"}, {"个"})
    ('寿司，其他全部放托盘头。', 2)
    >>> read_kept("留下两个，剩下的收起来", {"留", "留下"}, {"个"})
    ('剩下的收起来', 2)
    >>> read_kept("一个都不留", {"留"}, {"个"}) is None
    True
    """
    if not keep_words or not measure_words:
        return None
    verbs = "|".join(re.escape(w) for w in sorted(keep_words, key=len, reverse=True))
    measures = "|".join(re.escape(w) for w in sorted(measure_words, key=len, reverse=True))
    pattern = re.compile(f"(?:{verbs})\\s*({_NUMERAL})\\s*(?:{measures})")
    for m in pattern.finditer(text):
        if text[: m.start()].endswith(_DENIED):
            continue
        count = parse_number(m.group(1))
        if count is None or count <= 0:
            continue
        before, after = text[: m.start()].rstrip(" "), text[m.end() :].lstrip(" ")
        if not before:
            after = after.lstrip(" ,，、")  # 留下两个，剩下的…: nothing said before it
        elif after[:1] in ",，、" and before[-1:] in ",，、":
            after = after[1:]
        return before + after, count
    return None
