"""A whole kind taken back in the same breath (issue 9 §2, a word that changes the meaning is
never ignored): 把花瓶和杯子都放进盒子，花瓶不要了 is the cups, both of them; it is no "all but the
vases" — of a request that named only cups (把杯子放进盒子，花瓶不要了) it leaves nothing out and
the number stays open. Said of a category (东西) or with a modifier (中间那个不要) it is still an
exclusion. Scene and sentences of our own."""

from __future__ import annotations

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# two vases (1 blue left, 2 white), two cups (3 red left, 4 green); a box (5) on the right,
# a tray (6) at the back left
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="花瓶" color="蓝色" shape="圆柱体" x="0.31" y="0.21" z="0.70" size="0.15"/>
  <object id="2" name="花瓶" color="白色" shape="圆柱体" x="0.31" y="0.01" z="0.70" size="0.15"/>
  <object id="3" name="杯子" color="红色" shape="圆柱体" x="0.46" y="0.19" z="0.67" size="0.09"/>
  <object id="4" name="杯子" color="绿色" shape="圆柱体" x="0.46" y="-0.01" z="0.67" size="0.09"/>
  <object id="5" name="盒子" color="棕色" shape="长方体" x="0.41" y="-0.46" z="0.65" size="0.30"/>
  <object id="6" name="托盘" color="灰色" shape="长方体" x="0.71" y="0.44" z="0.65" size="0.30"/>
</semantic_map>
"""


def shelf() -> SemanticMap:
    return parse_map(_SHELF)


def test_the_kind_taken_back_leaves_the_other(session_zh: SessionFactory) -> None:
    r = confirmed(talk(session_zh, "把花瓶和杯子都放进盒子，花瓶不要了", scene=shelf()), {3, 4}, 5)
    assert "花瓶" not in r.text, r.text


def test_a_kind_not_asked_for_leaves_the_number_open(session_zh: SessionFactory) -> None:
    r = talk(session_zh, "把杯子放进盒子，花瓶不要了", scene=shelf())[-1]
    assert r.act in ("ask", "mismatch") and "Obj_qty" in r.slots, r.text
    assert "花瓶" not in r.text, r.text


def test_of_everything_it_is_still_all_but_that_kind(session_zh: SessionFactory) -> None:
    confirmed(talk(session_zh, "把东西都放进盒子，花瓶不要了", scene=shelf()), {3, 4}, 5)
