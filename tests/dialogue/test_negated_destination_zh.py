"""A destination ruled out (issue 9 §2 negation / exclusion, Chinese), with sentences of our
own on the pantry scene (basket left, box right, tray back left, bowl back right): a negated
placing verb or container is an exclusion of containers, not a question asked again, and 随便 /
哪儿都行 with 除了… leaves those containers out."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk

BASKET, BOX, TRAY, BOWL = 9, 10, 11, 12


@pytest.fixture(scope="module")
def pantry() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "pantry.xml")


@pytest.mark.parametrize(
    ("answer", "not_to"),
    [
        ("不要放篮子里", {BASKET}),
        ("别放左边那个", {BASKET}),
        ("不放红碗里", {BOWL}),
        ("不要放到盒子里", {BOX}),
        ("别放托盘上", {TRAY}),
        ("不要盒子", {BOX}),
    ],
)
def test_a_negated_answer_to_where_leaves_that_container_out(
    session_zh: SessionFactory, pantry: SemanticMap, answer: str, not_to: set[int]
) -> None:
    asked, r = talk(session_zh, "把芒果放好", answer, scene=pantry)
    assert asked.act == "ask" and "Des_name" in asked.slots
    assert r.act in ("confirm", "ask"), r.text
    assert r.text != asked.text and "还需要" not in r.text  # not the same question again
    if r.act == "confirm":
        assert r.intention is not None and r.intention.to not in not_to
        assert "除了" not in r.text  # a container left out is no exclusion of the objects


@pytest.mark.parametrize(
    ("answer", "offered_out"),
    [("别放左边那个", "篮子"), ("不放红碗里", "碗"), ("不要放后面左边那个", "托盘")],
)
def test_a_negated_answer_narrows_the_choice_offered(
    session_zh: SessionFactory, pantry: SemanticMap, answer: str, offered_out: str
) -> None:
    asked, r = talk(session_zh, "把芒果放到容器里", answer, scene=pantry)
    assert asked.act == "ask" and offered_out in asked.text
    assert r.act == "ask" and offered_out not in r.text, r.text


@pytest.mark.parametrize(
    ("lines", "to"),
    [
        (("把橙子放进篮子里", "不要放左边的篮子"), None),
        (("把芒果放到盒子里", "不要放盒子里"), None),
        (("把芒果放到盒子里", "别放盒子，放碗里"), BOWL),
        (("把芒果放到右边", "不对，别放右边那个"), None),
    ],
)
def test_a_destination_ruled_out_at_confirmation_is_replaced(
    session_zh: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...], to: int | None
) -> None:
    first, r = talk(session_zh, *lines, scene=pantry)
    assert first.act == "confirm" and first.intention is not None
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to != first.intention.to
    if to is not None:
        assert r.intention.to == to


@pytest.mark.parametrize(
    ("lines", "not_to"),
    [
        (("把芒果放进去", "除了左边的都行"), {BASKET}),
        (("芒果放哪儿都行，除了左边的",), {BASKET}),
        (("把橙子放起来", "随便，别放碗里就行"), {BOWL}),
        (("把橙子放起来", "除了托盘，放哪都可以"), {TRAY}),
        (("橙子随便放哪都可以，就是别放篮子里",), {BASKET}),
        (("把芒果收起来", "哪个都行，不要右边的"), {BOX}),
    ],
)
def test_any_container_but_those_left_out(
    session_zh: SessionFactory, pantry: SemanticMap, lines: tuple[str, ...], not_to: set[int]
) -> None:
    *_, r = talk(session_zh, *lines, scene=pantry)
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to not in not_to
    assert len(r.intention.objects) == 1  # 都行 is any container, not all the objects


def test_anywhere_is_any_container(session_zh: SessionFactory, pantry: SemanticMap) -> None:
    (r,) = talk(session_zh, "芒果放哪儿都行", scene=pantry)
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [8]
