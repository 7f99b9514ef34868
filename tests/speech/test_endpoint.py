from __future__ import annotations

import numpy as np

from sortbot.speech.audio import Audio, from_pcm16
from sortbot.speech.endpoint import (
    Endpointing,
    Segment,
    Speech,
    TurnJoiner,
    energy_vad,
    events,
    segments,
)

FRAME = 480  # 30 ms at 16 kHz


def _frames(pattern: str) -> list[bytes]:
    """'s' = a speech frame (loud noise), '.' = silence."""
    rng = np.random.default_rng(0)
    out = []
    for ch in pattern:
        x = rng.standard_normal(FRAME) * (0.3 if ch == "s" else 0.0)
        out.append((np.clip(x, -1, 1) * 32767).astype("<i2").tobytes())
    return out


def test_a_pause_ends_a_segment_and_clicks_are_ignored() -> None:
    timing = Endpointing(pause=0.3, min_speech=0.15, lead=0.06)
    stream = _frames("...ss.........." + "ssssssss" + "..........." + "ssssss" + "....")
    segs = [s for s in segments(stream, energy_vad(), timing) if isinstance(s, Segment)]
    assert len(segs) == 2  # the two-frame click is no speech
    first, second = segs
    assert abs(first.audio.seconds - (2 + 8 + 10) * 0.03) < 0.031  # lead + speech + pause
    assert first.end < second.start


def _seg(t: float, word: str) -> Segment:
    return Segment(Audio(np.full(1600, 0.1, np.float32)), t - 0.1, t)


def test_an_unfinished_fragment_waits_and_joins_what_follows() -> None:
    said: list[int] = []

    def judge(audio: Audio) -> tuple[bool, int]:
        said.append(len(audio.samples))
        return len(said) > 1, len(said)  # the first part alone reads as unfinished

    joiner: TurnJoiner[int] = TurnJoiner(judge, Endpointing(merge_window=1.0))
    assert joiner.feed(_seg(1.0, "put the apples into the")) is None
    assert joiner.feed(1.5) is None  # within the window: still waiting, nothing answered
    turn = joiner.feed(_seg(1.9, "right basket"))
    assert turn is not None and turn.parts == 2 and turn.judged == 2


def test_a_fragment_nobody_completes_is_the_turn_after_the_window() -> None:
    joiner: TurnJoiner[str] = TurnJoiner(
        lambda a: (False, "fragment"), Endpointing(merge_window=1.0)
    )
    assert joiner.feed(_seg(1.0, "put the apples")) is None
    assert joiner.feed(1.6) is None
    turn = joiner.feed(2.05)
    assert turn is not None and turn.parts == 1 and turn.judged == "fragment"
    assert joiner.close() is None


def test_the_speech_as_it_comes_is_the_segment_heard_at_its_end() -> None:
    """A decoder fed the Speech events while the user speaks has heard exactly the segment's
    audio when the segment ends (so only the end of the search is left then)."""
    timing = Endpointing(pause=0.3, min_speech=0.15, lead=0.06)
    stream = _frames("....ss" + "." * 12 + "ssssssss" + "." * 12 + "ssssss" + "....")
    fed: list[bytes] = []
    heard: list[bytes] = []
    for item in events(stream, energy_vad(), timing):
        if isinstance(item, Speech):
            fed = [item.pcm] if item.first else [*fed, item.pcm]
        elif isinstance(item, Segment):
            assert np.array_equal(from_pcm16(b"".join(fed)).samples, item.audio.samples)
            heard.append(b"".join(fed))
    assert len(heard) == 2  # the click started a stream that no segment ended
