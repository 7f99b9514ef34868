"""A table of realistic utterances and the slots the English layer must read from them.

Each row: the utterance, the scene vocabulary it is said against, and the expected values of
the Parse fields named (``obj.name``, ``dest.location``, ...). Fields not named are not checked,
except that ``obj``/``dest`` expectations of ``None`` mean the mention must be empty.
"""

from __future__ import annotations

from typing import Any

import pytest

from sortbot.language.base import Mention, Parse, Vocabulary
from sortbot.language.en.wordnet import wordnet_available

needs_wordnet = pytest.mark.skipif(
    not wordnet_available(),
    reason="WordNet 3.0 is not installed (run 'bash scripts/setup.sh': apt package wordnet-base)",
)

APPLES = Vocabulary(
    frozenset({"apple", "basket"}), frozenset({"basket"}), frozenset({"red", "green"})
)
FRUIT = Vocabulary(
    frozenset({"apple", "lemon", "banana", "orange", "box", "basket"}),
    frozenset({"box", "basket"}),
    frozenset({"red", "yellow", "orange", "green"}),
)
KITCHEN = Vocabulary(frozenset({"cup", "bottle", "can", "bin"}), frozenset({"bin"}))
TRAYS = Vocabulary(frozenset({"ball", "cube", "tray"}), frozenset({"tray"}))
TOYS = Vocabulary(
    frozenset({"car", "ball", "box", "basket"}),
    frozenset({"box", "basket"}),
    frozenset({"red", "blue", "yellow"}),
)

EMPTY = "empty"

