"""Sorted string tables kept in a cache file and read in place (CC-CEDICT's index, Cilin).

A :class:`Table` is sorted UTF-8 keys with a value each: two blobs in one buffer and their end
offsets. Nothing is split or copied at load: the buffer is the cache file's bytes, and a lookup
binary-searches the keys (UTF-8 byte order is code point order). A cache file is a magic line, a
JSON header (the source's key and each table's sizes) and the tables' blobs and offsets.
"""

from __future__ import annotations

import array
import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Table:
    """Sorted UTF-8 keys with a value each, in one buffer (see the module's docstring)."""

    buf: bytes
    key_at: int  # where the key blob starts in buf
    key_ends: Sequence[int]  # end of each key, from key_at
    value_at: int
    value_ends: Sequence[int]

    @classmethod
    def of(cls, rows: dict[str, str]) -> Table:
        encoded = sorted((k.encode("utf-8"), v.encode("utf-8")) for k, v in rows.items())
        key_ends, value_ends = array.array("I"), array.array("I")
        at = 0
        for k, _ in encoded:
            at += len(k)
            key_ends.append(at)
        at = 0
        for _, v in encoded:
            at += len(v)
            value_ends.append(at)
        keys = b"".join(k for k, _ in encoded)
        return cls(keys + b"".join(v for _, v in encoded), 0, key_ends, len(keys), value_ends)

    def __len__(self) -> int:
        return len(self.key_ends)

    def blobs(self) -> tuple[bytes, bytes]:
        """The key and the value blob."""
        key_size = self.key_ends[-1] if len(self) else 0
        value_size = self.value_ends[-1] if len(self) else 0
        return (
            bytes(self.buf[self.key_at : self.key_at + key_size]),
            bytes(self.buf[self.value_at : self.value_at + value_size]),
        )

    def get(self, key: str) -> str | None:
        """The value of ``key``, or None.

        >>> t = Table.of({"b": "2", "a": "1"})
        >>> t.get("b"), t.get("c")
        ('2', None)
        """
        target = key.encode("utf-8")
        ends, buf, base = self.key_ends, self.buf, self.key_at
        lo, hi = 0, len(ends)
        while lo < hi:
            mid = (lo + hi) // 2
            found = buf[base + (ends[mid - 1] if mid else 0) : base + ends[mid]]
            if found == target:
                vends, vbase = self.value_ends, self.value_at
                value = buf[vbase + (vends[mid - 1] if mid else 0) : vbase + vends[mid]]
                return value.decode("utf-8")
            if found < target:
                lo = mid + 1
            else:
                hi = mid
        return None


def dump_tables(magic: bytes, key: str, tables: Sequence[Table]) -> bytes:
    """A cache file holding ``tables``, made from the source named by ``key``."""
    blobs = [t.blobs() for t in tables]
    sizes = [[len(k), len(v), len(t)] for t, (k, v) in zip(tables, blobs, strict=True)]
    head = json.dumps({"key": key, "sizes": sizes}).encode("utf-8")
    body = b"".join(
        k + v + array.array("I", t.key_ends).tobytes() + array.array("I", t.value_ends).tobytes()
        for t, (k, v) in zip(tables, blobs, strict=True)
    )
    return magic + f"{len(head)}\n".encode() + head + body


def load_tables(data: bytes, magic: bytes, key: str, count: int) -> list[Table] | None:
    """The ``count`` tables of a cache file, read in place; ``None`` when it is stale (another
    ``key``) or damaged (it is then rebuilt).

    >>> data = dump_tables(b"m\\n", "k1", [Table.of({"a": "1"})])
    >>> [t.get("a") for t in load_tables(data, b"m\\n", "k1", 1)]
    ['1']
    >>> load_tables(data, b"m\\n", "k2", 1) is None, load_tables(data[:-1], b"m\\n", "k1", 1)
    (True, None)
    """
    try:
        if data[: len(magic)] != magic:
            return None
        newline = data.find(b"\n", len(magic))
        head_size = int(data[len(magic) : newline])
        at = newline + 1 + head_size
        header: dict[str, Any] = json.loads(data[newline + 1 : at])
        if header.get("key") != key:
            return None
        view = memoryview(data)
        tables = []
        for key_size, value_size, rows in header["sizes"]:
            key_at, value_at = at, at + key_size
            at = value_at + value_size
            key_ends = view[at : at + 4 * rows].cast("I")
            value_ends = view[at + 4 * rows : at + 8 * rows].cast("I")
            at += 8 * rows
            if len(value_ends) != rows or (rows and key_ends[-1] != key_size):
                return None
            if rows and value_ends[-1] != value_size:
                return None
            tables.append(Table(data, key_at, key_ends, value_at, value_ends))
        if at != len(data) or len(tables) != count:
            return None
        return tables
    except (ValueError, KeyError, TypeError, IndexError):
        return None
