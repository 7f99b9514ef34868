"""English typed by a phone's speech-to-text (issue 9 §1, heldout20's users), on a garden table of
our own: no punctuation, so the commas and question marks that told clauses apart are gone.

- A modal that is also a thing's name ("can") before a verb in its base form is the modal,
  and the word before it is a noun ("the sponge on the bench can go in the bucket"): never an
  unknown word, nor a "bench can".
- "no the white glove": "no" right before an article answers, it denies no phrase.
- An echo of the robot's complaint with no question mark ("no orange sponge uh the green one
  then") is no request: what follows it is, also when it replaces one part of two.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: sponges green 1 / yellow 2, a red brush 3, gloves blue 4 / white 5 (front to back); a grey
#: bucket on the left (6), a black tray on the right (7)
_GARDEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="sponge" color="green" shape="box" x="0.32" y="0.15" z="0.65" size="0.06"/>
  <object id="2" name="sponge" color="yellow" shape="box" x="0.32" y="-0.05" z="0.65" size="0.06"/>
  <object id="3" name="brush" color="red" shape="box" x="0.45" y="0.10" z="0.64" size="0.12"/>
  <object id="4" name="glove" color="blue" shape="box" x="0.47" y="-0.12" z="0.64" size="0.10"/>
  <object id="5" name="glove" color="white" shape="box" x="0.62" y="0.02" z="0.64" size="0.10"/>
  <object id="6" name="bucket" color="grey" shape="box" x="0.42" y="0.52" z="0.65" size="0.22"/>
  <object id="7" name="tray" color="black" shape="box" x="0.42" y="-0.52" z="0.65" size="0.24"/>
</semantic_map>
"""
BUCKET, TRAY = 6, 7


@pytest.fixture(scope="module")
def garden() -> SemanticMap:
    return parse_map(_GARDEN)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the yellow sponge on the counter can go in the bucket", ({2}, {BUCKET})),
        ("the red brush on the flat surface can go into the tray", ({3}, {TRAY})),
        ("okay so the white glove on the counter can be put in the bucket", ({5}, {BUCKET})),
    ],
)
def test_a_modal_after_a_noun_is_no_thing(
    session_en: SessionFactory, garden: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    (reply,) = talk(session_en, say, scene=garden)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_no_before_an_article_answers_a_where_question(
    session_en: SessionFactory, garden: SemanticMap
) -> None:
    first, reply = talk(session_en, "wheres the pink glove", "no the white glove", scene=garden)
    assert first.act == "mismatch", first.text
    assert reply.act == "inform" and reply.answer is not None, reply.text
    assert reply.answer["objects"] == [5], reply.text


def test_no_before_an_article_answers_a_mismatch(
    session_en: SessionFactory, garden: SemanticMap
) -> None:
    _, reply = talk(session_en, "put the pink glove in the tray", "no the blue one", scene=garden)
    assert moves(reply) == ({4}, {TRAY}), reply.text


@pytest.mark.parametrize(
    ("first", "then", "moved"),
    [
        (
            "put the orange sponge in the bucket",
            "no orange sponge uh the green one then",
            ({1}, {BUCKET}),
        ),
        ("move the black brush to the tray", "no black brush okay the red brush", ({3}, {TRAY})),
        (
            "put the red brush and the black glove in the tray",
            "no black glove i mean the white glove",
            ({3, 5}, {TRAY}),
        ),
        (
            "put the pink sponge and the blue glove in the bucket",
            "no pink sponge then the yellow one",
            ({2, 4}, {BUCKET}),
        ),
    ],
)
def test_an_echo_without_its_question_mark_is_replaced(
    session_en: SessionFactory,
    garden: SemanticMap,
    first: str,
    then: str,
    moved: tuple[set[int], set[int]],
) -> None:
    complaint, reply = talk(session_en, first, then, scene=garden)
    assert complaint.act == "mismatch", complaint.text
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


def test_a_denial_alone_asks_for_nothing(session_en: SessionFactory, garden: SemanticMap) -> None:
    """ "no red brushes in the bucket" denies; the place after it is no request."""
    (reply,) = talk(session_en, "no red brushes in the bucket", scene=garden)
    assert reply.act != "confirm" and not reply.intentions, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "not the blue glove, the white one, put it in the tray",
        "not the blue glove the white one put it in the tray",
    ],
)
def test_a_contrast_is_no_echo(session_en: SessionFactory, garden: SemanticMap, say: str) -> None:
    """ "not the X, the Y one": the one replaced keeps the noun; it is no echo to drop."""
    (reply,) = talk(session_en, say, scene=garden)
    assert moves(reply) == ({5}, {TRAY}), reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("second one from the left in the front row in the tray", ({2}, {TRAY})),
        ("first one from the left in the front row, into the bucket", ({1}, {BUCKET})),
        ("so like the white glove in the tray", ({5}, {TRAY})),
        ("um like the red brush on the counter can go in the bucket", ({3}, {BUCKET})),
    ],
)
def test_clipped_and_filled_requests(
    session_en: SessionFactory, garden: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    """A clipped "second one …" is one object (no article needed); "like" opening a clause is
    a filler, not a comparison."""
    (reply,) = talk(session_en, say, scene=garden)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text


@pytest.mark.parametrize(
    "say",
    [
        "put the blue glove in the tray put the yellow sponge in the bucket",
        "the blue glove in the tray the yellow sponge in the bucket",
        "move the blue glove to the tray okay now the yellow sponge goes in the bucket",
    ],
)
def test_run_on_commands_are_told_apart(
    session_en: SessionFactory, garden: SemanticMap, say: str
) -> None:
    """Two whole commands typed with no punctuation are two commands, in order."""
    (reply,) = talk(session_en, say, scene=garden)
    assert reply.act == "confirm", reply.text
    assert [(i.objects, i.to) for i in reply.intentions] == [((4,), TRAY), ((2,), BUCKET)]


def test_a_place_after_a_command_is_no_second_command(
    session_en: SessionFactory, garden: SemanticMap
) -> None:
    """ "... in the bucket the yellow one": an afterthought, not a command of its own."""
    (reply,) = talk(session_en, "put the sponge in the bucket the yellow one", scene=garden)
    assert [(i.objects, i.to) for i in reply.intentions] == [((2,), BUCKET)], reply.text


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("the blew glove can go in the bucket", ({4}, {BUCKET})),
        ("move the wight glove to the tray", ({5}, {TRAY})),
        ("put to sponges in the bucket", ({1, 2}, {BUCKET})),
        ("put the green sponge to the tray", ({1}, {TRAY})),
    ],
)
def test_a_homophone_is_read_where_only_it_fits(
    session_en: SessionFactory, garden: SemanticMap, say: str, moved: tuple[set[int], set[int]]
) -> None:
    """A colour typed as its homophone between the article and the noun, a number between a
    verb of putting and a plural noun; "to" before a place is still "to"."""
    (reply,) = talk(session_en, say, scene=garden)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == moved, reply.text
