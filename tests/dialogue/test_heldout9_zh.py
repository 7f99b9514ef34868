"""Chinese kinds of failure heldout9 showed (issue 9 §1-§2), each with sentences and a scene of
our own, then the heldout9 episodes themselves.

A container told by its colour alone and closed by 里面 (黑色的那个里面，放红铅笔) is where the
things go: only a container has an inside, even when objects of that colour lie on the table. Chinese
names of the things of a sewing or craft table that is English-valued (扣子, 线轴, 顶针, 丝带,
毛线, 珠子, 别针), understood and said in Chinese, never as the English word. Two kinds joined
by 和 / 跟 and described differently (粉色的橡皮和红铅笔, 把尺子跟小的碗拿走) are two parts of
one request, each with its own colour or size (one phrase would give the first one's colour to
both); a restriction that names one of them (铅笔和尺子，不过只要黑色的铅笔) narrows that part
alone, to every one of those. The object of 把 said with no number (把铅笔放进碗里: definite, and
Chinese marks no number) that several things fit is one of them or several: the robot asks
which one, or how many, and either answer does; without 把 (我要铅笔) it asks how many, as in
the paper. 那双筷子 is one pair (one thing), as 一双 is. A question broken off by a pause and
answered by a command after it (尺子放哪儿呢……放碗里吧) is thinking aloud: the command. One
kind of a request of two kinds taken back (把尺子和橡皮都放进碗里 -> 尺子就算了) leaves the
other, asked about or proposed anew; never the one taken back.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.eval.episodes import Episode, read_episodes
from sortbot.eval.runner import Resources, make_robot
from sortbot.eval.user import play
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_HELDOUT9 = Path(__file__).resolve().parents[2] / "data" / "heldout9"

#: A desk: pencils 1 red, 2 black, 3 black; erasers 4 white, 5 pink; a yellow ruler 6; a
#: black bowl (7, left), a white box (8, right) and a white basket (9, at the back).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="圆柱形" x="0.30" y="0.20" z="0.64" size="0.15"/>
  <object id="2" name="铅笔" color="黑色" shape="圆柱形" x="0.30" y="0.05" z="0.64" size="0.15"/>
  <object id="3" name="铅笔" color="黑色" shape="圆柱形" x="0.30" y="-0.10" z="0.64" size="0.15"/>
  <object id="4" name="橡皮" color="白色" shape="箱形" x="0.45" y="0.15" z="0.64" size="0.04"/>
  <object id="5" name="橡皮" color="粉色" shape="箱形" x="0.45" y="-0.05" z="0.64" size="0.04"/>
  <object id="6" name="尺子" color="黄色" shape="箱形" x="0.45" y="-0.20" z="0.64" size="0.20"/>
  <object id="7" name="碗" color="黑色" shape="圆柱形" x="0.40" y="0.55" z="0.65" size="0.20"/>
  <object id="8" name="盒子" color="白色" shape="箱形" x="0.40" y="-0.55" z="0.65" size="0.26"/>
  <object id="9" name="篮子" color="白色" shape="箱形" x="0.80" y="0.05" z="0.65" size="0.28"/>
</semantic_map>
"""
BOWL, BOX, BASKET = 7, 8, 9


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.fixture(scope="module")
def resources() -> Resources:
    return Resources()


def _episode(ident: str) -> Episode:
    folder = _HELDOUT9.with_name("heldout10") if ident.startswith("h10") else _HELDOUT9
    episodes, bad = read_episodes(folder / "zh.jsonl")
    assert not bad
    return next(e for e in episodes if e.id == ident)


# -- a container told by its colour, closed by 里面 ---------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("黑色的那个里面，放那支红铅笔",), {1}, BOWL),  # black pencils too: 里面 is a container's
        (("黑色那个里头放尺子吧",), {6}, BOWL),
        (("往黑色的那个里面放一块粉色的橡皮",), {5}, BOWL),
    ],
)
def test_a_colour_closed_by_inside_is_the_container(
    session_zh: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, *lines, scene=desk, learn=False), moved, to)


