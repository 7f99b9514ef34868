"""Hunan (Changsha) flavoured Mandarin of an older, very polite speaker (issue 9; heldout37):
the Changsha words read as the standard words they stand for (zh.json ``regional``), never
left unread or taken for a thing's name:

- 伢子 "kid", the listener addressed (伢子，… ; …，伢子): a person, no 鸭子 "duck";
- 哒 the particle 了 (人老哒, 麻烦你哒), 啰 a sentence particle, 劳烦(你) a polite "trouble you";
- 么子 什么, 咯只/咯个 这只/这个, 咯块 这里 and 哪块 哪里 where no noun follows them;
- 要是不麻烦的话 "if it's no trouble": courtesy, no condition;
- the everyday Chinese words for things an English-valued map names (芦荟 aloe, 万寿菊
  marigold, 三色堇 pansy, 修枝剪 secateurs, 手镯 bangle, 胸针 brooch, 吊坠 pendant, ...).

Scenes and sentences of our own.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, moves, talk

#: a clinic's side table, Chinese-valued: two white pill bottles (big 1, small 2), a blue swab
#: box (3), a silver thermometer (4), a green mask (5); a basket on the left (20) holding a
#: white mask (6), a grey tray on the right (21).
_CLINIC = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="药瓶" color="白色" shape="圆柱体" x="0.40" y="0.20" z="0.69" size="0.13"/>
  <object id="2" name="药瓶" color="白色" shape="圆柱体" x="0.40" y="0.05" z="0.66" size="0.07"/>
  <object id="3" name="棉签" color="蓝色" shape="长方体" x="0.40" y="-0.10" z="0.66" size="0.07"/>
  <object id="4" name="体温计" color="银色" shape="长方体" x="0.55" y="0.10" z="0.65" size="0.05"/>
  <object id="5" name="口罩" color="绿色" shape="长方体" x="0.55" y="-0.10" z="0.65" size="0.06"/>
  <object id="6" name="口罩" color="白色" shape="长方体" x="0.42" y="0.46" z="0.65" size="0.06"/>
  <object id="20" name="篮子" color="棕色" shape="长方体" x="0.42" y="0.46" z="0.65" size="0.22"/>
  <object id="21" name="托盘" color="灰色" shape="长方体" x="0.45" y="-0.45" z="0.65" size="0.22"/>
</semantic_map>
"""  # fmt: skip
BASKET, TRAY = 20, 21


@pytest.fixture(scope="module")
def clinic() -> SemanticMap:
    return parse_map(_CLINIC)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("伢子，麻烦你把那只体温计放到托盘里咯，谢谢你啰。", {4}, TRAY),
        ("那只棉签放到篮子里去，伢子。", {3}, BASKET),
        ("把那只棉签放到托盘里，要是不麻烦的话。", {3}, TRAY),
        ("要是不麻烦的话，那只体温计放到篮子里。", {4}, BASKET),
    ],
)
def test_a_changsha_request_is_read(
    session_zh: SessionFactory, clinic: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=clinic)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("say", "says"),
    [
        ("伢子，篮子里有么子东西啊？", "口罩"),
        ("篮子里有么子啊？", "口罩"),
        ("伢子，体温计在哪块啊？", "体温计"),
        ("伢子，桌上有好多只药瓶啊？", "两"),
    ],
)
def test_a_changsha_question_is_answered(
    session_zh: SessionFactory, clinic: SemanticMap, say: str, says: str
) -> None:
    (reply,) = talk(session_zh, say, scene=clinic)
    assert reply.act == "inform", reply.text
    assert says in reply.text and "鸭子" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("咯只棉签咯，麻烦你哒。", "托盘里"), {3}, TRAY),
        (("那只口罩咯，劳烦你啰。", "放到篮子里咯"), {5}, BASKET),
    ],
)
def test_a_changsha_answer_is_read(
    session_zh: SessionFactory,
    clinic: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=clinic), objects, to)


