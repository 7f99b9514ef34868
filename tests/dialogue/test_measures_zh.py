"""Measure words other than 个 (把, 串, 根, 颗, 块, 瓶, 盒), a noun the scene has two kinds of
(盘子: a plate and a tray; 桶: a bin and a bucket), and a place said after the thing
(那个黄梨，左边的), in spoken Mandarin (issue 9 §1). Scenes and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# English-valued: three forks in a row (left to right 1, 2, 3), a spoon, a big white plate and
# a small blue one; a grey tray (container) at the back, a white bucket left, a green bin right
_KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="fork" color="silver" shape="box" x="0.30" y="0.15" z="0.63" size="0.15"/>
  <object id="2" name="fork" color="silver" shape="box" x="0.30" y="0.00" z="0.63" size="0.15"/>
  <object id="3" name="fork" color="silver" shape="box" x="0.30" y="-0.15" z="0.63" size="0.15"/>
  <object id="4" name="spoon" color="silver" shape="box" x="0.45" y="0.20" z="0.63" size="0.15"/>
  <object id="5" name="plate" color="white" shape="cylinder" x="0.45" y="0.00" z="0.63" size="0.22"/>
  <object id="6" name="plate" color="blue" shape="cylinder" x="0.45" y="-0.22" z="0.63" size="0.14"/>
  <object id="7" name="tray" color="grey" shape="box" x="0.75" y="0.00" z="0.65" size="0.26"/>
  <object id="8" name="bucket" color="white" shape="cylinder" x="0.40" y="0.60" z="0.65" size="0.26"/>
  <object id="9" name="bin" color="green" shape="box" x="0.40" y="-0.60" z="0.65" size="0.26"/>
</semantic_map>
"""

# Chinese-valued: grapes (purple, green), two bananas, cherries (red, yellow, red), blocks
# (blue, red), a bottle of milk; a green basket left, a white box right, a blue tray at the back
_SNACKS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="葡萄" color="紫色" shape="椭球" x="0.30" y="0.25" z="0.66" size="0.12"/>
  <object id="2" name="葡萄" color="绿色" shape="椭球" x="0.30" y="0.08" z="0.66" size="0.12"/>
  <object id="3" name="香蕉" color="黄色" shape="圆柱" x="0.30" y="-0.10" z="0.66" size="0.18"/>
  <object id="4" name="香蕉" color="黄色" shape="圆柱" x="0.30" y="-0.28" z="0.66" size="0.18"/>
  <object id="5" name="樱桃" color="红色" shape="球形" x="0.45" y="0.25" z="0.66" size="0.03"/>
  <object id="6" name="樱桃" color="黄色" shape="球形" x="0.45" y="0.12" z="0.66" size="0.03"/>
  <object id="7" name="樱桃" color="红色" shape="球形" x="0.45" y="0.00" z="0.66" size="0.03"/>
  <object id="8" name="积木" color="蓝色" shape="箱形" x="0.45" y="-0.15" z="0.66" size="0.05"/>
  <object id="9" name="积木" color="红色" shape="箱形" x="0.45" y="-0.30" z="0.66" size="0.05"/>
  <object id="12" name="牛奶" color="白色" shape="圆柱" x="0.60" y="-0.10" z="0.68" size="0.10"/>
  <object id="13" name="梨" color="黄色" shape="球形" x="0.60" y="0.25" z="0.66" size="0.08"/>
  <object id="17" name="梨" color="黄色" shape="球形" x="0.60" y="0.05" z="0.66" size="0.08"/>
  <object id="14" name="篮子" color="绿色" shape="箱形" x="0.35" y="0.56" z="0.65" size="0.28"/>
  <object id="15" name="盒子" color="白色" shape="箱形" x="0.35" y="-0.56" z="0.65" size="0.28"/>
  <object id="16" name="托盘" color="蓝色" shape="箱形" x="0.78" y="0.00" z="0.65" size="0.30"/>
</semantic_map>
"""
TRAY, BUCKET, BIN = 7, 8, 9
BASKET, BOX, BLUE_TRAY = 14, 15, 16


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_KITCHEN)


@pytest.fixture(scope="module")
def snacks() -> SemanticMap:
    return parse_map(_SNACKS)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.intention is not None, last.text
    return sorted(last.intention.objects), last.intention.to


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把那把叉子放进桶里", "一把，中间的", "左边那个"), ([2], BUCKET)),
        (("帮我把左边那把叉子放到盘子上吧",), ([1], TRAY)),
        (("拿两把叉子放托盘里", "右边的两把"), ([2, 3], TRAY)),
    ],
)
def test_ba_after_a_demonstrative_or_a_numeral_is_a_measure_word(
    session_zh: SessionFactory,
    kitchen: SemanticMap,
    lines: tuple[str, ...],
    moved: tuple[list[int], int | None],
) -> None:
    replies = talk(session_zh, *lines, scene=kitchen, learn=False)
    objects, to = _moved(replies)
    assert objects == moved[0], replies[-1].text
    if moved[1] is not None:
        assert to == moved[1]


def test_how_many_ba_is_a_count(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    (r,) = talk(session_zh, "桌上有几把叉子？", scene=kitchen, learn=False)
    assert r.act == "inform" and "三" in r.text, r.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把那个大盘子放到右边的桶里", ([5], BIN)),  # the plate (an object), the bin (right)
        ("蓝色的盘子放托盘上", ([6], TRAY)),
        ("小盘子给我放到左边那个桶里", ([6], BUCKET)),
        ("把勺子放到盘子里", ([4], TRAY)),  # a destination: the tray (a plate is no container)
    ],
)
def test_a_noun_of_two_kinds_in_the_scene_is_either(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, moved: tuple[list[int], int]
) -> None:
    """盘子 is a plate and a tray, 桶 a bin and a bucket: the role and the rest of the
    description decide, not whichever the lexicon lists first."""
    assert _moved(talk(session_zh, say, scene=kitchen, learn=False)) == moved


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把那串紫葡萄放到篮子里", ([1], BASKET)),
        ("两根香蕉都放盒子里", ([3, 4], BOX)),
        ("那颗黄樱桃给我放托盘上", ([6], BLUE_TRAY)),
        ("把一块蓝积木放到盒子里", ([8], BOX)),
        ("那瓶牛奶放托盘上", ([12], BLUE_TRAY)),
        ("那盒牛奶放篮子里吧", ([12], BASKET)),
    ],
)
def test_measure_words_other_than_ge(
    session_zh: SessionFactory, snacks: SemanticMap, say: str, moved: tuple[list[int], int]
) -> None:
    assert _moved(talk(session_zh, say, scene=snacks, learn=False)) == moved


def test_a_container_noun_after_a_demonstrative_and_a_postposition_is_a_container(
    session_zh: SessionFactory, snacks: SemanticMap
) -> None:
    # 那盒里: the box (a postposition follows), not a measure word
    (r,) = talk(session_zh, "盒子里有什么？", scene=snacks, learn=False)
    assert r.act == "inform", r.text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("那个梨，左边的。", "放篮子里"), ([13], BASKET)),
        (("帮我拿梨，右边那个", "盒子"), ([17], BOX)),
    ],
)
def test_a_place_said_after_the_thing_is_the_things(
    session_zh: SessionFactory,
    snacks: SemanticMap,
    lines: tuple[str, ...],
    moved: tuple[list[int], int],
) -> None:
    assert _moved(talk(session_zh, *lines, scene=snacks, learn=False)) == moved
