"""Speech recognition with PocketSphinx and a domain language model rebuilt per scene.

The domain model (what the robot understands, :mod:`sortbot.speech.corpus`) is mixed with a
background word loop (:mod:`sortbot.speech.background`); every word gets a pronunciation
(:mod:`sortbot.speech.pronounce`). The confidence is the geometric mean of the best path's
words' posteriors in the search's own word lattice (:mod:`sortbot.speech.confidence`). The
search runs while the user speaks (:class:`Live`).
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sortbot.scene.model import SemanticMap
from sortbot.speech.audio import RATE, Audio, silence, speech_level, with_floor
from sortbot.speech.background import background_unigrams, stock_model_dir
from sortbot.speech.classlm import ClassCorpus, Counts, added, token_mass
from sortbot.speech.confidence import (
    Segment,
    overlong,
    read_htk,
    utterance_confidence,
    word_posteriors,
)
from sortbot.speech.corpus import CorpusBuilder, contract
from sortbot.speech.denoise import Wiener, background, speech_span
from sortbot.speech.errors import SpeechError, missing_extra
from sortbot.speech.languages import Tokens, speech_language
from sortbot.speech.ngram import NgramModel, estimate, fit, to_arpa
from sortbot.speech.pronounce import complete_dictionary, read_dictionary

BACKGROUND_WEIGHT = 0.05  # share of the unigram mass for the general word loop
CUTOFF = 0.2  # bigrams and trigrams counted less are left to the back-off (ngram.estimate)
ALTERNATIVES = 4
#: Silence put before every utterance: the acoustic model expects silence before speech, and a
#: WAV trimmed at its first sound lost its first phone ("put two apples" heard "what two
#: apples"; on 50 Piper utterances the WER went 10.1% -> 7.6% with it, espeak unchanged).
LEAD_IN = 0.2
#: The noise floor put under every utterance, this many dB below its speech level
#: (:func:`~sortbot.speech.audio.with_floor`). Audio without one (synthetic speech, digitally
#: gated or cleaned recordings) has filterbank channels near log(0), far from the recordings
#: the acoustic model was trained on; PocketSphinx's dither (one bit) is too small to fill
#: them. On 60+60 episode utterances (session 7, WER / sentence accuracy, no floor -> 60, 50,
#: 40, 30 dB): espeak 33.2/30.0 -> 27.7/48.3, 18.2/58.3, 13.9/63.3, 10.2/66.7 %; Piper
#: 8.0/80.0 -> 6.9/81.7, 6.6/83.3, 8.4/80.0, 9.1/75.0 %. 40 dB is the floor of a quiet room's
#: recording, so a real recording (which has one already) is changed by < 1 dB; 30 dB, the
#: best for espeak, starts to cost Piper.
FLOOR_DB = 40.0
#: The speech level assumed for the floor of a streamed utterance before one has been heard
#: (-26 dBFS, a typical recording level); then the level of the last utterance heard.
DEFAULT_LEVEL = 0.05
#: The flat second pass (PocketSphinx's ``fwdflat``) after the tree search: off (session 7).
#: It was ~60 ms of CPU after the end of speech and a fifth of the search's CPU, for the same
#: accuracy (60+60 utterances: espeak 66.7 % sentences either way, Piper 76.7 -> 81.7 %); its
#: denser lattice separated out-of-domain speech better by the posterior alone, which the
#: general words' factor below makes up for.
FWDFLAT = False
#: The confidence is multiplied by this for every word of the general loop heard (a word
#: outside the task's vocabulary): the garbage path winning a stretch of the audio is evidence
#: against a command, as in keyword spotting. One such word in a clearly heard request still
#: passes; speech the general words pervade does not (see docs/speech.md, session 7).
GENERAL_WORD_FACTOR = 0.1
#: Audio that is there whole is filtered first (:func:`~sortbot.speech.denoise.denoise`, a
#: Wiener filter with the utterance's own noise estimate): espeak at 10 dB white noise, 60
#: episode utterances, WER 41.5 -> 29.1 %, 20 dB 15.3 -> 14.2 % (session 8). A streamed
#: utterance (the microphone) is filtered as it comes with the background of the last
#: utterance heard (its own would need the frames still to come).
DENOISE = True
#: Gaussians of each mixture scored per frame (PocketSphinx's ``-topn``; 4 by default): 8
#: helped both voices at no measurable CPU cost (docs/speech.md, session 9). The stock-model
#: reference of the bench uses the same acoustic settings.
TOPN = 8
#: The acoustic scale of the lattice's posteriors (PocketSphinx's ``-ascale``, the inverse
#: weight of the acoustic score against the language model's probability; PocketSphinx's
#: default). 9.5 (the weight of the best-path search) and 4 were measured for the words'
#: posteriors (session 10, 100 episode utterances x 2 voices, 96 general sentences, 60 noise
#: bursts) and let as many or more noise bursts through at the same refusals.
ASCALE = 20.0
#: Audio that is there whole and has a background is decoded over the span of the speaker's
#: voice only (:func:`~sortbot.speech.denoise.speech_span`): babble before and after a command
#: was heard as words.
SPAN = True
EXTRA_CONFIG: dict[str, Any] = {}


@dataclass(frozen=True)
class AsrModel:
    """An acoustic model folder, its pronunciation dictionary and its stock language model."""

    lang: str
    hmm: Path
    dictionary: Path
    stock_lm: Path | None
    generate_pronunciations: bool  # espeak-ng phones fit this phone set (CMU, English)

    @classmethod
    def english(cls) -> AsrModel:
        """The en-us model the PocketSphinx wheel ships."""
        return cls.shipped("en", "en-us")

    @classmethod
    def shipped(cls, lang: str, name: str) -> AsrModel:
        """A model the PocketSphinx wheel ships (folder ``name``: acoustic model, CMU-style
        dictionary, stock language model); espeak-ng phones are mapped to its phone set."""
        root = stock_model_dir().parent / name
        return cls(lang, root / name, root / f"cmudict-{name}.dict", root / f"{name}.lm.bin", True)

    @classmethod
    def from_folder(cls, lang: str, folder: Path) -> AsrModel:
        """A PocketSphinx model folder (e.g. zh-cn): a subfolder with ``mdef``, a ``.dic``."""
        if not folder.is_dir():
            raise SpeechError("no_model", f"{folder}: no such recogniser model folder")
        hmm = next((p.parent for p in sorted(folder.rglob("mdef"))), None)
        dicts = sorted([*folder.rglob("*.dic"), *folder.rglob("*.dict")])
        lms = sorted([*folder.rglob("*.lm.bin"), *folder.rglob("*.lm"), *folder.rglob("*.arpa")])
        if hmm is None or not dicts:
            has_vosk = (folder / "am").is_dir() or (folder / "graph").is_dir()
            what = "a Vosk model, which this build does not read" if has_vosk else "not one"
            raise SpeechError(
                "no_model",
                f"{folder}: is {what}; give a PocketSphinx model folder "
                "(an acoustic model with 'mdef' and a .dic pronunciation dictionary)",
            )
        return cls(lang, hmm, dicts[0], lms[0] if lms else None, False)


def default_model(lang: str, folder: Path | None) -> AsrModel:
    """``--asr-model DIR`` if given; else the wheel's model for English; else a clear line."""
    if folder is not None:
        return AsrModel.from_folder(lang, folder)
    shipped = speech_language(lang).stock_model
    if shipped is not None:
        return AsrModel.shipped(lang, shipped)
    raise SpeechError(
        "no_model",
        f"no offline recogniser for {lang!r} installs from a package registry; "
        "give a PocketSphinx model folder with --asr-model DIR (see docs/speech.md)",
    )


