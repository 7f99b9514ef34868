"""Audio as numbers: WAV files in and out, channel and sample-rate conversion, noise mixing.

Everything inside the package is mono float32 in [-1, 1] at :data:`RATE` (what the recogniser
wants); the edges convert whatever a file or a device gives.
"""

from __future__ import annotations

import io
import math
import os
import tempfile
import wave
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np
import numpy.typing as npt

from sortbot.speech.errors import SpeechError, missing_extra

RATE = 16000  # Hz: PocketSphinx's en-us acoustic model is trained on 16 kHz speech
Samples = npt.NDArray[np.float32]


@dataclass(frozen=True)
class Audio:
    """Mono samples in [-1, 1] at ``rate`` Hz."""

    samples: Samples
    rate: int = RATE

    @property
    def seconds(self) -> float:
        return len(self.samples) / self.rate

    def pcm16(self) -> bytes:
        """Little-endian signed 16-bit PCM, what PocketSphinx and sound devices take."""
        clipped = np.clip(self.samples, -1.0, 1.0)
        return (clipped * 32767.0).astype("<i2").tobytes()

    def at(self, rate: int) -> Audio:
        return self if rate == self.rate else Audio(resample(self.samples, self.rate, rate), rate)

    def __add__(self, other: Audio) -> Audio:
        b = other.at(self.rate)
        return Audio(np.concatenate([self.samples, b.samples]).astype(np.float32), self.rate)


def silence(seconds: float, rate: int = RATE) -> Audio:
    return Audio(np.zeros(round(seconds * rate), np.float32), rate)


def from_pcm16(data: bytes, rate: int = RATE) -> Audio:
    return Audio((np.frombuffer(data, "<i2").astype(np.float32) / 32768.0), rate)


def to_mono(frames: npt.NDArray[np.float32]) -> Samples:
    """Average the channels of a (samples, channels) array."""
    if frames.ndim == 1:
        return frames.astype(np.float32)
    return np.asarray(frames.mean(axis=1), dtype=np.float32)


def resample(x: Samples, src: int, dst: int) -> Samples:
    """Band-limited polyphase resampling (scipy's ``resample_poly``, Kaiser-windowed FIR).

    >>> y = resample(np.ones(441, np.float32), 44100, 16000)
    >>> len(y), round(float(y[80]), 3)
    (160, 1.0)
    """
    if src == dst or len(x) == 0:
        return x.astype(np.float32)
    try:
        from scipy.signal import resample_poly
    except ImportError as err:
        raise missing_extra(err.name or "scipy") from None
    ratio = Fraction(dst, src).limit_denominator(1000)
    y = resample_poly(x.astype(np.float64), ratio.numerator, ratio.denominator)
    return np.asarray(y, dtype=np.float32)


def read_wav(path: Path) -> Audio:
    """A WAV file as mono audio at :data:`RATE`; any rate, channel count and PCM width.

    A file that is missing, corrupt, empty or not PCM raises :class:`SpeechError` naming it.
    """
    return _read_wav(str(path), path)


def wav_from_bytes(data: bytes, name: str) -> Audio:
    """WAV bytes (e.g. a synthesiser's output) as mono audio at :data:`RATE`."""
    return _read_wav(io.BytesIO(data), Path(name))


def _read_wav(source: str | io.BytesIO, path: Path) -> Audio:
    try:
        with wave.open(source, "rb") as w:
            channels, width, rate = w.getnchannels(), w.getsampwidth(), w.getframerate()
            raw = w.readframes(w.getnframes())
    except FileNotFoundError:
        raise SpeechError("bad_path", f"{path}: no such WAV file") from None
    except IsADirectoryError:
        raise SpeechError("bad_path", f"{path}: is a folder, not a WAV file") from None
    except (wave.Error, EOFError, OSError) as err:
        raise SpeechError("bad_audio", f"{path}: not a readable WAV file ({err})") from None
    if channels < 1 or rate <= 0 or width not in (1, 2, 3, 4):
        raise SpeechError("bad_audio", f"{path}: unsupported WAV format")
    usable = len(raw) - len(raw) % (width * channels)
    if usable == 0:
        raise SpeechError("bad_audio", f"{path}: the WAV file holds no audio")
    frames = _decode_pcm(raw[:usable], width).reshape(-1, channels)
    return Audio(to_mono(frames), rate).at(RATE)


