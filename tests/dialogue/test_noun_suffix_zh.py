"""A Chinese noun with or without its nominal suffix is one word (issue 9 §1, heldout17): 桶子
is the 桶 the robot itself offers, 盘 the 盘子, 盖儿 the 盖子, wherever CC-CEDICT does not make
the other form a different word (本 "root" is no 本子, a notebook). Sentences and scenes of our
own."""

from __future__ import annotations

import pytest

from sortbot.language.lexicon import Lexicon
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A Chinese-valued kitchen corner: 1 a red apple, 2 a yellow pear, 3 a green lid, 4 a blue
#: notebook; a grey 桶 (5, left) and a white 盘子 (6, right).
_CORNER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="苹果" color="红色" shape="球形" x="0.30" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="梨" color="黄色" shape="球形" x="0.30" y="0.00" z="0.66" size="0.08"/>
  <object id="3" name="盖子" color="绿色" shape="圆柱" x="0.30" y="-0.20" z="0.63" size="0.09"/>
  <object id="4" name="本子" color="蓝色" shape="箱形" x="0.50" y="0.10" z="0.63" size="0.15"/>
  <object id="5" name="桶" color="灰色" shape="圆柱" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="6" name="盘子" color="白色" shape="箱形" x="0.45" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BIN, PLATE = 5, 6


@pytest.fixture(scope="module")
def corner() -> SemanticMap:
    return parse_map(_CORNER)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("梨子拿去桶子里面",), {2}, BIN),  # 梨子 is the file's; 桶子 is not
        (("把红苹果丢进灰色的桶子",), {1}, BIN),
        (("苹果放到盘里",), {1}, PLATE),  # the file has 盘子 only
        (("绿色的盖儿放进桶里",), {3}, BIN),  # 盖儿 for the file's 盖子
        (("梨放哪里呢，放盘儿上面",), {2}, PLATE),
    ],
)
def test_a_suffixed_or_bare_noun_is_the_same_word(
    session_zh: SessionFactory,
    corner: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    confirmed(talk(session_zh, *lines, scene=corner), moved, to)


def test_an_answer_with_the_other_form_names_the_container(
    session_zh: SessionFactory, corner: SemanticMap
) -> None:
    replies = talk(session_zh, "把梨拿走", "桶子。", scene=corner)
    confirmed(replies, {2}, BIN)
    assert "桶子" not in replies[-1].text or "没有" not in replies[-1].text


def test_a_different_word_without_the_suffix_is_said_back(
    session_zh: SessionFactory, corner: SemanticMap
) -> None:
    # 本 is "root; origin; this" in CC-CEDICT, not the notebook 本子 is
    reply = talk(session_zh, "把那本拿到桶子里", scene=corner)[-1]
    assert reply.act != "confirm", reply.text


@pytest.mark.parametrize(
    ("word", "key"),
    [("桶子", "bin"), ("盘", "plate"), ("瓶", "bottle"), ("盖儿", "lid"), ("筐子", "basket")],
)
def test_the_lexicon_knows_both_forms(word: str, key: str) -> None:
    assert key in {c.key for c in Lexicon.load().lookup(word, "zh", "names")}


@pytest.mark.parametrize("word", ["本", "色", "起", "子", "那儿", "点儿"])
def test_a_word_of_its_own_is_no_form_of_a_noun(word: str) -> None:
    # 本 "root", 色 "colour" (色子 is dice), 起 "to rise" (起子 a screwdriver)
    assert Lexicon.load().lookup(word, "zh", "names") == ()
