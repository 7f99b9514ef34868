"""A word that names a kind of thing in the lexicon and is also a verb ("tape", "pen", "box",
"scrap"): opening its clause right before an article or another determiner it is the
command's verb ("tape the lid", "scrap the blue one"), said anywhere else it is the thing
("the tape in the box", "tape in the box", "tape, the blue one"). Before, a lexicon name was
always a noun, so a name that is also a denial verb could not be added to the lexicon without
"scrap the blue one" losing its taking back (h45-zh-2-040 needs the concept ``scrap``)."""

from __future__ import annotations

import pytest

from sortbot.language.base import Language


@pytest.mark.parametrize(
    "said",
    [
        "tape the lid shut, then put the red cup in the basket",
        "Pen the sheep first",
        "box that one up",
    ],
)
def test_the_name_opening_a_clause_before_a_determiner_is_the_verb(
    english: Language, said: str
) -> None:
    tokens = english.analyse(said).tokens
    assert tokens[0].pos == "VERB", tokens


@pytest.mark.parametrize(
    ("said", "at"),
    [
        ("the tape in the box", 1),
        ("tape in the box", 0),
        ("tape, the blue one, in the box", 0),
        ("put the pen in the box", 2),
    ],
)
def test_the_name_said_elsewhere_is_the_thing(english: Language, said: str, at: int) -> None:
    tokens = english.analyse(said).tokens
    assert tokens[at].pos == "NOUN", tokens
