"""The Wiener pre-filter (speech/denoise.py): what it removes and what it must leave alone."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from sortbot.speech.audio import RATE
from sortbot.speech.denoise import FRAME, HOP, _window, denoise, noise_spectrum, wiener_gains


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


def test_no_noise_means_a_gain_of_one() -> None:
    power = np.abs(np.random.default_rng(0).standard_normal((20, FRAME // 2 + 1)))
    assert np.array_equal(wiener_gains(power, np.zeros(FRAME // 2 + 1)), np.ones_like(power))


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