@dataclass(frozen=True)
class Recognition:
    """What the recogniser heard in one utterance."""

    text: str
    words: Tokens
    confidence: float  # the words' posteriors in the lattice, geometric mean (general x0.1), 0..1
    alternatives: tuple[str, ...]  # the next best distinct hypotheses
    out_of_domain: tuple[str, ...]  # words heard that the domain model does not contain
    audio_seconds: float
    decode_seconds: float
    cpu_seconds: float = 0.0  # the process's CPU time for it (wall time suffers from load)
    wait_seconds: float = 0.0  # of decode_seconds, those after the end of speech (finish)
    posteriors: tuple[float, ...] = ()  # each word's posterior in the lattice (the confidence's)
    #: the best path's own posterior (word sequence and boundaries), x0.1 per general word: the
    #: confidence of sessions 7-9, which falls with the utterance's length; kept for comparison
    path_posterior: float = 0.0
    #: words heard over longer than their phones allow (:func:`~sortbot.speech.confidence.
    #: overlong`): a stretch of noise with a word put on it, never acted on
    overlong: tuple[str, ...] = ()

    @property
    def rtf(self) -> float:
        return self.decode_seconds / self.audio_seconds if self.audio_seconds else 0.0

    @property
    def cpu_rtf(self) -> float:
        return self.cpu_seconds / self.audio_seconds if self.audio_seconds else 0.0


