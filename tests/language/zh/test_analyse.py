"""Segmentation, POS, qualifier removal and the central word (Fig. 8)."""

from __future__ import annotations

import pytest

from sortbot.language.zh import ChineseLanguage


def words(zh: ChineseLanguage, text: str) -> list[str]:
    return [t.text for t in zh.analyse(text).tokens]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("右边的篮子", ["右边", "的", "篮子"]),
        ("拿两个小青苹果", ["拿", "两个", "小", "青苹果"]),
        ("我要小的青苹果", ["我", "要", "小的", "青苹果"]),
        ("小绿苹果", ["小", "绿", "苹果"]),
        # a place glued to its postposition is the place and the postposition (桌上那个:
        # "the one on the table", like 桌子上那个); a word that only ends so stays whole
        ("桌上的橘子", ["桌", "上", "的", "橘子"]),
        ("台子上绿色的", ["台子", "上", "绿色", "的"]),
        ("马上放进盒子", ["放进", "盒子"]),  # 马上 is a qualifier, no 马 on a table
    ],
)
def test_segmentation(zh: ChineseLanguage, text: str, expected: list[str]) -> None:
    assert words(zh, text) == expected


def test_qualifiers_and_punctuation_are_removed(zh: ChineseLanguage) -> None:
    got = words(zh, "请帮我拿一下那个红苹果吧，谢谢！")
    for q in ("请", "帮我", "一下", "那个", "吧", "谢谢", ",", "!"):
        assert q not in got
    assert "拿" in got and "苹果" in got


def test_pos_tags(zh: ChineseLanguage) -> None:
    pos = {t.text: t.pos for t in zh.analyse("把它们放到右边的篮子里").tokens}
    assert pos["放到"] == "VERB"
    assert pos["篮子"] == "NOUN"
    assert pos["它们"] == "PRON"
    assert pos["把"] == "ADP"
    assert {t.text: t.pos for t in zh.analyse("两个红苹果").tokens}["红"] == "ADJ"


@pytest.mark.parametrize(
    ("text", "central"),
    [
        ("平台上有几个小青苹果？", "几个"),  # a question: its interrogative
        ("生产线上是什么？", "什么"),
        ("我想拿两个苹果", "拿"),  # a command: the main verb, not the modal
        ("把它们放到右边的篮子里", "放到"),
        ("右边的篮子", "篮子"),  # a phrase: its head noun
    ],
)
def test_central_word(zh: ChineseLanguage, text: str, central: str) -> None:
    s = zh.analyse(text)
    assert s.tokens[s.central].text == central
    assert s.positions[s.central] == 0


def test_empty_sentence(zh: ChineseLanguage) -> None:
    s = zh.analyse("？！")
    assert s.tokens == () and s.central == -1


def test_sentence_similarity_ranks_paraphrases(zh: ChineseLanguage) -> None:
    case = zh.analyse("平台上有几个小青苹果？")
    paraphrase = zh.analyse("桌子上有多少个小绿苹果")
    other = zh.analyse("把大红苹果放到左边的篮子里")
    assert zh.sentence_similarity(case, case) == 1.0
    assert zh.sentence_similarity(case, paraphrase) > zh.sentence_similarity(case, other)
    what = zh.analyse("平台上是什么？")
    assert zh.sentence_similarity(what, zh.analyse("生产线上是什么？")) > 0.8
