"""Beijing 成 "all right" (issue 9, heldout23): 成吗？ and 就成 close a request as 行吗/就行 do,
哪个都成 leaves the choice to the robot as 哪个都行 does, and 成 alone says yes; the 成 of 摆成
"into" is still no tail. Sentences of our own on the tea corner of the erhua tests."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk
from tests.dialogue.test_erhua_zh import _TEA, LEFT, RIGHT


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把蓝杯子放到左边的篮子里，成吗？",), {2}, LEFT),
        (("劳驾，把海绵搁到右边的篮子里头就成",), {6}, RIGHT),
        (("把海绵放篮子里", "左边那个就成了。"), {6}, LEFT),
        (("把大毛巾收了", "搁右边的篮子里就成。"), {4}, RIGHT),
    ],
)
def test_cheng_closes_a_request(
    session_zh: SessionFactory,
    tea: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=tea), moved, to)


def test_any_one_will_do(session_zh: SessionFactory, tea: SemanticMap) -> None:
    last = talk(session_zh, "拿一个红杯子放进右边的篮子", "哪个都成。", scene=tea)[-1]
    assert last.act == "confirm", last.text
    assert len({o for i in last.intentions for o in i.objects} & {1, 3}) == 1, last.text


def test_cheng_alone_says_yes(session_zh: SessionFactory, tea: SemanticMap) -> None:
    last = talk(session_zh, "把蓝杯子放到左边的篮子里", "成", scene=tea)[-1]
    assert last.act == "execute", last.text


@pytest.mark.parametrize("say", ["您受累", "受累了"])
def test_shoulei_is_politeness_not_a_word_to_ask_about(
    session_zh: SessionFactory, tea: SemanticMap, say: str
) -> None:
    reply = talk(session_zh, say, scene=tea)[-1]
    assert "受累" not in reply.text, reply.text
