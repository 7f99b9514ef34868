"""A nameless description taken back by a self-repair that names a thing anew is no part of
the request (h37-zh-3-022: 从右边——不是不是，从左边数第二只珍珠): the count from the left is
read apart from the words, and the side taken back was left behind as where the thing goes (the
robot asked which of the trays on the right, then 'there is no bowl on the right')."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A sewing table of our own: buttons in a row from left (large y) to right, white 1, white 2,
#: red 3, white 4, black 5; a spool 6; two trays on the right, front (20) and back (21), a bowl
#: on the left (22).
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="纽扣" color="白色" shape="圆柱体" x="0.30" y="0.24" z="0.645" size="0.03"/>
  <object id="2" name="纽扣" color="白色" shape="圆柱体" x="0.30" y="0.12" z="0.645" size="0.03"/>
  <object id="3" name="纽扣" color="红色" shape="圆柱体" x="0.30" y="0.00" z="0.645" size="0.03"/>
  <object id="4" name="纽扣" color="白色" shape="圆柱体" x="0.30" y="-0.12" z="0.645" size="0.03"/>
  <object id="5" name="纽扣" color="黑色" shape="圆柱体" x="0.30" y="-0.24" z="0.645" size="0.03"/>
  <object id="6" name="线轴" color="蓝色" shape="圆柱体" x="0.55" y="0.05" z="0.66" size="0.06"/>
  <object id="20" name="托盘" color="黑色" shape="长方体" x="0.33" y="-0.50" z="0.65" size="0.26"/>
  <object id="21" name="托盘" color="黑色" shape="长方体" x="0.75" y="-0.50" z="0.65" size="0.26"/>
  <object id="22" name="碗" color="白色" shape="圆柱体" x="0.34" y="0.50" z="0.65" size="0.20"/>
</semantic_map>
"""  # fmt: skip
BOWL = 22


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


@pytest.mark.parametrize(
    ("first", "moved"),
    [
        ("从右边——不是不是，从左边数第二颗纽扣", {2}),
        ("右边——不对，左边数第二颗纽扣", {2}),
        ("右边——不对，红色的纽扣", {3}),
        ("右边——不对，左边那颗纽扣", {1}),
    ],
)
def test_a_side_taken_back_is_not_where_it_goes(
    session_zh: SessionFactory, sewing: SemanticMap, first: str, moved: set[int]
) -> None:
    where, *_ = replies = talk(session_zh, first, "放到碗里", scene=sewing)
    assert where.act == "ask" and "Des_name" in where.slots, where.text  # where to, not which tray
    confirmed(replies, moved, BOWL)


def test_a_side_restated_without_a_retraction_stays(
    session_zh: SessionFactory, sewing: SemanticMap
) -> None:
    confirmed(talk(session_zh, "右边那颗纽扣放到碗里", scene=sewing), {5}, BOWL)
