"""Plain CDR (XCDR1, little endian), as the ROS 2 DDS RMWs put messages on the wire.

Each field is aligned to its own size from the start of the payload (after the 4-byte
encapsulation header); strings are a uint32 length counting the closing NUL; sequences are a
uint32 count and the elements. ``uint8[]`` fields carried as ``bytes`` (images, clouds) and
numeric arrays are copied as one block, not element by element: that is the fast path.

>>> from sortbot.nodes.msgs.std import String
>>> encode(String("hi")).hex()
'0001000003000000686900'
>>> decode(String, encode(String("hi")))
String(data='hi')
"""

from __future__ import annotations

import struct
from typing import Any, TypeVar

import numpy as np

from sortbot.nodes.errors import NodesError
from sortbot.nodes.msgs.fields import STRUCT, Field, fields, typename

HEADER = b"\x00\x01\x00\x00"  # CDR_LE: what ROS 2 writes (and expects)
HEADERS = (HEADER, b"\x00\x00\x00\x00")  # little and big endian; only little is decoded
#: No message of ours needs more; a longer one is refused before it is parsed.
MAX_MESSAGE = 64 * 1024 * 1024

_U32 = struct.Struct("<I")
_NUMPY = {
    "bool": "?",
    "byte": "u1",
    "char": "u1",
    "int8": "i1",
    "uint8": "u1",
    "int16": "<i2",
    "uint16": "<u2",
    "int32": "<i4",
    "uint32": "<u4",
    "int64": "<i8",
    "uint64": "<u8",
    "float32": "<f4",
    "float64": "<f8",
}

M = TypeVar("M")


def encode(msg: Any) -> bytes:
    """A message as CDR bytes, header included."""
    out = bytearray(HEADER)
    _put(out, msg)
    return bytes(out)


def decode(cls: type[M], data: bytes | bytearray | memoryview) -> M:
    """CDR bytes (header included) as a message of ``cls``; NodesError("codec") if they are not."""
    view = memoryview(data).cast("B")
    if len(view) > MAX_MESSAGE:
        raise NodesError("codec", f"{typename(cls)}: {len(view)} bytes is over the limit")
    if len(view) < 4 or bytes(view[:4]) != HEADER:
        raise NodesError("codec", f"{typename(cls)}: not a little-endian CDR payload")
    try:
        msg, _ = _get(cls, view[4:], 0)
    except (struct.error, ValueError, IndexError, UnicodeDecodeError, TypeError) as err:
        raise NodesError("codec", f"{typename(cls)}: malformed payload ({err})") from None
    return msg


def _pad(out: bytearray, size: int) -> None:
    rem = (len(out) - 4) % size
    if rem:
        out += b"\x00" * (size - rem)


def _put_string(out: bytearray, text: str) -> None:
    raw = text.encode("utf-8")
    _pad(out, 4)
    out += _U32.pack(len(raw) + 1)
    out += raw
    out += b"\x00"


def _put_prims(out: bytearray, kind: str, values: Any) -> None:
    if kind == "string":
        for v in values:
            _put_string(out, v)
        return
    size = STRUCT[kind][1]
    if len(values):
        _pad(out, size)
        out += np.asarray(values, dtype=_NUMPY[kind]).tobytes()


def _put(out: bytearray, msg: Any) -> None:
    for f in fields(type(msg)):
        value = getattr(msg, f.name)
        if f.blob:
            _pad(out, 4)
            out += _U32.pack(len(value))
            out += value
        elif f.prim is not None:
            kind = f.prim.kind
            if f.count is None:
                if kind == "string":
                    _put_string(out, value)
                else:
                    fmt, size = STRUCT[kind]
                    _pad(out, size)
                    out += struct.pack("<" + fmt, value)
            else:
                _check_count(msg, f, len(value))
                if f.count == 0:
                    _pad(out, 4)
                    out += _U32.pack(len(value))
                _put_prims(out, kind, value)
        elif f.count is None:
            _put(out, value)
        else:
            _check_count(msg, f, len(value))
            if f.count == 0:
                _pad(out, 4)
                out += _U32.pack(len(value))
            for item in value:
                _put(out, item)


def _check_count(msg: Any, f: Field, n: int) -> None:
    if f.count and n != f.count:
        raise NodesError("codec", f"{typename(type(msg))}.{f.name}: {n} values, not {f.count}")


def _align(pos: int, size: int) -> int:
    return pos + (-pos % size)


def _get_u32(view: memoryview, pos: int) -> tuple[int, int]:
    pos = _align(pos, 4)
    return _U32.unpack_from(view, pos)[0], pos + 4


def _get_count(view: memoryview, pos: int, width: int) -> tuple[int, int]:
    n, pos = _get_u32(view, pos)
    if n * width > len(view) - pos:
        raise ValueError(f"a sequence of {n} elements runs past the end")
    return n, pos


def _get_string(view: memoryview, pos: int) -> tuple[str, int]:
    n, pos = _get_count(view, pos, 1)
    if n == 0:  # some writers send an empty string as no bytes at all
        return "", pos
    raw = bytes(view[pos : pos + n])
    if raw[-1:] != b"\x00":
        raise ValueError("a string without its closing NUL")
    return raw[:-1].decode("utf-8"), pos + n


def _get_prims(view: memoryview, pos: int, kind: str, n: int) -> tuple[tuple[Any, ...], int]:
    if kind == "string":
        out = []
        for _ in range(n):
            s, pos = _get_string(view, pos)
            out.append(s)
        return tuple(out), pos
    _, size = STRUCT[kind]
    if n == 0:
        return (), pos
    pos = _align(pos, size)
    end = pos + n * size
    if end > len(view):
        raise ValueError(f"{n} {kind} values run past the end")
    arr = np.frombuffer(view[pos:end], dtype=_NUMPY[kind])
    return tuple(arr.tolist()), end


def _get(cls: type[M], view: memoryview, pos: int) -> tuple[M, int]:
    values: dict[str, Any] = {}
    for f in fields(cls):
        if f.blob:
            n, pos = _get_count(view, pos, 1)
            values[f.name] = bytes(view[pos : pos + n])
            pos += n
        elif f.prim is not None:
            kind = f.prim.kind
            if f.count is None:
                if kind == "string":
                    values[f.name], pos = _get_string(view, pos)
                else:
                    fmt, size = STRUCT[kind]
                    pos = _align(pos, size)
                    values[f.name] = struct.unpack_from("<" + fmt, view, pos)[0]
                    pos += size
            else:
                n = f.count
                if n == 0:
                    n, pos = _get_count(view, pos, 1 if kind == "string" else STRUCT[kind][1])
                values[f.name], pos = _get_prims(view, pos, kind, n)
        else:
            if f.count is None:
                values[f.name], pos = _get(f.message, view, pos)
            else:
                n = f.count
                if n == 0:
                    n, pos = _get_count(view, pos, 1)
                items: list[Any] = []
                for _ in range(n):
                    item: Any
                    item, pos = _get(f.message, view, pos)
                    items.append(item)
                values[f.name] = tuple(items)
    return cls(**values), pos
