"""Every message type, byte for byte against rosbags' ROS 2 CDR serialisation."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sortbot.nodes.errors import NodesError
from sortbot.nodes.msgs import TYPES, decode, definition, encode, robot, std, typename
from sortbot.nodes.msgs.fields import fields

rosbags = pytest.importorskip("rosbags.typesys", reason="rosbags is in the dev extra")
ROOT = Path(__file__).resolve().parents[2]


def _typestore() -> Any:
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    defs: dict[str, Any] = {}
    for path in sorted((ROOT / "sortbot_msgs" / "msg").glob("*.msg")):
        defs.update(get_types_from_msg(path.read_text(), f"sortbot_msgs/msg/{path.stem}"))
    store.register(defs)
    return store


STORE = _typestore()

_NP = {"float64": np.float64, "uint32": np.uint32, "uint8": np.uint8}


def _to_rosbags(msg: Any) -> Any:
    values: dict[str, Any] = {}
    for f in fields(type(msg)):
        v = getattr(msg, f.name)
        if f.blob:
            values[f.name] = np.frombuffer(v, dtype=np.uint8)
        elif f.nested is not None:
            values[f.name] = [_to_rosbags(x) for x in v] if f.count is not None else _to_rosbags(v)
        elif f.count is not None and f.prim is not None and f.prim.kind != "string":
            values[f.name] = np.asarray(v, dtype=_NP[f.prim.kind])
        elif f.count is not None:
            values[f.name] = list(v)
        else:
            values[f.name] = v
    return STORE.types[typename(type(msg))](**values)


def _header(frame: str = "robot") -> std.Header:
    return std.Header(std.Time(1_765_000_000, 123_456_789), frame)


def _trajectory() -> std.JointTrajectory:
    point = std.JointTrajectoryPoint(
        (0.1, -0.2, 0.3), (0.0, 0.5, -0.5), (), (), std.Duration.of(0.25)
    )
    return std.JointTrajectory(_header("base"), ("j1", "j2", "j3"), (point, point))


def _intention() -> robot.Intention:
    act = robot.Action("move", std.Point(0.42, -0.08, 0.79))
    return robot.Intention(_header(), "i-7f", 3, "sort", (4, 5), 7, (act, robot.Action("open")))


SAMPLES: list[Any] = [
    std.String("put the two small green apples into the right basket"),
    std.String("把两个小青苹果放到右边的篮子里"),
    std.String(""),
    _header(),
    std.Image(_header("kinect"), 2, 3, "rgb8", 0, 9, bytes(range(18))),
    std.Image(
        _header("kinect"), 1, 2, "32FC1", 0, 8, np.array([0.5, 1.5], dtype=np.float32).tobytes()
    ),
    std.CameraInfo(
        _header("kinect"), 480, 640, "plumb_bob", (0.0,) * 5, (525.0,) * 9, (1.0,) * 9, (2.0,) * 12
    ),
    std.PointCloud2(
        _header("kinect"),
        1,
        2,
        (std.PointField("x", 0, 7, 1), std.PointField("rgb", 12, 7, 1)),
        False,
        16,
        32,
        bytes(range(32)),
        True,
    ),
    std.JointState(_header(), ("j1", "j2"), (0.5, -1.0), (0.0, 0.1), ()),
    _trajectory(),
    robot.SemanticObject(4, "apple", "green", "sphere", std.Point(0.38, -0.08, 0.69), 0.065),
    robot.SemanticMap(
        _header(),
        2,
        (
            robot.SemanticObject(1, "apple", "red", "sphere", std.Point(0.42, 0.05, 0.7), 0.09),
            robot.SemanticObject(
                6, "basket", "brown", "box", std.Point(0.1, 0.45, 0.65), 0.3, container=0
            ),
        ),
    ),
    _intention(),
    robot.Reply(_header(), "I want apples", "", "How many?", "ask", ("Obj_qty",)),
    robot.Reply(_header(), "yes", "", "Okay.", "execute", (), (_intention(),)),
    robot.Reply(_header(), "", "outcome", "There are two.", "inform", (), (), True, 2, ()),
    robot.Outcome(
        _header(),
        "i-7f",
        "done",
        (robot.ObjectOutcome(4, True, 7), robot.ObjectOutcome(5, False, 0, "slipped", "it fell")),
        (3,),
        "done",
    ),
    robot.CameraMount(_header(), 0.6, 0.1, 0.2, 1.1),
    robot.ControlSequence(
        _header(),
        "i-7f",
        1,
        (
            robot.ControlStep("approach", _trajectory()),
            robot.ControlStep("close", gripper="close", object_id=4, width=0.06),
        ),
    ),
    robot.Action("home", std.Point(0.2, 0.0, 0.9)),
    robot.ObjectOutcome(4, True, 7),
    robot.ControlStep("open", gripper="open"),
    robot.ArmStatus(_header(), "i-7f", 1, 3, "failed", "collision", "the arm touched the table"),
]


def test_every_type_has_a_sample() -> None:
    sampled = {typename(type(s)) for s in SAMPLES}
    nested = {robot.Action, robot.ObjectOutcome, robot.ControlStep}  # inside the samples above
    assert set(TYPES) - {typename(c) for c in nested} <= sampled


@pytest.mark.parametrize("msg", SAMPLES, ids=lambda m: typename(type(m)).split("/")[-1])
def test_bytes_equal_rosbags(msg: Any) -> None:
    ours = encode(msg)
    theirs = bytes(STORE.serialize_cdr(_to_rosbags(msg), typename(type(msg))))
    assert ours == theirs
    assert decode(type(msg), theirs) == msg


@pytest.mark.parametrize("cls", robot.ALL, ids=lambda c: c.__name__)
def test_msg_files_are_the_python_definitions(cls: type) -> None:
    path = ROOT / "sortbot_msgs" / "msg" / f"{cls.__name__}.msg"
    assert path.read_text() == definition(cls)


def test_cmake_lists_every_message() -> None:
    cmake = (ROOT / "sortbot_msgs" / "CMakeLists.txt").read_text()
    for cls in robot.ALL:
        assert f'"msg/{cls.__name__}.msg"' in cmake


@pytest.mark.parametrize("cut", [0, 3, 5, 17, 40])
def test_truncated_payload_is_refused(cut: int) -> None:
    data = encode(_intention())
    with pytest.raises(NodesError) as err:
        decode(robot.Intention, data[:cut])
    assert err.value.kind == "codec"


def test_huge_count_is_refused_without_allocating() -> None:
    data = bytearray(encode(std.String("x")))
    data[4:8] = (2**31).to_bytes(4, "little")
    with pytest.raises(NodesError, match="runs past the end"):
        decode(std.String, bytes(data))


def test_wrong_fixed_array_length_is_refused() -> None:
    bad = dataclasses.replace(std.CameraInfo(), k=(1.0, 2.0))
    with pytest.raises(NodesError, match="k: 2 values, not 9"):
        encode(bad)
