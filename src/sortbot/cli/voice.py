"""The voice options of ``chat`` and ``run`` (contracts §4): parse them, open what they name.

``--voice`` listens on the default microphone and speaks on the default speaker; without an
audio device it says so in one line and typed input goes on. ``--audio-in FILE.wav|DIR`` and
``--audio-out DIR`` are the headless forms (both checked before any work starts).
"""

from __future__ import annotations

import argparse
import contextlib
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from sortbot.dialogue.session import Session
from sortbot.speech.errors import SpeechError
from sortbot.speech.synth import TTS_NAMES
from sortbot.speech.voice import Heard, Listener, Mouth, VoiceOptions


def add_voice_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("speech (needs the 'speech' extra)")
    g.add_argument("--voice", action="store_true", help="talk by microphone and speaker")
    g.add_argument("--audio-in", type=Path, metavar="FILE.wav|DIR", help="user turns from WAVs")
    g.add_argument("--audio-out", type=Path, metavar="DIR", help="write each reply as a WAV")
    g.add_argument("--tts", default="espeak", choices=TTS_NAMES, help="speech synthesiser")
    g.add_argument("--asr-model", type=Path, metavar="DIR", help="recogniser model folder")


@dataclass
class Voice:
    """What a conversation uses: where turns come from (None: typed), how replies are said."""

    turns: Callable[[], Iterator[Heard]] | None
    mouth: Mouth | None
    stack: contextlib.ExitStack
    listener: Listener | None = None

    def say(self, text: str) -> None:
        if self.mouth is not None:
            self.mouth.say(text)

    def lines(
        self, typed: Iterator[str], out: TextIO, explain: bool, say_again: Callable[[], str]
    ) -> Iterator[str]:
        """The user's turns as text: typed, or heard (shown as ``You: ...``; a turn heard with
        too little confidence is answered ``say_again()`` and never reaches the dialogue)."""
        if self.turns is None:
            yield from typed
            return
        for heard in self.turns():
            print(f"You: {heard.text if heard.text is not None else '…'}", file=out)
            if explain:
                explain_heard(heard, out)
            if heard.text is None:
                again = say_again()
                print(f"Robot: {again}", file=out, flush=True)
                self.say(again)
                continue
            yield heard.text


def check_voice_paths(args: argparse.Namespace) -> None:
    """``--audio-in`` readable WAVs and ``--audio-out`` a writable folder, before any work."""
    from sortbot.speech.audio import read_wav
    from sortbot.speech.voice import check_output_dir, input_files

    if args.audio_in is not None:
        for path in input_files(args.audio_in):
            read_wav(path)
    if args.audio_out is not None:
        check_output_dir(args.audio_out)


def open_voice(args: argparse.Namespace, session: Session, err: TextIO = sys.stderr) -> Voice:
    """The voice the options ask for; raises :class:`SpeechError` (one line) on bad input."""
    check_voice_paths(args)
    opts = VoiceOptions(
        session.language.code,
        microphone=args.voice and args.audio_in is None,
        speaker=args.voice,
        audio_in=args.audio_in,
        audio_out=args.audio_out,
        tts=args.tts,
        asr_model=args.asr_model,
    )
    stack = contextlib.ExitStack()
    if not (opts.listens or opts.speaks):
        return Voice(None, None, stack)
    from sortbot.speech.devices import SoundDeviceMicrophone, SoundDeviceSpeaker
    from sortbot.speech.voice import make_listener, make_mouth, turns_from

    mic = speaker = None
    try:
        if opts.speaker:
            speaker = stack.enter_context(SoundDeviceSpeaker())
        if opts.microphone:
            mic = stack.enter_context(SoundDeviceMicrophone())
    except SpeechError as e:
        if e.kind != "no_device":
            raise
        print(f"sortbot: {e}; typed input instead", file=err)
        opts = VoiceOptions(opts.lang, audio_out=opts.audio_out, tts=opts.tts)
        mic = speaker = None
    mouth = make_mouth(opts, speaker, mic) if opts.speaks else None
    turns = listener = None
    if opts.listens:
        listener = make_listener(opts, session.lexicon, session.cases, session.scene)
        turns = turns_from(opts, listener, mic)
    return Voice(turns, mouth, stack, listener)


def explain_heard(heard: Heard, out: TextIO) -> None:
    """``--explain``: the recogniser's hypothesis, its confidence and the alternatives."""
    rec = heard.recognition
    if rec is None:
        return
    lines = [f"  heard: {rec.text!r} confidence={rec.confidence:.2g} rtf={rec.rtf:.3f}"]
    if rec.posteriors:
        pairs = zip(rec.words, rec.posteriors, strict=True)
        lines.append("  word posteriors: " + " ".join(f"{w}:{p:.2f}" for w, p in pairs))
    if heard.parts > 1:
        lines.append(f"  joined {heard.parts} parts split by pauses")
    if rec.alternatives:
        lines.append("  alternatives: " + " | ".join(rec.alternatives))
    if rec.out_of_domain:
        lines.append("  outside the task's words: " + " ".join(rec.out_of_domain))
    print("\n".join(lines), file=out)
