"""Spoken turns for a conversation: user turns from WAV files or the microphone, replies
spoken on the speaker and/or written as WAV files. ``chat`` and ``run`` are thin users.
"""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from sortbot.dialogue.reply import Reply
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.model import SemanticMap
from sortbot.speech.audio import Audio, from_pcm16, read_wav, write_wav
from sortbot.speech.corpus import CorpusBuilder
from sortbot.speech.devices import Microphone, Speaker
from sortbot.speech.endpoint import Endpointing, Speech, TurnJoiner, events, pocketsphinx_vad
from sortbot.speech.errors import SpeechError
from sortbot.speech.ngram import EOS, Classes, NgramModel, fit, said_together
from sortbot.speech.recognizer import DomainRecognizer, Live, Recognition, default_model
from sortbot.speech.rescore import SceneReader
from sortbot.speech.synth import Synthesizer, TtsName, synthesizer

#: Below this the robot asks to hear it again, never acts on it. The confidence is the geometric
#: mean of the words' posteriors in the search's lattice, a word of the general loop counted at
#: a tenth (``recognizer.Decoder``, :mod:`sortbot.speech.confidence`): it does not fall with the
#: utterance's length. Chosen with ``bench/speech_confidence.py`` on a development split
#: (docs/speech.md, session 10): with :data:`FIT_MIN`, as few of the development list's
#: out-of-domain sentences pass as passed the path posterior of sessions 7-9 at its 0.001.
CONFIDENCE_MIN = 0.1
#: ... and below this the words do not read as a request of the task: the hypothesis's mean
#: log10 probability per word under the language model it was heard with
#: (:func:`~sortbot.speech.ngram.fit`). Speech outside the task bent into the task's words
#: ("tell me a joke about elephants" heard "do me onto cups at the front", every word sure in
#: the lattice) is word salad to the model (median -3.1 on 96 such sentences); the episodes'
#: utterances heard right score median -1.1, 95 % above -2.2.
FIT_MIN = -2.2
END_MIN = 0.02  # p(</s> | last words) below this: the speaker has not finished
#: The last word's posterior below this: where the segment ends is not heard clearly, so
#: whether the speaker finished is not known either and the fragment waits for the rest
#: ("grab the small green apples and put them in the", cut by a pause, was heard "... put
#: to lot", its last word at 0.003, and answered alone); the confidence's own floor.
END_WORD_MIN = CONFIDENCE_MIN
DEFAULT_TIMING = Endpointing()


def understood(
    rec: Recognition,
    lm: NgramModel,
    confidence_min: float = CONFIDENCE_MIN,
    classes: Classes | None = None,
) -> bool:
    """Whether a turn is heard well enough to act on: words, heard with confidence, none
    longer than its phones allow (a noise burst with a word put on it), that read
    as a sentence of the task under ``lm`` (the model it was heard with; ``classes``: the
    name slots' phrases scored as their class, :meth:`CorpusBuilder.classes`)."""
    if not rec.words or rec.confidence < confidence_min or rec.overlong:
        return False
    return fit(lm, rec.words, classes) >= FIT_MIN


@dataclass(frozen=True)
class Heard:
    """One user turn: the text for the dialogue (None: not understood, ask again)."""

    text: str | None
    source: str  # "keyboard", "microphone" or the WAV file
    recognition: Recognition | None = None
    parts: int = 1  # segments joined into this turn (a request split by a pause)
    speech_end: float | None = None  # perf_counter time the speech ended (microphone)


@dataclass(frozen=True)
class VoiceOptions:
    """What ``--voice``, ``--audio-in``, ``--audio-out``, ``--tts``, ``--asr-model`` ask for."""

    lang: str
    microphone: bool = False
    speaker: bool = False
    audio_in: Path | None = None
    audio_out: Path | None = None
    tts: TtsName = "espeak"
    asr_model: Path | None = None

    @property
    def listens(self) -> bool:
        return self.microphone or self.audio_in is not None

    @property
    def speaks(self) -> bool:
        return self.speaker or self.audio_out is not None