def test_two_containers_of_that_colour_are_asked_about(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    first, answered = talk(
        session_zh, "白色的那个里面，放那把尺子", "盒子", scene=desk, learn=False
    )
    assert first.act == "ask" and set(first.slots) & {"Des_name", "Des_location"}, first.text
    confirmed([answered], {6}, BOX)


def test_a_counted_group_closed_by_inside_is_still_a_partitive(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    """两支黑色的里面左边那支: the pick among the two black pencils, not a black container."""
    replies = talk(session_zh, "两支黑色的里面左边那支放到盒子里", scene=desk, learn=False)
    confirmed(replies, {2}, BOX)


# -- two kinds joined, each described; a restriction of one of them ---------------------------
@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("粉色的橡皮和红铅笔。", "碗"), {5, 1}, BOWL),
        (("把尺子跟红色的铅笔收一下", "盒子"), {6, 1}, BOX),
        (("帮我把白橡皮和尺子拿走吧", "碗"), {4, 6}, BOWL),
        (("红铅笔和白色的橡皮放到盒子里",), {1, 4}, BOX),
    ],
)
def test_two_kinds_each_with_its_own_description(
    session_zh: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, *lines, scene=desk, learn=False), moved, to)


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        (("铅笔和尺子，不过只要黑色的铅笔", "盒子"), {2, 3, 6}, BOX),
        (("把铅笔和橡皮放进碗里，但是只要黑铅笔", "两块都要"), {2, 3, 4, 5}, BOWL),
        (("橡皮跟尺子，可是只要粉的橡皮", "碗"), {5, 6}, BOWL),
    ],
)
def test_a_restriction_narrows_the_kind_it_names(
    session_zh: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int], to: int
) -> None:
    """不过只要黑色的铅笔: every black pencil, and the ruler still wanted."""
    confirmed(talk(session_zh, *lines, scene=desk, learn=False), moved, to)


def test_a_restriction_of_the_only_kind_still_narrows_it(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    confirmed(
        talk(session_zh, "铅笔，不过只要黑铅笔", "盒子", scene=desk, learn=False), {2, 3}, BOX
    )


# -- a kind said with no number: which one, or how many? -------------------------------------
@pytest.mark.parametrize(
    ("answer", "moved"),
    [("红的", {1}), ("三支都要", {1, 2, 3}), ("要两支黑的", {2, 3}), ("最左边那支", {1})],
)
def test_no_number_asks_which_one_or_how_many(
    session_zh: SessionFactory, desk: SemanticMap, answer: str, moved: set[int]
) -> None:
    first, *rest = talk(session_zh, "把铅笔放进碗里", answer, scene=desk, learn=False)
    assert first.act == "ask" and first.slots[0] == "Obj_qty", first.text
    assert {"Obj_color", "Obj_location"} <= set(first.slots), first.slots
    assert "哪" in first.text and "几" in first.text, first.text  # which one, or how many
    confirmed(rest, moved, BOWL)


def test_two_fitting_offer_both(session_zh: SessionFactory, desk: SemanticMap) -> None:
    first, answered = talk(session_zh, "把橡皮放盒子里吧", "粉色那块", scene=desk, learn=False)
    assert first.slots[0] == "Obj_qty" and "两块都要" in first.text, first.text
    confirmed([answered], {5}, BOX)


@pytest.mark.parametrize(
    ("say", "slots"),
    [
        ("把左边的铅笔放进碗里", ("Obj_qty",)),  # a place said: how many of those?
        ("把两支铅笔放进碗里", ("Obj_color", "Obj_location")),  # a number said: which two?
        ("把红铅笔放进碗里", ()),  # one fits: confirmed
        ("把铅笔都放进碗里", ()),
        ("我要铅笔", ("Obj_qty",)),  # no 把: some pencils, how many? (the paper's question)
        ("铅笔放碗里", ("Obj_qty",)),
    ],
)
def test_a_number_place_or_single_fit_asks_no_such_question(
    session_zh: SessionFactory, desk: SemanticMap, say: str, slots: tuple[str, ...]
) -> None:
    (r,) = talk(session_zh, say, scene=desk, learn=False)
    assert r.slots == slots, r.text


#: chopsticks 1 black (left), 2 red (right); a spoon 3; a blue box (4).
_CUTLERY = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="筷子" color="黑色" shape="圆柱形" x="0.35" y="0.15" z="0.63" size="0.22"/>
  <object id="2" name="筷子" color="红色" shape="圆柱形" x="0.35" y="-0.10" z="0.63" size="0.22"/>
  <object id="3" name="勺子" color="白色" shape="箱形" x="0.50" y="0.00" z="0.63" size="0.14"/>
  <object id="4" name="盒子" color="蓝色" shape="箱形" x="0.40" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.mark.parametrize("say", ["把那双筷子放到盒子里", "这双筷子放盒子里"])
def test_that_pair_is_one_thing(session_zh: SessionFactory, say: str) -> None:
    first, answered = talk(session_zh, say, "红的那双", scene=parse_map(_CUTLERY), learn=False)
    assert first.act == "mismatch" and "几" not in first.text, first.text  # which pair?
    confirmed([answered], {2}, 4)


# -- a question thought aloud, then the command -----------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("尺子放哪儿呢……放碗里吧", {6}, BOWL),
        ("尺子放哪个好呢——就放盒子里", {6}, BOX),
        ("粉橡皮放哪里呢...放到碗里", {5}, BOWL),
    ],
)
def test_a_question_thought_aloud_then_the_command(
    session_zh: SessionFactory, desk: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=desk, learn=False), moved, to)


