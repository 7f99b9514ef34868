"""Cilin word similarity: ranges, siblings above unrelated words, parsing the file format."""

from __future__ import annotations

import pytest

from sortbot.language.base import Token
from sortbot.language.errors import LanguageError
from sortbot.language.zh import ChineseLanguage
from sortbot.language.zh.cilin import parse_cilin


def tok(w: str) -> Token:
    return Token(w, w, "NOUN")


def sim(zh: ChineseLanguage, a: str, b: str) -> float:
    return zh.word_similarity(tok(a), tok(b))


def test_identical_and_synonyms(zh: ChineseLanguage) -> None:
    assert sim(zh, "苹果", "苹果") == 1.0
    assert sim(zh, "桌子", "台子") == 1.0  # same '=' group
    assert sim(zh, "左边", "左侧") == 1.0
    assert sim(zh, "篮子", "筐") == 1.0  # lexicon synonyms (both "basket")


def test_siblings_above_unrelated(zh: ChineseLanguage) -> None:
    assert sim(zh, "苹果", "香蕉") > sim(zh, "苹果", "篮子")
    assert sim(zh, "苹果", "梨") > sim(zh, "苹果", "拿")
    assert sim(zh, "篓子", "篮子") > sim(zh, "篓子", "苹果")
    assert sim(zh, "拿", "抓") > sim(zh, "拿", "天气")


def test_unknown_words(zh: ChineseLanguage) -> None:
    assert sim(zh, "asdf", "苹果") == 0.0
    assert sim(zh, "qwer", "qwer") == 1.0


def test_oov_compound_through_its_head(zh: ChineseLanguage) -> None:
    """青苹果 is not in Cilin: it is scored through 苹果, slightly discounted."""
    s = sim(zh, "青苹果", "苹果")
    assert 0.8 <= s < 1.0
    assert sim(zh, "青苹果", "香蕉") > sim(zh, "青苹果", "篮子")


def test_range_and_symmetry(zh: ChineseLanguage) -> None:
    words = ["苹果", "香蕉", "篮子", "拿", "放", "红色", "大", "左边", "青苹果", "xyz", "的"]
    for a in words:
        for b in words:
            s = sim(zh, a, b)
            assert 0.0 <= s <= 1.0
            assert s == sim(zh, b, a)


def test_deeper_prefix_is_more_similar() -> None:
    cl = parse_cilin(
        [
            "Aa01A01= 甲",
            "Ba01A01= 乙 乙二",
            "Ba01A02= 丙",
            "Ba01B01= 丁",
            "Ba02A01= 戊",
            "Bb01A01= 己",
            "Ba01A03# 庚 辛",
        ]
    )
    order = [
        cl.similarity("乙", "乙二"),  # synonyms
        cl.similarity("乙", "丙"),  # level 5 siblings
        cl.similarity("乙", "丁"),  # level 4
        cl.similarity("乙", "戊"),  # level 3
        cl.similarity("乙", "己"),  # level 2
        cl.similarity("乙", "甲"),  # level 1
    ]
    assert order == sorted(order, reverse=True)
    assert order[0] == 1.0 and order[-1] == 0.1
    assert 0.9 <= cl.similarity("庚", "辛") < 1.0  # related ('#'), not synonyms


def test_malformed_line() -> None:
    with pytest.raises(LanguageError, match="not a Cilin entry"):
        parse_cilin(["Ba01A01 乙"])
