"""How every ``sortbot`` command fails: one line on stderr naming the problem, one exit code.

Exit codes (README "Exit codes"; contracts §4):

- 0: done;
- 1: the command started its work and could not finish it (the simulator, an arm, a bus or a
  disk failed mid-way; what was done is kept), or an optional extra is missing;
- 2: bad input or usage, found before any work starts: an unknown option, a missing or
  malformed file, an impossible value, an output path that cannot be written;
- 130: interrupted (Ctrl-C).
"""

from __future__ import annotations

import sys
from enum import IntEnum
from typing import TextIO

from sortbot.errors import SortbotError


class ExitCode(IntEnum):
    OK = 0
    FAILED = 1
    BAD_INPUT = 2
    INTERRUPTED = 130


class CommandFailed(SortbotError):
    """Raised inside a command to end it with one line and ``code``."""

    def __init__(self, message: str, code: ExitCode = ExitCode.BAD_INPUT) -> None:
        super().__init__(message)
        self.code = code


def one_line(message: object) -> str:
    """``message`` as one line (an error text may carry newlines from a parser).

    >>> one_line(OSError(13, "Permission denied", "/x"))
    '/x: Permission denied'
    >>> one_line("bad\\n  value")
    'bad value'
    """
    if isinstance(message, OSError) and message.filename is not None:
        text = f"{message.filename}: {message.strerror or message}"
    else:
        text = str(message)
    return " ".join(text.split()) or type(message).__name__


def fail(
    command: str, message: object, code: ExitCode = ExitCode.BAD_INPUT, out: TextIO | None = None
) -> int:
    """Print ``sortbot COMMAND: message`` as one line on stderr; return ``code``."""
    print(f"{command}: {one_line(message)}", file=out or sys.stderr, flush=True)
    return int(code)


def warn(command: str, message: object) -> None:
    """One line on stderr that does not end the command."""
    print(f"{command}: {one_line(message)}", file=sys.stderr, flush=True)
