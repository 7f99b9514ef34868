from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sortbot.speech.audio import RATE, Audio, mix_at_snr, read_wav, rms, write_wav
from sortbot.speech.errors import SpeechError


def _tone(rate: int, seconds: float = 0.5, hz: float = 440.0) -> np.ndarray:
    t = np.arange(int(rate * seconds)) / rate
    return (0.5 * np.sin(2 * np.pi * hz * t)).astype(np.float32)


def _write(path: Path, x: np.ndarray, rate: int, width: int, channels: int) -> None:
    frames = np.repeat(x[:, None], channels, axis=1)
    if width == 1:
        raw = (frames * 127 + 128).astype(np.uint8).tobytes()
    elif width == 3:
        v = (frames * (2**23 - 1)).astype("<i4").reshape(-1)
        raw = b"".join(int(s).to_bytes(3, "little", signed=True) for s in v)
    else:
        raw = (frames * (2 ** (8 * width - 1) - 1)).astype(f"<i{width}").tobytes()
    with wave.open(str(path), "wb") as w:
        w.setnchannels(channels)
        w.setsampwidth(width)
        w.setframerate(rate)
        w.writeframes(raw)


@pytest.mark.parametrize(
    ("rate", "width", "channels"), [(8000, 1, 1), (22050, 2, 2), (44100, 3, 1), (48000, 4, 2)]
)
def test_any_rate_width_and_channels_become_16k_mono(
    tmp_path: Path, rate: int, width: int, channels: int
) -> None:
    p = tmp_path / "in.wav"
    _write(p, _tone(rate), rate, width, channels)
    a = read_wav(p)
    assert a.rate == RATE
    assert abs(a.seconds - 0.5) < 0.01
    # the tone keeps its level and its frequency through the conversion
    assert abs(rms(a.samples[800:-800]) - 0.5 / np.sqrt(2)) < 0.02
    spectrum = np.abs(np.fft.rfft(a.samples))
    assert abs(np.argmax(spectrum) * RATE / len(a.samples) - 440) < 5


def test_corrupt_empty_and_missing_files_are_named(tmp_path: Path) -> None:
    bad = tmp_path / "bad.wav"
    bad.write_bytes(b"RIFF\x00\x00\x00\x00WAVEjunk")
    empty = tmp_path / "empty.wav"
    _write(empty, np.zeros(0, np.float32), 16000, 2, 1)
    for path in (bad, empty, tmp_path / "missing.wav", tmp_path):
        with pytest.raises(SpeechError) as err:
            read_wav(path)
        assert str(path) in str(err.value)
        assert "\n" not in str(err.value)


def test_write_is_atomic_and_round_trips(tmp_path: Path) -> None:
    a = Audio(_tone(RATE))
    p = tmp_path / "out.wav"
    write_wav(p, a)
    assert [q.name for q in tmp_path.iterdir()] == ["out.wav"]
    b = read_wav(p)
    assert np.max(np.abs(b.samples - a.samples)) < 1e-3


@settings(max_examples=25, deadline=None)
@given(st.floats(-5, 30), st.integers(0, 2**31 - 1))
def test_noise_is_mixed_at_the_asked_snr(snr: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    speech = _tone(RATE, 1.0)
    noise = rng.standard_normal(RATE // 3).astype(np.float32)
    mixed = mix_at_snr(speech, noise, snr)
    if np.max(np.abs(mixed)) >= 0.95 - 1e-6:  # rescaled to avoid clipping: same ratio
        scale = np.dot(mixed, speech) / np.dot(speech, speech)
    else:
        scale = 1.0
    added = mixed / scale - speech
    measured = 10 * np.log10(rms(speech) ** 2 / rms(added) ** 2)
    assert abs(measured - snr) < 0.3


def test_the_floor_fills_digital_silence_and_leaves_a_recording_alone() -> None:
    from sortbot.speech.audio import speech_level, with_floor

    rng = np.random.default_rng(3)
    tone = np.concatenate([np.zeros(RATE // 2, np.float32), _tone(RATE)])
    level = speech_level(tone)
    assert level == pytest.approx(0.5 / np.sqrt(2), rel=0.01)  # the pause does not lower it
    floored = with_floor(tone, level, rng, below_db=40.0)
    gap = floored[: RATE // 2]  # the digital silence now holds the floor, 40 dB down
    assert 20 * np.log10(level / rms(gap)) == pytest.approx(40.0, abs=0.5)
    # a recording with a floor of its own at 30 dB keeps its SNR within a dB
    recorded = mix_at_snr(tone, rng.standard_normal(len(tone)).astype(np.float32), 30.0)
    noise_before = rms(recorded[: RATE // 2])
    noise_after = rms(with_floor(recorded, speech_level(recorded), rng)[: RATE // 2])
    assert 20 * np.log10(noise_after / noise_before) < 0.5
    assert with_floor(tone, 0.0, rng) is tone  # no level known: nothing added
