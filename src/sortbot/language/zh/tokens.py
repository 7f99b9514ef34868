"""Text to tokens: normalisation, jieba segmentation, universal POS tags, the central word.

The paper's Fig. 8 pipeline up to the relative positions: segment and tag, drop the global
qualifiers (politeness and fillers, ``zh.json``), and pick the central word: the interrogative
for a question, else the main (non-modal) verb, else the head noun (the last noun: Chinese noun
phrases are head-final).
"""

from __future__ import annotations

import copy
import re
import unicodedata
from collections.abc import Callable, Iterable, Mapping

from sortbot.language.base import Pos, Sentence, Token
from sortbot.language.lexicon import Lexicon
from sortbot.language.text import is_han
from sortbot.language.zh.cilin import Cilin
from sortbot.language.zh.dictionary import Segmenter, WordTable
from sortbot.language.zh.numerals import read_quantity
from sortbot.language.zh.wordlists import WordLists

#: Longest text analysed; the rest of a longer input is ignored (no utterance is that long).
MAX_CHARS = 400

_PREFIX_POS: tuple[tuple[str, Pos], ...] = (
    ("eng", "X"), ("ad", "ADV"), ("an", "NOUN"), ("vn", "VERB"), ("mq", "NUM"), ("n", "NOUN"),
    ("f", "NOUN"), ("s", "NOUN"), ("t", "NOUN"), ("j", "NOUN"), ("q", "NOUN"), ("v", "VERB"),
    ("a", "ADJ"), ("b", "ADJ"), ("z", "ADJ"), ("d", "ADV"), ("m", "NUM"), ("r", "PRON"),
    ("p", "ADP"), ("c", "CONJ"), ("u", "PART"), ("y", "PART"), ("h", "PART"), ("k", "PART"),
    ("e", "INTJ"), ("o", "INTJ"), ("w", "PUNCT"),
)  # fmt: skip
_CILIN_CLASS_POS: dict[str, Pos] = {
    "A": "NOUN", "B": "NOUN", "C": "NOUN", "D": "NOUN", "E": "ADJ", "F": "VERB", "G": "VERB",
    "H": "VERB", "I": "VERB", "J": "VERB", "K": "PART", "L": "INTJ",
}  # fmt: skip
#: jieba tags given to our user words by kind (so ``红`` is an adjective, not jieba's noun).
_KIND_TAGS = {"colors": "a", "sizes": "a", "locations": "f", "names": "n", "categories": "n"}


def normalise(text: str) -> str:
    """NFKC (full-width to ASCII), control and format characters to spaces, bounded length.

    >>> normalise("拿２个\\x00苹果？")
    '拿2个 苹果?'
    """
    text = unicodedata.normalize("NFKC", text[: MAX_CHARS * 2])
    out = [" " if unicodedata.category(ch)[0] in "CZ" else ch for ch in text]
    return "".join(out)[:MAX_CHARS].strip()


def universal_pos(word: str, tag: str | None, cilin: Cilin) -> Pos:
    """The universal tag for a jieba tag (``None``: a word jieba's HMM guessed)."""
    if tag:
        if tag == "x":
            return _guess_pos(word, cilin)
        for prefix, pos in _PREFIX_POS:
            if tag.startswith(prefix):
                return pos
        return "X"
    return _guess_pos(word, cilin)


def _guess_pos(word: str, cilin: Cilin) -> Pos:
    if all(unicodedata.category(ch)[0] == "P" for ch in word):
        return "PUNCT"
    if word.isascii() and word.isdigit():
        return "NUM"
    if is_han(word):
        classes = cilin.classes(word)
        return _CILIN_CLASS_POS.get(classes[0], "NOUN") if classes else "NOUN"
    return "X"