def input_files(path: Path) -> list[Path]:
    """``--audio-in``: a WAV file, or a folder's WAV files in name order."""
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix.lower() == ".wav" and p.is_file())
        if not files:
            raise SpeechError("bad_path", f"{path}: the folder holds no .wav files")
        return files
    if not path.exists():
        raise SpeechError("bad_path", f"{path}: no such WAV file or folder")
    return [path]


def check_output_dir(path: Path) -> Path:
    """``--audio-out``: a folder we can write in (made if its parent exists), checked first."""
    if path.exists() and not path.is_dir():
        raise SpeechError("bad_path", f"{path}: exists and is not a folder")
    try:
        path.mkdir(exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=path, prefix=".probe-")
        os.close(fd)
        os.unlink(probe)
    except OSError as err:
        raise SpeechError(
            "bad_path", f"{path}: cannot write replies there ({err.strerror})"
        ) from None
    return path


def expected_slots(reply: Reply) -> tuple[str, ...]:
    """What the user's next turn answers: the slots an ``ask``/``mismatch`` reply asked for,
    ``("confirm",)`` after a confirmation question, nothing after anything else."""
    if reply.act in ("ask", "mismatch"):
        return reply.slots
    if reply.act == "confirm":
        return ("confirm",)
    return ()


class Listener:
    """Audio to :class:`Heard`: the domain recogniser, the confidence rule, the end rule.

    :meth:`expect` tells it what the robot has just asked, so the next turns are heard with
    the model weighted to those answers."""

    def __init__(
        self,
        recognizer: DomainRecognizer,
        confidence_min: float = CONFIDENCE_MIN,
        reader: SceneReader | None = None,
    ):
        self.recognizer = recognizer
        self.confidence_min = confidence_min
        self.reader = reader  # picks among the N-best by what the dialogue reads in them
        self.expecting: tuple[str, ...] = ()
        self._live: Live | None = None

    def update_scene(self, scene: SemanticMap) -> None:
        self.recognizer.update_scene(scene)
        if self.reader is not None:
            self.reader.update_scene(scene)

    def _read(self, rec: Recognition) -> Recognition:
        if self.reader is None:
            return rec
        return self.reader.choose(rec, self.expecting, self.recognizer.vocabulary)

    def expect(self, reply: Reply) -> None:
        """The robot's last reply: its question decides the answers expected next."""
        self.expecting = expected_slots(reply)

    def recognize(self, audio: Audio) -> Recognition:
        return self._read(self.recognizer.recognize(audio, expect=self.expecting))

    def begin(self, before: Audio | None = None) -> None:
        """Speech has started: decode it as it comes (:meth:`feed`); ``before``, a held
        fragment and the gap, is heard first, so the joined turn needs no second decoding."""
        self._live = self.recognizer.start(expect=self.expecting)
        if before is not None:
            self._live.feed(before)

    def feed(self, audio: Audio) -> None:
        """More of the speech under way (after :meth:`begin`)."""
        if self._live is not None:
            self._live.feed(audio)

    def judge(self, audio: Audio) -> tuple[bool, Recognition]:
        """Recognise (finish the utterance decoded while it was spoken, if it was fed exactly
        this audio); and does the sentence read as finished (p(</s> | last two words), the
        last word heard clearly, the last words a sequence of the task: "... and put them in
        the", cut by a pause, was heard "... and put you could", words the task never says
        one after the other, and answered alone)?"""
        live, self._live = self._live, None
        if live is not None and live.samples == len(audio.samples):
            rec = self._read(live.finish())
        else:
            if live is not None:
                live.drop()
            rec = self.recognize(audio)
        lm = self.recognizer.model_for(self.recognizer.expectation(self.expecting))
        clear = not rec.posteriors or rec.posteriors[-1] >= END_WORD_MIN
        said = said_together(lm, rec.words[-3:])
        finished = not rec.words or (clear and said and lm.p(EOS, rec.words[-2:]) >= END_MIN)
        return finished, rec

    def heard(self, rec: Recognition, source: str, parts: int = 1) -> Heard:
        lm = self.recognizer.model_for(self.recognizer.expectation(self.expecting))
        ok = understood(rec, lm, self.confidence_min, self.recognizer.classes)
        return Heard(rec.text if ok else None, source, rec, parts)

    def hear(self, audio: Audio, source: str) -> Heard:
        return self.heard(self.recognize(audio), source)


