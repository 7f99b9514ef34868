"""Kinds of Chinese input seen in heldout22 (issue 9 §1), on a scene and sentences of our own:
a corner of the table said of a container after a Taiwan-style placing verb with 去 (放去左后面的
盒子, 丢去右前方的盒子)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

# four white boxes, one at each corner; between them a row of fruit
_CORNERS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="梨" color="黄色" shape="球形" x="0.45" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="桃子" color="粉色" shape="球形" x="0.45" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="苹果" color="红色" shape="球形" x="0.45" y="-0.20" z="0.66" size="0.08"/>
  <object id="11" name="盒子" color="白色" shape="箱形" x="0.30" y="0.45" z="0.65" size="0.20"/>
  <object id="12" name="盒子" color="白色" shape="箱形" x="0.30" y="-0.45" z="0.65" size="0.20"/>
  <object id="13" name="盒子" color="白色" shape="箱形" x="0.70" y="0.45" z="0.65" size="0.20"/>
  <object id="14" name="盒子" color="白色" shape="箱形" x="0.70" y="-0.45" z="0.65" size="0.20"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def corners() -> SemanticMap:
    return parse_map(_CORNERS)


@pytest.mark.parametrize(
    ("say", "box"),
    [
        ("把梨放去左后面的盒子", 13),
        ("桃子先拿起来，然后放去右后方的盒子", 14),
        ("苹果放去前面右边的盒子里", 12),
        ("把梨子放去左前方那个盒子", 11),
    ],
)
def test_a_corner_after_a_verb_with_qu_is_the_destination(
    session_zh: SessionFactory, corners: SemanticMap, say: str, box: int
) -> None:
    """放去 is a placing verb with its marker: the corner after it says which container, both
    of its directions (not only the side, which leaves two boxes)."""
    (reply,) = talk(session_zh, say, scene=corners, learn=False)
    assert reply.act == "confirm", reply.text
    assert moves(reply)[1] == {box}


# an English-valued art shelf: a big and a small pot (the robot's 锅), a cup, a brush, a box;
# the same shelf with a jar beside the pots
_POTS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pot" color="red" shape="cylinder" x="0.40" y="0.20" z="0.68" size="0.11"/>
  <object id="2" name="pot" color="red" shape="cylinder" x="0.40" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="cup" color="white" shape="cylinder" x="0.40" y="-0.20" z="0.66" size="0.08"/>
  <object id="4" name="paintbrush" color="blue" shape="cylinder" x="0.55" y="0.10" z="0.64" size="0.18"/>
  <object id="11" name="box" color="brown" shape="box" x="0.60" y="-0.40" z="0.65" size="0.25"/>
  {jar}
</semantic_map>
"""
_JAR = '<object id="5" name="jar" color="white" shape="cylinder" x="0.55" y="-0.10" z="0.67" size="0.09"/>'


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把小的颜料罐放到盒子里", {2}),
        ("两个红色的颜料罐都放去盒子里面", {1, 2}),
        ("比较大的那个油漆罐放进盒子", {1}),
    ],
)
def test_a_compound_whose_head_names_nothing_here_is_read_by_its_glosses(
    session_zh: SessionFactory, say: str, moved: set[int]
) -> None:
    """颜料罐 (paint pot) on a table with pots and no jar: the lexicon's 罐 (a jar) names
    nothing there, so the head's CC-CEDICT glosses (罐 "can; jar; pot") say what it is, though
    the robot's own word for a pot is 锅; beside a jar the lexicon's reading stands."""
    (reply,) = talk(session_zh, say, scene=parse_map(_POTS.format(jar="")), learn=False)
    assert reply.act == "confirm", reply.text
    assert moves(reply)[0] == moved
    (jar,) = talk(session_zh, "把颜料罐放到盒子里", scene=parse_map(_POTS.format(jar=_JAR)),
                  learn=False)  # fmt: skip
    assert moves(jar)[0] == {5}, jar.text
