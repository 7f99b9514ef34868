"""A container told by what is not in it, in Chinese (issue 9; heldout40's 空个托盘): 空的桶,
空着的那个, 空桶 (nothing in it), 没有瓶子的那个桶 (none of those), next to 有瓶子的桶 (what is).
Before, 空 was not read and 没有瓶子的 was read as 有瓶子的: the bucket with the bottle."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a bar: a corkscrew 1, a lime 2; buckets left 3 (a bottle 6 in it) and right 4 (empty); a
#: black tray 5 holding a lime 7
_BAR = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="开瓶器" color="银色" shape="box" x="0.45" y="-0.10" z="0.68" size="0.12"/>
  <object id="2" name="青柠" color="绿色" shape="sphere" x="0.45" y="0.10" z="0.65" size="0.05"/>
  <object id="3" name="桶" color="银色" shape="cylinder" x="0.35" y="0.52" z="0.65" size="0.22"/>
  <object id="4" name="桶" color="银色" shape="cylinder" x="0.35" y="-0.52" z="0.65" size="0.22"/>
  <object id="5" name="托盘" color="黑色" shape="box" x="0.75" y="0.40" z="0.65" size="0.30"/>
  <object id="6" name="瓶子" color="绿色" shape="cylinder" x="0.35" y="0.52" z="0.78" size="0.30"/>
  <object id="7" name="青柠" color="绿色" shape="sphere" x="0.75" y="0.40" z="0.68" size="0.05"/>
</semantic_map>
"""
LEFT, RIGHT = 3, 4


@pytest.fixture(scope="module")
def bar() -> SemanticMap:
    return parse_map(_BAR)


@pytest.mark.parametrize(
    ("say", "to"),
    [
        ("把开瓶器放到空的桶里", RIGHT),
        ("开瓶器放空桶里", RIGHT),
        ("开瓶器放到空着的那个桶里", RIGHT),
        ("把开瓶器放到没有瓶子的那个桶里", RIGHT),
        ("把开瓶器放到没装瓶子的桶里", RIGHT),
        ("把开瓶器放到有瓶子的桶里", LEFT),
    ],
)
def test_a_container_told_by_what_is_not_in_it(
    session_zh: SessionFactory, bar: SemanticMap, say: str, to: int
) -> None:
    proposal, done = talk(session_zh, say, "是的", scene=bar)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({1}, {to}), proposal.text


@pytest.mark.parametrize("answer", ["空的那个", "没有瓶子的那个", "空着的"])
def test_which_bucket_answered_by_what_is_not_in_it(
    session_zh: SessionFactory, bar: SemanticMap, answer: str
) -> None:
    question, proposal, done = talk(session_zh, "把开瓶器放到桶里", answer, "是的", scene=bar)
    assert question.act in ("ask", "mismatch"), question.text
    assert moves(done) == ({1}, {RIGHT}), proposal.text


@pytest.mark.parametrize(
    "say", ["没有红的？那就把开瓶器放到左边的桶里", "有空的话把开瓶器放到左边的桶里"]
)
def test_other_uses_of_the_words_are_no_vacancy(
    session_zh: SessionFactory, bar: SemanticMap, say: str
) -> None:
    """没有 of a complaint echoed, 有空 ("when you have time"): nothing about a container."""
    *_, done = talk(session_zh, say, "是的", scene=bar)
    assert moves(done) == ({1}, {LEFT}), done.text


def test_no_empty_container_of_that_kind_is_said_so(
    session_zh: SessionFactory, bar: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "把开瓶器放到空的托盘里", scene=bar)
    assert reply.act != "confirm" and not reply.intentions, reply.text