#: Cilin's classes of actions (F-J: of the body, the mind, activities, states, relations).
_ACTION_CLASSES = frozenset("FGHIJ")
#: Characters that negate what follows them inside a word jieba keeps whole.
_NEGATING = frozenset("不没别")
#: Between a verb and its complement, what makes the verb's potential form (看不清, 拿得动).
_POTENTIAL = frozenset("不得")
#: "Again" before a verb (再来一个, 又拿了两个).
_AGAIN = frozenset("再又")
#: Tags of our words whose erhua (块儿, 左边儿, 小的儿) is the same word.
_ERHUA_STEM_TAGS = frozenset({"q", "f", "a"})
#: jieba tags for our function words jieba does not know (by ``zh.json`` list).
_LIST_TAGS = {
    "qualifiers": "y", "greetings": "e", "yes": "e", "no": "e", "negators": "d",
    "corrections": "l", "any_choice": "l", "ask_cues": "v", "dest_markers": "p",
    "postpositions": "f", "ba": "p", "demonstratives": "r", "pronouns": "r", "measure_words": "q",
    "degree": "d", "attribute_nouns": "n", "modal_verbs": "v", "all": "d",
    "conjunctions": "c",
}  # fmt: skip


def user_words(lexicon: Lexicon, lists: WordLists) -> tuple[dict[str, str], dict[str, str]]:
    """Words jieba must know: ``(overrides, defaults)``, each word -> jieba tag.

    Overrides replace jieba's tag (``红`` is an adjective, not jieba's noun); defaults only
    tag the words jieba's dictionary lacks.
    """
    defaults: dict[str, str] = dict.fromkeys(lists.all_words(), "x")
    for name, tag in _LIST_TAGS.items():
        for w in getattr(lists, name):
            defaults[w] = tag
    for w in lists.interrogatives:
        defaults[w] = "r"
    for w, meant in lists.regional.items():
        defaults[w] = defaults.get(meant, "x")  # 没得 is cut out as 没有 would be
    for w in lists.regional_alone:
        defaults.setdefault(w, "r")  # 哪块 cut whole, to be 哪里 where no noun follows
    overrides: dict[str, str] = dict.fromkeys(lists.pick_verbs | lists.put_verbs, "v")
    for kind, tag in _KIND_TAGS.items():
        for concept in lexicon.concepts(kind):
            for w in concept.words.get("zh", ()):
                overrides[w.lower()] = tag
    return overrides, defaults


#: jieba's tags of proper names (person, place, other).
_PROPER_NAMES = frozenset({"nr", "nrfg", "nrt", "ns", "nz"})


def pointed_names(table: WordTable, lists: WordLists, ours: Mapping[str, str]) -> frozenset[str]:
    """The proper names of jieba's table that are a demonstrative and the start of a noun
    phrase (a measure word, a colour or a size): 那朵红, 那顶蓝, 那根银, 那小瓶, 那红布 are
    names from the novels its counts come from, and here always "that red (one)" and so on."""
    starts = lists.measure_words | lists.counting_measures
    attributes = {w for w, tag in ours.items() if tag == "a"}
    out = set()
    for dem in (d for d in lists.demonstratives if len(d) == 1):
        for word in table.starting_with(dem):
            rest = word[1:]
            phrase = rest[:1] in starts or any(rest[:k] in attributes for k in (1, 2))
            if phrase and word not in ours and table.tag(word) in _PROPER_NAMES:
                out.add(word)
    return frozenset(out)


