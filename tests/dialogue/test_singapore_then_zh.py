"""Singapore and Malaysian Mandarin 酱 for 这样 "so, then" (issue 9; heldout36): opening a
clause after another one of the same utterance, before a verb, 把 or an adverb (没有黄色的哦？酱
拿绿色那本啦, 没有碗？酱放托盘啦), it is the connective, and the substitute after it is taken;
opening the utterance, or before a noun, it stays 酱 (a thing's name: 果酱 is the jam).
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a breakfast stall (Chinese-valued): 面包 white 1 and brown 2 at the front, a red 果酱 3 and
#: a yellow 芝士 4 behind them; a brown 篮子 on the left (5), a white 托盘 on the right (6).
_STALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="面包" color="白色" shape="长方体" x="0.31" y="0.12" z="0.66" size="0.07"/>
  <object id="2" name="面包" color="棕色" shape="长方体" x="0.31" y="-0.08" z="0.66" size="0.07"/>
  <object id="3" name="果酱" color="红色" shape="圆柱体" x="0.47" y="0.10" z="0.67" size="0.09"/>
  <object id="4" name="芝士" color="黄色" shape="长方体" x="0.47" y="-0.12" z="0.66" size="0.08"/>
  <object id="5" name="篮子" color="棕色" shape="长方体" x="0.42" y="0.52" z="0.65" size="0.23"/>
  <object id="6" name="托盘" color="白色" shape="长方体" x="0.42" y="-0.52" z="0.65" size="0.25"/>
</semantic_map>
"""
BASKET, TRAY = 5, 6


@pytest.fixture(scope="module")
def stall() -> SemanticMap:
    return parse_map(_STALL)


@pytest.mark.parametrize(
    ("answer", "chosen"),
    [
        ("没有绿色的哦？酱拿棕色那个啦", 2),
        ("没有绿色？酱拿白色那个", 1),
        ("哦，没有绿色的？酱就拿棕色的 lah", 2),
    ],
)
def test_then_after_an_echo_takes_the_substitute(
    session_zh: SessionFactory, stall: SemanticMap, answer: str, chosen: int
) -> None:
    absent, answered = talk(session_zh, "把那个绿色的面包放进托盘", answer, scene=stall)
    assert absent.act == "mismatch" and "Obj_color" in absent.slots, absent.text
    assert moves(answered) == ({chosen}, {TRAY}), answered.text


def test_then_before_ba(session_zh: SessionFactory, stall: SemanticMap) -> None:
    absent, answered = talk(
        session_zh, "把那个蛋糕放进篮子", "哦，没有蛋糕？酱把芝士放进去啦", scene=stall
    )
    assert absent.act == "mismatch" and "Obj_name" in absent.slots, absent.text
    assert moves(answered) == ({4}, {BASKET}), answered.text


def test_then_glued_to_its_verb(session_zh: SessionFactory, stall: SemanticMap) -> None:
    """jieba cuts 酱放 as one word: 这样放."""
    absent, answered = talk(session_zh, "白色的面包放进碗里", "没有碗？酱放篮子啦", scene=stall)
    assert absent.act == "mismatch" and "Des_name" in absent.slots, absent.text
    assert moves(answered) == ({1}, {BASKET}), answered.text


@pytest.mark.parametrize("say", ["果酱放去篮子", "那瓶果酱放进篮子", "把棕色的面包和果酱放进篮子"])
def test_the_jam_stays_the_jam(session_zh: SessionFactory, stall: SemanticMap, say: str) -> None:
    (reply,) = talk(session_zh, say, scene=stall)
    objects, _ = moves(reply)
    assert 3 in objects, reply.text
