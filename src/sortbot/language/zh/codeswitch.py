"""English words said inside a Chinese sentence (code-switching: 把那个 red 的杯子放 box 里,
白泥团全部 move 到左边, 右边的 bucket).

Each English word of a sentence that has Chinese in it is read as the English language layer
reads it (its lexicon, WordNet, its sorting verbs) and said as the Chinese word of the same
meaning before the Chinese reading starts; a word it gives no meaning to, or a scene's own
English name (mug, tile on an English-valued map), is kept as said.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from sortbot.language.text import is_han

#: One English word: letters, an inner apostrophe or hyphen (don't, t-shirt).
_WORD = re.compile(r"[A-Za-z]+(?:['-][A-Za-z]+)*")
#: Blanks between a Chinese character and a word put in its place (放 box 里 -> 放盒子里).
_BLANKS = " \t"


def read_english(text: str, meaning: Callable[[str], str | None]) -> str:
    """``text`` with each English word ``meaning`` gives a Chinese word for said as that word,
    the blanks that set it apart from Chinese characters dropped; a text without Chinese (an
    English answer, OK) is left alone.

    >>> read_english("把 red 的放 box 里", {"red": "红色", "box": "盒子"}.get)
    '把红色的放盒子里'
    >>> read_english("ok", {"ok": "好"}.get)
    'ok'
    """
    if not any(is_han(ch) for ch in text) or not _WORD.search(text):
        return text
    out: list[str] = []
    at = 0
    for m in _WORD.finditer(text):
        said = meaning(m.group())
        if said is None:
            continue
        before = text[at : m.start()]
        if is_han(said):
            before = _trimmed_end(before)
        out.append(before)
        out.append(said)
        at = m.end()
        if is_han(said):
            at = _after_blanks(text, at)
    return "".join(out) + text[at:] if out else text


def _trimmed_end(stretch: str) -> str:
    """``stretch`` without the blanks it ends with, when a Chinese character comes before them."""
    kept = stretch.rstrip(_BLANKS)
    return kept if kept and is_han(kept[-1]) else stretch


def _after_blanks(text: str, at: int) -> int:
    """The offset past the blanks at ``at``, when a Chinese character follows them."""
    end = at
    while end < len(text) and text[end] in _BLANKS:
        end += 1
    return end if end < len(text) and is_han(text[end]) else at
