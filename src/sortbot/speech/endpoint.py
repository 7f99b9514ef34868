"""Endpointing: where an utterance ends in a stream of microphone frames (pure logic).

Frames are classified speech / not speech (PocketSphinx's voice activity detector, or any
classifier); a pause of :attr:`Endpointing.pause` seconds ends a segment. The paper notes that
a long pause cuts a request so that only part of it is recognised; :class:`TurnJoiner` decides
whether a segment is the whole turn or a fragment to hold for a short window in case the
speaker goes on, judged by how likely the domain model thinks the sentence ends there.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np

from sortbot.speech.audio import RATE, Audio, from_pcm16, silence
from sortbot.speech.errors import SpeechError

R = TypeVar("R")

FRAME_SECONDS = 0.03
GAP = 0.2  # silence put between two joined segments


@dataclass(frozen=True)
class Endpointing:
    """Timing of the endpointer, in seconds."""

    #: silence that ends a segment; a fragment that reads as unfinished is held by TurnJoiner.
    #: 0.2 s cuts none of the bench's 120 utterances (60 episode sentences x espeak and
    #: Piper, commas included); 0.15 s cuts 3 (session 6; it was 0.45 s, then 0.3 s)
    pause: float = 0.2
    min_speech: float = 0.15  # shorter bursts are clicks, not speech
    lead: float = 0.2  # audio kept before the speech started (its onset)
    merge_window: float = 1.5  # how long a fragment waits for the rest of the request


@dataclass(frozen=True)
class Segment:
    """Speech between two pauses, and when it ended (seconds since the stream started)."""

    audio: Audio
    start: float
    end: float


@dataclass(frozen=True)
class Speech:
    """Audio of a segment as it comes, before the segment has ended: its onset (the lead
    kept before the speech started, and the first speech frame) with ``first``, then each
    frame; a decoder fed these has heard the segment's audio when the :class:`Segment` comes."""

    pcm: bytes
    first: bool


def events(
    frames: Iterable[bytes],
    is_speech: Callable[[bytes], bool],
    timing: Endpointing = Endpointing(),
    rate: int = RATE,
) -> Iterator[Speech | Segment | float]:
    """Cut a frame stream into speech segments, with the speech as it comes.

    Yields :class:`Speech` for the audio of a segment under way, each :class:`Segment` as soon
    as its closing pause has passed, and the stream time (a float) after every frame outside
    speech, so that a caller can act on timeouts. Speech too short to be a segment (a click)
    yields no Segment: the next ``first`` Speech starts anew.
    """
    frame_len = None
    t = 0.0
    lead: list[bytes] = []
    speech: list[bytes] = []
    start = 0.0
    silent = 0.0
    voiced = 0.0
    for frame in frames:
        frame_len = frame_len or len(frame) / 2 / rate
        t += frame_len
        speaking = is_speech(frame)
        if not speech:
            if speaking:
                speech = [*lead, frame]
                start = t - frame_len * (len(lead) + 1)
                silent, voiced = 0.0, frame_len
                yield Speech(b"".join(speech), True)
            else:
                lead = [*lead, frame][-max(1, round(timing.lead / frame_len)) :]
                yield t
            continue
        speech.append(frame)
        yield Speech(frame, False)
        if speaking:
            silent = 0.0
            voiced += frame_len
            continue
        silent += frame_len
        if silent >= timing.pause:
            if voiced >= timing.min_speech:
                yield Segment(from_pcm16(b"".join(speech), rate), start, t - silent)
            speech, lead = [], speech[-max(1, round(timing.lead / frame_len)) :]
            yield t
    if speech and voiced >= timing.min_speech:
        yield Segment(from_pcm16(b"".join(speech), rate), start, t - silent)


def segments(
    frames: Iterable[bytes],
    is_speech: Callable[[bytes], bool],
    timing: Endpointing = Endpointing(),
    rate: int = RATE,
) -> Iterator[Segment | float]:
    """:func:`events` without the speech under way: segments and stream times."""
    for item in events(frames, is_speech, timing, rate):
        if not isinstance(item, Speech):
            yield item


def energy_vad(threshold: float = 0.01) -> Callable[[bytes], bool]:
    """A frame is speech when its RMS exceeds ``threshold`` (for tests and quiet rooms)."""

    def classify(frame: bytes) -> bool:
        x = np.frombuffer(frame, "<i2").astype(np.float32) / 32768.0
        return bool(np.sqrt(np.mean(x * x)) > threshold) if len(x) else False

    return classify


def pocketsphinx_vad(rate: int = RATE) -> tuple[Callable[[bytes], bool], int]:
    """PocketSphinx's WebRTC-style detector and the frame size (bytes) it wants."""
    from pocketsphinx import Vad

    vad = Vad(Vad.LOOSE, rate, FRAME_SECONDS)

    def classify(frame: bytes) -> bool:
        return bool(vad.is_speech(frame))

    return classify, int(vad.frame_bytes)


@dataclass(frozen=True)
class Turn(Generic[R]):
    """One user turn made of one or more segments; ``end`` is when its speech ended."""

    audio: Audio
    end: float
    parts: int
    judged: R  # what the judge made of the whole turn's audio (the recognition)


class TurnJoiner(Generic[R]):
    """Holds a fragment that reads as unfinished for a short window, to join what follows.

    ``judge(audio)`` returns whether the audio reads as a finished sentence, and what it made of
    it (the caller recognises it and asks the language model for p(</s> | last words)). A
    finished segment is a turn at once; an unfinished one waits ``merge_window`` seconds for
    more speech, which is joined to it; if none comes, the fragment is the turn (the dialogue
    then asks for the rest, as for any incomplete desire).
    """

    def __init__(
        self, judge: Callable[[Audio], tuple[bool, R]], timing: Endpointing = Endpointing()
    ) -> None:
        self.judge = judge
        self.timing = timing
        self._held: list[Segment] = []
        self._last: R | None = None

    def feed(self, item: Segment | float) -> Turn[R] | None:
        """Take the next segment or stream time; a turn when one is complete."""
        if isinstance(item, float):
            if self._held and item - self._held[-1].end >= self.timing.merge_window:
                return self._flush()
            return None
        self._held.append(item)
        finished, self._last = self.judge(self._audio())
        return self._flush() if finished else None

    def held(self) -> Audio | None:
        """The fragment waiting, as the next segment will be joined to it (with the gap), or
        None: what a decoder fed while the next segment is spoken must hear first."""
        return self._audio() + silence(GAP, self._held[0].audio.rate) if self._held else None

    def close(self) -> Turn[R] | None:
        """The held fragment at the end of the stream, if any."""
        return self._flush() if self._held else None

    def _audio(self) -> Audio:
        audio = self._held[0].audio
        for seg in self._held[1:]:
            audio = audio + silence(GAP, audio.rate) + seg.audio
        return audio

    def _flush(self) -> Turn[R]:
        last = self._last  # judged when the last segment came in
        if last is None:  # not an assert: python -O would strip it
            raise SpeechError("recognition", "internal: a turn was flushed before any segment")
        turn = Turn(self._audio(), self._held[-1].end, len(self._held), last)
        self._held, self._last = [], None
        return turn
