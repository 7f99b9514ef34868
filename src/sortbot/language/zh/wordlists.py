"""The Chinese function-word lists (``sortbot/data/lexicon/zh.json``), validated into frozen sets."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from functools import cache
from pathlib import Path
from typing import Any

from sortbot.datafile import read_json_object
from sortbot.language.base import Interrogative
from sortbot.language.errors import LanguageError

_QUESTION_KINDS: tuple[Interrogative, ...] = ("what", "how_many", "where")


@dataclass(frozen=True)
class WordLists:
    """Every list of ``zh.json``; see the file for what each one means."""

    qualifiers: frozenset[str]
    greetings: frozenset[str]
    yes: frozenset[str]
    yes_lead: frozenset[str]
    no: frozenset[str]
    no_lead: frozenset[str]
    negators: frozenset[str]
    reassert: frozenset[str]
    corrections: frozenset[str]
    any_choice: frozenset[str]
    all: frozenset[str]
    all_weak: frozenset[str]
    interrogatives: Mapping[str, Interrogative]  # word -> kind
    question_particles: frozenset[str]
    #: southwestern 好多 "how many" in a question (有好多个苹果？), standard "many" elsewhere
    many_or_how_many: frozenset[str]
    existence_verbs: frozenset[str]
    #: 哪有 / 哪来的: "where is there …?" said to mean there is none (两个哪有中间)
    no_such: frozenset[str]
    ask_cues: frozenset[str]
    #: 又问, 还问: the robot asking again, the speaker's complaint (咋又问哩？), no question
    asked_again: frozenset[str]
    #: 也, 都 between a question word and a negator: "any at all" (什么也别问), no question
    wh_universal: frozenset[str]
    #: ask cues that are also the polite opener of a request (请问…可以帮我拿…吗)
    polite_asks: frozenset[str]
    #: 不知道, 不清楚 before what the clause asks: "I wonder", the frame of a question, no no
    wondering: frozenset[str]
    #: said after a 'put it where' the speaker leaves for later (搁哪儿回头再说): no question
    deferrals: frozenset[str]
    pick_verbs: frozenset[str]
    counted_pick_verbs: frozenset[str]  # 来: a sorting verb before a count (来几个, 来两个)
    put_verbs: frozenset[str]
    pick_senses: frozenset[str]
    put_senses: frozenset[str]
    dest_markers: frozenset[str]
    postpositions: frozenset[str]
    ba: frozenset[str]
    demonstratives: frozenset[str]
    pronouns: frozenset[str]
    measure_words: frozenset[str]
    #: measure words of pairs (一双, 那对): two things that come singly, or one pair
    pair_measures: frozenset[str]
    collective_measures: frozenset[str]  # 种, 堆: a kind or a group, not one object
    tidy_verbs: frozenset[str]  # 收拾, 整理: putting away every one of the things named
    noun_measures: frozenset[str]  # 盒, 罐: a container's noun, a measure after 那 / a numeral
    #: the measure words of single things a reply may count with (根, 把; not 双, 串, 瓶)
    counting_measures: frozenset[str]
    degree: frozenset[str]
    location_prefixes: frozenset[str]
    attribute_nouns: frozenset[str]
    stopwords: frozenset[str]
    #: said right after a sorting verb, a verdict on what was done (拿错了, 放对了), no request
    misdone: frozenset[str]
    well_done: frozenset[str]
    part_right: frozenset[str]  # 盒子没错: the part named is right, nothing new about it
    right_instead: frozenset[str]  # 放进碗里才对: before part_right, the right one instead
    judged_verbs: frozenset[str]  # 搞错了, 讲错了: verbs of doing or saying a verdict follows
    #: 整, 弄: placing verbs of any doing, placing only where a container or a place follows
    do_verbs: frozenset[str]
    #: 留, 留下: said with a count, that many of the things named stay (留2个: all but two)
    keep_counted: frozenset[str]
    conjunctions: frozenset[str]  # 和, 跟, southern 同: "and" between two noun phrases
    modal_verbs: frozenset[str]
    #: said before 在 in a clause, they make it the destination (红杯子应该在托盘里)
    outcome_words: frozenset[str]
    first_person: frozenset[str]
    #: nouns a speaker says of themselves (人老了 "I'm old now"): the speaker as a subject
    self_words: frozenset[str]
    #: verbs of letting before the speaker (让我想想, 等我看一下): the speaker's own doing
    let_verbs: frozenset[str]
    #: said by the speaker of their own ways (我习惯这样放, 我一般放那里): no request
    habits: frozenset[str]
    second_person: frozenset[str]
    third_person: frozenset[str]
    #: people whose doing a story clause tells (他, 她, 孙仔), beside Cilin's
    story_people: frozenset[str]
    #: before a verb, what was done (Hainan 有拿, 又拿回来): a story, no request
    story_past: frozenset[str]
    #: one's own doing (红的我要自己用): a story, no request
    story_own: frozenset[str]
    #: the speaker's mind (我都不懂放哪里了, 我记得碗是红的): a story clause, no request
    story_minded: frozenset[str]
    #: words that keep a story clause in the request (除了, 还是, 留): they change the meaning
    story_kept: frozenset[str]
    #: regional words (啥子, 没得) and words of the online register (木有, 肿么) -> the
    #: standard word each stands for (什么, 没有, 怎么)
    regional: Mapping[str, str]
    #: regional words that stand for a standard one right after a scene noun (头: 里头)
    regional_after_noun: Mapping[str, str]
    #: regional words that stand for a standard one where they open a noun phrase, at the
    #: start of a clause or after 把 (啲: 全部, "the" of a plural, all of them)
    regional_opening: Mapping[str, str]
    #: regional words that stand for a standard one right after a count (一件咩: 一件吗,
    #: "only one?", where 咩 elsewhere asks what)
    regional_after_count: Mapping[str, str]
    #: regional words that stand for a standard one where no noun follows them (Wu 个 after
    #: an attribute: 黑色个 "the black one", 那个; before a noun it is 的: 黑色个粉饼)
    regional_alone: Mapping[str, str]
    #: regional characters that stand for a standard word between a modifier (a colour, size
    #: or place, or a postposition after a noun) and the noun phrase after it (Wu 个 for 的:
    #: 红个吸管, 台子上个信, 黑个那只), glued to either or not
    regional_particle: Mapping[str, str]
    #: words that stand for a standard one right before a pointing word and its measure word
    #: that end the phrase (当中那根: 中间, "the middle one"; 苹果当中红的那个 "among")
    regional_pointed: Mapping[str, str]
    #: regional words that stand for a standard one right before a size, place or colour
    #: (Minnan 卡: 较, 卡大的 "the bigger one"; 卡车 stays a truck)
    regional_comparative: Mapping[str, str]
    #: regional words that stand for a standard one where a thing, not a person, follows
    #: (Wu 拨: 把, 拨伊放进去; 拨我 stays 给我)
    regional_disposal: Mapping[str, str]
    #: regional words that stand for a standard one glued after a verb (Wu 脱: 收脱 收掉)
    regional_after_verb: Mapping[str, str]
    #: regional words that stand for a standard one where they open a clause after another
    #: one and a verb, 把 or an adverb follows (Singapore 酱: 这样 "so, then"; 果酱 elsewhere)
    regional_then: Mapping[str, str]
    #: online-register characters that stand for a standard word right after a colour, size
    #: or place, glued to it or not (滴 for 的: 大滴白酸奶, 绿滴, 右边滴那个)
    after_attribute: Mapping[str, str]
    #: regional words that stand for a standard one as what a verb of having or being asks
    #: for (north-western 撒 after 有, 是 or 装的: 什么; Sichuan 撒 elsewhere is 嘛)
    regional_asked: Mapping[str, str]
    #: the verbs after which ``regional_asked`` words are asked for (有, 是, 装)
    regional_asked_after: tuple[str, ...]
    #: the verbs after which they are asked for only before a question mark (要嘛？)
    regional_asked_in_question: tuple[str, ...]
    #: the Chinese verb an English sorting verb inside a Chinese sentence is read as (move 到左边)
    english_sort_verb: str
    name_threshold: float
    name_margin: float
    sense_threshold: float

    def all_words(self) -> frozenset[str]:
        """Every word of every list (they become jieba user words)."""
        out: set[str] = set(self.interrogatives)
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, frozenset) and f.name not in _NOT_WORDS:
                out |= value
        return frozenset(out)


#: Lists that are no words of the user's (senses), only the robot's (counting_measures), or
#: read within the words jieba makes (judged_verbs, misdone, well_done: 放错, 拿 | 错了;
#: wondering: 不 | 知道, whose 不 alone is still a no).
_NOT_WORDS = frozenset(
    {"pick_senses", "put_senses", "counting_measures", "judged_verbs", "misdone", "well_done",
     "wondering", "story_kept", "story_minded", "right_instead"}
)  # fmt: skip


def _words(raw: Mapping[str, Any], key: str, source: str, lower: bool = True) -> frozenset[str]:
    value = raw.get(key, [])
    if not isinstance(value, list) or not all(isinstance(w, str) and w.strip() for w in value):
        raise LanguageError(f"{source}: '{key}' must be a list of words")
    return frozenset(w.strip().lower() if lower else w.strip() for w in value)


def _table(raw: Mapping[str, Any], key: str, source: str) -> Mapping[str, Any]:
    value = raw.get(key, {})
    if not isinstance(value, Mapping):
        raise LanguageError(f"{source}: '{key}' must be an object")
    return value


def _mapping(raw: Mapping[str, Any], key: str, source: str) -> dict[str, str]:
    value = _table(raw, key, source)
    out = {}
    for word, meant in value.items():
        if not (isinstance(meant, str) and meant.strip() and word.strip()):
            raise LanguageError(f"{source}: '{key}' must map words to words")
        out[word.strip().lower()] = meant.strip().lower()
    return out


def parse_wordlists(raw: Mapping[str, Any], source: str = "<zh.json>") -> WordLists:
    """Validate the decoded ``zh.json``."""
    simple = {
        f.name: _words(raw, f.name, source)
        for f in fields(WordLists)
        if f.type == "frozenset[str]"
        and f.name not in ("pick_verbs", "put_verbs")
        and not f.name.endswith("_senses")
    }
    questions = _table(raw, "interrogatives", source)
    interrogatives: dict[str, Interrogative] = {}
    for kind in _QUESTION_KINDS:
        for w in _words(questions, kind, f"{source}: interrogatives"):
            interrogatives.setdefault(w, kind)
    verbs = _table(raw, "sort_verbs", source)
    senses = _table(raw, "sort_senses", source)
    regional = _table(raw, "regional", source)
    online = _table(raw, "online", source)
    thresholds = _table(raw, "thresholds", source)
    numbers: dict[str, float] = {}
    for key, default in (("name", 0.85), ("name_margin", 0.05), ("sort_sense", 0.99)):
        value = thresholds.get(key, default)
        if not isinstance(value, int | float) or not 0.0 <= value <= 1.0:
            raise LanguageError(f"{source}: thresholds.{key} must be a number in [0, 1]")
        numbers[key] = float(value)
    return WordLists(
        **simple,
        interrogatives=interrogatives,
        pick_verbs=_words(verbs, "pick", f"{source}: sort_verbs"),
        put_verbs=_words(verbs, "put", f"{source}: sort_verbs"),
        pick_senses=_words(senses, "pick", f"{source}: sort_senses", lower=False),
        put_senses=_words(senses, "put", f"{source}: sort_senses", lower=False),
        name_threshold=numbers["name"],
        name_margin=numbers["name_margin"],
        sense_threshold=numbers["sort_sense"],
        regional={
            **_mapping(regional, "words", f"{source}: regional"),
            **_mapping(online, "words", f"{source}: online"),
        },
        regional_after_noun=_mapping(regional, "after_noun", f"{source}: regional"),
        regional_opening=_mapping(regional, "opening", f"{source}: regional"),
        regional_after_count=_mapping(regional, "after_count", f"{source}: regional"),
        regional_alone=_mapping(regional, "alone", f"{source}: regional"),
        regional_particle=_single_characters(regional, "particle", f"{source}: regional"),
        regional_pointed=_mapping(regional, "pointed", f"{source}: regional"),
        regional_comparative=_mapping(regional, "comparative", f"{source}: regional"),
        regional_disposal=_mapping(regional, "disposal", f"{source}: regional"),
        regional_after_verb=_mapping(regional, "after_verb", f"{source}: regional"),
        regional_then=_mapping(regional, "then", f"{source}: regional"),
        after_attribute=_single_characters(online, "after_attribute", f"{source}: online"),
        regional_asked=_mapping(regional, "asked", f"{source}: regional"),
        regional_asked_after=tuple(sorted(_words(regional, "asked_after", f"{source}: regional"))),
        regional_asked_in_question=tuple(
            sorted(_words(regional, "asked_in_question", f"{source}: regional"))
        ),
        english_sort_verb=_word(_table(raw, "code_switch", source), "sort_verb", source),
    )


def _word(raw: Mapping[str, Any], key: str, source: str) -> str:
    value = raw.get(key)
    if not (isinstance(value, str) and value.strip()):
        raise LanguageError(f"{source}: '{key}' must be a word")
    return value.strip()


def _single_characters(raw: Mapping[str, Any], key: str, source: str) -> dict[str, str]:
    found = _mapping(raw, key, source)
    if any(len(w) != 1 for w in found):
        raise LanguageError(f"{source}: '{key}' maps single characters to words")
    return found


@cache
def load_wordlists(path: Path) -> WordLists:
    """Load ``zh.json`` (once per process: the result is immutable)."""
    raw = read_json_object(path, "Chinese word list", LanguageError)
    return parse_wordlists(raw, source=str(path))
