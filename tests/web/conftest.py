"""Shared pieces of the console tests: a robot that talks (a real dialogue Session on a scene
file, no simulator) and helpers to run a console on loopback."""

from __future__ import annotations

import base64
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.language.registry import load_language
from sortbot.scene import read_map
from sortbot.web.protocol import Message, objects_message, reply_message
from sortbot.web.voice import WebVoice

PLATFORM = data_dir() / "scenes" / "platform.xml"


class TalkingRobot:
    """The console's robot without an arm: the real dialogue over a scene file."""

    def __init__(
        self, scene: Path = PLATFORM, lang: str = "en", delay: float = 0.0, voice: bool = False
    ) -> None:
        self.scene, self.lang, self.delay = scene, lang, delay
        self.voice: WebVoice | None = None
        self.wants_voice = voice
        self.emit: Callable[[Message], None] = lambda _m: None
        self.session: Session | None = None
        self.heard: list[str] = []
        self.audio: list[bytes] = []  # spoken turns as the console passed them on
        self.seq = 0

    def start(self, emit: Callable[[Message], None]) -> None:
        self.emit = emit
        self.session = Session(read_map(self.scene), load_language(self.lang))
        if self.wants_voice:
            s = self.session
            self.voice = WebVoice.open(self.lang, s.lexicon, s.cases, s.scene)
        emit({"type": "objects", "objects": objects_message(self.session.belief)})
        self._reply(self.session.greet())

    def say(self, text: str) -> Reply:
        assert self.session is not None
        self.heard.append(text)
        time.sleep(self.delay)  # a robot that takes its time (the floor tests need one)
        reply = self.session.step(text)
        self._reply(reply)
        if self.speaks:
            assert self.voice is not None
            wav = self.voice.speak(reply.text)
            src = "data:audio/wav;base64," + base64.b64encode(wav).decode("ascii")
            self.emit({"type": "speech", "seq": self.seq, "src": src})
        return reply

    @property
    def listens(self) -> bool:  # without a voice the console must refuse audio
        return self.voice is not None and self.voice.listens

    @property
    def speaks(self) -> bool:
        return self.voice is not None and self.voice.speaks

    def hear(self, pcm16: bytes) -> str | None:
        assert self.voice is not None, "the console passed audio to a robot that does not listen"
        self.audio.append(pcm16)
        return self.voice.hear(pcm16)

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
def playwright() -> Iterator[Any]:
    """Playwright's handle, one per test module: its sync API keeps an event loop running in
    this thread, so nothing else here may call asyncio.run() while it lives."""
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="browser tests need playwright (bash scripts/setup.sh)"
    )
    from sortbot.web.headless import CHROMIUM

    if not CHROMIUM.exists():
        pytest.skip("browser tests need Debian's chromium (apt-get install chromium)")
    with sync_api.sync_playwright() as p:
        yield p


@pytest.fixture(scope="module")
def chromium(playwright: Any) -> Iterator[Any]:
    """Debian's Chromium driven by Playwright (never a downloaded browser)."""
    from sortbot.web.headless import launch

    browser = launch(playwright)
    yield browser
    browser.close()
