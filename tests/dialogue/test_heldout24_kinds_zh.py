"""Kinds of Chinese input seen in heldout24 (issue 9 §1), on a scene and
sentences of our own: a demonstrative and a measure word jieba glues to the colour after them
(那顶蓝, 那根银: names from its novels); a thing ruled out by a verdict said after it (茶壶不行,
蓝的不行); the side an ordinal counts from said after it (第三个杯子，从右边数)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, moves, talk

# a blue and a red hat, silver and black chopsticks, a teapot (no container); a row of cups,
# green green yellow green from the left; a box front right, a basket front left
_SHOP = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="hat" color="blue" shape="other" x="0.40" y="0.25" z="0.68" size="0.14"/>
  <object id="2" name="hat" color="red" shape="other" x="0.40" y="0.05" z="0.68" size="0.14"/>
  <object id="3" name="chopsticks" color="silver" shape="cylinder" x="0.40" y="-0.15" z="0.66" size="0.20"/>
  <object id="4" name="chopsticks" color="black" shape="cylinder" x="0.40" y="-0.30" z="0.66" size="0.20"/>
  <object id="5" name="teapot" color="white" shape="other" x="0.60" y="0.00" z="0.70" size="0.15"/>
  <object id="6" name="cup" color="green" shape="cylinder" x="0.30" y="0.20" z="0.66" size="0.08"/>
  <object id="7" name="cup" color="green" shape="cylinder" x="0.30" y="0.05" z="0.66" size="0.08"/>
  <object id="8" name="cup" color="yellow" shape="cylinder" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="9" name="cup" color="green" shape="cylinder" x="0.30" y="-0.25" z="0.66" size="0.08"/>
  <object id="11" name="box" color="brown" shape="box" x="0.70" y="-0.45" z="0.65" size="0.25"/>
  <object id="12" name="basket" color="white" shape="box" x="0.70" y="0.45" z="0.65" size="0.25"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def shop() -> SemanticMap:
    return parse_map(_SHOP)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("那顶蓝帽子放进盒子", {1}, 11),
        ("把那根银的放盒子", {3}, 11),
        ("那根银筷子放篮子里", {3}, 12),
        ("那顶蓝的放篮子里", {1}, 12),
    ],
)
def test_a_demonstrative_and_measure_word_glued_to_a_colour_point_at_one(
    session_zh: SessionFactory, shop: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    """jieba's dictionary has 那顶蓝, 那根银 as names (from novels): here they are 那 + a measure
    word + a colour, one thing of that colour, not a word said back or dropped."""
    replies = talk(session_zh, say, scene=shop, learn=False)
    confirmed(replies, moved, to)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把黄杯子放茶壶里", "茶壶不行啊 那放篮子里"), {8}, 12),
        (("把黄杯子放茶壶里", "茶壶不行，放盒子里"), {8}, 11),
        (("帽子放盒子里", "蓝的不行，要红的"), {2}, 11),
    ],
)
def test_a_thing_said_before_a_verdict_is_ruled_out(
    session_zh: SessionFactory,
    shop: SemanticMap,
    lines: tuple[str, ...],
    moved: set[int],
    to: int,
) -> None:
    """茶壶不行 / 蓝的不行: the phrase a no-word judges is what the user does not want, as after
    不要; it is neither the object nor the destination of what follows."""
    replies = talk(session_zh, *lines, scene=shop, learn=False)
    confirmed(replies, moved, to)


def test_a_colour_said_before_bu_yao_is_left_out(
    session_zh: SessionFactory, shop: SemanticMap
) -> None:
    """黑的不要 means what 不要黑的 means: the black chopsticks are not the ones."""
    *_, reply = talk(session_zh, "把筷子放进篮子", "黑的不要", scene=shop, learn=False)
    assert 4 not in moves(reply)[0], reply.text


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("第三个杯子，从右边数，放盒子里", {7}, 11),
        ("第一个杯子从右数 放篮子里", {9}, 12),
        ("第二个杯子，左边数起，放盒子里", {7}, 11),
        ("倒数第一个杯子，从右边数，放盒子里", {6}, 11),
    ],
)
def test_the_side_an_ordinal_counts_from_may_follow_it(
    session_zh: SessionFactory, shop: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    """第三个杯子，从右边数: the count's side said after the ordinal, not a thing called 数 and
    not a destination; 倒数 counts from the other end of it."""
    replies = talk(session_zh, say, scene=shop, learn=False)
    confirmed(replies, moved, to)