CASES: list[tuple[str, Vocabulary, dict[str, Any]]] = [
    # -- the paper's example dialogue (Section IV-F) --------------------------------------------
    (
        "What is that on the production line?",
        APPLES,
        {"interrogative": "what", "ask_location.name": "platform", "obj": EMPTY, "sort_cue": False},
    ),
    (
        "I want small green apples.",
        APPLES,
        {
            "sort_cue": True,
            "obj.name": "apple",
            "obj.color": "green",
            "obj.size": "small",
            "qty": None,
        },
    ),
    ("Grab three.", APPLES, {"sort_cue": True, "qty": 3}),
    (
        "How many small green apples in the scene?",
        APPLES,
        {"interrogative": "how_many", "obj.name": "apple", "obj.color": "green", "sort_cue": False},
    ),
    ("Take two small green apples.", APPLES, {"sort_cue": True, "qty": 2, "obj.size": "small"}),
    (
        "Put them into the right basket.",
        APPLES,
        {
            "sort_cue": True,
            "dest.name": "basket",
            "dest.location": "right",
            "obj.names": frozenset(),
        },
    ),
    ("Yes.", APPLES, {"affirm": True, "obj": EMPTY, "dest": EMPTY}),
    # -- commands, paraphrases, politeness, disfluencies ----------------------------------------
    (
        "Grab two small green apples and put them into the right basket",
        APPLES,
        {
            "qty": 2,
            "obj.name": "apple",
            "obj.color": "green",
            "dest.name": "basket",
            "dest.location": "right",
        },
    ),
    (
        "could you please pick up the big red apple and drop it in the left basket",
        APPLES,
        {
            "sort_cue": True,
            "qty": 1,
            "obj.size": "big",
            "obj.color": "red",
            "dest.location": "left",
        },
    ),
    (
        "um, I'd like the two little green ones in the basket on the left, thanks",
        APPLES,
        {
            "sort_cue": True,
            "qty": 2,
            "obj.size": "small",
            "obj.color": "green",
            "dest.name": "basket",
            "dest.location": "left",
        },
    ),
    ("uh take the red apple please", APPLES, {"sort_cue": True, "obj.color": "red", "qty": 1}),
    (
        "Kindly move all the red apples to the left basket.",
        APPLES,
        {"qty": "all", "obj.color": "red", "dest.location": "left", "dest.name": "basket"},
    ),
    ("GRAB 2 GREEN APPLES!!!", APPLES, {"qty": 2, "obj.color": "green", "obj.name": "apple"}),
    (
        "I need a couple of red apples in the right basket",
        APPLES,
        {"qty": 2, "sort_cue": True, "obj.color": "red", "dest.location": "right"},
    ),
    ("fetch me both green apples", APPLES, {"qty": 2, "obj.color": "green", "sort_cue": True}),
    (
        "put every apple into the basket on the right",
        APPLES,
        {"qty": "all", "obj.name": "apple", "dest.name": "basket", "dest.location": "right"},
    ),
    ("grasp the biggest apple", APPLES, {"sort_cue": True, "obj.size": "big", "qty": 1}),
    (
        "carry the tiny apple over to the right-hand basket",
        APPLES,
        {"sort_cue": True, "obj.size": "small", "dest.location": "right"},
    ),
    (
        "relocate the larger red apple",
        APPLES,
        {"sort_cue": True, "obj.size": "big", "obj.color": "red"},
    ),
    (
        "deposit three apples in the leftmost basket",
        APPLES,
        {"sort_cue": True, "qty": 3, "dest.location": "left"},
    ),
    (
        "hmm well, just sort the green apples into the left basket",
        APPLES,
        {"sort_cue": True, "obj.color": "green", "dest.location": "left", "qty": "all"},
    ),
    (
        "Take the apple on the left and put it in the right basket",
        APPLES,
        {"obj.location": "left", "dest.location": "right", "dest.name": "basket"},
    ),
    (
        "grab the one on the right",
        APPLES,
        {"sort_cue": True, "obj.location": "right", "dest": EMPTY},
    ),
    ("pick up the apple closest to you", APPLES, {"obj.location": "nearest", "obj.name": "apple"}),
    ("take the scarlet apple", APPLES, {"obj.color": "red"}),
    ("get me the crimson one at the back", APPLES, {"obj.color": "red", "obj.location": "back"}),
    (
        "place two of the apples in the bin",
        APPLES,
        {"qty": 2, "obj.name": "apple", "dest.name": "basket", "dest.word": "bin"},
    ),
    (
        "throw one of them into the left basket",
        APPLES,
        {"qty": 1, "dest.location": "left", "obj.names": frozenset()},
    ),
    (
        "Grab the lemons and put them in the box",
        FRUIT,
        {"obj.name": "lemon", "dest.name": "box", "qty": "all"},
    ),
    (
        "put all the fruit in the basket",
        FRUIT,
        {
            "qty": "all",
            "obj.name": "fruit",
            "obj.names": frozenset({"apple", "lemon", "banana", "orange"}),
            "dest.name": "basket",
        },
    ),
    (
        "move the yellow bananas into the crate",
        FRUIT,
        {"obj.name": "banana", "obj.color": "yellow", "dest.name": "box"},
    ),
    ("grab an orange", FRUIT, {"obj.name": "orange", "obj.color": None, "qty": 1}),
    ("take the orange apple", FRUIT, {"obj.name": "apple", "obj.color": "orange"}),
    (
        "put the citrus fruits in the box",
        FRUIT,
        {"obj.names": frozenset({"lemon", "orange"}), "dest.name": "box"},
    ),
    ("put the mug in the bin", KITCHEN, {"obj.name": "cup", "obj.word": "mug", "dest.name": "bin"}),
    ("toss the can into the bin", KITCHEN, {"obj.name": "can", "dest.name": "bin"}),
    ("move the bottles to the trash can", KITCHEN, {"obj.name": "bottle", "dest.name": "bin"}),
    ("put the blocks on the tray", TRAYS, {"obj.name": "cube", "dest.name": "tray"}),
    (
        "place the small ball in the container",
        TRAYS,
        {"obj.name": "ball", "obj.size": "small", "dest.name": "tray"},
    ),
    (
        "put all the things in the tray",
        TRAYS,
        {"qty": "all", "obj.names": frozenset({"ball", "cube"}), "dest.name": "tray"},
    ),
    (
        "grab two kiwis",
        APPLES,
        {"sort_cue": True, "qty": 2, "obj.unknown_name": "kiwi", "obj.name": None},
    ),
    ("put the pear in the basket", APPLES, {"obj.unknown_name": "pear", "dest.name": "basket"}),
    ("put it in the fridge", APPLES, {"dest.unknown_name": "fridge", "dest.name": None}),
    ("grab the florp", APPLES, {"unknown": ("florp",), "obj.name": None}),
    # -- questions --------------------------------------------------------------------------
    (
        "how many apples are on the table?",
        APPLES,
        {
            "interrogative": "how_many",
            "obj.name": "apple",
            "ask_location.name": "platform",
            "sort_cue": False,
        },
    ),
    (
        "what is in the left basket",
        APPLES,
        {
            "interrogative": "what",
            "ask_location.name": "basket",
            "ask_location.location": "left",
            "obj": EMPTY,
            "dest": EMPTY,
        },
    ),
    (
        "where is the big red apple?",
        APPLES,
        {"interrogative": "where", "obj.size": "big", "obj.color": "red"},
    ),
    (
        "tell me how many green apples there are",
        APPLES,
        {"interrogative": "how_many", "obj.color": "green", "sort_cue": False},
    ),
    (
        "I'd like to know where the small apples are",
        APPLES,
        {"interrogative": "where", "obj.size": "small", "sort_cue": False},
    ),
    (
        "I want to know what is on the conveyor",
        APPLES,
        {"interrogative": "what", "sort_cue": False, "ask_location.name": "platform"},
    ),
    (
        "Can you tell me what's on the platform?",
        APPLES,
        {"interrogative": "what", "ask_location.name": "platform", "sort_cue": False},
    ),
    (
        "count the red apples",
        APPLES,
        {"interrogative": "how_many", "obj.color": "red", "sort_cue": False},
    ),
    (
        "what's the number of green apples on the desk",
        APPLES,
        {"interrogative": "how_many", "obj.color": "green", "ask_location.name": "platform"},
    ),
    ("which fruit is on the left?", FRUIT, {"interrogative": "what", "obj.name": "fruit"}),
    (
        "are there any lemons?",
        FRUIT,
        {"interrogative": "how_many", "obj.name": "lemon", "any_choice": False},
    ),
    ("what's the weather like?", APPLES, {"obj": EMPTY, "dest": EMPTY, "sort_cue": False}),
    ("where are the bananas", FRUIT, {"interrogative": "where", "obj.name": "banana"}),
    # -- answers to the robot's questions -----------------------------------------------------
    ("the right basket", APPLES, {"dest.name": "basket", "dest.location": "right", "obj": EMPTY}),
    ("in the left one", APPLES, {"dest.location": "left", "obj": EMPTY}),
    ("to the right", APPLES, {"dest.location": "right", "obj": EMPTY}),
    ("left", APPLES, {"dest.location": "left", "obj.location": "left"}),
    (
        "the right one please",
        APPLES,
        {"dest.location": "right", "obj.location": "right", "qty": None},
    ),
    ("the big one", APPLES, {"obj.size": "big", "qty": None}),
    ("three", APPLES, {"qty": 3}),
    ("two of them", APPLES, {"qty": 2, "obj.names": frozenset()}),
    ("all of them", APPLES, {"qty": "all"}),
    ("just one", APPLES, {"qty": 1}),
    ("oh, then just the one", APPLES, {"qty": 1}),
    ("oh right, just the one big one", APPLES, {"qty": 1, "obj.size": "big", "obj.location": None}),
    ("the middle one at the back", APPLES, {"dest.location": "middle", "obj.location": "middle"}),
    ("the red ones", APPLES, {"obj.color": "red", "qty": None}),
    ("into the basket", APPLES, {"dest.name": "basket", "obj": EMPTY}),
    ("here on the table", APPLES, {"ask_location.name": "platform", "dest": EMPTY, "obj": EMPTY}),
    ("in the left basket", APPLES, {"dest.location": "left", "ask_location.location": "left"}),
    ("near", APPLES, {"dest.location": "front"}),
    (
        "the small yellow lemon closest to you",
        FRUIT,
        {"obj.name": "lemon", "obj.color": "yellow", "obj.location": "nearest", "dest": EMPTY},
    ),
    (
        "put the three small red apples in the middle basket",
        APPLES,
        {"qty": 3, "obj.color": "red", "dest.location": "middle", "dest.color": None},
    ),
    (
        "both small green apples go into the basket on the right, please",
        APPLES,
        {"sort_cue": True, "qty": 2, "obj.name": "apple", "dest.location": "right"},
    ),
    (
        "the big green pear goes on the tray",
        TRAYS_PEARS := Vocabulary(frozenset({"pear", "tray"}), frozenset({"tray"})),
        {"obj.name": "pear", "dest.name": "tray"},
    ),
    (
        "Could you pick up the two little green apples and drop them in the right basket?",
        APPLES,
        {"any_choice": False, "qty": 2, "sort_cue": True},
    ),
    ("put all four red apples into the left basket", APPLES, {"qty": 4, "obj.color": "red"}),
    (
        "I don't want the red ones, give me the green ones",
        APPLES,
        {"affirm": False, "correction": True, "obj.color": "green"},
    ),
    (
        "wrong basket, the left one",
        APPLES,
        {"affirm": False, "dest.name": "basket", "dest.location": "left", "obj": EMPTY},
    ),
    (
        "Hey robot, can you put the green apple in the basket on the left?",
        APPLES,
        {"sort_cue": True, "obj.name": "apple", "dest.location": "left", "unknown": ()},
    ),
    (
        "Let's put the green ones in the left basket",
        APPLES,
        {"sort_cue": True, "obj.color": "green", "unknown": ()},
    ),
    (
        "what's on the production line right now?",
        APPLES,
        {"ask_location.name": "platform", "ask_location.word": "production line", "unknown": ()},
    ),
    ("Tell me the colour of the big apple", APPLES, {"interrogative": "what", "obj.name": "apple"}),
    (
        "the bin on the right",
        APPLES,
        {"dest.name": "basket", "dest.location": "right", "dest.word": "bin"},
    ),
    # -- confirmations and corrections -------------------------------------------------------
    ("yeah sure", APPLES, {"affirm": True}),
    ("ok", APPLES, {"affirm": True}),
    ("right", APPLES, {"affirm": True, "dest.location": "right"}),  # yes, or the right one
    ("that's right", APPLES, {"affirm": True}),
    ("yes please do", APPLES, {"affirm": True}),
    ("go ahead", APPLES, {"affirm": True}),
    ("no", APPLES, {"affirm": False, "correction": False}),
    ("nope, that's wrong", APPLES, {"affirm": False}),
    ("don't do it", APPLES, {"affirm": False}),
    ("cancel", APPLES, {"affirm": False}),
    (
        "no, the left basket",
        APPLES,
        {"affirm": False, "correction": True, "dest.name": "basket", "dest.location": "left"},
    ),
    ("not that one, the right", APPLES, {"affirm": False, "correction": True}),
    ("I said three", APPLES, {"qty": 3, "correction": True}),
    ("actually, make it two", APPLES, {"qty": 2, "correction": True}),
    ("I meant the green apples", APPLES, {"correction": True, "obj.color": "green"}),
    ("put them in the left basket instead", APPLES, {"correction": True, "dest.location": "left"}),
    # -- self-repairs inside one utterance: the later value wins for the slot it restates ------
    (
        "grab the green apple on the left, sorry, on the right",
        FRUIT,
        {"obj.name": "apple", "obj.color": "green", "obj.location": "right", "sort_cue": True},
    ),
    (
        "the yellow ones, no, the orange ones",
        FRUIT,
        {"obj.color": "orange", "affirm": None, "correction": True},
    ),
    (
        "put the lemon in the box, I mean the basket",
        FRUIT,
        {"obj.name": "lemon", "dest.name": "basket"},
    ),
    (
        "the basket, I mean, the one on the right",
        FRUIT,
        {"dest.name": "basket", "dest.location": "right"},
    ),
    ("take three, sorry, two bananas", FRUIT, {"qty": 2, "obj.name": "banana"}),
    (
        "move the big cup - no - the small one - into the bin",
        KITCHEN,
        {"obj.name": "cup", "obj.size": "small", "dest.name": "bin"},
    ),
    (
        "the big red apple, or rather the green one",
        FRUIT,
        {"obj.name": "apple", "obj.color": "green", "obj.size": "big"},
    ),
    (
        "drop the banana in the box \u2013 sorry, in the right basket",
        FRUIT,
        {"obj.name": "banana", "dest.name": "basket", "dest.location": "right"},
    ),
    (
        "put the apple, sorry, into the basket",  # a new role after the marker: no repair
        FRUIT,
        {"obj.name": "apple", "dest.name": "basket"},
    ),
    (
        "grab the lemons, actually, put them in the box",  # a new clause: no repair
        FRUIT,
        {"obj.name": "lemon", "dest.name": "box"},
    ),
    ("not the small lemons, the big ones", FRUIT, {"obj.size": "big", "correction": True}),
    # -- a question about the contents of a container not named -----------------------------
    (
        "Tell me what's inside.",
        TOYS,
        {"interrogative": "what", "ask_location.word": "inside", "ask_location.name": None},
    ),
    (
        "how many things are in there?",
        TOYS,
        {"interrogative": "how_many", "ask_location.word": "in there"},
    ),
    # -- vehicles are objects, not the nearest container -------------------------------------
    ("where's the red car?", TOYS, {"interrogative": "where", "obj.name": "car"}),
    (
        "put the truck in the bin",
        KITCHEN,
        {"obj.unknown_name": "truck", "obj.name": None, "dest.name": "bin"},
    ),
    # -- colour- or size-only follow-ups -----------------------------------------------------
    ("how about the red one", TOYS, {"obj.color": "red", "interrogative": None}),
    ("what about the small ones?", FRUIT, {"obj.size": "small", "interrogative": None}),
    ("let's go with the blue one", TOYS, {"obj.color": "blue", "sort_cue": False}),
    ("ok, the orange ones then", FRUIT, {"obj.color": "orange"}),
    ("only the big ones", FRUIT, {"obj.size": "big", "qty": None}),
    ("blue then", TOYS, {"obj.color": "blue", "dest.color": "blue"}),
    # -- any choice -------------------------------------------------------------------------
    ("any", APPLES, {"any_choice": True}),
    ("whichever, I don't care", APPLES, {"any_choice": True}),
    ("it doesn't matter", APPLES, {"any_choice": True, "affirm": None}),
    ("you choose", APPLES, {"any_choice": True}),
    ("grab any two apples", APPLES, {"any_choice": True, "qty": 2, "sort_cue": True}),
    ("either one", APPLES, {"any_choice": True}),
]


def _get(p: Parse, path: str) -> Any:
    value: Any = p
    for part in path.split("."):
        if value is None:
            return None
        value = getattr(value, part)
    return value


@needs_wordnet
@pytest.mark.parametrize(("text", "vocab", "expect"), CASES, ids=[c[0][:40] for c in CASES])
def test_utterance(en: Any, text: str, vocab: Vocabulary, expect: dict[str, Any]) -> None:
    p = en.parse(text, vocab)
    for path, want in expect.items():
        got = _get(p, path)
        if want == EMPTY:
            assert isinstance(got, Mention) and got.empty and not got.names, f"{path}: {got}"
        else:
            assert got == want, f"{text!r}: {path} = {got!r}, expected {want!r}"


def test_table_is_large_enough() -> None:
    assert len(CASES) >= 60
