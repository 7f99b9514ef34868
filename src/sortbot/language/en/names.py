"""Resolving a head noun to the scene's names: exact, lexicon, categories, WordNet.

The order is from surest to loosest: the name itself; a lexicon synonym ("mug" -> cup); a
Chinese name of a Chinese-valued map the word is CC-CEDICT's gloss of ("mangosteen" -> 山竹); a
category that covers several names ("fruit", "things"); WordNet synonymy and hyponymy ("granny
smith" -> apple); WordNet hypernymy as a category ("citrus" -> lemon, orange); and, for
containers only, Wu-Palmer similarity ("bin" -> basket when only baskets are there: any
container will do as a destination). Sibling objects are never merged: "kiwi" on a table of
apples is reported as an unknown name, not silently taken for an apple.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

from sortbot.language.base import Vocabulary
from sortbot.language.en.resources import EnglishWords
from sortbot.language.en.wordnet import Synset, SynsetKey, WordNet
from sortbot.language.lexicon import Lexicon

Kind = Literal["name", "category", "platform", "unknown", "other"]
PLATFORM = "platform"
EVERYTHING = "object"
_CACHE_LIMIT = 20_000


@dataclass(frozen=True)
class Resolution:
    """What a noun refers to in a scene."""

    kind: Kind
    name: str | None = None
    names: frozenset[str] = frozenset()
    unknown: str | None = None
    container: bool = False  # every name it covers is a destination
    approximate: bool = False  # another container word, taken for the nearest one ("bin")

    @property
    def named(self) -> frozenset[str]:
        """Every vocabulary name the noun refers to: ``names``, or its one ``name``."""
        return self.names or frozenset({self.name} if self.name else ())


class NameResolver:
    """Head noun -> :class:`Resolution`, memoised per instance."""

    def __init__(self, lexicon: Lexicon, words: EnglishWords, wn: WordNet) -> None:
        self._lex = lexicon
        self._words = words
        self._wn = wn
        self._cache: dict[tuple[str, Vocabulary], Resolution] = {}
        self._container_keys: tuple[tuple[SynsetKey, ...], tuple[SynsetKey, ...]] | None = None
        self._surface_keys: tuple[SynsetKey, ...] | None = None

    def resolve(self, lemma: str, vocab: Vocabulary) -> Resolution:
        key = (lemma, vocab)
        found = self._cache.get(key)
        if found is None:
            found = self._resolve(lemma, vocab)
            if len(self._cache) >= _CACHE_LIMIT:
                self._cache.clear()
            self._cache[key] = found
        return found

    def is_container_word(self, lemma: str) -> bool:
        """Whether a noun names a container (WordNet: a kind of container or receptacle).

        Vehicles are not: WordNet files wheeled vehicles under container ("car", "truck"), but a
        toy car on the table is an object, never the nearest box.
        """
        for c in self._lex.lookup(lemma, "en", "categories"):
            if c.key == "container":
                return True
        roots, vehicles = self._containers()
        wn = self._wn
        return any(
            any(wn.is_a(s.key, r) for r in roots) and not any(wn.is_a(s.key, v) for v in vehicles)
            for s in wn.synsets(_wn_form(lemma), "n", limit=3)
        )

    def is_everything_word(self, lemma: str) -> bool:
        """Whether a noun names any object at all ("thing", "stuff", "item": en.json)."""
        return lemma in self._words.everything_words

    def is_measure_word(self, lemma: str) -> bool:
        """Whether a noun measures out a thing ("roll", "bar", "piece": en.json measure_nouns)."""
        return lemma in self._words.measure_nouns

    def is_object_word(self, lemma: str) -> bool:
        """Whether a noun can name a thing on the platform (fruit, artifact, ...)."""
        if self._lex.lookup(lemma, "en", "names") or self._lex.lookup(lemma, "en", "categories"):
            return True
        syns = self._wn.synsets(_wn_form(lemma), "n")
        if not syns:
            return True  # not an English word we know: let the reasoning report it
        # or its plural is a thing WordNet lists on its own ("sprinkles", the food; a
        # "sprinkle" is light rain)
        plural = self._wn.synsets(_wn_form(lemma) + "s", "n", limit=2)
        return any(s.lexfile in self._words.object_lexfiles for s in (*syns[:2], *plural))

    # -- resolution steps --------------------------------------------------------------------

    def _resolve(self, lemma: str, vocab: Vocabulary) -> Resolution:
        if lemma in vocab.names:
            return _res(vocab, lemma, {lemma})
        if lemma in self._words.neutral and lemma not in self._words.everything_words:
            return Resolution("other")  # "the colour of", "the size of"
        for c in self._lex.lookup(lemma, "en", "names"):
            if c.key in vocab.names:
                return _res(vocab, c.key, {c.key})
        bridged = self._lex.bridge.chinese_names(lemma, vocab.names) if self._lex.bridge else ()
        if bridged:  # a Chinese-valued map: 山竹 for "mangosteen" (CC-CEDICT's gloss)
            return _res(vocab, bridged[0], set(bridged))
        platform = any(c.key == PLATFORM for c in self._lex.lookup(lemma, "en", "names"))
        if platform or lemma in self._words.platform_words or self._is_surface_word(lemma):
            return Resolution("platform", PLATFORM)
        things = vocab.names - vocab.containers
        if lemma in self._words.everything_words:
            return _res(vocab, EVERYTHING, things, category=True)
        for c in self._lex.lookup(lemma, "en", "categories"):
            covered = things if "*" in c.members else c.members & vocab.names
            # a name the lexicon does not know ("fig", "papaya") is in the category when
            # WordNet files it under the category's word ("fruit")
            covered |= self._kinds_of(lemma, things - self._known_names(things))
            if covered:
                return _res(vocab, c.key, covered, category=True)
        return self._by_wordnet(lemma, vocab)

    def _known_names(self, names: frozenset[str]) -> frozenset[str]:
        return frozenset(n for n in names if self._lex.lookup(n, "en", "names"))

    def _kinds_of(self, lemma: str, names: frozenset[str]) -> frozenset[str]:
        """The names WordNet files (as objects) under ``lemma``."""
        if not names:
            return frozenset()
        wn = self._wn
        mine = [s.key for s in self._object_senses(lemma)]
        return frozenset(
            n for n in names if any(wn.is_a(s.key, k) for s in self._object_senses(n) for k in mine)
        )

    def _object_senses(self, lemma: str) -> list[Synset]:
        """The noun senses of ``lemma`` that can be things on the platform (not "peach" the
        colour, which is also "apricot")."""
        senses = self._wn.synsets(_wn_form(lemma), "n")
        return [s for s in senses if s.lexfile in self._words.object_lexfiles]

    def _by_wordnet(self, lemma: str, vocab: Vocabulary) -> Resolution:
        wn = self._wn
        senses = wn.synsets(_wn_form(lemma), "n")
        if not senses:
            return Resolution("unknown", unknown=lemma)
        # senses that are things, so a shared colour sense ("peach", "apricot") merges nothing
        mine = self._lexicon_senses(
            lemma, {s.key for s in senses if s.lexfile in self._words.object_lexfiles}
        )
        # ("the plants": WordNet files the flora sense with the widest nouns, a category only)
        wide = {s.key for s in senses if s.lexfile in self._words.category_lexfiles}
        same: set[str] = set()
        kinds_of: set[str] = set()
        covers: set[str] = set()
        for name in sorted(vocab.names):
            for s in (s for w in _map_words(name, vocab) for s in wn.synsets(_wn_form(w), "n")):
                if s.key in mine:
                    same.add(name)
                elif any(wn.is_a(k, s.key) for k in mine):
                    kinds_of.add(name)  # the word is a kind of this name
                elif any(wn.is_a(s.key, k) for k in mine | wide):
                    covers.add(name)  # the word is a category over this name
        for found in (same, kinds_of):
            if found:
                return _res(vocab, lemma if len(found) > 1 else min(found), found, category=True)
        if covers:
            containers = self.is_container_word(lemma)
            pool = covers & vocab.containers if containers else covers - vocab.containers
            if pool:
                return _res(vocab, lemma, pool, category=True)
        if self.is_container_word(lemma):
            near = self._nearest_container(mine, vocab)
            if near:
                taken = _res(vocab, lemma if len(near) > 1 else min(near), near, category=True)
                return replace(taken, approximate=True)
        if self.is_object_word(lemma):
            return Resolution("unknown", unknown=lemma)
        return Resolution("other")

    def _lexicon_senses(self, lemma: str, mine: set[SynsetKey]) -> set[SynsetKey]:
        """Of a word the lexicon files as a name, the senses it shares with that name's other
        words: the lexicon says which thing it is ("tin" is a can, not WordNet's tea
        canister, also called a tin); all of ``mine`` when it shares none or is not filed."""
        shared: set[SynsetKey] = set()
        for c in self._lex.lookup(lemma, "en", "names"):
            for word in {c.key, *c.words.get("en", ())} - {lemma}:
                shared |= mine & {s.key for s in self._wn.synsets(_wn_form(word), "n")}
        return shared or mine

    def _nearest_container(self, mine: set[SynsetKey], vocab: Vocabulary) -> set[str]:
        best, names = 0.0, set()
        for name in vocab.containers:
            score = max(
                (
                    self._wn.wup(k, s.key)
                    for k in mine
                    for s in self._wn.synsets(_wn_form(name), "n")
                ),
                default=0.0,
            )
            if score > best + 1e-9:
                best, names = score, {name}
            elif abs(score - best) <= 1e-9 and score > 0:
                names.add(name)
        return names if best >= self._words.container_min else set()

    def _is_surface_word(self, lemma: str) -> bool:
        """Whether a noun's first sense is a surface things stand on ("shelf", "desk",
        "countertop", "deck"): said of the table, it names the platform. A container is not
        ("tray": WordNet files it under container), nor a noun whose usual sense is another."""
        if self._surface_keys is None:
            self._surface_keys = self._keys(self._words.platform_synsets)
        wn = self._wn
        first = wn.synsets(_wn_form(lemma), "n", limit=1)
        return (
            bool(first)
            and any(wn.is_a(first[0].key, r) for r in self._surface_keys)
            and (not self.is_container_word(lemma))
        )

    def _containers(self) -> tuple[tuple[SynsetKey, ...], tuple[SynsetKey, ...]]:
        """The container roots and the roots excluded from them (vehicles)."""
        if self._container_keys is None:
            self._container_keys = (
                self._keys(self._words.container_synsets),
                self._keys(self._words.not_container_synsets),
            )
        return self._container_keys

    def _keys(self, names: tuple[str, ...]) -> tuple[SynsetKey, ...]:
        found = (self._wn.synset_named(n) for n in names)
        return tuple(s.key for s in found if s is not None)


def _map_words(name: str, vocab: Vocabulary) -> tuple[str, ...]:
    """The words the map itself uses for a vocabulary name, as WordNet is asked about them:
    a map's "bun" that the lexicon files as bread is a bun, so a muffin (a kind of bread) is
    not one of them; the name itself where the map's words are its own or not English.

    >>> _map_words("bread", Vocabulary(frozenset({"bread"}), frozenset(), labels=frozenset({("bun", "bread")})))
    ('bun',)
    >>> _map_words("apple", Vocabulary(frozenset({"apple"}), frozenset(), labels=frozenset({("苹果", "apple")})))
    ('apple',)
    """
    own = sorted(w for w, n in vocab.labels if n == name and w.isascii())
    return tuple(own) or (name,)


def _wn_form(lemma: str) -> str:
    return lemma.replace(" ", "_")


def _res(
    vocab: Vocabulary, name: str, names: set[str] | frozenset[str], category: bool = False
) -> Resolution:
    names = frozenset(names)
    single = next(iter(names)) if len(names) == 1 else None
    kind: Kind = "category" if category and single is None else "name"
    return Resolution(
        kind,
        single or name,
        names,
        container=bool(names) and names <= vocab.containers,
    )
