"""Every command that reads a file, against the corpus of bad files."""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from pathlib import Path

import pytest

from tests.hostile.conftest import SCENE, Corpus, assert_refused, sortbot, untouched

HAS_SIM = importlib.util.find_spec("pybullet") is not None
HAS_PERCEPTION = importlib.util.find_spec("numba") is not None

Argv = Callable[[Path, Path], list[str]]  # (bad file, output folder) -> argv

#: command -> (suffix of its bad file, argv, extra needed)
COMMANDS: dict[str, tuple[str, Argv, bool]] = {
    "chat --scene": (".xml", lambda f, o: ["chat", "--scene", str(f), "--no-learn"], True),
    "chat --learned": (
        ".json",
        lambda f, o: ["chat", "--scene", str(SCENE), "--learned", str(f)],
        True,
    ),
    "cases --learned": (".json", lambda f, o: ["cases", "--learned", str(f)], True),
    "cases remove": (
        ".json",
        lambda f, o: ["cases", "remove", "learned-1", "--learned", str(f)],
        True,
    ),
    "eval": (".jsonl", lambda f, o: ["eval", str(f), "--quiet", "--json", str(o / "r.json")], True),
    "perceive npz": (
        ".npz",
        lambda f, o: ["perceive", str(f), "--out", str(o / "m.xml")],
        HAS_PERCEPTION,
    ),
    "perceive pcd": (
        ".pcd",
        lambda f, o: ["perceive", str(f), "--frame", "camera", "--out", str(o / "m.xml")],
        HAS_PERCEPTION,
    ),
    "sim render --scene": (
        ".xml",
        lambda f, o: ["sim", "render", "--scene", str(f), "--out", str(o / "f.npz")],
        HAS_SIM,
    ),
    "models add": (
        ".pcd",
        lambda f, o: ["models", "add", "mug", str(f), "--models", str(o / "db")],
        HAS_PERCEPTION,
    ),
    "run --scene": (
        ".xml",
        lambda f, o: [
            "run",
            "--scene",
            str(f),
            "--script",
            "/dev/null",
            "--json",
            str(o / "r.json"),
        ],
        HAS_SIM and HAS_PERCEPTION,
    ),
}
#: A store that does not exist yet is an empty store, not an error.
ACCEPTED = {("chat --learned", "missing"), ("cases --learned", "missing")}
NAMES = [
    "empty", "nul", "binary", "latin1", "bom-junk", "nested-json", "nested-xml", "json-list",
    "json-string", "truncated-json", "xml-entities", "xml-xxe", "xml-encoding", "long-line",
    "control", "directory", "missing", "dev-zero", "dev-null", "symlink-loop", "fifo",
]  # fmt: skip


@pytest.mark.parametrize("bad", NAMES)
@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_bad_file(command: str, bad: str, corpus: Corpus, tmp_path: Path) -> None:
    suffix, argv, available = COMMANDS[command]
    if not available:
        pytest.skip("needs the sim/perception extras: bash scripts/setup.sh")
    path = dict(corpus.files(suffix))[bad]
    out = tmp_path / "out"
    out.mkdir()
    with untouched(corpus.root), untouched(out):
        ran = sortbot(argv(path, out))
    if (command, bad) in ACCEPTED:
        assert ran.code == 0 and not ran.err, ran
    else:
        assert_refused(ran, code=2)
