"""Chinese "and" as it is spoken (issue 9 §1, heldout13): southern 同 (and 同埋), 及 join two
objects as 和 and 跟 do, while 同一个 / 同样的 / 同时 stay "the same" and "at once"; a thing
the table lacks joined to one it has is said back as missing, never dropped. Sentences of our
own, on a desk of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A desk: pencils red 1 / blue 2, a white eraser 3, a yellow ruler 4, scissors orange 5 /
#: black 6, white glue 7, a green notebook 8; a blue box 9 (left), a red basket 10 (right),
#: a grey tray 11 (back).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="box" x="0.30" y="0.20" z="0.64" size="0.15"/>
  <object id="2" name="铅笔" color="蓝色" shape="box" x="0.30" y="0.00" z="0.64" size="0.15"/>
  <object id="3" name="橡皮" color="白色" shape="box" x="0.30" y="-0.20" z="0.64" size="0.05"/>
  <object id="4" name="尺子" color="黄色" shape="box" x="0.45" y="0.20" z="0.64" size="0.20"/>
  <object id="5" name="剪刀" color="橙色" shape="box" x="0.45" y="0.00" z="0.64" size="0.12"/>
  <object id="6" name="剪刀" color="黑色" shape="box" x="0.45" y="-0.20" z="0.64" size="0.12"/>
  <object id="7" name="胶水" color="白色" shape="cylinder" x="0.60" y="0.10" z="0.67" size="0.08"/>
  <object id="8" name="本子" color="绿色" shape="box" x="0.60" y="-0.10" z="0.63" size="0.18"/>
  <object id="9" name="盒子" color="蓝色" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="10" name="篮子" color="红色" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
  <object id="11" name="托盘" color="灰色" shape="box" x="0.80" y="0.00" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX, BASKET, TRAY = 9, 10, 11


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把红铅笔同橡皮放进篮子", {1, 3}, BASKET),
        ("尺子同胶水都放到托盘", {4, 7}, TRAY),
        ("把蓝铅笔及尺子放进盒子", {2, 4}, BOX),
        ("橡皮同埋胶水放托盘", {3, 7}, TRAY),
        ("红的铅笔同黑的剪刀放进篮子", {1, 6}, BASKET),  # each keeps its own colour
        ("把尺子同胶水放进同一个盒子", {4, 7}, BOX),  # "and", then "the same"
        ("把尺子跟胶水同时放进篮子", {4, 7}, BASKET),  # 同时: at once, no third thing
    ],
)
def test_southern_and_joins_two_objects(
    session_zh: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk), moved, to)


def test_the_same_stays_the_same(session_zh: SessionFactory, desk: SemanticMap) -> None:
    s = session_zh(scene=desk)
    assert s.step("把尺子放进篮子里").act == "confirm"
    assert s.step("我同意").act == "execute"  # 同意: "I agree"
    confirmed([s.step("本子放到同样的地方")], {8}, BASKET)
    assert s.step("是的").act == "execute"
    confirmed([s.step("胶水放进同个篮子")], {7}, BASKET)


@pytest.mark.parametrize("say", ["订书机同尺子放进盒子", "订书机同尺子", "订书机和尺子。"])
def test_a_missing_thing_joined_to_one_there_is_said_back(
    session_zh: SessionFactory, desk: SemanticMap, say: str
) -> None:
    reply = talk(session_zh, say, scene=desk)[-1]
    assert reply.act == "mismatch" and "没有订书机" in reply.text, reply.text


def test_the_substitute_for_the_missing_one_keeps_the_other(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    replies = talk(session_zh, "订书机同尺子。", "没有订书机？那胶水同尺子", "托盘", scene=desk)
    confirmed(replies, {4, 7}, TRAY)
