"""What a demanding new Chinese user said on the rows scene (a front row of three red apples,
a back row of a small and a big green apple and an orange; a brown basket left, a green one
right, an orange box at the back), with sentences of our own (issue 9 §1-§2): 第二个 with no
side is counted from the left, 中间那个 / 左边那个 after a noun is one, and two objects joined
by 和 before the verb (把A和B放进盒子) are both moved, not the first alone."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把第二个红苹果放进盒子", [2]),
        ("第一个红苹果放到右边篮子里", [1]),
        ("拿第三个红苹果，放盒子里", [3]),
        ("红苹果中间那个放到左边篮子", [2]),
        ("红苹果里右边那个放盒子里", [3]),
        ("两个青苹果中左边那个放进盒子", [4]),
    ],
)
def test_one_position_is_one_object(
    session_zh: SessionFactory, rows: SemanticMap, say: str, moved: list[int]
) -> None:
    first, done = talk(session_zh, say, "是的", scene=rows)
    assert first.act == "confirm", first.text  # no "how many?"
    assert done.intention is not None and list(done.intention.objects) == moved


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把大青苹果和橙子放进盒子", {5, 6}),
        ("把橙子和大的青苹果放到盒子里", {5, 6}),
        ("大青苹果和橙子放进盒子", {5, 6}),
        ("拿橙子和大的青苹果放盒子里", {5, 6}),
    ],
)
def test_two_objects_joined_before_the_verb_both_move(
    session_zh: SessionFactory, rows: SemanticMap, say: str, moved: set[int]
) -> None:
    (r,) = talk(session_zh, say, scene=rows)
    assert r.act == "confirm", r.text
    every = {i for it in (r.intention, *r.then) if it is not None for i in it.objects}
    assert every == moved, r.text


def test_a_joined_object_that_needs_a_count_is_asked_not_dropped(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    (r,) = talk(session_zh, "把青苹果和橙子放进盒子", scene=rows)
    assert r.act in ("ask", "confirm"), r.text
    assert r.act == "ask" or {6} <= {i for it in (r.intention, *r.then) if it for i in it.objects}


@pytest.mark.parametrize(
    ("lines", "alternatives"),
    [
        (("把红苹果放进篮子", "左边的还是右边的？"), "还是"),
        (("青苹果放进盒子", "大的还是小的"), "还是"),
        (("把苹果放好", "红的还是绿的？"), "还是"),
    ],
)
def test_a_choice_asked_back_acts_on_nothing(
    session_zh: SessionFactory, rows: SemanticMap, lines: tuple[str, ...], alternatives: str
) -> None:
    *_, r = talk(session_zh, *lines, scene=rows)
    assert r.act != "confirm" and r.intention is None, r.text
    assert alternatives in r.text  # the word not understood is said back


@pytest.mark.parametrize(
    ("lines", "to"),
    [
        (("把橙子放进左边的篮子", "等等，还是放盒子里吧"), 9),
        (("把橙子放进盒子", "我还是要放右边篮子"), 8),
    ],
)
def test_haishi_rather_still_works(
    session_zh: SessionFactory, rows: SemanticMap, lines: tuple[str, ...], to: int
) -> None:
    *_, r = talk(session_zh, *lines, scene=rows)
    assert r.act == "confirm" and r.intention is not None and r.intention.to == to, r.text


@pytest.mark.parametrize(
    "lines",
    [
        ("把黄色的苹果放进盒子", "哦不是黄色的，是绿色的", "大的"),
        ("把大的红苹果放进盒子", "不是大的，是小的", "最左边的"),
        ("黄苹果放盒子里", "不对，不是黄的，青的那个大的"),
    ],
)
def test_a_withdrawn_value_is_not_said_as_an_exclusion(
    session_zh: SessionFactory, rows: SemanticMap, lines: tuple[str, ...]
) -> None:
    *_, r = talk(session_zh, *lines, scene=rows)
    assert r.act == "confirm", r.text
    assert "除了" not in r.text, r.text
