"""Chinese words for one sense of an English map name and compounds of a served thing (issue 9
§1, seen in heldout22-24), on a scene and sentences of our own: 胡椒研磨器 "pepper mill" for a
map's mill, 卸妆棉 "cotton pad" for its pad, 帐篷钉 "tent peg" for its peg, where the lexicon's
English for the word is headed by the map's name; 番茄酱碟, the ketchup in its dish, where the
table's bowl is only a kind of dish."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# two mills (black, white), two pads (white, pink), two pegs (orange, silver), two dabs of
# ketchup; a blue bowl front right, a brown basket front left
_KIT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mill" color="black" shape="cylinder" x="0.40" y="0.25" z="0.70" size="0.16"/>
  <object id="2" name="mill" color="white" shape="cylinder" x="0.40" y="0.10" z="0.70" size="0.16"/>
  <object id="3" name="pad" color="white" shape="cylinder" x="0.40" y="-0.05" z="0.65" size="0.06"/>
  <object id="4" name="pad" color="pink" shape="cylinder" x="0.40" y="-0.20" z="0.65" size="0.06"/>
  <object id="5" name="peg" color="orange" shape="other" x="0.55" y="0.20" z="0.66" size="0.15"/>
  <object id="6" name="peg" color="silver" shape="other" x="0.55" y="0.00" z="0.66" size="0.15"/>
  <object id="7" name="ketchup" color="red" shape="cylinder" x="0.55" y="-0.20" z="0.65" size="0.05"/>
  <object id="8" name="ketchup" color="red" shape="cylinder" x="0.55" y="-0.30" z="0.65" size="0.05"/>
  <object id="11" name="bowl" color="blue" shape="cylinder" x="0.70" y="-0.45" z="0.65" size="0.22"/>
  <object id="12" name="basket" color="brown" shape="box" x="0.70" y="0.45" z="0.65" size="0.25"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def kit() -> SemanticMap:
    return parse_map(_KIT)


@pytest.mark.parametrize(
    ("say", "moved", "to", "word"),
    [
        ("把黑色的胡椒研磨器放篮子里", {1}, 12, "胡椒研磨器"),
        ("白色的卸妆棉放篮子里", {3}, 12, "卸妆棉"),
        ("粉色的棉片放碗里", {4}, 11, "棉片"),
        ("橙色的帐篷钉放碗里", {5}, 11, "帐篷钉"),
    ],
)
def test_a_word_for_one_sense_of_an_english_name_is_that_thing(
    session_zh: SessionFactory,
    kit: SemanticMap,
    say: str,
    moved: set[int],
    to: int,
    word: str,
) -> None:
    """胡椒研磨器 is a pepper mill, which is a mill: the map's mills, and the robot says the
    user's word back rather than another sense of "mill" (制造厂, a factory)."""
    replies = talk(session_zh, say, scene=kit, learn=False)
    reply = confirmed(replies, moved, to)
    assert word in reply.text


def test_a_word_for_another_thing_is_still_said_back(
    session_zh: SessionFactory, kit: SemanticMap
) -> None:
    """钉子 is a nail, no kind of peg: the pegs are not it."""
    (reply,) = talk(session_zh, "钉子放篮子里", scene=kit, learn=False)
    assert reply.act != "confirm", reply.text
    assert "钉子" in reply.text


def test_a_thing_in_the_dish_it_is_served_in(session_zh: SessionFactory, kit: SemanticMap) -> None:
    """番茄酱碟: the ketchup in its dish; the bowl is only a kind of dish (碟 "dish"), so the
    compound is not the bowl, which is where they go."""
    replies = talk(session_zh, "把两个番茄酱碟放碗里", scene=kit, learn=False)
    confirmed(replies, {7, 8}, 11)
