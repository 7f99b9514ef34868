from __future__ import annotations

from collections.abc import Callable

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.language.base import Language
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene import SemanticMap, read_map


@pytest.fixture(scope="session")
def english() -> Language:
    return load_language("en")


@pytest.fixture(scope="session")
def chinese() -> Language:
    return load_language("zh")


@pytest.fixture(scope="session")
def platform_map() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "platform.xml")


SessionFactory = Callable[..., Session]


@pytest.fixture
def session_en(english: Language, platform_map: SemanticMap) -> SessionFactory:
    def make(scene: SemanticMap | None = None, **kw: object) -> Session:
        return Session(scene or platform_map, english, CaseBase.load(english), **kw)  # type: ignore[arg-type]

    return make


@pytest.fixture
def session_zh(chinese: Language, platform_map: SemanticMap) -> SessionFactory:
    def make(scene: SemanticMap | None = None, **kw: object) -> Session:
        return Session(scene or platform_map, chinese, CaseBase.load(chinese), **kw)  # type: ignore[arg-type]

    return make


def talk(make: SessionFactory, *lines: str, **session: object) -> list[Reply]:
    """The replies of one new session (``make(**session)``, e.g. ``scene=``, ``learn=``) to
    ``lines``, said in turn."""
    s = make(**session)
    return [s.step(line) for line in lines]
