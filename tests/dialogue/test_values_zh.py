"""Chinese users on maps whose values are English, plural nouns included ("grapes"), and on
the same table with Chinese values (葡萄, 粉色), with sentences of our own (issue 9 §1): the
pantry scenes (purple and green grapes, cherries, a row of pink / red / pink cups, an orange,
a mango; a basket left, a box right, a tray and a bowl both at the back, a lemon in the bowl)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk

SCENES = ("pantry.xml", "pantry_zh.xml")


@pytest.fixture(scope="module", params=SCENES)
def pantry(request: pytest.FixtureRequest) -> SemanticMap:
    return read_map(data_dir() / "scenes" / request.param)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("把绿葡萄放进盒子",), [2], 10),
        (("葡萄都放篮子里",), [1, 2], 9),
        (("我要那串紫色的葡萄，放托盘上",), [1], 11),
        (("樱桃放碗里",), [3], 12),
        (("帮我把紫的那串葡萄搁到篮子里",), [1], 9),
        (("两串葡萄全放盒子里",), [1, 2], 10),
    ],
)
def test_a_plural_map_name_is_the_thing(
    session_zh: SessionFactory,
    pantry: SemanticMap,
    lines: tuple[str, ...],
    moved: list[int],
    to: int,
) -> None:
    *_, r = talk(session_zh, *lines, scene=pantry)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved
    assert r.intention.to == to
    assert "grape" not in r.text and "cherr" not in r.text  # said in Chinese


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("put the green grapes in the box", [2], 10),
        ("put the cherries into the basket", [3], 9),
        ("move the orange to the bowl", [7], 12),
        ("put the red cup on the tray", [5], 11),
        ("put the small pink cup in the box", [6], 10),
    ],
)
def test_english_on_either_map(
    session_en: SessionFactory, pantry: SemanticMap, say: str, moved: list[int], to: int
) -> None:
    (r,) = talk(session_en, say, scene=pantry)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved
    assert r.intention.to == to


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把粉杯子放到篮子里", "大的"), [4]),
        (("粉粉的那个小杯子放盒子里",), [6]),
        (("粉红色的小杯子放篮子里",), [6]),
        (("那个粉的大杯子放进盒子",), [4]),
        (("红杯子放篮子里",), [5]),  # red is not pink
        (("把粉色的杯子都放篮子里",), [4, 6]),
    ],
)
def test_pink_is_not_red(
    session_zh: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...], moved: list[int]
) -> None:
    *_, r = talk(session_zh, *lines, scene=pantry)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved


@pytest.mark.parametrize(
    "say",
    [
        "紫色的香蕉放进盒子",
        "把蓝色的苹果放到篮子里",
        "拿个白色的梨",
        "黑色的西瓜放碗里",
        "绿色的草莓",
    ],
)
def test_neither_the_name_nor_the_colour_asks_for_the_thing(
    session_zh: SessionFactory, pantry: SemanticMap, say: str
) -> None:
    first, second = talk(session_zh, say, "那拿芒果吧", scene=pantry)
    assert first.act == "mismatch" and first.slots[:1] == ("Obj_name",), first
    assert second.explanation is not None, second.text
    assert dict(second.explanation.filled).get("Obj_name") == "mango", second.text


@pytest.mark.parametrize(
    "answer", ["那就那一个", "就这一个吧", "那就桌上那个", "桌子上的那个", "那就一个吧"]
)
def test_that_one_answers_not_enough(
    session_zh: SessionFactory, pantry: SemanticMap, answer: str
) -> None:
    first, r = talk(session_zh, "把两个芒果都放进篮子", answer, scene=pantry)
    assert first.act == "mismatch" and first.slots == ("Obj_qty",)
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [8] and r.intention.to == 9


@pytest.mark.parametrize(
    ("lines", "to"),
    [
        (("把橙子放到后面", "左边那个"), 11),
        (("芒果放后面去", "右边的"), 12),
        (("红杯子放到后面", "托盘"), 11),
        (("把樱桃放后边", "靠右的那个"), 12),
        (("把橙子放到后面", "后面左边那个"), 11),
        (("绿葡萄放到最后面", "碗"), 12),
        (("把橙子放到后面", "蓝色的那个"), 11),
    ],
)
def test_a_place_two_containers_share_asks_between_them(
    session_zh: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...], to: int
) -> None:
    asked, r = talk(session_zh, *lines, scene=pantry)
    assert asked.act == "ask", asked.text
    assert "托盘" in asked.text and "碗" in asked.text
    assert "篮子" not in asked.text and "盒子" not in asked.text  # only the two at the back
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to == to


def test_a_correction_after_the_choice_is_judged_among_all(
    session_zh: SessionFactory, pantry: SemanticMap
) -> None:
    _, r = talk(session_zh, "把橙子放到后面", "不对，放左边的篮子", scene=pantry)
    assert r.intention is not None and r.intention.to == 9
