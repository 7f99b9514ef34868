"""Sound devices behind two small protocols; the real ones use sounddevice (PortAudio)."""

from __future__ import annotations

import queue
from collections.abc import Iterator
from typing import Any, Protocol

import numpy as np

from sortbot.lifecycle import Lifecycle
from sortbot.speech.audio import RATE, Audio
from sortbot.speech.errors import SpeechError, missing_extra


class Microphone(Protocol):
    rate: int

    def frames(self, frame_bytes: int) -> Iterator[bytes]:
        """16-bit mono PCM frames of ``frame_bytes`` each, as they are recorded."""
        ...

    def pause(self, paused: bool) -> None:
        """Stop hearing (while the robot speaks: no echo of its own voice)."""
        ...


class Speaker(Protocol):
    def play(self, audio: Audio) -> None:
        """Play and return when done."""
        ...


def _sounddevice() -> Any:
    try:
        import sounddevice
    except ImportError as err:
        raise missing_extra(err.name or "sounddevice") from None
    except OSError as err:  # the PortAudio library itself is missing
        raise SpeechError(
            "no_device", f"no audio device: {err} (apt-get install libportaudio2)"
        ) from None
    return sounddevice


def _check(sd: Any, kind: str) -> None:
    try:
        sd.query_devices(kind=kind)
    except (ValueError, sd.PortAudioError) as err:
        what = "microphone" if kind == "input" else "speaker"
        raise SpeechError("no_device", f"no {what} found ({err})") from None


class SoundDeviceMicrophone(Lifecycle):
    """The default input device at 16 kHz mono."""

    rate = RATE

    def __init__(self) -> None:
        self._stream: Any = None
        self._queue: queue.Queue[bytes] = queue.Queue()
        self._paused = False

    def setup(self) -> None:
        sd = _sounddevice()
        _check(sd, "input")

        def callback(data: Any, frames: int, time: Any, status: Any) -> None:
            if not self._paused:
                self._queue.put(bytes(data))

        try:
            self._stream = sd.RawInputStream(
                samplerate=self.rate, channels=1, dtype="int16", callback=callback
            )
            self._stream.start()
        except sd.PortAudioError as err:
            raise SpeechError("no_device", f"cannot open the microphone ({err})") from None

    def frames(self, frame_bytes: int) -> Iterator[bytes]:
        buf = b""
        while self._stream is not None:
            buf += self._queue.get()
            while len(buf) >= frame_bytes:
                yield buf[:frame_bytes]
                buf = buf[frame_bytes:]

    def pause(self, paused: bool) -> None:
        self._paused = paused
        if not paused:
            while not self._queue.empty():
                self._queue.get_nowait()

    def shutdown(self) -> None:
        if self._stream is not None:
            self._stream.stop()
            self._stream.close()
            self._stream = None


class SoundDeviceSpeaker(Lifecycle):
    """The default output device."""

    def __init__(self) -> None:
        self._sd: Any = None

    def setup(self) -> None:
        self._sd = _sounddevice()
        _check(self._sd, "output")

    def play(self, audio: Audio) -> None:
        try:
            self._sd.play(np.asarray(audio.samples, np.float32), audio.rate, blocking=True)
        except self._sd.PortAudioError as err:
            raise SpeechError("no_device", f"cannot play on the speaker ({err})") from None

    def shutdown(self) -> None:
        self._sd = None
