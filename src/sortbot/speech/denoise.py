"""Noise reduction before recognition: a Wiener filter with a decision-directed a priori SNR
(Ephraim and Malah 1984; Scalart and Filho 1996), pure functions over 16 kHz samples.

The noise spectrum is a low percentile of each frequency's power over the utterance's frames:
a spoken command leaves every frequency quiet in most of its frames, so the percentile is the
background's level there. PocketSphinx's own noise removal (``remove_noise``, on in the en-us
model) tracks a noise level per filterbank channel after the filterbank; filtering the
spectrum first, finer than its 25 channels, halved the error rate the decoder has left in
white noise (see docs/speech.md, session 8). Audio with no background (synthetic speech with
digital silence around it) has a noise estimate of zero and passes unchanged.
"""

from __future__ import annotations

import numpy as np

from sortbot.speech.audio import Samples

FRAME = 512  # 32 ms at 16 kHz
HOP = FRAME // 2
#: The share of the frames below which a frequency's power counts as the background.
NOISE_PERCENTILE = 10.0
#: The percentile under-estimates the noise's mean power (it is the quieter part of it).
NOISE_BIAS = 1.5
#: Smoothing of the a priori SNR with the last frame's estimate (the "decision-directed" alpha):
#: near 1 it keeps the residual noise from fluctuating ("musical noise").
SMOOTHING = 0.98
#: Audio whose loud frames (the tenth loudest) are not this many times as loud as its quiet
#: ones (white noise alone: x1.2) holds no speech to bring out and is left as it is: the
#: filter's residue of noise alone was heard as words ("what", confidence 0.14, for 2 s of
#: white noise; a command at 5 dB SNR is still x4).
SPEECH_OVER_NOISE = 2.0  # 3 dB
#: The least gain: a frequency is never cut by more than 20 dB, so weak speech under the noise
#: (and the noise's own shape, which the acoustic model's training data had) is not erased.
GAIN_FLOOR = 0.1


def _window() -> np.ndarray:
    """A square-root Hann window: applied at analysis and synthesis, its square overlap-adds
    to one at half-frame hops, so a gain of one gives the input back."""
    return np.sqrt(np.hanning(FRAME + 1)[:FRAME])


def noise_spectrum(power: np.ndarray) -> np.ndarray:
    """The background's power per frequency from frames x frequencies ``power``: zero where a
    tenth of the frames is digital silence (synthetic speech; its weak sounds between the
    harmonics are no noise to remove: on clean espeak, estimating the noise from the frames
    with sound only cost 4 points of WER)."""
    noise: np.ndarray = NOISE_BIAS * np.percentile(power, NOISE_PERCENTILE, axis=0)
    return noise


def wiener_gains(power: np.ndarray, noise: np.ndarray) -> np.ndarray:
    """Per frame and frequency, the Wiener gain xi / (1 + xi) of the decision-directed a priori
    SNR xi, never below :data:`GAIN_FLOOR`; one where there is no noise."""
    gains = np.ones_like(power)
    safe = np.where(noise > 0.0, noise, 1.0)
    has_noise = noise > 0.0
    last = np.zeros(power.shape[1])  # the last frame's clean power estimate
    for t in range(power.shape[0]):
        post = power[t] / safe  # a posteriori SNR
        prio = SMOOTHING * last / safe + (1.0 - SMOOTHING) * np.maximum(post - 1.0, 0.0)
        g = np.where(has_noise, np.maximum(prio / (1.0 + prio), GAIN_FLOOR), 1.0)
        gains[t] = g
        last = g * g * power[t]
    return gains


def denoise(x: Samples) -> Samples:
    """``x`` with its stationary background reduced (the whole utterance: its own estimate).

    >>> rng = np.random.default_rng(0)
    >>> t = np.arange(16000) / 16000
    >>> tone = np.where(t > 0.5, 0.3 * np.sin(2 * np.pi * 500 * t), 0.0)
    >>> noisy = (tone + 0.05 * rng.standard_normal(16000)).astype(np.float32)
    >>> y = denoise(noisy)
    >>> def snr(z): return 10 * np.log10(np.mean(tone**2) / np.mean((z - tone) ** 2))
    >>> bool(snr(y) > snr(noisy) + 3)
    True
    >>> quiet = np.zeros(8000, np.float32)
    >>> bool(np.array_equal(denoise(quiet), quiet))
    True
    """
    if len(x) < FRAME:
        return x
    w = _window()
    # padded so that every sample is in two frames; the padding's frames are not counted
    pad = np.concatenate([np.zeros(FRAME), x.astype(np.float64), np.zeros(FRAME)])
    n = (len(pad) - FRAME) // HOP + 1
    idx = np.arange(FRAME)[None, :] + HOP * np.arange(n)[:, None]
    spec = np.fft.rfft(pad[idx] * w, axis=1)
    power = np.abs(spec) ** 2
    noise = noise_spectrum(power[2:-2])
    totals = power[2:-2].sum(axis=1)
    quiet, loud = np.percentile(totals, [NOISE_PERCENTILE, 100.0 - NOISE_PERCENTILE])
    if not noise.any() or loud < SPEECH_OVER_NOISE * quiet:
        return x
    frames = np.fft.irfft(spec * wiener_gains(power, noise), n=FRAME, axis=1) * w
    out = np.zeros(len(pad))
    np.add.at(out, idx, frames)
    return out[FRAME : FRAME + len(x)].astype(np.float32)
