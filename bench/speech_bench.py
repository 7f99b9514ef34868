"""Benchmark: speech in and out on the evaluation episodes (issue 12).

Utterances are drawn from the episodes (every first utterance and every answer, evenly spaced
through the file, never hand-picked), synthesised by espeak-ng at two speeds x two pitches and
by Piper, mixed with white noise and with babble (other synthesised sentences) at 20, 10 and
5 dB SNR, and recognised by the domain recogniser. Printed: WER and sentence accuracy per voice
x noise, the real-time factor, the reference in the same run (PocketSphinx with its stock
general language model), Table II through the voice (TTS -> audio -> ASR -> dialogue) next to
typed Table II on the same episodes, the synthesis round trip, and the reply latency.

    python bench/speech_bench.py [--utterances 200] [--jobs 2] [--plot speech_bench.png]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from multiprocessing import Pool
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.eval.episodes import Episode, read_episodes
from sortbot.eval.runner import Resources, rates
from sortbot.eval.user import Result, play
from sortbot.speech.audio import Audio, mix_at_snr
from sortbot.speech.corpus import CorpusBuilder, tokenize
from sortbot.speech.recognizer import (
    AsrModel,
    CorpusRecognizer,
    DomainRecognizer,
    Recognition,
    StockRecognizer,
)
from sortbot.speech.rescore import SceneReader
from sortbot.speech.synth import EspeakSynthesizer, PiperSynthesizer, Synthesizer, speak
from sortbot.speech.voice import CONFIDENCE_MIN, FIT_MIN, expected_slots, understood

#: The threshold of the confidence of sessions 7-9 (the best path's posterior), printed beside
#: the confidence for the same audio.
PATH_POSTERIOR_MIN = 0.001

EPISODES = Path(__file__).resolve().parents[1] / "data" / "eval"
#: voice name -> (synthesiser, speed in words per minute, pitch 0-99)
VOICES = {
    "espeak 140wpm p35": ("espeak", 140, 35),
    "espeak 140wpm p65": ("espeak", 140, 65),
    "espeak 180wpm p35": ("espeak", 180, 35),
    "espeak 180wpm p65": ("espeak", 180, 65),
    "piper joe": ("piper", 0, 0),
}
PRODUCT_VOICE = ("espeak", 160, 50)  # what chat and run speak with (the default --tts)
REPLY_VOICES = {
    "espeak 160wpm (default)": PRODUCT_VOICE,
    "piper joe (--tts piper)": VOICES["piper joe"],
}
#: Speech outside the task, for the confidence threshold: everyday requests and remarks
#: (written for this check, about nothing on the platform), in the product and Piper voices.
OUT_OF_DOMAIN = [
    "what is the weather like tomorrow",
    "my brother lives in a small town by the sea",
    "could you recommend a good book to read",
    "the meeting has been moved to thursday afternoon",
    "i forgot my password again",
    "turn on the radio and play some music",
    "how old is the president of france",
    "we should paint the kitchen walls",
    "did you watch the football game last night",
    "remind me to call my mother at six",
    "the train was late because of the snow",
    "can you help me write an email to my boss",
]
#: More of them, written after the threshold was chosen on the list above: held out.
OUT_OF_DOMAIN_HELD = [
    "the dentist said i should floss more often",
    "our neighbours are moving to canada next spring",
    "please book a table for four at eight o'clock",
    "i think it is going to rain this weekend",
    "what time does the pharmacy close on sundays",
    "she has been learning to play the violin",
    "my phone battery dies before lunch every day",
    "tell me a joke about elephants",
    "the price of petrol went up again",
    "we watched a documentary about whales last night",
    "how far is it to the nearest airport",
    "could you translate this letter into german",
]
NOISES: list[tuple[str, float | None]] = [
    ("clean", None),
    ("white", 20.0),
    ("white", 10.0),
    ("white", 5.0),
    ("babble", 20.0),
    ("babble", 10.0),
    ("babble", 5.0),
]
BABBLE_TALKERS = 5


def word_errors(ref: tuple[str, ...], hyp: tuple[str, ...]) -> int:
    """Levenshtein distance over words (substitutions + deletions + insertions).

    >>> word_errors(("put", "the", "apple"), ("put", "a", "apple", "here"))
    2
    """
    row = list(range(len(hyp) + 1))
    for i, r in enumerate(ref, 1):
        prev, row[0] = row[0], i
        for j, h in enumerate(hyp, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (r != h))
    return row[-1]


@dataclass(frozen=True)
class Utterance:
    text: str
    scene: Path
    lang: str
    expect: tuple[str, ...] = ()  # the slot this answers (what the robot asked); () first turn


def utterances(episodes: list[Episode], n: int) -> list[Utterance]:
    """Every first utterance and answer (unique per scene), then ``n`` of them evenly spaced."""
    seen: dict[tuple[str, Path], Utterance] = {}
    for ep in episodes:
        turns = [(ep.say, ()), *((a, (slot,)) for slot, a in ep.answers.items())]
        for text, expect in turns:
            seen.setdefault((text, ep.scene), Utterance(text, ep.scene, ep.lang, expect))
    items = list(seen.values())
    if n >= len(items):
        return items
    step = len(items) / n
    return [items[int(i * step)] for i in range(n)]


# -- worker state (one per process) ------------------------------------------------------------
_W: dict[str, Any] = {}


def _synth(kind: str, speed: int, pitch: int) -> Synthesizer:
    key = f"synth:{kind}:{speed}:{pitch}"
    if key not in _W:
        _W[key] = PiperSynthesizer() if kind == "piper" else EspeakSynthesizer("en", speed, pitch)
    synth: Synthesizer = _W[key]
    return synth


def _recognizer(scene: Path) -> DomainRecognizer:
    key = f"asr:{scene}"
    if key not in _W:
        res: Resources = _W["res"]
        builder = CorpusBuilder("en", res.lexicon, res.case_base("en"))
        _W[key] = DomainRecognizer(builder, AsrModel.english(), res.scene(scene))
    rec: DomainRecognizer = _W[key]
    return rec


def _reader(scene: Path) -> SceneReader:
    key = f"reader:{scene}"
    if key not in _W:
        res: Resources = _W["res"]
        cases = res.case_base("en")
        _W[key] = SceneReader(cases.language, res.lexicon, cases.destination_names(res.lexicon),
                              res.scene(scene))  # fmt: skip
    reader: SceneReader = _W[key]
    return reader


def _heard(scene: Path, audio: Audio, expect: tuple[str, ...], confidence: bool = True) -> tuple[
        Recognition, tuple[str, ...]]:  # fmt: skip
    """What the product's listener hears (the N-best read against the scene), and the
    decoder's own first hypothesis."""
    rec = _recognizer(scene)
    r = rec.recognize(audio, confidence=confidence, expect=expect)
    return _reader(scene).choose(r, expect, rec.vocabulary), r.words