class Tagger:
    """Segments and tags text; one per language instance (its jieba state is its own)."""

    def __init__(self, table: WordTable, cilin: Cilin, lexicon: Lexicon, lists: WordLists) -> None:
        self._cilin = cilin
        self._lists = lists
        self._lexicon = lexicon
        overrides, defaults = user_words(lexicon, lists)
        barred = pointed_names(table, lists, overrides)
        self._segmenter = Segmenter(table, {**defaults, **overrides}, overrides, barred=barred)
        self._tags: Mapping[str, str] = {**defaults, **overrides}
        self._overrides: Mapping[str, str] = overrides
        self._function_words = lists.all_words()
        self._whole: Callable[[str, str], bool] | None = None
        self._table = table
        verbs = lists.pick_verbs | lists.put_verbs
        short = sorted((v for v in verbs if 1 <= len(v) <= 2 and is_han(v)), key=len, reverse=True)
        self._doubled = re.compile(
            "|".join(f"(?:{re.escape(v)})一?(?:{re.escape(v)})" for v in short)
        )

    def with_names(self, names: Iterable[str]) -> Tagger:
        """A copy whose segmentation keeps each Chinese name of ``names`` (a scene's objects
        and containers) as one noun, even inside a longer run (粉色毛线球, 羊角包放托盘上).
        A name of one character is no unit (jieba keeps those) but a known word a guess of
        jieba's is split into (熊放绿 -> 熊 放 绿)."""
        han = {n.lower() for n in names if is_han(n)}
        units = sorted(n for n in han if len(n) > 1)
        if not han:
            return self
        out = copy.copy(self)
        if units:
            out._segmenter = self._segmenter.with_units(units, _KIND_TAGS["names"])
        out._tags = {**dict.fromkeys(sorted(han), _KIND_TAGS["names"]), **self._tags}
        return out

    def with_compounds(self, whole: Callable[[str, str], bool]) -> Tagger:
        """A copy that keeps two words jieba cut apart as one noun where ``whole(a, b)`` says
        the two name a thing only together (香叶 包 -> 香叶包, the packet of bay leaves)."""
        out = copy.copy(self)
        out._whole = whole
        return out

    def knows(self, word: str) -> bool:
        """``word`` is one of ours: the lexicon's, a word list's or the scene's."""
        return word.lower() in self._tags

    def guessed(self, word: str) -> bool:
        """``word`` is neither ours nor in jieba's dictionary (a guess of its HMM)."""
        return not self.knows(word) and not self._table.freq(word)

    def verb(self, word: str) -> bool:
        """``word`` is a verb (jieba's tag, or Cilin's actions)."""
        return self._verb(word, self._tags.get(word) or self._table.tag(word))

    def tokens(self, text: str) -> tuple[Token, ...]:
        """All tokens of ``text`` (punctuation included, whitespace dropped)."""
        out: list[Token] = []
        words = self._with_erhua(self._segmenter.cut(normalise(text)))
        words = self._counted_measures(self._and_one_apart(self._measures_apart(words)))
        words = self._regional_across(words)
        words = _asked_whether_apart(words, self._tags)
        words = self._measure_erhua(words)
        for word, tag in self._compounds_joined(self._split_guesses(words)):
            if not word.strip():
                continue
            lemma = word.lower()
            pos = universal_pos(word, self._overrides.get(lemma) or tag, self._cilin)
            if pos == "VERB" and lemma not in self._tags and self._only_a_noun(lemma):
                pos = "NOUN"  # jieba tags 信封 (envelope) a verb
            out.append(Token(word, lemma, pos))
        return tuple(out)

    def _compounds_joined(
        self, words: Iterable[tuple[str, str | None]]
    ) -> list[tuple[str, str | None]]:
        """Two Chinese words that name a thing only together (``with_compounds``), one noun;
        the first must be a noun and no word of ours (那个 包, 大 胡椒, 收到 中间 stay two
        words), the second a noun or a measure word (包, which jieba may tag "to wrap")."""
        out: list[tuple[str, str | None]] = []
        for word, tag in words:
            before, tag_before = out[-1] if out else ("", None)
            if (
                self._whole is not None
                and is_han(before)
                and is_han(word)
                and before not in self._tags
                and _nominal(tag_before, "n")
                and (_nominal(tag, "nq") or word in self._lists.measure_words)
                and self._whole(before, word)
            ):
                out[-1] = (before + word, _KIND_TAGS["names"])
            else:
                out.append((word, tag))
        return out

    def _with_erhua(self, words: list[tuple[str, str | None]]) -> list[tuple[str, str | None]]:
        """A lone 儿 jieba cut off a noun joins it again (桶 儿 -> 桶儿, 放盘 儿 -> 放 盘儿):
        the longest end of the word before it that is a noun with 儿 (the lexicon's, or its
        form without a suffix) takes it; what is left of that word is cut again. Any other
        儿 is the erhua of the word it follows and says nothing of its own (左边 儿, 小的 儿,
        一下 儿, 地方 儿: Beijing 左边儿 is 左边); so is the 儿 of a word jieba keeps whole
        whose stem is one of our measure words, places or attributes (块儿 is the measure
        word 块; 这儿 "here" stays 这儿)."""
        out: list[tuple[str, str | None]] = []
        for word, tag in self._erhua_apart(words):
            stem = word[:-1]
            if word.endswith("儿") and word not in self._tags and self._erhua_stem(stem):
                out.append((stem, self._tags.get(stem)))  # 块儿: jieba's word, our 块
                continue
            if word != "儿" or not out:
                out.append((word, tag))
                continue
            before = out[-1][0]
            for cut in range(len(before)):
                noun, rest = before[cut:] + word, before[:cut]
                if is_han(noun) and self._lexicon.lookup(noun, "zh", "names"):
                    out.pop()
                    out.extend(self._segmenter.cut(rest) if rest else ())
                    out.append((noun, "n"))
                    break
            else:
                if not is_han(before):
                    out.append((word, tag))
        return out

    def _erhua_apart(
        self, words: Iterable[tuple[str, str | None]]
    ) -> Iterable[tuple[str, str | None]]:
        """儿 jieba glued to the word of ours after it is two words (桶 儿里 -> 桶 儿 里)."""
        for word, tag in words:
            rest = word[1:]
            if word[:1] == "儿" and rest and word not in self._tags and rest in self._tags:
                yield "儿", None
                yield rest, self._tags.get(rest)
            else:
                yield word, tag

    def _erhua_stem(self, stem: str) -> bool:
        """``stem`` is a measure word, place word or attribute of ours (块, 左边, 小)."""
        return self._tags.get(stem) in _ERHUA_STEM_TAGS

    def _measures_apart(self, words: list[tuple[str, str | None]]) -> list[tuple[str, str | None]]:
        """A measure word jieba glued to the colour or size after it is two words (拿根红试管:
        根 红; 来条大的): a word it guessed, or one of its words (个大, 个小 "big-sized") right
        after a verb, where the measure word counts one (拿个小烧杯 = 拿一个小烧杯); after a
        noun 个大 stays the size it says (苹果个大的)."""
        out: list[tuple[str, str | None]] = []
        for word, tag in words:
            head, rest = word[:1], word[1:]
            glued = (
                len(word) > 1
                and head in self._lists.measure_words
                and self._overrides.get(rest) == "a"
                and self._tags.get(word) != _KIND_TAGS["names"]  # 面粉 is flour, not 面 粉
            )
            if glued and (word not in self._tags or (bool(out) and self._verb(*out[-1]))):
                out += [(head, self._tags.get(head)), (rest, self._tags.get(rest))]
            else:
                out.append((word, tag))
        return out

    def _and_one_apart(self, words: list[tuple[str, str | None]]) -> list[tuple[str, str | None]]:
        """jieba's 同一(个) "the same" right after a noun is "and" and a count (一个苹果同一个梨:
        an apple and a pear); after a verb it stays "the same" (放进同一个盒子)."""
        out: list[tuple[str, str | None]] = []
        for word, tag in words:
            head, rest = word[:1], word[1:]
            same = tag == "b" and head in self._lists.conjunctions and rest[:1] == "一"
            before = out[-1] if out else None
            noun = before is not None and (self._tags.get(before[0]) or before[1] or "")[:1] == "n"
            if same and noun:
                out += [(head, "c"), (rest, self._tags.get(rest) or "m")]
            else:
                out.append((word, tag))
        return out

    def _regional_across(self, words: list[tuple[str, str | None]]) -> list[tuple[str, str | None]]:
        """A regional word of two characters jieba cut across, its second character glued to
        a measure word after it (Cantonese 几多 "how many": 几|多条 -> 几多 条)."""
        out: list[tuple[str, str | None]] = []
        for word, tag in words:
            before = out[-1][0] if out else ""
            joined = before + word[:1]
            if (
                len(before) == 1
                and len(joined) == 2
                and joined in self._lists.regional
                and word[1:] in self._lists.measure_words
            ):
                out[-1] = (joined, self._tags.get(joined))
                out.append((word[1:], "q"))
            else:
                out.append((word, tag))
        return out

    def _counted_measures(
        self, words: list[tuple[str, str | None]]
    ) -> list[tuple[str, str | None]]:
        """A measure word right after a number is its measure, one word with it as jieba
        makes 两只 (苹果同一只梨: 同 一只 梨, not 只 "only"; 2只熊: 2只 熊; 好多只鸭子); one
        glued to the noun after it is cut off that noun when the whole is no word of ours."""
        lists = self._lists
        out: list[tuple[str, str | None]] = []
        for word, tag in words:
            head, rest = word[:1], word[1:]
            before = out[-1][0] if out else ""
            counted = bool(before) and (
                read_quantity(before, ()) is not None or before in lists.many_or_how_many
            )
            if not counted or head not in lists.measure_words:
                out.append((word, tag))
            elif not rest:
                out[-1] = (before + head, "m")
            elif word not in self._tags and rest in self._tags:
                out[-1] = (before + head, "m")
                out.append((rest, self._tags.get(rest)))
            else:
                out.append((word, tag))
        return out

    def _measure_erhua(self, words: list[tuple[str, str | None]]) -> list[tuple[str, str | None]]:
        """A count with the 儿 of its measure (Beijing 一块儿) counts the noun right after it
        (一块儿巧克力: 一块 巧克力); elsewhere it is the word itself (一块儿搁篮子里: together)."""
        out: list[tuple[str, str | None]] = []
        for k, (word, tag) in enumerate(words):
            stem = word[:-1]
            after = words[k + 1] if k + 1 < len(words) else None
            counted = (
                word.endswith("儿")
                and stem[-1:] in self._lists.measure_words
                and isinstance(read_quantity(stem, self._lists.measure_words), int)
            )
            noun = after is not None and (self._tags.get(after[0]) or after[1] or "")[:1] == "n"
            out.append((stem, "m") if counted and noun else (word, tag))
        return out

    def _verb(self, word: str, tag: str | None) -> bool:
        """jieba tags ``word`` a verb, or Cilin files it among actions (换, 挑: jieba's nz, d)."""
        if (tag or "").startswith("v"):
            return True
        own = self._overrides.get(word.lower())
        return own is None and any(c in _ACTION_CLASSES for c in self._cilin.classes(word))

    def _verb_and_count(self, head: str, rest: str) -> bool:
        """``head`` is a sorting verb of ours (pick, put or do) and ``rest`` a bare count
        (俩, 仨, 两): jieba's dictionary word of the two is no word of ours."""
        lists = self._lists
        verbs = lists.pick_verbs | lists.put_verbs | lists.do_verbs
        return bool(rest) and head in verbs and isinstance(read_quantity(rest, ()), int)

    def _split_guesses(
        self, words: Iterable[tuple[str, str | None]]
    ) -> Iterable[tuple[str, str | None]]:
        """Undo HMM guesses made of words we know (``我要`` -> ``我`` ``要``, ``小绿``)."""
        lists = self._lists
        for word, tag in words:
            head, rest = word[:1], word[1:]
            if head in lists.qualifiers and (rest in lists.pick_verbs or rest in lists.put_verbs):
                yield head, self._tags.get(head)  # 就要, 请拿: a qualifier glued to a verb
                yield rest, self._tags.get(rest)
                continue
            if self._negated_predicate(word, tag):
                # 不太好, 找不到's 不到: a negator and what it denies, not one word (a noun
                # for CC-CEDICT's "not so good"); the negation then governs what follows
                yield head, self._tags.get(head)
                yield from self._segmenter.cut(rest)
                continue
            if self._potential(word, tag):
                yield word, "v"  # 看不清楚, 拿不动: a verb and what it can't reach, no name
                continue
            verb = self._verb_after_again(word)
            if verb:
                # 再来一个, 又拿两个: jieba's idiom is "again" + a sorting verb + a count
                yield head, "d"
                yield verb, "v"
                yield from self._segmenter.cut(word[1 + len(verb) :])
                continue
            if word not in self._tags and self._verb_and_count(head, rest):
                yield head, "v"  # 整俩, 整仨: northern 整 "get" and a count, jieba's one word
                yield rest, "m"
                continue
            if word not in self._tags and self._glued(head, rest):
                yield head, self._tags.get(head)  # 那大, 这辆, 支笔: two words jieba joined
                yield rest, self._tags.get(rest)
                continue
            if (
                head in lists.put_verbs
                and self._tags.get(word) != _KIND_TAGS["names"]
                and self._tags.get(rest) == _KIND_TAGS["names"]
            ):
                yield head, "v"  # 整碗里: northern 整 "put" glued to the scene's bowl
                yield rest, self._tags.get(rest)
                continue
            stem, tail = word[:-1], word[-1:]
            if tail in lists.postpositions and self._lexicon.lookup(stem, "zh", "names"):
                yield stem, self._tags.get(stem) or tag  # 桌上, 台子上, 盒里: a place and its 上
                yield tail, self._tags.get(tail)
                continue
            if len(word) > 2 and tail in lists.qualifiers and stem in self._tags:
                yield stem, self._tags.get(stem) or tag  # 算了吧, 好的呀: a particle glued on
                yield tail, self._tags.get(tail)
                continue
            verbs = lists.pick_verbs | lists.put_verbs
            if tag is None and len(stem) > 1 and is_han(word) and tail in verbs:
                yield stem, tag  # 沙锤放: a noun jieba lacks, guessed together with its verb
                yield tail, self._tags.get(tail)
                continue
            joined = self._conjunction_glued(word) if tag is None else None
            if joined:
                # 蛋挞同 | 月饼, 同梨: jieba's guess of a noun glued to the "and" after or
                # before it (southern 同 is no word of its dictionary's between nouns)
                yield from ((p, self._tags.get(p)) for p in joined)
                continue
            glued = self._regional_glued(word) if tag is None else None
            if glued:
                yield from ((p, self._tags.get(p)) for p in glued)  # 离侬: 离 + Wu 侬 "you"
                continue
            if tag is None and len(word) > 1 and is_han(word) and word not in self._cilin:
                parts = self._cover(word)
                if parts:
                    yield from ((p, self._tags.get(p)) for p in parts)
                    continue
            yield word, tag

    def _regional_glued(self, word: str) -> tuple[str, str] | None:
        """A guessed word of a regional word of one character (侬, 伊, 搭) and a word of jieba's
        dictionary or of ours (离侬 -> 离 侬, 搭右数 -> 搭 右数); None for any other word."""
        if len(word) < 2 or not is_han(word):
            return None
        regional = self._lists.regional
        for one, other in ((word[:1], word[1:]), (word[-1:], word[:-1])):
            if one in regional and (self._table.freq(other) or self.knows(other)):
                return (one, other) if word.startswith(one) else (other, one)
        return None

    def _conjunction_glued(self, word: str) -> tuple[str, str] | None:
        """A guessed word that is a one-character conjunction (a regional one too: Wu 搭 "and")
        and a noun of one character or more (蛋挞同 -> 蛋挞 同, 同梨 -> 同 梨, 搭右数 -> 搭 右数);
        None for any other word."""
        if len(word) < 2 or not is_han(word):
            return None
        lists, function = self._lists, self._function_words
        ands = lists.conjunctions | {
            w for w, meant in lists.regional.items() if len(w) == 1 and meant in lists.conjunctions
        }
        if word[-1] in ands and word[:-1] not in function:
            return word[:-1], word[-1]
        if word[0] in ands and word[1:] not in function:
            return word[0], word[1:]
        return None

    def _negated_predicate(self, word: str, tag: str | None) -> bool:
        """A verb, adverb or adjective jieba keeps whole that starts with a negator (不太好,
        不到, 没用) and is none of our own words (不对, 不要, 没有 keep their meaning)."""
        return (
            len(word) > 1
            and word[0] in _NEGATING
            and word not in self._tags
            and tag is not None
            and tag[0] in "vda"
        )

    def _potential(self, word: str, tag: str | None) -> bool:
        """A word jieba guessed, or keeps as a set phrase, that is a verb, 不 or 得 and a
        complement of its dictionary (看不清楚 "can't see clearly", 拿不动, 看得清): the verb's
        potential form, no noun."""
        if tag not in (None, "l") or len(word) < 3 or not is_han(word) or word in self._cilin:
            return False
        for k in (1, 2):
            head, mid, rest = word[:k], word[k : k + 1], word[k + 1 :]
            known = bool(rest) and (bool(self._table.freq(rest)) or rest in self._tags)
            if mid in _POTENTIAL and known and self._verb(head, self._tags.get(head)):
                return True
        return False

    def _only_a_noun(self, word: str) -> bool:
        """CC-CEDICT gives the word noun senses only (信封 "envelope", no "to ...")."""
        bridge = self._lexicon.bridge
        if bridge is None or len(word) < 2:
            return False
        entry = bridge.entry(word)
        return entry is not None and bool(entry.glosses) and not entry.verb

    def _verb_after_again(self, word: str) -> str | None:
        """The sorting verb right after 再/又 in a word jieba keeps whole (再来一个: 来)."""
        if len(word) < 3 or word[0] not in _AGAIN:
            return None
        lists = self._lists
        verbs = lists.pick_verbs | lists.put_verbs | lists.counted_pick_verbs
        found = [v for v in verbs if word.startswith(v, 1) and len(word) > 1 + len(v)]
        return max(found, key=len) if found else None

    def _glued(self, head: str, rest: str) -> bool:
        """A demonstrative or a measure word glued to a measure word, attribute or name."""
        lists = self._lists
        if not rest:
            return False
        if head in lists.demonstratives:
            return rest in lists.measure_words or self._overrides.get(rest) in ("a", "n")
        return head in lists.measure_words and self._overrides.get(rest) == "n"

    def _cover(self, word: str) -> list[str] | None:
        """Split ``word`` into known words, fewest pieces first; ``None`` if impossible."""
        best: list[list[str] | None] = [None] * (len(word) + 1)
        best[0] = []
        for end in range(1, len(word) + 1):
            for start in range(end):
                prev = best[start]
                piece = word[start:end]
                if prev is None or piece not in self._tags:
                    continue
                if best[end] is None or len(prev) + 1 < len(best[end] or ()):
                    best[end] = [*prev, piece]
        return best[len(word)]

    def undoubled(self, text: str) -> str:
        """A sorting verb said twice is said once (放一放, 放放, 拿一拿, 整理整理 -> 放, 拿, 整理):
        the softened "just put it" of spoken Mandarin, whose 一 counts nothing. A doubled form
        jieba's dictionary has as another kind of word stays (整整 "fully", 装装).

        >>> from sortbot.language.zh.language import ChineseLanguage
        >>> ChineseLanguage()._tagger.undoubled("右边那个呀，放一放。整整两个，帮我收拾收拾")
        '右边那个呀，放。整整两个，帮我收拾'
        """

        def once(m: re.Match[str]) -> str:
            doubled = m.group(0)
            half = len(doubled) // 2
            if len(doubled) % 2:
                return doubled[:half]  # 放一放, 整理一整理
            tag = self._table.tag(doubled) if self._table.freq(doubled) else None
            return doubled[:half] if tag in (None, "v") else doubled

        return self._doubled.sub(once, text) if self._doubled.pattern else text

    def analyse(self, text: str) -> Sentence:
        """Fig. 8: tokens without qualifiers or punctuation, and the central word."""
        text = self.undoubled(normalise(text))
        kept = tuple(
            t
            for t in self.tokens(text)
            if t.pos != "PUNCT" and t.lemma not in self._lists.qualifiers
        )
        return Sentence(normalise(text), kept, central_index(kept, self._lists))


