"""Kinds of heldout35's Chinese failures (north-western Mandarin; things described by place
and look, containers by colour and place only), on a kitchen table of our own:

- a row said of a nameless object (第二排那个白的) keeps the destination said after the
  placing verb by its colour alone (放红的里): the row is the object's, the colour the
  container's;
- north-western 撒 (= 啥) as what 有 / 是 / 装的 ask for (里头有撒？, 装的撒？) asks what is in
  a container; Sichuan 撒 elsewhere stays the particle 嘛 (就两个撒); 离额 is 离我;
- 前头 / 后头 said with a count from a side (前头左数第二个, 从右数第二个，前头的) is the row it
  is counted in; 前头那些黑的都… is those at the front, not every black one; "随便哪个" after
  "which of the black ones at the front?" takes any of those tied there.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a front row of cups (black 1 leftmost, black 2, white 3, black 4 rightmost), a second row
#: of spoons (red 5 left, white 6 right), a back row with black chopsticks (7) and a green
#: sponge (8); a red box front right (20), a blue basket back left (21) holding a white cup
#: (9) and a green spoon (10), a white bowl back right (22).
_KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="黑色" shape="圆柱体" x="0.32" y="0.24" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="黑色" shape="圆柱体" x="0.32" y="0.08" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="白色" shape="圆柱体" x="0.32" y="-0.08" z="0.67" size="0.08"/>
  <object id="4" name="杯子" color="黑色" shape="圆柱体" x="0.32" y="-0.24" z="0.67" size="0.08"/>
  <object id="5" name="勺子" color="红色" shape="长方体" x="0.47" y="0.10" z="0.64" size="0.12"/>
  <object id="6" name="勺子" color="白色" shape="长方体" x="0.47" y="-0.10" z="0.64" size="0.12"/>
  <object id="7" name="筷子" color="黑色" shape="长方体" x="0.63" y="0.12" z="0.64" size="0.20"/>
  <object id="8" name="海绵" color="绿色" shape="长方体" x="0.63" y="-0.12" z="0.64" size="0.15"/>
  <object id="20" name="盒子" color="红色" shape="长方体" x="0.34" y="-0.50" z="0.65" size="0.22"/>
  <object id="21" name="篮子" color="蓝色" shape="长方体" x="0.76" y="0.46" z="0.65" size="0.22"/>
  <object id="22" name="碗" color="白色" shape="圆柱体" x="0.76" y="-0.46" z="0.65" size="0.20"/>
  <object id="9" name="杯子" color="白色" shape="圆柱体" x="0.74" y="0.44" z="0.67" size="0.08"/>
  <object id="10" name="勺子" color="绿色" shape="长方体" x="0.78" y="0.48" z="0.64" size="0.12"/>
</semantic_map>
"""
BOX, BASKET, BOWL = 20, 21, 22


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_KITCHEN)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("第二排那个白的，放红的里", {6}, BOX),
        ("第二排那个红的，搁后头那个白的里头", {5}, BOWL),
        ("后排那个绿的，放右边白的里", {8}, BOWL),
        ("第二排左数第一个，放蓝的里头", {5}, BASKET),
    ],
)
def test_row_keeps_colour_destination(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "held"),
    [
        ("蓝的那个里头有撒？", {9, 10}),
        ("后头那个蓝的里头装的撒？", {9, 10}),
        ("红的那个里头是撒？", set()),
    ],
)
def test_sa_asks_what(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, held: set[int]
) -> None:
    (reply,) = talk(session_zh, say, scene=kitchen)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None, reply.text
    assert set(reply.answer.get("objects", ())) == held, (reply.text, reply.answer)


def test_sa_particle_stays(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    replies = talk(session_zh, "黑杯子放红的里", "就两个撒", scene=kitchen)
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert len(moves(replies[-1])[0]) == 2, replies[-1].text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("前头左数第二个，放红的里", {2}, BOX),
        ("后头最右边那个，搁蓝的里头", {8}, BASKET),
        ("从右数第二个，前头的，放蓝的里", {3}, BASKET),
    ],
)
def test_depth_with_count_from_side_is_row(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """前头 / 后头 said with a count from a side names the row it is counted in."""
    (reply,) = talk(session_zh, say, scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_depth_of_container_keeps_count(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    (reply,) = talk(session_zh, "把白杯子放后面右边第一个碗里", scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3}, {BOWL}), reply.text


def test_all_at_a_side(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    """前头那些黑的都…: the black ones at the front, not the black chopsticks at the back."""
    (reply,) = talk(session_zh, "前头那些黑的，都放白的里头", scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1, 2, 4}, {BOWL}), reply.text


def test_any_of_those_tied_at_a_side(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    replies = talk(session_zh, "拿一个前头的黑的，放红的里", "随便哪个", scene=kitchen)
    assert replies[-1].act == "confirm", [r.text for r in replies]
    objects, to = moves(replies[-1])
    assert len(objects) == 1 and objects <= {1, 2, 4} and to == {BOX}, replies[-1].text


def test_e_is_me_after_li(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    """North-western 额 (我) in 离额最近: the nearest to the speaker, no object called 离额."""
    (reply,) = talk(session_zh, "离额最近的那个黑的，放红的里", scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({2}, {BOX}), reply.text


def test_compound_place_of_container_asked_about(
    session_zh: SessionFactory, kitchen: SemanticMap
) -> None:
    """后头左边那个蓝的里头有啥？: the corner picks the container, then all it holds."""
    (reply,) = talk(session_zh, "后头左边那个蓝的里头有啥？", scene=kitchen)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and set(reply.answer["objects"]) == {9, 10}, reply.text
