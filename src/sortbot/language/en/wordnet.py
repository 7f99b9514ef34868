"""A small, fast reader of the Princeton WordNet 3.0 database files (Debian ``wordnet-base``).

nltk's ``WordNetCorpusReader`` reads the same files but loads every index into memory first
(~1.4 s here). This reader memory-maps the sorted ``index.*`` files and binary-searches them
(as WordNet's own C library does), and seeks into ``data.*`` by byte offset, so opening it
costs well under a millisecond and a lookup a few microseconds. It offers what the English
layer needs: lemma lookup, synsets and their hypernyms, ``morphy`` lemmatisation and
Wu-Palmer similarity computed exactly as nltk does (``tests`` check it against nltk).

Each :class:`WordNet` keeps its own memo caches, so two instances never share mutable state.
"""

from __future__ import annotations

import mmap
import os
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

from sortbot.language.errors import LanguageError

#: Where Debian's ``wordnet-base`` installs the database; ``SORTBOT_WORDNET`` overrides it.
DEFAULT_ROOT = Path("/usr/share/wordnet")
POS_FILES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
HYPERNYM_POINTERS = frozenset({"@", "@i"})
_CACHE_LIMIT = 200_000  # entries per memo table; cleared beyond it (hostile input stays bounded)

# Detachment rules of WordNet's morphy(7WN), in nltk's order.
_SUFFIXES: dict[str, tuple[tuple[str, str], ...]] = {
    "n": (
        ("s", ""),
        ("ses", "s"),
        ("ves", "f"),
        ("xes", "x"),
        ("zes", "z"),
        ("ches", "ch"),
        ("shes", "sh"),
        ("men", "man"),
        ("ies", "y"),
    ),
    "v": (
        ("s", ""),
        ("ies", "y"),
        ("es", "e"),
        ("es", ""),
        ("ed", "e"),
        ("ed", ""),
        ("ing", "e"),
        ("ing", ""),
    ),
    "a": (("er", ""), ("est", ""), ("er", "e"), ("est", "e")),
    "r": (),
}

_K = TypeVar("_K")
_V = TypeVar("_V")
SynsetKey = tuple[str, int]  # (pos, byte offset in data.<pos>)


@dataclass(frozen=True)
class Synset:
    """One synset: its key, lexicographer file number, words and relations."""

    key: SynsetKey
    lexfile: int
    satellite: bool  # an adjective satellite ("s" in the data file)
    lemmas: tuple[str, ...]  # lower-case, spaces as "_"
    hypernyms: tuple[SynsetKey, ...]  # hypernyms and instance hypernyms
    similar: tuple[SynsetKey, ...]  # adjective "similar to" and satellite heads
    #: derivationally related forms ("+": ball, globe -> globular, spherical)
    derived: tuple[SynsetKey, ...] = ()
    definition: str = ""  # the gloss after "|", without its examples

    @property
    def pos(self) -> str:
        return self.key[0]


def wordnet_root() -> Path:
    """The WordNet database folder (``SORTBOT_WORDNET`` or Debian's location)."""
    env = os.environ.get("SORTBOT_WORDNET")
    return Path(env) if env else DEFAULT_ROOT


def wordnet_available(root: Path | None = None) -> bool:
    """Whether the database files are installed (for tests that need them)."""
    r = root or wordnet_root()
    return all(
        (r / f"{kind}.{name}").is_file()
        for name in POS_FILES.values()
        for kind in ("index", "data")
    )