@pytest.mark.parametrize("say", ["尺子放哪儿呢……", "尺子在哪儿？"])
def test_a_question_with_no_command_after_it_is_asked(
    session_zh: SessionFactory, desk: SemanticMap, say: str
) -> None:
    (r,) = talk(session_zh, say, scene=desk, learn=False)
    assert r.act == "inform" and r.answer == {"objects": [6]}, r.text


# -- one kind of two taken back ---------------------------------------------------------------
@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把尺子和橡皮都放进碗里", "尺子就算了"), {4, 5}),
        (("把尺子和橡皮都放进碗里", "橡皮不要了"), {6}),
        (("把尺子和橡皮放进碗里", "尺子算了", "两块都要"), {4, 5}),
        (("尺子跟红铅笔放碗里", "铅笔先不要"), {6}),
    ],
)
def test_one_kind_of_two_taken_back_leaves_the_other(
    session_zh: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int]
) -> None:
    confirmed(talk(session_zh, *lines, scene=desk, learn=False), moved, BOWL)


# -- Chinese names of a craft table's things (English-valued) -------------------------------
#: 1 blue button, 2 yellow button, 3 big red spool, 4 small red spool, 5 silver thimble,
#: 6 green ribbon, 7 grey yarn, 8 white bead, 9 silver pin; a brown box (10, left) and a
#: white tray (11, right).
_CRAFT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="button" color="blue" shape="cylinder" x="0.30" y="0.20" z="0.63" size="0.03"/>
  <object id="2" name="button" color="yellow" shape="cylinder" x="0.30" y="0.05" z="0.63" size="0.03"/>
  <object id="3" name="spool" color="red" shape="cylinder" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="4" name="spool" color="red" shape="cylinder" x="0.45" y="0.20" z="0.65" size="0.04"/>
  <object id="5" name="thimble" color="silver" shape="cylinder" x="0.45" y="0.05" z="0.64" size="0.03"/>
  <object id="6" name="ribbon" color="green" shape="box" x="0.45" y="-0.10" z="0.63" size="0.12"/>
  <object id="7" name="yarn" color="gray" shape="sphere" x="0.60" y="0.15" z="0.67" size="0.09"/>
  <object id="8" name="bead" color="white" shape="sphere" x="0.60" y="0.00" z="0.63" size="0.02"/>
  <object id="9" name="pin" color="silver" shape="box" x="0.60" y="-0.15" z="0.63" size="0.04"/>
  <object id="10" name="box" color="brown" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="11" name="tray" color="white" shape="box" x="0.40" y="-0.55" z="0.65" size="0.30"/>
</semantic_map>
"""
CRAFT_BOX, CRAFT_TRAY = 10, 11


@pytest.fixture(scope="module")
def craft() -> SemanticMap:
    return parse_map(_CRAFT)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把蓝色的纽扣放到盒子里", {1}, CRAFT_BOX),
        ("把那个大线轴放进托盘", {3}, CRAFT_TRAY),
        ("把顶针放盒子里", {5}, CRAFT_BOX),
        ("帮我把丝带放到托盘上", {6}, CRAFT_TRAY),
        ("把毛线团放进盒子里", {7}, CRAFT_BOX),
        ("把那颗珠子放到托盘里", {8}, CRAFT_TRAY),
        ("把别针放盒子里吧", {9}, CRAFT_BOX),
    ],
)
def test_chinese_names_a_craft_table_thing(
    session_zh: SessionFactory, craft: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=craft, learn=False), moved, to)


def test_the_robot_says_craft_things_in_chinese(
    session_zh: SessionFactory, craft: SemanticMap
) -> None:
    """A thing the table lacks (针) is said back in Chinese with what there is, every name in
    Chinese."""
    (r,) = talk(session_zh, "把针放到盒子里", scene=craft, learn=False)
    assert r.act == "mismatch" and "针" in r.text, r.text
    assert not any("a" <= ch.lower() <= "z" for ch in r.text), r.text
    for word in ("扣子", "线轴", "顶针", "丝带", "珠子"):
        assert word in r.text, r.text


# -- the heldout9 and heldout10 episodes -------------------------------------------------------------------
@pytest.mark.parametrize(
    "ident",
    [
        "h9-zh-4-035",
        "h9-zh-3-027",
        "h9-zh-4-011",
        "h10-zh-2-009",
        "h10-zh-2-032",
        "h10-zh-3-009",
        "h10-zh-3-024",
    ],
)
def test_heldout_episode(resources: Resources, ident: str) -> None:
    episode = _episode(ident)
    result = play(episode, make_robot("proposed", episode, resources))
    assert result.correct, result.reason
