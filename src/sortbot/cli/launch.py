"""``sortbot launch [--config FILE] [--script FILE] [--scene GT.xml | --random SEED] [--lang L]
[--json OUT] [--record FILE.mcap] [--state DIR]``: the robot as a graph of processes
(contracts §4). Each node of the description runs as ``sortbot node``; a node that dies is
restarted with back-off; Ctrl-C stops everything.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path
from typing import Any

from sortbot.cli.errors import fail
from sortbot.language.registry import LANGUAGES


def add_parser(sub: Any) -> None:
    p = sub.add_parser("launch", help="run the robot as separate node processes (DDS)")
    p.add_argument(
        "--config", type=Path, help="launch description (TOML): nodes, hosts, parameters"
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scene", type=Path, help="ground-truth semantic map to build the world from")
    src.add_argument("--random", type=int, metavar="SEED", help="a random scene from this seed")
    p.add_argument("--lang", choices=sorted(LANGUAGES), help="dialogue language (default en)")
    p.add_argument("--script", type=Path, help="user lines from this file instead of the terminal")
    p.add_argument("--json", type=Path, help="write the final world state here")
    p.add_argument("--transcript", type=Path, help="write every robot turn (contracts §2) here")
    p.add_argument("--record", type=Path, help="record every topic into this MCAP file")
    p.add_argument("--state", type=Path, help="folder for the nodes' journals (default: a new one)")
    p.add_argument("--timeout", type=float, help="stop after this many seconds")
    p.add_argument(
        "--start",
        choices=("fork", "spawn"),
        default="fork",
        help="fork the nodes of a host without a namespace from one pre-imported interpreter "
        "(default), or spawn a fresh interpreter for each",
    )


def _fail(message: str) -> int:
    return fail("sortbot launch", message)  # bad input: exit 2 (cli/errors.py)


def run(args: argparse.Namespace) -> int:
    from sortbot.nodes.deps import require_dds
    from sortbot.nodes.errors import NodesError

    try:
        require_dds()
        from sortbot.nodes.config import default_config, load_config
        from sortbot.nodes.launch import Supervisor, supervise
        from sortbot.nodes.registry import NODES

        config = load_config(args.config, frozenset(NODES)) if args.config else default_config()
    except NodesError as err:
        return _fail(str(err))
    for path, what in ((args.script, "script"), (args.scene, "scene")):
        if path is not None and not path.is_file():
            return _fail(f"{path}: no such {what} file")
    for out in (args.json, args.transcript, args.record):
        if out is not None and not out.parent.resolve().is_dir():
            return _fail(f"{out}: its folder does not exist")
    state = args.state or Path(tempfile.mkdtemp(prefix="sortbot-launch-"))
    state.mkdir(parents=True, exist_ok=True)
    config = config.with_params(
        "world",
        scene=str(args.scene.resolve()) if args.scene else None,
        random=args.random,
        json=str(args.json.resolve()) if args.json else None,
    )
    config = config.with_params(
        "speech_recognition",
        script=str(args.script.resolve()) if args.script else None,
        transcript=str(args.transcript.resolve()) if args.transcript else None,
        lang=args.lang,  # the recogniser's model and the sentence asking again
    )
    config = config.with_params("speech_synthesis", lang=args.lang)  # the voice
    config = config.with_params(
        "interactive_reasoning", lang=args.lang, state=str(state / "reasoning.json")
    )
    config = config.with_params("manipulator_control", executed=str(state / "executed.json"))
    recorder = None
    if args.record is not None:
        from sortbot.nodes.record import Recorder

        try:
            recorder = Recorder(args.record, discovery=config.discovery)
            recorder.setup()
        except NodesError as err:
            return _fail(str(err))
    try:
        return supervise(Supervisor(config, start_method=args.start), args.timeout)
    finally:
        if recorder is not None:
            recorder.shutdown()
