"""``sortbot run [--scene GT.xml | --random SEED] [--lang en|zh] [--script FILE] [--json OUT]
[--record DIR]``: the whole robot in simulation (contracts §4).

The camera sees the table, perception makes the semantic map, you talk to the robot (in the
terminal or from a script of lines), each confirmed intention runs on the simulated arm, and the
robot tells what happened, checked against the world.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from sortbot.language.registry import LANGUAGES


def add_parser(sub: Any) -> None:
    p = sub.add_parser("run", help="the whole loop in simulation: see, talk, sort")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scene", type=Path, help="ground-truth semantic map to build the world from")
    src.add_argument("--random", type=int, metavar="SEED", help="a random scene from this seed")
    p.add_argument("--lang", default="en", choices=sorted(LANGUAGES), help="dialogue language")
    p.add_argument("--script", type=Path, help="user lines from this file instead of the terminal")
    p.add_argument("--json", type=Path, help="write the executed intentions and the final world")
    p.add_argument("--record", type=Path, help="save every camera frame and map in this folder")
    p.add_argument("--models", type=Path, help="model database (default data/models)")
    p.add_argument("--seed", type=int, default=0, help="camera noise seed")
    p.add_argument("--explain", action="store_true", help="show the reasoning behind each turn")


def _fail(message: str) -> int:
    print(f"sortbot run: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    try:
        from sortbot.cli.loop import Loop, script_lines, tell
        from sortbot.control.sim import SimRobot
        from sortbot.perception.errors import PerceptionError
        from sortbot.perception.models import load_models
        from sortbot.planning.planner import Planner
        from sortbot.sim import SimError, World, random_scene
    except ImportError as err:  # pragma: no cover - depends on the installed extras
        return _fail(
            f"needs the sim and perception extras ({err.name} missing): bash scripts/setup.sh"
        )
    from sortbot.cli.chat import show
    from sortbot.dialogue.errors import DialogueError
    from sortbot.dialogue.session import Session
    from sortbot.language.errors import LanguageError
    from sortbot.language.lexicon import Lexicon
    from sortbot.language.registry import load_language
    from sortbot.reasoning.errors import CaseBaseError
    from sortbot.reasoning.learning import CaseBase
    from sortbot.scene import SceneError, read_map

    if args.script is not None and not args.script.is_file():
        return _fail(f"{args.script}: no such script file")
    try:
        truth = (
            random_scene(args.random)
            if args.random is not None
            else read_map(
                args.scene
                or Path(__file__).resolve().parents[3] / "data" / "scenes" / "platform.xml"
            )
        )
        lexicon = Lexicon.load()
        language = load_language(args.lang, lexicon)
        models = load_models(args.models)
        cases = CaseBase.load(language)
    except (SceneError, SimError, LanguageError, CaseBaseError, PerceptionError) as err:
        return _fail(str(err))
    try:
        with World(truth) as world, SimRobot(world) as robot, Planner(robot.model) as planner:
            world.settle()
            loop = Loop(world, robot, planner, models, lexicon, record=args.record, seed=args.seed)
            look = loop.look()
            session = Session(look.perceived, language, cases, lexicon=lexicon, learn=False)
            print(
                f"(I see {len(look.perceived)} objects.)"
                if args.lang == "en"
                else f"（我看到了{len(look.perceived)}个物体。）"
            )
            show(session.greet(), sys.stdout, args.explain, False)
            interactive = args.script is None and sys.stdin.isatty()
            lines = script_lines(args.script)
            while True:
                if interactive:
                    print("You: ", end="", flush=True)
                line = next(lines, None)
                if line is None:
                    break
                if not interactive:
                    print(f"You: {line}")
                if line.strip().lower() in {"quit", "exit", "bye", "再见", "退出"}:
                    break
                reply = session.step(line)
                show(reply, sys.stdout, args.explain, False)
                if reply.act == "execute" and reply.intention is not None:
                    belief = session.belief
                    outcome = loop.carry_out(reply.intention)
                    print(f"Robot: {tell(outcome, belief, session, look)}", flush=True)
                    look = loop.look()
                    session.update_scene(look.perceived)
            if args.json is not None:
                loop.write_json(args.json)
    except (SimError, PerceptionError, DialogueError) as err:
        return _fail(str(err))
    return 0
