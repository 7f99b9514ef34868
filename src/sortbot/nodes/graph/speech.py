"""The paper's speech recognition and speech synthesis nodes.

Recognition publishes what the user says on ``speech_to_text`` (std_msgs/String): typed lines
from the terminal, the lines of a ``script`` file, or spoken turns heard by
:mod:`sortbot.speech` (the speech extra: ``audio_in`` a WAV file or a folder of them,
``microphone`` the default input device), recognised with the domain model of the scene on
``semantic_map``; a turn heard too unsure never reaches the dialogue: the robot asks for it
again on ``text_to_speech``. One turn at a time, as a person would say them (it waits for
the robot's answer to a line, and after an "execute" for the outcome; if the robot was
restarted before it answered, or could not see the table, it says the line again; ``pace``
s pass between an answer and the next line, as a person reads or listens first).

Synthesis writes each ``text_to_speech`` line on the terminal and, with the speech extra,
speaks it (``speaker``: the default output device) and/or writes it as
``audio_out/reply-NNN.wav`` (``tts``: espeak or piper). ``transcript`` (recognition) writes
every robot turn in the JSON of contracts §2. Both take ``lang`` (en, zh); recognition also
``asr_model`` (a recogniser model folder).
"""

from __future__ import annotations

import json
import logging
import queue
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sortbot.nodes import topics as T
from sortbot.nodes.convert import reply_json
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Node
from sortbot.nodes.talk import say_line, wait_for
from sortbot.scene.xml_io import write_text_atomic

if TYPE_CHECKING:
    from sortbot.speech.voice import Heard, Mouth, VoiceOptions

log = logging.getLogger("sortbot.nodes")

STOP_WORDS = {"quit", "exit", "bye", "再见", "退出"}
ANSWER_TIMEOUT = 120.0  # s a person waits for an answer before giving up


def _lines(script: str | None) -> Iterator[str]:
    if script is None:
        for line in sys.stdin:
            yield line.rstrip("\n")
        return
    yield from Path(script).read_text(encoding="utf-8", errors="replace").splitlines()


def voice_options(params: dict[str, Any]) -> VoiceOptions:
    """What a speech node's parameters ask of :mod:`sortbot.speech` (ValueError if unusable)."""
    from sortbot.speech.synth import TTS_NAMES
    from sortbot.speech.voice import VoiceOptions

    audio_in, audio_out, model = (params.get(k) for k in ("audio_in", "audio_out", "asr_model"))
    tts = next((t for t in TTS_NAMES if t == params.get("tts", "espeak")), None)
    if tts is None:
        raise ValueError(f"tts={params.get('tts')!r}: one of {', '.join(TTS_NAMES)}")
    return VoiceOptions(
        str(params.get("lang", "en")),
        microphone=bool(params.get("microphone", False)) and not audio_in,
        speaker=bool(params.get("speaker", False)),
        audio_in=Path(audio_in) if audio_in else None,
        audio_out=Path(audio_out) if audio_out else None,
        tts=tts,
        asr_model=Path(model) if model else None,
    )


class Ears:
    """Spoken turns as :class:`~sortbot.speech.voice.Heard`: the WAVs are read (and so
    checked) and the microphone opened at once; the recogniser is built on the first map
    and follows every later one (its language model is the scene's words)."""

    def __init__(self, opts: VoiceOptions, lexicon: Any, cases: Any) -> None:
        from sortbot.speech.audio import read_wav
        from sortbot.speech.devices import SoundDeviceMicrophone
        from sortbot.speech.recognizer import default_model
        from sortbot.speech.voice import input_files

        self.opts, self.lexicon, self.cases = opts, lexicon, cases
        default_model(opts.lang, opts.asr_model)  # no model for the language: said at start
        self.files = input_files(opts.audio_in) if opts.audio_in is not None else []
        self.audio = [read_wav(f) for f in self.files]
        self.mic: SoundDeviceMicrophone | None = None
        if opts.microphone:
            self.mic = SoundDeviceMicrophone()
            self.mic.setup()
        self.listener: Any = None
        self.expecting: Any = None  # the robot's latest reply (dialogue Reply)
        self.first_map = threading.Event()
        self._lock = threading.Lock()

    def update_scene(self, msg: rm.SemanticMap) -> None:
        from sortbot.nodes.convert import msg_to_map
        from sortbot.speech.voice import make_listener

        scene = msg_to_map(msg)
        with self._lock:
            if self.listener is None:
                self.listener = make_listener(self.opts, self.lexicon, self.cases, scene)
                if self.expecting is not None:
                    self.listener.expect(self.expecting)
            else:
                self.listener.update_scene(scene)
        self.first_map.set()

    def expect(self, msg: rm.Reply) -> None:
        """The robot's latest reply: what it asked weights the answers heard next."""
        from sortbot.nodes.convert import msg_to_reply

        with self._lock:
            self.expecting = msg_to_reply(msg)
            if self.listener is not None:
                self.listener.expect(self.expecting)

    def turns(self) -> Iterator[Heard]:
        from sortbot.speech.voice import file_turns, microphone_turns

        if self.mic is not None:
            return microphone_turns(self.listener, self.mic)
        return file_turns(self.listener, self.files, self.audio)

    def close(self) -> None:
        if self.mic is not None:
            self.mic.shutdown()


