"""The Chinese language layer: :class:`ChineseLanguage` (the ``Language`` protocol, ``zh``)."""

from __future__ import annotations

import re
from dataclasses import replace
from itertools import pairwise
from pathlib import Path

from sortbot import data_dir
from sortbot.language.base import Language, Mention, Parse, Sentence, Token, Vocabulary
from sortbot.language.lexicon import NOUN_SUFFIXES, Lexicon
from sortbot.language.similarity import sentence_similarity
from sortbot.language.text import is_han
from sortbot.language.zh.cilin import Cilin, load_cilin
from sortbot.language.zh.codeswitch import read_english
from sortbot.language.zh.denied import Denied, denied_command
from sortbot.language.zh.dictionary import load_table
from sortbot.language.zh.holds import read_holds, read_vacancy, with_contents
from sortbot.language.zh.homophones import Words, repair
from sortbot.language.zh.kept import read_kept
from sortbot.language.zh.labels import L, Label, label_tokens
from sortbot.language.zh.landmarks import read_landmarks, with_landmarks
from sortbot.language.zh.likewise import likewise
from sortbot.language.zh.names import Resolver, describe
from sortbot.language.zh.negated import cut_negated_modifiers, echoes_rejected
from sortbot.language.zh.particles import ParticleContext, read_particles
from sortbot.language.zh.pinyin import load_pinyin
from sortbot.language.zh.places import (
    ZhPlace,
    counts_from,
    read_places,
    with_denied_places,
    with_places,
)
from sortbot.language.zh.slots import fill
from sortbot.language.zh.story import Clause, told_apart
from sortbot.language.zh.tokens import Tagger, central_index, normalise
from sortbot.language.zh.unread import unread_modifiers
from sortbot.language.zh.wordlists import WordLists, load_wordlists

#: A clause boundary (kept by the split, so clauses join back as said).
_CLAUSES = re.compile(r"([,，、;；:：!！])")
#: A clause or sentence boundary, hesitation dots included (what an aside stands between).
_STRETCHES = re.compile(r"((?:[,，、;；:：!！?？。…—~]|\.{2,}|-{2,})+)")  # NFKC makes … "..."
#: Labels that make a clause part of the request: sorting, asking, answering, counting, pointing.
_REQUEST_LABELS = frozenset(
    {L.ANY, L.CORR, L.ASK, L.Q, L.NO, L.PICK, L.PUT, L.BA, L.TO, L.POST, L.DEM, L.NUM, L.ALL,
     L.MW, L.EXIST}
)  # fmt: skip

#: Verbs of being after a person (你真是个好孩子): the count after them says what the person
#: is, no number of things.
_COPULAS = frozenset({"是", "真是", "就是", "也是"})

#: Discount for a word Cilin lacks, scored through its head (青苹果 ~ 苹果: 0.9).
HEAD_DISCOUNT = 0.9
#: Scene taggers kept at once (one per distinct set of scene names).
SCENE_TAGGERS = 16


