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

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from types import MappingProxyType

from sortbot.language.errors import LanguageError

#: Prefix length of each of the five levels of a code.
LEVELS = (1, 2, 4, 5, 7)
#: Upper end of the band for codes first differing at levels 1..5 (Tian & Zhao: f, a, b, c, d).
COEFF = (0.1, 0.65, 0.8, 0.9, 0.96)
#: Score of two words sharing a ``#`` (related, not synonymous) code.
RELATED = 0.93


@dataclass(frozen=True)
class Cilin:
    """The thesaurus: each word's codes, and each code prefix's ranked children."""

    codes: Mapping[str, tuple[str, ...]]  # word -> codes with marker, e.g. "Bh07A14="
    ranks: Mapping[str, tuple[int, int]]  # code prefix -> (rank among siblings, sibling count)

    def __contains__(self, word: object) -> bool:
        return word in self.codes

    def classes(self, word: str) -> tuple[str, ...]:
        """The top-level classes (``A``..``L``) of a word's senses, in file order."""
        return tuple(dict.fromkeys(c[0] for c in self.codes.get(word, ())))

    def code_similarity(self, c1: str, c2: str) -> float:
        """Tian & Zhao similarity of two codes (with markers), in [0, 1].

        >>> cl = Cilin({}, {"B": (0, 1), "Ba": (0, 2), "Bb": (1, 2)})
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
                r1, n = self.ranks.get(c1[:end], (0, 1))
                r2, _ = self.ranks.get(c2[:end], (0, 1))
                k = abs(r1 - r2)
                f = max(0.0, math.cos(n * math.pi / 180) * (n - k + 1) / n)
                low, high = COEFF[level - 1], COEFF[level]
                return low + (high - low) * f
        return RELATED if c1[7:8] == "#" or c2[7:8] == "#" else 1.0

    def similarity(self, w1: str, w2: str) -> float:
        """Word similarity: 1 for the same word, max over sense pairs, 0 if either is unknown."""
        if w1 == w2:
            return 1.0
        s1, s2 = self.codes.get(w1), self.codes.get(w2)
        if not s1 or not s2:
            return 0.0
        best = 0.0
        for c1 in s1:
            for c2 in s2:
                best = max(best, self.code_similarity(c1, c2))
                if best >= 1.0:
                    return 1.0
        return best


def parse_cilin(lines: list[str], source: str = "<cilin>") -> Cilin:
    """Build a :class:`Cilin` from the lines of ``cilin_ex.txt`` (``code words...``)."""
    codes: dict[str, list[str]] = {}
    children: dict[str, set[str]] = {}
    for lineno, raw in enumerate(lines, 1):
        line = raw.strip().lstrip("\ufeff")
        if not line:
            continue
        code, *words = line.split()
        if len(code) != 8 or code[7] not in "=#@" or not words:
            raise LanguageError(f"{source}:{lineno}: not a Cilin entry: {line[:40]!r}")
        for parent_end, end in zip((0, *LEVELS), LEVELS, strict=False):
            children.setdefault(code[:parent_end], set()).add(code[:end])
        for w in dict.fromkeys(words):
            codes.setdefault(w, []).append(code)
    ranks: dict[str, tuple[int, int]] = {}
    for kids in children.values():
        ordered = sorted(kids)
        for rank, kid in enumerate(ordered):
            ranks[kid] = (rank, len(ordered))
    frozen = {w: tuple(cs) for w, cs in codes.items()}
    return Cilin(MappingProxyType(frozen), MappingProxyType(ranks))


@cache
def load_cilin(path: Path) -> Cilin:
    """Load (once per process: the result is read-only) the Cilin file at ``path``."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise LanguageError(f"{path}: Cilin file is missing") from None
    except (OSError, UnicodeDecodeError) as err:
        raise LanguageError(f"{path}: cannot read Cilin ({err})") from None
    return parse_cilin(text.splitlines(), source=str(path))