BLOCK_SECONDS = 0.1  # audio handed to the search at a time when a whole utterance is given


class Decoder:
    """A PocketSphinx word search, and the confidence from its own word lattice.

    The confidence is the geometric mean over the best path's words of each word's posterior
    in the lattice (forward-backward over it, ``bestpath``; the links carrying the same word
    at the same time summed, :mod:`sortbot.speech.confidence`): a word the audio supports
    clearly better than its rivals scores near 1, one that many others fit as well (a wrong
    guess, out-of-domain speech) spreads its posterior over them. Until session 10 it was the
    posterior of the whole best path, which fell with every word (a right twelve-word request
    scored 3e-05). The path posterior replaced
    (session 7) a second search, a free phone loop as the filler model, which cost a third of
    the CPU and separated no better (see ``docs/speech.md``). The search runs while the audio
    comes in (:meth:`start`, :class:`Live`), so at the end of speech only its last pass and
    the lattice are left.
    """

    def __init__(
        self,
        model: AsrModel,
        lm: Path | None,
        dictionary: Path,
        cmn: str | None = None,
        level: float = DEFAULT_LEVEL,
        noise: np.ndarray | None = None,
    ) -> None:
        try:
            import pocketsphinx as ps
        except ImportError as err:
            raise missing_extra(err.name or "pocketsphinx") from None
        args: dict[str, Any] = {
            "hmm": str(model.hmm),
            "dict": str(dictionary),
            "lm": str(lm) if lm else None,
            "bestpath": True,  # the lattice search, whose forward-backward gives the posterior
            "dither": True,  # synthetic or gated audio has exact zeros, log(0) in the features
            "seed": 1,  # the dither's noise is the same every run: a WAV is heard the same way
            "fwdflat": FWDFLAT,
            # espeak WER 12.0 -> 10.5 %, Piper 5.1 -> 4.7 % (60+60 utterances, session 9)
            "topn": TOPN,
            "ascale": ASCALE,
            "logfn": "/dev/null",
            "samprate": RATE,
            **EXTRA_CONFIG,
        }
        try:
            self._ps = ps.Decoder(**args)
            self._words = self._ps.current_search()
        except (RuntimeError, ValueError, KeyError) as err:
            raise SpeechError(
                "no_model", f"{model.hmm}: PocketSphinx cannot load it ({err})"
            ) from None
        self.joiner = speech_language(model.lang).joiner
        self._live: Live | None = None
        #: The live cepstral mean starts from the model's generic estimate, which is far from a
        #: given voice and channel: the first utterance was heard badly ("put the small green
        #: apples" as "robot the small green apples"). Until the estimate has seen one
        #: utterance, an utterance is decoded again at its end with the estimate it left; a
        #: recogniser rebuilt for a new scene takes over the old one's (``cmn``).
        self.warm = cmn is not None
        self.level = level  # the speech level of the last utterance heard (the floor's)
        self._noise = noise
        self._heard: np.ndarray | None = None  # the last utterance, its background not yet taken
        self._tmp = tempfile.TemporaryDirectory(prefix="sortbot-lattice-")  # the lattice file
        if cmn is not None:
            self._ps.set_cmn(cmn)

    @property
    def noise(self) -> np.ndarray | None:
        """The background's spectrum in the last utterance heard (None: none to remove), the
        noise estimate of the next streamed utterance's filter. Taken when it is needed (as
        the next utterance starts), not at the end of speech, where the reply waits."""
        if self._heard is not None:
            self._noise, self._heard = background(self._heard), None
        return self._noise

    def heard(self, samples: np.ndarray) -> None:
        """The last utterance heard (without the lead-in): its background is the room's."""
        self._heard = samples

    def cmn(self) -> str:
        """The cepstral mean estimate, for a decoder that follows this one (with :attr:`level`)."""
        return str(self._ps.get_cmn())

    def add_lm(self, name: str, lm: Path) -> None:
        """Another language model over the same dictionary, decoded with ``search=name``."""
        try:
            self._ps.add_lm_file(name, str(lm))
        except (RuntimeError, ValueError, KeyError) as err:
            raise SpeechError("recognition", f"{lm}: PocketSphinx cannot load it ({err})") from None

    def start(
        self,
        vocabulary: frozenset[str] | None,
        confidence: bool = True,
        search: str | None = None,
        whole: bool = False,
    ) -> Live:
        """Begin an utterance (an unfinished one before it is dropped); ``confidence=False``
        skips the posterior (confidence 0), for measurements of the words alone; ``search``
        names a model given to :meth:`add_lm` (default: the decoder's own); ``whole``: the
        audio is searched at :meth:`Live.finish`, in one piece (see :class:`Live`)."""
        if self._live is not None:
            self._live.drop()
        self._ps.activate_search(search or self._words)
        self._live = Live(self, vocabulary, confidence, whole)
        return self._live

    def decode(
        self,
        audio: Audio,
        vocabulary: frozenset[str] | None,
        confidence: bool = True,
        search: str | None = None,
    ) -> Recognition:
        """Recognise an utterance that is there whole (a WAV turn), with its own cepstral mean."""
        live = self.start(vocabulary, confidence, search, whole=True)
        step = int(BLOCK_SECONDS * audio.rate)
        for i in range(0, len(audio.samples), step):
            live.feed(Audio(audio.samples[i : i + step], audio.rate))
        return live.finish()

    def word_posteriors(self) -> tuple[float, ...]:
        """The frame-based posterior of each word of the last utterance's best path in the
        search's lattice (:mod:`sortbot.speech.confidence`); after ``get_prob``, which runs
        the lattice's forward-backward."""
        best = [
            Segment(s.word.split("(")[0], s.start_frame, s.end_frame)
            for s in self._ps.seg()
            if not s.word.startswith(("<", "["))
        ]
        if not best:
            return ()
        path = Path(self._tmp.name) / "lattice.slf"
        self._ps.get_lattice().write_htk(str(path))
        spans = read_htk(path.read_text(encoding="utf-8"), {s.word for s in best})
        return word_posteriors(spans, best)

    def overlong(self) -> tuple[str, ...]:
        """The words of the last utterance's best path that last longer than their phones
        allow (:func:`~sortbot.speech.confidence.overlong`)."""
        segs = [s for s in self._ps.seg() if not s.word.startswith(("<", "["))]
        best = [Segment(s.word.split("(")[0], s.start_frame, s.end_frame) for s in segs]
        phones = [len((self._ps.lookup_word(s.word) or "x").split()) for s in segs]
        return overlong(best, phones)

    def _hypothesis(self) -> tuple[Any, Tokens, list[str]]:
        hyp = self._ps.hyp()
        if hyp is None:
            return None, (), []
        words = tuple(
            s.word.split("(")[0] for s in self._ps.seg() if not s.word.startswith(("<", "["))
        )
        alts: list[str] = []
        for n in self._ps.nbest():
            if n is None:
                break
            alt = self.joiner.join(w for w in n.hypstr.split() if not w.startswith("<"))
            if alt and alt != self.joiner.join(words) and alt not in alts:
                alts.append(alt)
            if len(alts) >= ALTERNATIVES:
                break
        return hyp, words, alts


