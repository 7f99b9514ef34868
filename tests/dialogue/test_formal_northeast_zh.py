"""Formal written and north-eastern colloquial Mandarin (issue 9 §1; heldout26): 第二排 is the
table's second row where the kind lies in it (though the kind has another line of its own);
a corner said right after a placing verb (移至左前方的托盘内, 放右后方的托盘) is where things go;
north-eastern 整 puts only where a container or a place follows (整碗里) and otherwise takes
(没蓝的？那整棕的); 随便哪个…都要得 leaves the choice to the robot. Scene and sentences of our
own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A study table, Chinese-valued: front row 棋子 红 1 / 蓝 2 / 红 3; second row 砝码 白 4 / 绿 5 /
# 白 6 and a 橘子 7; back row a green 砝码 8 and a 橡皮 (brown 9). Two black 托盘, left front (10)
# and right back (11); a white 碗 right front (12); a yellow 盒子 left back (13).
_STUDY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="棋子" color="红色" shape="球体" x="0.30" y="0.20" z="0.64" size="0.03"/>
  <object id="2" name="棋子" color="蓝色" shape="球体" x="0.30" y="0.05" z="0.64" size="0.03"/>
  <object id="3" name="棋子" color="红色" shape="球体" x="0.30" y="-0.10" z="0.64" size="0.03"/>
  <object id="4" name="砝码" color="白色" shape="长方体" x="0.46" y="0.22" z="0.65" size="0.04"/>
  <object id="5" name="砝码" color="绿色" shape="长方体" x="0.46" y="0.08" z="0.65" size="0.04"/>
  <object id="6" name="砝码" color="白色" shape="长方体" x="0.46" y="-0.06" z="0.65" size="0.04"/>
  <object id="7" name="橘子" color="橙色" shape="球体" x="0.46" y="-0.22" z="0.66" size="0.07"/>
  <object id="8" name="砝码" color="绿色" shape="长方体" x="0.72" y="0.05" z="0.65" size="0.04"/>
  <object id="9" name="橡皮" color="棕色" shape="长方体" x="0.72" y="-0.12" z="0.64" size="0.05"/>
  <object id="10" name="托盘" color="黑色" shape="长方体" x="0.34" y="0.56" z="0.65" size="0.26"/>
  <object id="11" name="托盘" color="黑色" shape="长方体" x="0.78" y="-0.46" z="0.65" size="0.26"/>
  <object id="12" name="碗" color="白色" shape="圆柱体" x="0.34" y="-0.56" z="0.65" size="0.20"/>
  <object id="13" name="盒子" color="黄色" shape="长方体" x="0.78" y="0.44" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
FRONT_TRAY, BACK_TRAY, BOWL, BOX = 10, 11, 12, 13


@pytest.fixture(scope="module")
def study() -> SemanticMap:
    return parse_map(_STUDY)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("请将第二排的两个白色砝码放入黄色盒子。", {4, 6}, BOX),
        ("第二排从左数第二个砝码放进碗里", {5}, BOWL),
        ("最后一排的砝码放进碗里", {8}, BOWL),
    ],
)
def test_the_tables_row_where_the_kind_lies_in_it(
    session_zh: SessionFactory, study: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=study), moved, to)


@pytest.mark.parametrize(
    ("say", "to"),
    [
        ("请将那个橘子移至左前方的托盘内。", FRONT_TRAY),
        ("那个橘子，放右后方的托盘。", BACK_TRAY),
        ("把那个橘子搁右后方的托盘里", BACK_TRAY),
    ],
)
def test_a_corner_right_after_a_placing_verb_is_where_it_goes(
    session_zh: SessionFactory, study: SemanticMap, say: str, to: int
) -> None:
    confirmed(talk(session_zh, say, scene=study), {7}, to)


def test_a_corner_before_the_verb_still_says_which_object(
    session_zh: SessionFactory, study: SemanticMap
) -> None:
    # 左前方 said of the pieces, before 放: the front-left piece, not a tray
    confirmed(talk(session_zh, "左前方的那颗棋子放到碗里", scene=study), {1}, BOWL)


def test_zheng_puts_where_a_container_follows(
    session_zh: SessionFactory, study: SemanticMap
) -> None:
    confirmed(talk(session_zh, "那个橘子整碗里去。", scene=study), {7}, BOWL)


def test_zheng_takes_a_bare_description(session_zh: SessionFactory, study: SemanticMap) -> None:
    replies = talk(session_zh, "那块黄橡皮。", "没黄的？那整棕的。", "盒子。", scene=study)
    confirmed(replies, {9}, BOX)


def test_any_one_of_them_will_do(session_zh: SessionFactory, study: SemanticMap) -> None:
    replies = talk(session_zh, "拿个红色的棋子", "随便哪个红色的都要得", "碗", scene=study)
    last = replies[-1]
    assert last.act == "confirm", [r.text for r in replies]
    assert last.intention is not None and len(last.intention.objects) == 1, last.text


@pytest.mark.parametrize("say", ["把三颗棋子中间的那颗放进碗里。", "三颗棋子里中间的那颗放进碗里"])
def test_the_one_in_the_middle_of_a_counted_group(
    session_zh: SessionFactory, study: SemanticMap, say: str
) -> None:
    # 三颗棋子 is the group the one is picked from (as with 里), not how many are moved
    confirmed(talk(session_zh, say, scene=study), {2}, BOWL)


def test_an_ordinal_in_a_row_restated_by_what_stands_there(
    session_zh: SessionFactory, study: SemanticMap
) -> None:
    # the eraser is alone of its kind in the back row: the second from the left is counted
    # along the row (a green weight, then the eraser), and it is the eraser
    replies = talk(session_zh, "请将最后一排从左数第二块、即那块棕色橡皮放入碗内。", scene=study)
    confirmed(replies, {9}, BOWL)
