"""A remark about the speaker's own eyes or memory said with 这 (我这眼神儿不行了, 我这记性, issue
9, heldout23) is an aside beside the request, not a thing pointed at: the 这 after 我 points at
nothing on the table. Sentences of our own on the tea corner of the erhua tests."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk
from tests.dialogue.test_erhua_zh import _TEA, LEFT


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


@pytest.mark.parametrize(
    "lines",
    [
        ("我这眼睛不行了，把蓝杯子放到左边的篮子里",),
        ("把蓝杯子放到左边的篮子里。我这记性，老忘事儿。",),
    ],
)
def test_a_remark_with_zhe_is_an_aside(
    session_zh: SessionFactory, tea: SemanticMap, lines: tuple[str, ...]
) -> None:
    confirmed(talk(session_zh, *lines, scene=tea), {2}, LEFT)


def test_a_question_then_a_remark(session_zh: SessionFactory, tea: SemanticMap) -> None:
    reply = talk(session_zh, "毛巾都在哪儿呢？我这眼神儿不行了。", scene=tea)[-1]
    assert reply.act == "inform", reply.text
    assert "毛巾" in reply.text and "眼神" not in reply.text, reply.text
