"""PCD reading and writing: PCL's real Kinect files, round trips, and broken files."""

from __future__ import annotations

import contextlib
import struct
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from sortbot.sensor.errors import SensorError
from sortbot.sensor.pcd import format_pcd, parse_pcd, read_pcd, write_pcd
from tests.sensor.lzf_ref import lzf_compress

PCL_DATA = Path(__file__).parents[2] / "../shared/data/pcl"
MUG = PCL_DATA / "table_scene_mug_stereo_textured.pcd"
KINECT = PCL_DATA / "kinect_frame_20121214T142255.814212.pcd"
needs_data = pytest.mark.skipif(
    not MUG.exists(),
    reason="needs the PCL sample clouds in ../shared/data/pcl (next to the repository), absent here",
)

HEADER = (
    "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
    "WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n"
)


@needs_data
@pytest.mark.parametrize("path", [MUG, KINECT], ids=["mug", "kinect"])
def test_reads_real_binary_compressed_kinect_frames(path: Path) -> None:
    cloud = read_pcd(path)
    assert cloud.organized and cloud.xyz.shape == (480, 640, 3)
    assert cloud.rgb is not None and cloud.rgb.shape == (480, 640, 3)
    valid = np.isfinite(cloud.xyz[..., 2])
    assert 0.5 < valid.mean() < 1.0
    z = cloud.xyz[..., 2][valid]
    assert z.min() > 0.3 and z.max() < 4.0  # a Kinect's range, in metres
    # Organized: neighbouring pixels are neighbouring points (median gap of a few mm).
    gaps = np.linalg.norm(np.diff(cloud.xyz, axis=1), axis=-1)
    assert np.nanmedian(gaps) < 0.01
    assert 40 < cloud.rgb[valid].mean() < 220


@needs_data
def test_real_frame_survives_a_write_read_round_trip(tmp_path: Path) -> None:
    cloud = read_pcd(MUG)
    out = tmp_path / "copy.pcd"
    write_pcd(out, cloud.xyz, cloud.rgb)
    back = read_pcd(out)
    np.testing.assert_array_equal(back.xyz, cloud.xyz)
    assert back.rgb is not None and cloud.rgb is not None
    np.testing.assert_array_equal(back.rgb, cloud.rgb)


@needs_data
@pytest.mark.parametrize("cut", [10, 200, 300, 1000, 100_000, -1])
def test_truncated_real_file_is_a_sensor_error(cut: int) -> None:
    raw = MUG.read_bytes()
    start = raw.index(b"DATA binary_compressed\n") + 23
    (csize,) = struct.unpack("<I", raw[start : start + 4])
    end = start + 8 + csize  # PCL pads the file past the compressed data
    with pytest.raises(SensorError):
        parse_pcd(raw[: cut if cut > 0 else end + cut], "mug.pcd")


@needs_data
def test_corrupted_compressed_payload_is_a_sensor_error_or_a_cloud() -> None:
    raw = bytearray(MUG.read_bytes())
    start = raw.index(b"DATA binary_compressed\n") + 23 + 8
    rng = np.random.default_rng(0)
    for pos in rng.integers(start, len(raw), size=5):
        bad = bytearray(raw)
        bad[pos] ^= 0xFF
        try:
            cloud = parse_pcd(bytes(bad), "bad.pcd")
        except SensorError:
            continue
        assert cloud.xyz.shape == (480, 640, 3)


finite = st.floats(-10, 10, width=32, allow_nan=False)


@settings(max_examples=40, deadline=None)
@given(
    arrays(
        np.float32, st.tuples(st.integers(1, 5), st.integers(1, 6), st.just(3)), elements=finite
    ),
    st.booleans(),
)
def test_round_trip_organized(xyz: np.ndarray, binary: bool) -> None:
    rgb = (np.abs(xyz) * 25).astype(np.uint8)
    cloud = parse_pcd(format_pcd(xyz, rgb, binary=binary))
    expect_shape = xyz.shape if xyz.shape[0] > 1 else (xyz.shape[1], 3)
    assert cloud.xyz.shape == expect_shape
    np.testing.assert_array_equal(cloud.xyz.reshape(-1, 3), xyz.reshape(-1, 3))
    assert cloud.rgb is not None
    np.testing.assert_array_equal(cloud.rgb.reshape(-1, 3), rgb.reshape(-1, 3))


