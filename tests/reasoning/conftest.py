from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import Belief, build_belief
from sortbot.scene import read_map


@pytest.fixture(scope="session")
def lexicon() -> Lexicon:
    return Lexicon.load()


@pytest.fixture(scope="session")
def platform(lexicon: Lexicon) -> Belief:
    return build_belief(read_map(data_dir() / "scenes" / "platform.xml"), lexicon, {"basket"})
