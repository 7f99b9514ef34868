"""The topics of the node graph (the paper's Fig. 2), each with its message type and QoS.

QoS kinds (docs/nodes.md has the table):

- ``latched``: reliable, transient-local, keep-last 1. State a late joiner needs at once: the
  semantic map, the latest intention, the camera's calibration and mount, the world's objects,
  the latest outcome.
- ``sensor``: best-effort, volatile, keep-last 1. Camera frames and clouds: a late frame is
  worth nothing, a newer one replaces it.
- ``events``: reliable, volatile, keep-last 32. Every utterance and control message counts,
  in order.
- ``history``: as ``events``, but transient-local: a late joiner (the user's side starting
  after the robot greeted) gets the last 32 robot turns.
- ``beats``: best-effort, volatile, keep-last 32: the nodes' heartbeats (one node's must not
  replace another's).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Generic, Literal, TypeVar

from sortbot.nodes.msgs import robot, std

QosKind = Literal["latched", "sensor", "events", "history", "beats"]
M = TypeVar("M")

#: Keep-last depth of ``events`` topics (a burst of utterances or arm reports fits).
EVENTS_DEPTH = 32


@dataclass(frozen=True)
class Topic(Generic[M]):
    """A named topic: ``rt/<name>`` on DDS, as ROS 2 maps ``/<name>``."""

    name: str
    type: type[M]
    qos: QosKind

    @property
    def dds_name(self) -> str:
        return f"rt/{self.name}"

    @property
    def ros_name(self) -> str:
        return f"/{self.name}"


COLOR = Topic("camera/color/image_raw", std.Image, "sensor")
DEPTH = Topic("camera/depth/image_raw", std.Image, "sensor")
CAMERA_INFO = Topic("camera/camera_info", std.CameraInfo, "latched")
MOUNT = Topic("camera/mount", robot.CameraMount, "latched")
LOOK_REQUEST = Topic("camera/look", std.Header, "events")
POINTS = Topic("points", std.PointCloud2, "sensor")
SEMANTIC_MAP = Topic("semantic_map", robot.SemanticMap, "latched")
SPEECH_TO_TEXT = Topic("speech_to_text", std.String, "events")
TEXT_TO_SPEECH = Topic("text_to_speech", std.String, "events")
REPLY = Topic("reply", robot.Reply, "history")
INTENTION = Topic("intention", robot.Intention, "latched")
CONTROL_SEQUENCE = Topic("control_sequence", robot.ControlSequence, "events")
CONTROL_STATUS = Topic("control_status", robot.ArmStatus, "history")
ARM_SEQUENCE = Topic("arm/sequence", robot.ControlSequence, "events")
ARM_STATUS = Topic("arm/status", robot.ArmStatus, "events")
ARM_STOP = Topic("arm/stop", std.Header, "events")
JOINT_STATES = Topic("joint_states", std.JointState, "latched")
WORLD_OBJECTS = Topic("world/objects", robot.SemanticMap, "latched")
OUTCOME = Topic("outcome", robot.Outcome, "latched")
ALIVE = Topic("sortbot/alive", std.Header, "beats")

ALL: tuple[Topic[Any], ...] = (
    COLOR,
    DEPTH,
    CAMERA_INFO,
    MOUNT,
    LOOK_REQUEST,
    POINTS,
    SEMANTIC_MAP,
    SPEECH_TO_TEXT,
    TEXT_TO_SPEECH,
    REPLY,
    INTENTION,
    CONTROL_SEQUENCE,
    CONTROL_STATUS,
    ARM_SEQUENCE,
    ARM_STATUS,
    ARM_STOP,
    JOINT_STATES,
    WORLD_OBJECTS,
    OUTCOME,
    ALIVE,
)
BY_NAME = {t.name: t for t in ALL}