def test_nan_points_survive_ascii_and_binary() -> None:
    xyz = np.array([[0.1, 0.2, 0.3], [np.nan, np.nan, np.nan]], dtype=np.float32)
    for binary in (True, False):
        cloud = parse_pcd(format_pcd(xyz, binary=binary))
        assert np.isnan(cloud.xyz[1]).all() and cloud.xyz[0, 2] == np.float32(0.3)


def test_packed_float_rgb_field_binary() -> None:
    packed = np.array([(10 << 16) | (20 << 8) | 30], dtype=np.uint32).view(np.float32)
    body = np.array([1.0, 2.0, 3.0], dtype=np.float32).tobytes() + packed.tobytes()
    cloud = parse_pcd(HEADER.format(n=1, data="binary").encode() + body)
    assert cloud.xyz.tolist() == [[1.0, 2.0, 3.0]]
    assert cloud.rgb is not None and cloud.rgb.tolist() == [[10, 20, 30]]


def test_ascii_without_colour_and_extra_fields() -> None:
    text = (
        "VERSION .7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
        "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 9\n4 5 6 9\n"
    )
    cloud = parse_pcd(text.encode())
    assert cloud.rgb is None and cloud.xyz.tolist() == [[1, 2, 3], [4, 5, 6]]


def test_compressed_field_major_layout() -> None:
    n = 3
    xyz = np.arange(9, dtype=np.float32).reshape(n, 3)
    rgb = np.array([1, 2, 3], dtype=np.uint32).view(np.float32)
    payload = xyz[:, 0].tobytes() + xyz[:, 1].tobytes() + xyz[:, 2].tobytes() + rgb.tobytes()
    packed = lzf_compress(payload)
    raw = HEADER.format(n=n, data="binary_compressed").encode()
    raw += struct.pack("<II", len(packed), len(payload)) + packed
    cloud = parse_pcd(raw)
    np.testing.assert_array_equal(cloud.xyz, xyz)
    assert cloud.rgb is not None and cloud.rgb[:, 2].tolist() == [1, 2, 3]


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("hello\n", "unknown header line"),
        (
            "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2\n",
            "no 'z' field",
        ),
        (HEADER.format(n=2, data="ascii") + "1 2 3 4\n", "truncated"),
        (HEADER.format(n=1, data="binary") + "abc", "truncated"),
        (HEADER.format(n=1, data="binary_compressed") + "ab", "no size words"),
        (HEADER.format(n=1, data="ascii").replace("POINTS 1", "POINTS 2"), "WIDTH\\*HEIGHT"),
        (HEADER.format(n=1, data="lzma"), "unsupported PCD DATA"),
        (HEADER.format(n=1, data="ascii").replace("TYPE F F F F", "TYPE F F F X"), "unsupported"),
        (HEADER.format(n=1, data="ascii") + "1 2 x 4\n", "not a number"),
        (HEADER.format(n=10**9, data="binary"), "more than"),
        ("VERSION 0.7\nFIELDS x y z\n", "no DATA line"),
    ],
)
def test_malformed_files_name_the_problem(text: str, problem: str) -> None:
    with pytest.raises(SensorError, match=problem):
        parse_pcd(text.encode(), "f.pcd")


def test_compressed_sizes_that_cannot_be_are_refused() -> None:
    raw = HEADER.format(n=1000, data="binary_compressed").encode() + struct.pack("<II", 1, 16000)
    with pytest.raises(SensorError, match="corrupt"):
        parse_pcd(raw + b"\x00")


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=600))
def test_random_bytes_after_a_header_never_crash(body: bytes) -> None:
    for data in ("ascii", "binary", "binary_compressed"):
        with contextlib.suppress(SensorError):
            parse_pcd(HEADER.format(n=4, data=data).encode() + body)


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=300))
def test_random_bytes_never_crash(raw: bytes) -> None:
    with contextlib.suppress(SensorError):
        parse_pcd(raw)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(SensorError, match="no such file"):
        read_pcd(tmp_path / "none.pcd")
