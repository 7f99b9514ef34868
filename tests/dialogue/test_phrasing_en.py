"""English phrasings found by probing beyond the data sets (issue 9 §1): afterthoughts,
places said with "is", relative clauses, and two directions that combine."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# A small and a big plum side by side; three red cups, two at the front (left and right), one
# at the back a centimetre less to the left than the front-left one; a brown box left and a
# blue box right of one size; a white bowl at the back.
_SHED = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="plum" color="purple" shape="sphere" x="0.30" y="0.20" z="0.65" size="0.05"/>
  <object id="2" name="plum" color="purple" shape="sphere" x="0.30" y="-0.10" z="0.66" size="0.07"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.45" y="0.18" z="0.66" size="0.07"/>
  <object id="4" name="cup" color="red" shape="cylinder" x="0.32" y="0.20" z="0.66" size="0.07"/>
  <object id="5" name="cup" color="red" shape="cylinder" x="0.32" y="-0.25" z="0.66" size="0.07"/>
  <object id="6" name="box" color="brown" shape="box" x="0.42" y="0.45" z="0.65" size="0.25"/>
  <object id="7" name="box" color="blue" shape="box" x="0.42" y="-0.48" z="0.65" size="0.25"/>
  <object id="8" name="bowl" color="white" shape="cylinder" x="0.78" y="0.00" z="0.65" size="0.22"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def shed() -> SemanticMap:
    return parse_map(_SHED)


def _proposed(reply: Reply) -> tuple[list[int], int | None]:
    assert reply.act == "confirm" and reply.intention is not None, reply.text
    return sorted(reply.intention.objects), reply.intention.to


def test_afterthought_size_goes_to_the_noun_it_can_describe(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    # the bowl is one of a kind; "big" tells plums apart
    (reply,) = talk(session_en, "put the plum in the bowl, the big one", scene=shed, learn=False)
    assert _proposed(reply) == ([2], 8)


def test_afterthought_colour_goes_to_the_container_when_only_it_can_have_it(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    first, answer = talk(
        session_en,
        "put the plum in the box, the blue one",
        "the small one",
        scene=shed,
        learn=False,
    )
    assert first.act == "mismatch" and "box" not in first.text  # it asks about the plum only
    assert _proposed(answer) == ([1], 7)


def test_afterthought_that_contradicts_the_place_is_discussed_then_a_place_said_with_is(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    first, answer = talk(
        session_en,
        "drop the plum on the left into the blue box, the big one",
        "the big one's on the right, take that one",
        scene=shed,
        learn=False,
    )
    assert first.act == "mismatch" and "big plum" in first.text
    assert _proposed(answer) == ([2], 7)


def test_place_said_with_is_describes_the_thing_not_the_destination(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    first, answer = talk(
        session_en,
        "put the plum in the brown box",
        "the small one is on the left",
        scene=shed,
        learn=False,
    )
    assert first.act == "mismatch"
    assert _proposed(answer) == ([1], 6)


def test_relative_clause_keeps_the_destination_colour(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    (reply,) = talk(
        session_en, "move the plum that is on the left into the blue box", scene=shed, learn=False
    )
    assert _proposed(reply) == ([1], 7)


def test_two_directions_pick_the_corner_not_the_best_rank_sum(
    session_en: SessionFactory, shed: SemanticMap
) -> None:
    # cup 3 is 13 cm further back than cup 4 and 2 cm less to the left: it is the back left one
    (back_left,) = talk(
        session_en,
        "grab the red cup at the back on the left, into the bowl",
        scene=shed,
        learn=False,
    )
    assert _proposed(back_left) == ([3], 8)
    (front_left,) = talk(session_en, "put the cup front left in the bowl", scene=shed, learn=False)
    assert _proposed(front_left) == ([4], 8)


# -- "the X one and the Y one" answering which objects -----------------------------------------


def test_two_phrases_answering_which_are_each_a_task_of_the_desire(
    session_en: SessionFactory,
) -> None:
    asked, both, done = talk(
        session_en,
        "move two apples to the right basket",
        "the big one and the green one on the right",
        "yes",
        learn=False,
    )
    assert asked.act == "mismatch"
    assert both.act == "confirm" and "first" in both.text and ", then " in both.text
    assert [(i.objects, i.to) for i in both.intentions] == [((1, 4), 7)]  # one container: one
    assert done.act == "execute" and [i.objects for i in done.intentions] == [(1, 4)]


def test_one_of_two_phrases_that_needs_more_is_discussed_first(
    session_en: SessionFactory,
) -> None:
    _, which, both = talk(
        session_en,
        "move two apples to the right basket",
        "the big one and a small red one",
        "the one at the back",
        learn=False,
    )
    assert which.act == "mismatch" and which.intention is None  # which small red apple?
    assert [(i.objects, i.to) for i in both.intentions] == [((1, 3), 7)]


def test_two_phrases_that_both_need_more_are_said_back(session_en: SessionFactory) -> None:
    _, back = talk(
        session_en, "move two apples to the right basket", "a red one and a green one", learn=False
    )
    assert back.act == "ask" and not back.intentions and "a red one and a green one" in back.text


# -- containers one behind the other; a bare correction at confirmation -----------------------


@pytest.fixture(scope="module")
def toys() -> SemanticMap:
    from sortbot import data_dir
    from sortbot.scene import read_map

    return read_map(data_dir() / "scenes" / "toys.xml")  # boxes 9 (front), 10 (back), both left


def test_containers_one_behind_the_other_are_told_by_front_and_back(
    session_en: SessionFactory, toys: SemanticMap
) -> None:
    which, _, _, did = talk(
        session_en,
        "drop the big red ball into a box",
        "the nearer one",
        "yes",
        "what have you done?",
        scene=toys,
        learn=False,
    )
    assert "front box" in which.text and "back box" in which.text and "left" not in which.text
    assert "front box" in did.text


@pytest.mark.parametrize(
    ("first", "change", "moved"),
    [
        ("put the green cube in the back box", "hmm, no, the front one", ([5], 9)),
        ("put the cup into the front box", "no, the far one", ([8], 10)),
        ("put the small red ball in the back box", "no, the big one", ([1], 10)),
        ("put the cup in the back box", "no, not the back one, the one in front", ([8], 9)),
    ],
)
def test_a_bare_change_at_confirmation_is_about_what_it_changes(
    session_en: SessionFactory,
    toys: SemanticMap,
    first: str,
    change: str,
    moved: tuple[list[int], int],
) -> None:
    # one green cube, one cup: "the front one" can only change which box
    _, changed = talk(session_en, first, change, scene=toys, learn=False)
    assert _proposed(changed) == moved


def test_a_bare_colour_no_object_has_is_about_the_container(session_en: SessionFactory) -> None:
    # the plums are purple; "the brown one" at confirmation changes the box
    _, changed = talk(
        session_en,
        "put the small plum in the blue box",
        "the brown one",
        scene=parse_map(_SHED),
        learn=False,
    )
    assert _proposed(changed) == ([1], 6)


@pytest.mark.parametrize(
    ("line", "moved"),
    [
        # "orange" after an ordinal is the fruit: the last one counted from the right
        ("put the last orange in the left box", ([5], 9)),
        ("put the first orange in the left box", ([4], 9)),
    ],
)
def test_an_ordinal_before_a_noun_that_is_also_a_colour(
    session_en: SessionFactory, line: str, moved: tuple[list[int], int]
) -> None:
    from sortbot import data_dir
    from sortbot.scene import read_map

    stand = read_map(data_dir() / "scenes" / "fruit_stand.xml")
    (reply,) = talk(session_en, line, scene=stand, learn=False)
    assert _proposed(reply) == moved


# -- names the lexicon does not list, read through WordNet ------------------------------------

_STALL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="fig" color="purple" shape="sphere" x="0.32" y="0.18" z="0.65" size="0.05"/>
  <object id="2" name="fig" color="green" shape="sphere" x="0.32" y="0.04" z="0.65" size="0.05"/>
  <object id="3" name="apricot" color="orange" shape="sphere" x="0.32" y="-0.10" z="0.65" size="0.05"/>
  <object id="4" name="kumquat" color="orange" shape="sphere" x="0.46" y="0.15" z="0.65" size="0.04"/>
  <object id="5" name="papaya" color="yellow" shape="sphere" x="0.46" y="-0.05" z="0.67" size="0.14"/>
  <object id="6" name="mug" color="white" shape="cylinder" x="0.58" y="0.10" z="0.66" size="0.08"/>
  <object id="7" name="tray" color="black" shape="box" x="0.42" y="0.45" z="0.65" size="0.28"/>
  <object id="8" name="bowl" color="white" shape="cylinder" x="0.42" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""


def test_a_category_covers_names_the_lexicon_does_not_list(session_en: SessionFactory) -> None:
    stall = parse_map(_STALL)
    (reply,) = talk(
        session_en, "put every fruit except the figs on the tray", scene=stall, learn=False
    )
    assert _proposed(reply) == ([3, 4, 5], 7)
    (told,) = talk(session_en, "which fruit do you see?", scene=stall, learn=False)
    assert told.answer == {"objects": [1, 2, 3, 4, 5]}


def test_a_fruit_not_on_the_table_is_not_taken_for_one_sharing_a_colour_name(
    session_en: SessionFactory,
) -> None:
    # WordNet's "peach" and "apricot" are one colour: the peach is missing, not the apricot
    (reply,) = talk(session_en, "put the peach in the bowl", scene=parse_map(_STALL), learn=False)
    assert reply.act == "mismatch" and "peach" in reply.text and reply.intention is None


def test_a_colour_word_of_the_scene_the_lexicon_lacks_is_a_colour(
    session_en: SessionFactory,
) -> None:
    blocks = parse_map(
        """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="block" color="navy" shape="box" x="0.40" y="0.10" z="0.65" size="0.05"/>
  <object id="2" name="block" color="blue" shape="box" x="0.40" y="-0.10" z="0.65" size="0.05"/>
  <object id="3" name="bin" color="grey" shape="box" x="0.42" y="0.45" z="0.65" size="0.28"/>
