"""Request frames in Chinese (issue 9): a suggestion opener (要不…吧, 要么…吧, 不如…), a wish
said as a condition (要是能…就好了, 如果能…就好了, …就太好了), an unhurried courtesy (有空的时候,
不急) around a plain request ask for the same thing. Before, 要不 was read as 'want not' and
the robot asked what to take, 你看粉色的桃子 ('what do you think: the pink peach …') read
看粉色 as a name, 要么 / 要是 / 如果 were said back as an 'or' or a condition, 太好了
was a thing the table lacked, and 有空的时候 made the basket an empty one. A negated modal
(不应该放, 不该放, 不想放) negates the verb after it: before, 不应该放篮子里 put it into the
basket. 要么…要么… and a real condition (如果…就…) are still said back."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: bookmarks yellow 1 / red 2, a white fan 3; a basket 4 (holding a blue badge 7), a tray 5
#: (holding a green postcard 8), a box 6; a pink peach 9, a silver medallion 10, an orange 11
_COUNTER_ZH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="书签" color="黄色" shape="box" x="0.35" y="0.20" z="0.65" size="0.10"/>
  <object id="2" name="书签" color="红色" shape="box" x="0.35" y="0.00" z="0.65" size="0.10"/>
  <object id="3" name="扇子" color="白色" shape="box" x="0.50" y="-0.10" z="0.66" size="0.14"/>
  <object id="4" name="篮子" color="黄色" shape="box" x="0.70" y="-0.45" z="0.65" size="0.26"/>
  <object id="5" name="托盘" color="白色" shape="box" x="0.75" y="0.45" z="0.65" size="0.30"/>
  <object id="6" name="盒子" color="红色" shape="box" x="0.35" y="0.55" z="0.65" size="0.22"/>
  <object id="7" name="徽章" color="蓝色" shape="cylinder" x="0.70" y="-0.45" z="0.65" size="0.05"/>
  <object id="8" name="明信片" color="绿色" shape="box" x="0.75" y="0.45" z="0.66" size="0.15"/>
  <object id="9" name="桃子" color="粉色" shape="sphere" x="0.55" y="0.15" z="0.67" size="0.07"/>
  <object id="10" name="纪念币" color="银色" shape="cylinder" x="0.55" y="0.30" z="0.65" size="0.05"/>
  <object id="11" name="橙子" color="橙色" shape="sphere" x="0.55" y="-0.30" z="0.67" size="0.08"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER_ZH)


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("要不把黄色的书签放托盘里吧？", 1, 5),
        ("要不白色的扇子放篮子里？", 3, 4),
        ("要么把红色的书签放进盒子吧。", 2, 6),
        ("要不咱们把黄色的书签放到篮子里吧。", 1, 4),
        ("要是能把黄色的书签放到托盘里就好了。", 1, 5),
        ("如果能把白色的扇子放进篮子就好了。", 3, 4),
        ("要是红色的书签能放到盒子里就好了。", 2, 6),
        ("能把黄色的书签放篮子里就太好了。", 1, 4),
        ("如果能把白色的扇子放进托盘，那就太好了。", 3, 5),
        ("有空的时候把黄色的书签放到篮子里。", 1, 4),
        ("不着急，把红色的书签放托盘里。", 2, 5),
        ("方便的时候把白色的扇子放进托盘。", 3, 5),
        ("你看粉色的桃子放篮子里行不行？", 9, 4),
        ("您看银色的纪念币放盒子里怎么样？", 10, 6),
    ],
)
def test_a_framed_request_is_the_request(
    session_zh: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize(
    "say",
    ["黄色的书签不应该放篮子里。", "黄色的书签不该放篮子里。", "黄色的书签不想放篮子里。"],
)
def test_a_negated_modal_negates_the_verb_after_it(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert 4 not in moves(reply)[1], reply.text


@pytest.mark.parametrize(
    ("say", "word"),
    [
        ("要么把黄色的书签放托盘里，要么放篮子里。", "要么"),
        ("如果托盘是空的就把黄色的书签放进去就好了。", "如果"),
        ("要是篮子空着，就把黄色的书签放到篮子里。", "要是"),
        ("如果托盘空着，把白色的扇子放托盘里。", "如果"),
        ("要不然把黄色的书签放托盘里。", "不然"),
    ],
)
def test_either_or_and_a_real_condition_are_still_said_back(
    session_zh: SessionFactory, counter: SemanticMap, say: str, word: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert not reply.intentions and f"“{word}”" in reply.text, reply.text


def test_or_else_after_a_request_moves_nothing(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "放托盘里吧，要不放篮子里。", scene=counter)
    assert not reply.intentions, reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("白色的扇子应该在托盘里。", 3, 5),
        ("我希望红色的书签在篮子里。", 2, 4),
        ("我想让粉色的桃子在盒子里。", 9, 6),
        ("橙子最好在托盘里。", 11, 5),
        ("银色的纪念币应当在右边。", 10, 4),
    ],
)
def test_where_a_thing_should_be_is_where_it_goes(
    session_zh: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """应该 / 最好 / 希望 / 想让 … 在 Y: where the thing is to end up; before, 在 said where it
    is and the robot asked where to put it (or did not know 最好)."""
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize("say", ["黄色的书签在托盘里。", "让我看看黄色的书签在哪里。"])
def test_where_a_thing_is_is_still_no_destination(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert not reply.intentions, reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("我觉得粉色的桃子放盒子里比较好。", 9, 6),
        ("我看粉色的桃子还是放托盘里吧。", 9, 5),
        ("依我看，白色的扇子放篮子里。", 3, 4),
        ("我认为粉色的桃子应该放在篮子里。", 9, 4),
        ("建议把红色的书签放进托盘。", 2, 5),
        ("不妨把黄色的书签放到托盘里。", 1, 5),
        ("你不妨把白色的扇子放进盒子。", 3, 6),
        ("白色的扇子不妨放到篮子里。", 3, 4),
    ],
)
def test_an_opinion_or_a_soft_suggestion_is_the_request(
    session_zh: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """我觉得 / 我看 / 依我看 / 我认为 / 建议 said first open a suggestion (as 你看 does); 不妨
    'might as well' is courtesy, no 不 (before: 不妨把… was a 'no', …不妨放到篮子里 put the fan
    into the other container, 觉得粉色 / 看粉色 asked how many oranges)."""
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize("say", ["我看不见黄色的书签放哪了。", "我觉得不要把黄色的书签放篮子里。"])
def test_seeing_and_a_negated_opinion_stay_what_they_were(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert 4 not in moves(reply)[1], reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("为什么不把黄色的书签放托盘里呢？", 1, 5),
        ("干嘛不把白色的扇子放到篮子里？", 3, 4),
        ("怎么不把粉色的桃子放盒子里？", 9, 6),
        ("你就不能把红色的书签放到托盘里吗？", 2, 5),
        ("是否可以把橙子放到篮子里？", 11, 4),
        ("你介不介意把银色的纪念币放进盒子？", 10, 6),
        ("白色的扇子放托盘里没问题吧？", 3, 5),
        ("如果不介意的话，把黄色的书签放进篮子。", 1, 4),
    ],
)
def test_a_question_that_asks_for_a_move_is_the_request(
    session_zh: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """为什么不 / 干嘛不 / 怎么不 'why not', 你就不能…吗 'can't you just', 是否可以, 介不介意 'do
    you mind', …没问题吧 'that's fine, isn't it', 如果不介意的话 'if you don't mind': the 不 is
    the question's, not the request's (before: 'which things', 是否 / 不介意 were things the
    platform lacked, 如果 was said back)."""
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


@pytest.mark.parametrize(
    "say",
    [
        "你不能把黄色的书签放托盘里。",
        "不能把黄色的书签放托盘里。",
        "为什么没把黄色的书签放托盘里？",
    ],
)
def test_a_prohibition_or_a_complaint_moves_nothing_there(
    session_zh: SessionFactory, counter: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=counter)
    assert 5 not in moves(reply)[1], reply.text


@pytest.mark.parametrize(
    ("say", "thing", "to"),
    [
        ("白色的扇子放右边行吗？", 3, 4),
        ("粉色的桃子放右边行不行？", 9, 4),
        ("橙子放右边行吧。", 11, 4),
    ],
)
def test_ok_asked_after_a_side_is_no_row(
    session_zh: SessionFactory, counter: SemanticMap, say: str, thing: int, to: int
) -> None:
    """…放右边行吗 'on the right, OK?': 右边行 was read as the right row and the robot asked
    where to put it; 行 before 吗 / 不 / 吧 asks whether that is fine."""
    (reply,) = talk(session_zh, say, scene=counter)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({thing}, {to}), reply.text


def test_a_row_said_after_a_side_is_still_a_row(
    session_zh: SessionFactory, counter: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "把左边那一行的书签放进篮子。", scene=counter)
    assert reply.act == "confirm" and moves(reply) == ({1}, {4}), reply.text
