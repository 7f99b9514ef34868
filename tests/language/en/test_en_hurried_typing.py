"""Hurried phone typing (issue 9, heldout33's kinds, with words and scenes of our own).

- Texting shorthand is written out in the text before anything reads it ("n" is "and", "u"
  "you", "em" "them"); "2" is "to" only right before an article or a pronoun ("2 the tray"),
  a number elsewhere ("2 mugs").
- A slip of typing is mended to the word the robot knows when only one word is one slip away,
  or one of several sounds as typed ("wite": "white", not "with"; "evry": "every", not
  "very"), or is the scene's own word; a tie is kept as typed, to be said back.
- A real word the robot does not know ("kiwis"), a known word's plural ("others"), a word with
  an apostrophe, a capitalised name, and a word of three letters that is no swap ("bix") are
  kept as typed.
"""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Vocabulary
from sortbot.language.en.spelling import keyboard_slip, nearest, sound_key

#: A bathroom shelf: mugs, cups, jars and towels in white, grey, green and yellow; a box and a
#: bucket.
SHELF = Vocabulary(
    frozenset({"mug", "cup", "jar", "towel", "box", "bucket"}),
    frozenset({"box", "bucket"}),
    frozenset({"white", "grey", "green", "yellow"}),
)


@pytest.mark.parametrize(
    ("typed", "meant"),
    [
        ("green mug n white jar in the box", "green mug and white jar in the box"),
        ("the jar closest 2 u 2 the bucket", "the jar closest to you to the bucket"),
        ("all of em pls", "all of them please"),
        ("wats in the box", "what is in the box"),
        ("Pls put the mug in the box thx", "please put the mug in the box thanks"),
        ("put 2 mugs in the box", "put 2 mugs in the box"),
        ("the 2 big jars", "the 2 big jars"),
    ],
)
def test_shorthand_is_written_out(en: Any, typed: str, meant: str) -> None:
    assert en.standard(typed, SHELF) == meant


@pytest.mark.parametrize(
    ("typed", "meant"),
    [
        ("moev the jar into teh bucket", "move the jar into the bucket"),
        ("evry cup exept the grey one", "every cup except the grey one"),
        ("the wite towel", "the white towel"),  # not "with"
        ("the yelow jar", "the yellow jar"),  # not "below"
        ("the gren cup", "the green cup"),  # sounds as typed, not the scene's "grey"
        ("srry, i ment the bucket", "sorry, i meant the bucket"),
        ("the frnt cup, on the rigth", "the front cup, on the right"),
    ],
)
def test_a_slip_is_mended_in_the_text(en: Any, typed: str, meant: str) -> None:
    assert en.standard(typed, SHELF) == meant


@pytest.mark.parametrize(
    "typed",
    [
        "put the kiwis in the box",  # a real word: said back as a thing not on the shelf
        "the mug between the others",  # a known word's plural
        "don't put Jamie's mug in the box",  # an apostrophe, a name
        "the cup in the bix",  # three letters and no swap: said back, never guessed
    ],
)
def test_real_or_short_words_stay_as_typed(en: Any, typed: str) -> None:
    assert en.standard(typed, SHELF) == typed


def test_the_scene_breaks_a_tie_of_sound(en: Any) -> None:
    # "bleck": "black" and "block" are both one slip away and sound alike; with black things
    # on the shelf it is the colour, with none the word is not guessed
    assert nearest("bleck", ["black", "block"], frozenset({"black"})) == "black"
    assert nearest("bleck", ["black", "block"], frozenset()) is None
    black = Vocabulary(SHELF.names, SHELF.containers, SHELF.colors | {"black"})
    assert en.standard("the bleck mug", black) == "the black mug"
    assert en.standard("the bleck mug", SHELF) == "the bleck mug"


def test_sound_and_keyboard() -> None:
    assert sound_key("thanx") == sound_key("thanks")
    assert sound_key("gren") == sound_key("green") != sound_key("grey")
    assert keyboard_slip("yrllow", "yellow") and not keyboard_slip("ypllow", "yellow")
