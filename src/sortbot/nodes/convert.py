"""Between the robot's own values (RGB-D frames, semantic maps, intentions, plans) and the
messages on the wire. Pure functions, each a pair ``x_to_msg`` / ``msg_to_x``."""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from sortbot.dialogue.reply import Explanation, Reply
from sortbot.nodes.errors import NodesError
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.planning.segment import GripperEvent, JointSegment, Plan, Step
from sortbot.reasoning.intention import Action, Intention
from sortbot.scene.model import SceneObject, SemanticMap
from sortbot.sensor.frame import Mount, RGBDFrame

log = logging.getLogger(__name__)

CAMERA_FRAME = "kinect"


# -- the camera --------------------------------------------------------------------------------
def frame_to_msgs(
    frame: RGBDFrame, header: std.Header
) -> tuple[std.Image, std.Image, std.CameraInfo]:
    """An RGB-D frame as ROS 2 publishes a Kinect: rgb8 colour, 32FC1 depth (m), calibration."""
    h, w = frame.depth.shape
    rgb = np.ascontiguousarray(frame.rgb, dtype=np.uint8)
    depth = np.ascontiguousarray(frame.depth, dtype="<f4")
    color = std.Image(header, h, w, "rgb8", 0, 3 * w, rgb.tobytes())
    dmsg = std.Image(header, h, w, "32FC1", 0, 4 * w, depth.tobytes())
    K = tuple(float(v) for v in frame.K.reshape(-1))
    P = (K[0], K[1], K[2], 0.0, K[3], K[4], K[5], 0.0, K[6], K[7], K[8], 0.0)
    identity = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
    info = std.CameraInfo(header, h, w, "plumb_bob", (0.0,) * 5, K, identity, P)
    return color, dmsg, info


def msgs_to_frame(
    color: std.Image, depth: std.Image, info: std.CameraInfo, mount: Mount | None
) -> RGBDFrame:
    """The frame back from its colour, depth and calibration; NodesError if they disagree."""
    h, w = int(depth.height), int(depth.width)
    if (color.height, color.width) != (h, w) or (info.height, info.width) != (h, w):
        raise NodesError("codec", "colour, depth and calibration are not the same size")
    if color.encoding != "rgb8" or depth.encoding != "32FC1":
        raise NodesError("codec", f"unsupported encodings {color.encoding}/{depth.encoding}")
    if len(color.data) != h * w * 3 or len(depth.data) != h * w * 4:
        raise NodesError("codec", "image data is not height x width x pixel size")
    rgb = np.frombuffer(color.data, dtype=np.uint8).reshape(h, w, 3)
    d = np.frombuffer(depth.data, dtype="<f4").reshape(h, w).astype(np.float32)
    K = np.asarray(info.k, dtype=np.float64).reshape(3, 3)
    return RGBDFrame(rgb.copy(), d, K, mount)


def mount_to_msg(mount: Mount, header: std.Header) -> rm.CameraMount:
    return rm.CameraMount(header, mount.theta, mount.d, mount.l, mount.h)


def msg_to_mount(msg: rm.CameraMount) -> Mount:
    return Mount(msg.theta, msg.d, msg.l, msg.h)


CLOUD_FIELDS = (
    std.PointField("x", 0, std.FLOAT32, 1),
    std.PointField("y", 4, std.FLOAT32, 1),
    std.PointField("z", 8, std.FLOAT32, 1),
    std.PointField("rgb", 12, std.FLOAT32, 1),
)


def frame_to_cloud(frame: RGBDFrame, header: std.Header) -> std.PointCloud2:
    """The paper's point cloud collection: depth and colour fused into an organised cloud
    (x y z rgb, camera frame, NaN where the depth is invalid), as a Kinect driver publishes."""
    xyz = frame.points()
    h, w, _ = xyz.shape
    packed = np.empty((h, w, 4), dtype="<f4")
    packed[..., :3] = xyz
    rgb = frame.rgb.astype(np.uint32)
    packed[..., 3] = ((rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]).view("<f4")
    return std.PointCloud2(header, h, w, CLOUD_FIELDS, False, 16, 16 * w, packed.tobytes(), False)


