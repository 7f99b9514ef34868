"""Nanjing-flavoured (Jiang-Huai) Mandarin (issue 9, heldout39): 撂 'put, toss' is a verb of
placing, 么得 is 没有, 哪块 with no noun after it is 哪里; and a 'where' right after a placing
verb wonders where the thing goes (撂哪块呢): a request whose destination is still open."""

from __future__ import annotations

import pytest
from tests.language.zh.conftest import DESK

from sortbot.language.zh import ChineseLanguage


@pytest.mark.parametrize(
    ("said", "dest"),
    [
        ("那个白杯子撂盒子里", "box"),
        ("把白杯子撂到托盘上", "tray"),
        ("白杯子撂掉", None),
    ],
)
def test_liao_is_a_verb_of_placing(zh: ChineseLanguage, said: str, dest: str | None) -> None:
    p = zh.parse(said, DESK)
    assert p.sort_cue and not p.unknown, said
    assert (p.obj.name, p.obj.color, p.dest.name) == ("cup", "white", dest)


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("么得红的？那就白的", "没有红的？那就白的"),
        ("白杯子撂哪块呢", "白杯子放哪里呢"),
        ("哪块杯子是白的", "哪块杯子是白的"),  # which piece: a noun follows
    ],
)
def test_nanjing_words_read_as_standard(zh: ChineseLanguage, said: str, meant: str) -> None:
    assert zh.standard(said, DESK) == meant


@pytest.mark.parametrize(
    "said",
    ["白杯子……撂哪块呢", "那个白杯子，搁哪儿呢", "白杯子放到哪里呢", "你帮我把白杯子……搁哪块呢"],
)
def test_put_where_is_a_request_with_the_destination_open(zh: ChineseLanguage, said: str) -> None:
    p = zh.parse(said, DESK)
    assert p.interrogative is None and p.sort_cue, said
    assert (p.obj.name, p.obj.color) == ("cup", "white")
    assert p.dest.empty


@pytest.mark.parametrize(
    "said",
    [
        "白杯子放哪了？",
        "白杯子搁哪儿去了",
        "白杯子放在哪里啊？",
        "我想知道白杯子放哪儿",
        "白杯子搁哪儿呢？",
    ],
)
def test_where_it_is_or_went_is_still_asked(zh: ChineseLanguage, said: str) -> None:
    assert zh.parse(said, DESK).interrogative == "where", said
