"""``sortbot serve [--scene GT.xml | --random SEED] [--lang en|zh] [--host H] [--port N]
[--launch [--config FILE] | --attach [--config FILE]]``: the web console (contracts §4): the
whole robot behind one page: the same loop as ``sortbot run``, or, with ``--launch``, the node
graph as processes (as ``sortbot launch`` starts it; the page is its user's side), or, with
``--attach``, a graph launched elsewhere (``only = [...]`` without ``speech_recognition``).

Binds 127.0.0.1 unless ``--host`` says otherwise; on any other address the page needs a token
(``SORTBOT_WEB_TOKEN``, or a random one printed here once).
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path
from typing import Any

from sortbot.cli.chat import add_learning_options, learned_path
from sortbot.errors import MissingExtraError, missing_extra
from sortbot.language.registry import LANGUAGES

DEFAULT_PORT = 8765


def add_parser(sub: Any) -> None:
    p = sub.add_parser("serve", help="the web console: see the robot and talk to it in a browser")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scene", type=Path, help="ground-truth semantic map to build the world from")
    src.add_argument("--random", type=int, metavar="SEED", help="a random scene from this seed")
    p.add_argument("--lang", default="en", choices=sorted(LANGUAGES), help="dialogue language")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=DEFAULT_PORT, help=f"port (default {DEFAULT_PORT})")
    p.add_argument("--models", type=Path, help="model database (default data/models)")
    p.add_argument("--seed", type=int, default=0, help="camera noise seed")
    graph = p.add_mutually_exclusive_group()
    graph.add_argument(
        "--launch", action="store_true", help="run the robot as the node graph's processes (DDS)"
    )
    graph.add_argument(
        "--attach", action="store_true", help="join a node graph already running (DDS)"
    )
    p.add_argument("--config", type=Path, help="launch description (TOML) for --launch or --attach")
    add_learning_options(p)


def run(args: argparse.Namespace) -> int:
    from sortbot.cli.errors import ExitCode, fail
    from sortbot.web.deps import require_web

    try:
        require_web()
        from sortbot.robot import Robot
    except MissingExtraError as err:
        return fail("sortbot serve", err, ExitCode.FAILED)
    except ImportError as err:  # pragma: no cover - depends on the installed extras
        return fail(
            "sortbot serve", missing_extra(err, "the console's robot", "sim"), ExitCode.FAILED
        )
    from sortbot.control.errors import ControlError
    from sortbot.dialogue.errors import DialogueError
    from sortbot.language.errors import LanguageError
    from sortbot.nodes.errors import NodesError
    from sortbot.perception.errors import PerceptionError
    from sortbot.reasoning.errors import CaseBaseError
    from sortbot.robot import RobotError
    from sortbot.scene import SceneError, read_map
    from sortbot.sim import SimError, random_scene
    from sortbot.web.app import WebConsole, listen
    from sortbot.web.bridge import RobotBridge
    from sortbot.web.errors import WebError
    from sortbot.web.security import make_access

    # What the user gave is checked before the robot's seconds of start-up: the scene, the
    # address and its token, the port.
    try:
        scene = (
            random_scene(args.random)
            if args.random is not None
            else read_map(args.scene or _platform())
        )
        make_access(args.host, args.port, os.environ)
        sock = listen(args.host, args.port)
    except (SceneError, SimError, WebError) as err:
        return fail("sortbot serve", err)
    if args.config is not None and not (args.launch or args.attach):
        sock.close()
        return fail("sortbot serve", "--config is for --launch or --attach")
    bridge: Any = None
    if args.launch or args.attach:
        try:  # the description is read before anything starts
            bridge = _graph_bridge(args)
        except (NodesError, MissingExtraError) as err:
            sock.close()
            code = ExitCode.FAILED if isinstance(err, MissingExtraError) else ExitCode.BAD_INPUT
            return fail("sortbot serve", err, code)
    try:
        if bridge is None:
            robot = Robot.simulated(
                scene, args.lang, learned=learned_path(args), models=args.models, seed=args.seed
            )
            bridge = RobotBridge(robot)
        # A service manager stops it with SIGTERM: the same clean stop as Ctrl-C.
        signal.signal(signal.SIGTERM, _interrupt)
        with WebConsole(bridge, args.lang, args.host, args.port, sock=sock) as web:
            print("sortbot serve: the robot is starting; the page shows it", file=sys.stderr)
            if web.access.token is not None:
                print("sortbot serve: this address needs the token in the URL below", flush=True)
            print(web.url, flush=True)
            web.wait()
    except (
        SimError,
        WebError,
        DialogueError,
        LanguageError,
        PerceptionError,
        CaseBaseError,
        ControlError,
        RobotError,
        NodesError,
    ) as err:
        sock.close()
        return fail("sortbot serve", err, ExitCode.FAILED)
    return int(ExitCode.OK)


def _graph_bridge(args: argparse.Namespace) -> Any:
    """The console on the node graph: its description with this command's scene, language,
    learning and journals (a new temporary folder, as ``sortbot launch``'s default)."""
    import tempfile

    from sortbot.nodes.config import default_config, load_config
    from sortbot.nodes.deps import require_dds
    from sortbot.nodes.registry import NODES
    from sortbot.web.graph import GraphBridge

    require_dds()
    config = load_config(args.config, frozenset(NODES)) if args.config else default_config()
    state = Path(tempfile.mkdtemp(prefix="sortbot-serve-"))
    config = config.with_params(
        "world",
        scene=str(args.scene.resolve()) if args.scene else None,
        random=args.random,
        seed=args.seed,
    )
    config = config.with_params(
        "object_recognition", models=str(args.models.resolve()) if args.models else None
    )
    learned = learned_path(args)
    config = config.with_params(
        "interactive_reasoning",
        lang=args.lang,
        state=str(state / "reasoning.json"),
        no_learn=args.no_learn or None,
        learned=str(learned) if learned else None,
    )
    config = config.with_params("manipulator_control", executed=str(state / "executed.json"))
    config = config.with_params("speech_synthesis", lang=args.lang)
    return GraphBridge(config, args.lang, launch=args.launch)


def _interrupt(_signum: int, _frame: object) -> None:
    raise KeyboardInterrupt


def _platform() -> Path:
    from sortbot import data_dir

    return data_dir() / "scenes" / "platform.xml"