class ChineseLanguage:
    """Chinese: jieba segmentation, Cilin similarity, slot extraction against a scene.

    >>> zh = ChineseLanguage()
    >>> p = zh.parse("拿两个小青苹果", Vocabulary(frozenset({"apple", "basket"}), frozenset({"basket"})))
    >>> (p.sort_cue, p.qty, p.obj.name, p.obj.color, p.obj.size)
    (True, 2, 'apple', 'green', 'small')
    """

    code = "zh"

    def __init__(self, lexicon: Lexicon | None = None, folder: Path | None = None) -> None:
        base = folder or data_dir() / "lexicon"
        self.lexicon = lexicon or Lexicon.load(base / "concepts.json")
        self.lists: WordLists = load_wordlists(base / "zh.json")
        self.cilin: Cilin = load_cilin(base / "cilin_ex.txt")
        self._tagger = Tagger(load_table(), self.cilin, self.lexicon, self.lists)
        self._resolver = Resolver(self.lexicon, self.cilin, self.lists)
        self._word_memo: dict[tuple[str, str], float] = {}
        self._scene_taggers: dict[tuple[frozenset[str], frozenset[tuple[str, str]]], Tagger] = {}
        #: the English language layer, for English words said in a Chinese sentence (loaded
        #: when one first is)
        self._english: Language | None = None

    def tokens(self, text: str) -> tuple[Token, ...]:
        """Every token of ``text``, punctuation and qualifiers included."""
        return self._tagger.tokens(text)

    def analyse(self, text: str) -> Sentence:
        return self._tagger.analyse(self._standard(normalise(text), None))

    def standard(self, text: str, vocab: Vocabulary) -> str:
        """``text`` with its regional words (``zh.json``'s ``regional``: 除脱 -> 除了, 搭 -> 和,
        覅 -> 不要) read as the standard words they stand for, the scene's names cut whole (拨片
        is no 拨); nothing else is changed."""
        return likewise(self._standard(text, vocab))

    def word_similarity(self, a: Token, b: Token) -> float:
        """Cilin similarity of two words; lexicon synonyms score 1; OOV words by their head."""
        x, y = a.lemma, b.lemma
        if x == y:
            return 1.0
        key = (x, y) if x < y else (y, x)
        found = self._word_memo.get(key)
        if found is None:
            found = self._word_similarity(x, y)
            self._word_memo[key] = found
        return found

    def _word_similarity(self, x: str, y: str) -> float:
        for kind in ("names", "colors", "sizes", "locations"):
            cx = {c.key for c in self.lexicon.lookup(x, "zh", kind)}
            if cx and cx & {c.key for c in self.lexicon.lookup(y, "zh", kind)}:
                return 1.0
        if x in self.cilin and y in self.cilin:
            return self.cilin.similarity(x, y)
        hx, hy = self._head(x), self._head(y)
        if hx is None and hy is None:
            return 0.0
        score = self.cilin.similarity(hx or x, hy or y)
        return score * HEAD_DISCOUNT if score < 1.0 or (hx and hy) else HEAD_DISCOUNT

    def _head(self, word: str) -> str | None:
        """The longest proper suffix Cilin knows, for a word it does not (青苹果 -> 苹果)."""
        if word in self.cilin or len(word) < 2:
            return None
        for cut in range(1, len(word)):
            if word[cut:] in self.cilin:
                return word[cut:]
        return None

    def _tagger_for(self, vocab: Vocabulary) -> Tagger:
        """The tagger that keeps the scene's own names whole (one per name set, kept)."""
        scene = vocab.names | vocab.containers
        key = (scene, vocab.labels)
        found = self._scene_taggers.get(key)
        if found is None:
            if len(self._scene_taggers) >= SCENE_TAGGERS:
                self._scene_taggers.clear()
            units = (
                scene
                | self._lexicon_units(scene)
                | self._synonym_units(scene)
                | self._english_name_units(scene)
            )
            names = Vocabulary(vocab.names, vocab.containers, labels=vocab.labels)
            found = self._tagger.with_names(units).with_compounds(
                lambda a, b: self._names_together(a, b, names)
            )
            self._scene_taggers[key] = found
        return found

    def _names_together(self, a: str, b: str, vocab: Vocabulary) -> bool:
        """``a`` + ``b`` names a thing of the scene that neither names alone (香叶 "bay leaf"
        + 包 "packet": the packet of bay leaves; 芥末 碟 stays two words, 芥末 is the wasabi)."""
        if any(self._names_thing(w, vocab) for w in (a, b)):
            return False
        return self._names_thing(a + b, vocab)

    def _lexicon_units(self, names: frozenset[str]) -> frozenset[str]:
        """The lexicon's Chinese words of the scene's names (本子 for the notebooks), kept
        whole too: jieba's own words must not swallow a colour said before them (蓝本子 is
        蓝 + 本子 here, not 蓝本 "blueprint" + 子)."""
        out = set()
        for name in names:
            concept = self.lexicon.concept("names", name)
            for word in concept.words.get("zh", ()) if concept else ():
                if len(word) > 1 and is_han(word):
                    out.add(word)
        return frozenset(out)

    def _synonym_units(self, names: frozenset[str]) -> frozenset[str]:
        """Words jieba lacks that CC-CEDICT gives the main sense of a Chinese scene name
        (羊角面包 for 羊角包, "croissant"): kept whole too, so the name's synonym is one word."""
        bridge = self.lexicon.bridge
        if bridge is None:
            return frozenset()
        table = load_table()
        out = set()
        for name in names:
            glosses = bridge.glosses(name) if is_han(name) else ()
            for found in bridge.index.words_for(glosses[0]) if glosses else ():
                if "~" not in found and len(found) > 1 and not table.freq(found):
                    out.add(found)
        return frozenset(out)

    def _english_name_units(self, names: frozenset[str]) -> frozenset[str]:
        """The Chinese words CC-CEDICT glosses with an English scene name (吸入器 "inhaler",
        熊 "bear"), kept whole on that scene: jieba lacks 吸入器 (吸入 + 器) and guesses 熊放
        for 熊 + 放. Words jieba knows of several characters keep jieba's segmentation, but for
        the word a reply names the thing with, which the user may say back (把地精: not 把地)."""
        bridge = self.lexicon.bridge
        if bridge is None:
            return frozenset()
        table = load_table()
        out = set()
        for name in names:
            if not name.isascii():
                continue
            found_all = [f for p in bridge.name_phrases(name) for f in bridge.index.words_for(p)]
            for found in found_all:  # 茶包 "tea bag" for a teabag
                if (
                    "~" not in found
                    and is_han(found)
                    and (len(found) == 1 or not table.freq(found))
                ):
                    out.add(found)
            for found in bridge.synonym_words(name, sorted(names)):  # 矮人 "dwarf": gnome
                if not table.freq(found):
                    out.add(found)
            said = bridge.chinese_word(name, names)
            if said and len(said) > 1 and not self.lexicon.lookup(said, "zh"):
                out.add(said)  # the robot's own word for it (地精, 杯子蛋糕) is heard back whole
        return frozenset(out)

    def sentence_similarity(self, s1: Sentence, s2: Sentence) -> float:
        return sentence_similarity(s1, s2, self.word_similarity)

    def parse(self, text: str, vocab: Vocabulary) -> Parse:
        text = read_english(normalise(text), lambda word: self._english_meaning(word, vocab))
        text = self._retyped(text, vocab)
        text = self._tagger.undoubled(likewise(self._standard(text, vocab)))
        text = echoes_rejected(text, self._attribute)
        if any(ba in text for ba in self.lists.ba):  # (a denied command is said with 把)
            tokens = self._tagger_for(vocab).tokens(text)
            denied = denied_command(
                [t.text for t in tokens], label_tokens(tokens, self.lists, self.cilin)
            )
            if denied is not None:
                return self._denied_command(text, denied, vocab)
        kept = read_kept(text, self.lists.keep_counted, self.lists.measure_words)
        if kept is not None:  # 寿司留2个，其他全部放托盘: all but two, never "two"
            return replace(self._parse_said(kept[0], vocab), keep=kept[1])
        return self._parse_said(text, vocab)

    def _english_meaning(self, word: str, vocab: Vocabulary) -> str | None:
        """The Chinese word for an English ``word`` said in a Chinese sentence, as the English
        language layer reads it: a colour, size or place (red 红色, small 小, left 左边); a
        sorting verb (move, put: zh.json's ``code_switch``); a name (box 盒子, bucket as the
        scene's 桶); ``None`` for a word it gives no meaning to and a scene's own English name
        (mug on an English-valued map), which the Chinese reading knows as said."""
        if self._english is None:
            from sortbot.language.registry import load_language  # (the registry loads us)

            self._english = load_language("en", self.lexicon)
        english = self._english
        tokens = english.analyse(word).tokens
        lemma = tokens[0].lemma if len(tokens) == 1 else word.lower()
        said = self._chinese_name(lemma, vocab)
        if said is not None:
            return said if said != word else None
        parse = english.parse(word, vocab)
        told = parse.obj if not parse.obj.empty else parse.dest
        if parse.sort_cue and told.empty:
            return self.lists.english_sort_verb
        for kind, key in (
            ("colors", told.color),
            ("sizes", told.size),
            ("locations", told.location),
        ):
            if key is not None:
                return self.lexicon.word(kind, key, "zh")
        return None

    def _chinese_name(self, lemma: str, vocab: Vocabulary) -> str | None:
        """The word a Chinese sentence names what the English noun ``lemma`` names with: the
        scene's own word for it (a Chinese-valued map's 桶 for "bucket"), else the concept's
        Chinese word (盒子 for a box the scene lacks, said back as missing); the scene's English
        name as it is; ``None`` for a word that names no thing."""
        chinese = {name: label for label, name in vocab.labels if is_han(label)}
        if lemma in vocab.names:
            return chinese.get(lemma, lemma)
        labels = {label for label, _ in vocab.labels}
        if lemma in labels:
            return lemma
        for kind in ("names", "categories"):
            for concept in self.lexicon.lookup(lemma, "en", kind):
                if concept.key in chinese:
                    return chinese[concept.key]
                words = concept.words.get("zh", ())
                return next((w for w in words if w in labels), concept.word("zh"))
        return None

    def _denied_command(self, text: str, denied: Denied, vocab: Vocabulary) -> Parse:
        """不要把大苹果放左边: nothing to move (the robot says it will not); with a clause after
        it that says where and names no object of its own (…，放右边 / …，把它放右边), the
        denied command's object is put there."""
        said_it = next(  # …，把它放右边: the object said before
            (
                ba + it
                for ba in sorted(self.lists.ba, key=len)
                for it in sorted(self.lists.pronouns, key=len, reverse=True)
                if denied.after.startswith(ba + it)
            ),
            "",
        )
        after = denied.after[len(said_it) :]
        said_after = self._parse_said(after, vocab) if after else None
        if said_after is not None and said_after.obj.empty and said_after.sort_cue:
            return self._parse_said(
                f"{next(iter(sorted(self.lists.ba)))}{denied.obj}{after}", vocab
            )
        if said_after is not None and (said_after.sort_cue or not said_after.obj.empty):
            return self._parse_said(text, vocab)  # a command of its own after it
        said = self._parse_said(text, vocab)
        return replace(
            said, obj=Mention(), dest=Mention(), qty=None, exclude=None, affirm=False,
            sort_cue=True, correction=False, plural=None,
        )  # fmt: skip

    def _parse_said(self, text: str, vocab: Vocabulary) -> Parse:
        text, left_out = cut_negated_modifiers(
            text, self._attributes_said, lambda word: self._names_thing(word, vocab)
        )
        text = self._without_asides(self._without_address(text, vocab), vocab)
        text = self._without_story(text, vocab)
        told, vacant, lacks = read_vacancy(
            text, lambda word: self._held(word, vocab), lambda word: self._container(word, vocab)
        )
        told, held = read_holds(told, lambda word: self._held(word, vocab))
        marked, marks = read_landmarks(
            told,
            lambda words: self._landmark(words, vocab),
            vocab.containers,
            self._verb_ends(told, vocab),
        )
        rest, places = read_places(marked)
        parse, tidy_default = self._parse_slots(rest, vocab)
        denied = self._denied(rest, places, vocab) if places else ()
        kept = tuple(p for p in places if replace(p, dest=True) not in denied and p not in denied)
        if kept and tidy_default:  # 离你最近的眼药水收起来: the nearest one, not all
            placed = with_places(
                replace(parse, qty=None), rest, kept, self._verb_ends(rest, vocab, _PLACING)
            )
            parse = placed if placed.qty is not None else replace(placed, qty=parse.qty)
        elif kept:
            parse = with_places(parse, rest, kept, self._verb_ends(rest, vocab, _PLACING))
        parse = with_denied_places(parse, denied, vocab) if denied else parse
        parse = with_landmarks(parse, marked, marks) if marks else parse
        parse = with_contents(parse, holds=held, vacant=vacant, lacks=lacks)
        parse = _asked_not_there(parse, vocab)
        if not left_out:
            return parse
        if len(left_out) == 1 and parse.exclude is None:
            return replace(parse, exclude=left_out[0])  # 不是白色的罐子: the jars but the white
        return _meaning_unread(parse, "不是")  # said back, never ignored

    def _verb_ends(
        self, text: str, vocab: Vocabulary, kinds: frozenset[L] = frozenset({L.PICK, L.PUT, L.BA})
    ) -> frozenset[int]:
        """The offsets in ``text`` where a sorting verb or 把 ends (搁, 挪到, 把); of a
        placing verb or marker only, with ``kinds`` (放, 摆, 去, 到)."""
        tokens = self._tagger_for(vocab).tokens(text)
        labels = label_tokens(tokens, self.lists, self.cilin)
        out, at = set(), 0
        for t, lab in zip(tokens, labels, strict=True):
            found = text.find(t.text, at)
            if found < 0:
                continue
            at = found + len(t.text)
            if lab.label in kinds:
                out.add(at)
        return frozenset(out)

    def _retyped(self, text: str, vocab: Vocabulary) -> str:
        """``text`` with the homophones a pinyin input method slipped in read as the words of
        ours they sound like (茶叶灌 -> 茶叶罐, 做边 -> 左边; :mod:`homophones`)."""
        tagger, table, pinyin = self._tagger_for(vocab), load_table(), load_pinyin()
        bridge = self.lexicon.bridge
        words = Words(
            tagger.knows,
            table.freq,
            pinyin.homophones,
            lambda run: bridge is not None and bridge.index.entry(run) is not None,
            lambda word: word in self.lists.postpositions or word in self.lists.regional_after_noun,
            lambda ch: ch in NOUN_SUFFIXES[self.code],
        )
        fixed, _ = repair(text, words)
        return fixed

    def _standard(self, text: str, vocab: Vocabulary | None) -> str:
        """``text`` with each regional word jieba cuts out read as the standard word it stands
        for (啥子 -> 什么, 没得 -> 没有, ``zh.json``'s ``regional``), and 头 right after a noun
        that names a thing of the scene as 里头 (碗头 "in the bowl", 订书机头 "among the
        staplers"), also where jieba keeps a word of the two that names nothing of the scene
        (铅笔头 "pencil stub" among pencils; 罐头 "tin" names the cans); without a scene
        (``vocab`` None) only the former."""
        lists = self.lists
        tagger = self._tagger if vocab is None else self._tagger_for(vocab)
        text = self._after_attribute(text, tagger)
        text = self._particles(text, tagger, vocab)
        out: list[str] = []
        at, before = 0, None
        tokens = tagger.tokens(text)
        for i, t in enumerate(tokens):
            found = text.find(t.text, at)
            if found < 0:
                continue
            meant = self._alone(before, t, tokens[i + 1] if i + 1 < len(tokens) else None)
            meant = meant or lists.regional.get(t.lemma) or self._after_verb(t)
            if t.lemma in lists.regional_opening and _opens_phrase(before, lists):
                meant = lists.regional_opening[t.lemma]  # 啲烧卖放入托盘: all of them
            if t.lemma in lists.regional_after_count and before is not None and before.pos == "NUM":
                meant = lists.regional_after_count[t.lemma]  # 得一件咩？: only one?
            if t.lemma in lists.regional_asked and self._asks_for(tokens, i):
                meant = lists.regional_asked[t.lemma]  # 里头有撒？: what is in it
            meant = self._then(tokens, i) or meant
            if t.lemma in lists.regional_pointed and self._points_alone(tokens, i + 1):
                meant = lists.regional_pointed[t.lemma]  # 当中那根: the middle one
            meant = self._comparative(tokens, i) or self._disposal(tokens, i) or meant
            if meant is None and vocab is not None:
                meant = self._after_noun(before, t, vocab)
            if meant is not None:
                out.extend((text[at:found], meant))
                at = found + len(t.text)
            before = t
        return "".join(out) + text[at:] if out else text

    def _after_attribute(self, text: str, tagger: Tagger) -> str:
        """``text`` with each online-register character of ``zh.json``'s ``after_attribute``
        read as the word it stands for right after a colour, size or place, wherever jieba
        cuts (大滴白酸奶 -> 大的白酸奶, 绿滴 -> 绿的, 右边滴那个 -> 右边的那个); one that starts
        a word of the scene's or of jieba's dictionary stays (红滴管: the red dropper)."""
        marks = self.lists.after_attribute
        if not any(ch in marks for ch in text):
            return text
        out = list(text)
        for i, ch in enumerate(text):
            meant = marks.get(ch)
            if meant is None or not self._attribute_ends(text, i):
                continue
            starts = (text[i:k] for k in range(i + 2, min(len(text), i + _WORD_CHARS) + 1))
            if not any(tagger.knows(w) or load_table().freq(w) for w in starts):
                out[i] = meant
        return "".join(out)

    def _particles(self, text: str, tagger: Tagger, vocab: Vocabulary | None) -> str:
        """``text`` with each regional particle of ``zh.json`` (Wu 个 for 的) read as the word
        it stands for between a modifier and a noun phrase (:mod:`particles`)."""
        marks = self.lists.regional_particle
        if not any(ch in marks for ch in text):
            return text

        def names(word: str) -> bool:
            if vocab is None:
                return False
            ref = self._resolver.resolve(word, vocab)
            return ref is not None and ref.kind in ("name", "category", "platform")

        def head(rest: str) -> Token | None:
            return next(iter(tagger.tokens(rest)), None)

        def modifier_ends(s: str, end: int) -> bool:
            for start in range(max(0, end - _WORD_CHARS), end):
                word = s[start:end]
                if not is_han(word):
                    continue
                if self._attribute(word):
                    return True
                if word in self.lists.postpositions and start > 0:
                    before = tagger.tokens(s[:start])
                    if before and (before[-1].pos == "NOUN" or names(before[-1].lemma)):
                        return True  # 台子上个信; not a verb's 放上个
            return False

        def opens_noun(rest: str) -> bool:
            t = head(rest)
            if t is None:
                return False
            if names(t.lemma) or t.lemma in self.lists.demonstratives:
                return True
            return t.pos in ("NOUN", "NUM", "X") or (t.pos == "ADJ" and self._attribute(t.lemma))

        def in_word(s: str, at: int) -> bool:
            for w in self.lists.regional:
                k = w.find(s[at]) if len(w) > 1 else -1
                if k >= 0 and s[at - k : at - k + len(w)] == w:
                    return True  # 当中个红口红: the regional word 当中个
            t = head(s[at:])
            return t is not None and len(t.lemma) > 1 and not names(t.lemma[1:])

        return read_particles(text, marks, ParticleContext(modifier_ends, opens_noun, in_word))

    def _attribute_ends(self, text: str, end: int) -> bool:
        """A colour, size or place of ours, or a postposition, ends right before ``end``."""
        for start in range(max(0, end - _WORD_CHARS), end):
            word = text[start:end]
            if is_han(word) and (self._attribute(word) or word in self.lists.postpositions):
                return True
        return False

    def _comparative(self, tokens: tuple[Token, ...], i: int) -> str | None:
        """What ``tokens[i]`` stands for as a regional comparative (Minnan 卡: 较) right before a
        size, place or colour of ours, the next token or glued to it (卡大的, 卡 | 大的 ->
        较大的); None elsewhere (卡车, 卡片)."""
        t = tokens[i]
        for word, meant in self.lists.regional_comparative.items():
            if t.lemma == word:
                after = tokens[i + 1].lemma if i + 1 < len(tokens) else ""
                return meant if after and self._attribute(after) else None
            rest = t.lemma[len(word) :]
            if t.lemma.startswith(word) and rest and self._attribute(rest):
                return meant + rest
        return None

    def _disposal(self, tokens: tuple[Token, ...], i: int) -> str | None:
        """What ``tokens[i]`` stands for as a regional 把 (Wu 拨) with a thing after it, the
        next token or glued to it (拨 | 它, 拨红 | 苹果 -> 把红苹果); None before a person
        (拨 | 我: 给我) or at the end."""
        t, lists = tokens[i], self.lists
        people = lists.first_person | lists.second_person
        for word, meant in lists.regional_disposal.items():
            if t.lemma == word:
                after = tokens[i + 1] if i + 1 < len(tokens) else None
                thing = after is not None and after.pos != "PUNCT" and after.lemma not in people
                return meant if thing else None
            rest = t.lemma[len(word) :]
            if t.lemma.startswith(word) and rest and self._attribute(rest):
                return meant + rest
        return None

    def _points_alone(self, tokens: tuple[Token, ...], i: int) -> bool:
        """``tokens[i:]`` open with a pointing word, its measure word or not, that ends the
        phrase (那只，/ 那个 / 那根摆到…): nothing more is said of the thing pointed at."""
        lists = self.lists
        if i >= len(tokens) or tokens[i].lemma not in lists.demonstratives:
            return False
        i += 1
        if i < len(tokens) and tokens[i].lemma in lists.measure_words:
            i += 1
        after = tokens[i] if i < len(tokens) else None
        return after is None or after.pos in _NO_NOUN or after.lemma in lists.qualifiers

    def _asks_for(self, tokens: tuple[Token, ...], i: int) -> bool:
        """Whether ``tokens[i]`` stands where a verb of having or being has what it asks for:
        right after one (有撒) or after one and its 的 (装的撒); or, cut as a particle, with a
        noun or an adjective after it in its clause (Tianjin 放嘛地方, 嘛颜色的): a particle
        ends its clause, so one before a word is the question word."""
        asked_after = self.lists.regional_asked_after
        before = tokens[i - 1].lemma if i > 0 else None
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        if tokens[i].pos == "PART" and after is not None and after.pos in ("NOUN", "ADJ"):
            return True
        if before in asked_after:
            return True
        if before in self.lists.regional_asked_in_question:
            return after is not None and after.text in ("?", "？")  # 要嘛？, not 都要嘛
        return before == "的" and i > 1 and tokens[i - 2].lemma in asked_after

    def _then(self, tokens: tuple[Token, ...], i: int) -> str | None:
        """What ``tokens[i]`` stands for as a regional "then" (Singapore 酱: 这样) opening a
        clause after another one, a verb, 把 or an adverb next (…？酱拿绿色那本, …？酱把墨镜
        放进去), or glued by jieba to the verb after it (…？酱放托盘: 这样放); None elsewhere
        (酱放进盒子 opening the utterance, 酱的 before 的: the sauce)."""
        if i < 2 or tokens[i - 1].pos != "PUNCT":
            return None  # it opens the utterance, or no clause ends right before it
        t, lists = tokens[i], self.lists
        meant = lists.regional_then.get(t.lemma)
        if meant is not None:
            after = tokens[i + 1] if i + 1 < len(tokens) else None
            verb = after is not None and (after.pos in ("VERB", "ADV") or after.lemma in lists.ba)
            return meant if verb else None
        if not self._tagger.guessed(t.lemma):
            return None
        for head, meant in lists.regional_then.items():
            rest = t.lemma[len(head) :]
            if t.lemma.startswith(head) and rest and self._tagger.verb(rest):
                return meant + t.text[len(head) :]
        return None

    def _alone(self, before: Token | None, t: Token, after: Token | None) -> str | None:
        """What ``t`` stands for as a regional word with no noun after it (黑色个: 黑色那个,
        当中个，: 中间那个); a one-character word only after a colour, size or place (两个, 这个
        are counts and pointing)."""
        meant = self.lists.regional_alone.get(t.lemma)
        ended = after is None or after.pos in _NO_NOUN or after.lemma in self.lists.qualifiers
        if meant is None or not ended:
            return None  # 黑色个粉饼: 的 before its noun
        if len(t.lemma) == 1 and (before is None or not self._attribute(before.lemma)):
            return None
        return meant

    def _after_verb(self, t: Token) -> str | None:
        """What a word jieba guessed of a verb and a regional word glued after it stands for
        (收脱: 收掉); None for any other word."""
        if not self._tagger.guessed(t.lemma):
            return None
        for tail, meant in self.lists.regional_after_verb.items():
            stem = t.lemma[: -len(tail)]
            if stem and t.lemma.endswith(tail) and self._tagger.verb(stem):
                return t.text[: len(stem)] + meant
        return None

    def _after_noun(self, before: Token | None, t: Token, vocab: Vocabulary) -> str | None:
        """What ``t`` stands for as a regional word after a scene noun (None: itself)."""
        after = self.lists.regional_after_noun
        if t.lemma in after:
            named = before is not None and self._names_thing(before.lemma, vocab, before.pos)
            return after[t.lemma] if named else None
        for tail, meant in after.items():
            stem = t.lemma[: -len(tail)]
            if (
                t.lemma.endswith(tail)
                and stem
                and self._names_thing(stem, vocab)
                and not self._names_thing(t.lemma, vocab)
            ):
                return t.text[: len(stem)] + meant
        return None

    def _names_thing(self, word: str, vocab: Vocabulary, pos: str = "NOUN") -> bool:
        """``word`` is a noun naming an object or a container of the scene."""
        if pos != "NOUN":
            return False
        ref = self._resolver.resolve(word, vocab)
        return ref is not None and ref.kind in ("name", "category") and bool(ref.names)

    def _without_address(self, text: str, vocab: Vocabulary) -> str:
        """``text`` without a form of address said apart from the request (师傅，… ; …，老板):
        a first or last clause that is one word naming only a person in Cilin (class A) and
        nothing the scene holds is the listener's name, not an object."""
        parts = _CLAUSES.split(text)
        if len(parts) < 3:
            return text
        if self._is_address(parts[0], vocab):
            text = "".join(parts[2:])
            parts = parts[2:]
        if len(parts) >= 3 and self._is_address(parts[-1], vocab):
            text = "".join(parts[:-2])
        return text

    def _without_asides(self, text: str, vocab: Vocabulary) -> str:
        """``text`` without what the user says about themselves beside the request (我眼睛不太好,
        我怎么找不到, 我想想喔……, 我老了，看不清楚), or to someone else (a parent to a child:
        机器人会帮你的, 你看好哦): a clause of several whose subject is a person (the speaker, the
        listener, the robot, a person Cilin names), and the subjectless clauses right after it,
        that sort, ask, answer, count, correct and name nothing of the scene."""
        parts = _STRETCHES.split(text)
        clauses = parts[0::2]
        if sum(1 for c in clauses if c.strip()) < 2:
            return "" if self._theirs(text, vocab) else text
        asides, before = [], False
        for c in clauses:
            live = self._live(c, vocab)
            if len(live) > 1 and live[0][0].lemma in self.lists.let_verbs:
                live = live[1:] if self._person(live[1][0]) else live  # 让我想想: my doing
            speaker = bool(live) and (self._person(live[0][0]) or self._subject_else(live))
            before = bool(live) and (speaker or before) and self._says_nothing(c, live, vocab)
            asides.append(
                before
                or self._remark(live, vocab)
                or self._no_such(live)
                or self._comment(live, vocab)
            )
        if all(a or not c.strip() for a, c in zip(asides, clauses, strict=True)):
            return text
        return "".join(part for i, part in enumerate(parts) if not asides[i // 2]).strip()

    def without_story(self, text: str, vocab: Vocabulary) -> str:
        """``text`` without the clauses of the story a request is told in (:mod:`story`).

        >>> zh = ChineseLanguage()
        >>> v = Vocabulary(frozenset({"针插", "盒子"}), frozenset({"盒子"}))
        >>> zh.without_story("那个针插放去右边那个盒子，我等一下要去喝老爸茶，回来再钉裤脚。", v)
        '那个针插放去右边那个盒子。'
        """
        return self._without_story(text, vocab)

    def _without_story(self, text: str, vocab: Vocabulary) -> str:
        """``text`` without the clauses of the story a request is told in (:mod:`story`)."""
        parts = _STRETCHES.split(text)
        if sum(1 for c in parts[0::2] if c.strip()) < 2:
            return text
        clauses = []
        for i in range(0, len(parts), 2):
            pause = parts[i + 1] if i + 1 < len(parts) else ""
            if parts[i].strip():
                clauses.append(self._story_clause(parts[i], pause, vocab))
            elif clauses:
                clauses[-1] = replace(clauses[-1], pause=clauses[-1].pause + pause)
        said = told_apart(clauses)
        return text if said is None else said

    def _no_request_before(self, t: Token, vocab: Vocabulary) -> bool:
        """A negator after ``t`` negates no request: after a verb it says what cannot be done
        (拿不稳), after a noun of nothing in the scene how that is (手脚不灵便, 眼睛不好)."""
        return t.pos == "VERB" or (t.pos == "NOUN" and self._of_no_scene(t.lemma, vocab))

    def _story_clause(self, clause: str, pause: str, vocab: Vocabulary) -> Clause:
        """What ``clause`` says, read on its own, for :func:`story.told_apart`."""
        lists = self.lists
        live = self._live(clause, vocab)
        marked, marks = read_landmarks(  # 挨着大的那个: a landmark, no noun 挨着
            clause,
            lambda words: self._landmark(words, vocab),
            vocab.containers,
            self._verb_ends(clause, vocab),
        )
        rest, places = read_places(marked)  # 从右边数第二粒: a place, no noun 数
        located = bool(places or marks)
        p = self._parse(rest, vocab)
        kinds = [lab.label for _, lab in live]
        scene = bool(p.obj.names or p.dest.names) or any(
            lab.label is L.WORD and self._names_thing(t.lemma, vocab, t.pos) for t, lab in live
        )
        cue = bool(p.sort_cue or p.interrogative is not None or p.correction or p.any_choice)
        told = self._told(live) or (not (scene and cue) and self._minded(clause))
        foreign = any(
            lab.label is L.WORD
            and t.pos == "NOUN"
            and self._of_no_scene(t.lemma, vocab)
            and t.lemma not in lists.stopwords
            for t, lab in (self._live(rest, vocab) if located else live)
        ) or any(m.unknown_name for m in (p.obj, p.dest))
        placed = L.PUT in kinds and (
            any(
                kind in (L.PUT, L.TO) and any(t.pos == "NOUN" for t, _ in live[k + 1 :])
                for k, kind in enumerate(kinds)
                if kind is L.TO or live[k][1].dest
            )
            or bool(p.dest.unknown_name)  # (放篮子: the basket the scene lacks is said back)
        )
        negated = any(
            kind in (L.CORR, L.ANY)
            or (
                kind in (L.NO, L.NEG) and not (k and self._no_request_before(live[k - 1][0], vocab))
            )
            for k, kind in enumerate(kinds)
        )  # (拿不稳, 剪不动: what cannot be done; 手脚不灵便: how the speaker is)
        keeps = (negated and not told) or any(w in clause for w in lists.story_kept)
        said_first = clause[: len(clause) - len(rest)] if located and clause.endswith(rest) else ""
        rest_lead, whole = self._lead(rest, self._live(rest, vocab), vocab, bool(said_first))
        lead = said_first + rest_lead if said_first else self._lead(clause, live, vocab)[0]
        return Clause(
            text=clause,
            pause=pause,
            cue=cue,
            told=told,
            scene=scene,
            foreign=foreign,
            placed=placed,
            keeps=keeps,
            # (从右边数: the side the ordinal before it counts from, part of that phrase)
            phrase=(bool(live) and whole) or counts_from(clause),
            object_said=not p.obj.empty or located or (p.interrogative is not None and scene),
            lead=lead,
        )

    def _minded(self, clause: str) -> bool:
        """The speaker opens the clause with what they know, forget or remember (我都不懂放哪里了,
        我忘了放哪了, 我记得碗是红的): of a clause that names nothing on the table, or neither
        sorts nor asks, the state of mind they speak in, no request (我不知道红扣子在哪里？
        asks)."""
        lists = self.lists
        opens = clause.lstrip().startswith(tuple(lists.first_person))
        return opens and any(w in clause for w in lists.story_minded)

    def _told(self, live: list[tuple[Token, Label]]) -> bool:
        """The clause tells someone's doing, no request: a person (他, 阿姐, 我妹妹) before its
        sorting verb, a verb said as done (Hainan 有拿, 又拿回来; not 你有看到…吗？, asked of
        the listener), or the speaker's own doing (红的我要自己用)."""
        lists = self.lists
        verb = next((k for k, (_, lab) in enumerate(live) if lab.label in (L.PICK, L.PUT)), None)
        before = live[: len(live) if verb is None else verb]
        if any(t.lemma in lists.story_people or self._someone_else(t) for t, _ in before):
            return True
        if any(t.lemma in lists.story_own for t, _ in live):
            return True
        if live and live[0][0].text.startswith(tuple(lists.second_person)):
            return False
        return any(
            t.lemma in lists.story_past and (after.label in (L.PICK, L.PUT) or then.pos == "VERB")
            for (t, _), (then, after) in pairwise(live)
        )

    def _of_no_scene(self, word: str, vocab: Vocabulary) -> bool:
        """``word`` names nothing of the scene (:meth:`_of_nothing`), or only by a guess at a
        kind of its things (针线礼物 "a sewing gift": no thing of the sewing table)."""
        if self._of_nothing(word, vocab):
            return True
        ref = self._resolver.resolve(word, vocab)
        return ref is not None and ref.kind == "category" and not ref.direct

    def _lead(
        self,
        clause: str,
        live: list[tuple[Token, Label]],
        vocab: Vocabulary,
        placed: bool = False,
    ) -> tuple[str, bool]:
        """The noun phrase of the scene ``clause`` opens with, maybe after 是 (那个小黄线轴我妹妹
        借去: 那个小黄线轴; 中间那粒是…: 中间那粒; 是蓝色的布头), "" when it opens with none; and
        whether the clause is only a noun phrase (右边, 两粒, 那个小黄线轴). ``placed``: a place
        was said right before it (从右边数 + 第二粒)."""
        end, named, pointed, described, at = 0, False, False, False, 0
        for k, (t, lab) in enumerate(live):
            found = clause.find(t.text, at)
            if found < 0:
                break
            kind = lab.label
            if k == 0 and t.lemma in _COPULAS and len(live) > 1:
                pass  # (讲错了，是蓝色的布头: what it is)
            elif kind is L.WORD and self._names_thing(t.lemma, vocab):
                named = True
            elif kind is L.WORD and (
                self._attribute(t.lemma) or self._resolver.place_word(t.lemma, vocab)
            ):
                described = True
            elif kind is L.NUM:
                pointed = described = True  # (…，两粒: a count)
            elif kind in (L.DEM, L.MW, L.ALL):
                pointed = True
            elif kind not in (L.DE, L.DEG, L.POST):
                break
            at = end = found + len(t.text)
        whole = (named or pointed or described or placed) and not clause[end:].strip()
        lead = clause[:end] if named or (pointed and described) or placed else ""
        return lead, whole

    def _no_such(self, live: list[tuple[Token, Label]]) -> bool:
        """The clause says, by asking where there is one, that there is no such place, colour
        or size (两个哪有中间, 四条哪有中间？, 哪来的红的): maybe the count of the things asked
        about, a ``no_such`` word, the attribute and its 的, nothing else."""
        words = [t.lemma for t, _ in live]
        if words and live[0][1].label is L.NUM:
            words = words[1:]
        said = "".join(words)
        lead = next(
            (w for w in sorted(self.lists.no_such, key=len, reverse=True) if said.startswith(w)),
            None,
        )
        what = said[len(lead) :].removesuffix("的") if lead else ""
        return bool(what) and self._attribute(what)

    def _remark(self, live: list[tuple[Token, Label]], vocab: Vocabulary) -> bool:
        """The clause says what the user thinks of a thing, in a quality the robot does not
        see (这个很好认, 很新鲜, 这玩意儿很苦, 很简单的事儿; Tianjin 倍儿 is 很): a degree word
        and the quality, after at most a pointing word and a noun of nothing in the scene, and
        nothing after it but 的 and such a noun. 很大的 and 很红 say a size or a colour, and
        很重的 (the heavy one) ends with 的: a description, kept."""
        said: list[tuple[str, L]] = []
        for t, lab in live:  # jieba's 很脆 is 很 + 脆
            degree = next((d for d in self.lists.degree if t.lemma.startswith(d)), None)
            if lab.label is L.WORD and degree and len(t.lemma) > len(degree):
                said += [(degree, L.DEG), (t.lemma[len(degree) :], L.WORD)]
            else:
                said.append((t.lemma, lab.label))
        kinds = [kind for _, kind in said]
        if L.DEG not in kinds:
            return False
        k = kinds.index(L.DEG)
        head, tail = said[:k], said[k + 1 :]
        if not tail or tail[0][1] is not L.WORD or tail[-1][1] is L.DE:
            return False
        if any(kind not in (L.DEM, L.WORD) for _, kind in head):
            return False
        if any(kind not in (L.WORD, L.DE) for _, kind in tail):
            return False
        return all(self._of_nothing(word, vocab) for word, kind in (*head, *tail) if kind is L.WORD)

    def _of_nothing(self, word: str, vocab: Vocabulary) -> bool:
        """``word`` names no thing, colour, size or place of the scene (中饭, 线, 玩意儿)."""
        resolver = self._resolver
        if word in vocab.names or resolver.attributes(word) is not None:
            return False
        ref = resolver.resolve(word, vocab)  # (玩意儿, 东西: any thing, none in particular)
        if ref is not None and ref.kind != "unknown" and not ref.generic:
            return False
        return not resolver.place_word(word, vocab)

    def _comment(self, live: list[tuple[Token, Label]], vocab: Vocabulary) -> bool:
        """The clause says something of a thing the robot does not see, beside the request:
        what the thing pointed at is (那是我的中饭: a pointing word, 是, maybe whose, and a noun
        of nothing in the scene), or what happened to such a thing (线搞乱了, 盖子坏了: the noun,
        a word of what happened, and 了). 苹果掉了 and 那是红的 say a thing or a colour of the
        scene: kept."""
        said = [(t.lemma, t.pos, lab.label) for t, lab in live]
        if len(said) == 3 and said[2][0] == "了" and said[0][1] == "NOUN":
            (noun, _, _), (what, pos, kind), _ = said
            happened = kind is L.WORD and pos in ("VERB", "ADJ")
            return happened and self._of_nothing(noun, vocab) and self._of_nothing(what, vocab)
        pointing = self.lists.third_person | {"那", "这", "那个", "这个"}
        if len(said) < 3 or said[0][0] not in pointing or said[1][0] != "是":
            return False
        tail = said[2:]
        # 这是我媳妇的: whose it is, a person's (not 那是红的, a colour of the scene)
        owned = len(tail) > 1 and tail[-1][2] is L.DE and self._person(live[-2][0])
        if (tail[-1][1] != "NOUN" and not owned) or any(
            k not in (L.WORD, L.FUNC, L.DE) for _, _, k in tail
        ):
            return False
        return all(self._of_nothing(word, vocab) for word, _, k in tail if k is L.WORD)

    def _theirs(self, clause: str, vocab: Vocabulary) -> bool:
        """One clause said of someone else's doing (我孙女要拿去学校用: the granddaughter's
        taking, not the robot's), naming nothing of the scene: no request, said alone too (as
        a part of a longer turn split off, it would be taken for a command of its own)."""
        live = self._live(clause, vocab)
        if not live or not self._subject_else(live) or live[0][0].lemma in self.lists.third_person:
            return False
        return self._says_nothing(clause, live, vocab)

    def _person(self, token: Token) -> bool:
        """``token`` opens a clause with a person as its subject: a first or second person
        pronoun (我, 我们, 你), the robot (a word it is greeted by: 机器人), or a noun Cilin
        files only under people (宝宝, 妈妈)."""
        lists = self.lists
        if token.text.startswith(tuple(lists.first_person | lists.second_person)):
            return True
        if token.lemma in lists.self_words:
            return True  # 人老了: the speaker of themselves
        return token.lemma in lists.greetings or self._people(token)

    def _people(self, token: Token) -> bool:
        """Cilin files the word, or the end of a noun Cilin knows (小朋友: 朋友; not the 哪个
        of 随便哪个, a question word), only under people."""
        lists, word = self.lists, token.lemma
        head = self._head(word) if token.pos == "NOUN" else None
        if head in lists.interrogatives or head in lists.pronouns or head in lists.demonstratives:
            head = None
        return self.cilin.classes(head or word) == ("A",)

    def _subject_else(self, live: list[tuple[Token, Label]]) -> bool:
        """The clause opens with someone else as its subject: a person's name (宝宝), one of
        the speaker's (我孙子, 我孙女: 我 + a person), or the thing talked about (它坏掉了)."""
        first = live[0][0]
        if first.lemma in self.lists.third_person:
            return True
        if self._someone_else(first):
            return True
        mine = first.lemma in self.lists.first_person and len(live) > 1
        return mine and self._someone_else(live[1][0])

    def _waits_for_another(self, live: list[tuple[Token, Label]]) -> bool:
        """The speaker's clause tells of someone else's doing (阿拉等伊收钞票 "we're waiting
        for her to take the money", 我们等他付钱): a verb of the speaker's that is no request,
        then another person (他, 它, 客人) before any request word; what follows is theirs."""
        if not self._person(live[0][0]):
            return False
        for k in range(1, len(live) - 1):
            (verb, lab), (doer, _) = live[k], live[k + 1]
            if lab.label in _REQUEST_LABELS:
                return False
            other = doer.lemma in self.lists.third_person or self._someone_else(doer)
            if other and (verb.pos == "VERB" or self._tagger.verb(verb.lemma)):
                return True
        return False

    def _someone_else(self, token: Token) -> bool:
        """``token`` names a person other than the speaker, the listener and the robot: a noun
        Cilin files only under people (宝宝, 娃儿), said to get that person's attention."""
        lists = self.lists
        if token.text.startswith(tuple(lists.first_person | lists.second_person)):
            return False
        return token.lemma not in lists.greetings and self._people(token)

    def _live(self, clause: str, vocab: Vocabulary) -> list[tuple[Token, Label]]:
        tokens = self._tagger_for(vocab).tokens(clause)
        labels = label_tokens(tokens, self.lists, self.cilin)
        return [
            (t, lab)
            for t, lab in zip(tokens, labels, strict=True)
            if lab.label not in (L.PUNCT, L.QUAL)
        ]

    def _says_nothing(
        self, clause: str, live: list[tuple[Token, Label]], vocab: Vocabulary
    ) -> bool:
        """The clause sorts, asks, answers, counts, corrects and names nothing of the scene.
        A clause opening with someone else's name (宝宝你别抓, 娃儿莫动) is said to that person:
        its verbs are theirs, so only naming something of the scene makes it part of the request."""
        if live and (self._subject_else(live) or self._waits_for_another(live)):
            told = self._parse(clause, vocab)
            return not any(  # (学校 in 我孙女要拿去学校用 is no container of the scene)
                m.name or m.names or m.color or m.size or m.location for m in (told.obj, told.dest)
            )
        lists = self.lists
        j = 1 if len(live) > 1 and live[0][0].lemma in lists.first_person else 0
        if len(live) > j and live[j][0].lemma in lists.self_words:
            own = live[j][0].text  # (我)人老了: the speaker, no thing called 人
            at = clause.find(own)
            clause, live = clause[:at] + clause[at + len(own) :], live[:j] + live[j + 1 :]
        own_ask = own_verb = False
        for k, (_, lab) in enumerate(live):
            if lab.label is L.NO and k > 0 and live[k - 1][0].pos == "NOUN":
                continue  # 记性不好: said of a noun, not an answer
            if lab.label is L.DEM and k > 0 and self._person(live[k - 1][0]):
                continue  # 我这眼神儿, 我这记性: the speaker's own, nothing pointed at
            if lab.label is L.ASK and k > 0 and self._person(live[k - 1][0]):
                own_ask = True  # 我看一下, 你问得好: that person's own looking or asking
                continue
            if lab.label in (L.MW, L.NUM) and self._said_to_be(live, k):
                continue  # 你真是个好孩子: what the person is, no count of things
            if lab.label in (L.TO, L.PUT) and self._cannot(live, k):
                own_verb = True  # 我戴不进去了, 我戴不上去: what the speaker cannot do
                continue
            if lab.label in (L.PICK, L.PUT) and k > 0 and self._guessed_sort_verb(live, k):
                own_verb = True  # 我坐这里: Cilin's sense of a verb of ours, the speaker's doing
                continue
            if lab.label in _REQUEST_LABELS:
                return False
        p = self._parse(clause, vocab)
        said = p.obj
        asks = p.interrogative and not (own_ask and all(lab.label is not L.Q for _, lab in live))
        return not (
            (p.sort_cue and not own_verb)
            or asks
            or p.affirm is not None
            or p.correction
            or said.name
            or said.names
            or said.color
            or said.size
            or said.location
            or not p.dest.empty
        )

    def _said_to_be(self, live: list[tuple[Token, Label]], k: int) -> bool:
        """``live[k]`` is a count or a measure word right after a verb of being whose subject
        opens the clause and is a person (你真是个好孩子, 我是一个老人家): a predicate, what
        that person is."""
        return k > 1 and live[k - 1][0].lemma in _COPULAS and self._person(live[0][0])

    def _cannot(self, live: list[tuple[Token, Label]], k: int) -> bool:
        """``live[k]`` is the direction of a verb of the speaker's negated as what cannot be
        done (我戴不进去, 我戴不上去: the verb, 不, the direction), the verb none of ours: the
        speaker telling what they cannot do, no request to put anything anywhere."""
        if (
            k < 3
            or live[k - 1][1].label is not L.NEG
            or live[0][0].lemma not in self.lists.first_person
        ):
            return False
        verb, lab = live[k - 2]
        return lab.label is L.WORD and (verb.pos == "VERB" or self._tagger.verb(verb.lemma))

    def _guessed_sort_verb(self, live: list[tuple[Token, Label]], k: int) -> bool:
        """``live[k]`` is a verb right after the speaker (我坐, not 你放) that sorts only by a
        Cilin sense near a sorting verb's (坐 'sit'), none of ``zh.json``'s sort_verbs: the
        speaker's own doing, said beside the request (我坐这里看不到)."""
        lists, verb = self.lists, live[k][0].lemma
        if live[k - 1][0].lemma not in lists.first_person:
            return False
        return verb not in lists.pick_verbs and verb not in lists.put_verbs

    def _is_address(self, clause: str, vocab: Vocabulary) -> bool:
        words = [
            t.lemma
            for t in self._tagger_for(vocab).tokens(clause)
            if t.pos != "PUNCT" and t.lemma not in self.lists.qualifiers
        ]
        if len(words) != 1 or self.cilin.classes(words[0]) != ("A",):
            return False
        ref = self._resolver.resolve(words[0], vocab)
        return ref is None or ref.kind == "unknown"

    def _denied(
        self, text: str, places: tuple[ZhPlace, ...], vocab: Vocabulary
    ) -> tuple[ZhPlace, ...]:
        """The places said under a negation (不要放后面左边那个, 别拿最左边的): the token right
        before the place is negated (or is the negator), so the place is left out, never
        asked for. Each comes back with ``dest`` set when a placing verb was negated."""
        tokens = self._tagger_for(vocab).tokens(text)
        labels = label_tokens(tokens, self.lists, self.cilin)
        ends, at = [], 0
        for t in tokens:
            found = text.find(t.text, at)
            at = found + len(t.text) if found >= 0 else at
            ends.append(at)
        out = []
        for p in places:
            before = [i for i, e in enumerate(ends) if e <= p.start]
            if not before:
                continue
            k = before[-1]
            if not (labels[k].negated or labels[k].label is L.NEG):
                continue
            start = k
            while start > 0 and labels[start - 1].negated:
                start -= 1
            placing = any(labels[i].label in (L.PUT, L.TO) for i in range(start, k + 1))
            out.append(replace(p, dest=placing))
        return tuple(out)

    def _landmark(self, words: str, vocab: Vocabulary) -> Mention:
        """What a landmark's words describe (蓝杯子, 左边那个篮子); a noun the scene lacks is
        kept as the user's word (水壶旁边的: no kettle), to be said back."""
        p = self._parse(words, vocab)
        said = p.obj if not p.obj.empty else p.dest
        if said.empty and len(p.unknown) == 1:
            return Mention(unknown_name=p.unknown[0])
        return said

    def _held(self, word: str, vocab: Vocabulary) -> frozenset[str]:
        """The object kinds ``word`` names in the scene (not containers): what a container
        holds in 有李子的篮子."""
        ref = self._resolver.resolve(word, vocab)
        if ref is None or ref.kind != "name" or not ref.direct:
            return frozenset()
        return frozenset(ref.names - vocab.containers)

    def _container(self, word: str, vocab: Vocabulary) -> bool:
        """``word`` names containers of the scene (桶, 托盘): 空桶 is an empty one."""
        ref = self._resolver.resolve(word, vocab)
        return (
            ref is not None
            and ref.kind == "name"
            and ref.direct
            and bool(ref.names)
            and ref.names <= vocab.containers
        )

    def _attributes_said(self, word: str) -> Mention | None:
        """The colour and size ``word`` says (白色, 大), or None when it says neither."""
        said = describe(self._resolver.attributes(word) or ())
        size = said.get("size")
        if not said.get("color") and size not in ("big", "small"):
            return None
        return Mention(color=said.get("color"), size=size if size in ("big", "small") else None)  # type: ignore[arg-type]

    def _attribute(self, word: str) -> bool:
        """``word`` is a colour, size or place the robot reads (红, 大, 左边)."""
        return bool(self._resolver.attributes(word))

    def _parse(self, text: str, vocab: Vocabulary) -> Parse:
        return self._parse_slots(text, vocab)[0]

    def _parse_slots(self, text: str, vocab: Vocabulary) -> tuple[Parse, bool]:
        """The parse of ``text`` and whether its count is only a tidying verb's default."""
        tokens = self._tagger_for(vocab).tokens(text)
        labels = label_tokens(tokens, self.lists, self.cilin)
        kept = tuple(t for t in tokens if t.pos != "PUNCT" and t.lemma not in self.lists.qualifiers)
        sentence = Sentence(normalise(text), kept, central_index(kept, self.lists))
        s = fill(tokens, labels, vocab, self._resolver, self.lists)
        heads = frozenset({s.obj.word} if s.obj.word else ())
        unread = unread_modifiers(tokens, labels, s.unknown, heads, self._attribute)
        return Parse(
            sentence=sentence,
            sort_cue=s.sort_cue,
            interrogative=s.interrogative,
            obj=s.obj,
            qty=s.qty,
            dest=s.dest,
            ask_location=s.ask_location,
            affirm=s.affirm,
            any_choice=s.any_choice,
            correction=s.correction,
            unknown=s.unknown,
            unread=unread,
            plural=s.plural,
            exclude=s.exclude,
            either_number=s.either_number,
            indefinite=s.indefinite,
            pair=s.pair,
        ), s.tidy_default


def _asked_not_there(parse: Parse, vocab: Vocabulary) -> Parse:
    """A question about things that denies where they are (有几个罐子不在左边？): read as a
    destination ruled out, it would leave every thing counted or none; no container is
    asked about, so the negation is said back and nothing answered (``Parse.unknown``, as
    English's "how many cups are not on the left?"), never dropped."""
    out = parse.exclude
    if parse.interrogative is None or parse.sort_cue or out is None or not out.names:
        return parse
    asked = parse.obj.names or ({parse.obj.name} if parse.obj.name else set())
    if not out.names <= vocab.containers or (asked and asked <= vocab.containers):
        return parse
    return _meaning_unread(replace(parse, exclude=None), _NOT)


def _meaning_unread(parse: Parse, word: str) -> Parse:
    """``parse`` with ``word``, a word that changes the meaning it could not read, said back."""
    return replace(parse, unknown=(*parse.unknown, word), meaning_unread=(word,))


#: Longest word looked at around an online-register character (最右边, 滴管).
_WORD_CHARS = 4
#: Parts of speech after which no noun follows a word (the clause ends, or a verb comes).
_NO_NOUN = frozenset({"PUNCT", "VERB", "ADP", "ADV"})
#: The negation said back when a question denies what it cannot read.
_NOT = "不"
#: Labels of a placing verb or marker: a place said right after one is where things go.
_PLACING = frozenset({L.PUT, L.TO})


def _opens_phrase(before: Token | None, lists: WordLists) -> bool:
    """A word after ``before`` opens a noun phrase: it starts the clause (nothing or a pause
    before it) or follows 把 / 将."""
    return before is None or before.pos == "PUNCT" or before.lemma in lists.ba
