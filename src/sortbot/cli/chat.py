"""``sortbot chat --scene FILE.xml [--lang en|zh]``: talk to the robot in the terminal.

Reads one user line per line, from the keyboard or from piped input (end of input ends the
conversation); ``--explain`` shows the reasoning behind each turn.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO

from sortbot.cli.errors import CommandFailed, ExitCode, warn
from sortbot.cli.voice import Voice, add_voice_options, explain_heard, open_voice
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
from sortbot.speech.voice import Heard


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


def typed(inp: TextIO, out: TextIO) -> Iterator[Heard]:
    """The user's lines from the keyboard or piped input."""
    interactive = inp.isatty()
    while True:
        if interactive:
            print("You: ", end="", file=out, flush=True)
        line = inp.readline()
        if not line:
            return
        yield Heard(line.rstrip("\n"), "keyboard")


def converse(
    session: Session,
    inp: TextIO,
    out: TextIO,
    explain: bool = False,
    as_json: bool = False,
    voice: Voice | None = None,
) -> int:
    def reply(r: Reply) -> None:
        show(r, out, explain, as_json)
        if voice is not None:
            voice.say(r.text)

    reply(session.greet())
    turns = voice.turns() if voice is not None and voice.turns else typed(inp, out)
    for heard in turns:
        if heard.source != "keyboard" or not inp.isatty():
            print(f"You: {heard.text if heard.text is not None else '…'}", file=out)
        if explain:
            explain_heard(heard, out)
        if heard.text is None:  # heard too unsure: ask again, never act on it
            say_again = session.book.say("say_again")
            print(f"Robot: {say_again}", file=out, flush=True)
            if voice is not None:
                voice.say(say_again)
            continue
        if heard.text.strip().lower() in {"quit", "exit", "bye", "再见", "退出"}:
            break
        reply(session.step(heard.text))
    return 0
