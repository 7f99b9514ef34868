"""The speech recognition and synthesis nodes on :mod:`sortbot.speech`: spoken turns in as text
on ``speech_to_text`` (what the speech package hears, in order; an unsure turn asked again),
``text_to_speech`` lines out as WAV files, and bad or missing speech set-up said in one line."""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from sortbot import data_dir
from sortbot.nodes import topics as T
from sortbot.nodes.bus import LocalBus
from sortbot.nodes.convert import map_to_msg, msg_to_map
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Direct
from sortbot.scene.xml_io import read_map
from tests.speech.conftest import needs_asr, needs_espeak

LINES = ["What is that on the production line?", "Grab three", "Yes"]


def _until(condition: Callable[[], bool], timeout: float = 120.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


@needs_espeak
def test_synthesis_node_writes_each_line_as_a_wav(tmp_path: Path, capsys: Any) -> None:
    from sortbot.nodes.graph.speech import SpeechSynthesisNode
    from sortbot.speech.audio import read_wav

    bus = LocalBus()
    node = SpeechSynthesisNode(bus, {"audio_out": str(tmp_path / "said"), "tts": "espeak"})
    with node:
        say = bus.publisher(T.TEXT_TO_SPEECH)
        say.publish(std.String("Okay, where are you going to put them?"))
        say.publish(std.String("done: two small green apples are in the right basket"))
        assert _until(lambda: len(list((tmp_path / "said").glob("reply-*.wav"))) == 2)
    first = read_wav(tmp_path / "said" / "reply-001.wav")
    assert first.seconds > 1.0  # a sentence, not silence
    out = capsys.readouterr().out
    assert "Robot: Okay, where are you going to put them?" in out  # and on the terminal


@needs_asr
def test_recognition_node_passes_on_what_the_recogniser_heard(tmp_path: Path) -> None:
    from sortbot.language.lexicon import Lexicon
    from sortbot.language.registry import load_language
    from sortbot.nodes.graph.speech import SpeechRecognitionNode
    from sortbot.reasoning.learning import CaseBase
    from sortbot.speech.audio import read_wav, write_wav
    from sortbot.speech.synth import EspeakSynthesizer, speak
    from sortbot.speech.voice import VoiceOptions, make_listener

    wavs = tmp_path / "turns"
    wavs.mkdir()
    voice = EspeakSynthesizer("en", 150, 50)
    for i, line in enumerate(LINES):
        write_wav(wavs / f"{i}.wav", speak(voice, line))
    scene = map_to_msg(read_map(data_dir() / "scenes" / "platform.xml"), std.Header(), 1)

    # The reference: the speech package itself on the same audio and the same scene.
    lexicon = Lexicon.load()
    cases = CaseBase.load(load_language("en", lexicon))
    listener = make_listener(VoiceOptions("en"), lexicon, cases, msg_to_map(scene))
    expected = [listener.hear(read_wav(wavs / f"{i}.wav"), "") for i in range(len(LINES))]

    bus = LocalBus()
    heard: list[str] = []
    asked_again: list[str] = []
    replies = bus.publisher(T.REPLY)
    lock = threading.Lock()

    def reasoning(msg: std.String) -> None:  # the robot's side: answers every line at once
        with lock:
            heard.append(msg.data)
        replies.publish(rm.Reply(std.Header.now("robot"), msg.data, "", "Okay.", "inform"))

    bus.subscribe(T.SPEECH_TO_TEXT, Direct(), reasoning)
    bus.subscribe(T.TEXT_TO_SPEECH, Direct(), lambda m: asked_again.append(m.data))
    node = SpeechRecognitionNode(bus, {"audio_in": str(wavs), "lang": "en"})
    with node:
        bus.publisher(T.SEMANTIC_MAP).publish(scene)
        replies.publish(rm.Reply(std.Header.now("robot"), "", "greeting", "Hello.", "greet"))
        assert node.done.wait(180), "the recognition node did not finish its turns"
    assert node.failed is None
    # One outcome per spoken turn, in order: passed on as text, or (too unsure) asked again.
    assert len(heard) + len(asked_again) == len(LINES), (heard, asked_again)
    assert all("again" in a for a in asked_again)
    # What was passed on is what the speech package hears in that audio. (Not always word
    # for word: two recognisers on one model in one process can differ in a word or two.)
    sure = [h.text for h in expected if h.text is not None]
    for got, ref in zip(heard, sure, strict=False):
        a, b = set(got.split()), set(ref.split())
        assert len(a & b) >= 0.5 * len(a | b), (got, ref)
    assert heard[-1] == "yes"


def _node(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "sortbot", "node", *args],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_speech_nodes_refuse_bad_settings_in_one_line(tmp_path: Path) -> None:
    pytest.importorskip("cyclonedds", reason="a node process needs the dds extra")
    r = _node("speech_synthesis", "--param", "tts=nonsense")
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        "sortbot node speech_synthesis: cannot start: tts='nonsense': one of espeak, piper"
    ]
    r = _node("speech_recognition", "--param", f"audio_in={tmp_path / 'nowhere'}")
    assert r.returncode == 1
    assert (
        r.stderr.strip()
        .splitlines()[-1]
        .startswith("sortbot node speech_recognition: cannot start: ")
    )
    assert "nowhere" in r.stderr and "Traceback" not in r.stderr


def test_without_the_speech_extra_the_node_names_it(monkeypatch: pytest.MonkeyPatch) -> None:
    from sortbot.nodes.graph.speech import SpeechRecognitionNode
    from sortbot.speech.errors import SpeechError

    monkeypatch.setitem(sys.modules, "pocketsphinx", None)  # as if it were not installed
    node = SpeechRecognitionNode(LocalBus(), {"microphone": True, "lang": "en"})
    with pytest.raises(SpeechError, match=r"'speech' extra \(pocketsphinx missing\)"):
        node.setup()
