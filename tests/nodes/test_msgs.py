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
from tests.nodes.conftest import SAMPLES, intention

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
    data = encode(intention())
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


def test_a_reply_carries_its_reasoning_trace_beside_the_contract() -> None:
    from sortbot.dialogue.reply import Explanation, Reply
    from sortbot.nodes.convert import msg_to_reply, reply_json, reply_to_msg

    trace = Explanation(
        "en-sort-3",
        0.8125,
        "sort",
        (("Obj_name", "apple"), ("Obj_color", "green")),
        0.0,
        ("Obj_qty",),
        ("two readings",),
    )
    reply = Reply("How many?", "ask", ("Obj_qty",), explanation=trace)
    msg = decode(robot.Reply, encode(reply_to_msg(reply, std.Header(), None, "I want apples")))
    back = msg_to_reply(msg)
    assert back == reply and back.explanation == trace
    # contracts §2 is the same five fields, the trace is not among them
    assert reply_json(msg) == reply.to_json()
    assert list(reply_json(msg)) == ["text", "act", "slots", "intention", "answer"]
    unknown = msg_to_reply(
        decode(robot.Reply, encode(reply_to_msg(Reply("Hi.", "greet"), std.Header(), None)))
    )
    assert unknown.explanation == Explanation()  # not known stays not known (None, not 0)


def test_a_trace_whose_slots_and_values_disagree_is_left_out() -> None:
    from sortbot.nodes.convert import msg_to_reply

    bad = robot.Explanation("c", (0.5,), "sort", ("Obj_name", "Obj_color"), ("apple",))
    reply = msg_to_reply(robot.Reply(text="How many?", act="ask", explanation=bad))
    assert reply.text == "How many?" and reply.explanation.case_id is None
