"""What an elderly, talkative user says around a request (issue 9 §1, heldout37), on a
jeweller's bench of our own.

- A remark about the speaker or the robot after the thing is said ("I'm sorry I'm so slow.",
  "— I've been eyeing it since breakfast", "Thank you, you're very patient.") is an aside: the
  thing alone is still the request, and the robot asks where it goes.
- Asked which one, a user who says the robot's question over to themselves, trailing off
  ("which box... the box at the front"), answers with what follows; a question tag of surprise
  ("Four rings, are there? Then the silver one") asks nothing.
- "I've put them down somewhere" tells what was done: nothing to move.
- A courtesy condition said after the request ("…, if you've a moment to spare") is none.
- "not the one in the basket", said of a kind that lies in that basket, is where the one left
  out lies, never where the others go.
- "the bangle then — the big bangle": a "then" before a pause joins no second command.
- "Oh, my eyes, my eyes.": the speaker's own things are no things of the table.
- "I could have sworn it was silver", "It looks blue to me": what the user thought, beside the
  answer, is no more thing wanted.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: three gold rings 1, 2, 3 and a silver ring 4 in a front row (left to right); a big silver
#: bangle 5 and a small one 6, a black loupe 7 behind them; two white boxes on the right, at
#: the front (8) and at the back (9); a red bowl on the left (10); a brown basket at the back
#: (11) holding a gold ring 12 and a small silver bangle 13.
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="ring" color="gold" shape="cylinder" x="0.30" y="0.24" z="0.64" size="0.03"/>
  <object id="2" name="ring" color="gold" shape="cylinder" x="0.30" y="0.10" z="0.64" size="0.03"/>
  <object id="3" name="ring" color="gold" shape="cylinder" x="0.30" y="-0.04" z="0.64" size="0.03"/>
  <object id="4" name="ring" color="silver" shape="cylinder" x="0.30" y="-0.18" z="0.64" size="0.03"/>
  <object id="5" name="bangle" color="silver" shape="cylinder" x="0.46" y="0.20" z="0.66" size="0.08"/>
  <object id="6" name="bangle" color="silver" shape="cylinder" x="0.46" y="0.04" z="0.65" size="0.05"/>
  <object id="7" name="loupe" color="black" shape="cylinder" x="0.46" y="-0.12" z="0.65" size="0.05"/>
  <object id="8" name="box" color="white" shape="box" x="0.32" y="-0.48" z="0.65" size="0.18"/>
  <object id="9" name="box" color="white" shape="box" x="0.62" y="-0.48" z="0.65" size="0.18"/>
  <object id="10" name="bowl" color="red" shape="box" x="0.45" y="0.50" z="0.65" size="0.18"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.70" y="0.30" z="0.65" size="0.20"/>
  <object id="12" name="ring" color="gold" shape="cylinder" x="0.70" y="0.30" z="0.64" size="0.03"/>
  <object id="13" name="bangle" color="silver" shape="cylinder" x="0.72" y="0.26" z="0.65" size="0.05"/>
</semantic_map>
"""
FRONT_BOX, BACK_BOX, BOWL, BASKET = 8, 9, 10, 11


@pytest.fixture(scope="module")
def jeweller() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    "say",
    [
        "Oh, um, the loupe, please, dear. I've finished with it now, thank you.",
        "The black loupe, please, dear. I'm sorry I'm so slow.",
        "The loupe, please, dear — I've been eyeing it since breakfast, I'm ashamed to say.",
        "The black loupe, please. Thank you, you're very patient.",
    ],
)
def test_a_remark_after_the_thing_is_an_aside(
    session_en: SessionFactory, jeweller: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=jeweller)
    assert reply.act == "ask" and "Des_name" in reply.slots, reply.text


def test_the_question_said_over_then_answered(
    session_en: SessionFactory, jeweller: SemanticMap
) -> None:
    replies = talk(
        session_en,
        "The loupe into the white box, please.",
        "Oh, um, which box... the box at the front, please, dear.",
        scene=jeweller,
    )
    assert replies[0].act == "ask", replies[0].text
    assert moves(replies[-1]) == ({7}, {FRONT_BOX}), [r.text for r in replies]
    replies = talk(
        session_en,
        "The gold ring into the bowl, please.",
        "Oh, um, which gold ring... the gold ring on the far left, dear.",
        scene=jeweller,
    )
    assert moves(replies[-1]) == ({1}, {BOWL}), [r.text for r in replies]


