"""The bilingual concept lexicon (``sortbot/data/lexicon/concepts.json``).

It ties words of both languages to canonical concept keys: colours, sizes, places, object names
and categories. It is data, not code: a new fruit or colour is a line in the file. Names it
does not know are worded through CC-CEDICT (:mod:`sortbot.language.bridge`), which it overrides.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.language.bridge import Bridge, forms, singulars
from sortbot.language.errors import LanguageError
from sortbot.language.text import is_han

KINDS = ("colors", "sizes", "shapes", "locations", "names")
#: The nominal suffixes a language's nouns take or leave, by language: 桶子 and 桶, 盘儿 and 盘
#: are one noun (see ``Lexicon.lookup``).
NOUN_SUFFIXES: Mapping[str, tuple[str, ...]] = {"zh": ("子", "儿")}


@dataclass(frozen=True)
class Concept:
    key: str
    kind: str  # one of KINDS or "categories"
    words: Mapping[str, tuple[str, ...]]  # language code -> words (first = preferred)
    members: frozenset[str] = frozenset()  # categories only; "*" = every name
    #: colours only: words of the concept that name a shade of their own ("teal", "scarlet"):
    #: two things a scene gives two of them stay apart (see ``reasoning.belief``)
    shades: frozenset[str] = frozenset()
    #: names only: the measure word a reply counts one with, per language, where the
    #: dictionary's is not the one for a thing on a table (化妆棉: 片; 麻将, a tile: 张, not 副)
    measures: Mapping[str, str] = field(default_factory=dict)
    #: names only: per language, the names this concept's words also say where the scene has
    #: none of this concept (橘子, a tangerine, is said of any orange: a table of oranges)
    loosely: Mapping[str, tuple[str, ...]] = field(default_factory=dict)

    def word(self, lang: str) -> str:
        """The word replies use for this concept in ``lang`` (falls back to the key)."""
        words = self.words.get(lang, ())
        return words[0] if words else self.key


class Lexicon:
    """Lookup from a word (either language) to concepts, and back."""

    def __init__(
        self, raw: Mapping[str, Any], source: str = "<lexicon>", bridge: Bridge | None = None
    ) -> None:
        #: CC-CEDICT for the names the lexicon lacks (``None``: the lexicon alone)
        self.bridge = bridge
        self._concepts: dict[tuple[str, str], Concept] = {}
        self._index: dict[tuple[str, str], list[Concept]] = {}
        for kind in (*KINDS, "categories"):
            table = raw.get(kind, {})
            if not isinstance(table, Mapping):
                raise LanguageError(f"{source}: '{kind}' must be an object")
            for key, entry in table.items():
                if key.startswith("_"):
                    continue
                concept = _concept(kind, key, entry, source)
                self._concepts[(kind, key)] = concept
                for lang, words in concept.words.items():
                    for w in dict.fromkeys((key, *words) if lang == "en" else words):
                        self._index.setdefault((lang, w.lower()), []).append(concept)
        self._add_colour_forms()
        #: lookup's memo of suffix forms, by language and word
        self._suffixed: dict[tuple[str, str], tuple[Concept, ...]] = {}

    def _add_colour_forms(self) -> None:
        """A Chinese colour is said with or without 色 (金色 / 金, 银 / 银色): each form the
        file lists also stands for the other, unless that form already names a colour."""
        for concept in self.concepts("colors"):
            for w in concept.words.get("zh", ()):
                if w.endswith("色") and len(w) > 1:
                    other = w[:-1]
                elif len(w) == 1:
                    other = w + "色"
                else:
                    continue
                if not any(c.kind == "colors" for c in self._index.get(("zh", other), ())):
                    self._index.setdefault(("zh", other), []).append(concept)

    @classmethod
    def load(cls, path: Path | None = None) -> Lexicon:
        p = path or data_dir() / "lexicon" / "concepts.json"
        return cls(read_json_object(p, "lexicon", LanguageError), source=str(p), bridge=Bridge())

    def lookup(self, word: str, lang: str, kind: str | None = None) -> tuple[Concept, ...]:
        """Concepts a word can mean in ``lang`` (optionally of one kind)."""
        w = word.lower()
        found = self._index.get((lang, w))
        suffixes = NOUN_SUFFIXES.get(lang)
        if found is None and suffixes:
            suffixed = self._suffixed.get((lang, w))
            if suffixed is None:
                suffixed = self._suffixed[(lang, w)] = self._suffix_form(w, lang, suffixes)
            return tuple(c for c in suffixed if kind is None or c.kind == kind)
        return tuple(c for c in found or () if kind is None or c.kind == kind)

    def _suffix_form(self, word: str, lang: str, suffixes: tuple[str, ...]) -> tuple[Concept, ...]:
        """The nouns ``word`` is a form of with or without a nominal suffix (桶子 for the
        file's 桶, 盘 for its 盘子, 盖儿 for 盖子): a Chinese noun is said with 子 or 儿 or
        without, one word. Only where CC-CEDICT does not make ``word`` a different word: it
        lacks it (桶子), or one of its glosses is the noun's English word (瓶 "bottle" for
        瓶子); 本 "root" is not 本子, a notebook. Without CC-CEDICT, none."""
        if self.bridge is None or word in suffixes or not is_han(word):
            return ()
        if word.endswith(suffixes) and len(word) > 1:  # 盖儿: 盖, 盖子
            others = [word[:-1], *(word[:-1] + s for s in suffixes if s != word[-1])]
        else:
            others = [word + suffix for suffix in suffixes]
        glosses = set(self.bridge.glosses(word))
        entry = self.bridge.entry(word)
        known = entry is not None and bool(entry.glosses or entry.classifiers)  # not a verb only
        out: list[Concept] = []
        for other in others:
            for c in self._index.get((lang, other), []):
                if c.kind not in ("names", "categories") or c in out:
                    continue
                english = {f for w in (c.key, *c.words.get("en", ())) for f in forms(w)}
                if not known or glosses & english:
                    out.append(c)
        return tuple(out)

    def is_shade(self, word: str) -> bool:
        """A colour word that names a shade of its concept ("teal" of cyan), not the colour
        itself ("red", 红色)."""
        w = word.strip().lower()
        return any(w in c.shades for c in self.lookup(w, "en", "colors")) or any(
            w in c.shades for c in self.lookup(w, "zh", "colors")
        )

    def measure(self, noun: str, lang: str) -> str | None:
        """The measure word the lexicon gives a name ``noun`` of ``lang`` (None: it gives
        none)."""
        for concept in self.lookup(noun, lang, "names"):
            if lang in concept.measures:
                return concept.measures[lang]
        return None

    def concept(self, kind: str, key: str) -> Concept | None:
        return self._concepts.get((kind, key))

    def concepts(self, kind: str) -> tuple[Concept, ...]:
        return tuple(c for (k, _), c in self._concepts.items() if k == kind)

    def canonical(self, value: str, kind: str) -> str:
        """Canonical key for a map attribute value in either language (``红色`` -> ``red``).

        Values the lexicon does not know are returned lower-cased: a map may use any noun.
        """
        v = value.strip().lower()
        for lang in ("en", "zh"):
            hits = self.lookup(v, lang, kind)
            if hits:
                return hits[0].key
        for base in singulars(v) if kind == "names" else ():  # a map may say "grapes"
            hits = self.lookup(base, "en", kind)
            if hits:
                return hits[0].key
        return v

    def word(self, kind: str, key: str, lang: str, among: Iterable[str] = ()) -> str:
        """The word for a canonical key in a language (the key itself when unknown). A scene
        name that is a category's word ("object") is worded as that category (东西); a name the
        lexicon lacks, in the other language's script, as CC-CEDICT words it (button -> 扣子),
        in the sense the scene's other things ``among`` choose (a chip among resistors: 芯片)."""
        concept = self.concept(kind, key)
        if concept is None and kind == "names":
            concept = self.concept("categories", key)
        if concept is not None:
            return concept.word(lang)
        if kind == "names" and self.bridge is not None:
            return self.bridge.word_in(key, lang, among) or key
        return key


