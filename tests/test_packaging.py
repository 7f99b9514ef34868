"""The installed package carries its runtime data and finds it without the repository."""

from __future__ import annotations

import re
from pathlib import Path

import sortbot
from sortbot import data_dir

PACKAGE = Path(sortbot.__file__).resolve().parent


def test_runtime_data_is_inside_the_package() -> None:
    root = data_dir().resolve()
    assert root == PACKAGE / "data"
    for needed in (
        "cases/en.json",
        "cases/zh.json",
        "lexicon/concepts.json",
        "phrases/en.json",
        "phrases/zh.json",
        "perception/colors.json",
        "models/index.json",
        "scenes/platform.xml",
    ):
        assert (root / needed).is_file(), needed


def test_shipped_scenes_are_the_repository_scenes(repo_data: Path) -> None:
    # One copy: the package's scene folder is the repository's data/scenes (a link in the tree,
    # real files in the wheel), so what users type and what the package ships cannot drift.
    shipped = data_dir() / "scenes"
    for path in sorted((repo_data / "scenes").glob("*.xml")):
        assert (shipped / path.name).read_bytes() == path.read_bytes(), path.name


def test_no_module_climbs_to_the_repository() -> None:
    climbing = re.compile(r"__file__\)?\.resolve\(\)\.parents\[|__file__\)\.parents\[")
    offenders = [
        str(p.relative_to(PACKAGE))
        for p in PACKAGE.rglob("*.py")
        if climbing.search(p.read_text(encoding="utf-8"))
    ]
    assert offenders == []
