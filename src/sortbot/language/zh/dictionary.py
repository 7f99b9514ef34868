"""jieba's dictionary in a compact, fast-loading form, and a tokenizer of our own over it.

jieba keeps its dictionary as a dict of ~500k words and prefixes (0.6-0.7 s to load from its
cache here) and ``jieba.posseg`` re-reads ``dict.txt`` for the tags at import (another 0.25 s).
:class:`WordTable` holds the same words sorted in one tuple with parallel frequency and tag
arrays, built once from jieba's ``dict.txt`` into our cache folder and loaded in ~50 ms; prefix
and frequency lookups are binary searches. :class:`Segmenter` runs jieba's own segmentation
(DAG + max-probability route + HMM for unknown words) through a :class:`jieba.Tokenizer` of its
own whose ``FREQ`` is a read-only view of the table plus this instance's user words, so two
sessions never share mutable state.
"""

from __future__ import annotations

import array
import bisect
import copy
import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from sortbot import cache_dir
from sortbot.datafile import cached
from sortbot.language.errors import LanguageError
from sortbot.language.zh._jieba import jieba

MAGIC = b"sortbot-jieba-table 1\n"


@dataclass(frozen=True)
class WordTable:
    """jieba's dictionary: sorted words with their frequencies and POS tags (read-only)."""

    words: tuple[str, ...]
    freqs: array.array[int]
    tags: bytes  # index into tag_names, one per word
    tag_names: tuple[str, ...]
    total: int

    def index(self, word: str) -> int:
        """Position of ``word`` in :attr:`words`, or -1."""
        i = bisect.bisect_left(self.words, word)
        return i if i < len(self.words) and self.words[i] == word else -1

    def has_prefix(self, frag: str) -> bool:
        """True when some word starts with ``frag`` (jieba's prefix-dict membership)."""
        i = bisect.bisect_left(self.words, frag)
        return i < len(self.words) and self.words[i].startswith(frag)

    def starting_with(self, prefix: str) -> Iterable[str]:
        """The words that start with ``prefix``, in order."""
        i = bisect.bisect_left(self.words, prefix)
        while i < len(self.words) and self.words[i].startswith(prefix):
            yield self.words[i]
            i += 1

    def freq(self, word: str) -> int:
        i = self.index(word)
        return self.freqs[i] if i >= 0 else 0

    def tag(self, word: str) -> str | None:
        i = self.index(word)
        return self.tag_names[self.tags[i]] if i >= 0 else None


def _jieba_dict() -> Path:
    return Path(jieba.__file__).resolve().parent / "dict.txt"


def build_table(lines: Iterable[str], source: str = "<dict>") -> WordTable:
    """Build a :class:`WordTable` from jieba dictionary lines ``word freq tag``."""
    rows: dict[str, tuple[int, str]] = {}
    for lineno, line in enumerate(lines, 1):
        parts = line.split()
        if not parts:
            continue
        if len(parts) < 2 or not parts[1].isdigit():
            raise LanguageError(f"{source}:{lineno}: not a jieba entry: {line[:40]!r}")
        rows[parts[0]] = (int(parts[1]), parts[2] if len(parts) > 2 else "x")
    words = tuple(sorted(rows))
    tag_names = tuple(sorted({t for _, t in rows.values()}))
    tag_index = {t: i for i, t in enumerate(tag_names)}
    if len(tag_names) > 255:
        raise LanguageError(f"{source}: too many POS tags")
    freqs = array.array("I", (rows[w][0] for w in words))
    tags = bytes(tag_index[rows[w][1]] for w in words)
    return WordTable(words, freqs, tags, tag_names, sum(freqs))


def _dump(table: WordTable, key: str) -> bytes:
    blob = "\n".join(table.words).encode("utf-8")
    header = {"key": key, "tags": table.tag_names, "total": table.total, "count": len(table.words)}
    head = json.dumps(header).encode("utf-8")
    sizes = f"{len(head)} {len(blob)}\n".encode()
    return MAGIC + sizes + head + blob + table.freqs.tobytes() + table.tags


def _load(data: bytes, key: str) -> WordTable | None:
    """Parse a cache file; ``None`` when it is stale or damaged (it is then rebuilt)."""
    try:
        if not data.startswith(MAGIC):
            return None
        rest = data[len(MAGIC) :]
        line, rest = rest.split(b"\n", 1)
        head_len, blob_len = (int(x) for x in line.split())
        header: dict[str, Any] = json.loads(rest[:head_len])
        if header.get("key") != key:
            return None
        count = int(header["count"])
        body = rest[head_len:]
        words = tuple(body[:blob_len].decode("utf-8").split("\n"))
        freqs = array.array("I")
        end = blob_len + count * freqs.itemsize
        freqs.frombytes(body[blob_len:end])
        tags = body[end : end + count]
        if len(words) != count or len(freqs) != count or len(tags) != count:
            return None
        return WordTable(words, freqs, tags, tuple(header["tags"]), int(header["total"]))
    except (ValueError, KeyError, TypeError, UnicodeDecodeError):
        return None