</semantic_map>
"""
    )
    (navy,) = talk(session_en, "put the navy block in the bin", scene=blocks, learn=False)
    assert _proposed(navy) == ([1], 3)  # "navy" was dropped and the robot asked which block
    (blue,) = talk(session_en, "put the blue block in the bin", scene=blocks, learn=False)
    assert _proposed(blue) == ([2], 3)


# -- a second object said after a whole command goes where the first went ---------------------


@pytest.mark.parametrize(
    ("line", "second"),
    [
        # "at the front" singles out no basket (both stand at one depth): it says which apple
        ("put the big red apple in the left basket and also the small red apple at the front",
         ((2,), 6)),
        ("put the big red apple in the left basket and the small red apple at the front",
         ((2,), 6)),
        ("put the big red apple in the left basket, then the green apple at the back", ((5,), 6)),
        # a place that picks one basket is where the second goes
        ("put the big red apple in the left basket and the green ones on the right", ((4, 5), 7)),
        ("put the big red apple in the left basket and the green ones in the right one",
         ((4, 5), 7)),
    ],
)  # fmt: skip
def test_a_second_object_after_a_whole_command_is_not_lost(
    session_en: SessionFactory, line: str, second: tuple[tuple[int, ...], int]
) -> None:
    s = session_en(learn=False)
    r = s.step(line)
    if r.act == "ask":  # "the green ones": how many may be asked first
        r = s.step("both")
    assert r.act == "confirm" and "first" in r.text, r.text
    # into the same basket: one intention with both (contracts §3); else two, in order
    same = [((1, *second[0]), 6)] if second[1] == 6 else [((1,), 6), second]
    assert [(i.objects, i.to) for i in r.intentions] == same


def test_colour_ones_then_a_place_is_where_they_go(session_en: SessionFactory) -> None:
    (r,) = talk(session_en, "can you put the two green ones on the right", learn=False)
    assert _proposed(r) == ([4, 5], 7)


def test_an_afterthought_that_contradicts_the_phrase_wins(session_en: SessionFactory) -> None:
    # said last, "the small one" replaces "big" (it was dropped and the big apple proposed)
    which, r = talk(
        session_en,
        "put the big red apple in the left basket, the small one",
        "the one at the back",
        learn=False,
    )
    assert which.act == "mismatch" and "small red apples" in which.text
    assert _proposed(r) == ([3], 6)


# -- a fragment right after an answer asks the same question about what it names -------------


@pytest.mark.parametrize(
    ("question", "again", "answer"),
    [
        ("how many balls are there?", "and cubes?", {"count": 3}),
        ("how many red balls are there?", "what about the blue ones?", {"count": 2}),
        ("where is the cup?", "and the bottle?", {"objects": [11]}),
        ("what's in the front box?", "and in the back one?", {"objects": []}),
    ],
)
def test_a_fragment_after_an_answer_asks_it_again(
    session_en: SessionFactory, toys: SemanticMap, question: str, again: str, answer: object
) -> None:
    first, second = talk(session_en, question, again, scene=toys, learn=False)
    assert first.act == "inform"
    assert second.act == "inform" and second.answer == answer, second.text


def test_a_command_after_an_answer_is_a_command(
    session_en: SessionFactory, toys: SemanticMap
) -> None:
    _, r = talk(
        session_en, "how many cubes are there?", "and put the green one in the back box",
        scene=toys, learn=False,
    )  # fmt: skip
    assert _proposed(r) == ([5], 10)


def test_the_biggest_of_several_kinds_is_judged_across_them(session_en: SessionFactory) -> None:
    # each kind comes in one size: "biggest" compares the kinds (the papaya)
    (r,) = talk(
        session_en, "put the biggest fruit in the bowl", scene=parse_map(_STALL), learn=False
    )
    assert _proposed(r) == ([5], 8)


@pytest.mark.parametrize(
    ("task", "answer"),
    [
        ("put the figs on the tray", "none of them"),  # asked how many
        ("put the fig in the bowl", "neither"),  # asked which
        ("put the papaya in the bowl", "forget it"),  # at confirmation
    ],
)
def test_declining_every_choice_calls_the_task_off(
    session_en: SessionFactory, task: str, answer: str
) -> None:
    s = session_en(scene=parse_map(_STALL), learn=False)
    assert s.step(task).act in ("ask", "mismatch", "confirm")
    r = s.step(answer)
    assert r.act == "ask" and not r.intentions and "won't" in r.text, r.text
    assert s.step("yes").act != "execute"  # nothing is left to confirm


def test_none_with_a_new_choice_is_that_choice(session_en: SessionFactory) -> None:
    _, r = talk(
        session_en,
        "put the fig in the bowl",
        "none, the green one",
        scene=parse_map(_STALL),
        learn=False,
    )
    assert _proposed(r) == ([2], 8)


def test_how_many_containers_counts_the_containers(
    session_en: SessionFactory, toys: SemanticMap
) -> None:
    (r,) = talk(session_en, "how many boxes are there?", scene=toys, learn=False)
    assert r.act == "inform" and r.answer == {"count": 2}, r.text


def test_which_container_offers_only_those_of_the_colour_said(session_en: SessionFactory) -> None:
    three = parse_map(
        """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="plum" color="purple" shape="sphere" x="0.40" y="0.00" z="0.65" size="0.05"/>
  <object id="2" name="basket" color="brown" shape="box" x="0.42" y="0.44" z="0.65" size="0.30"/>
  <object id="3" name="basket" color="green" shape="box" x="0.42" y="-0.50" z="0.65" size="0.30"/>
  <object id="4" name="basket" color="green" shape="box" x="0.74" y="0.00" z="0.65" size="0.26"/>