def cloud_to_frame(cloud: std.PointCloud2, info: std.CameraInfo, mount: Mount | None) -> RGBDFrame:
    """An organised x y z rgb cloud back to the RGB-D frame perception reads."""
    h, w = int(cloud.height), int(cloud.width)
    names = [f.name for f in cloud.fields]
    if names[:4] != ["x", "y", "z", "rgb"] or cloud.point_step != 16 or h < 2:
        raise NodesError("codec", f"expected an organised x y z rgb cloud, got fields {names}")
    if len(cloud.data) != h * w * 16 or (info.height, info.width) != (h, w):
        raise NodesError("codec", "cloud data is not height x width points of the camera")
    packed = np.frombuffer(cloud.data, dtype="<f4").reshape(h, w, 4)
    z = packed[..., 2]
    depth = np.where(np.isfinite(z), z, 0.0).astype(np.float32)
    bits = packed[..., 3].view("<u4")
    rgb = np.stack(((bits >> 16) & 255, (bits >> 8) & 255, bits & 255), axis=-1).astype(np.uint8)
    K = np.asarray(info.k, dtype=np.float64).reshape(3, 3)
    return RGBDFrame(rgb, depth, K, mount)


# -- maps --------------------------------------------------------------------------------------
def map_to_msg(
    scene: SemanticMap,
    header: std.Header,
    look: int = 0,
    *,
    containers: Mapping[int, int | None] | None = None,
    orientations: Mapping[int, Sequence[float]] | None = None,
) -> rm.SemanticMap:
    objs = []
    for o in scene:
        quat = tuple(orientations[o.id]) if orientations and o.id in orientations else (0, 0, 0, 1)
        inside = (containers or {}).get(o.id)
        objs.append(
            rm.SemanticObject(
                o.id,
                o.name,
                o.color,
                o.shape,
                std.Point(o.x, o.y, o.z),
                o.size,
                std.Quaternion(*(float(v) for v in quat)),
                inside or 0,
            )
        )
    return rm.SemanticMap(std.Header(header.stamp, scene.frame), look, tuple(objs))


def msg_to_map(msg: rm.SemanticMap) -> SemanticMap:
    objs = tuple(
        SceneObject(
            o.id, o.name, o.color, o.shape, o.position.x, o.position.y, o.position.z, o.size
        )
        for o in msg.objects
    )
    return SemanticMap(objs, msg.header.frame_id or "robot")


# -- intentions, replies -----------------------------------------------------------------------
def intention_to_msg(
    intention: Intention, intention_id: str, look: int, header: std.Header
) -> rm.Intention:
    return rm.Intention(
        header,
        intention_id,
        look,
        intention.act,
        tuple(intention.objects),
        intention.to,
        tuple(rm.Action(a.op, std.Point(*a.xyz)) for a in intention.solution),
    )


def msg_to_intention(msg: rm.Intention) -> Intention:
    if msg.act != "sort":
        raise NodesError("codec", f"intention {msg.id}: unknown act {msg.act!r}")
    ops = {"move", "open", "close", "home"}
    for a in msg.solution:
        if a.op not in ops:
            raise NodesError("codec", f"intention {msg.id}: unknown action {a.op!r}")
    return Intention(
        "sort",
        tuple(msg.objects),
        msg.to,
        tuple(Action(a.op, (a.xyz.x, a.xyz.y, a.xyz.z)) for a in msg.solution),  # type: ignore[arg-type]
    )


def reply_to_msg(
    reply: Any,
    header: std.Header,
    intention: rm.Intention | None,
    heard: str = "",
    event: str = "",
) -> rm.Reply:
    """A dialogue Reply (contracts §2) as a message; ``intention`` carries its id."""
    answer = reply.answer or {}
    count = answer.get("count")
    return rm.Reply(
        header,
        heard,
        event,
        reply.text,
        reply.act,
        tuple(reply.slots),
        (intention,) if intention is not None else (),
        reply.answer is not None,
        int(count) if isinstance(count, int) else -1,
        tuple(int(i) for i in answer.get("objects", ())),
        explanation_to_msg(reply.explanation),
    )


def explanation_to_msg(e: Explanation) -> rm.Explanation:
    """A turn's reasoning trace as a message (a value not known is an empty field)."""
    return rm.Explanation(
        e.case_id or "",
        () if e.similarity is None else (float(e.similarity),),
        e.topic or "",
        tuple(k for k, _ in e.filled),
        tuple(v for _, v in e.filled),
        () if e.map_match is None else (float(e.map_match),),
        tuple(e.missing),
        tuple(e.notes),
    )


