"""A thing neither CC-CEDICT nor WordNet knows (nigiri, issue 9, heldout23's sushi bar) is tied to
its Chinese word by the lexicon alone: 握寿司 names the nigiri, and the robot says 握寿司 back,
never the English word. Sentences and an English-valued scene of our own."""

from __future__ import annotations

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: nigiri 1 red, 2 white; a green cup 3; a black box 4.
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="nigiri" color="red" shape="box" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="nigiri" color="white" shape="box" x="0.35" y="-0.05" z="0.66" size="0.07"/>
  <object id="3" name="cup" color="green" shape="cylinder" x="0.50" y="0.05" z="0.67" size="0.08"/>
  <object id="4" name="box" color="black" shape="box" x="0.45" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


def test_wo_shousi_is_the_nigiri(session_zh: SessionFactory) -> None:
    last = confirmed(
        talk(session_zh, "把红色的握寿司放进盒子里", scene=parse_map(_COUNTER)), {1}, 4
    )
    assert "握寿司" in last.text and "nigiri" not in last.text, last.text


def test_the_nigiri_are_named_in_chinese(session_zh: SessionFactory) -> None:
    reply = talk(session_zh, "桌上有什么？", scene=parse_map(_COUNTER))[-1]
    assert "握寿司" in reply.text and "nigiri" not in reply.text, reply.text
