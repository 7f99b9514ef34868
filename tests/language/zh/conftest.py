"""Shared fixtures: one ChineseLanguage per test session (construction is the slow part)."""

from __future__ import annotations

import pytest

from sortbot.language.base import Vocabulary
from sortbot.language.zh import ChineseLanguage


def vocab(names: str, containers: str, colors: str = "") -> Vocabulary:
    return Vocabulary(
        frozenset(names.split()), frozenset(containers.split()), frozenset(colors.split())
    )


#: The paper's platform: apples and two baskets.
APPLES = vocab("apple basket", "basket", "red green brown")
#: A fruit stall: several fruits, a box and a basket.
FRUIT = vocab("apple banana orange pear box basket", "box basket", "red green yellow orange")
#: A toy table: blocks and balls into a bin or a tray.
TOYS = vocab("cube ball bin tray", "bin tray", "red blue yellow")
#: Lemons into bowls.
LEMONS = vocab("lemon bowl", "bowl", "yellow white")
#: Toy cars among blocks and balls, into a box or onto a tray.
GARAGE = vocab("car cube ball box tray", "box tray", "red blue green yellow")
#: Vegetables into a bucket or a bowl (no bin: 桶 is the bucket here).
VEG = vocab("tomato carrot onion potato bucket bowl", "bucket bowl", "red orange brown purple")
#: Tableware and tins: a bin, a tray and a box.
DESK = vocab("cup bottle can bin tray box", "bin tray box", "white red green silver")


@pytest.fixture(scope="session")
def zh() -> ChineseLanguage:
    return ChineseLanguage()