class SpeechRecognitionNode(Node):
    name = "speech_recognition"

    def start(self) -> None:
        self.replies: queue.Queue[rm.Reply] = queue.Queue()
        self.turns: list[dict[str, Any]] = []
        self.ears: Ears | None = None
        opts = voice_options(self.params)
        if opts.listens:
            from sortbot.dialogue.phrases import Phrasebook
            from sortbot.language.lexicon import Lexicon
            from sortbot.language.registry import load_language
            from sortbot.reasoning.learning import CaseBase

            lexicon = Lexicon.load()
            cases = CaseBase.load(load_language(opts.lang, lexicon))
            self.ears = Ears(opts, lexicon, cases)
            self.book = Phrasebook.load(opts.lang)
            self.robot_says = self.publisher(T.TEXT_TO_SPEECH)
            self.subscribe(T.SEMANTIC_MAP, self.ears.update_scene)
        self.pub = self.publisher(T.SPEECH_TO_TEXT)
        self.watch(T.REPLY, self._reply)
        self.user = threading.Thread(target=self._converse, name="speech-user", daemon=True)
        self.user.start()

    def _reply(self, msg: rm.Reply) -> None:
        if self.ears is not None:  # the next turn is heard as an answer to this one
            self.ears.expect(msg)
        self.replies.put(msg)

    def _next(self, deadline: float) -> rm.Reply | None:
        while not self.done.is_set():
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            try:
                reply = self.replies.get(timeout=min(left, 0.2))
            except queue.Empty:
                continue
            self.turns.append(reply_json(reply))
            return reply
        return None

    def _converse(self) -> None:
        try:
            self._talk()
        except Exception as err:  # the user's side: say why it stopped
            self.finish(f"{type(err).__name__}: {err}")
            return
        self.finish(self.failed)

    def _talk(self) -> None:
        if wait_for(self._next, ("greeting", "resumed"), ANSWER_TIMEOUT) is None:
            self.failed = "the robot never greeted"
            return
        pace = float(self.param("pace", 0.0))
        for line in self._heard():
            if line.strip().lower() in STOP_WORDS:
                break
            if pace > 0.0 and self.done.wait(pace):
                return
            if not self._say(line):
                self.failed = f"no answer to {line!r}"
                return

    def _heard(self) -> Iterator[str]:
        """The user's turns as text: typed or scripted lines, or what the recogniser heard."""
        if self.ears is None:
            yield from _lines(self.param("script", None))
            return
        self.ears.first_map.wait()  # the greeting came with a map: the recogniser is built
        for heard in self.ears.turns():
            print(f"You: {heard.text if heard.text is not None else '…'}", flush=True)
            if heard.text is None:  # too unsure to act on: asked again, never passed on
                self.robot_says.publish(std.String(self.book.say("say_again")))
                continue
            yield heard.text

    def _say(self, line: str) -> bool:
        """Say ``line`` until the robot has answered it (and, for an execute, told the outcome)."""
        answer = say_line(line, self.pub, self._next, ANSWER_TIMEOUT)
        return answer is not None and answer.told

    def stop(self) -> None:
        if self.ears is not None:
            self.ears.close()
        out = self.param("transcript", None)
        if out:
            write_text_atomic(
                Path(out), json.dumps(self.turns, ensure_ascii=False, indent=1) + "\n"
            )


class SpeechSynthesisNode(Node):
    name = "speech_synthesis"

    def start(self) -> None:
        self.out = sys.stdout
        self.mouth: Mouth | None = None
        self.speaker: Any = None
        opts = voice_options(self.params)
        if opts.speaks:
            from sortbot.speech.devices import SoundDeviceSpeaker
            from sortbot.speech.voice import make_mouth

            if opts.speaker:
                self.speaker = SoundDeviceSpeaker()
                self.speaker.setup()
            self.mouth = make_mouth(opts, self.speaker, None)
        self.subscribe(T.TEXT_TO_SPEECH, self._speak)

    def _speak(self, msg: std.String) -> None:
        from sortbot.speech.errors import SpeechError

        print(f"Robot: {msg.data}", file=self.out, flush=True)
        if self.mouth is None:
            return
        try:
            self.mouth.say(msg.data)
        except SpeechError as err:  # the line is on the terminal; only its sound is lost
            log.warning("speech_synthesis: could not say %r: %s", msg.data, err)

    def stop(self) -> None:
        if self.speaker is not None:
            self.speaker.shutdown()
