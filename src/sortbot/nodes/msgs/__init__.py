"""Messages between the nodes: frozen dataclasses that are ROS 2 messages (standard ones where
one fits, ``sortbot_msgs`` for the robot's own), their ``.msg`` text and their CDR bytes."""

from __future__ import annotations

from sortbot.nodes.msgs import robot, std
from sortbot.nodes.msgs.cdr import decode, encode
from sortbot.nodes.msgs.fields import dds_typename, definition, full_definition, typename

#: Every message type the nodes put on the wire, by ``pkg/msg/Name``.
TYPES: dict[str, type] = {
    typename(cls): cls
    for cls in (
        std.String,
        std.Header,
        std.Image,
        std.CameraInfo,
        std.PointCloud2,
        std.JointState,
        std.JointTrajectory,
        *robot.ALL,
    )
}

__all__ = [
    "TYPES",
    "dds_typename",
    "decode",
    "definition",
    "encode",
    "full_definition",
    "robot",
    "std",
    "typename",
]
