"""Regional characters that stand for the particle 的 between a modifier and what it modifies
(Wu 个: 红个吸管, 右边个托盘, 台子上个信, 黑个那只), read wherever jieba cuts them.

The same character is a measure word after a number or a pointing word (两个, 这个, 拿个) and,
with no noun after it, "that one" (黑色个: the ``alone`` words of ``zh.json``); only the
modifier before it and the noun after it make it 的, so those readings stay.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass


@dataclass(frozen=True)
class ParticleContext:
    """What :func:`read_particles` asks of the language layer about the text around one."""

    #: a colour, size or place (红, 大, 右边), or a postposition after a noun (台子上), ends at
    #: this offset of the text
    modifier_ends: Callable[[str, int], bool]
    #: the text starts with a noun phrase's head or its pointing (吸管, 信, 那只, 两只)
    opens_noun: Callable[[str], bool]
    #: the character at this offset is part of a word of its own: a regional word (当中个 is
    #: 中间的, 伊个 那个) or a word it starts whose rest names nothing of the scene (个子)
    in_word: Callable[[str, int], bool]


def read_particles(text: str, marks: Mapping[str, str], ctx: ParticleContext) -> str:
    """``text`` with each character of ``marks`` read as the word it stands for where a
    modifier ends right before it and a noun phrase follows.

    >>> ctx = ParticleContext(
    ...     lambda s, i: s[i - 1] in "红大" or s[i - 2 : i] == "右边",
    ...     lambda s: s[:1] in ("吸", "那", "托", "信"),
    ...     lambda s, i: s[i : i + 2] == "个子",
    ... )
    >>> read_particles("红个吸管，放右边个托盘", {"个": "的"}, ctx)
    '红的吸管，放右边的托盘'
    >>> read_particles("两个吸管、大个子、红个。", {"个": "的"}, ctx)
    '两个吸管、大个子、红个。'
    """
    if not any(ch in marks for ch in text):
        return text
    out = list(text)
    for i, ch in enumerate(text):
        meant = marks.get(ch)
        if meant is None or i == 0 or not ctx.modifier_ends(text, i):
            continue
        if ctx.opens_noun(text[i + 1 :]) and not ctx.in_word(text, i):
            out[i] = meant
    return "".join(out)