def test_a_tag_of_surprise_asks_nothing(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    replies = talk(
        session_en,
        "The ring in the middle of the row, please, into the bowl.",
        "Oh, four rings, are there? Then, um, the silver ring, dear, the silver one.",
        scene=jeweller,
    )
    assert moves(replies[-1]) == ({4}, {BOWL}), [r.text for r in replies]


def test_what_was_done_is_no_request(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    (reply,) = talk(
        session_en,
        "Where are the silver bangles, dear? I've put them down somewhere, I'm sure, but my "
        "memory isn't so good.",
        scene=jeweller,
    )
    assert reply.act == "inform" and "three silver bangles" in reply.text, reply.text


def test_a_courtesy_after_the_request(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    (reply,) = talk(
        session_en,
        "The silver ring into the bowl, please, dear, if you've a moment to spare for an old lady.",
        scene=jeweller,
    )
    assert moves(reply) == ({4}, {BOWL}), reply.text


def test_left_out_where_it_lies(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    (reply,) = talk(
        session_en,
        "The gold rings, dear, not the one in the basket, into the box at the front.",
        scene=jeweller,
    )
    assert moves(reply) == ({1, 2, 3}, {FRONT_BOX}), reply.text
    replies = talk(
        session_en,
        "The small bangle on the bench, dear, not the bangle in the basket.",
        "the bowl",
        scene=jeweller,
    )
    assert replies[0].act == "ask" and "Des_name" in replies[0].slots, replies[0].text
    assert moves(replies[-1]) == ({6}, {BOWL}), [r.text for r in replies]


def test_then_before_a_pause(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    replies = talk(
        session_en,
        "The purple bangle into the bowl, please.",
        "Oh, not purple? Well, the silver bangle then — the big silver bangle.",
        scene=jeweller,
    )
    assert moves(replies[-1]) == ({5}, {BOWL}), [r.text for r in replies]


def test_the_speakers_own_are_no_things(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    replies = talk(
        session_en,
        "The green ring into the bowl, please.",
        "Not green? Oh, my eyes, my eyes. The silver ring, then, dear.",
        scene=jeweller,
    )
    assert moves(replies[-1]) == ({4}, {BOWL}), [r.text for r in replies]


def test_the_very_end_on_the_right(session_en: SessionFactory, jeweller: SemanticMap) -> None:
    (reply,) = talk(
        session_en, "The gold ring at the very end on the right into the bowl.", scene=jeweller
    )
    assert moves(reply) == ({3}, {BOWL}), reply.text


@pytest.mark.parametrize(
    ("first", "then"),
    [
        (
            "The silver loupe into the bowl, please.",
            "Oh, it's black? I could have sworn it was silver... well, the loupe anyway, the "
            "black loupe.",
        ),
        (
            "The loupe into the blue bowl, please.",
            "Oh, red, is it? It looks blue to me. Well, that bowl, dear, the red bowl.",
        ),
    ],
)
def test_what_the_user_thought_is_an_aside(
    session_en: SessionFactory, jeweller: SemanticMap, first: str, then: str
) -> None:
    replies = talk(session_en, first, then, scene=jeweller)
    assert moves(replies[-1]) == ({7}, {BOWL}), [r.text for r in replies]


@pytest.mark.parametrize(
    ("answer", "to"), [("white box, front.", FRONT_BOX), ("white box, back", BACK_BOX)]
)
def test_a_coloured_container_then_its_place(
    session_en: SessionFactory, jeweller: SemanticMap, answer: str, to: int
) -> None:
    """(heldout38: "grey tray, right." answering "where?" looped on "which tray?": the place
    said after a container that has a colour was taken for the object's)"""
    replies = talk(session_en, "Put the loupe away.", answer, scene=jeweller)
    assert moves(replies[-1]) == ({7}, {to}), [r.text for r in replies]


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        # only a small bangle lies in the basket: the big one is no thing in it
        ("Put the bangles apart from the big one in the basket.", ({6}, {BASKET})),
        # a verb after the left-out one: where the others go, though a gold ring lies there
        ("Every gold ring except the one on the left goes in the basket.", ({2, 3}, {BASKET})),
    ],
)
def test_left_out_then_where_the_others_go(
    session_en: SessionFactory, jeweller: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=jeweller)
    assert moves(reply) == moved, reply.text
