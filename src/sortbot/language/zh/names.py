"""Chinese words to canonical attributes and to the scene's object names.

Attributes (colour, size, place) come from the bilingual lexicon, also inside compounds
(``小绿`` = small + green, ``靠左`` = left). A noun resolves to a vocabulary name:

1. directly through the lexicon (``苹果`` -> ``apple``, ``水果`` -> every fruit in the scene);
   a word of several concepts (``桶``: bin or bucket) means the one the scene has;
2. for other words CC-CEDICT glosses with an English name of the scene, that name
   (``扣子`` "button", ``线轴`` "thread spool" -> ``spool``, see :mod:`sortbot.language.bridge`);
3. for other Cilin words, through the nearest lexicon concept by Cilin similarity (``篓子`` ->
   ``basket``), only when it is near enough (``name`` threshold) and clearly nearer than any
   other concept (``name_margin``), so that a fruit the lexicon does not know is reported, never
   taken for its nearest sibling;
4. for words none knows (``青苹果``, ``塑料筐``), through their head: Chinese compounds are
   head-final, so the longest known suffix names the thing and the rest may be attributes.

A word naming a concept the scene lacks (``猕猴桃`` on an apple table) is ``unknown``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Literal

from sortbot.language.base import Vocabulary
from sortbot.language.bridge import Bridge
from sortbot.language.lexicon import NOUN_SUFFIXES, Concept, Lexicon
from sortbot.language.text import is_han
from sortbot.language.zh.cilin import Cilin
from sortbot.language.zh.wordlists import WordLists

AttrKind = Literal["color", "size", "shape", "location"]
RefKind = Literal["name", "category", "platform", "pronoun", "unknown"]
#: The longest word read as attributes (比较大一点儿的 is 7): longer ones are no attribute.
_MAX_ATTRIBUTE_CHARS = 12
_KINDS: tuple[tuple[str, AttrKind], ...] = (
    ("colors", "color"),
    ("sizes", "size"),
    ("shapes", "shape"),
    ("locations", "location"),
)
#: Measure words that tell a thing's shape (a roll, a piece, a strip): after a name they
#: are part of it (纱布卷, 黏土块, 布条), unlike a vessel (瓶, 杯, 袋: 酒瓶 is a bottle).
_SHAPE_MEASURES = frozenset("卷块片条根粒颗张支枝朵")
_DEGREE_SUFFIXES = ("一点儿", "一点", "一些", "点儿", "点", "些", "的")
PLATFORM = "platform"


@dataclass(frozen=True)
class Attr:
    kind: AttrKind
    key: str


#: The nominal suffixes a Chinese noun is said with or without (网子 / 网).
_SUFFIXES = NOUN_SUFFIXES["zh"]


@dataclass(frozen=True)
class Ref:
    """What a noun refers to: a vocabulary name, a category, the platform, a pronoun, nothing."""

    kind: RefKind
    key: str | None
    names: frozenset[str]
    word: str
    attrs: tuple[Attr, ...] = ()  # attributes inside the word itself (青苹果: green)
    direct: bool = False  # found in the lexicon or the map itself, not by similarity
    generic: bool = False  # a category of every object (东西, 物品)
    kind_of: bool = False  # names the thing as a kind of what it says (碟 "dish": a bowl)


class Resolver:
    """Word-level meaning against the lexicon and Cilin; memoised per instance."""

    def __init__(self, lexicon: Lexicon, cilin: Cilin, lists: WordLists) -> None:
        self._lexicon = lexicon
        self._cilin = cilin
        self._lists = lists
        self._concepts: tuple[Concept, ...] = (
            *lexicon.concepts("categories"),
            *(c for c in lexicon.concepts("names") if lexicon.concept("categories", c.key) is None),
        )
        self._attr_memo: dict[str, tuple[Attr, ...] | None] = {}
        self._ref_memo: dict[tuple[str, Vocabulary], Ref | None] = {}

    def container_word(self, word: str) -> bool:
        """The word names a kind of container (碗, 桶), whether or not the scene has one."""
        kinds = self._lexicon.concept("categories", "container")
        members = kinds.members if kinds is not None else frozenset()
        return any(c.key in members for c in self._lexicon.lookup(word, "zh", "names"))

    def place_word(self, word: str, vocab: Vocabulary) -> bool:
        """A word of space or time only (Cilin's class C: 角落, 旮旯, 墙角, 今天), not a name
        of the scene: where or when, never a thing the scene lacks (角落里 too)."""
        if word in vocab.names:
            return False
        bare = next((word[: -len(p)] for p in self._lists.postpositions if word.endswith(p)), "")
        return any(w and self._cilin.classes(w) == ("C",) for w in (word, bare))

    # -- attributes -------------------------------------------------------------------------
    def attributes(self, word: str) -> tuple[Attr, ...] | None:
        """The attributes a word says (``小绿`` -> small, green); ``None`` if it is not one."""
        if word not in self._attr_memo:
            self._attr_memo[word] = self._attributes(word, depth=0)
        return self._attr_memo[word]

    def _attributes(self, word: str, depth: int) -> tuple[Attr, ...] | None:
        for lang in ("zh", "en"):
            for kind, attr in _KINDS:
                hits = self._lexicon.lookup(word, lang, kind)
                if hits:
                    return (Attr(attr, hits[0].key),)
        if depth > 3 or len(word) < 2 or len(word) > _MAX_ATTRIBUTE_CHARS:
            return None  # the cut search below is polynomial in the length: bound it
        for suffix in _DEGREE_SUFFIXES:  # 大点, 大一点儿, 红的
            if word.endswith(suffix) and len(word) > len(suffix):
                found = self._attributes(word[: -len(suffix)], depth + 1)
                if found:
                    return found
        measure = word[-1]  # 大颗, 小块的, 大条: a size with a measure word says that size
        if measure in self._lists.measure_words and measure not in self._lists.collective_measures:
            found = self._attributes(word[:-1], depth + 1)
            if found and all(a.kind == "size" for a in found):
                return found
        for prefix in self._lists.location_prefixes | self._lists.degree:  # 靠左, 最右, 比较大
            if word.startswith(prefix) and len(word) > len(prefix):
                found = self._attributes(word[len(prefix) :], depth + 1)
                if found:
                    return found
        for cut in range(len(word) - 1, 0, -1):  # 小绿, 大红
            head = self._attributes(word[:cut], depth + 1)
            if head:
                tail = self._attributes(word[cut:], depth + 1)
                if tail:
                    return head + tail
        return None

    # -- names ------------------------------------------------------------------------------
    def resolve(self, word: str, vocab: Vocabulary) -> Ref | None:
        """What noun ``word`` refers to in ``vocab``; ``None`` for words that are no noun."""
        key = (word, vocab)
        if key not in self._ref_memo:
            self._ref_memo[key] = self._resolve(word, vocab, depth=0)
        return self._ref_memo[key]

    def _resolve(self, word: str, vocab: Vocabulary, depth: int) -> Ref | None:
        lists = self._lists
        if word in lists.pronouns:
            return Ref("pronoun", None, frozenset(), word)
        if word in lists.attribute_nouns or word in lists.measure_words:
            return None
        direct = self._lexicon_ref(word, vocab)
        compounds = self._compounds(word, vocab) if word not in vocab.names else frozenset()
        if compounds and (direct is None or direct.kind == "unknown"):
            return Ref("name", min(compounds), compounds, word, direct=True)
        if direct is not None and direct.kind == "unknown" and word not in vocab.names:
            # a lexicon word for a thing the scene lacks (回形针 "paperclip") may still name a
            # scene thing CC-CEDICT ties its main sense to (a clip: a paper clip is one, in
            # WordNet; 勺子, the lexicon's spoon, "scoop": the scoop); a rarer sense only a
            # thing whose words the lexicon does not give (夹子 "clip; clamp": the clamps),
            # for the lexicon decides its own (桶 "bucket; can; barrel" is no can, 罐子 is);
            # or one it names part by part (喷壶, the lexicon's plant mister: a sprayer)
            main = self._bridged(word, vocab, depth, senses=1)
            if main is not None and main.kind_of and not main.names & self._unlexical(vocab):
                main = None  # 橙子 beside tangerines: the lexicon keeps its two kinds apart
            return (
                main
                or self._bridged(word, vocab, depth, among=self._unlexical(vocab))
                or self._lexicon_headed(word, vocab)
                or self._composed(word, vocab)
                or replace(direct, direct=True)
            )
        own = self._own_word(word, direct, vocab) if direct is not None else None
        if own is not None:
            return own
        if direct is not None and not (direct.kind == "unknown" and word in vocab.names):
            return replace(direct, direct=True)
        if word in vocab.names:  # a map noun spelled as the map spells it (Chinese-valued map)
            return Ref("name", word, frozenset({word}), word, direct=True)
        if self.attributes(word) or self.place_word(word, vocab):
            return None
        bridged = (
            self._bridged(word, vocab, depth)
            or self._synonym(word, vocab)
            or self._composed(word, vocab)
            or self._unsuffixed(word, vocab, depth)
        )
        if bridged is not None:
            return bridged
        if word in self._cilin:
            ref = self._cilin_ref(word, vocab)
            if ref.kind == "unknown" and depth < 3:
                return (
                    self._attribute_and_bridged(word, vocab, depth)
                    or self._headed(word, vocab)
                    or ref
                )
            return ref
        if depth < 3 and len(word) > 1 and is_han(word):
            return self._piece_of(word, vocab, depth) or self._head_ref(word, vocab, depth)
        return None

    def _own_word(self, word: str, direct: Ref, vocab: Vocabulary) -> Ref | None:
        """A scene thing the lexicon has no concept for, whose name is CC-CEDICT's main gloss of
        ``word`` and, in WordNet, a kind of the lexicon concept ``word`` was merged into, wins
        over that concept when no gloss of the word names it. 勺子 "scoop" stays the
        lexicon's spoon beside a scoop: a scoop is no spoon."""
        bridge = self._lexicon.bridge
        if bridge is None or direct.kind != "name" or not is_han(word):
            return None
        glosses = bridge.glosses(word)
        if not glosses or any(Bridge.exact(glosses, n) for n in direct.names):
            return None
        found = sorted(
            n
            for n in self._unlexical(vocab) - direct.names - vocab.containers - {PLATFORM}
            if Bridge.exact(glosses[:1], n) and all(bridge.narrower(n, d) for d in direct.names)
        )
        return Ref("name", found[0], frozenset(found), word, direct=True) if found else None

    def _unsuffixed(self, word: str, vocab: Vocabulary, depth: int) -> Ref | None:
        """A noun said with the nominal suffix 子 or 儿 that CC-CEDICT lacks is its stem (网子
        for 网 "net", as southwestern and northern speech add 子 to nouns): the thing its stem
        names. A word CC-CEDICT has is its own (本子 "notebook" is no 本)."""
        bridge = self._lexicon.bridge
        if bridge is None or depth >= 3 or len(word) < 2 or not word.endswith(_SUFFIXES):
            return None
        if bridge.entry(word) is not None:
            return None
        ref = self._resolve(word[:-1], vocab, depth + 1)
        if ref is None or ref.kind not in ("name", "category") or not ref.names:
            return None
        return replace(ref, word=word)

    def _piece_of(self, word: str, vocab: Vocabulary, depth: int) -> Ref | None:
        """A name with a shape measure after it is that thing (纱布卷 a roll of gauze, 黏土块
        a lump of clay): the measure says its shape, not another thing. A vessel after a name
        is the vessel (茶杯, 酒瓶), so only these."""
        if len(word) < 3 or word[-1] not in _SHAPE_MEASURES:
            return None
        ref = self._resolve(word[:-1], vocab, depth + 1)
        if ref is None or ref.kind not in ("name", "category") or not ref.names:
            return None
        return replace(ref, word=word)

    def _compounds(self, word: str, vocab: Vocabulary) -> frozenset[str]:
        """The scene's Chinese names whose head is ``word`` (车钥匙, 门钥匙 for 钥匙), or its
        stem where the lexicon gives the stem without 子 / 儿 the word's meaning (陶杯 for 杯子,
        釉罐 for 罐子: a pottery cup is a cup), or that are ``word`` and a shape measure (纱布卷
        for 纱布): the word alone names them, as 钥匙 names the only key on the table."""
        if not is_han(word):
            return frozenset()
        heads = {word} if len(word) >= 2 else set()
        stem = word[:-1]
        if stem and word.endswith(_SUFFIXES):
            meant = {c.key for c in self._lexicon.lookup(word, "zh", "names")}
            if meant & {c.key for c in self._lexicon.lookup(stem, "zh", "names")}:
                heads.add(stem)
        return frozenset(
            n
            for n in vocab.names
            if is_han(n)
            and (
                any(len(n) > len(h) and n.endswith(h) for h in heads)
                or (len(word) >= 2 and n[:-1] == word and n[-1] in _SHAPE_MEASURES)
            )
        )  # 纱布 for the table's 纱布卷 too: the measure only tells its shape

    def _bridged(
        self,
        word: str,
        vocab: Vocabulary,
        depth: int,
        senses: int | None = None,
        among: frozenset[str] | None = None,
    ) -> Ref | None:
        """The scene's English names (``among`` them, when given) CC-CEDICT glosses ``word``
        with (盘子 on a table with a plate and a tray: either, as for a lexicon word of two
        concepts). An attribute the word starts with is kept when the rest names the same
        (红辣椒 "hot red pepper": red)."""
        bridge = self._lexicon.bridge
        if bridge is None or not is_han(word):
            return None
        names = sorted((vocab.names if among is None else among) - {PLATFORM})
        if not names:
            return None
        found = bridge.english_names(word, names, senses)
        if not found:
            kinds = bridge.english_kinds(word, names, senses)  # 药瓶 "medicine bottle": vials
            if len(kinds) > 1:
                return Ref("category", word, frozenset(kinds), word, direct=True)
            if not kinds:
                return None
        ref = Ref("name", (found or kinds)[0], frozenset(found or kinds), word, direct=True,
                  kind_of=not found)  # fmt: skip
        for cut in range(1, len(word) if depth < 3 else 1):
            attrs = self.attributes(word[:cut])
            rest = self._resolve(word[cut:], vocab, depth + 1) if attrs else None
            if attrs and rest is not None and rest.key == ref.key:
                return replace(ref, attrs=attrs + rest.attrs)
        return ref

    def _composed(self, word: str, vocab: Vocabulary) -> Ref | None:
        """The scene's English names a compound names part by part (纸杯蛋糕, paper cup + cake:
        the cupcakes; 喷壶, spray + pot: the sprayer), or whose main gloss is a WordNet synonym
        of the name (矮人 "dwarf": the gnome); see :meth:`Bridge.english_composed`,
        :meth:`Bridge.english_agents` and :meth:`Bridge.english_synonyms`."""
        bridge = self._lexicon.bridge
        if bridge is None:
            return None
        names = sorted(self._unlexical(vocab) - {PLATFORM})
        found = (
            bridge.english_composed(word, names)
            or bridge.english_agents(word, names)
            or bridge.english_synonyms(word, names)
        )
        return Ref("name", found[0], frozenset(found), word, direct=True) if found else None

    def _unlexical(self, vocab: Vocabulary) -> frozenset[str]:
        """The scene's names the lexicon has no concept for (clamp, cupcake)."""
        lex = self._lexicon
        return frozenset(
            n
            for n in vocab.names
            if lex.concept("names", lex.canonical(n, "names")) is None
            and lex.concept("categories", lex.canonical(n, "names")) is None
        )

    def _synonym(self, word: str, vocab: Vocabulary) -> Ref | None:
        """The scene's Chinese names (of a Chinese-valued map, the lexicon lacks them) that
        CC-CEDICT gives the same main sense as ``word`` (松果 on a table with 松球)."""
        bridge = self._lexicon.bridge
        if bridge is None or not is_han(word):
            return None
        own = [n for n in vocab.names if is_han(n) and not self._lexicon.lookup(n, "zh", "names")]
        found = bridge.synonyms(word, own)
        if not found:
            return None
        return Ref("name", found[0], frozenset(found), word, direct=True)

    def _attribute_and_bridged(self, word: str, vocab: Vocabulary, depth: int) -> Ref | None:
        """A word Cilin has but cannot place that is an attribute and a word CC-CEDICT names a
        scene thing with (红灯笼: red + 灯笼 "lantern"); a compound whose first part is no
        attribute (猕猴桃) stays unknown."""
        for cut in range(1, len(word)):
            attrs = self.attributes(word[:cut])
            found = self._bridged(word[cut:], vocab, depth + 1) if attrs else None
            if attrs and found is not None:
                return replace(found, word=word, attrs=attrs + found.attrs)
        return None

    def _lexicon_ref(self, word: str, vocab: Vocabulary) -> Ref | None:
        for lang in ("zh", "en"):
            cats = self._lexicon.lookup(word, lang, "categories")
            if cats:
                return self._concept_ref(cats[0], word, vocab)
            names = self._lexicon.lookup(word, lang, "names")
            if names:  # 桶 is a bin or a bucket, 萝卜 a carrot or a radish: the scene's one
                present = [c for c in names if c.key in vocab.names]
                if not present:  # 橘子 on a table of oranges, none of its own kind: the oranges
                    present = [
                        loose
                        for c in names
                        for key in c.loosely.get(lang, ())
                        if key in vocab.names
                        and (loose := self._lexicon.concept("names", key)) is not None
                    ]
                ref = self._concept_ref((present or names)[0], word, vocab)
                if len(present) > 1 and ref.kind == "name":
                    # the scene has both (盘子: a plate and a tray): either, as the role and
                    # the rest of the description decide (an object is no container)
                    ref = replace(ref, names=frozenset(c.key for c in present))
                if ref.kind == "name" and ref.key is not None:
                    ref = replace(ref, attrs=self._size_in_name(word, ref.key, vocab))
                return ref
        return None

    def _lexicon_headed(self, word: str, vocab: Vocabulary) -> Ref | None:
        """The scene's English names that head the lexicon's English for ``word``, as they
        head a CC-CEDICT gloss (化妆棉 "cotton pad": the pads; 胡椒磨 "pepper mill": the mills;
        地钉 "tent peg": the pegs), where WordNet files the whole under the head or lacks it."""
        bridge = self._lexicon.bridge
        names = sorted(n for n in vocab.names - {PLATFORM} if n.isascii())
        if bridge is None or not names:
            return None
        english = tuple(
            w for c in self._lexicon.lookup(word, "zh", "names") for w in c.words.get("en", ())
        )
        found = bridge.names_glossed(english, names)
        return Ref("name", found[0], frozenset(found), word, direct=True) if found else None

    def _size_in_name(self, word: str, key: str, vocab: Vocabulary) -> tuple[Attr, ...]:
        """小汽车 is a word for any car, and also 小 + 汽车: where the scene has cars of both
        sizes the size it says tells them apart (the small car); elsewhere it is just the name."""
        if not (vocab.described and vocab.can_be(key, "big") and vocab.can_be(key, "small")):
            return ()
        for cut in range(1, len(word)):
            size = [a for a in self.attributes(word[:cut]) or () if a.kind == "size"]
            rest = self._lexicon.lookup(word[cut:], "zh", "names")
            if size and any(c.key == key for c in rest):
                return (size[0],)
        return ()

    def _concept_ref(self, concept: Concept, word: str, vocab: Vocabulary) -> Ref:
        if concept.kind == "categories" or self._lexicon.concept("categories", concept.key):
            category = self._lexicon.concept("categories", concept.key) or concept
            objects = vocab.names - vocab.containers
            members = objects if "*" in category.members else category.members & vocab.names
            members = members | {  # 橙子 and 橘子 kept apart by the scene are still fruit
                n for n in objects if self._lexicon.canonical(n, "names") in category.members
            }
            if concept.key == "container":
                members = members | vocab.containers
            if concept.key in vocab.names:
                members = members | {concept.key}
            if members:
                every = "*" in category.members
                return Ref("category", concept.key, frozenset(members), word, generic=every)
            return Ref("unknown", None, frozenset(), word)
        if concept.key == PLATFORM:
            return Ref("platform", PLATFORM, frozenset({PLATFORM}) & vocab.names, word)
        if concept.key in vocab.names:
            return Ref("name", concept.key, frozenset({concept.key}), word)
        return Ref("unknown", None, frozenset(), word)

    def _cilin_ref(self, word: str, vocab: Vocabulary) -> Ref:
        scores: list[tuple[float, Concept | str]] = []
        for concept in self._concepts:
            words = concept.words.get("zh", ())
            scores.append(
                (max((self._cilin.similarity(word, w) for w in words), default=0), concept)
            )
        for name in vocab.names:
            if is_han(name) and not self._lexicon.lookup(name, "zh", "names"):
                scores.append((self._cilin.similarity(word, name), name))
        scores.sort(key=lambda s: s[0], reverse=True)
        if not scores:
            return Ref("unknown", None, frozenset(), word)
        best, target = scores[0]
        second = scores[1][0] if len(scores) > 1 else 0.0
        if best < self._lists.name_threshold or best - second < self._lists.name_margin:
            return Ref("unknown", None, frozenset(), word)
        if isinstance(target, str):
            return Ref("name", target, frozenset({target}), word)
        return self._concept_ref(target, word, vocab)

    def _head_ref(self, word: str, vocab: Vocabulary, depth: int) -> Ref | None:
        for cut in range(1, len(word)):  # longest head first
            head = self._resolve(word[cut:], vocab, depth + 1)
            if head is None or head.kind in ("unknown", "pronoun"):
                continue
            modifier = self.attributes(word[:cut]) or ()
            return Ref(head.kind, head.key, head.names, word, modifier + head.attrs)
        # no head of it names a scene thing as the lexicon reads it (颜料罐: 罐 is its jar,
        # and there is none): its head's CC-CEDICT glosses may name one the lexicon has
        # another word for (罐 "can; jar; pot": the paint pots, the lexicon's 锅)
        return (
            self._headed(word, vocab)
            or self._headed(word, vocab, lexical=True)
            or Ref("unknown", None, frozenset(), word)
        )

    def _headed(self, word: str, vocab: Vocabulary, lexical: bool = False) -> Ref | None:
        """The scene's English names (those the lexicon lacks; every one when ``lexical``)
        that a compound CC-CEDICT lacks names: those whose WordNet definition says what most
        of its characters say (止血带: the tourniquet, "bandage that stops the flow of
        blood"), else by its head's glosses and WordNet (数据线: the cable; 球根: the bulb;
        see :meth:`Bridge.english_defined` and :meth:`Bridge.english_headed`)."""
        bridge = self._lexicon.bridge
        if bridge is None:
            return None
        # the map's own words count as names of their things (寿司卷, 卷 "roll": the map's
        # rolls, which the lexicon files as bread)
        labels = {label: name for label, name in vocab.labels if label.isascii()}
        names = sorted(
            ((vocab.names if lexical else self._unlexical(vocab)) | labels.keys()) - {PLATFORM}
        )
        scene = sorted((vocab.names | labels.keys()) - {PLATFORM})
        found = bridge.english_defined(word, names, scene) or bridge.english_headed(
            word, names, scene
        )
        keys = tuple(dict.fromkeys(labels.get(f, f) for f in found))
        return Ref("name", keys[0], frozenset(keys), word, direct=True) if keys else None


def describe(attrs: tuple[Attr, ...]) -> Mapping[AttrKind, str]:
    """First value of each attribute kind."""
    out: dict[AttrKind, str] = {}
    for a in attrs:
        out.setdefault(a.kind, a.key)
    return out
