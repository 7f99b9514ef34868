"""LZF decompression: round trips through a small reference compressor, and corrupt input."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sortbot.sensor.errors import SensorError
from sortbot.sensor.lzf import lzf_decompress
from tests.sensor.lzf_ref import lzf_compress


@given(st.binary(max_size=3000))
def test_round_trip_random(data: bytes) -> None:
    assert lzf_decompress(lzf_compress(data), len(data)) == data


@given(st.lists(st.sampled_from([b"ab", b"abc", b"\x00" * 7, b"xyz" * 40]), max_size=200))
def test_round_trip_repetitive(parts: list[bytes]) -> None:
    data = b"".join(parts)
    packed = lzf_compress(data)
    assert lzf_decompress(packed, len(data)) == data


def test_overlapping_reference_repeats_the_pattern() -> None:
    data = b"a" * 300
    assert len(lzf_compress(data)) < 10
    assert lzf_decompress(lzf_compress(data), 300) == data


@pytest.mark.parametrize(
    ("packed", "size", "problem"),
    [
        (bytes([5]) + b"ab", 6, "literal run"),
        (bytes([0x20, 0x05]), 3, "before the start"),
        (bytes([0xE0]), 10, "cut off"),
        (bytes([2]) + b"abc", 2, "more bytes"),
        (bytes([2]) + b"abc", 4, "header says 4"),
    ],
)
def test_corrupt_input_is_a_sensor_error(packed: bytes, size: int, problem: str) -> None:
    with pytest.raises(SensorError, match=problem):
        lzf_decompress(packed, size)


@given(st.binary(max_size=400), st.integers(min_value=0, max_value=2000))
def test_random_bytes_never_crash(packed: bytes, size: int) -> None:
    try:
        out = lzf_decompress(packed, size)
    except SensorError:
        return
    assert len(out) == size