def _nominal(tag: str | None, kinds: str) -> bool:
    """A jieba tag of one of ``kinds`` (n noun, q measure word), or jieba's guess (None)."""
    return tag is None or tag[:1] in kinds


def central_index(tokens: tuple[Token, ...], lists: WordLists) -> int:
    """Interrogative head, else main verb, else head noun, else the first word (-1: none)."""
    if not tokens:
        return -1
    for i, t in enumerate(tokens):
        if t.lemma in lists.interrogatives:
            return i
    verbs = [i for i, t in enumerate(tokens) if t.pos == "VERB"]
    main = [i for i in verbs if tokens[i].lemma not in lists.modal_verbs]
    if main or verbs:
        return (main or verbs)[0]
    nouns = [
        i for i, t in enumerate(tokens) if t.pos == "NOUN" and t.lemma not in lists.measure_words
    ]
    return nouns[-1] if nouns else 0


#: What follows an adverb's 有 in a yes-no question (还有 没有 -> 还 有没有)
_NOT_HAVE = ("没有", "冇", "没")


def _asked_whether_apart(
    words: list[tuple[str, str | None]], tags: Mapping[str, str]
) -> list[tuple[str, str | None]]:
    """jieba's 还有 | 没有 (还有没有罐头？, 仲有冇): the adverb and the question 有没有, as
    有没有罐头？ is, not "still have" and "have not".

    >>> _asked_whether_apart([("还有", "v"), ("没有", "v"), ("罐头", "n")], {})
    [('还', 'd'), ('有没有', 'v'), ('罐头', 'n')]
    """
    out: list[tuple[str, str | None]] = []
    for word, tag in words:
        before = out[-1][0] if out else ""
        if word in _NOT_HAVE and len(before) > 1 and before.endswith("有"):
            out[-1] = (before[:-1], tags.get(before[:-1]) or "d")
            out.append(("有没有", tags.get("有没有") or "v"))
        else:
            out.append((word, tag))
    return out
