"""Cilin word similarity: ranges, siblings above unrelated words, parsing the file format."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from sortbot.datafile import cache_files
from sortbot.language.base import Token
from sortbot.language.errors import LanguageError
from sortbot.language.zh import ChineseLanguage
from sortbot.language.zh.cilin import INDEX_FILE, load_cilin, parse_cilin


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


_LINES = ["Ba01A01= 乙 乙二", "Ba01A02= 丙 乙", "Bb01A01@ 己", "Aa01A01# 甲 庚"]


def test_the_cache_reads_back_what_parsing_gives(tmp_path: Path) -> None:
    src = tmp_path / "cilin_ex.txt"
    src.write_text("\n".join(_LINES), encoding="utf-8")
    parsed = parse_cilin(_LINES)
    built = load_cilin.__wrapped__(src, tmp_path)
    assert len(cache_files(tmp_path / INDEX_FILE)) == 1
    cached = load_cilin.__wrapped__(src, tmp_path)
    assert not isinstance(cached.codes, dict)  # read from the cache file, not parsed
    for words in (("乙", "乙二"), ("乙", "丙"), ("乙", "己"), ("甲", "庚"), ("乙", "无")):
        assert cached.similarity(*words) == built.similarity(*words) == parsed.similarity(*words)
    assert cached.senses("乙") == ("Ba01A01=", "Ba01A02=") and cached.senses("无") == ()
    assert "己" in cached and "无" not in cached and cached.classes("甲") == ("A",)


def test_an_edited_file_is_parsed_again(tmp_path: Path) -> None:
    src = tmp_path / "cilin_ex.txt"
    src.write_text("\n".join(_LINES), encoding="utf-8")
    assert "丁" not in load_cilin.__wrapped__(src, tmp_path)
    src.write_text("\n".join([*_LINES, "Ba01A03= 丁"]), encoding="utf-8")
    os.utime(src, ns=(1, 1))  # a different mtime even on a coarse clock
    assert "丁" in load_cilin.__wrapped__(src, tmp_path)


def test_a_damaged_cache_is_rebuilt(tmp_path: Path) -> None:
    src = tmp_path / "cilin_ex.txt"
    src.write_text("\n".join(_LINES), encoding="utf-8")
    load_cilin.__wrapped__(src, tmp_path)
    (index,) = cache_files(tmp_path / INDEX_FILE)
    index.write_bytes(index.read_bytes()[:-3])
    assert load_cilin.__wrapped__(src, tmp_path).senses("乙二") == ("Ba01A01=",)


def test_a_missing_file_is_named(tmp_path: Path) -> None:
    with pytest.raises(LanguageError, match=r"cilin_ex\.txt: Cilin file is missing"):
        load_cilin.__wrapped__(tmp_path / "cilin_ex.txt", tmp_path)
