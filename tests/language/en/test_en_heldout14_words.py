"""English word kinds heldout14/15 showed (issue 9 §1), with words and scenes of our own.

- A measure noun after a thing's name is that thing ("the soap bar", "two chalk sticks"), as
  "a bar of soap" is.
- A word WordNet lacks is a thing's name, and its plural ending is cut ("beyblades"),
  so a colour before it is a colour ("the orange beyblade"), not the fruit.
- A word nobody knows that is a known word with two neighbouring letters swapped ("teh",
  "lfet", "bsaket") is that word; a real word or an unknown name is kept as typed.
- "right away" after "the" is the side ("second from the right away"); a terse ordinal opens
  the phrase ("third kazoo from the left").
- Interjections ("ugh", "oops", "oh right") are fillers, never things.
"""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Vocabulary

#: A craft table: soap, chalk, kazoos, slinkies and beyblades (a name WordNet lacks), a box and
#: a basket.
TABLE = Vocabulary(
    frozenset({"soap", "chalk", "kazoo", "slinky", "beyblade", "box", "basket"}),
    frozenset({"box", "basket"}),
    frozenset({"red", "white", "orange", "blue", "green"}),
)


@pytest.mark.parametrize(
    ("say", "name", "qty", "size"),
    [
        ("put the big soap bar in the box", "soap", 1, "big"),
        ("two chalk sticks into the basket", "chalk", 2, None),
        ("where are the chalk pieces?", "chalk", None, None),
    ],
)
def test_a_measure_after_a_name_is_the_named_thing(
    en: Any, say: str, name: str, qty: int | None, size: str | None
) -> None:
    p = en.parse(say, TABLE)
    assert p.obj.name == name and p.qty == qty and p.obj.size == size, p
    assert p.obj.unknown_name is None and not p.unknown, p


def test_a_head_the_scene_lacks_after_a_name_is_said_of_that_thing(en: Any) -> None:
    """ "the white chalk crayon": no crayon on the table, the chalk is meant."""
    p = en.parse("put the white chalk crayon in the box", TABLE)
    assert p.obj.name == "chalk" and p.obj.color == "white", p
    assert p.obj.unknown_name is None and not p.unknown, p


def test_a_container_head_after_a_name_stays_a_container(en: Any) -> None:
    """ "the soap dish" is a destination word, never the soap."""
    p = en.parse("put the chalk in the soap dish", TABLE)
    assert p.obj.name == "chalk" and p.dest.name != "soap" and p.dest.word != "soap", p


@pytest.mark.parametrize(
    ("say", "name", "plural", "color"),
    [
        ("beyblades in the basket", "beyblade", True, None),
        ("how many beyblades are in the box?", "beyblade", True, None),
        ("put the orange beyblade in the box", "beyblade", False, "orange"),
        ("where are the blue beyblades?", "beyblade", True, "blue"),
    ],
)
def test_a_name_wordnet_lacks_is_a_noun_and_its_plural_is_cut(
    en: Any, say: str, name: str, plural: bool, color: str | None
) -> None:
    p = en.parse(say, TABLE)
    assert p.obj.name == name and p.plural is plural and p.obj.color == color, p
    assert not p.unknown, p.unknown


@pytest.mark.parametrize(
    ("say", "location", "dest"),
    [
        ("put teh soap in the box", None, "box"),
        ("the chalk on the lfet", "left", None),
        ("the soap goes into the bsaket", None, "basket"),
    ],
)
def test_two_swapped_letters_are_the_known_word(
    en: Any, say: str, location: str | None, dest: str | None
) -> None:
    p = en.parse(say, TABLE)
    assert p.obj.location == location and p.dest.name == dest, p
    assert not p.unknown, p.unknown


@pytest.mark.parametrize(
    ("say", "name", "dest"),
    [
        ("put the soap into the baskte", "soap", "basket"),  # swapped
        ("the soap goes into the baskett", "soap", "basket"),  # a letter added
        ("put the beybade in the box", "beyblade", "box"),  # a scene name, a letter left out
        ("put the beyblaed in the box", "beyblade", "box"),  # a scene name, swapped
        ("put the beybaldes in the box", "beyblade", "box"),  # its plural, swapped
    ],
)
def test_one_slip_of_typing_is_the_word_meant(en: Any, say: str, name: str, dest: str) -> None:
    p = en.parse(say, TABLE)
    assert p.obj.name == name and p.dest.name == dest, p
    assert not p.unknown, p.unknown


def test_a_short_word_is_only_mended_by_a_swap(en: Any) -> None:
    """ "sop" is not taken for "soap": a letter left out is mended from five letters on."""
    p = en.parse("put the sop in the box", TABLE)
    assert p.obj.name != "soap", p


def test_an_unknown_word_with_no_single_known_swap_is_kept(en: Any) -> None:
    """ "zorp" swaps to nothing known: said back, never guessed."""
    p = en.parse("put the zorp in the box", TABLE)
    assert p.obj.unknown_name == "zorp" or "zorp" in p.unknown, p


@pytest.mark.parametrize(
    ("say", "location", "rank"),
    [
        ("put the kazoo second from the right away", "right", 2),
        ("third kazoo from the left, in the box", "left", 3),
        ("second chalk from the right into the basket", "right", 2),
    ],
)
def test_ordinals_keep_their_side(en: Any, say: str, location: str, rank: int) -> None:
    p = en.parse(say, TABLE)
    assert p.obj.location == location and p.obj.rank == rank and p.obj.name, p


@pytest.mark.parametrize("say", ["ugh, no red. blue then", "oops, no red. blue then"])
def test_an_interjection_is_a_filler(en: Any, say: str) -> None:
    p = en.parse(say, TABLE)
    assert p.obj.color == "blue" and p.obj.unknown_name is None and not p.unknown, p
    assert p.exclude is not None and p.exclude.color == "red", p


def test_oh_right_acknowledges_it_is_no_side(en: Any) -> None:
    p = en.parse("oh right they're white. the left one", TABLE)
    assert p.obj.color == "white" and p.obj.location == "left", p


@pytest.mark.parametrize("arrow", ["->", "-->", "=>", "\u2192"])
def test_an_arrow_says_where_things_go(en: Any, arrow: str) -> None:
    p = en.parse(f"the white chalk {arrow} basket", TABLE)
    assert p.obj.name == "chalk" and p.dest.name == "basket", p
    assert not p.unknown, p.unknown


def test_a_hyphen_or_dash_is_still_no_arrow(en: Any) -> None:
    p = en.parse("the chalk - sorry - the soap into the box", TABLE)
    assert p.obj.name == "soap" and p.dest.name == "box", p


@pytest.mark.parametrize(
    ("say", "name", "color"),
    [
        ("the coral goes in the box", "coral", None),  # a colour and a thing WordNet knows
        ("orange into the basket", "orange", None),  # a terse command opens with the thing
        ("the orange beyblade into the basket", "beyblade", "orange"),
    ],
)
def test_a_colour_that_is_a_thing_names_it_where_the_syntax_says_so(
    en: Any, say: str, name: str, color: str | None
) -> None:
    vocab = Vocabulary(TABLE.names | {"coral", "orange"}, TABLE.containers, TABLE.colors | {"pink"})
    p = en.parse(say, vocab)
    assert p.obj.name == name and p.obj.color == color, p
