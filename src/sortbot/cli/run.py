"""``sortbot run [--scene GT.xml | --random SEED] [--lang en|zh] [--script FILE] [--json OUT]
[--record DIR] [--arm sim|can] [--learned FILE | --no-learn]``: the whole robot in simulation
(contracts §4).

The camera sees the table, perception makes the semantic map, you talk to the robot (in the
terminal or from a script of lines), each confirmed intention runs on the arm, and the robot
tells what happened, checked against the world. A request it had no close case for is learned
once the world confirms it was done. ``--arm can`` sends the planned joint trajectories through
the CAN backend (CiA 402 joint modules; by default python-can's virtual bus with simulated
modules in this process), and the simulated world follows the encoders.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from sortbot.cli.chat import add_learning_options, learned_path
from sortbot.language.registry import LANGUAGES

if TYPE_CHECKING:
    from sortbot.cli.loop import Loop
    from sortbot.control.outcome import WorldArm
    from sortbot.dialogue.session import Session
    from sortbot.sim import World

VIRTUAL_CHANNEL = "sortbot-arm"  # the in-process virtual bus of the simulated joint modules
STOP_WORDS = {"quit", "exit", "bye", "再见", "退出"}


def add_parser(sub: Any) -> None:
    p = sub.add_parser("run", help="the whole loop in simulation: see, talk, sort")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scene", type=Path, help="ground-truth semantic map to build the world from")
    src.add_argument("--random", type=int, metavar="SEED", help="a random scene from this seed")
    p.add_argument("--lang", default="en", choices=sorted(LANGUAGES), help="dialogue language")
    p.add_argument("--script", type=Path, help="user lines from this file instead of the terminal")
    p.add_argument("--json", type=Path, help="write the executed intentions and the final world")
    p.add_argument("--record", type=Path, help="save every camera frame and map in this folder")
    p.add_argument("--models", type=Path, help="model database (default: the shipped models)")
    p.add_argument("--seed", type=int, default=0, help="camera noise seed")
    p.add_argument("--explain", action="store_true", help="show the reasoning behind each turn")
    add_learning_options(p)
    p.add_argument(
        "--arm",
        default="sim",
        choices=("sim", "can"),
        help="sim: the simulated arm; can: the CAN joint modules, the world follows the encoders",
    )
    p.add_argument(
        "--can-interface",
        default="virtual",
        help="python-can interface for --arm can (virtual: simulated joint modules in-process; "
        "socketcan, pcan, slcan: a real bus)",
    )
    p.add_argument(
        "--can-channel",
        help=f"CAN channel (default {VIRTUAL_CHANNEL} on the virtual bus, else can0)",
    )


def _fail(message: str) -> int:
    print(f"sortbot run: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    try:
        from sortbot.cli.loop import Loop, script_lines
        from sortbot.control.errors import ControlError
        from sortbot.perception.errors import PerceptionError
        from sortbot.perception.models import load_models
        from sortbot.planning.planner import Planner
        from sortbot.sim import SimError, World, random_scene
    except ImportError as err:  # pragma: no cover - depends on the installed extras
        return _fail(
            f"needs the sim and perception extras ({err.name} missing): bash scripts/setup.sh"
        )
    from sortbot import data_dir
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
    if args.arm != "can" and (args.can_interface != "virtual" or args.can_channel is not None):
        return _fail("--can-interface and --can-channel are for --arm can")
    try:
        truth = (
            random_scene(args.random)
            if args.random is not None
            else read_map(args.scene or data_dir() / "scenes" / "platform.xml")
        )
        lexicon = Lexicon.load()
        language = load_language(args.lang, lexicon)
        models = load_models(args.models)
        cases = CaseBase.load(language, learned_path=learned_path(args))
    except (SceneError, SimError, LanguageError, CaseBaseError, PerceptionError) as err:
        return _fail(str(err))
    try:
        with World(truth) as world, _arm(args, world) as robot, Planner(robot.model) as planner:
            world.settle()
            loop = Loop(world, robot, planner, models, lexicon, record=args.record, seed=args.seed)
            look = loop.look()
            session = Session(
                look.perceived, language, cases, lexicon=lexicon, retain_after_execution=True
            )
            interactive = args.script is None and sys.stdin.isatty()
            lines = script_lines(args.script)
            converse(loop, session, lines, sys.stdout, explain=args.explain, prompt=interactive)
            if args.json is not None:
                loop.write_json(args.json)
    except (SimError, PerceptionError, DialogueError, ControlError, CaseBaseError) as err:
        return _fail(str(err))
    return 0


@contextlib.contextmanager
def _arm(args: argparse.Namespace, world: World) -> Iterator[WorldArm]:
    """The arm ``--arm`` names, set up in ``world``; shut down on leaving."""
    from sortbot.control.sim import SimRobot

    if args.arm == "sim":
        with SimRobot(world) as simulated:
            yield simulated
        return
    from sortbot.control.can import BusConfig, CanArm, sim_joints_for
    from sortbot.control.can.bus import open_bus
    from sortbot.control.can.config import config_for_arm
    from sortbot.control.can.deps import require_can
    from sortbot.control.twin import TwinRobot
    from sortbot.planning.arm import xarm6

    model = xarm6()
    virtual = args.can_interface == "virtual"
    channel = args.can_channel or (VIRTUAL_CHANNEL if virtual else "can0")
    config = config_for_arm(
        model.joint_names,
        tuple(float(v) for v in model.lower),
        tuple(float(v) for v in model.upper),
        tuple(float(v) for v in model.max_velocity),
        BusConfig(args.can_interface, channel),
    )
    # The simulated modules share this process (and its two busy threads): a second of silence
    # is a lost module, not half a second.
    config = replace(config, heartbeat_timeout=1.0)
    with contextlib.ExitStack() as stack:
        bus = None
        if virtual:  # nothing else answers on an in-process bus: our simulated joint modules
            home = dict(zip(model.joint_names, (float(v) for v in model.home), strict=True))
            stack.enter_context(sim_joints_for(config, home))
        else:  # opened here, so that a missing adapter is told in the command's own terms
            bus = open_bus(require_can()[0], config.bus, "--can-interface virtual (the default)")
            stack.callback(bus.shutdown)
        yield stack.enter_context(TwinRobot(world, CanArm(config, bus), model))


def converse(
    loop: Loop,
    session: Session,
    lines: Iterator[str],
    out: TextIO,
    *,
    explain: bool = False,
    prompt: bool = False,
) -> None:
    """The conversation: each confirmed intention is carried out, told, and learned from only
    when the world says it was done. Ctrl-C while the arm moves is an emergency stop.
    ``prompt``: a person types at a terminal (prompted, lines not echoed)."""
    from sortbot.cli.chat import show
    from sortbot.cli.loop import tell
    from sortbot.control.outcome import Outcome

    lang = session.language.code
    look = loop.looks[-1]
    seen = len(look.perceived)
    print(f"(I see {seen} objects.)" if lang == "en" else f"（我看到了{seen}个物体。）", file=out)
    show(session.greet(), out, explain, False)
    while True:
        if prompt:
            print("You: ", end="", file=out, flush=True)
        line = next(lines, None)
        if line is None:
            break
        if not prompt:
            print(f"You: {line}", file=out)
        if line.strip().lower() in STOP_WORDS:
            break
        reply = session.step(line)
        show(reply, out, explain, False)
        if reply.act != "execute" or reply.intention is None:
            continue
        belief = session.belief
        try:
            outcome = loop.carry_out(reply.intention)
        except KeyboardInterrupt:
            loop.robot.stop()
            outcome = (
                "emergency stop: I stopped the arm" if lang == "en" else "急停：我已经停下了机械臂"
            )
        print(f"Robot: {tell(outcome, belief, session, look)}", file=out, flush=True)
        case = session.report_outcome(isinstance(outcome, Outcome) and outcome.ok)
        if case is not None and explain:
            print(f"  note: learned as case {case.id}", file=out)
        look = loop.look()
        session.update_scene(look.perceived)