@cache
def load_table(folder: Path | None = None) -> WordTable:
    """jieba's dictionary as a :class:`WordTable`, from our cache (built on first use).

    Loaded once per process and shared: the table is never written to.
    """
    src = _jieba_dict()
    try:
        st = src.stat()
    except OSError as err:
        raise LanguageError(f"{src}: jieba dictionary is missing ({err})") from None
    key = f"jieba-{jieba.__version__}-{st.st_size}-{int(st.st_mtime)}"
    path = (folder or cache_dir() / "jieba") / "dict.table"

    def build() -> WordTable:
        with src.open(encoding="utf-8") as f:
            return build_table(f, source=str(src))

    return cached(path, key, _load, build, _dump)


class _Freq:
    """jieba's ``FREQ`` protocol (``in``, ``[]``, ``get``) over a table plus user words."""

    def __init__(self, table: WordTable, extra: Mapping[str, int]) -> None:
        self._table = table
        self._extra = dict(extra)
        self._prefixes = {w[:i] for w in extra for i in range(1, len(w) + 1)}

    def __contains__(self, frag: object) -> bool:
        if not isinstance(frag, str):
            return False
        return frag in self._prefixes or self._table.has_prefix(frag)

    def __getitem__(self, frag: str) -> int:
        f = self._extra.get(frag)
        return f if f is not None else self._table.freq(frag)

    def get(self, frag: str, default: int | None = None) -> int | None:
        return self[frag] or default


class Segmenter:
    """jieba segmentation with POS tags.

    ``user_words`` maps extra words to the tag they get when the table lacks them;
    ``overrides`` to a tag that replaces the table's; the table's words in ``barred`` are
    never cut out (the text is segmented as if the table lacked them).
    """

    def __init__(
        self,
        table: WordTable,
        user_words: Mapping[str, str],
        overrides: Mapping[str, str] | None = None,
        folder: Path | None = None,
        barred: Iterable[str] = (),
    ) -> None:
        self._table = table
        self._defaults = dict(user_words)
        self._overrides = dict(overrides or {})
        base = _Freq(table, {})
        tk = jieba.Tokenizer()
        tk.tmp_dir = str(folder or cache_dir() / "jieba")
        tk.FREQ, tk.total, tk.initialized = base, table.total, True
        extra: dict[str, int] = {}
        for w in user_words:
            if len(w) < 2:
                continue
            # jieba's suggest_freq: just enough for the word to beat its own split (also
            # where the table has it rarer than that: 边个 "which", not 边 + 个)
            segs = [str(seg) for seg in tk.cut(w, HMM=False)]
            if segs == [w]:
                continue  # the table keeps it whole already
            p = 1.0
            for seg in segs:
                p *= (table.freq(seg) or 1) / table.total
            extra[w] = int(p * table.total) + 1
        # a frequency of 0 keeps a word out of jieba's DAG (its prefixes stay)
        extra.update((w, 0) for w in barred if w not in user_words and table.freq(w))
        self._extra = extra
        self._tokenizer = self._make_tokenizer(extra, folder)
        self._folder = folder
        self._top = max(table.freqs, default=1)

    def _make_tokenizer(self, extra: Mapping[str, int], folder: Path | None) -> Any:
        tk = jieba.Tokenizer()
        tk.tmp_dir = str(folder or cache_dir() / "jieba")
        tk.FREQ = _Freq(self._table, extra)
        tk.total = self._table.total + sum(extra.values())
        tk.initialized = True
        return tk

    def with_units(self, words: Iterable[str], tag: str = "n") -> Segmenter:
        """A copy that keeps each of ``words`` whole wherever it occurs in a text, whatever
        jieba's frequencies say (a scene's own names: 毛线球, not 毛线 + 球; 羊角包放, not
        羊角 + 包放). Each gets the frequency of the table's most frequent word, so no route
        through its pieces or across its edges outscores it; a word the table lacks is
        tagged ``tag``."""
        units = [w for w in words if len(w) > 1]
        top = self._top
        out = copy.copy(self)
        out._defaults = {**self._defaults, **{w: tag for w in units if w not in self._defaults}}
        out._extra = {**self._extra, **dict.fromkeys(units, top)}
        out._tokenizer = self._make_tokenizer(out._extra, self._folder)
        return out

    def cut(self, text: str) -> list[tuple[str, str | None]]:
        """Words of ``text`` with their jieba POS tag (``None`` for words jieba guessed)."""
        out: list[tuple[str, str | None]] = []
        for w in self._tokenizer.cut(text, HMM=True):
            word = str(w)
            tag = self._overrides.get(word) or self._table.tag(word) or self._defaults.get(word)
            out.append((word, tag))
        return out
