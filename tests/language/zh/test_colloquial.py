"""Colloquial Mandarin (issue 9): everyday verbs of moving, forms of address and closing
formulas, colours said with or without 色."""

from __future__ import annotations

import pytest
from tests.language.zh.conftest import DESK, vocab

from sortbot.language.lexicon import Lexicon
from sortbot.language.zh import ChineseLanguage

#: A workbench valued in Chinese, as a map written in Chinese gives it.
BENCH = vocab("螺丝刀 扳手 盒子 托盘", "盒子 托盘", "gold silver black")


@pytest.mark.parametrize(("short", "key"), [("金", "gold"), ("金色", "gold"), ("银", "silver")])
def test_a_colour_is_said_with_or_without_se(short: str, key: str) -> None:
    lexicon = Lexicon.load()
    assert [c.key for c in lexicon.lookup(short, "zh", "colors")] == [key]
    assert lexicon.canonical(short, "colors") == key


def test_a_form_already_a_colour_keeps_its_own_meaning() -> None:
    lexicon = Lexicon.load()  # 青 is green, 青色 too: neither is re-derived from the other
    assert [c.key for c in lexicon.lookup("青色", "zh", "colors")] == ["green"]


@pytest.mark.parametrize(
    "said", ["把金的扳手放托盘上", "金色的扳手搁托盘上", "把那个金扳手弄到托盘上"]
)
def test_metallic_colour_on_a_chinese_map(zh: ChineseLanguage, said: str) -> None:
    p = zh.parse(said, BENCH)
    assert (p.obj.name, p.obj.color, p.dest.name) == ("扳手", "gold", "托盘")


@pytest.mark.parametrize(
    ("said", "dest"),
    [
        ("把白杯子弄到盒子里", "box"),
        ("白杯子整托盘上去", "tray"),
        ("那个白杯子，弄走。", None),
        ("那个白杯子，整走", None),
        ("把白杯子拿开", None),
    ],
)
def test_colloquial_verbs_of_moving(zh: ChineseLanguage, said: str, dest: str | None) -> None:
    p = zh.parse(said, DESK)
    assert p.sort_cue and not p.unknown
    assert (p.obj.name, p.obj.color, p.dest.name) == ("cup", "white", dest)


@pytest.mark.parametrize(
    "said",
    [
        "师傅，麻烦把白杯子搁盒子里，得嘞谢谢。",
        "老板，白杯子放盒子里",
        "白杯子放盒子里吧，兄弟",
        "好嘞，把白杯子放到盒子里",
    ],
)
def test_address_and_closing_formulas_are_no_objects(zh: ChineseLanguage, said: str) -> None:
    p = zh.parse(said, DESK)
    assert not p.unknown
    assert (p.obj.name, p.obj.color, p.dest.name) == ("cup", "white", "box")


def test_a_person_the_scene_holds_is_no_address(zh: ChineseLanguage) -> None:
    dolls = vocab("士兵 盒子", "盒子", "red")  # toy soldiers: 士兵，放盒子里 names the toys
    p = zh.parse("士兵，放盒子里", dolls)
    assert p.obj.name == "士兵"


#: A Chinese-valued garage bench whose key is a compound (车钥匙).
GARAGE_ZH = vocab("车钥匙 螺母 桶 盒子", "桶 盒子", "black gold")


@pytest.mark.parametrize("said", ["把车钥匙放盒子里", "钥匙搁盒子里", "车钥匙在哪儿呢？"])
def test_a_compound_name_and_its_head(zh: ChineseLanguage, said: str) -> None:
    p = zh.parse(said, GARAGE_ZH)
    assert p.obj.name == "车钥匙" and p.obj.unknown_name is None and not p.unknown


def test_the_head_names_every_compound_of_it(zh: ChineseLanguage) -> None:
    two = vocab("车钥匙 门钥匙 盒子", "盒子", "black")
    assert zh.parse("把钥匙放盒子里", two).obj.names == {"车钥匙", "门钥匙"}


def test_a_compound_said_for_the_head_on_the_map(zh: ChineseLanguage) -> None:
    keys = vocab("钥匙 盒子", "盒子", "black")
    assert zh.parse("把车钥匙放盒子里", keys).obj.name == "钥匙"


#: A pet shelf valued in English.
PETS = vocab("collar leash bone box basket", "box basket", "red purple black")


@pytest.mark.parametrize(
    ("said", "name"),
    [
        ("把紫色的项圈放篮子里", "collar"),
        ("那根狗绳搁盒子里", "leash"),
        ("红领子放盒子里", "collar"),
    ],
)
def test_pet_words_cedict_lacks(zh: ChineseLanguage, said: str, name: str) -> None:
    p = zh.parse(said, PETS)
    assert p.obj.name == name and not p.unknown


@pytest.mark.parametrize("said", ["金螺母甭放桶里，放别的地儿。", "金螺母放别的地方"])
def test_a_place_noun_is_no_object(zh: ChineseLanguage, said: str) -> None:
    p = zh.parse(said, GARAGE_ZH)
    assert (p.obj.name, p.obj.color, p.obj.unknown_name) == ("螺母", "gold", None)
    assert p.dest.name is None and p.dest.unknown_name is None


#: Instruments valued in Chinese: nouns jieba's dictionary lacks (沙锤).
BAND = vocab("沙锤 笛子 铃鼓 盒子 篮子", "盒子 篮子", "yellow green red")


@pytest.mark.parametrize(
    ("said", "verb"), [("沙锤放盒子里", "放"), ("把中间那个沙锤搁盒子里", "搁")]
)
def test_a_noun_jieba_lacks_is_not_glued_to_its_verb(
    zh: ChineseLanguage, said: str, verb: str
) -> None:
    assert ["沙锤", verb] == [t.text for t in zh.tokens(said) if t.text in ("沙锤", verb)]
    p = zh.parse(said, BAND)
    assert p.sort_cue and (p.obj.name, p.dest.name) == ("沙锤", "盒子")


@pytest.mark.parametrize(
    ("said", "qty"),
    [
        ("把那个铃鼓和那根笛子都放到篮子里", 2),
        ("一个铃鼓和两根笛子放盒子里", 3),
        ("把铃鼓和笛子都放到篮子里", "all"),
        ("把那个铃鼓放到篮子里", 1),
    ],
)
def test_each_thing_said_with_its_count_adds_up(
    zh: ChineseLanguage, said: str, qty: int | str
) -> None:
    p = zh.parse(said, BAND)
    assert p.qty == qty
