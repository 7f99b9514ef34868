"""Shared use and real processes: two chats learning into one store at once keep every case;
the refusals look the same from a real process (exit code, one line, no traceback)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from sortbot.reasoning.store import LearnedStore
from tests.hostile.conftest import SCENE

SRC = str(Path(__file__).resolve().parents[2] / "src")


def process(*argv: str, cwd: Path | None = None) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "sortbot", *argv],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": SRC},
        cwd=cwd,
    )


LESSONS = {
    "a": ["chuck every green apple over into the basket on the right side", "yes"],
    "b": ["count for me the fruits lying about on the platform right now"],
}


def test_two_chats_share_one_store(tmp_path: Path) -> None:
    store = tmp_path / "learned-en.json"
    chats = {
        who: process("chat", "--scene", str(SCENE), "--learned", str(store), "--explain")
        for who in LESSONS
    }
    outs = {}
    for who, p in chats.items():
        outs[who] = p.communicate("\n".join(LESSONS[who]) + "\n", timeout=300)
        assert p.returncode == 0 and not outs[who][1], outs[who][1]
    learned = {c.problem for c in LearnedStore(store, "en").read()}
    assert learned == {lines[0] for lines in LESSONS.values()}
    listed = subprocess.run(
        [sys.executable, "-m", "sortbot", "cases", "--learned", str(store), "--json"],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": SRC},
        check=True,
    )
    assert len(json.loads(listed.stdout)["cases"]) == 2


@pytest.mark.parametrize(
    "argv",
    [
        ["chat", "--scene", "/dev/zero"],
        ["sim", "random", "--seed", "-1", "--out", "x.xml"],
        ["cases", "--learned", "/dev/zero"],
        ["eval", "/dev/zero"],
        ["run", "--random", "-1"],
        ["nonsense"],
        ["chat", "--scene"],
    ],
)
def test_refusals_from_a_real_process(argv: list[str], tmp_path: Path) -> None:
    p = process(*argv, cwd=tmp_path)
    _, err = p.communicate("", timeout=120)
    assert p.returncode == 2, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    assert not list(tmp_path.iterdir())
