"""Typing slips of a pinyin input method: one character picked for a homophone (茶叶灌 for
茶叶罐, 做边 for 左边, 摇控器 for 遥控器).

A run of characters that is no word is read as the word the robot knows (the lexicon, the word
lists, the scene's names) that sounds the same, tones aside, and differs in exactly one
character, when exactly one such word exists. A known word is never changed, nor a run that
cuts across a word (色篮 in 蓝色篮子, 白数 in 白数据线, 拿两 in 拿两个) unless that word is only
the run's last character and a postposition after it (拖盘头: jieba's 盘头 "hair bun" is 托盘
and 头 "in it"), nor a character that is a word of ours by itself (拿 in 拿几个 stays, though
哪几个 sounds the same) unless a nominal suffix follows it (蓝子 for 篮子: 子 makes no noun of
a colour). A run jieba's dictionary holds is read again only when the word it
sounds like is far more common (its corpus has 摇控器 3 times, 遥控器 43): the slip is
then the likelier reading by a wide margin, as a noisy channel would say.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sortbot.language.text import is_han

#: Longest and shortest run read again (a name of one character is too easily misheard).
LONGEST, SHORTEST = 4, 2
#: How much more common than a dictionary word its homophone must be to be read instead.
MORE_COMMON = 10


@dataclass(frozen=True)
class Repair:
    """``said`` at ``start`` of the text, read as ``meant``."""

    start: int
    said: str
    meant: str


@dataclass(frozen=True)
class Words:
    """What a repair asks of the language: ``known``, a word the robot understands; ``freq``,
    a word's count in jieba's dictionary (0 when it holds none); ``homophones``, the characters
    read like one; ``real``, a word of a curated dictionary (CC-CEDICT), never a slip;
    ``tail``, a word said after a noun (里, 上, southwestern 头) that a dictionary word may
    have glued to a slip's last character; ``suffix``, a nominal suffix (子, 儿)."""

    known: Callable[[str], bool]
    freq: Callable[[str], int]
    homophones: Callable[[str], frozenset[str]]
    real: Callable[[str], bool] = lambda run: False
    tail: Callable[[str], bool] = lambda word: False
    suffix: Callable[[str], bool] = lambda ch: False


def repair(text: str, words: Words) -> tuple[str, tuple[Repair, ...]]:
    """``text`` with each slip read as the word meant, and the repairs made.

    >>> ours = {"左边", "盒子"}
    >>> sounds = {"做": frozenset("左作"), "和": frozenset("盒河")}
    >>> w = Words(ours.__contains__, lambda w: 0, lambda ch: sounds.get(ch, frozenset()))
    >>> repair("放做边的和子里", w)[0]
    '放左边的盒子里'
    """
    covered = _word_spans(text, lambda w: words.known(w) or words.freq(w) > 0)
    out, repairs, i = [], [], 0
    while i < len(text):
        found = _slip_at(text, i, covered, words)
        if found is None:
            out.append(text[i])
            i += 1
            continue
        repairs.append(Repair(i, text[i : i + len(found)], found))
        out.append(found)
        i += len(found)
    return "".join(out), tuple(repairs)


def _word_spans(text: str, is_word: Callable[[str], bool]) -> list[tuple[int, int]]:
    return [
        (i, i + n)
        for n in range(SHORTEST, LONGEST + 2)
        for i in range(len(text) - n + 1)
        if is_word(text[i : i + n])
    ]


def _crosses(a: int, b: int, start: int, end: int, text: str, words: Words) -> bool:
    """The word at ``a:b`` cuts across the run ``start:end``: it overlaps it, is not inside
    it, and is not the run's end with a postposition after it (盘头 of 拖盘头)."""
    if b <= start or end <= a or (start <= a and b <= end):
        return False
    return not (start < a < end < b and not words.known(text[a:b]) and words.tail(text[end:b]))


def _before_suffix(run: str, k: int, words: Words) -> bool:
    """Character ``k`` of a two-character run, a word of ours by itself, stands before a
    nominal suffix (蓝子: 蓝 "blue" + 子): a suffix makes a noun of a noun, never of a colour
    or a verb, so that character is open to a slip too (蓝子 for 篮子)."""
    return len(run) == 2 and k == 0 and words.suffix(run[1])


def _slip_at(text: str, i: int, covered: list[tuple[int, int]], words: Words) -> str | None:
    known = words.known
    for n in range(LONGEST, SHORTEST - 1, -1):
        run = text[i : i + n]
        if len(run) < n or not is_han(run) or known(run) or words.real(run):
            continue
        if any(_crosses(a, b, i, i + n, text, words) for a, b in covered):
            continue  # cuts across a word
        meant = {
            run[:k] + ch + run[k + 1 :]
            for k in range(n)
            if not known(run[k]) or _before_suffix(run, k, words)
            for ch in words.homophones(run[k])
            if known(run[:k] + ch + run[k + 1 :])
        }
        seen = words.freq(run)
        meant = {m for m in meant if not seen or words.freq(m) > MORE_COMMON * seen}
        if len(meant) == 1:
            return meant.pop()
    return None
