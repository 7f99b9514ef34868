"""A destination told by a landmark and pointed back to with 进去 (issue 9 §1, Chinese), with
sentences of our own: 碗旁边的盒子 is the box next to the bowl (it asked which box), said alone
too; 放进去 at confirmation goes ahead; …也放进去 after a move is the same container."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

_TABLE = """<semantic_map frame="robot">
  <object id="1" name="lemon" color="yellow" shape="sphere" x="0.30" y="0.10" z="0.66" size="0.07"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="3" name="pear" color="green" shape="sphere" x="0.45" y="0.00" z="0.66" size="0.08"/>
  <object id="4" name="bowl" color="white" shape="cylinder" x="0.72" y="0.00" z="0.65" size="0.20"/>
  <object id="5" name="box" color="brown" shape="box" x="0.72" y="0.32" z="0.65" size="0.26"/>
  <object id="6" name="box" color="brown" shape="box" x="0.32" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>"""
NEAR_BOWL = 5


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    "lines",
    [
        ("把柠檬放到碗旁边的盒子里",),
        ("柠檬放进碗边上那个盒子",),
        ("柠檬拿起来", "碗旁边的盒子"),
        ("把苹果放好", "放到碗旁边那个盒子里"),
        ("梨搁到挨着碗的盒子里",),
        ("把柠檬放到离碗最近的盒子里",),
    ],
)
def test_a_destination_told_by_a_landmark(
    session_zh: SessionFactory, table: SemanticMap, lines: tuple[str, ...]
) -> None:
    *_, r = talk(session_zh, *lines, scene=table)
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to == NEAR_BOWL


@pytest.mark.parametrize("go", ["放进去", "对，放进去", "放进去吧", "那就放吧"])
def test_jinqu_at_confirmation_goes_ahead(
    session_zh: SessionFactory, table: SemanticMap, go: str
) -> None:
    first, r = talk(session_zh, "把柠檬放到碗旁边的盒子里", go, scene=table)
    assert first.act == "confirm"
    assert r.act == "execute", r.text
    assert r.intention is not None and r.intention.to == NEAR_BOWL


@pytest.mark.parametrize("then", ["苹果也放进去", "把梨也放进去", "再把苹果放进去", "梨也装进去吧"])
def test_jinqu_after_a_move_is_the_same_container(
    session_zh: SessionFactory, table: SemanticMap, then: str
) -> None:
    *_, done, r = talk(session_zh, "把柠檬放到碗旁边的盒子里", "是的", then, scene=table)
    assert done.act == "execute"
    assert r.act == "confirm", r.text
    assert r.intention is not None and r.intention.to == NEAR_BOWL
    assert list(r.intention.objects) != [1]
