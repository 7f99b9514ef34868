"""``datafile.cached``: a cache file read back while current, rebuilt and rewritten when not."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sortbot.datafile import KEPT_CACHES, cached, keyed_path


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
    (written,) = path.parent.iterdir()  # its folder made, no temporary left
    assert written.name.startswith("thing-") and written.suffix == ".cache"
    assert written.read_bytes().endswith(b"\nvalue 1")
    assert cached(path, "k1", _load, build, _dump) == "value 1" and len(built) == 1
    assert cached(path, "k2", _load, build, _dump) == "value 2"  # another key: built
    written.write_bytes(b"\xff damaged")
    assert cached(path, "k1", _load, build, _dump) == "value 3"  # damaged: built again
    assert not any(p.name.startswith(".") for p in path.parent.iterdir())


def test_two_keys_sharing_a_folder_keep_a_file_each(tmp_path: Path) -> None:
    # two checkouts of other versions, started in turn, never rebuild for each other
    path = tmp_path / "thing.cache"
    built: list[str] = []

    def build() -> str:
        built.append("x")
        return f"value {len(built)}"

    for _ in range(3):
        cached(path, "a", _load, build, _dump)
        cached(path, "b", _load, build, _dump)
    assert built == ["x", "x"]


def test_old_cache_files_are_removed_beyond_the_kept_number(tmp_path: Path) -> None:
    path = tmp_path / "thing.cache"
    path.write_text("the one file of an older release")
    for k in range(KEPT_CACHES + 3):
        cached(path, f"k{k}", _load, lambda: "v", _dump)
    kept = sorted(p.name for p in tmp_path.iterdir())
    assert len(kept) == KEPT_CACHES and not path.exists()
    assert (
        keyed_path(path, "x") != keyed_path(path, "y") and keyed_path(path, "x").parent == tmp_path
    )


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