def msg_to_explanation(msg: rm.Explanation) -> Explanation:
    if len(msg.filled_slots) != len(msg.filled_values):
        raise NodesError(
            "codec",
            f"Explanation: {len(msg.filled_slots)} filled slots, {len(msg.filled_values)} values",
        )
    return Explanation(
        msg.case_id or None,
        msg.similarity[0] if msg.similarity else None,
        msg.topic or None,
        tuple(zip(msg.filled_slots, msg.filled_values, strict=True)),
        msg.map_match[0] if msg.map_match else None,
        tuple(msg.missing),
        tuple(msg.notes),
    )


def msg_to_reply(msg: rm.Reply) -> Reply:
    """The dialogue's reply from its message, with the turn's reasoning trace (a trace that
    does not fit together is logged and left out: the turn itself is still good)."""
    answer = reply_json(msg)["answer"]
    intention = msg_to_intention(msg.intention[0]) if msg.intention else None
    try:
        explanation = msg_to_explanation(msg.explanation)
    except NodesError as err:
        log.warning("a reply without its trace: %s", err)
        explanation = Explanation()
    return Reply(
        msg.text,
        msg.act,  # type: ignore[arg-type]
        tuple(msg.slots),
        intention,
        answer,
        explanation,
    )


def reply_json(msg: rm.Reply) -> dict[str, Any]:
    """Contracts §2 from a Reply message."""
    intention = msg.intention[0] if msg.intention else None
    answer: dict[str, Any] | None = None
    if msg.answered:
        answer = {"count": msg.count} if msg.count >= 0 else {"objects": list(msg.answer_objects)}
    return {
        "text": msg.text,
        "act": msg.act,
        "slots": list(msg.slots),
        "intention": msg_to_intention(intention).to_json() if intention else None,
        "answer": answer,
    }


# -- plans -------------------------------------------------------------------------------------
def _trajectory(segment: JointSegment) -> std.JointTrajectory:
    points = tuple(
        std.JointTrajectoryPoint(q, v, (), (), std.Duration.of(k * segment.period))
        for k, (q, v) in enumerate(zip(segment.positions, segment.velocities, strict=True))
    )
    return std.JointTrajectory(std.Header(), segment.joint_names, points)


def plan_to_msg(plan: Plan, intention_id: str, part: int, header: std.Header) -> rm.ControlSequence:
    steps = []
    for step in plan.steps:
        if isinstance(step, GripperEvent):
            steps.append(
                rm.ControlStep(
                    step.label,
                    gripper=step.command,
                    object_id=-1 if step.object_id is None else step.object_id,
                    width=-1.0 if step.width is None else step.width,
                )
            )
        else:
            steps.append(
                rm.ControlStep(
                    step.label,
                    _trajectory(step),
                    object_id=-1 if step.object_id is None else step.object_id,
                    cartesian=step.cartesian,
                )
            )
    return rm.ControlSequence(header, intention_id, part, tuple(steps))


def msg_to_steps(msg: rm.ControlSequence) -> tuple[Step, ...]:
    """The plan's steps back; NodesError for a step that is not a valid segment or event."""
    out: list[Step] = []
    for s in msg.steps:
        oid = None if s.object_id < 0 else s.object_id
        if s.gripper:
            if s.gripper not in ("open", "close"):
                raise NodesError("codec", f"{s.label}: unknown gripper command {s.gripper!r}")
            width = None if s.width < 0 else s.width
            out.append(GripperEvent(s.gripper, s.label, oid, width))  # type: ignore[arg-type]
            continue
        pts = s.trajectory.points
        if len(pts) < 2:
            raise NodesError("codec", f"{s.label}: a trajectory needs at least 2 points")
        period = pts[1].time_from_start.seconds - pts[0].time_from_start.seconds
        try:
            out.append(
                JointSegment(
                    tuple(s.trajectory.joint_names),
                    period,
                    tuple(tuple(p.positions) for p in pts),
                    tuple(tuple(p.velocities) for p in pts),
                    s.label,
                    oid,
                    s.cartesian,
                )
            )
        except ValueError as err:
            raise NodesError("codec", str(err)) from None
    return tuple(out)