</semantic_map>
"""
    )
    which, r = talk(session_en, "put the plum in the green basket", "the one at the back",
                    scene=three, learn=False)  # fmt: skip
    assert "left basket" not in which.text and which.text.count("basket") == 3, which.text
    assert _proposed(r) == ([1], 4)


def test_a_second_command_into_the_left_one_is_kept(session_en: SessionFactory) -> None:
    # "in the left one" is a container, not where the pears are: the second half was merged
    # into the first and lost
    from sortbot import data_dir
    from sortbot.scene import read_map

    s = session_en(scene=read_map(data_dir() / "scenes" / "market_zh.xml"), learn=False)
    # ("the pears", a definite plural, are both of them)
    r = s.step("put the big red apple in the right basket, and the pears in the left one")
    assert [(i.objects, i.to) for i in r.intentions] == [((1,), 10), ((6, 7), 9)], r.text


def test_what_did_you_do_after_an_undo_says_what_went_back(session_en: SessionFactory) -> None:
    *_, did = talk(
        session_en, "put the big red apple in the left basket", "yes", "put it back", "yes",
        "what did you just do?", learn=False,
    )  # fmt: skip
    assert did.act == "inform" and did.answer == {"objects": [1]} and "back" in did.text


# -- object phrases joined by "and", said alone: a set (issue 9, heldout7) ---------------------


def test_two_counted_phrases_answering_which_are_read_as_a_set(
    session_en: SessionFactory,
) -> None:
    asked, where, parts, done = talk(
        session_en,
        "grab three apples",
        "the two small red ones and the big one",
        "the right basket",
        "yes",
        learn=False,
    )
    assert asked.act == "mismatch"
    assert where.act == "ask" and where.slots[0].startswith("Des_"), where.text
    assert parts.act == "confirm" and "first" in parts.text, parts.text
    assert [(sorted(i.objects), i.to) for i in parts.intentions] == [([1, 2, 3], 7)]
    assert done.act == "execute" and [sorted(i.objects) for i in done.intentions] == [[1, 2, 3]]


def test_two_named_objects_said_alone_are_one_request(session_en: SessionFactory) -> None:
    where, both = talk(
        session_en,
        "the big apple and the small green apple at the back",
        "the right basket",
        learn=False,
    )
    assert where.act == "ask" and where.slots[0].startswith("Des_"), where.text
    assert both.act == "confirm", both.text
    ((objects, to),) = [(sorted(i.objects), i.to) for i in both.intentions]
    assert to == 7 and len(objects) == 2 and objects[0] == 1 and objects[1] in (4, 5)
