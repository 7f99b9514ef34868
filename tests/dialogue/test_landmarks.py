"""Things told by a landmark, through the whole dialogue (issue 9), in both languages, on
``landmarks.xml``: red cups 1 and 3 either side of blue cup 2, yellow pear 4 in front of the
bowl 10 and green pear 5 behind it, lemon 7 between red apples 6 and 8, green apple 9 by the
basket 11."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "landmarks.xml")


def moved(r: Reply) -> tuple[list[int], int]:
    assert r.intention is not None, r.text
    return sorted(r.intention.objects), r.intention.to


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("把碗前面的梨放进篮子里", [4], 11),
        ("碗后面那个梨放到篮子里", [5], 11),
        ("把两个红苹果中间的东西放到碗里", [7], 10),
        ("帮我把离篮子最近的苹果放进碗里", [9], 10),
        ("篮子旁边的那个放到碗里", [9], 10),
        ("把挨着蓝杯子的红杯子都放进篮子", [1, 3], 11),
        ("把柠檬左边的苹果放到篮子里", [6], 11),
    ],
)
def test_zh_a_landmark_tells_the_object(
    session_zh: SessionFactory, table: SemanticMap, say: str, objects: list[int], to: int
) -> None:
    first, done = talk(session_zh, say, "是的", scene=table)
    assert first.act == "confirm", first.text
    assert moved(done) == (objects, to)


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        ("put the pear in front of the bowl into the basket", [4], 11),
        ("the pear behind the bowl goes in the basket", [5], 11),
        ("grab the lemon between the two red apples and put it in the bowl", [7], 10),
        ("put the apple closest to the basket into the bowl", [9], 10),
        ("move the red cup to the left of the blue cup into the basket", [1], 11),
        ("put the cup between the two red cups in the bowl", [2], 10),
        # a landmark said as "one" is another of the object's kind, not the object itself
        ("move the cup to the left of the blue one into the basket", [1], 11),
        ("put the cup between the two red ones in the bowl", [2], 10),
    ],
)
def test_en_a_landmark_tells_the_object(
    session_en: SessionFactory, table: SemanticMap, say: str, objects: list[int], to: int
) -> None:
    first, done = talk(session_en, say, "yes", scene=table)
    assert first.act == "confirm", first.text
    assert moved(done) == (objects, to)


def test_zh_a_landmark_and_a_side_together_answer_which(
    session_zh: SessionFactory, table: SemanticMap
) -> None:
    """heldout4 zh 2-017: 挨着蓝杯子的 is a landmark, not the colour blue."""
    which, confirm = talk(session_zh, "把那个红杯子放碗里", "右边那个，挨着蓝杯子的", scene=table)
    assert which.act == "mismatch" and "Obj_location" in which.slots
    assert confirm.act == "confirm" and "蓝色" not in confirm.text, confirm.text
    assert confirm.intention is not None and list(confirm.intention.objects) == [3]


@pytest.mark.parametrize(
    ("factory", "lines", "said"),
    [
        ("session_zh", ("把挨着水壶的杯子放到碗里", "右边那个"), "水壶"),
        (
            "session_en",
            ("put the pear next to the kettle in the basket", "the green one"),
            "kettle",
        ),
    ],
)
def test_an_unknown_landmark_is_said_back_then_the_answer_decides(
    request: pytest.FixtureRequest,
    table: SemanticMap,
    factory: str,
    lines: tuple[str, str],
    said: str,
) -> None:
    complaint, confirm = talk(request.getfixturevalue(factory), *lines, scene=table)
    assert complaint.act == "mismatch" and said in complaint.text
    assert confirm.act == "confirm", confirm.text


def test_a_tie_to_the_landmark_asks_which(session_en: SessionFactory, table: SemanticMap) -> None:
    """Both red cups are as near the blue cup: the robot asks, it does not pick one."""
    (r,) = talk(session_en, "put the red cup next to the blue cup into the basket", scene=table)
    assert r.act == "mismatch" and "Obj_location" in r.slots, r.text


@pytest.mark.parametrize(
    ("factory", "say", "objects"),
    [
        ("session_zh", "碗旁边有什么", [4, 5]),
        ("session_zh", "篮子旁边的苹果在哪", [9]),
        ("session_en", "what is behind the bowl?", [5]),
        ("session_en", "where is the fruit between the two apples?", [7]),
    ],
)
def test_questions_about_a_landmark(
    request: pytest.FixtureRequest, table: SemanticMap, factory: str, say: str, objects: list[int]
) -> None:
    (r,) = talk(request.getfixturevalue(factory), say, scene=table)
    assert r.act == "inform", r.text
    assert r.answer is not None and sorted(r.answer["objects"]) == objects


@pytest.mark.parametrize(
    ("factory", "say", "text"),
    [
        ("session_zh", "碗旁边有几个梨", "碗旁边有两个梨"),
        ("session_en", "how many pears are next to the bowl?", "two pears next to the bowl"),
    ],
)
def test_a_count_by_a_landmark_says_where(
    request: pytest.FixtureRequest, table: SemanticMap, factory: str, say: str, text: str
) -> None:
    (r,) = talk(request.getfixturevalue(factory), say, scene=table)
    assert r.act == "inform" and r.answer == {"count": 2}
    assert text in r.text, r.text


@pytest.mark.parametrize(
    ("factory", "say", "objects"),
    [
        ("session_zh", "除了碗前面的梨，其他梨都放进篮子", [5]),
        ("session_zh", "除了蓝杯子旁边的，其他杯子都放进碗里", [2]),
        ("session_en", "put all the pears except the one behind the bowl in the basket", [4]),
    ],
)
def test_an_exclusion_told_by_a_landmark(
    request: pytest.FixtureRequest, table: SemanticMap, factory: str, say: str, objects: list[int]
) -> None:
    """The landmark of what is left out is a container: it is looked for in the whole scene."""
    (r,) = talk(request.getfixturevalue(factory), say, scene=table)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == objects


@pytest.mark.parametrize("say", ["碗对面的梨放进篮子", "把碗外面的梨放进篮子"])
def test_a_relation_not_understood_is_said_back(
    session_zh: SessionFactory, table: SemanticMap, say: str
) -> None:
    """对面, 外面: a place the robot cannot judge is said back and nothing moves."""
    (r,) = talk(session_zh, say, scene=table)
    assert r.act == "ask" and r.intention is None
    assert "对面" in r.text or "外面" in r.text, r.text


@pytest.mark.parametrize(
    "say",
    [
        "put the pear opposite the bowl in the basket",
        "put the pear across from the bowl in the basket",
    ],
)
def test_en_a_relation_not_understood_is_said_back(
    session_en: SessionFactory, table: SemanticMap, say: str
) -> None:
    (r,) = talk(session_en, say, scene=table)
    assert r.act == "ask" and r.intention is None
    assert "opposite" in r.text or "across" in r.text, r.text


def test_en_far_side_of_is_behind(session_en: SessionFactory, table: SemanticMap) -> None:
    first, done = talk(
        session_en, "put the pear on the far side of the bowl into the basket", "yes", scene=table
    )
    assert first.act == "confirm", first.text
    assert done.intention is not None and list(done.intention.objects) == [5]


def test_a_landmark_taken_back_is_dropped(session_zh: SessionFactory, table: SemanticMap) -> None:
    """把碗前面的…不对，把柠檬放进碗里: the retracted landmark is no part of the object."""
    (r,) = talk(session_zh, "把碗前面的…不对，把柠檬放进碗里", scene=table)
    assert r.act == "confirm" and "碗前面" not in r.text, r.text
    assert r.intention is not None and list(r.intention.objects) == [7]


def test_a_thing_in_a_container_is_no_landmark(session_zh: SessionFactory) -> None:
    """Two red apples on the table and one in a basket: "between the two red apples" is
    between those on the table."""
    scene = parse_map(
        """<semantic_map frame="robot">
        <object id="1" name="apple" color="red" shape="sphere" x="0.33" y="0.22" z="0.66" size="0.065"/>
        <object id="2" name="apple" color="red" shape="sphere" x="0.33" y="0.02" z="0.66" size="0.065"/>
        <object id="3" name="lemon" color="yellow" shape="sphere" x="0.34" y="0.12" z="0.66" size="0.06"/>
        <object id="4" name="lemon" color="yellow" shape="sphere" x="0.40" y="-0.25" z="0.66" size="0.06"/>
        <object id="5" name="basket" color="green" shape="box" x="0.46" y="-0.47" z="0.65" size="0.28"/>
        <object id="6" name="apple" color="red" shape="sphere" x="0.47" y="-0.48" z="0.66" size="0.065"/>
        </semantic_map>"""
    )
    (r,) = talk(session_zh, "把两个红苹果中间的柠檬放进篮子", scene=scene)
    assert r.intention is not None and list(r.intention.objects) == [3], r.text
