"""Chinese "and" as it is spoken (issue 9 §1, heldout13): southern 同 (and 同埋), 及 join two
objects as 和 and 跟 do, while 同一个 / 同样的 / 同时 stay "the same" and "at once"; a thing
the table lacks joined to one it has is said back as missing, never dropped. Sentences of our
own, on a desk of our own (``DESK_ZH``)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, confirmed, talk

BOX, BASKET, TRAY = 9, 10, 11  # on DESK_ZH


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
    session_zh: SessionFactory, desk_zh: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk_zh), moved, to)


def test_the_same_stays_the_same(session_zh: SessionFactory, desk_zh: SemanticMap) -> None:
    s = session_zh(scene=desk_zh)
    assert s.step("把尺子放进篮子里").act == "confirm"
    assert s.step("我同意").act == "execute"  # 同意: "I agree"
    confirmed([s.step("本子放到同样的地方")], {8}, BASKET)
    assert s.step("是的").act == "execute"
    confirmed([s.step("胶水放进同个篮子")], {7}, BASKET)


@pytest.mark.parametrize("say", ["订书机同尺子放进盒子", "订书机同尺子", "订书机和尺子。"])
def test_a_missing_thing_joined_to_one_there_is_said_back(
    session_zh: SessionFactory, desk_zh: SemanticMap, say: str
) -> None:
    reply = talk(session_zh, say, scene=desk_zh)[-1]
    assert reply.act == "mismatch" and "没有订书机" in reply.text, reply.text


def test_the_substitute_for_the_missing_one_keeps_the_other(
    session_zh: SessionFactory, desk_zh: SemanticMap
) -> None:
    replies = talk(session_zh, "订书机同尺子。", "没有订书机？那胶水同尺子", "托盘", scene=desk_zh)
    confirmed(replies, {4, 7}, TRAY)
