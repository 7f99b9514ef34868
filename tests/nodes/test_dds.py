"""The DDS bus: ROS 2 names, our bytes on the wire, QoS, bad samples dropped, two processes."""

from __future__ import annotations

import logging
import subprocess
import sys
import textwrap
import time
from typing import Any

import numpy as np
import pytest

from sortbot.nodes import topics as T
from sortbot.nodes.bus import Inbox
from sortbot.nodes.msgs import encode, robot, std
from sortbot.nodes.msgs.fields import fields
from tests.nodes.conftest import SAMPLES, needs_dds

pytestmark = needs_dds


def _drain(inbox: Inbox, want: int, timeout: float = 5.0) -> list[Any]:
    got: list[Any] = []
    end = time.monotonic() + timeout
    while len(got) < want and time.monotonic() < end:
        item = inbox.get(0.05)
        if item is not None:
            handler, msg = item
            handler(msg)
            got.append(msg)
    return got


@pytest.fixture(scope="module")
def buses() -> Any:
    from sortbot.nodes.dds import DdsBus

    a, b = DdsBus(), DdsBus()
    yield a, b
    a.close()
    b.close()


def _plain(cls: type, msg: Any) -> Any:
    """``msg`` as an instance of the carrier's IDL type, field by field."""
    from sortbot.nodes.dds import carrier

    values = {}
    for f in fields(cls):
        v = getattr(msg, f.name)
        if f.blob:
            v = list(v)
        elif f.nested is not None:
            v = [_plain(f.nested, x) for x in v] if f.count is not None else _plain(f.nested, v)
        elif f.count is not None:
            v = list(v)
        values[f.name] = v
    return carrier(cls)(**values)


@pytest.mark.parametrize("msg", SAMPLES, ids=lambda m: type(m).__name__)
def test_announced_type_serialises_like_our_codec(msg: Any) -> None:
    """cyclonedds' own serializer for the announced IDL type gives our bytes: the type that
    discovery announces is the layout we send."""
    from sortbot.nodes.dds import carrier

    cls = type(msg)
    theirs = carrier(cls).__idl__.serialize(_plain(cls, msg), use_version_2=False)
    ours = encode(msg)
    assert theirs.ljust(len(ours), b"\0")[: len(ours)] == ours


def test_ros2_names() -> None:
    from sortbot.nodes.dds import carrier

    assert T.SEMANTIC_MAP.dds_name == "rt/semantic_map"
    assert carrier(robot.SemanticMap).__idl_typename__ == "sortbot_msgs::msg::dds_::SemanticMap_"
    assert carrier(std.Image).__idl_typename__ == "sensor_msgs::msg::dds_::Image_"


def test_events_arrive_in_order(buses: Any) -> None:
    a, b = buses
    inbox = Inbox()
    b.subscribe(T.SPEECH_TO_TEXT, inbox, lambda m: None)
    pub = a.publisher(T.SPEECH_TO_TEXT)
    time.sleep(0.3)
    lines = [f"line {i}" for i in range(10)]
    for line in lines:
        pub.publish(std.String(line))
    assert [m.data for m in _drain(inbox, 10)] == lines


def test_latched_reaches_a_late_joiner(buses: Any) -> None:
    a, b = buses
    pub = a.publisher(T.OUTCOME)
    pub.publish(robot.Outcome(intention_id="old", status="done"))
    pub.publish(robot.Outcome(intention_id="latest", status="done"))
    time.sleep(0.2)
    inbox = Inbox()
    b.subscribe(T.OUTCOME, inbox, lambda m: None)
    assert [m.intention_id for m in _drain(inbox, 1)] == ["latest"]


def test_malformed_sample_is_dropped_with_a_log_line(
    buses: Any, caplog: pytest.LogCaptureFixture
) -> None:
    from sortbot.nodes.dds import carrier

    a, b = buses
    inbox = Inbox()
    b.subscribe(T.TEXT_TO_SPEECH, inbox, lambda m: None)
    pub = a.publisher(T.TEXT_TO_SPEECH)
    time.sleep(0.3)
    before = b.dropped
    raw = carrier(std.String)
    sample = object.__new__(raw)
    # Valid CDR (Cyclone itself refuses a truncated or overlong one) but not UTF-8.
    sample._raw = b"\x00\x01\x00\x00\x03\x00\x00\x00\xff\xfe\x00\x00"
    with caplog.at_level(logging.WARNING, logger="sortbot.nodes"):
        pub._writer.write(sample)
        pub.publish(std.String("still alive"))
        got = _drain(inbox, 1)
    assert [m.data for m in got] == ["still alive"]
    assert b.dropped == before + 1
    assert "dropped a malformed message on rt/text_to_speech" in caplog.text


def test_oversized_sample_is_dropped(buses: Any, caplog: pytest.LogCaptureFixture) -> None:
    from sortbot.nodes import dds

    _, b = buses
    with caplog.at_level(logging.WARNING, logger="sortbot.nodes"):
        assert b.accept(T.POINTS, b"\x00" * (dds.MAX_SAMPLE + 1)) is None
    assert "over" in caplog.text


CHILD = textwrap.dedent(
    """
    import sys, time
    import numpy as np
    from sortbot.nodes.dds import DdsBus
    from sortbot.nodes import topics as T
    from sortbot.nodes.convert import frame_to_msgs
    from sortbot.nodes.msgs import std
    from sortbot.sensor.frame import RGBDFrame
    bus = DdsBus()
    rng = np.random.default_rng(5)
    frame = RGBDFrame(rng.integers(0, 255, (480, 640, 3), dtype=np.uint8),
                      rng.random((480, 640), dtype=np.float32), np.eye(3))
    color, depth, info = frame_to_msgs(frame, std.Header.now("kinect"))
    pubs = [bus.publisher(t) for t in (T.COLOR, T.DEPTH, T.CAMERA_INFO)]
    end = time.monotonic() + 8
    while time.monotonic() < end and sys.stdin.readline():
        for p, m in zip(pubs, (color, depth, info)):
            p.publish(m)
    """
)


@pytest.mark.slow
def test_rgbd_frame_between_two_processes(buses: Any) -> None:
    from sortbot.nodes.convert import msgs_to_frame

    _, b = buses
    inbox = Inbox()
    got: dict[str, Any] = {}
    for t in (T.COLOR, T.DEPTH, T.CAMERA_INFO):
        b.subscribe(t, inbox, lambda m, name=t.name: got.__setitem__(name, m))
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD], stdin=subprocess.PIPE, text=True, stderr=subprocess.PIPE
    )
    try:
        end = time.monotonic() + 20
        assert child.stdin is not None
        while len(got) < 3 and time.monotonic() < end:
            child.stdin.write("go\n")
            child.stdin.flush()
            for _ in range(10):
                item = inbox.get(0.05)
                if item is not None:
                    item[0](item[1])
        assert len(got) == 3, "no frame arrived from the other process"
        frame = msgs_to_frame(got[T.COLOR.name], got[T.DEPTH.name], got[T.CAMERA_INFO.name], None)
        rng = np.random.default_rng(5)
        assert np.array_equal(frame.rgb, rng.integers(0, 255, (480, 640, 3), dtype=np.uint8))
        assert np.array_equal(frame.depth, rng.random((480, 640), dtype=np.float32))
    finally:
        child.kill()
        child.wait(5)
