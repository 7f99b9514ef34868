"""Speech for the console, when the ``speech`` extra is installed: the browser's microphone
audio (16 kHz mono PCM16, sent as one binary websocket message per turn) goes to the robot's
domain recogniser (:mod:`sortbot.speech`), and each reply is synthesised to a WAV the pages
play. Either half may be missing (no recogniser model for the language, no espeak-ng): the page
then shows only what works, and :attr:`WebVoice.missing` says why.
"""

from __future__ import annotations

import base64
import io
import wave
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sortbot.web.protocol import Emit

#: The rate the page records at and the recogniser's acoustic model expects.
RATE = 16_000
#: Shortest and longest spoken turn the console takes (seconds).
MIN_SECONDS, MAX_SECONDS = 0.3, 12.0


@dataclass
class WebVoice:
    """What the console can do with speech; ``listener``/``synth`` are None when unavailable."""

    listener: Any = None  # sortbot.speech.voice.Listener
    synth: Any = None  # sortbot.speech.synth.Synthesizer
    missing: str = ""  # one line: why speech (or half of it) is not offered

    @property
    def listens(self) -> bool:
        return self.listener is not None

    @property
    def speaks(self) -> bool:
        return self.synth is not None

    @classmethod
    def open(cls, lang: str, lexicon: Any, cases: Any, scene: Any) -> WebVoice:
        """The recogniser and the synthesiser for ``lang``, as far as this machine has them."""
        try:
            from sortbot.speech.errors import SpeechError
            from sortbot.speech.synth import espeak_program, synthesizer
            from sortbot.speech.voice import VoiceOptions, make_listener
        except ImportError as err:
            return cls(missing=f"speech needs the 'speech' extra ({err.name} missing)")
        voice, reasons = cls(), []
        try:
            voice.listener = make_listener(VoiceOptions(lang), lexicon, cases, scene)
        except (SpeechError, ImportError, OSError) as err:
            reasons.append(str(err))
        try:
            espeak_program()
            voice.synth = synthesizer("espeak", lang)
        except (SpeechError, ImportError, OSError) as err:
            reasons.append(str(err))
        voice.missing = "; ".join(reasons)
        return voice

    def update_scene(self, scene: Any) -> None:
        if self.listener is not None:
            self.listener.update_scene(scene)

    def hear(self, pcm16: bytes) -> str | None:
        """The words of one spoken turn, or None when not understood (the page says so)."""
        from sortbot.speech.audio import from_pcm16

        heard = self.listener.hear(from_pcm16(pcm16, RATE), "browser")
        text: str | None = heard.text
        return text

    def speak(self, text: str) -> bytes:
        """The reply as a WAV file's bytes."""
        from sortbot.speech.synth import speak

        audio = speak(self.synth, text)
        return wav_bytes(audio.pcm16(), audio.rate)


def wav_bytes(pcm16: bytes, rate: int) -> bytes:
    """Mono 16-bit PCM as a WAV file.

    >>> wav_bytes(b"\\x00\\x00" * 4, 16000)[:4]
    b'RIFF'
    """
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(pcm16)
    return buf.getvalue()


def audio_ok(pcm16: bytes) -> bool:
    """A spoken turn's length is sane: whole samples, between the shortest and longest turn."""
    samples = len(pcm16) // 2
    return len(pcm16) % 2 == 0 and MIN_SECONDS * RATE <= samples <= MAX_SECONDS * RATE


class VoicedBridge:
    """What every bridge (one process or the node graph) gives the page's microphone button
    and spoken replies: its ``voice``, opened once the robot knows its scene."""

    voice: WebVoice
    _emit: Emit

    @property
    def listens(self) -> bool:
        return self.voice.listens

    @property
    def speaks(self) -> bool:
        return self.voice.speaks

    def hear(self, pcm16: bytes) -> str | None:
        """The words of a spoken turn (the robot's recogniser, with this scene's model)."""
        return self.voice.hear(pcm16)

    def _speak(self, seq: int, text: str) -> None:
        """A reply's sound to every page (synthesised beside the robot, which goes on)."""
        from sortbot.speech.errors import SpeechError

        try:
            wav = self.voice.speak(text)
        except SpeechError:  # the text is on every page already; only its sound is lost
            return
        src = "data:audio/wav;base64," + base64.b64encode(wav).decode("ascii")
        self._emit({"type": "speech", "seq": seq, "src": src})
