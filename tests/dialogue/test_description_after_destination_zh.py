"""A description said after the destination with a word the robot cannot read is that
destination's (…放到红垃圾桶里，有害的那个, h39-zh-1-022): the named destination stays, it is
no "the one in the bin"; a 的 right after a place still tells where the thing is."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A Chinese-valued recycling table of our own: a white bulb 1, a yellow battery 2, a red can
#: 3; blue bins front left (20) and back left (21), a red bin back right (22).
_BINS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="灯泡" color="白色" shape="球体" x="0.35" y="0.10" z="0.67" size="0.08"/>
  <object id="2" name="电池" color="黄色" shape="圆柱体" x="0.35" y="-0.10" z="0.66" size="0.06"/>
  <object id="3" name="易拉罐" color="红色" shape="圆柱体" x="0.50" y="0.00" z="0.68" size="0.12"/>
  <object id="20" name="垃圾桶" color="蓝色" shape="圆柱体" x="0.35" y="0.50" z="0.65" size="0.25"/>
  <object id="21" name="垃圾桶" color="蓝色" shape="圆柱体" x="0.75" y="0.50" z="0.65" size="0.25"/>
  <object id="22" name="垃圾桶" color="红色" shape="圆柱体" x="0.75" y="-0.50" z="0.65" size="0.25"/>
</semantic_map>
"""  # fmt: skip
RED_BIN = 22


@pytest.fixture(scope="module")
def bins() -> SemanticMap:
    return parse_map(_BINS)


@pytest.mark.parametrize(
    "say",
    ["那个灯泡，你帮我搁到红垃圾桶里，有害的那个。", "灯泡放到红垃圾桶里，很脏的那个"],
)
def test_an_unread_description_after_the_destination_keeps_it(
    session_zh: SessionFactory, bins: SemanticMap, say: str
) -> None:
    confirmed(talk(session_zh, say, scene=bins), {1}, RED_BIN)


def test_the_one_in_the_bin_is_still_where_it_is(
    session_zh: SessionFactory, bins: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "桌上的那个灯泡放到红垃圾桶里", scene=bins)
    confirmed([reply], {1}, RED_BIN)
