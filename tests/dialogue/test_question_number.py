"""Questions keep their number (issue 9 §1): "where is the pear?" with several pears says how
many there are and asks which; a plural question, or an answer that does not narrow the
choice, gets them all."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

_PEARS = """<semantic_map frame="robot">
  <object id="1" name="pear" color="yellow" shape="sphere" x="0.40" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="pear" color="yellow" shape="sphere" x="0.40" y="0.00" z="0.66" size="0.08"/>
  <object id="3" name="pear" color="green" shape="sphere" x="0.40" y="-0.20" z="0.66" size="0.08"/>
  <object id="4" name="bowl" color="white" shape="box" x="0.45" y="0.45" z="0.65" size="0.25"/>
  <object id="5" name="pear" color="yellow" shape="sphere" x="0.45" y="0.45" z="0.66" size="0.08"/>
</semantic_map>"""


@pytest.fixture
def pears() -> SemanticMap:
    return parse_map(_PEARS)


@pytest.mark.parametrize(
    ("lines", "expected"),
    [
        (("梨在哪里", "最右边那个"), [3]),
        (("那个梨放在哪儿了？", "绿色的"), [3]),
        (("梨在什么地方？", "碗里的那个"), [5]),
    ],
)
def test_where_one_of_several_asks_which_zh(
    session_zh: SessionFactory, pears: SemanticMap, lines: tuple[str, ...], expected: list[int]
) -> None:
    first, *_, last = talk(session_zh, *lines, scene=pears)
    assert first.act == "mismatch" and "四个" in first.text
    assert "Obj_location" in first.slots
    assert last.act == "inform" and last.answer == {"objects": expected}


def test_where_one_of_several_asks_which_en(session_en: SessionFactory, pears: SemanticMap) -> None:
    first, last = talk(session_en, "where's the pear?", "the green one", scene=pears)
    assert first.act == "mismatch" and "four" in first.text
    assert last.act == "inform" and last.answer == {"objects": [3]}


def test_plural_where_lists_them_all(session_zh: SessionFactory, pears: SemanticMap) -> None:
    (r,) = talk(session_zh, "梨都在哪儿？", scene=pears)
    assert r.act == "inform" and sorted(r.answer["objects"]) == [1, 2, 3, 5]  # type: ignore[index]
    assert "哪一个" not in r.text


def test_an_answer_that_does_not_narrow_lists_them(
    session_zh: SessionFactory, pears: SemanticMap
) -> None:
    _, r = talk(session_zh, "黄色的梨在哪儿？", "黄色的梨", scene=pears)
    assert r.act == "inform" and sorted(r.answer["objects"]) == [1, 2, 5]  # type: ignore[index]
