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
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from sortbot.cli.chat import add_learning_options, learned_path, show
from sortbot.cli.errors import CommandFailed, ExitCode, fail, one_line, warn
from sortbot.cli.outputs import check_output_file, check_output_folder, non_negative_int
from sortbot.cli.voice import add_voice_options, check_voice_paths, open_voice
from sortbot.datafile import read_bytes_capped
from sortbot.errors import SortbotError, missing_extra
from sortbot.language.registry import LANGUAGES

if TYPE_CHECKING:
    from sortbot.robot import Event, Robot
    from sortbot.speech.voice import Listener

STOP_WORDS = {"quit", "exit", "bye", "再见", "退出"}


def add_parser(sub: Any) -> None:
    p = sub.add_parser("run", help="the whole loop in simulation: see, talk, sort")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scene", type=Path, help="ground-truth semantic map to build the world from")
    src.add_argument(
        "--random", type=non_negative_int, metavar="SEED", help="a random scene from this seed"
    )
    p.add_argument("--lang", default="en", choices=sorted(LANGUAGES), help="dialogue language")
    p.add_argument("--script", type=Path, help="user lines from this file instead of the terminal")
    p.add_argument("--json", type=Path, help="write the executed intentions and the final world")
    p.add_argument(
        "--record",
        type=Path,
        help="FILE.mcap: every topic of the node graph into one MCAP file (ROS 2 schemas); "
        "a folder: every camera frame and map",
    )
    p.add_argument("--models", type=Path, help="model database (default: the shipped models)")
    p.add_argument("--seed", type=non_negative_int, default=0, help="camera noise seed")
    p.add_argument(
        "--frames",
        type=_frame_count,
        default=None,
        help="camera frames fused per look (default: the robot's, 3; 1: none fused)",
    )
    p.add_argument("--explain", action="store_true", help="show the reasoning behind each turn")
    add_learning_options(p)
    add_voice_options(p)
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
        help="CAN channel (default: the virtual bus's own, can0 on a real bus)",
    )


NAME = "sortbot run"
#: Largest script read (a script is lines a person would type).
MAX_SCRIPT_BYTES = 16 * 1024 * 1024


def _fail(message: str, code: ExitCode = ExitCode.BAD_INPUT) -> int:
    return fail(NAME, message, code)


def run(args: argparse.Namespace) -> int:
    script = _read_script(args.script)  # every path is checked before anything starts
    if args.json is not None:
        check_output_file(args.json, "run record (JSON)")
    if args.record is not None and args.record.suffix == ".mcap":
        check_output_file(args.record, "recording")
    elif args.record is not None:
        check_output_folder(args.record, "recording folder")
    try:
        from sortbot.robot import CanBus, Robot  # the robot needs the sim and perception extras
    except ImportError as err:  # pragma: no cover - depends on the installed extras
        return _fail(str(missing_extra(err, "the whole loop", "sim")), ExitCode.FAILED)
    from sortbot import data_dir

    if args.record is not None and args.record.suffix == ".mcap":
        return _run_recorded(args)
    if args.arm != "can" and (args.can_interface != "virtual" or args.can_channel is not None):
        return _fail("--can-interface and --can-channel are for --arm can")
    try:
        check_voice_paths(args)  # before the world is built: a bad WAV or folder costs nothing
    except SortbotError as err:  # a WAV or a folder of the voice options
        return _fail(str(err))
    scene: Path | int = (
        args.random
        if args.random is not None
        else args.scene or data_dir() / "scenes" / "platform.xml"
    )
    try:
        robot = Robot.simulated(
            scene,
            args.lang,
            arm=args.arm,
            can=CanBus(args.can_interface, args.can_channel),
            learned=learned_path(args),
            models=args.models,
            record=args.record,
            seed=args.seed,
            on_problem=lambda message: warn(NAME, message),
            **({} if args.frames is None else {"frames": args.frames}),
        )
    except SortbotError as err:  # the scene, the language, the cases or the models
        return _fail(str(err))
    for problem in robot.scene_check.problems():  # told before the world is built
        print(f"sortbot run: warning: {problem}", file=sys.stderr)
    if sys.stderr.isatty():  # a person waits at a terminal: say what takes a while
        robot.subscribe(_show_wait)
    try:
        with robot, contextlib.ExitStack() as keep:
            if args.json is not None:  # a failure mid-way keeps the moves already made
                keep.callback(_write_report, robot, args.json)
            voice = open_voice(args, robot.session)
            with voice.stack:
                if voice.listener is not None:  # it follows what the robot sees and asks
                    listener = voice.listener
                    robot.subscribe(lambda e: _hear_scene(listener, e))
                interactive = args.script is None and sys.stdin.isatty() and not voice.turns
                lines = voice.lines(
                    iter(script) if script is not None else stdin_lines(),
                    sys.stdout,
                    args.explain,
                    lambda: robot.session.book.say("say_again"),
                )
                converse(robot, lines, sys.stdout, explain=args.explain, prompt=interactive,
                         say=voice.say, echo=voice.turns is None)  # fmt: skip
    except (SortbotError, OSError) as err:  # the simulator, perception, the arm, a case file
        if not robot.executed:  # nothing was moved yet: setting up refused (a bus not there)
            return _fail(one_line(err))
        kept = f" (the moves made so far are in {args.json})" if args.json is not None else ""
        return _fail(f"{one_line(err)}{kept}", ExitCode.FAILED)
    return 0


