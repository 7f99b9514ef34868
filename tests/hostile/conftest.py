"""The hostile-input suite: every command against bad files, bad text, bad paths and shared use.

Commands run in-process through :func:`sortbot.cli.main.main` (fast), a few as real processes.
Every refusal must be one line on stderr, a non-zero exit, no traceback, no "internal error",
nothing written partially and nothing the user gave changed.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import os
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import pytest

from sortbot import data_dir
from sortbot.cli.main import main

SCENE = data_dir() / "scenes" / "platform.xml"


@dataclass(frozen=True)
class Ran:
    code: int
    out: str
    err: str


def sortbot(argv: Sequence[str], stdin: str = "") -> Ran:
    """``sortbot ARGV`` in this process, with ``stdin`` as its input."""
    out, err = io.StringIO(), io.StringIO()
    old_in = sys.stdin
    sys.stdin = io.StringIO(stdin)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(list(argv))
            except SystemExit as exit_:  # argparse's usage errors
                code = exit_.code if isinstance(exit_.code, int) else 1
    finally:
        sys.stdin = old_in
    return Ran(int(code), out.getvalue(), err.getvalue())


def assert_refused(ran: Ran, *, code: int | None = None) -> None:
    """One line on stderr naming the problem, a non-zero exit, never a traceback."""
    lines = ran.err.strip().splitlines()
    assert ran.code != 0, ran
    assert len(lines) == 1, ran.err
    assert "Traceback" not in ran.err and "internal error" not in ran.err, ran.err
    assert lines[0].startswith("sortbot"), ran.err
    if code is not None:
        assert ran.code == code, ran


def fingerprint(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` (not following links) with a hash of its bytes."""
    out: dict[str, str] = {}
    for p in sorted(folder.rglob("*")):
        if p.is_symlink():
            out[str(p)] = "-> " + os.readlink(p)
        elif p.is_file():
            out[str(p)] = hashlib.sha256(p.read_bytes()).hexdigest()
        elif not p.is_dir():
            out[str(p)] = "special"
    return out


@contextlib.contextmanager
def untouched(folder: Path) -> Iterator[None]:
    """Nothing in ``folder`` may change: inputs are not lost, outputs are not half-written."""
    before = fingerprint(folder)
    yield
    assert fingerprint(folder) == before


class Corpus:
    """Bad files, made fresh in a folder; each a (name, path) pair."""

    def __init__(self, root: Path) -> None:
        self.root = root

    def files(self, suffix: str) -> list[tuple[str, Path]]:
        r = self.root
        made: dict[str, bytes] = {
            "empty": b"",
            "nul": b"\0" * 64,
            "binary": bytes(range(256)) * 8,
            "latin1": "caf\xe9 <semantic_map/>".encode("latin-1"),
            "bom-junk": b"\xef\xbb\xbf\xff\xfe{",
            "nested-json": b"[" * 100_000,
            "nested-xml": b"<a>" * 50_000,
            "json-list": b"[1, 2, 3]",
            "json-string": b'"hello"',
            "truncated-json": b'{"language": "en", "cases": [{"id": "x", ',
            "xml-entities": b'<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa">]><r>&a;</r>',
            "xml-xxe": b'<!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><r>&x;</r>',
            "xml-encoding": b'<?xml version="1.0" encoding="klingon"?><semantic_map/>',
            "long-line": b"x" * 3_000_000,
            "control": "\x1b[31m\x07\x00\u202e<semantic_map>".encode(),
        }
        out = []
        for name, data in made.items():
            p = r / f"{name}{suffix}"
            p.write_bytes(data)
            out.append((name, p))
        out.append(("directory", r))
        out.append(("missing", r / f"missing{suffix}"))
        out.append(("dev-zero", Path("/dev/zero")))
        out.append(("dev-null", Path("/dev/null")))
        loop = r / f"loop{suffix}"
        if not loop.is_symlink():
            loop.symlink_to(loop)
        out.append(("symlink-loop", loop))
        fifo = r / f"fifo{suffix}"
        if not fifo.exists():
            os.mkfifo(fifo)
        out.append(("fifo", fifo))
        return out


@pytest.fixture
def corpus(tmp_path: Path) -> Corpus:
    folder = tmp_path / "corpus"
    folder.mkdir()
    return Corpus(folder)


#: Output paths that must be refused before any work starts: (name, path maker).
def bad_outputs(tmp: Path) -> list[tuple[str, Path]]:
    blocker = tmp / "a-file"
    blocker.write_text("keep me", encoding="utf-8")
    ro = tmp / "read-only"
    ro.mkdir(exist_ok=True)
    (ro / "x.out").write_text("old", encoding="utf-8")
    (ro / "x.out").chmod(0o444)
    return [
        ("under-a-file", blocker / "x.out"),
        ("a-directory", tmp),
        ("proc", Path("/proc/sortbot/x.out")),
        ("dev-null", Path("/dev/null")),
        ("read-only-file", ro / "x.out"),
        ("sys", Path("/sys/x.out")),
    ]
