"""Kinds of heldout40's Chinese failures (Hangzhou-flavoured Mandarin at a bar, a post-office
counter, a bike stand and a board-game table), on tables of our own:

- bike-stand, bar and post-office things on an English-valued map found and named by their
  common Chinese words (撬胎棒 tyre lever, 齿轮 cog, 曲柄 crank, 量酒器 jigger, 包裹 parcel);
- Wu 个 for 的 between a modifier and its noun (红个吸管, 左边个托盘, 台子上个信), where it
  counts nothing, while 个 after a number or a verb stays a measure word (两个, 拿个);
- 当中 right before a pointing word that ends the phrase is the middle one (当中那根), before
  anything else it is "among" (撬胎棒当中黄个那根);
- 啥西 asks what (托盘里有啥西？), and "how many in it?" (里头有几样？) asks which container;
- 封 counts letters in an answer (两封), as the robot counts them.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A bike stand of our own, English-valued: blue levers 1, 2, 3 and a yellow lever 4 in front
#: (left to right); a big black cog 5, a small black cog 6, a silver crank 7; a silver jigger
#: 8, a brown parcel 9, white letters 10 and 11; a blue tray (20, left) holding a silver cog 21
#: and a white letter 22; a black box (23, right).
_STAND = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="lever" color="blue" shape="box" x="0.30" y="0.25" z="0.64" size="0.15"/>
  <object id="2" name="lever" color="blue" shape="box" x="0.30" y="0.10" z="0.64" size="0.15"/>
  <object id="3" name="lever" color="blue" shape="box" x="0.30" y="-0.05" z="0.64" size="0.15"/>
  <object id="4" name="lever" color="yellow" shape="box" x="0.30" y="-0.20" z="0.64" size="0.15"/>
  <object id="5" name="cog" color="black" shape="cylinder" x="0.45" y="0.20" z="0.64" size="0.12"/>
  <object id="6" name="cog" color="black" shape="cylinder" x="0.45" y="0.05" z="0.64" size="0.07"/>
  <object id="7" name="crank" color="silver" shape="box" x="0.45" y="-0.15" z="0.64" size="0.17"/>
  <object id="8" name="jigger" color="silver" shape="cylinder" x="0.60" y="0.15" z="0.66" size="0.08"/>
  <object id="9" name="parcel" color="brown" shape="box" x="0.60" y="-0.10" z="0.66" size="0.16"/>
  <object id="10" name="letter" color="white" shape="box" x="0.60" y="-0.30" z="0.64" size="0.18"/>
  <object id="11" name="letter" color="white" shape="box" x="0.35" y="-0.35" z="0.64" size="0.18"/>
  <object id="20" name="tray" color="blue" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="21" name="cog" color="silver" shape="cylinder" x="0.41" y="0.54" z="0.64" size="0.07"/>
  <object id="22" name="letter" color="white" shape="box" x="0.39" y="0.56" z="0.64" size="0.18"/>
  <object id="23" name="box" color="black" shape="box" x="0.75" y="-0.50" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
TRAY, BOX = 20, 23

#: A Chinese-valued counter: cups red 1, red 2, white 3; spoons black 4, yellow 5; straws red
#: 6, red 7, white 8 (jieba tags 吸管 a verb); two black trays, left 20 and right 21 (holding a
#: white spoon 22).
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱体" x="0.30" y="0.25" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="红色" shape="圆柱体" x="0.30" y="0.05" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="白色" shape="圆柱体" x="0.30" y="-0.15" z="0.67" size="0.08"/>
  <object id="4" name="勺子" color="黑色" shape="长方体" x="0.50" y="0.10" z="0.64" size="0.12"/>
  <object id="5" name="勺子" color="黄色" shape="长方体" x="0.50" y="-0.10" z="0.64" size="0.12"/>
  <object id="6" name="吸管" color="红色" shape="圆柱体" x="0.60" y="0.20" z="0.70" size="0.18"/>
  <object id="7" name="吸管" color="红色" shape="圆柱体" x="0.60" y="0.00" z="0.70" size="0.18"/>
  <object id="8" name="吸管" color="白色" shape="圆柱体" x="0.60" y="-0.20" z="0.70" size="0.18"/>
  <object id="20" name="托盘" color="黑色" shape="长方体" x="0.70" y="0.45" z="0.65" size="0.26"/>
  <object id="21" name="托盘" color="黑色" shape="长方体" x="0.70" y="-0.45" z="0.65" size="0.26"/>
  <object id="22" name="勺子" color="白色" shape="长方体" x="0.71" y="-0.44" z="0.64" size="0.12"/>
</semantic_map>
"""  # fmt: skip
LEFT_TRAY, RIGHT_TRAY = 20, 21