def file_turns(listener: Listener, files: list[Path], audio: list[Audio]) -> Iterator[Heard]:
    for path, a in zip(files, audio, strict=True):
        yield listener.hear(a, str(path))


def microphone_turns(
    listener: Listener, mic: Microphone, timing: Endpointing = DEFAULT_TIMING
) -> Iterator[Heard]:
    """Turns from the microphone: VAD segments, decoded while they are spoken, a fragment
    held to join what follows."""
    classify, frame_bytes = pocketsphinx_vad(mic.rate)
    joiner: TurnJoiner[Recognition] = TurnJoiner(listener.judge, timing)
    started = time.perf_counter()
    for item in events(mic.frames(frame_bytes), classify, timing, mic.rate):
        if isinstance(item, Speech):
            if item.first:
                listener.begin(joiner.held())
            listener.feed(from_pcm16(item.pcm, mic.rate))
            continue
        turn = joiner.feed(item)
        if turn is not None:
            heard = listener.heard(turn.judged, "microphone", turn.parts)
            yield Heard(heard.text, heard.source, heard.recognition, turn.parts, started + turn.end)
    last = joiner.close()
    if last is not None:
        yield listener.heard(last.judged, "microphone", last.parts)


@dataclass
class Mouth:
    """Speaks replies: phrase by phrase on the speaker, whole into ``out_dir/reply-NNN.wav``."""

    synth: Synthesizer
    speaker: Speaker | None = None
    out_dir: Path | None = None
    mic: Microphone | None = None  # paused while speaking, so the robot does not hear itself
    written: list[Path] = field(default_factory=list)
    first_sample: list[float] = field(default_factory=list)  # perf_counter per reply

    def say(self, text: str) -> None:
        chunks: list[Audio] = []
        if self.mic is not None:
            self.mic.pause(True)
        try:
            for chunk in self.synth.phrases(text):
                if not chunks:
                    self.first_sample.append(time.perf_counter())
                chunks.append(chunk)
                if self.speaker is not None:
                    self.speaker.play(chunk)
        finally:
            if self.mic is not None:
                self.mic.pause(False)
        if self.out_dir is not None and chunks:
            whole = chunks[0]
            for c in chunks[1:]:
                whole = whole + c
            path = self.out_dir / f"reply-{len(self.written) + 1:03d}.wav"
            write_wav(path, whole)
            self.written.append(path)


def make_listener(
    opts: VoiceOptions, lexicon: Lexicon, cases: CaseBase, scene: SemanticMap
) -> Listener:
    model = default_model(opts.lang, opts.asr_model)
    builder = CorpusBuilder(opts.lang, lexicon, cases)
    reader = SceneReader(cases.language, lexicon, cases.destination_names(lexicon), scene)
    return Listener(DomainRecognizer(builder, model, scene), reader=reader)


def make_mouth(opts: VoiceOptions, speaker: Speaker | None, mic: Microphone | None) -> Mouth:
    out = check_output_dir(opts.audio_out) if opts.audio_out else None
    return Mouth(synthesizer(opts.tts, opts.lang), speaker, out, mic)


def turns_from(
    opts: VoiceOptions, listener: Listener, mic: Microphone | None
) -> Callable[[], Iterator[Heard]]:
    """The user's turns: every input WAV read (and so checked) now, before any work."""
    if opts.audio_in is not None:
        files = input_files(opts.audio_in)
        audio = [read_wav(p) for p in files]
        return lambda: file_turns(listener, files, audio)
    if mic is None:
        raise SpeechError("no_device", "no microphone")
    return lambda: microphone_turns(listener, mic)
