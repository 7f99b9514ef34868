"""The paper's point cloud collection and object recognition nodes (one host in Fig. 1).

Cloud collection fuses each depth image with its colour image into an organised x y z rgb
cloud (``points``); object recognition turns the newest cloud into the semantic map
(``semantic_map``, latched, with a running ``look`` number the intentions refer to).
"""

from __future__ import annotations

from sortbot.nodes import topics as T
from sortbot.nodes.convert import (
    cloud_to_frame,
    frame_to_cloud,
    map_to_msg,
    msg_to_mount,
    msgs_to_frame,
)
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Node
from sortbot.sensor.frame import Mount


class CloudCollectionNode(Node):
    name = "cloud_collection"

    def start(self) -> None:
        self.info: std.CameraInfo | None = None
        self.mount: Mount | None = None
        self.color: std.Image | None = None
        self.depth: std.Image | None = None
        self.points = self.publisher(T.POINTS)
        self.subscribe(T.CAMERA_INFO, self._info)
        self.subscribe(T.MOUNT, self._mount)
        self.subscribe(T.COLOR, self._color)
        self.subscribe(T.DEPTH, self._depth)

    def _info(self, msg: std.CameraInfo) -> None:
        self.info = msg
        self._fuse()

    def _mount(self, msg: rm.CameraMount) -> None:
        self.mount = msg_to_mount(msg)

    def _color(self, msg: std.Image) -> None:
        self.color = msg
        self._fuse()

    def _depth(self, msg: std.Image) -> None:
        self.depth = msg
        self._fuse()

    def _fuse(self) -> None:
        c, d, info = self.color, self.depth, self.info
        if c is None or d is None or info is None or c.header.stamp != d.header.stamp:
            return  # the pair of one exposure is not complete yet
        self.color = self.depth = None
        frame = msgs_to_frame(c, d, info, self.mount)
        self.points.publish(frame_to_cloud(frame, d.header))


class ObjectRecognitionNode(Node):
    name = "object_recognition"

    def start(self) -> None:
        from sortbot.perception.models import load_models
        from sortbot.perception.warmup import Warming
        from sortbot.planning.arm import xarm6

        self.models = load_models(self.param("models", None))
        # The kernels load (or compile) while the other nodes start: the first cloud does not
        # wait for them, as in ``sortbot run``.
        self.warming = Warming(self.models)
        self.arm = xarm6()
        self.info: std.CameraInfo | None = None
        self.mount: Mount | None = None
        self.looks = 0
        self.maps = self.publisher(T.SEMANTIC_MAP)
        self.subscribe(T.CAMERA_INFO, self._info)
        self.subscribe(T.MOUNT, self._mount)
        self.subscribe(T.JOINT_STATES, self._joints)
        self.subscribe(T.POINTS, self._points)
        self.pending: std.PointCloud2 | None = None
        self.joints: tuple[float, ...] | None = None

    def _info(self, msg: std.CameraInfo) -> None:
        self.info = msg
        self._perceive()

    def _mount(self, msg: rm.CameraMount) -> None:
        self.mount = msg_to_mount(msg)
        self._perceive()

    def _joints(self, msg: std.JointState) -> None:
        self.joints = tuple(msg.position)
        self._perceive()

    def _points(self, msg: std.PointCloud2) -> None:
        self.pending = msg
        self._perceive()

    def _perceive(self) -> None:
        from sortbot.perception.pipeline import perceive
        from sortbot.robot.self_filter import remove_arm

        cloud, info, joints = self.pending, self.info, self.joints
        if cloud is None or info is None or self.mount is None or joints is None:
            return
        self.pending = None
        # The arm out of the frame at its current joints (the world's joint states).
        frame = remove_arm(cloud_to_frame(cloud, info, self.mount), self.arm, joints)
        result = perceive(frame, self.models)
        self.looks += 1
        self.maps.publish(
            map_to_msg(result.map, std.Header(cloud.header.stamp, "robot"), self.looks)
        )

    def stop(self) -> None:
        self.warming.stop()  # never left inside a kernel while the process exits