class Live:
    """One utterance decoded while it is spoken: :meth:`feed` the audio as it comes (the
    search advances), :meth:`finish` at the end of speech: only the search's last pass, the
    best path and the confidence are left then. Made by :meth:`Decoder.start`.

    The cepstral mean is then a running estimate carried from the utterances before (the
    model's batch mean needs the whole utterance). That costs accuracy where conditions
    change from one utterance to the next: on the bench, which alternates clean audio and
    5 dB noise, espeak's clean WER went 28 % -> 39 % and 10 dB WER 42 % -> 76 %. So audio
    that is there whole (``whole``: a WAV turn, the console's recorded turn) is searched in one
    piece at :meth:`finish`, with its own mean, as before; the microphone streams.
    """

    def __init__(
        self,
        decoder: Decoder,
        vocabulary: frozenset[str] | None,
        confidence: bool,
        whole: bool = False,
    ):
        self._d = decoder
        self._whole = whole
        self._vocabulary = vocabulary
        self.samples = 0  # samples fed (at their own rate), the lead-in not counted
        self.seconds = 0.0
        self._wall = self._cpu = 0.0
        self._pcm: list[bytes] = []  # kept while the cepstral mean is not yet warm
        self._raw: list[np.ndarray] = []  # the utterance as fed, for its speech level
        self._rng = np.random.default_rng(1)  # the floor's noise: a WAV is heard the same way
        self._open = True
        self._confidence = confidence
        self._cmn_before = decoder._ps.get_cmn()
        #: a streamed utterance is filtered with the background of the last one heard
        noise = decoder.noise if DENOISE and not whole else None
        self._filter = Wiener(noise) if noise is not None else None
        decoder._ps.start_utt()
        self._push(silence(LEAD_IN))

    def _push(self, audio: Audio) -> None:
        t0, c0 = time.perf_counter(), time.process_time()
        x = audio.at(RATE).samples
        self._raw.append(x)
        if self._whole:
            return
        self._decode(self._filter.feed(x) if self._filter is not None else x)
        self._wall += time.perf_counter() - t0
        self._cpu += time.process_time() - c0

    def _decode(self, x: np.ndarray) -> None:
        """Streamed samples to the search, with the noise floor."""
        pcm = Audio(with_floor(x, self._d.level, self._rng, FLOOR_DB)).pcm16()
        if not self._d.warm:
            self._pcm.append(pcm)
        self._d._ps.process_raw(pcm, False, False)

    def feed(self, audio: Audio) -> None:
        """The next piece of the utterance (any rate)."""
        if not self._open:
            raise SpeechError("recognition", "this utterance is finished")
        self.samples += len(audio.samples)
        self.seconds += audio.seconds
        self._push(audio)

    def drop(self) -> None:
        """Abandon the utterance (speech that turned out to be a click)."""
        if self._open:
            self._d._ps.end_utt()
            self._open = False

    def finish(self) -> Recognition:
        """End the utterance: the words, the alternatives, the confidence."""
        if not self._open:
            raise SpeechError("recognition", "this utterance is finished")
        t0, c0 = time.perf_counter(), time.process_time()
        d = self._d
        raw = np.concatenate(self._raw) if self._raw else np.zeros(0, np.float32)
        lead = len(self._raw[0]) if self._raw else 0
        spoken = raw[lead:]  # the lead-in's silence is no part of the background
        noise = background(spoken) if DENOISE and self._whole else None
        if noise is not None:
            f = Wiener(noise)
            clean = np.concatenate([f.feed(spoken), f.flush()])
            start, end = speech_span(spoken) if SPAN else (0, len(clean))
            raw = np.concatenate([raw[:lead], clean[start:end]])
        level = speech_level(raw)
        if self._whole:  # searched now, in one piece, with the utterance's own mean and level
            pcm = Audio(with_floor(raw, level, self._rng, FLOOR_DB)).pcm16()
            d._ps.process_raw(pcm, False, True)
        elif self._filter is not None:  # what the filter still holds
            self._decode(self._filter.flush())
        self.drop()
        warming = not d.warm and not self._whole
        if warming:  # decoded again with the estimate this utterance left
            pcm = b"".join(self._pcm)
            d._ps.start_utt()
            d._ps.process_raw(pcm, False, False)
            d._ps.end_utt()
        hyp, words, alts = d._hypothesis()
        stretched = d.overlong() if words else ()
        voc = self._vocabulary
        ood = tuple(w for w in words if voc is not None and w not in voc)
        if not words or len(ood) == len(words):
            # nothing of the task heard (a noise burst is heard as a general word or two, "if"):
            # its spectrum must not become the channel's estimate for the next turn
            d._ps.set_cmn(self._cmn_before)
        else:
            d.warm = True
            d.level = level
            d.heard(spoken)
        conf, path = 0.0, 0.0
        posteriors: tuple[float, ...] = ()
        if self._confidence and words and hyp is not None:
            # the lattice's forward-backward: the posteriors of its links and of the best path
            path = max(0.0, min(1.0, d._ps.get_prob())) * GENERAL_WORD_FACTOR ** len(ood)
            posteriors = d.word_posteriors()
            general = [voc is not None and w not in voc for w in words]
            conf = utterance_confidence(posteriors, general, GENERAL_WORD_FACTOR)
        if d._live is self:
            d._live = None
        wait = time.perf_counter() - t0
        return Recognition(
            d.joiner.join(words),
            words,
            conf,
            tuple(alts),
            ood,
            self.seconds,
            self._wall + wait,
            self._cpu + time.process_time() - c0,
            wait,
            posteriors,
            path,
            stretched,
        )


