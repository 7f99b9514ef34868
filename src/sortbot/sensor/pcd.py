"""PCD files (PCL's point-cloud format): read ascii, binary and binary_compressed; write.

Fields ``x y z`` are required; ``rgb`` or ``rgba`` (packed 0xAARRGGBB in 4 bytes, stored by PCL
as a float or an unsigned int) is optional; other fields are skipped. An organized cloud
(HEIGHT > 1) comes back as (H, W, 3); an unorganized one as (N, 3). Invalid points are NaN.
A malformed, truncated or corrupt file is a :class:`SensorError` naming the problem.
"""

from __future__ import annotations

import os
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from sortbot.datafile import read_bytes_capped, write_bytes_atomic
from sortbot.sensor.errors import SensorError
from sortbot.sensor.lzf import lzf_decompress

#: Refuse headers that claim more points than this (a corrupt header must not allocate GBs).
MAX_POINTS = 50_000_000
#: Largest PCD file read (a 640x480 Kinect cloud in ascii is about 15 MB).
MAX_PCD_BYTES = 512 * 1024 * 1024
_TYPES = {("F", 4): "<f4", ("F", 8): "<f8"} | {
    (t, s): f"<{t.lower()}{s}" for t in ("U", "I") for s in (1, 2, 4, 8)
}
_KEYS = ("VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS")


@dataclass(frozen=True, eq=False)
class PointCloud:
    """``xyz`` float32 (H, W, 3) or (N, 3), NaN where invalid; ``rgb`` uint8 of the same shape."""

    xyz: npt.NDArray[np.float32]
    rgb: npt.NDArray[np.uint8] | None = None

    def __post_init__(self) -> None:
        if self.xyz.ndim not in (2, 3) or self.xyz.shape[-1] != 3:
            raise SensorError(f"xyz must be (N, 3) or (H, W, 3), got {self.xyz.shape}")
        if self.rgb is not None and self.rgb.shape != self.xyz.shape:
            raise SensorError(f"rgb shape {self.rgb.shape} != xyz shape {self.xyz.shape}")

    @property
    def organized(self) -> bool:
        return self.xyz.ndim == 3


@dataclass(frozen=True)
class _Header:
    fields: tuple[str, ...]
    dtypes: tuple[str, ...]
    counts: tuple[int, ...]
    width: int
    height: int
    points: int
    data: str


def _parse_header(raw: bytes, source: str) -> tuple[_Header, int]:
    """Parse the text header; returns it and the offset where the data starts."""
    values: dict[str, list[str]] = {}
    pos = 0
    while True:
        end = raw.find(b"\n", pos)
        if end < 0:
            raise SensorError(f"{source}: PCD header has no DATA line (file truncated?)")
        try:
            line = raw[pos:end].decode("ascii").strip()
        except UnicodeDecodeError:
            raise SensorError(f"{source}: not a PCD file (binary bytes in the header)") from None
        pos = end + 1
        if not line or line.startswith("#"):
            continue
        key, *rest = line.split()
        if key == "DATA":
            if len(rest) != 1 or rest[0] not in ("ascii", "binary", "binary_compressed"):
                raise SensorError(f"{source}: unsupported PCD DATA encoding {' '.join(rest)!r}")
            values["DATA"] = rest
            break
        if key not in _KEYS:
            raise SensorError(f"{source}: not a PCD file (unknown header line {line[:40]!r})")
        values[key] = rest
        if pos > 64 * 1024:
            raise SensorError(f"{source}: PCD header longer than 64 KiB")
    return _check_header(values, source), pos


def _ints(values: dict[str, list[str]], key: str, source: str) -> list[int]:
    try:
        return [int(v) for v in values[key]]
    except KeyError:
        raise SensorError(f"{source}: PCD header lacks {key}") from None
    except ValueError:
        raise SensorError(f"{source}: PCD header {key} is not integers: {values[key]}") from None


