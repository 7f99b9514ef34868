"""Kinds of heldout28's Chinese failures (polite older speakers of Taiwan-flavoured Mandarin on
English-valued maps), on a craft table of our own:

- a compound CC-CEDICT lacks is named by its head where the head's gloss names a scene thing
  (颜料罐, 罐 "can; jar; pot": the paint pot), never by a definition that happens to hold the
  head's English word in another sense (a stencil "paint can pass" through) or only by what the
  head's thing is defined to be (the stencil's "metal");
- 香料包 / 料包, the spice packet, is a pouch, counted with 包.
"""

from __future__ import annotations

import pytest

from sortbot.language.zh.language import ChineseLanguage
from sortbot.reasoning.belief import build_belief, vocabulary
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: three paint pots (blue on the left, yellow, red on the right), a green and an orange stencil, a
#: brush, two spice pouches (red, green), a white sack, a white canister, a honey and a vinegar;
#: a white tray in front, a box and a basket at the back.
_CRAFT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pot" color="blue" shape="cylinder" x="0.35" y="0.20" z="0.67" size="0.08"/>
  <object id="2" name="pot" color="yellow" shape="cylinder" x="0.35" y="-0.05" z="0.67" size="0.08"/>
  <object id="10" name="pot" color="red" shape="cylinder" x="0.35" y="-0.25" z="0.67" size="0.08"/>
  <object id="3" name="stencil" color="green" shape="box" x="0.55" y="0.25" z="0.63" size="0.15"/>
  <object id="4" name="stencil" color="orange" shape="box" x="0.55" y="-0.10" z="0.63" size="0.15"/>
  <object id="5" name="brush" color="brown" shape="box" x="0.45" y="0.05" z="0.64" size="0.18"/>
  <object id="6" name="pouch" color="red" shape="box" x="0.65" y="0.20" z="0.65" size="0.07"/>
  <object id="7" name="pouch" color="green" shape="box" x="0.65" y="0.00" z="0.65" size="0.07"/>
  <object id="8" name="sack" color="white" shape="box" x="0.65" y="-0.20" z="0.67" size="0.10"/>
  <object id="9" name="canister" color="white" shape="cylinder" x="0.75" y="-0.05" z="0.68" size="0.12"/>
  <object id="11" name="honey" color="yellow" shape="cylinder" x="0.45" y="-0.25" z="0.68" size="0.10"/>
  <object id="12" name="vinegar" color="brown" shape="cylinder" x="0.45" y="0.25" z="0.70" size="0.15"/>
  <object id="20" name="tray" color="white" shape="box" x="0.30" y="-0.40" z="0.65" size="0.22"/>
  <object id="21" name="box" color="yellow" shape="box" x="0.75" y="0.45" z="0.65" size="0.22"/>
  <object id="22" name="basket" color="brown" shape="box" x="0.75" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""
TRAY, BOX = 20, 21


@pytest.fixture(scope="module")
def craft() -> SemanticMap:
    return parse_map(_CRAFT)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("麻烦你把黄色的颜料罐放到托盘里", {2}, TRAY),
        ("蓝色那个颜料罐帮我放到盒子里", {1}, BOX),
        ("把绿色的香料包放到托盘里", {7}, TRAY),
        ("红色那包料包帮我放盒子里", {6}, BOX),
    ],
)
def test_a_compound_is_named_by_its_head(
    session_zh: SessionFactory, craft: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=craft)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_a_pouch_is_counted_with_bao(session_zh: SessionFactory, craft: SemanticMap) -> None:
    asked, told = talk(session_zh, "香料包帮我放到托盘里", "两包", scene=craft)
    assert asked.act == "ask" and asked.slots == ("Obj_qty",), asked.text
    assert told.act == "confirm" and moves(told) == ({6, 7}, {TRAY}), told.text


@pytest.mark.parametrize(
    "answer",
    ["这几个随便哪一个都可以", "那几个随便哪个都行", "随便哪俩都成", "这几个随便哪两个都可以"],
)
def test_any_of_these_leaves_the_choice_to_the_robot(
    chinese: ChineseLanguage, craft: SemanticMap, answer: str
) -> None:
    # 这几个 / 那几个 point at "these few" (no how-many question); 哪俩 is "which two"
    vocab = vocabulary(build_belief(craft, chinese.lexicon, ("tray", "box", "basket")))
    p = chinese.parse(answer, vocab)
    assert p.any_choice and p.interrogative is None, p


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        # 要 before a verb of some other doing is "going to": the clause is the speaker's aside
        ("黄色的颜料罐帮我放到托盘里，我要写卡片。", {2}, TRAY),
        ("那把刷子帮我收到盒子里，我等一下要钉木板。", {5}, BOX),
        # someone else's doing (小朋友, the speaker's grandson) or the thing's own state (它)
        ("那把刷子帮我放到托盘里，小朋友要画画。", {5}, TRAY),
        ("蓝色的颜料罐放盒子里，我孙子等一下要来。", {1}, BOX),
        ("红色的香料包帮我放到盒子里，它坏掉了。", {6}, BOX),
    ],
)
def test_a_reason_beside_the_request_is_an_aside(
    session_zh: SessionFactory, craft: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=craft)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


def test_wanting_a_thing_is_still_a_request(session_zh: SessionFactory, craft: SemanticMap) -> None:
    (reply,) = talk(session_zh, "我要黄色的颜料罐，放托盘里", scene=craft)
    assert moves(reply) == ({2}, {TRAY}), reply.text
