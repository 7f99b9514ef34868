"""Words of one language for the scene names of the other, through CC-CEDICT.

The hand-written lexicon stays the override; the bridge answers what it does not know:

- a Chinese noun means the English scene names that are one of its glosses (扣子 "button"), or
  the head of one (线轴 "thread spool" is a spool), singular or plural, one word or several
  (红薯 "sweet potato" is ``sweet_potato``);
- an English noun means the Chinese scene names it is a gloss (or a gloss's head) of
  ("mangosteen" for 山竹);
- replies name an English-valued object in Chinese (button -> 扣子) and a Chinese-valued one in
  English, with the measure word CEDICT gives the noun.

A gloss's head stands for the whole only when English does not make the whole a thing of its
own: WordNet knows "sweet potato" and does not file it under potato, so 红薯 never means the
potato of a table without sweet potatoes, while "thread spool", which WordNet lacks, is a spool.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Collection, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from sortbot.language.cedict import PERSON_SUFFIXES, Cedict, Entry, load_cedict, usage
from sortbot.language.text import is_han

if TYPE_CHECKING:
    from sortbot.language.en.wordnet import Synset, SynsetKey, WordNet
    from sortbot.language.zh.cilin import Cilin

#: English nouns of groups: a classifier glossed with one also counts bunches (把 "bunch").
_GROUP_NOUNS = frozenset(
    {"bunch", "bundle", "handful", "pair", "set", "group", "cluster", "dozen", "batch", "pile"}
)
#: Hypernym steps from a scene name up to a gloss that is its category (vial -> bottle: 1),
#: and the gloss's senses tried (its commonest first).
_KIND_STEPS = 2
_KIND_SENSES = 3
#: A classifier given first to this many times fewer nouns than another of a noun's is that
#: noun's special one (枝 2, 根 43 nouns): the commoner is said.
_RARE_FACTOR = 4
#: WordNet's lexicographer files of physical things (animal, artifact, body, food, object,
#: plant, substance): the senses a thing on a table has.
_THING_FILES = frozenset({5, 6, 8, 13, 17, 20, 27})
#: Hypernym steps from a scene name up to the head gloss of a compound that names it: the
#: modifier narrows, so the thing may lie a step deeper (baguette, French bread, white bread,
#: bread).
_COMPOUND_STEPS = 3
#: The shortest word of a modifier's taken as a clue in a definition (not "of", "a").
_CLUE_LETTERS = 3
#: Adjectives of WordNet's definitions that frame rather than describe ("used for", "made
#: of") or say a size, which is relative (contracts: big/small among things of one name).
_FRAMING = frozenset(
    {"used", "made", "then", "such", "other", "same", "various", "certain", "usual",
     "small", "large", "big", "little", "long", "short"}
)  # fmt: skip
#: The fewest characters of a compound a definition must say to name the thing by it.
_DEFINED_PARTS = 2
_WORDS = re.compile(r"[a-z]+(?:-[a-z]+)*")
#: Entries of the reply-word memo (one per name and scene); cleared beyond it.
_MEMO_LIMIT = 20_000
#: The senses of a name among which the scene's domain chooses (commonest first).
_DOMAIN_SENSES = 8
#: How near the scene's other things a word Cilin lacks is taken to be: as two things of
#: different kinds (Cilin's codes first differing at the second level score 0.1-0.65).
_UNPLACED = 0.5
#: WordNet's lexicographer file of artifacts (noun.artifact).
_ARTIFACT_FILE = 6
#: Cilin's major class of things (物: B); A is people, C time and space, D abstractions...
_CILIN_THINGS = "B"
#: Cilin's classes of tools and machines (Bo) and of things in use (Bp: pots, bottles).
_CILIN_TOOLS = ("Bo", "Bp")


def singulars(word: str) -> tuple[str, ...]:
    """The singular forms an English plural may have, most specific first
    ("berries" -> "berry", "boxes" -> "box", "grapes" -> "grape"); () when it is no plural.

    >>> singulars("cherries")
    ('cherry', 'cherrie', 'cherri')
    >>> singulars("kiwi")
    ()
    """
    if not word.isascii() or len(word) < 3 or not word.endswith("s") or word.endswith("ss"):
        return ()
    out = []
    if word.endswith("ies"):
        out.append(word[:-3] + "y")
    out.append(word[:-1])
    if word.endswith("es"):
        out.append(word[:-2])
    return tuple(out)


def _same_sense(a: Sequence[str], b: Sequence[str]) -> bool:
    """Two words' glosses (main first) say one sense: each main gloss is a gloss of the other,
    or every gloss of one is a gloss of the other."""
    fa = [forms(g) for g in a]
    fb = [forms(g) for g in b]
    all_a, all_b = frozenset().union(*fa), frozenset().union(*fb)
    mutual = bool(fa[0] & all_b) and bool(fb[0] & all_a)
    return mutual or all(f & all_b for f in fa) or all(f & all_a for f in fb)


def forms(phrase: str) -> frozenset[str]:
    """A name or gloss as words (``sweet_potato`` -> "sweet potato"), its singulars and, when
    it is several words, them written as one ("pine cone", "pinecone").

    >>> sorted(forms("Chopsticks"))
    ['chopstick', 'chopsticks']
    """
    words = phrase.strip().lower().replace("_", " ").replace("-", " ").split()
    if not words:
        return frozenset()
    head = " ".join(words[:-1])
    out = {" ".join(words), *((head + " " + s).strip() for s in singulars(words[-1]))}
    return frozenset(out | ({"".join(w.split()) for w in out} if len(words) > 1 else set()))


@dataclass(frozen=True)
class _Direction:
    """How a scene name of the other language is told and worded in one language."""

    foreign: Callable[[str], bool]
    word: Callable[[Bridge, str, Iterable[str]], str | None]


@dataclass(frozen=True)
class _Domain:
    """What the scene says of a name of several senses: the sense its other things choose,
    the name's other senses, and the other things' Chinese words."""

    senses: frozenset[SynsetKey]
    alt: frozenset[SynsetKey]
    words: tuple[str, ...]
    #: the sense's words that hold the name ("light bulb", "microchip"): a word CEDICT
    #: glosses with one is this sense's
    lemmas: tuple[str, ...] = ()


class Bridge:
    """CC-CEDICT between the two languages; loads the index on first use, memoised."""

    def __init__(
        self,
        index: Callable[[], Cedict] = load_cedict,
        wordnet: Callable[[], WordNet | None] | None = None,
        cilin: Callable[[], Cilin | None] | None = None,
    ) -> None:
        self._index_of = index
        self._wordnet_of = wordnet or _default_wordnet
        self._index: Cedict | None = None
        self._wn: WordNet | None = None
        self._wn_loaded = False
        self._kind_memo: dict[tuple[str, str], bool] = {}
        self._primary_counts: dict[str, int] | None = None
        self._fit_memo: dict[tuple[str, str], bool] = {}
        self._word_memo: dict[tuple[str, tuple[str, ...]], str | None] = {}
        self._forms_memo: dict[str, frozenset[str]] = {}
        self._domain_memo: dict[tuple[tuple[SynsetKey, ...], tuple[str, ...]], SynsetKey] = {}
        self._cilin_of = cilin or _default_cilin
        self._cilin_db: Cilin | None = None
        self._cilin_loaded = False

    @property
    def index(self) -> Cedict:
        if self._index is None:
            self._index = self._index_of()
        return self._index

    def entry(self, word: str) -> Entry | None:
        """CEDICT's entry of a Chinese word."""
        return self.index.entry(word) if is_han(word) else None

    def glosses(self, word: str) -> tuple[str, ...]:
        """CEDICT's noun glosses of a Chinese word (normalised phrases), main sense first."""
        entry = self.index.entry(word) if is_han(word) else None
        return entry.glosses if entry else ()

    def classifiers(self, word: str) -> tuple[str, ...]:
        """CEDICT's measure words for a Chinese noun (CL:根[gen1],...), in its order."""
        entry = self.index.entry(word) if is_han(word) else None
        return entry.classifiers if entry else ()

    def classifier(self, noun: str, counting: Collection[str]) -> str | None:
        """The measure word that counts one ``noun`` in a reply, from CEDICT's (``None``: none
        fits, say 个). ``counting`` are the measure words of single things (not 双, 串, 瓶).

        CEDICT lists the usual one first, so 个 first is 个 (苹果 个,颗); otherwise the first
        that counts single things, passing over one CEDICT rarely gives any noun first when a
        much commoner one follows (香蕉 枝,根,个,把: 枝 is a branch of them, 根) and one that
        also counts a bunch unless it comes first (把: 剪刀's, not 香蕉's). A noun whose only
        classifier counts a pair is one thing (眼镜 副)."""
        cls = self.classifiers(noun)
        if not cls or cls[0] == "个":
            return None
        found = [
            c
            for c in cls
            if c in counting and c != "个" and (c == cls[0] or not self._counts_groups(c))
        ]
        if not found:
            return cls[0] if len(cls) == 1 and cls[0] != "个" and len(cls[0]) == 1 else None
        primary = self._primary()
        best = max(primary.get(c, 0) for c in found)
        usual = [c for c in found if primary.get(c, 0) * _RARE_FACTOR >= best]
        return usual[0]

    def english_names(
        self, word: str, names: Iterable[str], senses: int | None = None
    ) -> tuple[str, ...]:
        """The English names among ``names`` the Chinese ``word`` means: those that are one of
        its glosses (the first ``senses`` of them; all when None), in the glosses' order, else
        those that are a gloss's head."""
        english = [n for n in names if n.isascii()]
        glosses = self.glosses(word)[:senses] if english else ()
        return self._matches(glosses, english)

    def names_glossed(self, glosses: tuple[str, ...], names: list[str]) -> tuple[str, ...]:
        """The English ``names`` that English ``glosses`` say, as :meth:`english_names` reads a
        word's CC-CEDICT glosses: one of them, else a gloss's head ("cotton pad": pad)."""
        return self._matches(glosses, names)

    def english_composed(self, word: str, names: Iterable[str]) -> tuple[str, ...]:
        """The English names among ``names`` that a Chinese compound CEDICT lacks names part by
        part: a head (the end of the word, Chinese compounds are head-final) glossed with the
        name's last word and a modifier one of whose glosses ends with the name's first part
        (纸杯蛋糕: 纸杯 "paper cup" + 蛋糕 "cake" is a cupcake, cup + cake; 花园地精: garden
        gnome). A name written as one word is tried at each cut (cup|cake)."""
        if not is_han(word) or len(word) < 3 or self.glosses(word):
            return ()
        cuts = [(self.glosses(word[:c]), self.glosses(word[c:])) for c in range(1, len(word))]
        return tuple(
            name
            for name in names
            if name.isascii()
            and any(
                front and tail and self._matches(tail, [head]) and _ends_with(front, modifier)
                for modifier, head in _name_parts(name)
                for front, tail in cuts
            )
        )

    def english_agents(self, word: str, names: Iterable[str]) -> tuple[str, ...]:
        """The English names among ``names`` that are tools named by what they do (sprayer,
        sprinkler, mixer: a verb and "-er", an artifact in WordNet) which a Chinese word names
        the Chinese way, the action then the thing that does it (喷壶: 喷 "to spray" + 壶
        "pot"). The word's own glosses did not name them ("spray bottle")."""
        wn = self._wordnet()
        if wn is None or not is_han(word) or len(word) < 2:
            return ()
        actions: set[str] = set()  # what the word's start says it does (喷: spray, ...)
        for cut in range(1, len(word)):
            verb = self.index.entry(word[:cut])
            actions.update(verb.actions if verb else ())
        if not actions or not any(self._tool(word[cut:]) for cut in range(1, len(word))):
            return ()  # 开瓶器: 开 "to open" ... 器 "device", an object between them
        found = []
        for name in names:
            stems = [st for st in _agent_stems(name) if wn.synsets(st, "v", limit=1)]
            if stems and actions & set(stems) and self._is_artifact(name):
                found.append(name)
        return tuple(found)

    def _tool(self, word: str) -> bool:
        """A Chinese word for a tool or vessel: Cilin files it so (Bo machines and tools, Bp
        things in use: 壶, 器, 刀; not 泉, a spring), or, for a word Cilin lacks, CEDICT's main
        gloss is an artifact in WordNet."""
        cilin = self._cilin()
        codes = cilin.senses(word) if cilin is not None and word in cilin else ()
        if codes:
            return any(c.startswith(_CILIN_TOOLS) for c in codes)
        glosses = self.glosses(word)
        return bool(glosses) and self._is_artifact(glosses[0])

    def _is_artifact(self, phrase: str) -> bool:
        """WordNet's commonest sense of the noun that is a physical thing is an artifact."""
        senses = self._thing_senses(phrase)
        wn = self._wordnet()
        return wn is not None and any(wn.synset(k).lexfile == _ARTIFACT_FILE for k in senses)

    def english_headed(
        self, word: str, names: Iterable[str], among: Iterable[str] | None = None
    ) -> tuple[str, ...]:
        """The English names among ``names`` that a Chinese compound CEDICT lacks names by its
        head, the longest end of the word CEDICT glosses (Chinese compounds are head-final):
        the name's thing sense has the head's gloss as a word of its own (数据线, 线 "thread;
        string; wire; line": WordNet's {cable, line}), or is a kind of it within
        ``_COMPOUND_STEPS`` (法国面包, 面包 "bread": a baguette, French bread, white bread,
        bread), or a sibling kind, a kind of what the gloss is a kind of, when the modifier
        says how it differs (球根, 根 "root" + 球 "ball": the bulb, a plant organ as a root is,
        WordNet's "thickened globular underground stem"). The more of the modifier's words (its
        glosses, and the adjectives WordNet derives from them: globe, globular) the name's
        WordNet definition says, the higher the name ranks; the best are returned. A compound CEDICT has is read by its
        glosses instead, and a head that names no scene thing names nothing (no shorter head
        is tried: 法国面包 is no 包, a bag). When WordNet has the compound said in English (黑麦面包,
        "rye bread") only a name of that kind is named. Each name's sense is the one the scene's
        things ``among`` (all of ``names`` when None) choose (:meth:`_in_domain`)."""
        read = self._unglossed_compound(word, names, among)
        if read is None:
            return ()
        wn, english, scene = read
        for cut in range(1, len(word)):
            heads = self.glosses(word[cut:])
            if not heads:
                continue
            clues = self._clues(wn, word[:cut])
            whole = self._whole(wn, word[:cut], heads)
            features = self._features(wn, heads[0])
            scored = {
                n: found
                for n in english
                if (found := self._headed(wn, n, heads, clues, scene, features))
                and (
                    not whole
                    or any(
                        wn.is_a(k, w, _KIND_STEPS)
                        for k in self._thing_senses(n, scene)
                        for w in whole
                    )
                )
            }
            if not scored:
                return ()
            # a thing that is only defined as the head's thing is (rel 0: 颜料罐's "metal"
            # stencil) never outranks one the head names or has as a kind (the paint pot)
            ranked = {n: (rel > 0, said, rel) for n, (said, rel) in scored.items()}
            best = max(ranked.values())
            if not best[0] and 3 in self._head_relations(wn, word, scene).values():
                return ()  # the pot is a name the lexicon has: not looked up here
            return tuple(n for n in english if ranked.get(n) == best)
        return ()

    def _headed(
        self,
        wn: WordNet,
        name: str,
        heads: tuple[str, ...],
        clues: frozenset[str],
        among: Sequence[str] = (),
        features: frozenset[str] = frozenset(),
    ) -> tuple[int, int] | None:
        """How a compound with these head glosses and modifier clues names ``name``: (how
        many of the modifier's words the name's definition says, 3 the gloss is a word of the
        name's sense, 2 a kind of it, 1 a sibling kind, 0 a thing its definition says to be
        what the head's main gloss is defined to be, one of ``features``: 采血针, 针 "needle",
        "a sharp pointed implement": the lancet, "a surgical knife with a pointed
        double-edged blade"), or None. The definition saying more
        of the modifier ranks first (手术刀, 手术 "surgery": the scalpel, "a thin straight
        surgical knife used in dissection and surgery", before the lancet, "a surgical knife
        with a pointed double-edged blade")."""
        for key in self._thing_senses(name, among):
            synset = wn.synset(key)
            said = len(clues & set(_WORDS.findall(synset.definition.lower())))
            rel = 0
            for gloss in heads:
                lemma = _singular_phrase(gloss).replace(" ", "_")
                if lemma in synset.lemmas or gloss.replace(" ", "_") in synset.lemmas:
                    rel = 3
                    break
                for kind in wn.synsets(lemma, "n", limit=_KIND_SENSES):
                    if wn.is_a(key, kind.key, _COMPOUND_STEPS):
                        rel = max(rel, 2)
                    elif any(wn.is_a(key, up, _KIND_STEPS) for up in kind.hypernyms):
                        rel = max(rel, 1)
            if rel >= 2 or (rel == 1 and said):
                return said, rel
            if features & set(_WORDS.findall(synset.definition.lower())):
                return said, 0
        return None

    def _unglossed_compound(
        self, word: str, names: Iterable[str], among: Iterable[str] | None
    ) -> tuple[WordNet, list[str], list[str]] | None:
        """What reading a Chinese compound CEDICT lacks against the scene takes: WordNet, the
        English ``names`` and the scene's English names (``among``, all of ``names`` when
        None); None for a word CEDICT glosses, no compound, or no WordNet or English name."""
        if not is_han(word) or len(set(word)) < 2 or self.glosses(word):
            return None  # 画画, 看看: a word said twice (a verb's reduplication), no compound
        wn = self._wordnet()
        english = sorted(n for n in names if n.isascii())
        if wn is None or not english:
            return None
        return wn, english, english if among is None else sorted(n for n in among if n.isascii())

    def english_defined(
        self, word: str, names: Iterable[str], among: Iterable[str] | None = None
    ) -> tuple[str, ...]:
        """The English names among ``names`` whose WordNet definition says what the
        characters of a Chinese compound CEDICT lacks say, when its head names no scene thing
        by kind: each character's noun glosses and verbs, as base forms, against the
        definition's words as base forms (止血带, 止 "to stop" + 血 "blood" + 带 "band": the
        tourniquet, "bandage that stops the flow of blood"; 针插, 针 "pin" + 插 "to stick
        in": the pincushion, "a small stiff cushion into which pins are stuck"). More than
        half of the characters, and at least two, must be said; the names saying the most
        are returned. Each name's sense is the one the scene's things ``among`` choose."""
        read = self._unglossed_compound(word, names, among)
        if read is None:
            return ()
        wn, english, scene = read
        parts = [self._said_by(wn, ch) for ch in word]
        need = max(_DEFINED_PARTS, len(word) // 2 + 1)
        scored: dict[str, int] = {}
        for name in english:
            for key in self._thing_senses(name, scene):
                synset = wn.synset(key)
                told = _base_words(wn, " ".join((synset.definition, *synset.lemmas)))
                said = sum(1 for part in parts if part & told)
                if said >= need:
                    scored[name] = max(scored.get(name, 0), said)
        best = max(scored.values(), default=0)
        found = tuple(n for n in english if best and scored.get(n) == best)
        headed = self._head_relations(wn, word, scene) if found else {}
        own = any(rel == 3 for rel in headed.values())
        if own and not any(headed.get(n, 0) >= 2 for n in found):
            return ()  # 颜料罐 is the paint pot, not the stencil "paint can pass" through
        return found

    def _head_relations(self, wn: WordNet, word: str, scene: Sequence[str]) -> dict[str, int]:
        """How the compound's head (its longest glossed end) names each English name of the
        ``scene`` it names (:meth:`_headed`'s relation: 3 a gloss is the name's own word, 罐
        "can; jar; pot" and the pot; 2 a kind of it; 1 a sibling kind; 0 by definition)."""
        for cut in range(1, len(word)):
            heads = self.glosses(word[cut:])
            if heads:
                found = {n: self._headed(wn, n, heads, frozenset(), scene) for n in scene}
                return {n: f[1] for n, f in found.items() if f is not None}
        return {}

    def _said_by(self, wn: WordNet, char: str) -> frozenset[str]:
        """What a character says in English, as base forms: the head word of each of its noun
        glosses and each of its verbs (插 "stick in; pierce", "to insert": stick, pierce,
        insert)."""
        entry = self.index.entry(char)
        if entry is None:
            return frozenset()
        heads = [_key_word(p) for p in (*entry.glosses, *entry.actions)]
        return _base_words(wn, " ".join(h for h in heads if h))

    def _features(self, wn: WordNet, gloss: str) -> frozenset[str]:
        """What a head gloss's thing is defined to be: the adjectives of the definitions of its
        first physical senses (needle: "a sharp pointed implement": sharp, pointed)."""
        out: set[str] = set()
        lemma = _singular_phrase(gloss).replace(" ", "_")
        for synset in wn.synsets(lemma, "n", limit=_KIND_SENSES):
            if synset.lexfile in _THING_FILES:
                words = _WORDS.findall(synset.definition.lower())
                out.update(w for w in words if len(w) >= _CLUE_LETTERS and wn.has(w, "a"))
        return frozenset(out - _FRAMING)

    def _whole(self, wn: WordNet, modifier: str, heads: tuple[str, ...]) -> list[SynsetKey]:
        """The WordNet senses of the compound said in English, a modifier's gloss then the
        head's ("rye" + "bread": rye bread): a thing of its own the name must be (a bagel is
        no rye bread)."""
        return [
            synset.key
            for gloss in self.glosses(modifier)
            for head in heads
            for synset in wn.synsets(f"{gloss} {_singular_phrase(head)}".replace(" ", "_"), "n")
        ]

    def _clues(self, wn: WordNet, modifier: str) -> frozenset[str]:
        """The English words a compound's modifier may leave in a definition: its noun
        glosses' words and the adjectives WordNet derives from their senses (球 "ball; globe":
        globular, spherical)."""
        out: set[str] = set()
        for gloss in self.glosses(modifier):
            out.update(gloss.split())
            for synset in wn.synsets(_singular_phrase(gloss).replace(" ", "_"), "n"):
                for other in synset.derived:
                    out.update(w for lemma in wn.synset(other).lemmas for w in lemma.split("_"))
        return frozenset(w for w in out if len(w) >= _CLUE_LETTERS)

    def english_synonyms(self, word: str, names: Iterable[str]) -> tuple[str, ...]:
        """The English names among ``names`` whose WordNet sense (the commonest physical one,
        else the commonest) has the Chinese word's main noun gloss as a synonym (矮人 "dwarf":
        a gnome, WordNet's {gnome, dwarf}), where the name is that sense's first word: 家
        "home" is no plate, whose commonest physical sense is {home plate, home, plate}."""
        names = list(names)
        glosses = self.glosses(word)
        wn = self._wordnet()
        if not glosses or wn is None:
            return ()
        lemma = _singular_phrase(glosses[0]).replace(" ", "_")
        return tuple(
            name
            for name in names
            if name.isascii()
            and not forms(name) & forms(glosses[0])
            and any(
                lemma in lemmas and lemmas[0] == name.strip().lower().replace(" ", "_")
                for lemmas in (wn.synset(k).lemmas for k in self._thing_senses(name, names))
            )
        )

    def synonym_words(self, name: str, among: Sequence[str] = ()) -> tuple[str, ...]:
        """The Chinese words of several characters that name an English scene name through a
        WordNet synonym (:meth:`english_synonyms`: 矮人 "dwarf", 侏儒 for a gnome), for the
        scene's reading to keep them whole (jieba cuts 小矮人 into 小 + 矮 + 人)."""
        wn = self._wordnet()
        if wn is None or not name.isascii():
            return ()
        scene = [*among] if name in among else [name, *among]
        own = name.strip().lower().replace(" ", "_")
        found: list[str] = []
        for key in self._thing_senses(name, scene):
            for lemma in wn.synset(key).lemmas:
                if lemma == own:
                    continue
                for word in self.index.words_for(lemma.replace("_", " ")):
                    whole = "~" not in word and len(word) > 1 and word not in found
                    if whole and name in self.english_synonyms(word, scene):
                        found.append(word)
        return tuple(found)

    def english_kinds(
        self, word: str, names: Iterable[str], senses: int | None = None
    ) -> tuple[str, ...]:
        """The English names among ``names`` that WordNet files under a noun gloss of the
        Chinese ``word`` (药瓶 "medicine bottle": a vial is a bottle), the main gloss first:
        the word is their category, as "bottle" is in English. A gloss WordNet lacks stands
        for its head ("medicine bottle" for "bottle"). Within ``_KIND_STEPS`` hypernym steps,
        so a wide gloss ("device") names no scene thing."""
        english = sorted(n for n in names if n.isascii())
        if not english:
            return ()
        wn = self._wordnet()
        if wn is None:
            return ()
        for gloss in self.glosses(word)[:senses]:
            keys = [s.key for s in wn.synsets(_wordnet_head(wn, gloss), "n", limit=_KIND_SENSES)]
            found = tuple(
                n
                for n in english
                if any(
                    wn.is_a(s.key, k, _KIND_STEPS)
                    for s in wn.synsets(n.replace(" ", "_"), "n")
                    for k in keys
                )
            )
            if found:
                return found
        return ()

    def chinese_names(self, lemma: str, names: Iterable[str]) -> tuple[str, ...]:
        """The Chinese names among ``names`` the English ``lemma`` means (it is one of their
        glosses, else the head of one)."""
        exact: list[str] = []
        headed: list[str] = []
        for name in sorted(n for n in names if is_han(n)):
            found = self._matches(self.glosses(name), [lemma])
            if found:
                (exact if self.exact(self.glosses(name), lemma) else headed).append(name)
        return tuple(exact or headed)

    def synonyms(self, word: str, names: Iterable[str]) -> tuple[str, ...]:
        """The Chinese names among ``names`` that mean what the Chinese ``word`` means: the
        main noun gloss of each is a noun gloss of the other (铁锹 "spade; shovel" and 铲子
        "shovel; spade; ..."), or every gloss of one is a gloss of the other (松球 "pine cone"
        and 松果 "pine cone; strobile"). A sense that is neither's main one (桶 "bucket; can;
        barrel" and 罐头 "can") is no synonymy, nor is one word's main sense that the other has
        beside a main sense of its own (量筒 "graduated measuring cylinder" and 量杯 "measuring
        cup; graduated measuring cylinder": a measuring cup is no cylinder)."""
        mine = self.glosses(word)
        if not mine:
            return ()
        found = []
        for name in sorted(n for n in names if is_han(n) and n != word):
            theirs = self.glosses(name)
            if theirs and _same_sense(mine, theirs):
                found.append(name)
        return tuple(found)

    @staticmethod
    def name_phrases(name: str) -> list[str]:
        """The gloss phrases an English name may be in CEDICT, most specific first: as written,
        its singulars, then written as one word split in two ("teabag": "tea bag")."""
        return [*_ordered(forms(name)), *_split_compound(name)]

    def chinese_word(self, name: str, among: Iterable[str] = ()) -> str | None:
        """The Chinese word for an English name: the headword a speaker would say for it, for
        the name as written, its singular, then a name written as one word split in two
        ("pinecone": "pine cone", 松球; "paintbrush"). A single character found first gives way
        to a word of several found for a later form: it is mostly bound or literary. A plural
        gloss stands for the name when WordNet does not make the plural a thing of its own
        (拖鞋 "slippers"; not "bowls", 滚球, the game).

        Among a phrase's headwords one that mostly means something else, or that CEDICT
        gives first as a verb (夹持 "to clamp; tongs"), comes last, after a
        word a gloss of which the name heads (see :meth:`_elsewhere`: 铰链 "hinge" over 枢纽
        "hub; hinge; pivot", 锉刀 "file" over 文件 "document; file", 夹具 "clamp; fixture" over
        钳子 "pliers; ...; clamp", 衣架 "clothes hanger" over 吊钩 "suspended hook; ...;
        hanger"); the rest is :func:`~sortbot.language.cedict.usage`, and among words of equal
        usage one Cilin files among things comes first (量角器 over 分角器, "protractor"). The
        name said with its kind counts as the name (:meth:`_with_kind`: 开心果 "pistachio
        nuts" and 阿月浑子 "pistachio" are both the pistachio's). The
        thing is the name's commonest WordNet sense that is a physical thing (an object on a
        table is one: file, the cabinet or the tool, not the record); with the scene's other
        things ``among``, the sense nearest them (:meth:`_in_domain`), and then a word whose
        other glosses are that sense comes first, one whose other glosses are another sense of
        the name last, and among the rest the one Cilin puts nearest the other things' words
        (a chip among resistors: 芯片 "computer chip; microchip", not 碎片 "chip; fragment";
        a nut among bolts: 螺母, not 坚果)."""
        key = (name, tuple(sorted(set(among))))
        if key not in self._word_memo:
            if len(self._word_memo) >= _MEMO_LIMIT:
                self._word_memo.clear()
            self._word_memo[key] = self._chinese_word(name, key[1])
        return self._word_memo[key]

    def _chinese_word(self, name: str, among: Sequence[str]) -> str | None:
        domain = self._domain(name, among)
        senses = domain.senses if domain else self._thing_senses(name)
        alt = domain.alt if domain else self._scene_alternatives(name, among, senses)
        single = None
        for i, phrase in enumerate(self.name_phrases(name)):
            also = (*self._with_kind(name), *(domain.lemmas if domain else ())) if i == 0 else ()
            word = self._best(
                phrase, senses, also, domain, self._synonyms(senses) if i == 0 else (), alt
            )
            if word is not None and len(word) > 1:
                return word
            single = single or word
        return (
            single
            or self._best(_plural(name), senses, (), domain, (), alt)
            or self._composed_word(name)
            or self._kind_word(name, senses, among)
        )

    def _kind_word(
        self, name: str, senses: frozenset[SynsetKey], among: Sequence[str]
    ) -> str | None:
        """A name CEDICT has no word for at all is said by its WordNet kind's, as a speaker
        says the kind of a thing she has no word for: the word CEDICT glosses first with a
        direct hypernym's lemma whose own commonest thing sense that kind is, a word for a
        thing (tourniquet -> bandage, 绷带; pretzel -> cracker, 饼干; not bobber -> float, 彩车,
        a parade's; not leash -> restraint, 克制, :meth:`_a_thing`), unless
        another thing of the scene ``among`` is of that kind or is worded so (a cookie, 饼干):
        said back, the word names the thing (:meth:`english_kinds`)."""
        wn = self._wordnet()
        if wn is None or not self._physical(senses):
            return None
        others = [n for n in among if n != name and n.isascii()]
        kinds = sorted({k for key in senses for k in wn.synset(key).hypernyms})
        for kind in kinds:
            lemma = wn.synset(kind).lemmas[0].replace("_", " ")
            if self._thing_senses(lemma) != {kind}:
                continue
            word = next(
                (w for w, rank in self._ranked([lemma], frozenset({kind})) if not rank[0]), None
            )
            if word is None or len(word) < 2 or not self._a_thing(word):
                continue
            if any(
                self.chinese_word(o) == word
                or any(wn.is_a(k, kind, _KIND_STEPS) for k in self._thing_senses(o, among))
                for o in others
            ):
                return None
            return word
        return None

    def _domain(self, name: str, among: Iterable[str]) -> _Domain | None:
        """The scene's say in wording ``name``: only for a name of several physical senses
        whose other things choose another than its commonest."""
        others = sorted({n for n in among if n != name and n.isascii()})
        pool = self._physical_senses(name)
        if not others or len(pool) < 2 or not self._physical(frozenset(pool[:1])):
            return None
        chosen = self._in_domain(pool, others)
        if chosen == pool[0]:
            return None  # the commonest sense: worded as without a scene
        words = tuple(w for o in others if (w := self.chinese_word(o)) is not None)
        wn = self._wordnet()
        own = name.strip().lower().replace(" ", "_")
        lemmas = tuple(  # the sense's words with the name in them: light bulb, microchip
            lemma.replace("_", " ")
            for lemma in (wn.synset(chosen).lemmas if wn is not None else ())
            if lemma != own and lemma.endswith(own)
        )
        return _Domain(frozenset({chosen}), frozenset(pool) - {chosen}, words, lemmas)

    def _a_thing(self, word: str) -> bool:
        """Cilin files the Chinese word among things (B: 绷带, 饼干; not 克制 "restraint", 词根
        "root", abstractions), or, for a word Cilin lacks, WordNet's commonest sense of its
        main gloss is a physical thing."""
        cilin = self._cilin()
        classes = cilin.classes(word) if cilin is not None else ()
        if classes:
            return any(c.startswith(_CILIN_THINGS) for c in classes)
        glosses = self.glosses(word)
        return bool(glosses) and self._physical(frozenset(self._physical_senses(glosses[0])[:1]))

    def _scene_alternatives(
        self, name: str, among: Sequence[str], senses: frozenset[SynsetKey]
    ) -> frozenset[SynsetKey]:
        """The name's other physical senses when the scene's other things choose its
        commonest (a swab among syringes and ampoules, the medical one: not the mop);
        none without a scene, where the commonest sense is only a guess."""
        others = [n for n in among if n != name and n.isascii()]
        pool = self._physical_senses(name)
        if not others or len(pool) < 2 or not self._physical(senses):
            return frozenset()
        return frozenset(pool) - senses

    def _sense_fit(
        self, entry: Entry, phrase: str, senses: frozenset[SynsetKey], alt: frozenset[SynsetKey]
    ) -> int:
        """1 when another gloss of the word is the thing's sense of the name (芯片 "computer
        chip; microchip"), -1 when one is only another sense of it (碎片 "chip; fragment"; 墩布
        "swab; mop" for a medical swab), else 0."""
        others = [g for g in entry.glosses if not forms(g) & forms(phrase)]
        if any(self._fits(g, "", senses) for g in others):
            return 1
        if alt and any(self._fits(g, "", alt) for g in others):
            return -1
        return 0

    def _near(self, word: str, domain: _Domain) -> float:
        """How near Cilin puts ``word`` to the other things' words (:data:`_UNPLACED` when
        it lacks the word)."""
        cilin = self._cilin()
        if cilin is None or word not in cilin:
            return _UNPLACED
        return max((cilin.similarity(word, w) for w in domain.words), default=0.0)

    def _name_forms(self, name: str) -> frozenset[str]:
        """The forms a gloss naming ``name`` may take: the name's, and for an English name, its
        forms said with its kind (cashew nut) and its WordNet synonyms (:meth:`_synonyms`:
        喷雾器 "atomizer" said back is the sprayer the robot named so)."""
        if not name.isascii():
            return forms(name)
        found = self._forms_memo.get(name)
        if found is None:
            said = (*self._with_kind(name), *self._synonyms(self._thing_senses(name)))
            found = forms(name).union(*(forms(k) for k in said))
            if len(self._forms_memo) >= _MEMO_LIMIT:
                self._forms_memo.clear()
            self._forms_memo[name] = found
        return found

    def _synonyms(self, senses: frozenset[SynsetKey]) -> tuple[str, ...]:
        """The other words of the thing's WordNet sense whose own commonest sense it is
        ("atomizer", "nebulizer" for a sprayer; not "spray", mostly the liquid): a word
        CEDICT glosses with one names the thing when the name's own words mostly mean
        something else (喷雾器 "nebulizer; spray; atomizer" over 喷子 "sprayer; ...; internet
        troll")."""
        wn = self._wordnet()
        if wn is None:
            return ()
        return tuple(
            lemma.replace("_", " ")
            for key in senses
            for lemma in wn.synset(key).lemmas[1:]  # the first is the name's own
            if tuple(s.key for s in wn.synsets(lemma, "n", limit=1)) == (key,)
        )

    def _with_kind(self, name: str) -> tuple[str, ...]:
        """The name said with its kind, WordNet's synonyms of a physical sense of it that are
        the name and a word of one of the sense's kinds ("pistachio nut", "cashew nut": CEDICT
        glosses 开心果 and 腰果 so); never another name of the thing ("file cabinet" is no
        kind of file)."""
        wn = self._wordnet()
        if wn is None:
            return ()
        lemma = name.strip().lower().replace(" ", "_")
        out: list[str] = []
        for synset in wn.synsets(lemma, "n"):
            if synset.lexfile not in _THING_FILES:
                continue
            kinds = {w for k in wn.hypernym_distances(synset.key) for w in wn.synset(k).lemmas}
            out += [
                other.replace("_", " ")
                for other in synset.lemmas
                if other.startswith(lemma + "_") and other[len(lemma) + 1 :] in kinds
            ]
        return tuple(dict.fromkeys(out))

    def _composed_word(self, name: str) -> str | None:
        """A name CEDICT lacks that WordNet files under its head, worded part by part as a
        Chinese compound is built, modifier then head (cupcake, a cake: 杯子 + 蛋糕)."""
        wn = self._wordnet()
        if wn is None:
            return None
        whole = [s.key for s in wn.synsets(name.strip().lower().replace(" ", "_"), "n")]
        for modifier, head in _name_parts(name):
            heads = [s.key for s in wn.synsets(head, "n")]
            if not any(wn.is_a(w, h) for w in whole for h in heads):
                continue
            front = self._best(modifier, self._thing_senses(modifier))
            back = self._best(head, self._thing_senses(head))
            if front and back and len(front) > 1 and len(back) > 1:
                return front + back
        return None

    def _ranked(
        self,
        phrases: Sequence[str],
        senses: frozenset[SynsetKey],
        domain: _Domain | None = None,
        synonyms: Sequence[str] = (),
        alt: frozenset[SynsetKey] = frozenset(),
    ) -> list[tuple[str, tuple[bool, bool, int, bool, bool, float, bool, bool, float, bool]]]:
        """The headwords naming any of ``phrases`` (a gloss, or a gloss's head that stands for
        it), best first: see :meth:`chinese_word`. A word whose other glosses are only another
        of the name's physical senses ``alt`` ranks as one that mostly means something else
        (墩布 "swab; mop", the mop's, for the medical swab)."""
        rows: dict[str, tuple[bool, bool, int, bool, bool, float, bool, bool, float, bool]] = {}
        cilin = self._cilin()
        for phrase in phrases:
            for found in self.index.words_for(phrase):
                word, _, gloss = found.partition("~")
                if gloss and not self._head_stands(gloss, phrase):
                    continue
                entry = self.index.entry(word)
                if entry is None:
                    continue
                at = next(
                    (i for i, g in enumerate(entry.glosses) if forms(gloss or phrase) & forms(g)),
                    len(entry.glosses),
                )  # among its noun glosses; among all of them for usage (verbs count there)
                pos = entry.positions[at] if at < len(entry.positions) else at
                elsewhere = self._elsewhere(entry, gloss or phrase, senses) or (
                    entry.verb and bool(entry.positions) and entry.positions[0] > 0
                )  # first a verb (夹持 "to clamp; tongs"): the thing's word is another
                specific = domain is not None and any(
                    forms(phrase) & forms(lemma) for lemma in domain.lemmas
                )
                if not gloss:
                    other = self._sense_fit(entry, phrase, senses, alt) < 0
                    tier = 2 if elsewhere or other else 0
                else:
                    tier = 1 if not elsewhere and self._known_kind(gloss, senses) else 3
                rank = (
                    entry.freq == 0 or word.endswith(PERSON_SUFFIXES),
                    not specific,
                    tier,
                    any(forms(phrase) & forms(other) for other in synonyms),
                    self._sense_fit(entry, gloss or phrase, senses, alt) < 0,
                    -self._near(word, domain) if domain and not specific else 0.0,
                    entry.freq == 0,
                    word.endswith(PERSON_SUFFIXES),
                    -usage(word, entry.freq, pos, entry.classifiers),
                    cilin is None
                    or not any(c.startswith(_CILIN_THINGS) for c in cilin.classes(word)),
                )
                rows[word] = min(rows.get(word, rank), rank)
        return sorted(rows.items(), key=lambda r: (r[1], r[0]))

    def _known_kind(self, gloss: str, senses: frozenset[SynsetKey]) -> bool:
        """WordNet files the gloss a name heads under the name's thing sense: "clothes hanger"
        is a hanger, a kind of its own ("rice cracker", which WordNet lacks, is not known)."""
        wn = self._wordnet()
        if wn is None or not senses:
            return False
        found = wn.synsets(gloss.replace(" ", "_"), "n") or wn.synsets(
            _singular_phrase(gloss).replace(" ", "_"), "n"
        )
        return any(wn.is_a(s.key, k, _KIND_STEPS) for s in found for k in senses)

    def _elsewhere(self, entry: Entry, phrase: str, senses: frozenset[SynsetKey]) -> bool:
        """CEDICT says the word mostly means something else than the thing ``phrase`` names:
        its main gloss is another thing (枢纽 "hub; hinge", 钳子 "pliers; ...; clamp", 文件
        "document; file"), or the thing is physical and its other glosses are abstractions
        that are not it (档案 "file; record; archive", 文档 "file; document"): Cilin files the
        word among abstractions only, or, for a word Cilin lacks, WordNet's commonest sense of
        each of those glosses is no physical thing."""
        glosses = entry.glosses
        if not glosses or not senses:
            return False
        if not self._fits(glosses[0], phrase, senses):
            return True
        others = [g for g in glosses[1:] if not self._fits(g, phrase, senses)]
        if not others or not self._physical(senses):
            return False
        cilin = self._cilin()
        classes = cilin.classes(entry.word) if cilin is not None else ()
        if classes:
            return not any(c.startswith(_CILIN_THINGS) for c in classes)
        wn = self._wordnet()
        return wn is not None and all(
            synset.lexfile not in _THING_FILES
            for g in others
            for synset in wn.synsets(g.replace(" ", "_"), "n", limit=1)
        )

    def _physical(self, senses: frozenset[SynsetKey]) -> bool:
        wn = self._wordnet()
        return wn is not None and any(wn.synset(k).lexfile in _THING_FILES for k in senses)

    def _cilin(self) -> Cilin | None:
        if not self._cilin_loaded:
            self._cilin_db, self._cilin_loaded = self._cilin_of(), True
        return self._cilin_db

    def _best(
        self,
        phrase: str,
        senses: frozenset[SynsetKey] = frozenset(),
        also: Sequence[str] = (),
        domain: _Domain | None = None,
        synonyms: Sequence[str] = (),
        alt: frozenset[SynsetKey] = frozenset(),
    ) -> str | None:
        """The first of the headwords of the phrase and of ``also``, its synonyms (with their
        plurals', when WordNet does not make the plural a thing of its own); a single
        character for which it is no main sense gives way to a later word of several (轴
        "axis; ...; spool", 线轴 "thread spool")."""
        phrases = []
        wn = self._wordnet()
        for said in (phrase, *also, *synonyms):
            phrases.append(said)
            plural = _plural(said)
            if plural != said and wn is not None and not wn.synsets(plural.replace(" ", "_"), "n"):
                phrases.append(plural)
        first = None
        for word, _ in self._ranked(phrases, senses, domain, synonyms, alt):
            if first is None:
                if len(word) > 1 or self._main_sense(word, phrase):
                    return word
                first = word
            elif len(word) > 1:
                return word
        return first

    def _thing_senses(self, name: str, among: Iterable[str] = ()) -> frozenset[SynsetKey]:
        """The WordNet noun sense of a name that is a physical thing (any sense when none is):
        a thing on a table is an artifact, food, a plant... (file: the tool, the cabinet; not
        the record). The commonest, or with the scene's other things ``among``, the one
        nearest them (:meth:`_in_domain`: a chip among resistors is the microchip)."""
        pool = self._physical_senses(name)
        if len(pool) > 1 and self._physical(frozenset(pool[:1])):
            others = [n for n in among if n != name and n.isascii()]
            if others:
                return frozenset({self._in_domain(pool, others)})
        return frozenset(pool[:1])

    def _physical_senses(self, name: str) -> tuple[SynsetKey, ...]:
        """The name's WordNet noun senses that are physical things, commonest first (all of
        them when none is)."""
        wn = self._wordnet()
        if wn is None:
            return ()
        found: tuple[Synset, ...] = ()
        for phrase in _ordered(forms(name)):
            found = wn.synsets(phrase.replace(" ", "_"), "n")
            if found:
                break
        things = [s.key for s in found if s.lexfile in _THING_FILES]
        return tuple(things or [s.key for s in found])

    def _in_domain(self, pool: Sequence[SynsetKey], others: Sequence[str]) -> SynsetKey:
        """The sense in ``pool`` nearest the other things of the scene: the highest Wu-Palmer
        similarity to a physical sense of one of them (its nearest neighbour: a sum would be
        the containers' every table has, pulling toward artifacts); the commonest among
        equals. The scene's domain chooses the sense (a nut among bolts is the hardware, among
        almonds the fruit; a bulb beside a radish the plant's, beside a lamp the light)."""
        wn = self._wordnet()
        assert wn is not None  # a pool comes from WordNet
        theirs = [self._physical_senses(o)[:_KIND_SENSES] for o in others]
        key = (tuple(pool), tuple(others))
        found = self._domain_memo.get(key)
        if found is None:
            scores = [
                max((wn.wup(k, t) for senses in theirs for t in senses), default=0.0)
                for k in pool[:_DOMAIN_SENSES]
            ]
            found = self._domain_memo[key] = pool[scores.index(max(scores))]
        return found

    def _fits(self, gloss: str, phrase: str, senses: frozenset[SynsetKey]) -> bool:
        """A gloss names what ``phrase`` names: it is the phrase, or a WordNet sense of it is
        one of ``senses``, a synonym ("plumage" for a feather)."""
        if forms(gloss) & forms(phrase):
            return True
        wn = self._wordnet()
        if wn is None or not senses:
            return False
        key = (gloss, ",".join(sorted(f"{p}{o}" for p, o in senses)))
        found = self._fit_memo.get(key)
        if found is None:
            mine = (
                wn.synsets(_singular_phrase(gloss).replace(" ", "_"), "n")
                or wn.synsets(gloss.replace(" ", "_"), "n")
                or wn.synsets(_wordnet_head(wn, gloss), "n")  # "computer chip": a chip
            )
            found = any(
                s.key in senses or any(wn.is_a(s.key, t, _KIND_STEPS) for t in senses) for s in mine
            )
            self._fit_memo[key] = found
        return found

    def _main_sense(self, word: str, phrase: str) -> bool:
        glosses = self.glosses(word)
        return bool(glosses) and bool(forms(glosses[0]) & forms(phrase))

    def english_word(self, name: str) -> str | None:
        """The English word for a Chinese name: its main noun gloss (never a variant's
        pointer, a classifier, a surname, a verb, a marked sense or an explanation: the
        index keeps none of them as glosses)."""
        glosses = self.glosses(name)
        return glosses[0] if glosses else None

    def word_in(self, name: str, lang: str, among: Iterable[str] = ()) -> str | None:
        """A scene name written in the other language's script, worded in ``lang`` (button ->
        扣子 for Chinese, 橡子 -> acorn for English); None when the name is in ``lang``'s own
        script already or CC-CEDICT has no word for it. The two directions are the
        dictionary's own: CC-CEDICT is Chinese-English."""
        direction = _DIRECTIONS.get(lang)
        if direction is None or not direction.foreign(name):
            return None
        return direction.word(self, name, among)

    # -- measure words -----------------------------------------------------------------------

    def _primary(self) -> dict[str, int]:
        if self._primary_counts is None:
            self._primary_counts = self.index.primary_counts()
        return self._primary_counts

    def _counts_groups(self, classifier: str) -> bool:
        """CEDICT's own glosses of a classifier name a group (把: "bunch", "bundle")."""
        return any(set(g.split()) & _GROUP_NOUNS for g in self.glosses(classifier))

    # -- matching ----------------------------------------------------------------------------

    def _matches(self, glosses: tuple[str, ...], names: list[str]) -> tuple[str, ...]:
        if not glosses or not names:
            return ()
        wanted = {n: self._name_forms(n) for n in names}
        exact = [n for g in glosses for n, f in wanted.items() if forms(g) & f]
        if exact:
            return tuple(dict.fromkeys(exact))
        headed = []
        for g in glosses:
            words = g.split()
            for cut in range(1, len(words)):
                tail = " ".join(words[cut:])
                for n, f in wanted.items():
                    if forms(tail) & f and self._head_stands(g, tail):
                        headed.append(n)
        return tuple(dict.fromkeys(headed))

    @staticmethod
    def exact(glosses: tuple[str, ...], lemma: str) -> bool:
        """One of ``glosses`` is ``lemma`` (or a form of it: plural, spelling)."""
        f = forms(lemma)
        return any(forms(g) & f for g in glosses)

    def _head_stands(self, gloss: str, head: str) -> bool:
        """A gloss's head names what the gloss names: WordNet lacks the whole, or files it under
        the head ("paper clip" is a clip; "sweet potato" is no potato). Without WordNet, no."""
        key = (gloss, head)
        found = self._kind_memo.get(key)
        if found is None:
            found = self._kind_memo[key] = self._is_kind(gloss, head)
        return found

    def _wordnet(self) -> WordNet | None:
        if not self._wn_loaded:
            self._wn, self._wn_loaded = self._wordnet_of(), True
        return self._wn

    def narrower(self, name: str, other: str) -> bool:
        """WordNet has ``name`` and files a sense of it under ``other`` (a tangerine is an
        orange; a scoop is no spoon). Without WordNet, or when it lacks ``name``, no."""
        wn = self._wordnet()
        if wn is None or not wn.synsets(_singular_phrase(name).replace(" ", "_"), "n"):
            return False
        return self._is_kind(name, other)

    def _is_kind(self, gloss: str, head: str) -> bool:
        wn = self._wordnet()
        if wn is None:
            return False
        whole = wn.synsets(gloss.replace(" ", "_"), "n")
        if not whole:
            whole = wn.synsets(_singular_phrase(gloss).replace(" ", "_"), "n")
        if not whole:
            return True
        heads = [s.key for s in wn.synsets(_singular_phrase(head).replace(" ", "_"), "n")]
        heads += [s.key for s in wn.synsets(head.replace(" ", "_"), "n")]
        return any(wn.is_a(s.key, h) for s in whole for h in heads)


#: English particles of phrasal verbs ("stick in", "look after"): the verb is the word.
_PARTICLES = frozenset(
    {"in", "on", "up", "out", "off", "down", "away", "over", "after", "along", "into", "back"}
)


def _key_word(phrase: str) -> str:
    """The word of a gloss phrase that names: its verb for a phrasal verb ("stick in"),
    else its last word ("cotton pad"); "" when a word of it is only a particle."""
    words = phrase.split()
    if len(words) > 1 and all(w in _PARTICLES for w in words[1:]):
        return words[0]
    return words[-1] if words and words[-1] not in _PARTICLES else ""


def _base_words(wn: WordNet, text: str) -> frozenset[str]:
    """The words of an English text of three letters or more with their WordNet base forms
    as nouns, verbs and adjectives ("stuck" -> stick, "pins" -> pin, "stops" -> stop)."""
    out: set[str] = set()
    for word in _WORDS.findall(text.lower().replace("_", " ")):
        if len(word) < _CLUE_LETTERS:
            continue
        out.add(word)
        for pos in ("n", "v", "a"):
            base = wn.morphy(word, pos)
            if base is not None:
                out.add(base)
    return frozenset(out)


def _wordnet_head(wn: WordNet, gloss: str) -> str:
    """The longest tail of a gloss WordNet has, as a WordNet lemma ("medicine bottle" ->
    "bottle"); the gloss itself when WordNet has no tail of it."""
    words = _singular_phrase(gloss).split()
    for cut in range(len(words)):
        lemma = "_".join(words[cut:])
        if wn.synsets(lemma, "n", limit=1):
            return lemma
    return "_".join(words)


def _ordered(found: frozenset[str]) -> list[str]:
    """A name's forms, most specific first: as written (the longest), then its singulars."""
    return sorted(found, key=lambda f: (" " not in f and len(f.split()) > 1, -len(f), f))


def _plural(name: str) -> str:
    """The plural of a name's last word ("noodle" -> "noodles", "berry" -> "berries")."""
    words = name.strip().lower().replace("_", " ").split()
    if not words or words[-1].endswith("s"):
        return " ".join(words)
    last = words[-1]
    if last.endswith("y") and last[-2:-1] not in ("a", "e", "i", "o", "u", ""):
        last = last[:-1] + "ies"
    else:
        last += "es" if last.endswith(("ch", "sh", "x")) else "s"
    return " ".join([*words[:-1], last])


def _agent_stems(name: str) -> list[str]:
    """The verbs an English agent noun may come from ("sprayer" -> spray, "sprinkler" ->
    sprinkle, "cutter" -> cut); [] for a name of several words or not ending in "er".

    >>> _agent_stems("cutter")
    ['cutte', 'cutt', 'cut']
    """
    word = name.strip().lower()
    if not word.isalpha() or not word.endswith("er") or len(word) < 5:
        return []
    out = [word[:-1], word[:-2]]
    if len(word) > 5 and word[-3] == word[-4]:
        out.append(word[:-3])
    return out


def _name_parts(name: str) -> list[tuple[str, str]]:
    """A name as a modifier and a head: its words ("garden gnome"), or a name written as one
    word at each cut of parts three letters or more ("cupcake": cup, cake)."""
    words = name.strip().lower().replace("_", " ").replace("-", " ").split()
    if len(words) > 1:
        return [(" ".join(words[:-1]), words[-1])]
    return [(p.split()[0], p.split()[1]) for p in _split_compound(name)]


def _ends_with(glosses: tuple[str, ...], modifier: str) -> bool:
    """Some gloss is the modifier or ends with it ("paper cup" for "cup")."""
    return any(f == modifier or f.endswith(" " + modifier) for g in glosses for f in forms(g))


def _split_compound(name: str) -> list[str]:
    """A name written as one word, as two ("pinecone" -> "pine cone"), each part three
    letters or more, the longer first part first."""
    word = name.strip().lower()
    if not word.isalpha() or not word.isascii():
        return []
    return [f"{word[:cut]} {word[cut:]}" for cut in range(len(word) - 3, 2, -1)]


def _singular_phrase(phrase: str) -> str:
    words = phrase.split()
    if not words:
        return phrase
    found = singulars(words[-1])
    return " ".join([*words[:-1], found[0]]) if found else phrase


def _default_wordnet() -> WordNet | None:
    # imported here: the English package imports the lexicon, which holds a bridge
    from sortbot.language.en.wordnet import WordNet, wordnet_available

    return WordNet() if wordnet_available() else None  # memory-mapped: opening is cheap


def _default_cilin() -> Cilin | None:
    # imported here: the Chinese package imports the lexicon, which holds a bridge
    from sortbot import data_dir
    from sortbot.language.errors import LanguageError
    from sortbot.language.zh.cilin import load_cilin

    try:
        return load_cilin(data_dir() / "lexicon" / "cilin_ex.txt")
    except LanguageError:
        return None


#: Per language of the reply: a name in the other script, and the bridge's word for it.
_DIRECTIONS: dict[str, _Direction] = {
    "zh": _Direction(foreign=str.isascii, word=Bridge.chinese_word),
    "en": _Direction(foreign=is_han, word=lambda bridge, name, _among: bridge.english_word(name)),
}
