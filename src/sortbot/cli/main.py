"""``sortbot``: one entry point, one module per subcommand: ``sortbot.cli.<command>`` with
``add_parser(subparsers)`` registering the subcommand ``<command>`` and ``run(args) -> int``.

Every command exits non-zero with a one-line message naming the problem on bad input.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from types import ModuleType

#: Subcommand modules under ``sortbot.cli``; a new command is one more entry.
COMMANDS = ("chat", "eval", "sim", "perceive", "models", "run")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        # One line naming the problem, as contracts §4 asks, instead of the usage dump.
        self.exit(2, f"sortbot: error: {message}\n")


def build_parser() -> tuple[argparse.ArgumentParser, dict[str, ModuleType]]:
    parser = _Parser(prog="sortbot", description="Talk to the object-sorting robot.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    modules: dict[str, ModuleType] = {}
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"sortbot.cli.{name}")
        except ModuleNotFoundError as err:
            if err.name and err.name.startswith("sortbot.cli"):
                continue  # that command is not part of this build
            raise
        module.add_parser(sub)
        modules[name] = module
    return parser, modules


def main(argv: Sequence[str] | None = None) -> int:
    parser, modules = build_parser()
    args = parser.parse_args(argv)
    try:
        code: int = modules[args.command].run(args)
    except KeyboardInterrupt:
        print("", file=sys.stderr)
        return 130
    return code


if __name__ == "__main__":
    sys.exit(main())