#: a garden bench, English-valued: a green aloe (1), an orange and a yellow marigold (2, 3),
#: red secateurs (4); a black bucket (10) on the left, an orange box (11) on the right.
_GARDEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="aloe" color="green" shape="cylinder" x="0.60" y="0.10" z="0.68" size="0.11"/>
  <object id="2" name="marigold" color="orange" shape="sphere" x="0.40" y="0.15" z="0.67" size="0.09"/>
  <object id="3" name="marigold" color="yellow" shape="sphere" x="0.40" y="-0.05" z="0.67" size="0.09"/>
  <object id="4" name="secateurs" color="red" shape="box" x="0.50" y="-0.15" z="0.64" size="0.08"/>
  <object id="10" name="bucket" color="black" shape="cylinder" x="0.45" y="0.46" z="0.65" size="0.24"/>
  <object id="11" name="box" color="orange" shape="box" x="0.45" y="-0.46" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
BUCKET, BOX = 10, 11


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("那盆芦荟放到桶里去", {1}, BUCKET),
        ("那个绿色的芦荟放到盒子里", {1}, BOX),
        ("修枝剪放到桶里", {4}, BUCKET),
    ],
)
def test_everyday_chinese_names_find_english_valued_things(
    session_zh: SessionFactory, say: str, objects: set[int], to: int
) -> None:
    """芦荟 had been no aloe (CC-CEDICT's 'aloe' is 沉香, agarwood) and 那盆芦荟 took the
    secateurs: a silent wrong action."""
    (reply,) = talk(session_zh, say, scene=parse_map(_GARDEN))
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("药瓶放到托盘里", "嗯……让我看一下……大的那只。"), {1}, TRAY),
        (("药瓶放到托盘里", "我看一下啰，眼睛花哒……细的那只"), {2}, TRAY),
        (("药瓶放到托盘里", "哎呀，你问得好……让我想想……大的那只咯。"), {1}, TRAY),
        (("人老哒，眼睛花哒，帮我把那只体温计放到托盘里",), {4}, TRAY),
        (("我人老哒，手脚不灵便，帮我把那只体温计放到篮子里咯。",), {4}, BASKET),
    ],
)
def test_the_speakers_own_hesitation_is_no_request(
    session_zh: SessionFactory,
    clinic: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    """让我看一下, 我看一下 and 你问得好 are the speaker's (or the listener's) own looking or
    asking, said before the answer: no question of what the table holds; 人老了 'I'm old now'
    is said of the speaker, and 看不清楚 'can't see clearly' is a verb, no thing's name."""
    confirmed(talk(session_zh, *lines, scene=clinic), objects, to)


@pytest.mark.parametrize(
    "say",
    ["看不清楚……篮子里有什么东西啊？", "哎，人老哒，眼睛花哒，看不清楚……篮子里有么子东西啊？"],
)
def test_a_question_after_a_remark_asks_about_its_container(
    session_zh: SessionFactory, clinic: SemanticMap, say: str
) -> None:
    """看不清楚 had been the name of a thing in the basket: 'nothing in the basket', a silent
    wrong answer."""
    (reply,) = talk(session_zh, say, scene=clinic)
    assert reply.act == "inform" and "口罩" in reply.text, reply.text


@pytest.mark.parametrize(
    "say", ["篮子里有么子啊？我坐咯块看不到。", "篮子里有什么啊？我坐这里看不到。"]
)
def test_where_the_speaker_sits_is_no_place_asked_about(
    session_zh: SessionFactory, clinic: SemanticMap, say: str
) -> None:
    """我坐咯块 'I sit here' is the speaker's doing (坐 sorts only by a Cilin sense near a
    placing verb's): the question stays one of the basket, not the whole table."""
    (reply,) = talk(session_zh, say, scene=clinic)
    assert reply.act == "inform" and "口罩" in reply.text and "棉签" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("左边——哎，不对不对，右边那只药瓶，放到托盘里去咯", {2}, TRAY),
        ("右边——不是不是，左边那只药瓶，放到篮子里", {1}, BASKET),
    ],
)
def test_a_place_taken_back_is_no_place_of_the_destination(
    session_zh: SessionFactory, clinic: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    """The withdrawn side had stayed as the destination's: 'there is no tray on the left'
    where the only tray is on the right (or the wrong one of two containers)."""
    (reply,) = talk(session_zh, say, scene=clinic)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text
