"""Chinese words for English-valued things CC-CEDICT lacks (issue 9 §1): a lab bench's
microscope slides (载玻片) and cuvettes (比色皿), a toy shelf's rattle (摇铃), said by a user
of an English-valued scene, are the scene's slides, cuvettes and rattle — not "no 载玻片" and a
list of 滑梯; and the nouns of new Chinese-valued tables are counted with their own measure
words, from the lexicon data (一块划粉, 一片拨片, 一把茶夹), not 个. Scenes and sentences of
our own."""

from __future__ import annotations

import pytest

from sortbot.dialogue.wording import Phrase, wording_for
from sortbot.language.lexicon import Lexicon
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# a bench, left to right: slides 1 white, 2 blue; cuvettes 3 purple, 4 white;
# a yellow rattle 5; a tray (6) left, a box (7) right
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="slide" color="white" shape="box" x="0.33" y="0.22" z="0.66" size="0.07"/>
  <object id="2" name="slide" color="blue" shape="box" x="0.33" y="0.06" z="0.66" size="0.07"/>
  <object id="3" name="cuvette" color="purple" shape="box" x="0.48" y="0.21" z="0.65" size="0.04"/>
  <object id="4" name="cuvette" color="white" shape="box" x="0.48" y="0.04" z="0.65" size="0.04"/>
  <object id="5" name="rattle" color="yellow" shape="cylinder" x="0.48" y="-0.16" z="0.68" size="0.10"/>
  <object id="6" name="tray" color="grey" shape="box" x="0.36" y="0.55" z="0.65" size="0.28"/>
  <object id="7" name="box" color="white" shape="box" x="0.36" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("line", "objects", "to"),
    [
        ("把蓝色的载玻片放到托盘里", {2}, 6),
        ("把那块白玻片放进盒子", {1}, 7),
        ("紫色比色皿放到盒子里", {3}, 7),
        ("把摇铃放到托盘里", {5}, 6),
        ("把黄色的拨浪鼓放进盒子", {5}, 7),
    ],
)
def test_a_chinese_word_names_the_english_valued_thing(
    session_zh: SessionFactory, bench: SemanticMap, line: str, objects: set[int], to: int
) -> None:
    replies = talk(session_zh, line, scene=bench, learn=False)
    confirmed(replies, objects, to)


def test_the_bench_is_listed_in_its_own_words(
    session_zh: SessionFactory, bench: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "平台上有什么？", scene=bench, learn=False)
    for said in ("载玻片", "比色皿"):
        assert said in reply.text, reply.text
    assert "滑梯" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("noun", "measure"),
    [("划粉", "块"), ("拨片", "片"), ("茶夹", "把"), ("载玻片", "块"), ("摇铃", "个")],
)
def test_new_nouns_take_the_lexicons_measure_word(noun: str, measure: str) -> None:
    w = wording_for("zh", Lexicon.load())
    assert w.measure(Phrase(None, noun=noun)) == measure
