"""``datafile.cached``: a cache file read back while current, rebuilt and rewritten when not."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sortbot.datafile import cached


def _load(data: bytes, key: str) -> str | None:
    """As the real loaders do: None for a stale or damaged file."""
    try:
        head, _, body = data.decode().partition("\n")
    except UnicodeDecodeError:
        return None
    return body if head == key else None


def _dump(value: str, key: str) -> bytes:
    return f"{key}\n{value}".encode()


def test_a_cache_is_built_once_and_read_back_while_its_key_holds(tmp_path: Path) -> None:
    path = tmp_path / "sub" / "thing.cache"
    built: list[str] = []

    def build() -> str:
        built.append("x")
        return f"value {len(built)}"

    assert cached(path, "k1", _load, build, _dump) == "value 1"
    assert path.read_bytes().endswith(b"\nvalue 1")  # written, its folder made
    assert cached(path, "k1", _load, build, _dump) == "value 1" and len(built) == 1
    assert cached(path, "k2", _load, build, _dump) == "value 2"  # stale: built again
    path.write_bytes(b"\xff damaged")
    assert cached(path, "k2", _load, build, _dump) == "value 3"  # damaged: built again
    assert [p.name for p in path.parent.iterdir()] == ["thing.cache"]  # no temporary left


def test_without_a_writable_cache_folder_it_still_builds(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert cached(blocker / "thing.cache", "k", _load, lambda: "v", _dump) == "v"


def test_a_changed_builder_does_not_read_an_older_builders_file(tmp_path: Path) -> None:
    # Two checkouts (or releases) sharing a cache folder: same data, same key, other code.
    path = tmp_path / "thing.cache"
    here = tmp_path / "builder_a.py"
    there = tmp_path / "builder_b.py"
    for module, text in (
        (here, "def build():\n    return 'old'\n"),
        (there, "def build():\n    return 'new'  # changed\n"),
    ):
        module.write_text(text)
    old_build: dict[str, Any] = {}
    new_build: dict[str, Any] = {}
    exec(compile(here.read_text(), str(here), "exec"), old_build)
    exec(compile(there.read_text(), str(there), "exec"), new_build)
    assert cached(path, "k", _load, old_build["build"], _dump) == "old"
    assert cached(path, "k", _load, new_build["build"], _dump) == "new"  # not 'old'
    assert cached(path, "k", _load, new_build["build"], _dump) == "new"
