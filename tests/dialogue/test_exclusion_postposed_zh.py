"""An exclusion said with its closing marker only (红丝带以外的丝带, 红的之外的杯子: "the ribbons
other than the red one"): what comes before 以外/之外 is left out, back to 把/将, the verb or a
clause break (issue 9 §2: a word that changes the meaning is never ignored). It was read as a
request for the very thing left out (把红丝带以外的丝带放到篮子里 confirmed moving the red
ribbon), or as a ribbon that is not on the table. Scenes and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, moves, talk

# A sewing table: a red, a blue and a yellow 丝带 (1-3), a white and a red 杯子 (4, 5); a
# green 篮子 (6) at the front right.
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="丝带" color="红色" shape="圆柱体" x="0.40" y="0.20" z="0.665" size="0.08"/>
  <object id="2" name="丝带" color="蓝色" shape="圆柱体" x="0.40" y="0.00" z="0.665" size="0.08"/>
  <object id="3" name="丝带" color="黄色" shape="圆柱体" x="0.40" y="-0.20" z="0.665" size="0.08"/>
  <object id="4" name="杯子" color="白色" shape="圆柱体" x="0.60" y="0.15" z="0.670" size="0.09"/>
  <object id="5" name="杯子" color="红色" shape="圆柱体" x="0.60" y="-0.05" z="0.670" size="0.09"/>
  <object id="6" name="篮子" color="绿色" shape="长方体" x="0.65" y="-0.40" z="0.650" size="0.30"/>
</semantic_map>
"""  # fmt: skip
BASKET = 6


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把红丝带以外的丝带放到篮子里", {2, 3}),
        ("拿红丝带以外的丝带放篮子", {2, 3}),
        ("红色以外的丝带都放进篮子", {2, 3}),
        ("将黄的之外的丝带全部放进篮子", {1, 2}),
        ("白色的以外的杯子放到篮子里", {5}),
    ],
)
def test_what_comes_before_the_closing_marker_is_left_out(
    session_zh: SessionFactory, sewing: SemanticMap, say: str, moved: set[int]
) -> None:
    confirmed(talk(session_zh, say, scene=sewing), moved, BASKET)


def test_an_exclusion_without_a_kind_moves_nothing_unasked(
    session_zh: SessionFactory, sewing: SemanticMap
) -> None:
    # 红丝带以外，都放进篮子: "all but the red ribbon" names no kind for the rest; it is asked,
    # never read as the red ribbon
    reply = talk(session_zh, "红丝带以外，都放进篮子", scene=sewing)[-1]
    assert 1 not in moves(reply)[0], reply.text
