"""Taking back a part of a request (算了，不要积木了，只要绿球), a place with no kind named
(左前方那个, 最左边那个 with a tie), and a compound place after 放到 (放到后面右边那个里面), in
spoken Mandarin (issue 9 §1). Scenes and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# front row (x 0.30): 紫葡萄 1 (left), 香蕉 3, 香蕉 4 (right); middle row (x 0.45): 樱桃 5 (red,
# left, as far left as the grapes), 樱桃 6 (yellow), 积木 8 (blue), 积木 9 (red); back row (x
# 0.60): 绿球 10, 红球 11, 牛奶 12 (right); a green basket left, a white box right, a blue
# tray at the back
_TOYS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="葡萄" color="紫色" shape="椭球" x="0.30" y="0.25" z="0.66" size="0.12"/>
  <object id="3" name="香蕉" color="黄色" shape="圆柱" x="0.30" y="-0.10" z="0.66" size="0.18"/>
  <object id="4" name="香蕉" color="黄色" shape="圆柱" x="0.30" y="-0.28" z="0.66" size="0.18"/>
  <object id="5" name="樱桃" color="红色" shape="球形" x="0.45" y="0.25" z="0.66" size="0.03"/>
  <object id="6" name="樱桃" color="黄色" shape="球形" x="0.45" y="0.12" z="0.66" size="0.03"/>
  <object id="8" name="积木" color="蓝色" shape="箱形" x="0.45" y="-0.15" z="0.66" size="0.05"/>
  <object id="9" name="积木" color="红色" shape="箱形" x="0.45" y="-0.30" z="0.66" size="0.05"/>
  <object id="10" name="球" color="绿色" shape="球形" x="0.60" y="0.20" z="0.66" size="0.07"/>
  <object id="11" name="球" color="红色" shape="球形" x="0.60" y="0.05" z="0.66" size="0.07"/>
  <object id="12" name="牛奶" color="白色" shape="圆柱" x="0.60" y="-0.36" z="0.68" size="0.10"/>
  <object id="14" name="篮子" color="绿色" shape="箱形" x="0.35" y="0.56" z="0.65" size="0.28"/>
  <object id="15" name="盒子" color="白色" shape="箱形" x="0.35" y="-0.56" z="0.65" size="0.28"/>
  <object id="16" name="托盘" color="蓝色" shape="箱形" x="0.80" y="0.00" z="0.65" size="0.30"/>
</semantic_map>
"""
BASKET, BOX, TRAY = 14, 15, 16


@pytest.fixture(scope="module")
def toys() -> SemanticMap:
    return parse_map(_TOYS)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.intention is not None, last.text
    return sorted(o for i in last.intentions for o in i.objects), last.intention.to


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把积木和绿球放到盒子里", "算了，不要积木了，只要绿球"), ([10], BOX)),
        (("把积木和绿球放到盒子里", "算了，积木不要了"), ([10], BOX)),
        (("帮我把积木放到盒子里，绿球放到篮子里", "积木就算了"), ([10], BASKET)),
        (("把积木和绿球放到盒子里", "不要积木了，只要红球"), ([11], BOX)),
        (("把红积木和绿球放到盒子里", "算了，积木不要了"), ([10], BOX)),
        (("把红积木和绿球放到盒子里", "不要绿球了，只要积木"), ([9], BOX)),
        (("把积木放到托盘上", "算了，不要积木了，拿绿球吧"), ([10], TRAY)),
    ],
)
def test_a_part_taken_back_drops_it(
    session_zh: SessionFactory,
    toys: SemanticMap,
    lines: tuple[str, ...],
    moved: tuple[list[int], int],
) -> None:
    """What is taken back is dropped wherever it is in the request (being discussed, still to
    come, being confirmed); 只要 keeps only what it names."""
    replies = talk(session_zh, *lines, scene=toys, learn=False)
    assert replies[-1].act == "confirm", replies[-1].text
    assert _moved(replies) == moved


def test_a_later_part_taken_back_leaves_the_question_asked(
    session_zh: SessionFactory, toys: SemanticMap
) -> None:
    replies = talk(session_zh, "把积木和绿球放到盒子里", "绿球不要了", "两个", scene=toys,
                   learn=False)  # fmt: skip
    assert replies[1].act == "ask" and replies[1].slots == replies[0].slots, replies[1].text
    assert _moved(replies) == ([8, 9], BOX)


@pytest.mark.parametrize(
    "lines",
    [("把积木放到盒子里", "算了，积木不要了"), ("把红积木和绿球放到盒子里", "积木和绿球都不要了")],
)
def test_everything_taken_back_calls_the_task_off(
    session_zh: SessionFactory, toys: SemanticMap, lines: tuple[str, ...]
) -> None:
    replies = talk(session_zh, *lines, scene=toys, learn=False)
    assert replies[-1].intention is None and replies[-1].act == "ask", replies[-1].text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("左前方那个放到篮子里", ([1], BASKET)),
        ("把右前方那个给我放托盘上吧", ([4], TRAY)),
        ("帮我把后面右边那个放到盒子里", ([12], BOX)),
    ],
)
def test_a_place_that_singles_one_out_needs_no_kind(
    session_zh: SessionFactory, toys: SemanticMap, say: str, moved: tuple[list[int], int]
) -> None:
    assert _moved(talk(session_zh, say, scene=toys, learn=False)) == moved


def test_a_tied_superlative_offers_the_tied_ones_and_a_direction_settles_it(
    session_zh: SessionFactory, toys: SemanticMap
) -> None:
    # the grapes (1) and the red cherry (5) are both leftmost: those two are offered
    first, second = talk(session_zh, "最左边那个放到盒子里", "前面那个", scene=toys, learn=False)
    assert first.intention is None and "葡萄" in first.text and "樱桃" in first.text
    assert "香蕉" not in first.text and "球" not in first.text, first.text
    assert _moved([second]) == ([1], BOX)


def test_a_compound_place_after_fangdao_is_the_destination(
    session_zh: SessionFactory, toys: SemanticMap
) -> None:
    first, second = talk(session_zh, "放到后面那个里面", "红球", scene=toys, learn=False)
    assert first.intention is None, first.text
    assert _moved([second]) == ([11], TRAY)
    (r,) = talk(session_zh, "放到左后方那个里面", scene=toys, learn=False)
    assert r.intention is None and r.act == "ask", r.text  # which object, not a ball taken


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把倒数第一排最右边那个放到托盘里", ([12], TRAY)),  # the back row: its right end
        ("倒数第二个香蕉放篮子里", ([3], BASKET)),  # the second from the right end
        ("把积木里倒数第一个放到托盘上", ([9], TRAY)),
        ("从左边数第二把香蕉放盒子里", ([4], BOX)),
    ],
)
def test_counted_from_the_end(
    session_zh: SessionFactory, toys: SemanticMap, say: str, moved: tuple[list[int], int]
) -> None:
    """倒数第二个 / 倒数第一排: counted from the other end (the right, the back)."""
    assert _moved(talk(session_zh, say, scene=toys, learn=False)) == moved