def _understood(scene: Path, r: Recognition, expect: tuple[str, ...] = ()) -> bool:
    """The product's rule (``voice.understood``) with the model the turn was heard with."""
    rec = _recognizer(scene)
    return understood(r, rec.model_for(rec.expectation(expect)), classes=rec.classes)


def _init() -> None:
    _W["res"] = Resources()
    _W["stock"] = StockRecognizer(AsrModel.english())


@dataclass(frozen=True)
class Heard:
    voice: str
    noise: str
    ref: tuple[str, ...]
    hyp: tuple[str, ...]
    confidence: float
    rtf: float
    cpu_rtf: float
    stock: tuple[str, ...] | None = None  # the reference recogniser's words (some clean cases)
    path_posterior: float = 0.0  # the confidence of sessions 7-9, for comparison
    accepted: bool = False  # understood by the product's rule (voice.understood)
    timed: bool = False  # the confidence pass ran
    top: tuple[str, ...] = ()  # the decoder's own first hypothesis (before the N-best is read)


def _babble(utts: list[str], seed: int, length: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    synth = _synth(*PRODUCT_VOICE)
    out = np.zeros(length, np.float64)
    # as many talkers as there are other sentences, up to BABBLE_TALKERS (a short run has few)
    for text in rng.choice(utts, size=min(BABBLE_TALKERS, len(utts)), replace=False):
        x = speak(synth, str(text)).samples
        x = np.tile(x, int(np.ceil(length / len(x))) + 1)
        off = int(rng.integers(0, len(x) - length + 1))
        out += x[off : off + length]
    return out.astype(np.float32)


def _one(task: tuple[int, Utterance, str, list[str], bool, bool, bool]) -> list[Heard]:
    """One utterance in one voice, clean and (``noisy``) under every noise condition; the
    confidence pass runs on the clean audio (the product's path, timed), not on the noisy."""
    idx, utt, voice, others, with_stock, noisy, timed = task
    audio = speak(_synth(*VOICES[voice]), utt.text)
    rec = _recognizer(utt.scene)
    ref = rec.plain(tokenize(utt.text, "en"))
    rng = np.random.default_rng(idx)
    n = len(audio.samples)
    noises = {"white": rng.standard_normal(n).astype(np.float32)}
    if noisy:
        noises["babble"] = _babble(others, idx, n)
    out = []
    for kind, snr in NOISES if noisy else NOISES[:1]:
        if snr is None:
            x = audio
        else:
            x = Audio(mix_at_snr(audio.samples, noises[kind], snr), audio.rate)
        r, top = _heard(utt.scene, x, utt.expect, confidence=timed and snr is None)
        accepted = _understood(utt.scene, r, utt.expect)
        r = replace(r, words=rec.plain(r.words))
        stock = None
        if with_stock and snr is None:
            stock = _W["stock"].recognize(x).words
        name = "clean" if snr is None else f"{kind} {snr:g} dB"
        conf_pass = timed and snr is None
        top = rec.plain(top)
        h = Heard(voice, name, ref, r.words, r.confidence, r.rtf, r.cpu_rtf, stock,
                  r.path_posterior, accepted, conf_pass, top)  # fmt: skip
        out.append(h)
    return out


class VoiceUser:
    """The dialogue heard through the voice: the simulated user's text is spoken, recognised,
    and only then given to the session (a low-confidence turn is answered 'say again', with
    the same question's act and slots so the user repeats it). Asked to say it again, the
    user says it more slowly (20 words per minute slower each time), as people do; the same
    audio again would only be heard the same way."""

    def __init__(self, session: Session, synth: Synthesizer, scene: Path) -> None:
        self.session = session
        self.synth = synth
        self.scene = scene
        self.last: Reply | None = None
        self.heard: list[Recognition] = []
        self.said: list[tuple[str, str]] = []  # (what the user said, what was heard)
        self.refused = 0  # turns not understood (asked again)
        self._again = 0

    def greet(self) -> Reply:
        self.last = self.session.greet()
        return self.last

    def _voice(self) -> Synthesizer:
        if self._again == 0 or not isinstance(self.synth, EspeakSynthesizer):
            return self.synth
        return _synth("espeak", max(100, self.synth.speed - 20 * self._again), self.synth.pitch)

    def step(self, utterance: str) -> Reply:
        expect = expected_slots(self.last) if self.last is not None else ()
        r, _ = _heard(self.scene, speak(self._voice(), utterance), expect)
        self.heard.append(r)
        self.said.append((utterance, r.text))
        if not _understood(self.scene, r, expect):
            self.refused += 1
            assert self.last is not None
            self._again += 1
            return replace(self.last, text=self.session.book.say("say_again"))
        self._again = 0
        self.last = self.session.step(r.text)
        return self.last


#: an episode's result, its turns asked again, and each user turn as (said, heard)
Played = tuple[Result, int, tuple[tuple[str, str], ...]]


def _episode(task: tuple[Episode, tuple[str, int, int] | None]) -> Played:
    ep, voiced = task
    res: Resources = _W["res"]
    session = Session(
        res.scene(ep.scene),
        res.language(ep.lang),
        res.case_base(ep.lang),
        lexicon=res.lexicon,
        learn=False,
    )
    if not voiced:
        return play(ep, session), 0, ()
    user = VoiceUser(session, _synth(*voiced), ep.scene)
    result = play(ep, user)
    return result, user.refused, tuple(user.said)


def _round_trip(
    texts: list[str], voice: tuple[str, int, int]
) -> tuple[int, int, list[tuple[str, str]]]:
    """The robot's replies spoken by one of its voices and recognised back by a listener that
    knows the replies' language (a model of all of them), as the paper's synthesis test."""
    corpus = [tokenize(t, "en") for t in texts]
    rec = CorpusRecognizer(AsrModel.english())
    rec.compile(corpus)
    synth = _synth(*voice)
    ok, wrong = 0, []
    for text, ref in tqdm(
        list(zip(texts, corpus, strict=True)), desc="round trip", file=sys.stderr
    ):
        got = rec.recognize(speak(synth, text), confidence=False).words
        if got == ref:
            ok += 1
        else:
            wrong.append((" ".join(ref), " ".join(got)))
    return ok, len(texts), wrong


def _brown(rng: np.random.Generator, n: int) -> np.ndarray:
    """Brown (random-walk) noise without its drift: rumble, as of traffic or a fan."""
    x = np.cumsum(rng.standard_normal(n))
    x -= np.convolve(x, np.ones(400) / 400, "same")
    return np.asarray(x / x.std())


Calibration = dict[str, list[tuple[bool, float, float]]]


def _calibration(heard: list[Heard], scene: Path) -> Calibration:
    """(understood, confidence, the old path posterior) of utterances heard right (short and
    long) and wrong (clean, where the confidence pass ran), of out-of-domain sentences (the
    list the threshold was chosen on, and a held-out one) and of noise bursts."""
    clean = [h for h in heard if h.noise == "clean" and h.timed]
    right = [h for h in clean if h.hyp == h.ref]

    def of(hs: list[Heard]) -> list[tuple[bool, float, float]]:
        return [(h.accepted, h.confidence, h.path_posterior) for h in hs]

    out = {
        "episode utterances heard right": of(right),
        "  of them 1-6 words": of([h for h in right if len(h.ref) < 7]),
        "  of them 7 words or more": of([h for h in right if len(h.ref) >= 7]),
        "episode utterances heard wrong": of([h for h in clean if h.hyp != h.ref]),
    }
    rec = _recognizer(scene)

    def judged(audio: Audio) -> tuple[bool, float, float]:
        r = rec.recognize(audio)
        return _understood(scene, r), r.confidence, r.path_posterior

    for label, texts in (("(chosen on)", OUT_OF_DOMAIN), ("(held out)", OUT_OF_DOMAIN_HELD)):
        voices = (PRODUCT_VOICE, VOICES["piper joe"])
        got = [judged(speak(_synth(*v), text)) for v in voices for text in texts]
        out[f"out-of-domain sentences {label}"] = got
    rng = np.random.default_rng(0)
    for kind in ("white", "brown"):
        noise = []
        for _ in range(20):
            n = int(16000 * rng.uniform(0.5, 3.0))
            x = rng.standard_normal(n) if kind == "white" else _brown(rng, n)
            noise.append(judged(Audio((rng.uniform(0.05, 0.4) * x).astype(np.float32))))
        out[f"{kind} noise bursts"] = noise
    return out


def _latency(utts: list[Utterance], n: int) -> list[dict[str, float]]:
    """End of speech -> first reply sample: the endpoint's pause, what is left of recognition
    at the end of speech (the audio is decoded while it is spoken, in 30 ms frames as the
    microphone gives them), the dialogue step, synthesis of the reply's first phrase."""
    from sortbot.speech.endpoint import FRAME_SECONDS, Endpointing

    pause = Endpointing().pause
    res: Resources = _W["res"]
    out = []
    synth = _synth(*PRODUCT_VOICE)
    for u in utts[:n]:
        audio = speak(synth, u.text)
        rec = _recognizer(u.scene)
        session = Session(res.scene(u.scene), res.language("en"), res.case_base("en"),
                          lexicon=res.lexicon, learn=False)  # fmt: skip
        live = rec.start()
        step = int(FRAME_SECONDS * audio.rate)
        for i in range(0, len(audio.samples), step):
            live.feed(Audio(audio.samples[i : i + step], audio.rate))
        t0 = time.perf_counter()
        heard = live.finish()
        t1 = time.perf_counter()
        reply = session.step(heard.text)
        t2 = time.perf_counter()
        next(iter(synth.phrases(reply.text)))
        t3 = time.perf_counter()
        out.append({"pause": pause, "asr": t1 - t0, "dialogue": t2 - t1, "tts": t3 - t2,
                    "speech": audio.seconds})  # fmt: skip
    return out


def _table(
    rows: list[Heard], key: Callable[[Heard], tuple[str, ...] | None]
) -> tuple[float, float]:
    errs = words = ok = n = 0
    for h in rows:
        hyp = key(h)
        if hyp is None:
            continue
        e = word_errors(h.ref, hyp)
        errs += e
        words += len(h.ref)
        ok += e == 0
        n += 1
    return (errs / words if words else float("nan"), ok / n if n else float("nan"))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--utterances", type=int, default=200)
    ap.add_argument("--episode-every", type=int, default=1, help="Table II on every Nth episode")
    ap.add_argument("--round-trip", type=int, default=200, help="replies for the round trip")
    ap.add_argument("--stock-every", type=int, default=8, help="reference on every Nth one")
    ap.add_argument(
        "--noisy-every",
        type=int,
        default=1,
        help="noise and the timed confidence pass on every Nth",
    )
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--voices", default=",".join(VOICES), help="comma-separated voice names")
    ap.add_argument(
        "--noisy-voices",
        default="espeak 140wpm p35,piper joe",
        help="voices also measured under noise (the others clean only; 'all' for every one)",
    )
    ap.add_argument("--latency", type=int, default=20, help="short replies to time")
    ap.add_argument(
        "--table-voices",
        default="espeak,piper",
        help="voices the simulated user speaks Table II in (espeak: the product voice)",
    )
    ap.add_argument("--plot", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument(
        "--errors",
        action="store_true",
        help="print each clean utterance heard wrong and each episode failed through the voice",
    )
    args = ap.parse_args()
    voices = [v.strip() for v in args.voices.split(",") if v.strip()]
    episodes, _bad = read_episodes(EPISODES / "en.jsonl")
    utts = utterances(episodes, args.utterances)
    texts = [u.text for u in utts]
    noisy = set(voices if args.noisy_voices == "all" else args.noisy_voices.split(","))
    tasks = [
        (
            i,
            u,
            v,
            [t for t in texts if t != u.text],
            i % args.stock_every == 0,
            v in noisy and i % args.noisy_every == 0,
            i % args.noisy_every == 0,
        )
        for v in voices
        for i, u in enumerate(utts)
    ]
    eps = episodes[:: args.episode_every]
    table_voices = {
        name: v
        for name, v in REPLY_VOICES.items()
        if any(name.startswith(t.strip()) for t in args.table_voices.split(",") if t.strip())
    }
    t_start = time.perf_counter()
    with Pool(args.jobs, initializer=_init) as pool:
        heard: list[Heard] = []
        for chunk in tqdm(pool.imap_unordered(_one, tasks), total=len(tasks), desc="utterances",
                          file=sys.stderr):  # fmt: skip
            heard.extend(chunk)
        typed = list(tqdm(pool.imap(_episode, [(e, None) for e in eps]), total=len(eps),
                          desc="Table II typed", file=sys.stderr))  # fmt: skip
        voiced: dict[str, list[Played]] = {}
        for tv, v in table_voices.items():
            voiced[tv] = list(tqdm(pool.imap(_episode, [(e, v) for e in eps]), total=len(eps),
                                   desc=f"Table II by voice, {tv}", file=sys.stderr))  # fmt: skip
    _init()
    # replies with digits (coordinates) are left out: espeak reads them, the words do not show
    replies = sorted({t["text"] for r, *_ in typed for t in r.transcript} - {""})
    replies = [t for t in replies if not any(ch.isdigit() for ch in t)]
    rt_texts = replies[:: max(1, len(replies) // args.round_trip)]
    round_trips = {name: _round_trip(rt_texts, v) for name, v in REPLY_VOICES.items()}
    calibration = _calibration(heard, utts[0].scene)
    lat = _latency(utts, args.latency)

    print(f"speech bench: {len(utts)} utterances from {EPISODES / 'en.jsonl'}, "
          f"{len(voices)} voices x {len(NOISES)} conditions, {len(eps)} episodes "
          f"({time.perf_counter() - t_start:.0f} s)")  # fmt: skip
    conds = [("clean" if s is None else f"{k} {s:g} dB") for k, s in NOISES]
    print(f"\n{'voice':20s} " + " ".join(f"{c:>15s}" for c in conds))
    print(f"{'':20s} " + " ".join(f"{'WER  sent.acc':>15s}" for _ in conds))
    table: dict[str, dict[str, tuple[float, float]]] = {}
    for v in voices:
        cells = []
        for c in conds:
            rows = [h for h in heard if h.voice == v and h.noise == c]
            w, a = _table(rows, lambda h: h.hyp)
            table.setdefault(v, {})[c] = (w, a)
            cells.append(f"{100 * w:5.1f}% {100 * a:6.1f}%" if rows else "-")
        print(f"{v:20s} " + " ".join(f"{x:>15s}" for x in cells))
    all_clean = [h for h in heard if h.noise == "clean"]
    for v in voices:
        rows = [h for h in all_clean if h.voice == v]
        w0, a0 = _table(rows, lambda h: h.top)
        w1, a1 = _table(rows, lambda h: h.hyp)
        print(f"  {v}, clean: the decoder's first hypothesis WER {100 * w0:.1f}% sentence "
              f"accuracy {100 * a0:.1f}%; the N-best read against the scene {100 * w1:.1f}% / "
              f"{100 * a1:.1f}%")  # fmt: skip
    w, a = _table(all_clean, lambda h: h.hyp)
    w10 = _table([h for h in heard if h.noise.endswith(" 10 dB")], lambda h: h.hyp)[0]
    print(f"\nall voices, clean: WER {100 * w:.1f}% (target <= 3%), sentence accuracy "
          f"{100 * a:.1f}% (target >= 97%; paper 93%); at 10 dB: WER {100 * w10:.1f}% "
          "(target <= 10%)")  # fmt: skip
    with_stock = [h for h in all_clean if h.stock is not None]
    ws, as_ = _table(with_stock, lambda h: h.stock)
    wd, ad = _table(with_stock, lambda h: h.hyp)
    print(f"reference (stock general LM) on the same {len(with_stock)} clean cases: WER "
          f"{100 * ws:.1f}%, sentence accuracy {100 * as_:.1f}%; domain model WER {100 * wd:.1f}%, "
          f"sentence accuracy {100 * ad:.1f}%: "
          f"= x{ws / max(wd, 1e-9):.1f} fewer errors")  # fmt: skip
    rtfs = [h.rtf for h in heard if h.timed]
    cpus = sorted(h.cpu_rtf for h in heard if h.timed)
    print(f"real-time factor (clean, decode incl. the confidence): wall median "
          f"{statistics.median(rtfs):.3f}, p90 {sorted(rtfs)[int(0.9 * len(rtfs))]:.3f}; CPU time "
          f"median {statistics.median(cpus):.3f}, p90 {cpus[int(0.9 * len(cpus))]:.3f} "
          "(target <= 0.1)")  # fmt: skip

    tr_typed = rates([r for r, *_ in typed])
    tr_voice = {name: rates([r for r, *_ in res]) for name, res in voiced.items()}
    print("\nTable II (proposed), correct rate per dataset:")
    print(f"{'':24s} " + " ".join(f"{d:>7s}" for d in sorted(tr_typed)) + "    all")
    t2_rows: list[tuple[str, dict[str, float], list[Played]]] = [("typed", tr_typed, typed)]
    t2_rows += [(f"by voice, {n.split(' (')[0]}", tr_voice[n], voiced[n]) for n in voiced]
    for label, rr, t2 in t2_rows:
        overall = sum(r.correct for r, *_ in t2) / len(t2)
        print(f"{label:24s} " + " ".join(f"{100 * rr[d]:6.1f}%" for d in sorted(rr))
              + f" {100 * overall:6.1f}%")  # fmt: skip
    for tv, t2 in voiced.items():
        print(f"({tv}: {sum(n for _, n, _ in t2)} turns heard with low confidence and asked "
              "again; espeak then speaks 20 wpm slower each time)")  # fmt: skip
    for name, (rt_ok, rt_n, rt_wrong) in round_trips.items():
        print(f"\nsynthesis round trip, {name}: {rt_ok}/{rt_n} = {100 * rt_ok / max(rt_n, 1):.1f}%"
              " of the robot's replies recognised back exactly (target >= 99%; paper 99%)")  # fmt: skip
        for ref, got in rt_wrong[:5]:
            print(f"  said {ref!r} heard {got!r}")
    print(f"\nunderstood (confidence >= {CONFIDENCE_MIN} and fit >= {FIT_MIN}): share, and for "
          f"the same audio the path posterior of sessions 7-9 at its threshold "
          f"{PATH_POSTERIOR_MIN}")  # fmt: skip
    for kind, judged in calibration.items():
        cs = [c for _, c, _ in judged]
        above = sum(ok for ok, _, _ in judged) / max(len(judged), 1)
        old = sum(p >= PATH_POSTERIOR_MIN for _, _, p in judged) / max(len(judged), 1)
        q = np.percentile(cs, [10, 50, 90]) if cs else [float("nan")] * 3
        print(f"  {kind:42s} n={len(cs):3d}  {100 * above:5.1f}%   confidence p10/p50/p90 "
              f"{q[0]:.2g}/{q[1]:.2g}/{q[2]:.2g}   path posterior {100 * old:5.1f}%")  # fmt: skip
    if lat:
        parts = {
            k: statistics.median(d[k] for d in lat) for k in ("pause", "asr", "dialogue", "tts")
        }
        after = parts["asr"] + parts["dialogue"] + parts["tts"]
        print(f"\nlatency, end of speech -> first reply sample (median of {len(lat)} short turns): "
              f"pause {1000 * parts['pause']:.0f} ms + recognition {1000 * parts['asr']:.0f} ms + "
              f"dialogue {1000 * parts['dialogue']:.0f} ms + first phrase {1000 * parts['tts']:.0f}"
              f" ms = {1000 * (parts['pause'] + after):.0f} ms (target <= 300 ms)")  # fmt: skip
    if args.errors:
        _print_errors(all_clean, voiced)
    if args.json:
        rts = {k: v[:2] for k, v in round_trips.items()}
        args.json.write_text(json.dumps({"table": table, "typed": tr_typed, "voice": tr_voice,
                                         "round_trip": rts, "latency": lat}, indent=1))  # fmt: skip
    if args.plot:
        _plot(table, voices, conds, args.plot)
    return 0


def _print_errors(clean: list[Heard], voiced: dict[str, list[Played]]) -> None:
    """The clean utterances heard wrong (what was said, what the dialogue got, the decoder's
    first hypothesis) and, per voice, the episodes Table II failed through the voice."""
    print("\nclean utterances heard wrong (said / heard / the decoder's first hypothesis):")
    for h in sorted(clean, key=lambda h: (h.voice, h.ref)):
        if h.hyp != h.ref:
            top = "" if h.top == h.hyp else f"  (first: {' '.join(h.top)})"
            print(f"  {h.voice:18s} {' '.join(h.ref)!r} -> {' '.join(h.hyp)!r}{top}")
    for tv, t2 in voiced.items():
        failed = [p for p in t2 if not p[0].correct]
        print(f"\nTable II failed by voice, {tv}: {len(failed)} of {len(t2)}")
        for r, n, said in failed:
            print(f"  {r.episode.id} ({n} asked again): {r.reason}")
            replies = [str(t.get("text", "")) for t in r.transcript]
            for i, (text, got) in enumerate(said):  # replies[0] is the greeting
                print(f"    user {text!r} heard {got!r}")
                print(f"      robot {replies[i + 1] if i + 1 < len(replies) else ''!r}")


def _plot(table: dict[str, dict[str, tuple[float, float]]], voices: list[str], conds: list[str],
          path: Path) -> None:  # fmt: skip
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 4.5))
    width = 0.8 / len(voices)
    for k, v in enumerate(voices):
        ys = [100 * table[v][c][1] if table[v][c][1] == table[v][c][1] else 0 for c in conds]
        ax.bar(np.arange(len(conds)) + k * width, ys, width, label=v)
    ax.axhline(97, color="k", linestyle="--", linewidth=0.8, label="target 97%")
    ax.set_xticks(np.arange(len(conds)) + 0.4 - width / 2, conds)
    ax.set_ylabel("sentence accuracy (%)")
    ax.set_title("Domain recogniser on utterances of the evaluation episodes")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    sys.exit(main())
