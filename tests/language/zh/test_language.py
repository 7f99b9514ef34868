"""The ChineseLanguage object: the Language protocol and independent sessions (its speed is measured
in bench/reasoning_latency.py)."""

from __future__ import annotations

from tests.language.zh.conftest import APPLES, vocab

from sortbot.language.base import Language, Vocabulary
from sortbot.language.lexicon import Lexicon
from sortbot.language.zh import ChineseLanguage


def test_is_a_language(zh: ChineseLanguage) -> None:
    lang: Language = zh
    assert lang.code == "zh"


def test_sessions_do_not_interfere() -> None:
    """A lexicon that knows 篓子 as a box in one session changes nothing in another."""
    raw = {"names": {"box": {"en": ["box"], "zh": ["箱子", "篓子"]}}}
    odd = ChineseLanguage(Lexicon(raw))
    normal = ChineseLanguage()
    v = vocab("apple basket box", "basket box")
    assert odd.parse("放到篓子里", v).dest.name == "box"
    assert normal.parse("放到篓子里", v).dest.name == "basket"
    assert odd.parse("放到篓子里", v).dest.name == "box"


def test_chinese_valued_map_names(zh: ChineseLanguage) -> None:
    """A map noun the lexicon lacks (a Chinese-valued map) is still found by its word."""
    v = Vocabulary(frozenset({"菠萝", "basket"}), frozenset({"basket"}))
    p = zh.parse("拿两个菠萝", v)
    assert p.obj.name == "菠萝" and p.qty == 2


def test_unknown_and_off_topic(zh: ChineseLanguage) -> None:
    p = zh.parse("今天天气怎么样", APPLES)
    assert not p.sort_cue and p.interrogative is None and p.obj.empty and p.dest.empty
    assert p.qty is None and p.affirm is None
    p = zh.parse("我想跳舞", APPLES)
    assert "跳舞" in p.unknown and p.obj.empty


def test_kiwi_is_never_an_apple(zh: ChineseLanguage) -> None:
    for word in ("猕猴桃", "山楂", "香蕉", "芒果"):
        p = zh.parse(f"拿一个{word}", APPLES)
        assert p.obj.name is None and p.obj.names == frozenset()
        assert p.obj.unknown_name == word


def test_measure_word_is_not_a_name(zh: ChineseLanguage) -> None:
    p = zh.parse("拿三 个", APPLES)
    assert p.obj.name is None and p.qty == 3