def answer_repeats(general: float, answers: float, share: float) -> float:
    """How many times the answer patterns' counts go into the corpus's so that they hold
    ``share`` of its tokens (``general`` and ``answers`` tokens; at least once).

    >>> answer_repeats(120, 8, 0.5)
    15.0
    """
    if answers <= 0 or not 0 < share < 1:
        return 1.0
    return max(1.0, share / (1 - share) * general / answers)


class CorpusRecognizer:
    """PocketSphinx with a trigram model of a corpus (mixed with the background word loop)."""

    def __init__(self, model: AsrModel) -> None:
        self.model = model
        self._tmp = tempfile.TemporaryDirectory(prefix="sortbot-asr-")
        self._known = read_dictionary(model.dictionary)
        english = model.generate_pronunciations
        self._background = background_unigrams(self._known) if english else {}
        self._decoder: Decoder | None = None
        self.lm = NgramModel({}, {})
        self.vocabulary: frozenset[str] = frozenset()
        self.generated: Mapping[str, tuple[str, ...]] = {}
        self._counts: Counts = ClassCorpus().counts()
        self._words: Tokens = ()
        self._searches: dict[str, NgramModel] = {}

    def _train(self, counts: Counts, words: Iterable[str]) -> NgramModel:
        bg = {w: p for w, p in self._background.items() if w in self._known}
        return estimate(counts, bg, BACKGROUND_WEIGHT if bg else 0.0, words, CUTOFF)

    def compile(self, corpus: ClassCorpus | Sequence[Tokens], words: Iterable[str] = ()) -> None:
        """Build the language model and dictionary of ``corpus`` (patterns of classes, or
        plain sentences) and load them; ``words`` are in the vocabulary (and the dictionary)
        without being sentences."""
        words = tuple(words)
        if not isinstance(corpus, ClassCorpus):
            corpus = ClassCorpus.of(tuple(t) for t in corpus)
        counts = corpus.counts()
        lm = self._train(counts, words)
        prons, generated = complete_dictionary(
            lm.vocabulary, self._known, self.model.generate_pronunciations
        )
        root = Path(self._tmp.name)
        (root / "domain.arpa").write_text(to_arpa(lm), encoding="utf-8")
        lines = [
            f"{w}{'' if i == 0 else f'({i + 1})'} {p}"
            for w in sorted(prons)
            for i, p in enumerate(prons[w])
        ]
        (root / "domain.dict").write_text("\n".join(lines) + "\n", encoding="utf-8")
        old = self._decoder
        cmn = old.cmn() if old is not None and old.warm else None
        level = old.level if old is not None else DEFAULT_LEVEL
        noise = old.noise if old is not None else None
        self._decoder = Decoder(
            self.model, root / "domain.arpa", root / "domain.dict", cmn, level, noise
        )
        self.lm = lm
        self.vocabulary = corpus.vocabulary | frozenset(words)
        self.generated = {w: prons[w] for w in generated}
        self._counts, self._words, self._searches = counts, words, {}

    def add_expectation(self, name: str, answers: ClassCorpus, share: float) -> None:
        """A second model for when ``answers`` are expected: the corpus with the answers
        weighted to ``share`` of its counts (words outside the dictionary were given to
        :meth:`compile` as ``words``)."""
        if self._decoder is None:
            raise SpeechError("recognition", "the recogniser has no language model yet")
        extra = answers.counts()
        reps = answer_repeats(token_mass(self._counts), token_mass(extra), share)
        lm = self._train(added(self._counts, extra, reps), self._words)
        path = Path(self._tmp.name) / f"expect-{len(self._searches)}.arpa"
        path.write_text(to_arpa(lm), encoding="utf-8")
        self._decoder.add_lm(name, path)
        self._searches[name] = lm

    def model_for(self, name: str | None) -> NgramModel:
        """The language model a search uses (the general one for None or an unknown name)."""
        return self._searches.get(name, self.lm) if name else self.lm

    def _search(self, search: str | None) -> tuple[Decoder, str | None]:
        if self._decoder is None:
            raise SpeechError("recognition", "the recogniser has no language model yet")
        return self._decoder, search if search in self._searches else None

    def recognize(
        self, audio: Audio, confidence: bool = True, search: str | None = None
    ) -> Recognition:
        decoder, name = self._search(search)
        return decoder.decode(audio, self.vocabulary, confidence, name)

    def start(self, confidence: bool = True, search: str | None = None) -> Live:
        """An utterance to decode while it is spoken (:class:`Live`)."""
        decoder, name = self._search(search)
        return decoder.start(self.vocabulary, confidence, name)

    def close(self) -> None:
        self._tmp.cleanup()


