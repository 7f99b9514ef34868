"""The kinds of failure heldout6 showed (issue 9 §1), each with sentences of our own on other
scenes: Chinese words for English-valued names the lexicon lacked (罐子 for a jar), 靠/偏 before
a side (the thing's own place, not a landmark called 靠), 来 with a count (a request, not a
question), a container asked about by its colour alone (白色那个里面, "the white one"), and a
how-many question about a kind of container the scene lacks (none, not a loop)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, parse_map, read_map
from tests.dialogue.conftest import SessionFactory, talk

#: English-valued names the lexicon learnt in session 6 (a jar, a kettle, walnuts, lychees …).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="jar" color="brown" shape="cylinder" x="0.35" y="0.20" z="0.68" size="0.11"/>
  <object id="2" name="kettle" color="silver" shape="cylinder" x="0.55" y="0.20" z="0.70" size="0.15"/>
  <object id="3" name="walnut" color="brown" shape="sphere" x="0.35" y="0.00" z="0.64" size="0.035"/>
  <object id="4" name="walnut" color="brown" shape="sphere" x="0.40" y="-0.05" z="0.64" size="0.035"/>
  <object id="5" name="yam" color="red" shape="box" x="0.50" y="-0.15" z="0.66" size="0.12"/>
  <object id="6" name="lychee" color="red" shape="sphere" x="0.30" y="-0.15" z="0.64" size="0.035"/>
  <object id="7" name="lychee" color="red" shape="sphere" x="0.30" y="-0.22" z="0.64" size="0.035"/>
  <object id="8" name="basket" color="brown" shape="box" x="0.42" y="0.45" z="0.65" size="0.28"/>
  <object id="9" name="box" color="white" shape="box" x="0.42" y="-0.45" z="0.65" size="0.28"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


_HELDOUT = Path(__file__).resolve().parents[2] / "data" / "heldout" / "scenes"


def _scene(name: str) -> SemanticMap:
    return read_map(data_dir() / "scenes" / name)


# -- names: a Chinese word for an English-valued name -------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把罐子放到篮子里", [1], 8),
        ("把坛子放进白盒子", [1], 9),  # another word for a jar
        ("拿两个荔枝放盒子里", [6, 7], 9),
        ("红薯放进篮子", [5], 8),  # the map says "yam"
        ("两个核桃都放到盒子里", [3, 4], 9),
    ],
)
def test_chinese_words_name_english_valued_things(
    session_zh: SessionFactory, shelf: SemanticMap, say: str, moved: list[int], to: int
) -> None:
    first, done = talk(session_zh, say, "是的", scene=shelf)
    assert first.act == "confirm", first.text
    assert done.intention is not None
    assert sorted(done.intention.objects) == moved and done.intention.to == to
    assert "jar" not in first.text and "lychee" not in first.text  # worded in Chinese


def test_questions_about_english_valued_things_in_chinese(
    session_zh: SessionFactory, shelf: SemanticMap
) -> None:
    (count,) = talk(session_zh, "桌上有几个核桃？", scene=shelf)
    assert count.act == "inform" and count.answer == {"count": 2}
    (where,) = talk(session_zh, "水壶在哪儿？", scene=shelf)
    assert where.act == "inform" and where.answer == {"objects": [2]}
    (listing,) = talk(session_zh, "桌上有什么？", scene=shelf)
    assert "罐子" in listing.text and "水壶" in listing.text and "jar" not in listing.text


def test_a_word_of_two_kinds_means_the_one_the_scene_has(session_zh: SessionFactory) -> None:
    """罐子 is a jar or a can: on a table with a can (and no jar) it is the can."""
    breakfast = read_map(_HELDOUT / "breakfast.xml")
    first, done = talk(session_zh, "把罐子放到篮子里", "是的", scene=breakfast)
    assert first.act == "confirm", first.text
    assert done.intention is not None and list(done.intention.objects) == [9]


def test_english_still_names_them(session_en: SessionFactory, shelf: SemanticMap) -> None:
    first, done = talk(session_en, "Put the jar in the basket.", "yes", scene=shelf)
    assert done.intention is not None and list(done.intention.objects) == [1], first.text
    (count,) = talk(session_en, "How many lychees are there?", scene=shelf)
    assert count.answer == {"count": 2}


# -- 靠/偏 + a side: the thing's own place ----------------------------------------------------
@pytest.mark.parametrize(
    ("answer", "moved"),
    [
        ("偏右边的那个", 3),  # pears 1 (y 0.10), 2 (y 0.18, back), 3 (y -0.05)
        ("靠后面的那个", 2),
        ("稍微靠左边的", 2),
        ("靠右边的", 3),
        ("偏后面那个", 2),
    ],
)
def test_kao_before_a_side_is_a_place_not_a_landmark(
    session_zh: SessionFactory, answer: str, moved: int
) -> None:
    which, confirm = talk(session_zh, "把那个梨放进托盘", answer, scene=_scene("kitchen.xml"))
    assert which.act == "mismatch"
    assert confirm.act == "confirm", confirm.text  # never "我没看到靠"
    assert confirm.intention is not None and list(confirm.intention.objects) == [moved]


def test_kao_in_a_command_and_a_real_landmark(session_zh: SessionFactory) -> None:
    kitchen = _scene("kitchen.xml")
    (first,) = talk(session_zh, "把靠左边的那个西红柿放进托盘", scene=kitchen)
    assert first.intention is not None and list(first.intention.objects) == [6]
    s = session_zh(scene=kitchen)
    near = s.language.parse("靠近托盘的那个", s.vocab).obj.near
    assert near is not None and near.relation == "beside"  # 靠近 still names a landmark


# -- 来 + a count: a request ------------------------------------------------------------------
def test_lai_with_a_count_is_a_request(session_zh: SessionFactory) -> None:
    stand = _scene("fruit_stand.xml")
    (three,) = talk(session_zh, "来三个柠檬放到白盒子里", scene=stand)
    assert three.intention is not None and sorted(three.intention.objects) == [1, 2, 3]
    (two,) = talk(session_zh, "来两个大橙子放进左边的盒子", scene=stand)
    assert two.intention is not None and sorted(two.intention.objects) == [4, 5]
    assert two.intention.to == 9
    (few,) = talk(session_zh, "来几个橙子", scene=stand)
    assert few.act == "ask" and few.slots == ("Obj_qty",)  # "a few": how many?
    (absent,) = talk(session_zh, "来几个西瓜", scene=stand)
    assert absent.act == "mismatch" and "Obj_name" in absent.slots  # not "there are none"
    (question,) = talk(session_zh, "桌上有几个柠檬", scene=stand)
    assert question.act == "inform" and question.answer == {"count": 3}  # still a question


def test_lai_answered_with_a_replacement(session_zh: SessionFactory) -> None:
    replies = talk(
        session_zh,
        "来几个西瓜",
        "没西瓜？那就柠檬吧",
        "三个都要",
        "白盒子",
        scene=_scene("fruit_stand.xml"),
    )
    last = replies[-1]
    assert last.act == "confirm", [r.text for r in replies]
    assert last.intention is not None and sorted(last.intention.objects) == [1, 2, 3]


# -- a container asked about by its colour alone ------------------------------------------------
def test_the_brown_one_asks_among_the_brown_containers(
    session_en: SessionFactory, session_zh: SessionFactory
) -> None:
    """breakfast: brown boxes 10 (left) and 11 (right), a brown basket 12 with a banana."""
    breakfast = read_map(_HELDOUT / "breakfast.xml")
    which, answer = talk(session_en, "What is in the brown one?", "the basket", scene=breakfast)
    assert which.act == "ask" and not which.text.startswith("Which box")
    assert answer.answer == {"objects": [14]}
    which, answer = talk(session_zh, "棕色那个里面有什么？", "篮子", scene=breakfast)
    assert which.act == "ask" and which.text.count("盒子") == 2 and "篮子" in which.text
    assert answer.answer == {"objects": [14]}  # the colour is the container's, not the banana's


def test_a_colour_only_one_container_has_is_that_container(session_zh: SessionFactory) -> None:
    rows = _scene("rows.xml")  # baskets brown 7 and green 8, an orange box 9
    (inside,) = talk(session_zh, "橙色那个里面有什么？", scene=rows)
    assert inside.act == "inform" and inside.answer == {"objects": []}
    (green,) = talk(session_zh, "绿色的里面有几个？", scene=rows)
    assert green.act == "inform" and green.answer == {"count": 0}


def test_the_white_one_lists_only_white_containers(session_en: SessionFactory) -> None:
    shed = parse_map(_SHELF.replace('name="box" color="white"', 'name="bin" color="brown"'))
    which, answer = talk(session_en, "What is in the brown one?", "the one on the left", scene=shed)
    assert which.act == "ask" and "basket" in which.text and "bin" in which.text
    assert answer.act == "inform" and answer.answer == {"objects": []}


# -- how many in a kind of container the scene lacks -----------------------------------------
@pytest.mark.parametrize(
    ("lang", "say"),
    [
        ("en", "How many apples are in the bowl?"),
        ("en", "How many are in the bucket?"),
        ("en", "how many oranges are there in the tray?"),
        ("zh", "碗里有几个苹果？"),
        ("zh", "桶里有几个？"),
        ("zh", "托盘里面有多少个橙子？"),
    ],
)
def test_how_many_in_a_container_not_here_is_none(
    session_en: SessionFactory, session_zh: SessionFactory, lang: str, say: str
) -> None:
    make = session_en if lang == "en" else session_zh
    (reply,) = talk(make, say, scene=_scene("rows.xml"))
    assert reply.act == "inform" and reply.answer == {"count": 0}, reply.text
    assert ("bowl" in reply.text or "bucket" in reply.text or "tray" in reply.text) or (
        "碗" in reply.text or "桶" in reply.text or "托盘" in reply.text
    )
    assert "平台上没有" not in reply.text  # the container is missing, not the thing counted


def test_how_many_in_a_container_that_is_here_still_counts(session_en: SessionFactory) -> None:
    (reply,) = talk(session_en, "How many apples are in the box?", scene=_scene("rows.xml"))
    assert reply.answer == {"count": 0} and "no apples in the box" in reply.text


# -- a destination told by its colour alone, and a wrong colour for the container asked about -
_SHELF_SCENE = Path(__file__).resolve().parents[2] / "data" / "scenes" / "shelf.xml"


@pytest.mark.parametrize(
    ("lang", "say", "answer", "to"),
    [
        ("en", "Put the kettle in the white one.", "the bowl", 12),
        ("en", "Put the kettle in the white one.", "the one at the back", 12),
        ("en", "Drop the yam into the white one.", "the basket", 11),
        ("zh", "把水壶放到白色那个里面", "后面那个", 12),
        ("zh", "红薯放进白色的那个里", "篮子", 11),
    ],
)
def test_a_destination_told_by_colour_alone_asks_among_those(
    session_en: SessionFactory,
    session_zh: SessionFactory,
    lang: str,
    say: str,
    answer: str,
    to: int,
) -> None:
    """shelf: a white basket 11, a white bowl 12, a black bin 13."""
    make = session_en if lang == "en" else session_zh
    which, confirm = talk(make, say, answer, scene=read_map(_SHELF_SCENE))
    assert which.act == "ask" and "Des_location" in which.slots, which.text
    assert ("basket" in which.text and "bowl" in which.text and "bin" not in which.text) or (
        "篮子" in which.text and "碗" in which.text and "垃圾桶" not in which.text
    )
    assert confirm.intention is not None and confirm.intention.to == to, confirm.text


def test_a_colour_only_one_container_has_is_taken(session_en: SessionFactory) -> None:
    (reply,) = talk(session_en, "Put the kettle in the black one.", scene=read_map(_SHELF_SCENE))
    assert reply.act == "confirm" and reply.intention is not None and reply.intention.to == 13


@pytest.mark.parametrize(
    ("lang", "say", "said"),
    [
        ("en", "What is in the green tray?", "no green tray"),
        ("en", "How many peppers are in the green tray?", "no green tray"),
        ("zh", "绿色的托盘里有什么？", "没有绿托盘"),
    ],
)
def test_a_wrong_colour_for_the_container_asked_about_is_said(
    session_en: SessionFactory, session_zh: SessionFactory, lang: str, say: str, said: str
) -> None:
    """veg_rows (heldout6): a green basket and a red tray; "the green tray" is no tray."""
    veg = read_map(
        Path(__file__).resolve().parents[2] / "data" / "heldout6" / "scenes" / "veg_rows.xml"
    )
    make = session_en if lang == "en" else session_zh
    (reply,) = talk(make, say, scene=veg)
    assert said in reply.text, reply.text


def test_a_new_name_does_not_take_a_colour_word(session_en: SessionFactory) -> None:
    """ "the green onion" is an onion that is green, not the scallion the lexicon now knows."""
    onions = parse_map(_SHELF.replace('name="yam" color="red"', 'name="onion" color="green"'))
    first, done = talk(session_en, "Put the green onion in the box.", "yes", scene=onions)
    assert first.act == "confirm", first.text
    assert done.intention is not None and list(done.intention.objects) == [5]