def _check_header(values: dict[str, list[str]], source: str) -> _Header:
    fields = values.get("FIELDS")
    if not fields:
        raise SensorError(f"{source}: PCD header lacks FIELDS")
    sizes = _ints(values, "SIZE", source)
    types = values.get("TYPE")
    if types is None:
        raise SensorError(f"{source}: PCD header lacks TYPE")
    counts = _ints(values, "COUNT", source) if "COUNT" in values else [1] * len(fields)
    if not len(fields) == len(sizes) == len(types) == len(counts):
        raise SensorError(f"{source}: PCD header FIELDS/SIZE/TYPE/COUNT lengths differ")
    dtypes = []
    for name, t, s, c in zip(fields, types, sizes, counts, strict=True):
        if (t, s) not in _TYPES:
            raise SensorError(f"{source}: field {name!r} has unsupported TYPE {t} SIZE {s}")
        if not 1 <= c <= 1024:
            raise SensorError(f"{source}: field {name!r} has bad COUNT {c}")
        dtypes.append(_TYPES[(t, s)])
    for need in ("x", "y", "z"):
        if need not in fields:
            raise SensorError(f"{source}: PCD has no {need!r} field (fields: {' '.join(fields)})")
    (width,) = _ints(values, "WIDTH", source)[:1] or [-1]
    (height,) = _ints(values, "HEIGHT", source)[:1] or [-1]
    points = _ints(values, "POINTS", source)[0] if "POINTS" in values else width * height
    if width < 0 or height < 0 or points < 0:
        raise SensorError(f"{source}: PCD header has negative WIDTH/HEIGHT/POINTS")
    if width * height != points:
        raise SensorError(f"{source}: PCD WIDTH*HEIGHT = {width * height} but POINTS = {points}")
    if points > MAX_POINTS:
        raise SensorError(f"{source}: PCD claims {points} points (more than {MAX_POINTS})")
    return _Header(
        tuple(fields), tuple(dtypes), tuple(counts), width, height, points, values["DATA"][0]
    )


def _record_dtype(h: _Header) -> np.dtype[np.void]:
    names = [f if f not in ("_", "") else f"_pad{i}" for i, f in enumerate(h.fields)]
    if len(set(names)) != len(names):
        raise SensorError("PCD header repeats a field name")
    return np.dtype(
        [
            (n, d, (c,)) if c > 1 else (n, d)
            for n, d, c in zip(names, h.dtypes, h.counts, strict=True)
        ]
    )


def _column(col: npt.NDArray[np.generic]) -> npt.NDArray[np.generic]:
    return col[:, 0] if col.ndim == 2 else col


def _to_cloud(cols: dict[str, npt.NDArray[np.generic]], h: _Header, source: str) -> PointCloud:
    xyz = np.stack([_column(cols[k]).astype(np.float32) for k in ("x", "y", "z")], axis=-1)
    rgb = None
    key = "rgb" if "rgb" in cols else "rgba" if "rgba" in cols else None
    if key is not None:
        packed = np.ascontiguousarray(_column(cols[key]))
        if packed.dtype.itemsize != 4:
            raise SensorError(f"{source}: field {key!r} must be 4 bytes (packed 0xAARRGGBB)")
        u = packed.view(np.uint32)
        rgb = np.stack(((u >> 16) & 255, (u >> 8) & 255, u & 255), axis=-1).astype(np.uint8)
    if h.height > 1:
        xyz = xyz.reshape(h.height, h.width, 3)
        rgb = rgb.reshape(h.height, h.width, 3) if rgb is not None else None
    return PointCloud(xyz=xyz, rgb=rgb)


def parse_pcd(raw: bytes, source: str = "<pcd>") -> PointCloud:
    """Parse the bytes of a PCD file."""
    h, start = _parse_header(raw, source)
    rec = _record_dtype(h)
    body = memoryview(raw)[start:]
    n = h.points
    if h.data == "binary":
        need = n * rec.itemsize
        if len(body) < need:
            raise SensorError(f"{source}: PCD data truncated ({len(body)} of {need} bytes)")
        arr = np.frombuffer(body[:need], dtype=rec, count=n)
        cols = {name: arr[name] for name in rec.names or ()}
    elif h.data == "binary_compressed":
        if len(body) < 8:
            raise SensorError(f"{source}: PCD compressed data truncated (no size words)")
        csize, usize = struct.unpack("<II", body[:8])
        if len(body) - 8 < csize:
            raise SensorError(
                f"{source}: PCD compressed data truncated ({len(body) - 8} of {csize} bytes)"
            )
        if usize > 100 * csize + 64:  # LZF expands at most ~88x: the sizes are corrupt
            raise SensorError(f"{source}: PCD compressed sizes are corrupt ({csize} -> {usize})")
        if usize != n * rec.itemsize:
            raise SensorError(
                f"{source}: PCD uncompressed size {usize} != {n} points x {rec.itemsize} bytes"
            )
        try:
            data = lzf_decompress(bytes(body[8 : 8 + csize]), usize) if usize else b""
        except SensorError as err:
            raise SensorError(f"{source}: {err}") from None
        cols, off = {}, 0
        for name in rec.names or ():  # field-major: all x, then all y, ...
            ft = rec[name]
            size = n * ft.itemsize
            cols[name] = np.frombuffer(data, dtype=ft, count=n, offset=off)
            off += size
    else:
        cols = _parse_ascii(bytes(body), h, rec, source)
    return _to_cloud(cols, h, source)