class DomainRecognizer(CorpusRecognizer):
    """The domain model of the current scene; :meth:`update_scene` rebuilds it.

    ``recognize(audio, expect=slots)``: the robot has just asked for ``slots`` (an ``ask``
    reply's slots, or ``("confirm",)``): a model weighted to the answers of those slots is
    used (built on first use, per scene), the general one when nothing is expected.
    """

    def __init__(self, builder: CorpusBuilder, model: AsrModel, scene: SemanticMap) -> None:
        super().__init__(model)
        self.builder = builder
        self._scene_key: object = None
        self._expanded: dict[str, Tokens] = {}
        self._scene = scene
        #: the name slots' phrases as classes, for the fit (:meth:`CorpusBuilder.classes`)
        self.classes: dict[Tokens, tuple[Tokens, ...]] = {}
        self.update_scene(scene)

    def update_scene(self, scene: SemanticMap) -> None:
        """Rebuild the language model and dictionary for a new scene (after a look)."""
        key = tuple(sorted((o.name, o.color) for o in scene))
        if key != self._scene_key:
            answer_words = {
                w
                for slot in self.builder.answers
                for w in self.builder.answers_to(scene, (slot,)).vocabulary
            }
            words = (*self.builder.words(), *sorted(answer_words))
            corpus = self.builder.build(scene)
            rules = self.builder.contractions(corpus.phrases(), self._known.__contains__)
            self._expanded = {word: parts for parts, word in rules}
            # each phrase also as it is spoken contracted ("what is" and "what's")
            self.compile(corpus.rewritten(lambda t: contract(t, rules)), words)
            self._scene_key = key
            self._scene = scene
            self.classes = self.builder.classes(scene)

    def fit(self, words: Sequence[str], expect: Sequence[str] = ()) -> float:
        """How well ``words`` read as the task (:func:`~sortbot.speech.ngram.fit`) under the
        model a turn answering ``expect`` is heard with, the name slots scored as classes."""
        return fit(self.model_for(self.expectation(expect)), words, self.classes)

    def plain(self, words: Tokens) -> Tokens:
        """``words`` with one spelling for what sounds the same (``spoken_as``) and the
        corpus's contractions written out ("where's" -> "where is"), which the dialogue reads
        alike: how a hypothesis is compared with what was said (as a scoring GLM does)."""
        out = [p for w in self.builder.respell(words) for p in self._expanded.get(w, (w,))]
        return self.builder.respell(tuple(out))

    def expectation(self, expect: Sequence[str]) -> str | None:
        """The search for answers to ``expect`` (built now if new); None: the general one."""
        slots = tuple(sorted({s for s in expect if s in self.builder.answers}))
        if not slots:
            return None
        name = "expect:" + "+".join(slots)
        if name not in self._searches:
            answers = self.builder.answers_to(self._scene, slots)
            if not answers:
                return None
            self.add_expectation(name, answers, self.builder.answer_share)
        return name

    def recognize(
        self,
        audio: Audio,
        confidence: bool = True,
        search: str | None = None,
        expect: Sequence[str] = (),
    ) -> Recognition:
        return super().recognize(audio, confidence, search or self.expectation(expect))

    def start(
        self, confidence: bool = True, search: str | None = None, expect: Sequence[str] = ()
    ) -> Live:
        return super().start(confidence, search or self.expectation(expect))


class StockRecognizer:
    """The reference: PocketSphinx with the model's own general language model."""

    def __init__(self, model: AsrModel) -> None:
        self._decoder = Decoder(model, model.stock_lm, model.dictionary)

    def recognize(self, audio: Audio) -> Recognition:
        return self._decoder.decode(audio, None, confidence=False)