def _decode_pcm(raw: bytes, width: int) -> npt.NDArray[np.float32]:
    if width == 1:  # 8-bit WAV is unsigned
        return (np.frombuffer(raw, np.uint8).astype(np.float32) - 128.0) / 128.0
    if width == 3:
        b = np.frombuffer(raw, np.uint8).reshape(-1, 3).astype(np.int32)
        v = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        v = np.where(v >= 1 << 23, v - (1 << 24), v)
        return (v / float(1 << 23)).astype(np.float32)
    dtype = "<i2" if width == 2 else "<i4"
    return (np.frombuffer(raw, dtype).astype(np.float32) / float(1 << (8 * width - 1))).astype(
        np.float32
    )


def write_wav(path: Path, audio: Audio) -> None:
    """Write 16-bit mono PCM atomically (a temporary file in the same folder, then rename)."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f, wave.open(f, "wb") as w:
            w.setnchannels(1)
            w.setsampwidth(2)
            w.setframerate(audio.rate)
            w.writeframes(audio.pcm16())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def rms(x: Samples) -> float:
    return float(np.sqrt(np.mean(np.square(x, dtype=np.float64)))) if len(x) else 0.0


def speech_level(x: Samples) -> float:
    """The RMS of the active part of ``x`` (|x| above 1 % of its peak): a spoken command's
    level, which pauses and lead-in silence do not lower.

    >>> round(speech_level(np.concatenate([np.zeros(800), 0.5 * np.ones(800)]).astype(np.float32)), 3)
    0.5
    """
    if len(x) == 0:
        return 0.0
    return rms(x[np.abs(x) > 0.01 * float(np.max(np.abs(x)))])


def with_floor(
    x: Samples, level: float, rng: np.random.Generator, below_db: float = 40.0
) -> Samples:
    """``x`` with white noise ``below_db`` under ``level`` (a speech level, :func:`speech_level`)
    added: the noise floor every microphone recording has and synthetic or digitally gated
    audio lacks. Audio that already has a floor as loud (a real recording, noisy speech) is
    changed by a fraction of a dB.

    >>> y = with_floor(np.zeros(16000, np.float32), 0.1, np.random.default_rng(0))
    >>> round(20 * math.log10(0.1 / rms(y)))
    40
    """
    if len(x) == 0 or level <= 0.0:
        return x
    g = level * 10 ** (-below_db / 20)
    return (x + g * rng.standard_normal(len(x))).astype(np.float32)


def mix_at_snr(speech: Samples, noise: Samples, snr_db: float) -> Samples:
    """``speech + g*noise`` with ``g`` chosen so that 10·log10(P_speech / P_noise) = snr_db.

    The speech power is measured over its active part (:func:`speech_level`), as SNR of a
    spoken command is meant; the noise is tiled or cut to the speech's length.
    """
    if len(speech) == 0:
        return speech
    reps = math.ceil(len(speech) / max(len(noise), 1))
    n = np.tile(noise, reps)[: len(speech)].astype(np.float64)
    p_speech = speech_level(speech) ** 2
    p_noise = rms(n.astype(np.float32)) ** 2
    if p_noise == 0.0:
        return speech
    g = math.sqrt(p_speech / (p_noise * 10 ** (snr_db / 10)))
    out = speech.astype(np.float64) + g * n
    peak = float(np.max(np.abs(out)))
    return (out / peak * 0.95 if peak > 1.0 else out).astype(np.float32)
