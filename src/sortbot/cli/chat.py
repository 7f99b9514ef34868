"""``sortbot chat --scene FILE.xml [--lang en|zh]``: talk to the robot in the terminal.

Reads one user line per line, from the keyboard or from piped input (end of input ends the
conversation); ``--explain`` shows the reasoning behind each turn.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import json
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO

from sortbot.cli.errors import CommandFailed, ExitCode, warn
from sortbot.cli.voice import Voice, add_voice_options, open_voice
from sortbot.dialogue.errors import DialogueError
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.language.base import Language
from sortbot.language.errors import LanguageError
from sortbot.language.registry import LANGUAGES, load_language
from sortbot.reasoning.cases import default_learned_path
from sortbot.reasoning.errors import CaseBaseError
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.errors import SceneError
from sortbot.scene.xml_io import read_map
from sortbot.speech.errors import SpeechError


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("chat", help="talk to the robot about a scene")
    p.add_argument("--scene", required=True, type=Path, help="semantic map XML (contracts §1)")
    p.add_argument("--lang", default="en", choices=sorted(LANGUAGES), help="dialogue language")
    p.add_argument("--explain", action="store_true", help="show the reasoning behind each turn")
    p.add_argument("--json", action="store_true", help="print each reply as contracts §2 JSON too")
    add_learning_options(p)
    add_voice_options(p)


def add_learning_options(p: argparse.ArgumentParser) -> None:
    """``--learned FILE | --no-learn`` (``chat`` and ``run``)."""
    learn = p.add_mutually_exclusive_group()
    learn.add_argument("--learned", type=Path, help="learned-cases file (default: per user)")
    learn.add_argument("--no-learn", action="store_true", help="keep learned cases in memory only")


def learned_path(args: argparse.Namespace) -> Path | None:
    """Where learned cases are kept: ``--learned``, the per-user default, or nowhere."""
    return None if args.no_learn else (args.learned or default_learned_path(args.lang))


def run(args: argparse.Namespace) -> int:
    try:
        scene = read_map(args.scene)
        language = load_language(args.lang)
        cases = load_cases(language, args, "sortbot chat")
        session = Session(scene, language, cases)
        # what is loaded lives as long as the process: a full collection no longer walks it
        # in the middle of a turn (13-20 ms of CPU for the lexicons and cases of either language)
        gc.freeze()
        voice = open_voice(args, session)
    except (SceneError, LanguageError, CaseBaseError, DialogueError, SpeechError) as err:
        raise CommandFailed(str(err)) from None
    if hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(errors="replace")  # a bad byte must not end the conversation
    with voice.stack:
        try:
            return converse(session, sys.stdin, sys.stdout, args.explain, args.json, voice)
        except SpeechError as err:
            raise CommandFailed(str(err), ExitCode.FAILED) from None


def load_cases(language: Language, args: argparse.Namespace, command: str) -> CaseBase:
    """The case base with the learned store ``--learned``/``--no-learn`` name, checked now: a
    store that cannot be written is said once on stderr and learning stays in memory."""
    return CaseBase.load(
        language, learned_path=learned_path(args), on_problem=lambda m: warn(command, m)
    )


def show(reply: Reply, out: TextIO, explain: bool, as_json: bool) -> None:
    print(f"Robot: {reply.text}", file=out)
    if as_json:
        print(json.dumps(reply.to_json(), ensure_ascii=False), file=out)
    if explain:
        e = reply.explanation
        lines = [f"  act={reply.act} slots={list(reply.slots)}"]
        if e.case_id:
            lines.append(f"  case={e.case_id} similarity={e.similarity}")
        if e.filled:
            lines.append("  filled: " + ", ".join(f"{k}={v}" for k, v in e.filled))
        if e.map_match is not None:
            lines.append(f"  map_match={e.map_match:g}")
        if e.missing:
            lines.append("  missing nodes: " + ", ".join(e.missing))
        lines += [f"  note: {n}" for n in e.notes]
        print("\n".join(lines), file=out)
    out.flush()


def typed(inp: TextIO, out: TextIO) -> Iterator[str]:
    """The user's lines from the keyboard (prompted) or piped input (echoed)."""
    interactive = inp.isatty()
    while True:
        if interactive:
            print("You: ", end="", file=out, flush=True)
        line = inp.readline()
        if not line:
            return
        line = line.rstrip("\n")
        if not interactive:
            print(f"You: {line}", file=out)
        yield line


def converse(
    session: Session,
    inp: TextIO,
    out: TextIO,
    explain: bool = False,
    as_json: bool = False,
    voice: Voice | None = None,
) -> int:
    voice = voice or Voice(None, None, contextlib.ExitStack())
    greeting = session.greet()
    show(greeting, out, explain, as_json)
    voice.say(greeting.text)
    for line in voice.lines(typed(inp, out), out, explain, lambda: session.book.say("say_again")):
        if line.strip().lower() in {"quit", "exit", "bye", "再见", "退出"}:
            break
        reply = session.step(line)
        show(reply, out, explain, as_json)
        voice.say(reply.text)
        if voice.listener is not None:  # the next turn is heard as an answer to this one
            voice.listener.expect(reply)
    return 0