@pytest.fixture(scope="module")
def stand() -> SemanticMap:
    return parse_map(_STAND)


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("黄撬胎棒摆到盒子里", {4}, BOX),
        ("大个齿轮摆到托盘里", {5}, TRAY),
        ("曲柄放盒子里", {7}, BOX),
        ("量酒器摆到盒子里", {8}, BOX),
    ],
)
def test_stand_words_find_the_things(
    session_zh: SessionFactory, stand: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=stand), moved, to)


def test_the_robot_names_stand_things_in_chinese(
    session_zh: SessionFactory, stand: SemanticMap
) -> None:
    (listing,) = talk(session_zh, "台子上有啥西？", scene=stand)
    assert listing.act == "inform", listing.text
    for word in ("撬胎棒", "齿轮", "曲柄", "量酒器", "包裹"):
        assert word in listing.text, listing.text
    assert "jigger" not in listing.text and "民科" not in listing.text, listing.text


def test_shaxi_asks_what_is_inside(session_zh: SessionFactory, stand: SemanticMap) -> None:
    (reply,) = talk(session_zh, "托盘里有啥西？", scene=stand)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and set(reply.answer.get("objects", ())) == {21, 22}


def test_how_many_inside_asks_which_container(
    session_zh: SessionFactory, stand: SemanticMap
) -> None:
    asked, answered = talk(session_zh, "里头有几样？", "托盘", scene=stand)
    assert asked.act == "ask" and "location" in asked.slots, asked.text
    assert answered.act == "inform" and answered.answer == {"count": 2}, answered.text


def test_letters_counted_with_feng(session_zh: SessionFactory, stand: SemanticMap) -> None:
    replies = talk(session_zh, "三封信放盒子里。", "台子上就两封？格么两封", scene=stand)
    assert replies[0].act == "mismatch" and replies[0].slots == ("Obj_qty",), replies[0].text
    confirmed(replies, {10, 11}, BOX)


def test_ge_after_a_postposition_is_de(session_zh: SessionFactory, stand: SemanticMap) -> None:
    confirmed(talk(session_zh, "台子上个信都放盒子里", scene=stand), {10, 11}, BOX)


@pytest.mark.parametrize(
    ("say", "moved"),
    [("蓝个撬胎棒当中那根，摆到盒子里。", {2}), ("撬胎棒当中黄个那根摆到盒子里", {4})],
)
def test_dangzhong_before_a_pointing_word_is_the_middle(
    session_zh: SessionFactory, stand: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=stand), moved, BOX)


def test_ge_before_a_noun_counts_nothing(session_zh: SessionFactory, cups: SemanticMap) -> None:
    replies = talk(session_zh, "红个吸管摆到左边个托盘里", "两根都要", scene=cups)
    assert replies[0].act == "ask" and replies[0].slots == ("Obj_qty",), replies[0].text
    confirmed(replies, {6, 7}, LEFT_TRAY)


@pytest.mark.parametrize(
    ("say", "count"), [("拿个红杯子放左边个托盘", 1), ("两个红杯子放左边个托盘", 2)]
)
def test_ge_after_a_number_or_a_verb_stays_a_measure_word(
    session_zh: SessionFactory, cups: SemanticMap, say: str, count: int
) -> None:
    (reply,) = talk(session_zh, say, scene=cups)
    assert reply.act == "confirm", reply.text
    (intention,) = reply.intentions
    assert len(intention.objects) == count and set(intention.objects) <= {1, 2}, reply.text
    assert intention.to == LEFT_TRAY, reply.text


@pytest.mark.parametrize("say", ["当中个吸管摆到左边个托盘里", "吸管当中那根摆到左边个托盘里"])
def test_a_regional_word_holding_ge_stays_that_word(
    session_zh: SessionFactory, cups: SemanticMap, say: str
) -> None:
    confirmed(talk(session_zh, say, scene=cups), {7}, LEFT_TRAY)  # 当中个 = 中间的