def _read_script(path: Path | None) -> list[str] | None:
    """The lines of ``--script``, read now (capped: ``/dev/zero`` is refused before any work)."""
    if path is None:
        return None
    if path.is_dir():
        raise CommandFailed(f"{path}: is a directory; --script takes a file of lines")
    if not path.exists():
        raise CommandFailed(f"{path}: no such script file")
    data = read_bytes_capped(path, MAX_SCRIPT_BYTES, "script file", CommandFailed)
    return data.decode("utf-8", errors="replace").splitlines()


def _write_report(robot: Robot, path: Path) -> None:
    from sortbot.robot.record import write_report

    try:
        robot.write_report(path)
    except Exception:  # the world itself failed: the intentions are what must not be lost
        write_report(path, robot.executed, None)


def _run_recorded(args: argparse.Namespace) -> int:
    """The same robot as the node graph in this process, every topic recorded (MCAP)."""
    from sortbot.nodes.config import default_config
    from sortbot.nodes.embedded import run_recorded
    from sortbot.nodes.errors import NodesError

    if args.arm != "sim":
        return _fail("--record FILE.mcap runs the simulated arm (--arm sim)")
    config = default_config()
    config = config.with_params(
        "world",
        scene=str(args.scene) if args.scene else None,
        random=args.random,
        seed=args.seed,
    )
    config = config.with_params(
        "object_recognition", models=str(args.models) if args.models else None
    )
    config = config.with_params(
        "speech_recognition", script=str(args.script) if args.script else None
    )
    config = config.with_params(
        "interactive_reasoning",
        lang=args.lang,
        no_learn=args.no_learn or None,
        learned=str(args.learned) if args.learned else None,
    )
    try:
        failure = run_recorded(config, args.record, args.json)
    except NodesError as err:
        return _fail(str(err))
    if failure:
        return _fail(failure)
    return 0


def _hear_scene(listener: Listener, event: Event) -> None:
    """The recogniser follows what the robot sees, and what it has just asked."""
    from sortbot.robot.events import MapMade, ReplyGiven

    if isinstance(event, MapMade):
        listener.update_scene(event.look.perceived)
    elif isinstance(event, ReplyGiven):
        listener.expect(event.reply)


def _show_wait(event: Event) -> None:
    from sortbot.robot import Waiting

    if isinstance(event, Waiting):
        print(event.what, file=sys.stderr, flush=True)


def converse(
    robot: Robot,
    lines: Iterator[str],
    out: TextIO,
    *,
    explain: bool = False,
    prompt: bool = False,
    say: Callable[[str], None] = lambda text: None,
    echo: bool = True,
) -> None:
    """The conversation: each confirmed intention is carried out, told, and learned from only
    when the world says it was done. Ctrl-C while the arm moves is an emergency stop.
    ``prompt``: a person types at a terminal (prompted, lines not echoed)."""
    print(robot.sees(), file=out)
    greeting = robot.greet()
    show(greeting, out, explain, False)
    say(greeting.text)
    while True:
        if prompt:
            print("You: ", end="", file=out, flush=True)
        line = next(lines, None)
        if line is None:
            break
        if echo and not prompt:
            print(f"You: {line}", file=out)
        if line.strip().lower() in STOP_WORDS:
            break
        turn = robot.turn(line)
        show(turn.reply, out, explain, False)
        say(turn.reply.text)
        for acted in turn.acts:
            print(f"Robot: {acted.told}", file=out, flush=True)
            say(acted.told)
        if turn.learned is not None and explain:
            print(f"  note: learned as case {turn.learned.id}", file=out)


def stdin_lines() -> Iterator[str]:
    """The user's lines from standard input (a bad byte is replaced)."""
    if hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(errors="replace")
    for line in sys.stdin:
        yield line.rstrip("\n")


def _frame_count(text: str) -> int:
    """An argparse type for --frames: 1-9 frames a look (a still scene; more only cost)."""
    value = non_negative_int(text)
    if not 1 <= value <= 9:
        raise argparse.ArgumentTypeError(f"{value} frames: give 1 to 9")
    return value
