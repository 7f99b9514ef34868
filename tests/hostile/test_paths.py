"""Every output path is checked before any work starts: refused in one line, nothing written."""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from pathlib import Path

import pytest

from tests.hostile.conftest import SCENE, assert_refused, bad_outputs, sortbot, untouched

HAS_SIM = importlib.util.find_spec("pybullet") is not None
HAS_PERCEPTION = importlib.util.find_spec("numba") is not None
EPISODES = SCENE.parents[1] / "eval" / "en.jsonl"

Argv = Callable[[Path], list[str]]
#: option -> (suffix, argv with the bad path, is a folder output, extra available)
OUTPUTS: dict[str, tuple[str, Argv, bool, bool]] = {
    "run --json": (
        ".json",
        lambda p: ["run", "--scene", str(SCENE), "--script", "/dev/null", "--json", str(p)],
        False,
        HAS_SIM and HAS_PERCEPTION,
    ),
    "run --record": (
        "",
        lambda p: ["run", "--scene", str(SCENE), "--script", "/dev/null", "--record", str(p)],
        True,
        HAS_SIM and HAS_PERCEPTION,
    ),
    "eval --json": (".json", lambda p: ["eval", str(EPISODES), "--json", str(p)], False, True),
    "eval --plot": (".png", lambda p: ["eval", str(EPISODES), "--plot", str(p)], False, True),
    "perceive --out": (
        ".xml",
        lambda p: ["perceive", "/nonexistent.npz", "--out", str(p)],
        False,
        HAS_PERCEPTION,
    ),
    "perceive --debug": (
        "",
        lambda p: ["perceive", "/nonexistent.npz", "--out", "/tmp/m.xml", "--debug", str(p)],
        True,
        HAS_PERCEPTION,
    ),
    "sim render --out": (
        ".npz",
        lambda p: ["sim", "render", "--scene", str(SCENE), "--out", str(p)],
        False,
        HAS_SIM,
    ),
    "sim render --pcd": (
        ".pcd",
        lambda p: ["sim", "render", "--scene", str(SCENE), "--pcd", str(p)],
        False,
        HAS_SIM,
    ),
    "sim render --truth": (
        ".xml",
        lambda p: [
            "sim",
            "render",
            "--scene",
            str(SCENE),
            "--out",
            "/tmp/f.npz",
            "--truth",
            str(p),
        ],
        False,
        HAS_SIM,
    ),
    "sim random --out": (
        ".xml",
        lambda p: ["sim", "random", "--seed", "1", "--out", str(p)],
        False,
        HAS_SIM,
    ),
    "models add --models": (
        "",
        lambda p: ["models", "add", "mug", "/nonexistent.pcd", "--models", str(p)],
        True,
        HAS_PERCEPTION,
    ),
}
KINDS = ["under-a-file", "a-directory", "proc", "dev-null", "read-only-file", "sys"]


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("option", sorted(OUTPUTS))
def test_bad_output_path(option: str, kind: str, tmp_path: Path) -> None:
    suffix, argv, folder, available = OUTPUTS[option]
    if not available:
        pytest.skip("needs the sim/perception extras: bash scripts/setup.sh")
    if folder and kind == "a-directory":
        pytest.skip("a folder is what this option wants")
    path = dict(bad_outputs(tmp_path))[kind]
    if suffix and path.suffix == ".out":
        path = path.with_suffix(suffix)
        if kind == "read-only-file":
            (tmp_path / "read-only" / "x.out").rename(path)
    with untouched(tmp_path):
        ran = sortbot(argv(path))
    assert_refused(ran, code=2)
    assert str(path) in ran.err  # the message names the output, not some later problem
