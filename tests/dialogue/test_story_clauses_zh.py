"""A request told inside a story (heldout45's chatty old tailor): the clause that sorts is what
the user wants; a person, an adjective, a time or a noun said only in the story around it is no
object, a number there is no count, and a sorting verb there (又拿回来, 拿去磨) no command. A
story clause that names a thing of the table still gives the request its object when the request
names none (那支红铅笔我弟弟借去…，帮我放进篮子), and a word that changes the meaning (不要, 除了)
is read wherever it is said. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A desk, Chinese-valued: pencils (铅笔: red 1, blue 2, red 3), a white eraser (橡皮, 4), a
# yellow ruler (尺子, 5); a box (盒子, 6) on the left, a basket (篮子, 7) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="圆柱" x="0.30" y="0.20" z="0.61" size="0.02"/>
  <object id="2" name="铅笔" color="蓝色" shape="圆柱" x="0.30" y="0.05" z="0.61" size="0.02"/>
  <object id="3" name="铅笔" color="红色" shape="圆柱" x="0.30" y="-0.10" z="0.61" size="0.02"/>
  <object id="4" name="橡皮" color="白色" shape="箱形" x="0.45" y="0.10" z="0.61" size="0.03"/>
  <object id="5" name="尺子" color="黄色" shape="箱形" x="0.45" y="-0.15" z="0.61" size="0.04"/>
  <object id="6" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="7" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 6, 7


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        # a person and an adjective before the request: no 儿子, no 大海, no small thing
        ("我儿子最喜欢蓝色的铅笔，他讲好像大海咯，桌上那支蓝铅笔帮我放进盒子", {2}, BOX),
        # a time and a person in the story: 八点 is no count, 老师 no object
        ("明天早上八点老师要来检查，那块橡皮放去篮子先，是她的嘛", {4}, BASKET),
        # the story after the request
        ("那把尺子放进盒子，我等一下要去买菜，回来再写作业", {5}, BOX),
        # whose it was, and a number of years: the thing is the eraser, 三十 no count
        ("这块橡皮是我阿妈留下来的，用了三十年咯，帮我放进篮子啦", {4}, BASKET),
        # the speaker's own plan after the request, with a verb of taking and a place
        ("那把尺子放进篮子，明天我要带去办公室给同事", {5}, BASKET),
    ],
)
def test_the_story_is_no_request(
    session_zh: SessionFactory, desk: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk), objects, to)


def test_the_story_names_what_the_request_points_at(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """那支蓝铅笔 is said in the story (my brother borrowed it, brought it back again): the
    request names nothing, so it is that pencil; 又拿回来 is the story, no "put it back"."""
    say = "那支蓝铅笔我弟弟借去，昨天又拿回来咯，帮我放进篮子啦"
    confirmed(talk(session_zh, say, scene=desk), {2}, BASKET)


def test_a_meaning_changing_word_in_a_clause_of_its_own_is_read(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """除了红的 opens a clause that sorts nothing: the red pencils are still left out."""
    say = "除了红的，铅笔都放进篮子，红的我要自己用"
    confirmed(talk(session_zh, say, scene=desk), {2}, BASKET)


def test_a_missing_container_in_the_request_is_said_back(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """The story is left out, the request's own word is not: there is no bucket."""
    replies = talk(session_zh, "那把尺子放进桶里，我孙女讲尺子旧咯", scene=desk)
    assert replies[-1].act != "confirm", replies[-1].text
    assert "桶" in replies[-1].text, replies[-1].text
    assert "孙女" not in replies[-1].text, replies[-1].text
