"""Property tests: whatever the text, analysis and parsing return valid values and never raise."""

from __future__ import annotations

from typing import get_args

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests.language.zh.conftest import APPLES, FRUIT

from sortbot.language.base import Interrogative, Location, Parse, Pos, Sentence
from sortbot.language.zh import ChineseLanguage

_WORDS = [
    "拿", "放到", "苹果", "青", "小", "大", "红", "右边", "左边", "的", "篮子", "里", "两个", "三",
    "个", "都", "不是", "是", "不对", "吗", "？", "，", "几个", "什么", "哪里", "把", "请", "吧",
    "随便", "猕猴桃", "平台", "上", "我说的是", "换成", "那个", "它们", "给我", "😀", "\x00", "a",
]  # fmt: skip
_SLOTS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _valid(p: Parse, text: str) -> None:
    assert isinstance(p, Parse)
    assert isinstance(p.sentence, Sentence)
    assert -1 <= p.sentence.central < max(len(p.sentence.tokens), 1)
    assert all(t.pos in get_args(Pos) for t in p.sentence.tokens)
    assert p.interrogative is None or p.interrogative in get_args(Interrogative)
    assert p.qty is None or p.qty == "all" or (isinstance(p.qty, int) and p.qty > 0)
    for m in (p.obj, p.dest, p.ask_location):
        if m is None:
            continue
        assert m.location is None or m.location in get_args(Location)
        assert m.size in (None, "big", "small")
        assert m.names <= APPLES.names | FRUIT.names | {"platform"}
    assert len(p.unknown) <= 8


@_SLOTS
@given(st.text(max_size=60))
def test_any_text(zh: ChineseLanguage, text: str) -> None:
    _valid(zh.parse(text, APPLES), text)
    zh.analyse(text)


@_SLOTS
@given(st.lists(st.sampled_from(_WORDS), max_size=14).map("".join))
def test_word_salad(zh: ChineseLanguage, text: str) -> None:
    _valid(zh.parse(text, FRUIT), text)


@_SLOTS
@given(st.text(alphabet=st.characters(codec="utf-8"), min_size=1, max_size=40))
def test_similarity_bounds(zh: ChineseLanguage, text: str) -> None:
    a = zh.analyse(text)
    b = zh.analyse("拿两个小青苹果")
    s = zh.sentence_similarity(a, b)
    assert 0.0 <= s <= 1.0
    if a.tokens:
        assert zh.sentence_similarity(a, a) == 1.0


def test_hostile_inputs(zh: ChineseLanguage) -> None:
    hostile = [
        "",
        " ",
        "？？？！！！。。。",
        "\x00\x01\x02\x7f\u200b\ufeff",
        "😀😀😀🍎🍎",
        "拿" * 5000,
        "苹果" * 3000,
        "".join(chr(c) for c in range(0x4E00, 0x4E00 + 3000)),
        "DROP TABLE apples; -- 拿两个",
        "\ud800 lone surrogate 苹果",
        "拿两个apple放到right的basket里",
        "１２３个苹果",
        "一百万个苹果",
        "\n\n拿\t两个\r\n苹果",
    ]
    for text in hostile:
        p = zh.parse(text, APPLES)
        _valid(p, text)
        zh.analyse(text)
