"""CC-CEDICT's index (``language/cedict.py``) and the bridge over it (``language/bridge.py``):
parsing on lines of our own, the cache round trip, and the bridge on the real dictionary."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sortbot.datafile import cache_files
from sortbot.language.bridge import Bridge, forms
from sortbot.language.cedict import (
    INDEX_FILE,
    _dump,
    _load,
    build_index,
    gloss_phrases,
    load_cedict,
    parse_entries,
)
from sortbot.language.errors import LanguageError
from sortbot.language.table import Table

_LINES = [
    "# a comment",
    "刀 刀 [Dao1] /surname Dao/",
    "刀 刀 [dao1] /knife/blade/CL:把[ba3]/",
    "鈕扣 纽扣 [niu3 kou4] /button/",
    "扣 扣 [kou4] /to fasten/to button/button/buckle/",
    "鈕 钮 [niu3] /old variant of 鈕扣|纽扣[niu3 kou4]/",
    "線軸 线轴 [xian4 zhou2] /thread spool/",
    "土豆 土豆 [tu3 dou4] /potato (CL:個|个[ge4])/(Tw) peanut (CL:顆|颗[ke1])/",
    "鉛筆 铅笔 [qian1 bi3] /(lead) pencil/CL:支[zhi1],枝[zhi1],桿|杆[gan3]/",
]


def test_gloss_phrases_keep_nouns_only() -> None:
    assert gloss_phrases("(lead) pencil") == ("pencil",)
    assert gloss_phrases("scoop; ladle") == ("scoop", "ladle")
    assert gloss_phrases("to fasten") == ()
    assert gloss_phrases("(Tw) peanut") == ()
    assert gloss_phrases("a small round flat cake made of rice flour") == ()


def test_parse_entries() -> None:
    entries = parse_entries(_LINES)
    assert entries["刀"].glosses == ("knife", "blade")  # the surname entry is left out
    assert entries["刀"].classifiers == ("把",)
    assert entries["铅笔"].classifiers == ("支", "枝", "杆")
    assert entries["土豆"].glosses == ("potato",) and entries["土豆"].classifiers == ("个", "颗")
    assert entries["钮"].glosses == ("button",) and entries["钮"].variant
    assert entries["扣"].positions == (2, 3)  # "button" is its third gloss, after two verbs


def test_no_entries_is_an_error() -> None:
    with pytest.raises(LanguageError, match="no CC-CEDICT entries"):
        parse_entries(["# only a comment", "not an entry"])


def test_ranking_main_sense_first_then_heads() -> None:
    freq = {"扣": 1000, "纽扣": 10}
    index = build_index(parse_entries(_LINES), lambda w: freq.get(w, 0))
    # 纽扣's main sense is a button; 扣 is first a verb; the variant 钮 is never proposed
    assert index.words_for("button") == ("纽扣", "扣")
    assert index.words_for("spool") == ("线轴~thread spool",)
    assert index.words_for("thread spool") == ("线轴",)
    assert index.words_for("nothing") == ()


def test_cache_round_trip_and_stale_key() -> None:
    index = build_index(parse_entries(_LINES), lambda w: 0)
    data = _dump(index, "k1")
    again = _load(data, "k1")
    assert again is not None and again.entry("线轴") == index.entry("线轴")
    assert _load(data, "k2") is None
    assert _load(data[:-3], "k1") is None
    assert _load(b"garbage", "k1") is None


_TEXT = st.characters(exclude_categories=["Cs"])  # what UTF-8 can encode


@given(
    st.dictionaries(
        st.text(_TEXT, min_size=1, max_size=6), st.text(_TEXT, max_size=8), max_size=30
    ),
    st.text(_TEXT, min_size=1, max_size=6),
)
def test_table_is_a_mapping(rows: dict[str, str], other: str) -> None:
    table = Table.of(rows)
    assert len(table) == len(rows)
    for k, v in rows.items():
        assert table.get(k) == v
    assert table.get(other) == rows.get(other)


@pytest.mark.slow  # parses the 122k entries (~10 s)
def test_cedict_builds_into_the_cache_and_loads_again(tmp_path: Path) -> None:
    first = load_cedict.__wrapped__(tmp_path)
    assert len(cache_files(tmp_path / INDEX_FILE)) == 1
    second = load_cedict.__wrapped__(tmp_path)
    assert second.entry("扣子") == first.entry("扣子")


# -- the bridge on the real dictionary -------------------------------------------------------
@pytest.fixture(scope="module")
def bridge() -> Bridge:
    return Bridge()


def test_forms() -> None:
    assert forms("sweet_potato") == {"sweet potato", "sweetpotato"}
    assert forms("Envelopes") >= {"envelopes", "envelope"}


@pytest.mark.parametrize(
    ("word", "names", "found"),
    [
        ("信封", ["envelope", "box"], ("envelope",)),
        ("信封", ["envelopes", "box"], ("envelopes",)),  # a map may name them in the plural
        ("回形针", ["clip", "box"], ("clip",)),  # "paper clip" is a clip (WordNet)
        ("线轴", ["spool"], ("spool",)),  # "thread spool": WordNet lacks it, the head stands
        ("红薯", ["potato"], ()),  # "sweet potato" is no potato
        ("红薯", ["sweet_potato", "potato"], ("sweet_potato",)),
        ("盘子", ["plate", "tray", "cup"], ("tray", "plate")),  # either, in CEDICT's order
        ("镜子", ["苹果"], ()),  # Chinese names are not the bridge's to match
        ("桶", ["can"], ("can",)),  # a gloss, though not the main one (the lexicon decides)
    ],
)
def test_chinese_word_to_english_names(
    bridge: Bridge, word: str, names: list[str], found: tuple[str, ...]
) -> None:
    assert bridge.english_names(word, names) == found


def test_english_word_to_chinese_names(bridge: Bridge) -> None:
    assert bridge.chinese_names("acorn", ["橡子", "盒子"]) == ("橡子",)
    assert bridge.chinese_names("spool", ["线轴", "盒子"]) == ("线轴",)
    assert bridge.chinese_names("potato", ["红薯"]) == ()


def test_names_of_the_main_sense_only(bridge: Bridge) -> None:
    assert bridge.english_names("勺子", ["scoop", "box"], senses=1) == ("scoop",)
    assert bridge.english_names("桶", ["can", "box"], senses=1) == ()  # "bucket; can; barrel"
    assert bridge.english_kinds("铲子", ["scoop", "bone"]) == ("scoop",)  # a shovel
    assert bridge.english_kinds("铲子", ["scoop", "bone"], senses=1) == ("scoop",)


def test_words_for_replies(bridge: Bridge) -> None:
    assert bridge.chinese_word("button") == "扣子"
    assert bridge.chinese_word("spool") == "线轴"  # its main sense, over 轴's third
    assert bridge.chinese_word("thimble") == "顶针"
    assert bridge.chinese_word("xyzzy") is None
    assert bridge.english_word("橡子") == "acorn"


# -- measure words ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def counting() -> frozenset[str]:
    from sortbot import data_dir
    from sortbot.language.zh.wordlists import load_wordlists

    return load_wordlists(data_dir() / "lexicon" / "zh.json").counting_measures


@pytest.mark.parametrize(
    ("noun", "measure"),
    [
        ("苹果", None),  # CEDICT lists 个 first: 个
        ("香蕉", "根"),  # 枝,根,个,把: 枝 is rarely any noun's first, 把 also counts bunches
        ("剪刀", "把"),  # its first: a bunch-counter taken where the noun gives it first
        ("筷子", "根"),  # 对,根,把,双: one chopstick, not a pair
        ("手套", "只"),  # 双,只: one glove
        ("眼镜", "副"),  # its only classifier counts a pair: one thing
        ("铅笔", "支"),
        ("信封", None),
        ("扣子", None),  # no classifier in CEDICT
    ],
)
def test_classifier(bridge: Bridge, counting: frozenset[str], noun: str, measure: str) -> None:
    assert bridge.classifier(noun, counting) == measure
