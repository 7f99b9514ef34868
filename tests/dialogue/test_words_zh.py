"""Chinese words outside the paper's examples, with sentences of our own (issue 9 §1): names an
English map spells that the lexicon now ties to Chinese (jar 罐子, papaya 木瓜, fig 无花果),
靠/偏/最 before a side (the thing's own place, not a landmark 靠), 来 + a count as a request
(来两个…, 来几个…), and a colour said with 那个里面 (白色那个里面有什么: the white container)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

_SHELF = """<semantic_map frame="robot">
  <object id="1" name="jar" color="brown" shape="cylinder" x="0.30" y="0.22" z="0.68" size="0.11"/>
  <object id="2" name="jar" color="yellow" shape="cylinder" x="0.30" y="0.02" z="0.68" size="0.11"/>
  <object id="3" name="papaya" color="yellow" shape="sphere" x="0.30" y="-0.20" z="0.69" size="0.13"/>
  <object id="4" name="fig" color="purple" shape="sphere" x="0.48" y="0.15" z="0.65" size="0.05"/>
  <object id="5" name="fig" color="purple" shape="sphere" x="0.48" y="-0.05" z="0.65" size="0.05"/>
  <object id="6" name="mug" color="white" shape="cylinder" x="0.48" y="-0.25" z="0.67" size="0.09"/>
  <object id="7" name="basket" color="white" shape="box" x="0.30" y="0.55" z="0.65" size="0.26"/>
  <object id="8" name="box" color="blue" shape="box" x="0.30" y="-0.55" z="0.65" size="0.26"/>
  <object id="9" name="bowl" color="white" shape="cylinder" x="0.70" y="0.00" z="0.65" size="0.20"/>
  <object id="10" name="plum" color="purple" shape="sphere" x="0.70" y="0.00" z="0.65" size="0.05"/>
</semantic_map>"""


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把黄色的罐子放进盒子", [2], 8),
        ("棕色那个罐子放到篮子里", [1], 7),
        ("把木瓜放碗里", [3], 9),
        ("两个无花果都放到盒子里", [4, 5], 8),
        ("帮我把杯子搁篮子里", [6], 7),
        ("罐子都放篮子里", [1, 2], 7),
    ],
)
def test_a_map_noun_the_lexicon_ties_to_chinese(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, moved: list[int], to: int
) -> None:
    (r,) = talk(session_zh, say, scene=shelf)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved
    assert r.intention.to == to
    assert not any(w in r.text for w in ("jar", "papaya", "fig", "mug"))  # said in Chinese


def test_how_many_jars(session_zh: SessionFactory, shelf: SemanticMap) -> None:
    (r,) = talk(session_zh, "桌上有几个罐子？", scene=shelf)
    assert r.act == "inform" and r.answer == {"count": 2}, r.text


@pytest.mark.parametrize(
    ("answer", "moved"),
    [
        ("靠左边的那个", [1]),
        ("靠右边那个", [2]),
        ("最左边的", [1]),
        ("偏右的那个", [2]),
        ("靠左的", [1]),
    ],
)
def test_kao_before_a_side_is_the_things_own_place(
    session_zh: SessionFactory, shelf: SemanticMap, answer: str, moved: list[int]
) -> None:
    first, r = talk(session_zh, "把那个罐子放到篮子里", answer, scene=shelf)
    assert first.act == "mismatch" and "Obj_location" in first.slots, first.text
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == moved


@pytest.mark.parametrize(
    ("lines", "count"),
    [
        (("来两个无花果，放盒子里",), 2),
        (("来一个罐子放篮子里", "黄色的"), 1),
        (("来个木瓜，放碗里",), 1),
        (("再来两个无花果放篮子里",), 2),
    ],
)
def test_lai_with_a_count_is_a_request(
    session_zh: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], count: int
) -> None:
    *_, r = talk(session_zh, *lines, scene=shelf)
    assert r.act == "confirm", r.text
    assert r.intention is not None and len(r.intention.objects) == count


def test_lai_a_few_of_what_is_not_there_is_no_question(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    first, second = talk(session_zh, "来几个茄子", "没茄子？那拿木瓜吧", scene=shelf)
    assert first.act == "mismatch" and "Obj_name" in first.slots, first.text
    assert second.explanation is not None
    assert dict(second.explanation.filled).get("Obj_name") == "papaya", second.text


@pytest.mark.parametrize(
    ("lines", "objects"),
    [
        (("白色那个里面有什么？", "后面那个碗"), [10]),
        (("白色那个里面有什么", "碗"), [10]),
        (("白的那个里面装了什么？", "后面的"), [10]),
        (("那个白色的里面有什么？", "左边那个"), []),
        (("蓝色那个里面有什么？",), []),
    ],
)
def test_a_colour_with_that_one_inside_is_the_containers(
    session_zh: SessionFactory, shelf: SemanticMap, lines: tuple[str, ...], objects: list[int]
) -> None:
    replies = talk(session_zh, *lines, scene=shelf)
    if len(lines) > 1:
        asked = replies[0]
        assert asked.act == "ask" and "篮子" in asked.text and "碗" in asked.text, asked.text
        assert "盒子" not in asked.text  # the blue box is not white
    last = replies[-1]
    assert last.act == "inform", last.text
    assert last.answer == {"objects": objects}


_BAKERY = """<semantic_map frame="robot">
  <object id="1" name="roll" color="brown" shape="ellipsoid" x="0.40" y="0.10" z="0.67" size="0.10"/>
  <object id="2" name="cup" color="white" shape="cylinder" x="0.45" y="-0.10" z="0.67" size="0.09"/>
  <object id="3" name="cup" color="blue" shape="cylinder" x="0.55" y="-0.20" z="0.67" size="0.09"/>
  <object id="4" name="basket" color="white" shape="box" x="0.30" y="0.55" z="0.65" size="0.26"/>
</semantic_map>"""


def test_a_bread_roll_is_mianbao(session_zh: SessionFactory) -> None:
    (r,) = talk(session_zh, "把面包放进篮子", scene=parse_map(_BAKERY))
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [1]
    assert "roll" not in r.text


def test_guoqu_after_the_verb_is_no_object(session_zh: SessionFactory) -> None:
    r = talk(session_zh, "杯子都放过去", "篮子", scene=parse_map(_BAKERY))[-1]
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == [2, 3]


def test_two_things_joined_one_absent_says_the_absent_one(session_zh: SessionFactory) -> None:
    r = talk(session_zh, "我要一个面包跟一个香蕉", scene=parse_map(_BAKERY))[0]
    assert r.act == "mismatch" and "香蕉" in r.text and "没听懂" not in r.text, r.text
    r = talk(
        session_zh,
        "我要一个面包跟一个香蕉",
        "没香蕉就算了，面包吧",
        "篮子",
        scene=parse_map(_BAKERY),
    )[-1]
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [1] and r.intention.to == 4
