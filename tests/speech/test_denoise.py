"""The Wiener pre-filter (speech/denoise.py): what it removes and what it must leave alone."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from sortbot.speech.audio import RATE
from sortbot.speech.denoise import (
    FRAME,
    HOP,
    SPAN_MARGIN,
    Wiener,
    _window,
    background,
    denoise,
    noise_spectrum,
    speech_span,
)


def _vowel(seconds: float = 1.0) -> np.ndarray:
    """A voiced sound (harmonics of 120 Hz under a formant-like envelope) in its middle half."""
    t = np.arange(int(RATE * seconds)) / RATE
    x = sum(np.sin(2 * np.pi * 120 * k * t) / k for k in range(1, 30))
    on = (t > seconds / 4) & (t < 3 * seconds / 4)
    return (0.2 * x * on).astype(np.float32)


def _snr(clean: np.ndarray, x: np.ndarray) -> float:
    return float(10 * np.log10(np.mean(clean**2) / np.mean((x - clean) ** 2)))


def test_the_window_overlap_adds_to_one() -> None:
    w = _window() ** 2
    assert np.allclose(w[:HOP] + w[HOP:], 1.0)


def test_speech_in_white_noise_comes_out_cleaner() -> None:
    clean = _vowel()
    rng = np.random.default_rng(3)
    for sigma in (0.02, 0.05, 0.1):
        noisy = (clean + sigma * rng.standard_normal(len(clean))).astype(np.float32)
        assert _snr(clean, denoise(noisy)) > _snr(clean, noisy) + 3


def test_speech_with_digital_silence_around_it_is_left_as_it_is() -> None:
    # synthetic speech: its weak sounds between harmonics are no background to remove
    clean = _vowel()
    assert np.array_equal(denoise(clean), clean)


def test_no_noise_gives_the_input_back() -> None:
    x = np.random.default_rng(0).standard_normal(5000).astype(np.float32)
    f = Wiener(np.zeros(FRAME // 2 + 1))
    y = np.concatenate([f.feed(x), f.flush()])
    assert len(y) == len(x) and np.allclose(y, x, atol=1e-5)


@settings(max_examples=15, deadline=None)
@given(st.lists(st.integers(1, 3 * FRAME), min_size=1, max_size=12))
def test_streamed_in_any_blocks_it_is_the_whole_utterance_filtered(blocks: list[int]) -> None:
    rng = np.random.default_rng(len(blocks))
    x = (_vowel(0.5) + 0.03 * rng.standard_normal(RATE // 2)).astype(np.float32)
    noise = background(x)
    assert noise is not None
    f = Wiener(noise)
    parts, i = [], 0
    for n in blocks:
        parts.append(f.feed(x[i : i + n]))
        i += n
    parts += [f.feed(x[i:]), f.flush()]
    assert np.allclose(np.concatenate(parts), denoise(x), atol=1e-6)


def test_the_background_is_the_quiet_frames_level() -> None:
    power = np.ones((100, 4))
    power[:30] = 100.0  # speech in under a third of the frames
    assert np.allclose(noise_spectrum(power), noise_spectrum(np.ones((100, 4))))


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 3 * FRAME), st.floats(0.0, 1.0))
def test_any_length_and_level_keeps_its_length_and_stays_finite(n: int, level: float) -> None:
    x = (level * np.random.default_rng(n).standard_normal(n)).astype(np.float32)
    y = denoise(x)
    assert len(y) == n and y.dtype == np.float32 and np.isfinite(y).all()


def test_noise_alone_is_left_as_it_is() -> None:
    # nothing above the background to bring out: the filter's residue would be heard as words
    x = (0.3 * np.random.default_rng(3).standard_normal(2 * RATE)).astype(np.float32)
    assert np.array_equal(denoise(x), x)


def _chatter(seconds: float, seed: int) -> np.ndarray:
    """Babble-like background: noise whose loudness comes and goes as syllables do (4 Hz)."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(RATE * seconds)) / RATE
    swing = 0.6 + 0.4 * np.sin(2 * np.pi * 4 * t + rng.uniform(0, 6))
    return (swing * rng.standard_normal(len(t))).astype(np.float32)


def test_the_speech_span_leaves_out_the_background_before_and_after_the_voice() -> None:
    voice = _vowel(2.0)  # sound from 0.5 s to 1.5 s
    for seed, level in ((1, 0.02), (2, 0.05)):
        x = (voice + level * _chatter(2.0, seed)).astype(np.float32)
        start, end = speech_span(x)
        margin = SPAN_MARGIN * RATE
        assert 0.5 * RATE - margin - 0.1 * RATE <= start <= 0.5 * RATE
        assert 1.5 * RATE <= end <= 1.5 * RATE + margin + 0.1 * RATE


def test_without_a_background_the_span_is_the_whole_utterance() -> None:
    clean = _vowel()  # digital silence around the voice: decoded as it always was
    assert speech_span(clean) == (0, len(clean))
    hum = (0.05 * _chatter(1.0, 3)).astype(np.float32)  # a background and no voice over it
    assert speech_span(hum) == (0, len(hum))


def test_a_faint_floor_under_the_voice_is_no_background_to_trim() -> None:
    # Piper's clean audio: trimmed to the span, a request heard right lost its confidence
    rng = np.random.default_rng(4)
    voice = (_vowel(2.0) + 1e-4 * rng.standard_normal(2 * RATE)).astype(np.float32)
    assert speech_span(voice) == (0, len(voice))
