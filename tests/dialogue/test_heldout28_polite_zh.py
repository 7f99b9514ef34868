"""More kinds of heldout28's Chinese failures (polite, long-winded older speakers of
Taiwan-flavoured Mandarin), on a counter of our own:

- 请问(一下) before a request that asks nothing (请问…可以帮我放到盒子里吗？) is the polite
  opener of the request, no question about what there is; 请问胶带放在哪里？ still asks;
- a clause after an exclusion that leaves out the same things again (…，黑色的先留着 / 不要动)
  says it twice: 先留着 / 留着 leave out what they are said after, as 不要 does;
- the speaker's habit (我习惯这样放啦, 我一般放那里) is no request;
- someone else's doing said alone as a clause (我孙女要拿去学校用) is an aside, no second
  command whose things are missing;
- a place with a colour or size, answering which of the things offered (右边那个，小的), is
  judged among those offered.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a front row of screws (silver 1 left, black 2, silver 3 right); cups big white 4 and small
#: white 5 (both on the left), green 6; yellow tape 7; pencils blue 8, 9 and red 10; a white
#: tray (20, back left), a blue box (21, front right) and a red bin (22, back right).
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="螺丝" color="银色" shape="圆柱体" x="0.30" y="0.20" z="0.65" size="0.04"/>
  <object id="2" name="螺丝" color="黑色" shape="圆柱体" x="0.30" y="0.00" z="0.65" size="0.04"/>
  <object id="3" name="螺丝" color="银色" shape="圆柱体" x="0.30" y="-0.20" z="0.65" size="0.04"/>
  <object id="4" name="杯子" color="白色" shape="圆柱体" x="0.44" y="0.22" z="0.68" size="0.12"/>
  <object id="5" name="杯子" color="白色" shape="圆柱体" x="0.44" y="0.08" z="0.67" size="0.08"/>
  <object id="6" name="杯子" color="绿色" shape="圆柱体" x="0.44" y="-0.06" z="0.67" size="0.08"/>
  <object id="7" name="胶带" color="黄色" shape="圆柱体" x="0.44" y="-0.20" z="0.68" size="0.11"/>
  <object id="8" name="铅笔" color="蓝色" shape="圆柱体" x="0.58" y="0.20" z="0.65" size="0.15"/>
  <object id="9" name="铅笔" color="蓝色" shape="圆柱体" x="0.58" y="0.05" z="0.65" size="0.15"/>
  <object id="10" name="铅笔" color="红色" shape="圆柱体" x="0.58" y="-0.10" z="0.65" size="0.15"/>
  <object id="20" name="托盘" color="白色" shape="长方体" x="0.75" y="0.40" z="0.65" size="0.26"/>
  <object id="21" name="盒子" color="蓝色" shape="长方体" x="0.33" y="-0.52" z="0.65" size="0.24"/>
  <object id="22" name="桶" color="红色" shape="圆柱体" x="0.78" y="-0.40" z="0.65" size="0.24"/>
</semantic_map>
"""
TRAY, BOX, BIN = 20, 21, 22


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("请问一下喔，那卷胶带可以帮我放到盒子里吗？",), {7}, BOX),
        (("请问那个黄色的胶带…可以帮我拿一下吗？", "放托盘"), {7}, TRAY),
        (("请问一下，你们有黄色的胶带吗？有喔？那帮我拿一个去放托盘，麻烦你了喔。",), {7}, TRAY),
    ],
)
def test_qing_wen_opens_a_polite_request(
    session_zh: SessionFactory,
    counter: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    *_, told = talk(session_zh, *lines, scene=counter)
    assert told.act == "confirm" and moves(told) == (objects, {to}), told.text


@pytest.mark.parametrize(
    ("ask", "answer"),
    [("请问胶带放在哪里？", {"objects": [7]}), ("请问一下，桌上有几支铅笔？", {"count": 3})],
)
def test_qing_wen_before_a_question_still_asks(
    session_zh: SessionFactory, counter: SemanticMap, ask: str, answer: dict[str, object]
) -> None:
    (reply,) = talk(session_zh, ask, scene=counter)
    assert reply.act == "inform" and reply.answer == answer, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "除了黑色的以外，螺丝都帮我放到桶里面啦，黑色的先留着。",
        "除了黑色的以外，螺丝都放到桶里，黑色的不要动。",
        "螺丝都放到桶里，黑色的先留着。",
    ],
)
def test_kept_for_now_is_left_out(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm" and moves(reply) == ({1, 3}, {BIN}), reply.text


def test_a_habit_is_no_request(session_zh: SessionFactory, counter: SemanticMap) -> None:
    missing, told = talk(
        session_zh,
        "胶带麻烦你放到碗里面，我习惯这样放啦。",
        "没有碗喔？那放托盘好了。",
        scene=counter,
    )
    assert missing.act == "mismatch", missing.text
    assert told.act == "confirm" and moves(told) == ({7}, {TRAY}), told.text


def test_someone_elses_doing_is_an_aside(session_zh: SessionFactory, counter: SemanticMap) -> None:
    asked, told = talk(
        session_zh, "蓝色的铅笔帮我放到托盘，我孙女要拿去学校用。", "两支就好", scene=counter
    )
    assert asked.act == "ask" and asked.slots == ("Obj_qty",), asked.text
    assert told.act == "confirm" and moves(told) == ({8, 9}, {TRAY}), told.text


@pytest.mark.parametrize(("answer", "objects"), [("右边那个，小的", {5}), ("左边那个，大的", {4})])
def test_a_place_and_a_size_pick_among_those_offered(
    session_zh: SessionFactory, counter: SemanticMap, answer: str, objects: set[int]
) -> None:
    which, told = talk(session_zh, "中间那个白色的杯子，帮我放到盒子里。", answer, scene=counter)
    assert which.act == "mismatch" and which.slots == ("Obj_location",), which.text
    assert told.act == "confirm" and moves(told) == (objects, {BOX}), told.text
