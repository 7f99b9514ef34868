"""How each character is read, without tones, from CC-CEDICT's pinyin (the homophones a pinyin
input method confuses: 罐 / 灌 guan, 左 / 做 zuo, 遥 / 摇 yao).

Built once from the dictionary file into our cache folder (``cache_dir()/cedict``) as two
sorted tables read in place (:mod:`sortbot.language.table`): each character with its toneless
syllables, and each syllable with its characters. A reading comes from every entry whose
headword spells one character per syllable, so a character's readings in words count too
(行 hang in 银行, xing in 行走).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from sortbot import cache_dir
from sortbot.datafile import cached
from sortbot.language.cedict import read_source, source_key
from sortbot.language.errors import LanguageError
from sortbot.language.table import Table, dump_tables, load_tables
from sortbot.language.text import is_han

MAGIC = b"sortbot-pinyin 1\n"
INDEX_FILE = "pinyin-1.index"
_LINE = re.compile(r"^\S+ (\S+) \[([^\]]*)\] /")
_SYLLABLE = re.compile(r"^([a-z]+)[1-5]?$")


@dataclass(frozen=True)
class Pinyin:
    """Toneless readings of characters, and the characters of each reading."""

    readings_of: Table  # character -> its syllables, space-separated
    chars_of: Table  # syllable -> its characters

    def readings(self, ch: str) -> tuple[str, ...]:
        """The toneless syllables ``ch`` is read as (none for a character CEDICT lacks)."""
        found = self.readings_of.get(ch)
        return tuple(found.split()) if found else ()

    def homophones(self, ch: str) -> frozenset[str]:
        """The other characters read as one of ``ch``'s readings (tones ignored).

        >>> "罐" in load_pinyin().homophones("灌")
        True
        """
        out: set[str] = set()
        for syllable in self.readings(ch):
            out.update(self.chars_of.get(syllable) or "")
        out.discard(ch)
        return frozenset(out)


def toneless(syllable: str) -> str | None:
    """``guan4`` -> ``guan``, ``lu:4`` -> ``lv``; None for what is no syllable (``xx5``, ``A``).

    >>> toneless("guan4"), toneless("lu:4"), toneless("Zhang1"), toneless("·")
    ('guan', 'lv', 'zhang', None)
    """
    m = _SYLLABLE.match(syllable.lower().replace("u:", "v"))
    return m.group(1) if m and m.group(1) != "xx" else None


def parse_readings(lines: Iterable[str], source: str = "<cedict>") -> Pinyin:
    """CEDICT lines to the two tables (an entry whose headword does not spell one Chinese
    character per syllable gives no reading)."""
    readings: dict[str, set[str]] = {}
    for line in lines:
        m = _LINE.match(line)
        if m is None:
            continue
        simp, pinyin = m.groups()
        syllables = [toneless(s) for s in pinyin.split()]
        if len(syllables) != len(simp):
            continue
        for ch, syllable in zip(simp, syllables, strict=True):
            if syllable and is_han(ch):
                readings.setdefault(ch, set()).add(syllable)
    if not readings:
        raise LanguageError(f"{source}: no CC-CEDICT readings")
    chars: dict[str, set[str]] = {}
    for ch, found in readings.items():
        for syllable in found:
            chars.setdefault(syllable, set()).add(ch)
    return Pinyin(
        Table.of({ch: " ".join(sorted(s)) for ch, s in readings.items()}),
        Table.of({s: "".join(sorted(cs)) for s, cs in chars.items()}),
    )


def _dump(pinyin: Pinyin, key: str) -> bytes:
    return dump_tables(MAGIC, key, (pinyin.readings_of, pinyin.chars_of))


def _load(data: bytes, key: str) -> Pinyin | None:
    tables = load_tables(data, MAGIC, key, 2)
    return Pinyin(*tables) if tables else None


@cache
def load_pinyin(folder: Path | None = None) -> Pinyin:
    """The readings, from our cache (built on first use from the CC-CEDICT file)."""

    def build() -> Pinyin:
        return read_source(parse_readings)

    path = (folder or cache_dir() / "cedict") / INDEX_FILE
    return cached(path, source_key(), _load, build, _dump)
