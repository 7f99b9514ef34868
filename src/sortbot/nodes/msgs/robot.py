"""The robot's own messages (package ``sortbot_msgs``): the same definitions as the ``.msg``
files of the ``sortbot_msgs/`` ROS 2 package at the repository root (a test keeps them equal)."""

from __future__ import annotations

from dataclasses import dataclass, field

from sortbot.nodes.msgs.fields import F64, I32, U32, Bool, F64s, Str, Strs, U32s, message
from sortbot.nodes.msgs.std import Header, JointTrajectory, Point, Quaternion


@message("sortbot_msgs/msg/SemanticObject")
@dataclass(frozen=True)
class SemanticObject:
    """One object of the semantic map (the paper's eq. 13), in the map's frame."""

    __msg_comment__ = "One object of the semantic map (eq. 13 of Lin et al. 2018).\ncontainer: the id of the container it lies in, 0 when none (or not known)."
    id: U32 = 0
    name: Str = ""
    color: Str = ""
    shape: Str = ""
    position: Point = field(default_factory=Point)
    size: F64 = 0.0
    orientation: Quaternion = field(default_factory=Quaternion)
    container: U32 = 0


@message("sortbot_msgs/msg/SemanticMap")
@dataclass(frozen=True)
class SemanticMap:
    __msg_comment__ = "What the robot sees on the table; look counts the camera frames perceived."
    header: Header = field(default_factory=Header)
    look: U32 = 0
    objects: tuple[SemanticObject, ...] = ()


@message("sortbot_msgs/msg/Action")
@dataclass(frozen=True)
class Action:
    __msg_comment__ = "One step of a solution: op is move, open, close or home (robot frame, m)."
    op: Str = ""
    xyz: Point = field(default_factory=Point)


@message("sortbot_msgs/msg/Intention")
@dataclass(frozen=True)
class Intention:
    __msg_comment__ = "A confirmed intention: sort objects (ids of map look) into container to.\nid is unique per intention: the control node executes each id at most once."
    header: Header = field(default_factory=Header)
    id: Str = ""
    look: U32 = 0
    act: Str = "sort"
    objects: U32s = ()
    to: U32 = 0
    solution: tuple[Action, ...] = ()


@message("sortbot_msgs/msg/Explanation")
@dataclass(frozen=True)
class Explanation:
    """Why the robot said what it said: the per-turn reasoning trace (``chat --explain``)."""

    __msg_comment__ = "Why the robot said what it said (the reasoning trace of one turn): the retrieved case\nand its similarity, the topic, the filled slots (filled_slots[i] holds filled_values[i]),\nthe map-matching value, the topic-tree nodes still missing, and notes.\nWhen not known, case_id and topic are empty and similarity and map_match hold no value."
    case_id: Str = ""
    similarity: F64s = ()
    topic: Str = ""
    filled_slots: Strs = ()
    filled_values: Strs = ()
    map_match: F64s = ()
    missing: Strs = ()
    notes: Strs = ()


@message("sortbot_msgs/msg/Reply")
@dataclass(frozen=True)
class Reply:
    __msg_comment__ = "A robot turn (contracts section 2). intention: empty or one.\nanswered: an inform turn; count is -1 unless the answer is a count.\nheard: the utterance this turn answers; event: what an unasked turn is about\n(greeting, outcome, stale_map, map_back, resumed), empty for an answer.\nexplanation: the turn's reasoning trace (beside contracts section 2, not in it)."
    header: Header = field(default_factory=Header)
    heard: Str = ""
    event: Str = ""
    text: Str = ""
    act: Str = ""
    slots: Strs = ()
    intention: tuple[Intention, ...] = ()
    answered: Bool = False
    count: I32 = -1
    answer_objects: U32s = ()
    explanation: Explanation = field(default_factory=Explanation)


@message("sortbot_msgs/msg/ObjectOutcome")
@dataclass(frozen=True)
class ObjectOutcome:
    __msg_comment__ = "What happened to one object; kind is empty when it was placed."
    object_id: U32 = 0
    placed: Bool = False
    container: U32 = 0
    kind: Str = ""
    message: Str = ""


@message("sortbot_msgs/msg/Outcome")
@dataclass(frozen=True)
class Outcome:
    __msg_comment__ = "The result of an intention, checked in the world (object ids of the world).\nstatus: done, failed, duplicate (refused: already executed) or interrupted."
    header: Header = field(default_factory=Header)
    intention_id: Str = ""
    status: Str = ""
    objects: tuple[ObjectOutcome, ...] = ()
    disturbed: U32s = ()
    text: Str = ""


@message("sortbot_msgs/msg/CameraMount")
@dataclass(frozen=True)
class CameraMount:
    __msg_comment__ = "Where the Kinect is mounted: the parameters of eq. 12 (rad, m)."
    header: Header = field(default_factory=Header)
    theta: F64 = 0.0
    d: F64 = 0.0
    l: F64 = 0.0
    h: F64 = 0.0


@message("sortbot_msgs/msg/ControlStep")
@dataclass(frozen=True)
class ControlStep:
    __msg_comment__ = "One step of a control sequence: a joint trajectory, or (gripper not empty)\na gripper open/close; object_id -1 and width -1 when not given."
    label: Str = ""
    trajectory: JointTrajectory = field(default_factory=JointTrajectory)
    gripper: Str = ""
    object_id: I32 = -1
    width: F64 = -1.0
    cartesian: Bool = False


@message("sortbot_msgs/msg/ControlSequence")
@dataclass(frozen=True)
class ControlSequence:
    __msg_comment__ = "The control sequence of one part (one object) of an intention."
    header: Header = field(default_factory=Header)
    intention_id: Str = ""
    part: U32 = 0
    steps: tuple[ControlStep, ...] = ()


@message("sortbot_msgs/msg/ArmStatus")
@dataclass(frozen=True)
class ArmStatus:
    __msg_comment__ = "Progress of a control sequence or one arm step.\nstate: running, done, failed, refused or interrupted."
    header: Header = field(default_factory=Header)
    intention_id: Str = ""
    part: U32 = 0
    step: U32 = 0
    state: Str = ""
    kind: Str = ""
    message: Str = ""


#: Every sortbot_msgs type, in the order of the package's CMakeLists.txt.
ALL = (
    SemanticObject,
    SemanticMap,
    Action,
    Intention,
    Explanation,
    Reply,
    ObjectOutcome,
    Outcome,
    CameraMount,
    ControlStep,
    ControlSequence,
    ArmStatus,
)
