"""``sortbot``: one entry point, one module per subcommand: ``sortbot.cli.<command>`` with
``add_parser(subparsers)`` registering the subcommand ``<command>`` and ``run(args) -> int``.

Every command exits non-zero with a one-line message naming the problem on bad input; the
exit codes are :class:`sortbot.cli.errors.ExitCode` (README "Exit codes").
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence
from types import ModuleType

from sortbot.cli.errors import CommandFailed, ExitCode, fail
from sortbot.errors import MissingExtraError, SortbotError

#: Subcommand modules under ``sortbot.cli``; a new command is one more entry.
COMMANDS = (
    "chat",
    "eval",
    "sim",
    "perceive",
    "models",
    "run",
    "cases",
    "serve",
    "node",
    "launch",
    "replay",
)


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        # One line naming the problem, as contracts §4 asks, instead of the usage dump.
        self.exit(ExitCode.BAD_INPUT, f"{self.prog}: error: {' '.join(message.split())}\n")


def build_parser(
    only: str | None = None,
) -> tuple[argparse.ArgumentParser, dict[str, ModuleType]]:
    """The parser of every command, or of command ``only`` alone (a command's start-up does
    not import the other commands' modules: ``launch`` starts eight ``sortbot node``)."""
    parser = _Parser(prog="sortbot", description="Talk to the object-sorting robot.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    modules: dict[str, ModuleType] = {}
    for name in (only,) if only in COMMANDS else COMMANDS:
        try:
            module = importlib.import_module(f"sortbot.cli.{name}")
        except ModuleNotFoundError as err:
            if err.name and err.name.startswith("sortbot.cli"):
                continue  # that command is not part of this build
            raise
        module.add_parser(sub)
        modules[name] = module
    return parser, modules


def command_name(args: argparse.Namespace) -> str:
    """``sortbot sim render``: the command as the user typed it, for its messages."""
    words = ["sortbot", args.command]
    sub = getattr(args, f"{args.command}_command", None)
    if isinstance(sub, str):
        words.append(sub)
    return " ".join(words)


def main(argv: Sequence[str] | None = None) -> int:
    words = list(sys.argv[1:] if argv is None else argv)
    parser, modules = build_parser(words[0] if words else None)
    args = parser.parse_args(words)
    name = command_name(args)
    try:
        code: int = modules[args.command].run(args)
    except CommandFailed as err:
        return fail(name, err, err.code)
    except MissingExtraError as err:
        return fail(name, err, ExitCode.FAILED)
    except SortbotError as err:  # a named problem the command did not word itself
        return fail(name, err, ExitCode.BAD_INPUT)
    except KeyboardInterrupt:
        print("", file=sys.stderr)
        return ExitCode.INTERRUPTED
    except BrokenPipeError:  # ``sortbot cases | head``: the reader left, nothing to say
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the flush at exit does not complain
        return ExitCode.FAILED
    except Exception as err:  # the last net: one line, never a traceback
        if os.environ.get("SORTBOT_DEBUG"):
            raise
        return fail(
            name,
            f"internal error: {type(err).__name__}: {err} (SORTBOT_DEBUG=1 shows where)",
            ExitCode.FAILED,
        )
    return code


if __name__ == "__main__":
    sys.exit(main())
