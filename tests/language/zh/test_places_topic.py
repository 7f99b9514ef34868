"""Places said as the topic before a placing verb, and superlative distances from the robot."""

from __future__ import annotations

from tests.language.zh.conftest import vocab

from sortbot.language.zh import ChineseLanguage

ROWS = vocab("apple orange plum basket box", "basket box", "red green orange brown")


def test_a_place_before_a_placing_verb_is_the_object(zh: ChineseLanguage) -> None:
    """左边那个放右边篮子里: the left one goes into the right basket (not the left basket)."""
    p = zh.parse("左边那个放右边篮子里", ROWS)
    assert p.obj.location == "left" and p.qty == 1
    assert (p.dest.name, p.dest.location) == ("basket", "right")
    q = zh.parse("后排左边那个放右边篮子里", ROWS)
    assert (q.obj.row, q.obj.location, q.dest.location) == ("back", "left", "right")


def test_the_nearest_to_the_robot_is_one(zh: ChineseLanguage) -> None:
    assert zh.parse("离我最近的李子放中间篮子", ROWS).qty == 1
    assert zh.parse("最靠近你的苹果", ROWS).qty == 1
    assert zh.parse("离你近一点的苹果", ROWS).qty is None  # a comparative says no number


def test_a_kind_closed_by_li_is_a_group_to_pick_from(zh: ChineseLanguage) -> None:
    """小红苹果里最靠前的那个: the front one of the small red apples, not a container."""
    p = zh.parse("红苹果里最靠前的那个放左边篮子", ROWS)
    assert (p.obj.name, p.obj.color, p.obj.location, p.qty) == ("apple", "red", "front", 1)
    assert (p.dest.name, p.dest.location) == ("basket", "left")