class WordNet:
    """Read-only access to one WordNet database folder.

    >>> wn = WordNet()  # doctest: +SKIP
    >>> wn.morphy("boxes", "n")  # doctest: +SKIP
    'box'
    """

    def __init__(self, root: Path | None = None) -> None:
        self.root = root or wordnet_root()
        if not wordnet_available(self.root):
            raise LanguageError(
                f"WordNet is not installed in {self.root}: run 'bash scripts/setup.sh' "
                "(it installs the Debian package wordnet-base)"
            )
        self._index: dict[str, mmap.mmap] = {}
        self._data: dict[str, mmap.mmap] = {}
        self._index_start: dict[str, int] = {}
        try:
            for pos, name in POS_FILES.items():
                self._index[pos] = _map(self.root / f"index.{name}")
                self._data[pos] = _map(self.root / f"data.{name}")
                self._index_start[pos] = _first_entry(self._index[pos])
            self._exceptions = {
                pos: _exceptions(self.root / f"{n}.exc") for pos, n in POS_FILES.items()
            }
        except (OSError, ValueError) as err:
            raise LanguageError(f"cannot read WordNet in {self.root} ({err})") from None
        self._inflected: dict[tuple[str, str], tuple[str, ...]] | None = None
        self._offsets: dict[tuple[str, str], tuple[int, ...]] = {}
        self._synsets: dict[SynsetKey, Synset] = {}
        self._paths: dict[SynsetKey, dict[SynsetKey, int]] = {}
        self._depths: dict[SynsetKey, tuple[int, int]] = {}

    # -- lookup ------------------------------------------------------------------------------

    def offsets(self, lemma: str, pos: str) -> tuple[int, ...]:
        """Synset offsets of a lemma (most frequent sense first); ``()`` if not a word."""
        key = (lemma, pos)
        found = self._offsets.get(key)
        if found is None:
            found = self._search(lemma, pos)
            _remember(self._offsets, key, found)
        return found

    def has(self, lemma: str, pos: str) -> bool:
        return bool(self.offsets(lemma, pos))

    def synsets(self, lemma: str, pos: str, limit: int | None = None) -> tuple[Synset, ...]:
        """The synsets of a lemma in one POS, most frequent first (at most ``limit``)."""
        offs = self.offsets(lemma, pos)
        if limit is not None:
            offs = offs[:limit]
        return tuple(self.synset((pos, o)) for o in offs)

    def synset(self, key: SynsetKey) -> Synset:
        found = self._synsets.get(key)
        if found is None:
            found = self._read_synset(key)
            _remember(self._synsets, key, found)
        return found

    def synset_named(self, name: str) -> Synset | None:
        """An nltk-style name such as ``"move.v.02"`` (lemma.pos.sense number)."""
        try:
            lemma, pos, num = name.rsplit(".", 2)
            offs = self.offsets(lemma, pos)
            return self.synset((pos, offs[int(num) - 1])) if offs and int(num) > 0 else None
        except (ValueError, IndexError):
            return None

    # -- morphology --------------------------------------------------------------------------

    def morphy(self, form: str, pos: str) -> str | None:
        """The base form of ``form`` in ``pos`` (WordNet's morphy), or ``None``.

        As nltk: the form itself if it is a word, else its exceptions (``grabbed`` -> ``grab``),
        else the first detachment rule that gives a word (``boxes`` -> ``box``).
        """
        word = form.lower().replace(" ", "_")
        if not word or pos not in POS_FILES:
            return None
        if self.has(word, pos):
            return word
        for base in self._exceptions[pos].get(word, ()):
            if self.has(base, pos):
                return base
        regular = self.regular_bases(word, pos)
        return regular[0] if regular else None

    def inflected(self, base: str, pos: str) -> tuple[str, ...]:
        """The forms WordNet's exception lists give for ``base`` (``far`` -> ``farther``,
        ``farthest``, ...): the irregular ones the detachment rules cannot undo."""
        if self._inflected is None:
            table: dict[tuple[str, str], list[str]] = {}
            for p, exc in self._exceptions.items():
                for form, bases in exc.items():
                    for b in bases:
                        table.setdefault((b, p), []).append(form)
            self._inflected = {k: tuple(v) for k, v in table.items()}
        return self._inflected.get((base.lower(), pos), ())

    def regular_bases(self, form: str, pos: str) -> tuple[str, ...]:
        """Every base the detachment rules give that is a word (``syringes`` -> ``syringe``),
        whether or not an exception names another (:meth:`morphy` gives ``syrinx``)."""
        word = form.lower().replace(" ", "_")
        if pos not in POS_FILES:
            return ()
        out: list[str] = []
        for old, new in _SUFFIXES[pos]:
            if word.endswith(old) and len(word) > len(old):
                base = word[: len(word) - len(old)] + new
                if base not in out and self.has(base, pos):
                    out.append(base)
        return tuple(out)

    # -- taxonomy ----------------------------------------------------------------------------

    def hypernym_distances(self, key: SynsetKey) -> dict[SynsetKey, int]:
        """Shortest hypernym distance from ``key`` to each ancestor (itself at 0)."""
        found = self._paths.get(key)
        if found is not None:
            return found
        path: dict[SynsetKey, int] = {}
        queue: deque[tuple[SynsetKey, int]] = deque([(key, 0)])
        while queue:
            k, d = queue.popleft()
            if k in path:
                continue
            path[k] = d
            queue.extend((h, d + 1) for h in self.synset(k).hypernyms)
        _remember(self._paths, key, path)
        return path

    def depths(self, key: SynsetKey) -> tuple[int, int]:
        """(min depth, max depth) of a synset: hypernym steps to a root."""
        found = self._depths.get(key)
        if found is None:
            hypers = self.synset(key).hypernyms
            if not hypers:
                found = (0, 0)
            else:
                ds = [self.depths(h) for h in hypers]
                found = (1 + min(d[0] for d in ds), 1 + max(d[1] for d in ds))
            _remember(self._depths, key, found)
        return found

    def is_a(self, key: SynsetKey, ancestor: SynsetKey, max_steps: int | None = None) -> bool:
        """Whether ``ancestor`` is ``key`` or one of its hypernyms (within ``max_steps``)."""
        d = self.hypernym_distances(key).get(ancestor)
        return d is not None and (max_steps is None or d <= max_steps)

    def wup(self, a: SynsetKey, b: SynsetKey) -> float:
        """Wu-Palmer similarity of two synsets, exactly as nltk's ``wup_similarity``.

        Verbs get nltk's simulated root (their hierarchy has many roots); nouns share
        ``entity``. Different POS give 0.
        """
        if a[0] != b[0]:
            return 0.0
        if a == b:
            return 1.0
        pa, pb = self.hypernym_distances(a), self.hypernym_distances(b)
        common = [k for k in pa if k in pb]
        root = a[0] != "n"
        if not common and not root:
            return 0.0
        best_min = max((self.depths(k)[0] for k in common), default=-1)
        if root and best_min <= 0 and not (a in pb and self.depths(a)[0] == best_min):
            # nltk sorts its fake "*ROOT*" before every real subsumer of equal min depth 0.
            len_a, len_b = max(pa.values()) + 1, max(pb.values()) + 1
            return 2.0 / (len_a + len_b + 2)
        candidates = sorted((k for k in common if self.depths(k)[0] == best_min), key=self._name)
        subsumer = a if a in candidates else candidates[0]
        depth = self.depths(subsumer)[1] + 1
        len_a = self._distance(pa, subsumer, root)
        len_b = self._distance(pb, subsumer, root)
        return 2.0 * depth / (len_a + len_b + 2 * depth)

    def _distance(self, path: dict[SynsetKey, int], target: SynsetKey, root: bool) -> int:
        tp = self.hypernym_distances(target)
        best = min((d + tp[k] for k, d in path.items() if k in tp), default=None)
        if best is None:  # unreachable in practice: target is an ancestor
            return max(path.values()) + 1 if root else 0
        return best

    def _name(self, key: SynsetKey) -> str:
        """nltk's synset name (``lemma.pos.NN``), which nltk uses to break ties."""
        syn = self.synset(key)
        lemma = syn.lemmas[0]
        pos = "s" if syn.satellite else key[0]
        offs = self.offsets(lemma, key[0])
        num = offs.index(key[1]) + 1 if key[1] in offs else 1
        return f"{lemma}.{pos}.{num:02d}"

    # -- file access -------------------------------------------------------------------------

    def _search(self, lemma: str, pos: str) -> tuple[int, ...]:
        if pos not in self._index or not lemma or len(lemma) > 100:
            return ()
        try:
            target = lemma.encode("ascii")
        except UnicodeEncodeError:
            return ()
        if b" " in target or b"\n" in target:
            return ()
        buf = self._index[pos]
        lo, hi = self._index_start[pos], len(buf)
        while lo < hi:
            mid = (lo + hi) // 2
            start = buf.rfind(b"\n", lo, mid) + 1 if mid > lo else lo
            if start == 0 or start < lo:
                start = lo
            end = buf.find(b"\n", start)
            if end < 0:
                end = len(buf)
            space = buf.find(b" ", start, end)
            word = buf[start:space]
            if word == target:
                fields = buf[start:end].split()
                n_synsets, n_pointers = int(fields[2]), int(fields[3])
                first = 4 + n_pointers + 2
                return tuple(int(f) for f in fields[first : first + n_synsets])
            if word < target:
                lo = end + 1
            else:
                hi = start
        return ()

    def _read_synset(self, key: SynsetKey) -> Synset:
        pos, offset = key
        buf = self._data[pos]
        end = buf.find(b"\n", offset)
        line = buf[offset : end if end >= 0 else len(buf)].decode("utf-8", "replace")
        head, _, gloss = line.partition(" | ")
        fields = head.split()
        lexfile, ss_type, n_words = int(fields[1]), fields[2], int(fields[3], 16)
        lemmas = tuple(fields[4 + 2 * i].lower() for i in range(n_words))
        i = 4 + 2 * n_words
        n_pointers = int(fields[i])
        hypers: list[SynsetKey] = []
        similar: list[SynsetKey] = []
        derived: list[SynsetKey] = []
        for j in range(n_pointers):
            symbol, off, ppos = fields[i + 1 + 4 * j : i + 4 + 4 * j]
            target = ("a" if ppos == "s" else ppos, int(off))
            if symbol in HYPERNYM_POINTERS:
                hypers.append(target)
            elif symbol == "&":
                similar.append(target)
            elif symbol == "+":
                derived.append(target)
        lemmas = tuple(_strip_marker(w) for w in lemmas)
        definition = gloss.split('; "', 1)[0].strip()
        return Synset(
            key,
            lexfile,
            ss_type == "s",
            lemmas,
            tuple(hypers),
            tuple(similar),
            tuple(dict.fromkeys(derived)),
            definition,
        )


def _map(path: Path) -> mmap.mmap:
    with path.open("rb") as f:
        return mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)


def _first_entry(buf: mmap.mmap) -> int:
    """Byte offset of the first index line after the licence header (lines starting "  ")."""
    pos = 0
    while buf[pos : pos + 2] == b"  ":
        pos = buf.find(b"\n", pos) + 1
        if pos <= 0:
            raise ValueError("index file has no entries")
    return pos


def _exceptions(path: Path) -> dict[str, tuple[str, ...]]:
    table: dict[str, tuple[str, ...]] = {}
    if path.is_file():
        for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
            parts = line.split()
            if len(parts) >= 2:
                table[parts[0]] = tuple(parts[1:])
    return table


def _strip_marker(word: str) -> str:
    """Adjective lemmas may carry a syntactic marker: ``galore(ip)`` -> ``galore``."""
    return word.split("(", 1)[0] if word.endswith(")") else word


def _remember(table: dict[_K, _V], key: _K, value: _V) -> None:
    if len(table) >= _CACHE_LIMIT:
        table.clear()
    table[key] = value
