"""Chinese and Arabic numerals with measure words (``三个``, ``两颗``, ``2个``, ``十二``)."""

from __future__ import annotations

from collections.abc import Collection
from typing import Literal

_DIGITS = {
    "零": 0, "〇": 0, "一": 1, "壹": 1, "二": 2, "两": 2, "俩": 2, "贰": 2, "三": 3, "仨": 3,
    "叁": 3, "四": 4, "五": 5, "六": 6, "七": 7, "八": 8, "九": 9,
}  # fmt: skip
_UNITS = {"十": 10, "拾": 10, "百": 100, "千": 1000}
#: Largest quantity taken literally (anything bigger is noise, not a request).
MAX_QUANTITY = 1000

Reading = int | Literal["vague", "question"]


def parse_number(text: str) -> int | None:
    """The value of a numeral, or ``None`` when ``text`` is not one.

    >>> [parse_number(s) for s in ("三", "两", "十", "十二", "二十一", "一百零五", "12", "三个")]
    [3, 2, 10, 12, 21, 105, 12, None]
    """
    if not text:
        return None
    if text.isascii() and text.isdigit():
        return int(text) if len(text) <= 6 else None
    total, current, seen_unit = 0, None, False
    for ch in text:
        if ch in _DIGITS:
            if current is not None and current != 0:
                return None  # "三四" is a range, not a number
            current = _DIGITS[ch]
        elif ch in _UNITS:
            total += (1 if current is None else current) * _UNITS[ch]
            current, seen_unit = None, True
        else:
            return None
    if not seen_unit and len(text) > 1 and not all(ch in "零〇" for ch in text[:-1]):
        return None
    return total + (current or 0)


def read_quantity(text: str, measure_words: Collection[str]) -> Reading | None:
    """Read a token as a count: ``三个`` -> 3, ``几个`` -> "question", ``十几个`` -> "vague".

    >>> mw = {"个", "颗"}
    >>> [read_quantity(s, mw) for s in ("三个", "两颗", "2个", "几个", "十几个", "一", "第一个", "个")]
    [3, 2, 2, 'question', 'vague', 1, None, None]
    """
    stem = text
    for mw in sorted(measure_words, key=len, reverse=True):
        if len(stem) > len(mw) and stem.endswith(mw):
            stem = stem[: -len(mw)]
            break
    if stem in ("几", "多少"):
        return "question"
    if "几" in stem or stem.startswith("好几"):
        rest = stem.replace("好几", "").replace("几", "")
        if rest == "" or parse_number(rest) is not None:
            return "vague"
        return None
    value = parse_number(stem)
    if value is None or value <= 0 or value > MAX_QUANTITY:
        return None
    return value