def _concept(kind: str, key: str, entry: Any, source: str) -> Concept:
    if not isinstance(entry, Mapping):
        raise LanguageError(f"{source}: {kind}.{key} must be an object")
    words: dict[str, tuple[str, ...]] = {}
    for lang in ("en", "zh"):
        ws = entry.get(lang, [])
        if not isinstance(ws, list) or not all(isinstance(w, str) and w for w in ws):
            raise LanguageError(f"{source}: {kind}.{key}.{lang} must be a list of words")
        words[lang] = tuple(ws)
    members = entry.get("members", [])
    if not isinstance(members, list):
        raise LanguageError(f"{source}: {kind}.{key}.members must be a list")
    shades = entry.get("shades", [])
    if not isinstance(shades, list) or not all(isinstance(w, str) for w in shades):
        raise LanguageError(f"{source}: {kind}.{key}.shades must be a list of words")
    measures = entry.get("measure", {})
    if not isinstance(measures, Mapping) or not all(
        isinstance(m, str) and len(m) == 1 and lang in words for lang, m in measures.items()
    ):
        raise LanguageError(
            f"{source}: {kind}.{key}.measure must map a language to one measure word"
        )
    loosely = entry.get("loosely", {})
    if not isinstance(loosely, Mapping) or not all(
        lang in words and isinstance(ks, list) and all(isinstance(k, str) for k in ks)
        for lang, ks in loosely.items()
    ):
        raise LanguageError(f"{source}: {kind}.{key}.loosely must map a language to names")
    return Concept(
        key=key,
        kind=kind,
        words=words,
        members=frozenset(members),
        shades=frozenset(w.lower() for w in shades),
        measures=dict(measures),
        loosely={lang: tuple(ks) for lang, ks in loosely.items()},
    )
