"""Shared pieces of the console tests: a robot that talks (a real dialogue Session on a scene
file, no simulator) and helpers to run a console on loopback."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.language.registry import load_language
from sortbot.scene import read_map
from sortbot.web.protocol import Message, objects_message, reply_message

PLATFORM = data_dir() / "scenes" / "platform.xml"


class TalkingRobot:
    """The console's robot without an arm: the real dialogue over a scene file."""

    def __init__(self, scene: Path = PLATFORM, lang: str = "en", delay: float = 0.0) -> None:
        self.scene, self.lang, self.delay = scene, lang, delay
        self.emit: Callable[[Message], None] = lambda _m: None
        self.session: Session | None = None
        self.heard: list[str] = []
        self.seq = 0

    def start(self, emit: Callable[[Message], None]) -> None:
        self.emit = emit
        self.session = Session(read_map(self.scene), load_language(self.lang))
        emit({"type": "objects", "objects": objects_message(self.session.belief)})
        self._reply(self.session.greet())

    def say(self, text: str) -> Reply:
        assert self.session is not None
        self.heard.append(text)
        time.sleep(self.delay)  # a robot that takes its time (the floor tests need one)
        reply = self.session.step(text)
        self._reply(reply)
        return reply

    def stop(self) -> None:
        self.session = None

    def _reply(self, reply: Reply) -> None:
        self.seq += 1
        self.emit(reply_message(self.seq, reply, time.time()))


@pytest.fixture
def talking() -> Iterator[TalkingRobot]:
    yield TalkingRobot()


def artifacts() -> Path:
    """Where browser tests keep their screenshots (``SORTBOT_ARTIFACTS`` or build/)."""
    import os

    root = os.environ.get("SORTBOT_ARTIFACTS")
    out = Path(root) if root else Path(__file__).resolve().parents[2] / "build" / "test-artifacts"
    out = out / "web"
    out.mkdir(parents=True, exist_ok=True)
    return out


@pytest.fixture(scope="module")
def chromium() -> Iterator[object]:
    """Debian's Chromium driven by Playwright (never a downloaded browser)."""
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="browser tests need playwright (bash scripts/setup.sh)"
    )
    from sortbot.web.headless import CHROMIUM, launch

    if not CHROMIUM.exists():
        pytest.skip("browser tests need Debian's chromium (apt-get install chromium)")
    with sync_api.sync_playwright() as p:
        browser = launch(p)
        yield browser
        browser.close()