def _parse_ascii(
    body: bytes, h: _Header, rec: np.dtype[np.void], source: str
) -> dict[str, npt.NDArray[np.generic]]:
    per_point = sum(h.counts)
    need = h.points * per_point
    try:
        values = np.array(body.split()[:need], dtype=np.float64)
    except (ValueError, UnicodeDecodeError):
        raise SensorError(f"{source}: PCD ascii data has a value that is not a number") from None
    if values.size < need:
        raise SensorError(f"{source}: PCD ascii data truncated ({values.size} of {need} values)")
    table = values.reshape(h.points, per_point)
    cols: dict[str, npt.NDArray[np.generic]] = {}
    col = 0
    for name, dt, c in zip(rec.names or (), h.dtypes, h.counts, strict=True):
        part = table[:, col : col + c]
        col += c
        if not dt.startswith("<f"):  # integers (e.g. packed rgba) are exact in float64
            part = np.nan_to_num(part, nan=0.0, posinf=0.0, neginf=0.0)
            info = np.iinfo(dt)
            part = np.clip(part, info.min, info.max)
        vals = part.astype(dt)
        cols[name] = vals[:, 0] if c == 1 else vals
    return cols


def read_pcd(path: str | os.PathLike[str]) -> PointCloud:
    """Read a PCD file (ascii, binary or binary_compressed)."""
    p = Path(path)
    return parse_pcd(read_bytes_capped(p, MAX_PCD_BYTES, "PCD file", SensorError), source=str(p))


def format_pcd(
    xyz: npt.ArrayLike, rgb: npt.ArrayLike | None = None, *, binary: bool = True
) -> bytes:
    """PCD bytes for a cloud (x y z rgba as F F F U); (H, W, 3) is written organized."""
    pts = np.asarray(xyz, dtype=np.float32)
    if pts.ndim not in (2, 3) or pts.shape[-1] != 3:
        raise SensorError(f"xyz must be (N, 3) or (H, W, 3), got {pts.shape}")
    height, width = (pts.shape[0], pts.shape[1]) if pts.ndim == 3 else (1, pts.shape[0])
    flat = pts.reshape(-1, 3)
    if rgb is None:
        col = np.full(flat.shape, 255, dtype=np.uint32)
    else:
        c = np.asarray(rgb)
        if c.shape != pts.shape:
            raise SensorError(f"rgb shape {c.shape} != xyz shape {pts.shape}")
        col = c.reshape(-1, 3).astype(np.uint32)
    packed = (255 << 24) | (col[:, 0] << 16) | (col[:, 1] << 8) | col[:, 2]
    header = (
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgba\n"
        "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
        f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {width * height}\n"
        f"DATA {'binary' if binary else 'ascii'}\n"
    ).encode("ascii")
    if binary:
        rec = np.empty(flat.shape[0], dtype=[("xyz", "<f4", (3,)), ("rgba", "<u4")])
        rec["xyz"] = flat
        rec["rgba"] = packed
        return header + rec.tobytes()
    lines = [
        f"{x:.9g} {y:.9g} {z:.9g} {int(c)}"
        for (x, y, z), c in zip(flat.tolist(), packed.tolist(), strict=True)
    ]
    return header + ("\n".join(lines) + "\n").encode("ascii")


def write_pcd(
    path: str | os.PathLike[str],
    xyz: npt.ArrayLike,
    rgb: npt.ArrayLike | None = None,
    binary: bool = True,
) -> None:
    """Write a PCD file atomically (binary by default; ``binary=False`` for ascii)."""
    p = Path(path)
    try:
        write_bytes_atomic(p, format_pcd(xyz, rgb, binary=binary))
    except OSError as err:
        raise SensorError(f"{p}: cannot write ({err.strerror or err})") from None
