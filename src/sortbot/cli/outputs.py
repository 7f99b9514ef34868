"""Output paths are checked before any work starts (every command uses this one helper).

A file output must be creatable or replaceable: its folder (or the nearest folder that exists,
for one still to be made) is a writable folder, proven by creating and removing a temporary
file there, and an existing file is a regular, writable file (a symlink to one is written
through). ``/dev/null`` or a directory is refused, never replaced. A folder output must be a
folder, or creatable.
"""

from __future__ import annotations

import argparse
import os
import stat
from pathlib import Path

from sortbot.cli.errors import CommandFailed
from sortbot.datafile import atomic_path, cannot_write_in, nearest_folder

__all__ = ["atomic_path", "check_output_file", "check_output_folder", "non_negative_int"]


def check_output_file(path: Path, what: str = "output") -> None:
    """Raise :class:`CommandFailed` unless ``path`` can be written atomically."""
    target = Path(os.path.realpath(path))
    try:
        st = target.stat()
    except (FileNotFoundError, NotADirectoryError):
        _probe(_nearest_folder(target.parent, path, what), path, what)
        return
    except OSError as err:
        raise CommandFailed(f"{path}: cannot write the {what} ({err.strerror})") from None
    if stat.S_ISDIR(st.st_mode):
        raise CommandFailed(f"{path}: is a directory; the {what} is a file")
    if not stat.S_ISREG(st.st_mode):
        raise CommandFailed(f"{path}: is not a regular file; the {what} would replace it")
    if not st.st_mode & 0o222 or not os.access(target, os.W_OK):
        raise CommandFailed(f"{path}: is read-only; the {what} cannot be written there")
    _probe(target.parent, path, what)


def check_output_folder(path: Path, what: str = "output folder") -> None:
    """Raise :class:`CommandFailed` unless ``path`` is (or can become) a writable folder."""
    target = Path(os.path.realpath(path))
    if target.exists():
        if not target.is_dir():
            raise CommandFailed(f"{path}: is a file; the {what} is a folder")
        _probe(target, path, what)
        return
    _probe(_nearest_folder(target.parent, path, what), path, what)


def check_outputs_differ(*paths: Path | None) -> None:
    """Two outputs of one command naming the same file would overwrite each other."""
    seen: dict[str, Path] = {}
    for p in paths:
        if p is None:
            continue
        key = os.path.realpath(p)
        if key in seen:
            raise CommandFailed(f"{p}: named for two outputs ({seen[key]} and {p})")
        seen[key] = p


def _nearest_folder(folder: Path, path: Path, what: str) -> Path:
    found = nearest_folder(folder)
    if not found.is_dir():
        raise CommandFailed(f"{path}: {found} is not a folder; the {what} cannot go there")
    return found


def _probe(folder: Path, path: Path, what: str) -> None:
    why = cannot_write_in(folder)
    if why is not None:
        raise CommandFailed(f"{path}: cannot write the {what} ({why})")


def non_negative_int(text: str) -> int:
    """An argparse type for seeds and counts: a bad value is a usage error, one line.

    >>> non_negative_int("7")
    7
    >>> non_negative_int("-1")
    Traceback (most recent call last):
    argparse.ArgumentTypeError: -1 is negative: give 0 or more
    """
    try:
        value = int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is negative: give 0 or more")
    if value >= 2**63:
        raise argparse.ArgumentTypeError(f"{value} is too large")
    return value
