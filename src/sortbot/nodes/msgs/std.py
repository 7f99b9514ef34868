"""The standard ROS 2 messages sortbot uses, field for field as in ROS 2 Humble's packages
(builtin_interfaces, std_msgs, geometry_msgs, sensor_msgs, trajectory_msgs)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from sortbot.nodes.msgs.fields import (
    F64,
    I32,
    U8,
    U32,
    Bool,
    Bytes,
    F64s,
    F64x9,
    F64x12,
    Str,
    Strs,
    message,
)


@message("builtin_interfaces/msg/Time")
@dataclass(frozen=True)
class Time:
    sec: I32 = 0
    nanosec: U32 = 0

    @classmethod
    def now(cls) -> Time:
        ns = time.time_ns()
        return cls(ns // 1_000_000_000, ns % 1_000_000_000)

    @property
    def seconds(self) -> float:
        return self.sec + self.nanosec * 1e-9


@message("builtin_interfaces/msg/Duration")
@dataclass(frozen=True)
class Duration:
    sec: I32 = 0
    nanosec: U32 = 0

    @classmethod
    def of(cls, seconds: float) -> Duration:
        ns = round(seconds * 1e9)
        return cls(ns // 1_000_000_000, ns % 1_000_000_000)

    @property
    def seconds(self) -> float:
        return self.sec + self.nanosec * 1e-9


@message("std_msgs/msg/Header")
@dataclass(frozen=True)
class Header:
    stamp: Time = field(default_factory=Time)
    frame_id: Str = ""

    @classmethod
    def now(cls, frame_id: str) -> Header:
        return cls(Time.now(), frame_id)


@message("std_msgs/msg/String")
@dataclass(frozen=True)
class String:
    data: Str = ""


@message("geometry_msgs/msg/Point")
@dataclass(frozen=True)
class Point:
    x: F64 = 0.0
    y: F64 = 0.0
    z: F64 = 0.0


@message("geometry_msgs/msg/Quaternion")
@dataclass(frozen=True)
class Quaternion:
    x: F64 = 0.0
    y: F64 = 0.0
    z: F64 = 0.0
    w: F64 = 1.0


@message("sensor_msgs/msg/Image")
@dataclass(frozen=True)
class Image:
    header: Header = field(default_factory=Header)
    height: U32 = 0
    width: U32 = 0
    encoding: Str = ""
    is_bigendian: U8 = 0
    step: U32 = 0
    data: Bytes = b""


@message("sensor_msgs/msg/RegionOfInterest")
@dataclass(frozen=True)
class RegionOfInterest:
    x_offset: U32 = 0
    y_offset: U32 = 0
    height: U32 = 0
    width: U32 = 0
    do_rectify: Bool = False


@message("sensor_msgs/msg/CameraInfo")
@dataclass(frozen=True)
class CameraInfo:
    header: Header = field(default_factory=Header)
    height: U32 = 0
    width: U32 = 0
    distortion_model: Str = ""
    d: F64s = ()
    k: F64x9 = (0.0,) * 9
    r: F64x9 = (0.0,) * 9
    p: F64x12 = (0.0,) * 12
    binning_x: U32 = 0
    binning_y: U32 = 0
    roi: RegionOfInterest = field(default_factory=RegionOfInterest)


@message("sensor_msgs/msg/PointField")
@dataclass(frozen=True)
class PointField:
    name: Str = ""
    offset: U32 = 0
    datatype: U8 = 0
    count: U32 = 0


FLOAT32 = 7  # sensor_msgs/PointField datatype constant


@message("sensor_msgs/msg/PointCloud2")
@dataclass(frozen=True)
class PointCloud2:
    header: Header = field(default_factory=Header)
    height: U32 = 0
    width: U32 = 0
    fields: tuple[PointField, ...] = ()
    is_bigendian: Bool = False
    point_step: U32 = 0
    row_step: U32 = 0
    data: Bytes = b""
    is_dense: Bool = False


@message("sensor_msgs/msg/JointState")
@dataclass(frozen=True)
class JointState:
    header: Header = field(default_factory=Header)
    name: Strs = ()
    position: F64s = ()
    velocity: F64s = ()
    effort: F64s = ()


@message("trajectory_msgs/msg/JointTrajectoryPoint")
@dataclass(frozen=True)
class JointTrajectoryPoint:
    positions: F64s = ()
    velocities: F64s = ()
    accelerations: F64s = ()
    effort: F64s = ()
    time_from_start: Duration = field(default_factory=Duration)


@message("trajectory_msgs/msg/JointTrajectory")
@dataclass(frozen=True)
class JointTrajectory:
    header: Header = field(default_factory=Header)
    joint_names: Strs = ()
    points: tuple[JointTrajectoryPoint, ...] = ()
