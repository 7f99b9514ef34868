"""HIT Tongyici Cilin (extended) and word similarity over its codes (Tian & Zhao 2010).

A Cilin code such as ``Bh07A14=`` has five levels: ``B`` / ``h`` / ``07`` / ``A`` / ``14`` and a
marker: ``=`` synonyms, ``#`` related words, ``@`` a word alone in its group. A word's similarity
is the maximum over all pairs of its senses' codes.

Tian & Zhao score two codes first differing at level ``i`` as ``coeff[i] * f`` with
``f = cos(n * pi / 180) * (n - k + 1) / n`` (``n`` branches under the common parent, ``k`` the
distance between the two branches). Because ``f`` shrinks with the size of the family, siblings
in a big family score below words of different classes (``苹果``-``香蕉``, 56 fruit groups:
0.36, under ``苹果``-``篮子``: 0.38). Here the score of a pair diverging at level ``i`` is kept
inside its own band, ``coeff[i-1] + (coeff[i] - coeff[i-1]) * f``, so a deeper common prefix
always means more similar (``苹果``-``香蕉`` 0.92, ``苹果``-``篮子`` 0.40). Identical codes score 1
for ``=``/``@`` and :data:`RELATED` for ``#``: as close as near siblings and no closer, because
some ``#`` groups are grab-bags (``芒果`` and ``山楂`` share one).
"""

from __future__ import annotations

import hashlib
import itertools
import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Protocol

from sortbot import cache_dir
from sortbot.datafile import cached
from sortbot.language.errors import LanguageError
from sortbot.language.table import Table, dump_tables, load_tables

MAGIC = b"sortbot-cilin 1\n"
#: Named by its format, so that a tree of an older one sharing the cache keeps its own.
INDEX_FILE = "cilin-1.index"

#: Prefix length of each of the five levels of a code.
LEVELS = (1, 2, 4, 5, 7)
#: Upper end of the band for codes first differing at levels 1..5 (Tian & Zhao: f, a, b, c, d).
COEFF = (0.1, 0.65, 0.8, 0.9, 0.96)
#: Score of two words sharing a ``#`` (related, not synonymous) code.
RELATED = 0.93


class Lookup(Protocol):
    """String values by string key: a dict, or a cached :class:`Table`."""

    def get(self, key: str, /) -> str | None: ...


@dataclass(frozen=True)
class Cilin:
    """The thesaurus: each word's codes, and each code prefix's ranked children.

    Both are string lookups (a word's codes joined by spaces, a prefix's ``"rank count"``), so
    that the cached tables serve them as they lie in the file.
    """

    codes: Lookup  # word -> codes with marker, e.g. "Bh07A14= Bh07A15="
    ranks: Lookup  # code prefix -> "rank count", its rank among its siblings and their count
    _senses: dict[str, tuple[str, ...]] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    def senses(self, word: str) -> tuple[str, ...]:
        """The codes of a word's senses, in file order (none for an unknown word)."""
        found = self._senses.get(word)
        if found is None:
            joined = self.codes.get(word)
            found = self._senses[word] = tuple(joined.split()) if joined else ()
        return found

    def _rank(self, prefix: str) -> tuple[int, int]:
        found = self.ranks.get(prefix)
        if not found:
            return 0, 1
        rank, count = found.split()
        return int(rank), int(count)

    def __contains__(self, word: object) -> bool:
        return isinstance(word, str) and bool(self.senses(word))

    def classes(self, word: str) -> tuple[str, ...]:
        """The top-level classes (``A``..``L``) of a word's senses, in file order."""
        return tuple(dict.fromkeys(c[0] for c in self.senses(word)))

    def code_similarity(self, c1: str, c2: str) -> float:
        """Tian & Zhao similarity of two codes (with markers), in [0, 1].

        >>> cl = Cilin({}, {"B": "0 1", "Ba": "0 2", "Bb": "1 2"})
        >>> cl.code_similarity("Ba01A01=", "Ba01A01=")
        1.0
        >>> cl.code_similarity("Ba01A01#", "Ba01A01#")
        0.93
        >>> round(cl.code_similarity("Ba01A01=", "Bb01A01="), 3)
        0.65
        >>> cl.code_similarity("Aa01A01=", "Ba01A01=")
        0.1
        """
        for level, end in enumerate(LEVELS):
            if c1[:end] != c2[:end]:
                if level == 0:
                    return COEFF[0]
                r1, n = self._rank(c1[:end])
                r2, _ = self._rank(c2[:end])
                k = abs(r1 - r2)
                f = max(0.0, math.cos(n * math.pi / 180) * (n - k + 1) / n)
                low, high = COEFF[level - 1], COEFF[level]
                return low + (high - low) * f
        return RELATED if c1[7:8] == "#" or c2[7:8] == "#" else 1.0

    def similarity(self, w1: str, w2: str) -> float:
        """Word similarity: 1 for the same word, max over sense pairs, 0 if either is unknown."""
        if w1 == w2:
            return 1.0
        s1, s2 = self.senses(w1), self.senses(w2)
        if not s1 or not s2:
            return 0.0
        best = 0.0
        for c1 in s1:
            for c2 in s2:
                best = max(best, self.code_similarity(c1, c2))
                if best >= 1.0:
                    return 1.0
        return best


