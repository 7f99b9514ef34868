"""LZF decompression (the codec of PCL's ``binary_compressed`` PCD encoding).

The format is liblzf's: a control byte below 32 starts a literal run of ``ctrl + 1`` bytes;
otherwise its top three bits are a back-reference length (7 means "read one more byte") and its
low five bits plus the next byte are the distance back into the output. Corrupt input raises
:class:`~sortbot.sensor.errors.SensorError`; it never reads or writes out of bounds.

Pure Python with slice copies: ~0.2 s for a 640x480 frame, less than loading a compiled
numba kernel from its cache costs in a fresh process.

>>> lzf_decompress(bytes([2]) + b"abc" + bytes([0x20, 0x02]), 6)
b'abcabc'
"""

from __future__ import annotations

from sortbot.sensor.errors import SensorError

_ERRORS = {
    -1: "a literal run goes past the end of the compressed data",
    -2: "the data decompresses to more bytes than the header says",
    -3: "a back-reference points before the start of the output",
    -4: "a back-reference is cut off at the end of the compressed data",
}


def _decompress(data: bytes, out_len: int) -> bytes | int:
    """Decompress; returns the bytes, or a negative error code (a key of ``_ERRORS``)."""
    out = bytearray(out_len)
    n_in = len(data)
    ip = op = 0
    while ip < n_in:
        ctrl = data[ip]
        ip += 1
        if ctrl < 32:
            run = ctrl + 1
            if ip + run > n_in:
                return -1
            if op + run > out_len:
                return -2
            out[op : op + run] = data[ip : ip + run]
            ip += run
            op += run
            continue
        length = ctrl >> 5
        if ip >= n_in:
            return -4
        if length == 7:
            length += data[ip]
            ip += 1
            if ip >= n_in:
                return -4
        ref = op - ((ctrl & 0x1F) << 8) - data[ip] - 1
        ip += 1
        length += 2
        if ref < 0:
            return -3
        if op + length > out_len:
            return -2
        dist = op - ref
        if dist >= length:
            out[op : op + length] = out[ref : ref + length]
        else:  # repeat the last ``dist`` bytes
            pattern = out[ref:op]
            reps = -(-length // dist)
            out[op : op + length] = (pattern * reps)[:length]
        op += length
    return bytes(out[:op])


def lzf_decompress(data: bytes, out_len: int) -> bytes:
    """Decompress LZF ``data`` that must expand to exactly ``out_len`` bytes."""
    if out_len < 0:
        raise SensorError(f"LZF: negative output size {out_len}")
    res = _decompress(data, out_len)
    if isinstance(res, int):
        raise SensorError(f"LZF: corrupt data ({_ERRORS[res]})")
    result = res
    if len(result) != out_len:
        raise SensorError(f"LZF: data decompresses to {len(result)} bytes, header says {out_len}")
    return result
