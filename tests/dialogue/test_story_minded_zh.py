"""What the speaker says of their own mind around a request (我都不懂放哪里了, 我忘了放哪了, 我记
得盒子是红的) is the state they speak in, context like someone's doing: said of nothing on the
table, or neither sorting nor asking, it is left out, and the clause that asks or sorts is the
request (h45-zh-1-041: …，我都不懂放哪里了，白盒子里面有什么东西？ had asked which thing;
h45-zh-2-024: …，我记得碗是红的 had made 记得 said back after the answer). A clause that names a
thing and asks stays the question (我不知道铅笔在哪里？). Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A desk, Chinese-valued: a red pencil (铅笔, 1) on the desk; a white eraser (橡皮, 2) in the
# white box (盒子, 3) on the left; a brown basket (篮子, 4) on the right.
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="圆柱" x="0.30" y="0.05" z="0.61" size="0.02"/>
  <object id="2" name="橡皮" color="白色" shape="箱形" x="0.40" y="0.50" z="0.70" size="0.03"/>
  <object id="3" name="盒子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.66" size="0.26"/>
  <object id="4" name="篮子" color="棕色" shape="箱形" x="0.40" y="-0.50" z="0.65" size="0.28"/>
</semantic_map>
"""
BOX, BASKET = 3, 4


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    "say",
    [
        "我女儿帮我收拾过，我都不懂放哪里了，盒子里面有什么东西？",
        "我忘了放哪了，盒子里有什么？",
    ],
)
def test_not_knowing_is_the_state_asked_in(
    session_zh: SessionFactory, desk: SemanticMap, say: str
) -> None:
    reply = talk(session_zh, say, scene=desk)[-1]
    assert reply.act == "inform" and "橡皮" in reply.text, reply.text


def test_what_the_speaker_remembers_is_no_request(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """There is no brown box; told so, the user takes the white one, and 记得 is no word
    said back."""
    replies = talk(
        session_zh,
        "那支铅笔放进棕色的盒子，我记得盒子是棕色的。",
        "白色的啊？那就白的那个。",
        scene=desk,
    )
    confirmed(replies, {1}, BOX)


def test_a_question_about_a_thing_stays_a_question(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    reply = talk(session_zh, "我不知道铅笔在哪里，你帮我看看？", scene=desk)[-1]
    assert reply.act == "inform" and "铅笔" in reply.text, reply.text