def parse_cilin(lines: Iterable[str], source: str = "<cilin>") -> Cilin:
    """Build a :class:`Cilin` from the lines of ``cilin_ex.txt`` (``code words...``)."""
    codes: dict[str, list[str]] = {}
    seen: set[str] = set()
    for lineno, raw in enumerate(lines, 1):
        fields = raw.lstrip("\ufeff").split()
        if not fields:
            continue
        code = fields[0]
        if len(code) != 8 or code[7] not in "=#@" or len(fields) < 2:
            raise LanguageError(f"{source}:{lineno}: not a Cilin entry: {raw.strip()[:40]!r}")
        seen.add(code[:7])
        for w in dict.fromkeys(fields[1:]):
            codes.setdefault(w, []).append(code)
    ranks: dict[str, str] = {}
    for parent_end, end in zip((0, *LEVELS), LEVELS, strict=False):
        kids = sorted({c[:end] for c in seen})
        for _, family in itertools.groupby(kids, key=lambda kid: kid[:parent_end]):
            ordered = list(family)
            for rank, kid in enumerate(ordered):
                ranks[kid] = f"{rank} {len(ordered)}"
    return Cilin({w: " ".join(cs) for w, cs in codes.items()}, ranks)


def _dump(cilin: Cilin, key: str) -> bytes:
    assert isinstance(cilin.codes, dict) and isinstance(cilin.ranks, dict)
    return dump_tables(MAGIC, key, (Table.of(cilin.codes), Table.of(cilin.ranks)))


def _load(data: bytes, key: str) -> Cilin | None:
    tables = load_tables(data, MAGIC, key, 2)
    return Cilin(*tables) if tables else None


@cache
def load_cilin(path: Path, folder: Path | None = None) -> Cilin:
    """The Cilin file at ``path``, from our cache (``folder``, by default ``cache_dir()/cilin``;
    parsed and cached on first use, then read in place in a few milliseconds where parsing its
    17,800 lines takes half a second). Loaded once per process: the result is read-only."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise LanguageError(f"{path}: Cilin file is missing") from None
    except OSError as err:
        raise LanguageError(f"{path}: cannot read Cilin ({err.strerror or err})") from None
    # keyed by content, not by path: checkouts of one file share one cache entry (a key with
    # the path made two worktrees rebuild it in turn, 2-4 s each Chinese start)
    key = f"cilin-{len(data)}-{hashlib.sha1(data).hexdigest()[:16]}"

    def build() -> Cilin:
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as err:
            raise LanguageError(f"{path}: cannot read Cilin ({err})") from None
        return parse_cilin(text.splitlines(), source=str(path))

    return cached((folder or cache_dir() / "cilin") / INDEX_FILE, key, _load, build, _dump)
