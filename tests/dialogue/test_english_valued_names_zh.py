"""Chinese sessions on tables whose things are named in English and unknown to the lexicon
(issue 9, heldout13): the user's Chinese word finds them, and the robot names them with a
Chinese word for the thing, not for another sense of its English name (枢纽 "hub", 文件
"document", 钳子 "pliers") and never in English."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A workbench of our own: 1-2 orange clamps, 3 a silver hinge, 4 a grey file, 5 a green
#: sprayer, 6 a white cupcake, 7 a pink cupcake; a blue tray (8, left), a red box (9, right).
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="clamp" color="orange" shape="box" x="0.30" y="0.25" z="0.66" size="0.12"/>
  <object id="2" name="clamp" color="orange" shape="box" x="0.30" y="0.10" z="0.66" size="0.12"/>
  <object id="3" name="hinge" color="silver" shape="box" x="0.30" y="-0.05" z="0.65" size="0.08"/>
  <object id="4" name="file" color="grey" shape="box" x="0.30" y="-0.20" z="0.65" size="0.20"/>
  <object id="5" name="sprayer" color="green" shape="cylinder" x="0.50" y="0.20" z="0.68" size="0.15"/>
  <object id="6" name="cupcake" color="white" shape="cylinder" x="0.50" y="0.00" z="0.66" size="0.07"/>
  <object id="7" name="cupcake" color="pink" shape="cylinder" x="0.50" y="-0.20" z="0.66" size="0.07"/>
  <object id="8" name="tray" color="blue" shape="box" x="0.40" y="0.46" z="0.65" size="0.28"/>
  <object id="9" name="box" color="red" shape="box" x="0.40" y="-0.46" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip
TRAY, BOX = 8, 9


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把两个橙色的夹子都放进托盘", {1, 2}, TRAY),
        ("绿色的喷壶放进红盒子", {5}, BOX),
        ("白色的纸杯蛋糕放进托盘吧", {6}, TRAY),
        ("把锉刀放进盒子", {4}, BOX),
        ("合页放进托盘", {3}, TRAY),
    ],
)
def test_the_users_word_finds_the_thing(
    session_zh: SessionFactory, bench: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=bench), moved, to)


def test_the_robot_names_the_things_in_chinese(
    session_zh: SessionFactory, bench: SemanticMap
) -> None:
    (listing,) = talk(session_zh, "桌上有什么？", scene=bench)
    text = listing.text
    for word in ("铰链", "锉刀", "杯子蛋糕"):
        assert word in text, text
    for wrong in ("枢纽", "文件", "钳子", "cupcake", "clamp", "sprayer"):
        assert wrong not in text, text


def test_the_robots_own_word_is_heard_back(session_zh: SessionFactory, bench: SemanticMap) -> None:
    """What the robot calls a thing, the user may say: 杯子蛋糕 and 铰链 stay whole words."""
    confirmed(talk(session_zh, "把粉色的杯子蛋糕放进盒子", scene=bench), {7}, BOX)
    confirmed(talk(session_zh, "把铰链放进托盘", scene=bench), {3}, TRAY)
