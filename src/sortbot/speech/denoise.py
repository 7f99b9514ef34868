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


class Wiener:
    """The filter over audio as it comes, with a noise spectrum known beforehand (for the
    microphone: the background of the last utterance heard). :meth:`feed` returns the samples
    that are complete, one hop (16 ms) behind; :meth:`flush` the rest. Fed a whole utterance
    it gives what :func:`denoise` gives with the same noise spectrum."""

    def __init__(self, noise: np.ndarray) -> None:
        self.noise = noise
        self._safe = np.where(noise > 0.0, noise, 1.0)
        self._w = _window()
        self._last = np.zeros(len(noise))  # the last frame's clean power over the noise's
        self._inp = np.zeros(FRAME - HOP)  # samples not yet in a finished frame
        self._out = np.zeros(FRAME)  # the overlap-add of the frames so far
        self._skip = FRAME - HOP  # what comes out first is the priming's
        self._fed = self._given = 0

    def _frames(self, frames: np.ndarray) -> np.ndarray:
        """Frames x samples in, their filtered frames out (the FFTs at once, the gains in
        order: each frame's a priori SNR takes the last one's estimate)."""
        spec = np.fft.rfft(frames * self._w, axis=1)
        power = np.abs(spec) ** 2
        snr = power / self._safe  # a posteriori SNR
        fresh = (1 - SMOOTHING) * np.maximum(snr - 1, 0)  # its part of the a priori SNR
        gains = np.empty_like(power)
        last = self._last  # the last frame's clean power / the noise's
        for t in range(len(power)):
            prio = SMOOTHING * last + fresh[t]
            g = np.maximum(prio / (1.0 + prio), GAIN_FLOOR)
            last = g * g * snr[t]
            gains[t] = g
        self._last = last
        gains[:, self.noise <= 0.0] = 1.0
        out: np.ndarray = np.fft.irfft(spec * gains, n=FRAME, axis=1) * self._w
        return out

    def _run(self, x: np.ndarray) -> Samples:
        inp = np.concatenate([self._inp, x.astype(np.float64)])
        n = (len(inp) - FRAME) // HOP + 1 if len(inp) >= FRAME else 0
        acc = np.concatenate([self._out, np.zeros(n * HOP)])
        if n:
            idx = np.arange(FRAME)[None, :] + HOP * np.arange(n)[:, None]
            np.add.at(acc, idx, self._frames(inp[idx]))
        y, self._out, self._inp = acc[: n * HOP], acc[n * HOP :], inp[n * HOP :]
        cut = min(self._skip, len(y))
        self._skip -= cut
        y = y[cut:][: self._fed - self._given]
        self._given += len(y)
        return y.astype(np.float32)

    def feed(self, x: Samples) -> Samples:
        """The next samples in; the filtered samples that are complete out."""
        self._fed += len(x)
        return self._run(x)

    def flush(self) -> Samples:
        """The filtered samples still held (the input ends here)."""
        return self._run(np.zeros(FRAME))


def background(x: Samples) -> np.ndarray | None:
    """The noise spectrum of a whole utterance (:func:`noise_spectrum` of its frames), or None
    where there is nothing to remove: no background (digital silence) or no speech over it."""
    if len(x) < FRAME:
        return None
    w = _window()
    # padded so that every sample is in two frames; the padding's frames are not counted
    pad = np.concatenate([np.zeros(FRAME), x.astype(np.float64), np.zeros(FRAME)])
    n = (len(pad) - FRAME) // HOP + 1
    idx = np.arange(FRAME)[None, :] + HOP * np.arange(n)[:, None]
    power = (np.abs(np.fft.rfft(pad[idx] * w, axis=1)) ** 2)[2:-2]
    noise = noise_spectrum(power)
    quiet, loud = np.percentile(power.sum(axis=1), [NOISE_PERCENTILE, 100.0 - NOISE_PERCENTILE])
    if not noise.any() or loud < SPEECH_OVER_NOISE * quiet:
        return None
    return noise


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
    noise = background(x)
    if noise is None:
        return x
    f = Wiener(noise)
    return np.concatenate([f.feed(x), f.flush()])


#: Frames of the speech span's energy (10 ms) and the window it is smoothed over (50 ms): a
#: burst of the background shorter than that does not count as the speaker's voice.
SPAN_FRAME = 160
SPAN_SMOOTH = 5
#: Kept either side of the span (weak first and last sounds, a fricative under the noise).
SPAN_MARGIN = 0.2
#: Where between the quiet frames' energy and the loud ones' (in dB) the voice starts: two
#: thirds of the way up, above the peaks of a babble 10 dB under the voice (half way, its
#: peaks after a command were taken for the voice).
SPAN_LEVEL = 2 / 3
#: A background this far under the voice (30 dB: a quiet room's floor) is no talk to be heard
#: as words, and the whole utterance is decoded: trimmed to the span, Piper's clean "how many
#: walnuts are in the box", heard right, fell from confidence 0.5-0.9 to 0.02 (asked again).
SPAN_OVER_NOISE = 1000.0


def speech_span(x: Samples, rate: int = 16000) -> tuple[int, int]:
    """The samples ``x[start:end]`` that hold the speaker's voice in an utterance with a
    background (as heard, before :func:`denoise`, whose residue of a background that comes and
    goes is no steady floor to measure against): from the first to the last stretch louder than the
    level :data:`SPAN_LEVEL` of the way from the quiet frames' energy to the loud ones', with :data:`SPAN_MARGIN`
    either side. The whole of ``x`` where there is no background (digital silence) or no
    voice over it (:func:`background`'s test), so clean audio is decoded as it was.

    Babble (other people talking) is no stationary noise for the filter to remove, and in the
    stretches before and after the command, where it is all there is, the search heard it as
    words: "the left basket" at 10 dB babble was heard "the little demands two small it".

    >>> rng = np.random.default_rng(0)
    >>> x = 0.01 * rng.standard_normal(48000)
    >>> x[16000:24000] += 0.3 * np.sin(np.arange(8000) / 3)
    >>> speech_span(x.astype(np.float32))
    (12480, 27520)
    >>> speech_span(np.zeros(8000, np.float32))
    (0, 8000)
    """
    n = len(x) // SPAN_FRAME
    whole = (0, len(x))
    if n < 2 * SPAN_SMOOTH:
        return whole
    frames = x[: n * SPAN_FRAME].astype(np.float64).reshape(n, SPAN_FRAME)
    energy = np.convolve(np.mean(frames**2, axis=1), np.ones(SPAN_SMOOTH) / SPAN_SMOOTH, "same")
    quiet, loud = np.percentile(energy, [NOISE_PERCENTILE, 100.0 - NOISE_PERCENTILE])
    if quiet <= 0.0 or not SPEECH_OVER_NOISE * quiet <= loud <= SPAN_OVER_NOISE * quiet:
        return whole
    active = np.nonzero(energy > quiet ** (1 - SPAN_LEVEL) * loud**SPAN_LEVEL)[0]
    margin = round(SPAN_MARGIN * rate)
    start = max(0, int(active[0]) * SPAN_FRAME - margin)
    end = min(len(x), (int(active[-1]) + 1) * SPAN_FRAME + margin)
    return start, end
