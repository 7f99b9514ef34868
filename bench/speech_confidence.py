"""Calibration of the recogniser's confidence on a development split, checked on a held-out one
(issue 12; docs/speech.md, session 10).

Episode utterances (those of the speech bench, every first utterance and answer; even ones for
development, odd ones held out) in the two voices Table II is spoken in, sentences outside the
task (the bench's list for development, a second list held out) in four voices, and noise
bursts (white, brown, a hum; two seeds). For the product's rule (the words' posteriors and how
well they read as a sentence of the task, ``voice.understood``) and, on the same audio, the path
posterior of sessions 7-9 at its threshold: the share of the utterances heard right that are
refused (false rejects, short and long), of those heard wrong that pass, and of the
out-of-domain audio that passes (false accepts). The fit threshold printed as chosen is the
lowest at which as few development out-of-domain sentences pass as pass the old rule.

    python bench/speech_confidence.py [--utterances 200]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

import speech_bench as sb
from sortbot.eval.episodes import read_episodes
from sortbot.speech.audio import Audio
from sortbot.speech.corpus import tokenize
from sortbot.speech.ngram import fit
from sortbot.speech.recognizer import Recognition
from sortbot.speech.synth import speak
from sortbot.speech.voice import CONFIDENCE_MIN, FIT_MIN

EPISODE_VOICES = {"espeak 160wpm p50": sb.PRODUCT_VOICE, "piper joe": sb.VOICES["piper joe"]}
#: the product voice, its slower repetition (the simulated user asked again), another espeak
OOD_VOICES = [sb.PRODUCT_VOICE, ("espeak", 120, 50), sb.VOICES["espeak 140wpm p35"],
              sb.VOICES["piper joe"]]  # fmt: skip
LONG = 7  # words: a request this long or longer counts as long


@dataclass(frozen=True)
class Item:
    kind: str  # "right", "wrong", "ood", "noise"
    split: str  # "dev" or "held"
    words: int  # of what was said (episodes) or heard
    confidence: float
    fit: float  # how well the words read as a sentence of the task (ngram.fit)
    path: float  # the path posterior of sessions 7-9 (x0.1 per general word)
    word_fit: float = 0.0  # the fit of session 10: every name a word of its own, no class
    overlong: bool = False  # a word heard longer than its phones allow (session 11)


def _noise(rng: np.random.Generator, kind: str) -> np.ndarray:
    n = int(16000 * rng.uniform(0.5, 3.0))
    if kind == "white":
        x = rng.standard_normal(n)
    elif kind == "brown":
        x = sb._brown(rng, n)
    else:  # a hum: a harmonic tone with a little hiss
        t = np.arange(n) / 16000
        f0 = rng.uniform(80, 300)
        x = np.sum([np.sin(2 * np.pi * f0 * (h + 1) * t) / (h + 1) for h in range(5)], axis=0)
        x = x / np.abs(x).max() + 0.05 * rng.standard_normal(n)
    return np.asarray(rng.uniform(0.05, 0.4) * x, np.float32)


def _item(kind: str, split: str, words: int, r: Recognition, f: float, f0: float) -> Item:
    """One scored recognition: what the recogniser heard (r) and its two fits."""
    return Item(kind, split, words, r.confidence, f, r.path_posterior, f0, bool(r.overlong))


def collect(n: int) -> list[Item]:
    sb._init()
    episodes, _ = read_episodes(sb.EPISODES / "en.jsonl")
    utts = sb.utterances(episodes, n)
    items = []
    for voice in EPISODE_VOICES.values():
        synth = sb._synth(*voice)
        for i, u in enumerate(tqdm(utts, desc=f"episodes {voice}", file=sys.stderr)):
            r, _ = sb._heard(u.scene, speak(synth, u.text), u.expect)
            rec = sb._recognizer(u.scene)
            ref = rec.plain(tokenize(u.text, "en"))
            kind = "right" if rec.plain(r.words) == ref else "wrong"
            split = "dev" if i % 2 == 0 else "held"
            f = rec.fit(r.words, u.expect)
            f0 = fit(rec.model_for(rec.expectation(u.expect)), r.words)
            items.append(_item(kind, split, len(ref), r, f, f0))
    scenes = sorted({u.scene for u in utts})
    for split, texts in (("dev", sb.OUT_OF_DOMAIN), ("held", sb.OUT_OF_DOMAIN_HELD)):
        for voice in OOD_VOICES:
            synth = sb._synth(*voice)
            for j, text in enumerate(texts):
                rec = sb._recognizer(scenes[j % len(scenes)])
                r = rec.recognize(speak(synth, text))
                f, f0 = rec.fit(r.words), fit(rec.lm, r.words)
                items.append(_item("ood", split, len(r.words), r, f, f0))
    for split, seed in (("dev", 0), ("held", 1)):
        rng = np.random.default_rng(seed)
        for k in range(30):
            x = _noise(rng, ("white", "brown", "hum")[k % 3])
            rec = sb._recognizer(scenes[k % len(scenes)])
            r = rec.recognize(Audio(x))
            f, f0 = rec.fit(r.words), fit(rec.lm, r.words)
            items.append(_item("noise", split, len(r.words), r, f, f0))
    return items


def _share(items: list[Item], ok: Callable[[Item], bool]) -> str:
    return f"{sum(ok(i) for i in items):3d}/{len(items):<3d}"


def report(items: list[Item], rule: str, passes: Callable[[Item], bool]) -> None:
    cells = []
    for split in ("dev", "held"):
        of = [i for i in items if i.split == split]
        right = [i for i in of if i.kind == "right"]
        short = [i for i in right if i.words < LONG]
        long = [i for i in right if i.words >= LONG]
        refused = lambda i: not passes(i)  # noqa: E731
        cells.append(
            f"{split}: refused right {_share(right, refused)} "
            f"(1-{LONG - 1} words {_share(short, refused)}, {LONG}+ {_share(long, refused)}) "
            f"passed wrong {_share([i for i in of if i.kind == 'wrong'], passes)} "
            f"out-of-domain {_share([i for i in of if i.kind == 'ood'], passes)} "
            f"noise {_share([i for i in of if i.kind == 'noise'], passes)}"
        )
    print(f"{rule}\n  " + "\n  ".join(cells))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--utterances", type=int, default=200)
    args = ap.parse_args()
    t0 = time.perf_counter()
    items = collect(args.utterances)
    dev_ood = [i for i in items if i.split == "dev" and i.kind == "ood"]
    old_fa = sum(i.path >= sb.PATH_POSTERIOR_MIN for i in dev_ood)
    # the fit threshold at which, with the shipped confidence threshold, as few development
    # out-of-domain sentences pass as pass the old rule
    fits = sorted(
        (i.fit for i in dev_ood if i.words and i.confidence >= CONFIDENCE_MIN), reverse=True
    )
    chosen = fits[old_fa] + 1e-9 if old_fa < len(fits) else -99.0
    n_ep = sum(i.kind in ("right", "wrong") for i in items)
    print(f"speech confidence: {n_ep} episode utterances ({', '.join(EPISODE_VOICES)}), "
          f"{len(dev_ood) * 2} out-of-domain sentences, "
          f"{sum(i.kind == 'noise' for i in items)} noise bursts ({time.perf_counter() - t0:.0f} s)\n")  # fmt: skip
    report(items, f"path posterior >= {sb.PATH_POSTERIOR_MIN} (sessions 7-9)",
           lambda i: i.words > 0 and i.path >= sb.PATH_POSTERIOR_MIN)  # fmt: skip
    report(items, f"confidence >= {CONFIDENCE_MIN} alone",
           lambda i: i.words > 0 and i.confidence >= CONFIDENCE_MIN)  # fmt: skip
    report(items, f"confidence >= {CONFIDENCE_MIN} and fit >= {FIT_MIN}, names as words (session 10)",
           lambda i: i.words > 0 and i.confidence >= CONFIDENCE_MIN and i.word_fit >= FIT_MIN)  # fmt: skip
    report(items, f"confidence >= {CONFIDENCE_MIN} and fit >= {FIT_MIN}, names as classes",
           lambda i: i.words > 0 and i.confidence >= CONFIDENCE_MIN and i.fit >= FIT_MIN)  # fmt: skip
    report(items, "... and no word longer than its phones allow (shipped)",
           lambda i: i.words > 0 and i.confidence >= CONFIDENCE_MIN and i.fit >= FIT_MIN
           and not i.overlong)  # fmt: skip
    print(f"\nchosen on dev (as many dev out-of-domain sentences pass as pass the old rule, "
          f"{old_fa}): fit >= {chosen:.3g}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
