"""Segment checks and resampling to the bus rate (pure functions, radians)."""

from __future__ import annotations

import math
from collections.abc import Sequence

from sortbot.control.can.config import JointConfig
from sortbot.control.errors import ControlError
from sortbot.planning.segment import JointSegment

Sample = tuple[float, ...]


def check_limits(samples: Sequence[Sample], joints: Sequence[JointConfig], label: str) -> None:
    """Refuse a motion with any sample outside a joint's limits, before anything is sent.

    >>> from sortbot.control.can.config import JointConfig
    >>> check_limits([(0.0,), (2.0,)], [JointConfig("j1", 1, -1.0, 1.0)], "demo")
    Traceback (most recent call last):
    ...
    sortbot.control.errors.ControlError: segment 'demo' sample 1: j1 = 2.000 rad is outside its limits [-1.000, 1.000] rad
    """
    for k, q in enumerate(samples):
        for joint, value in zip(joints, q, strict=True):
            if not math.isfinite(value) or not joint.lower <= value <= joint.upper:
                raise ControlError(
                    "invalid",
                    f"segment {label!r} sample {k}: {joint.name} = {value:.3f} rad is outside "
                    f"its limits [{joint.lower:.3f}, {joint.upper:.3f}] rad",
                )


def check_velocities(segment: JointSegment, joints: Sequence[JointConfig]) -> None:
    """Refuse a segment whose samples move a joint faster than its drive's velocity limit."""
    for k in range(1, len(segment.positions)):
        for i, joint in enumerate(joints):
            step = abs(segment.positions[k][i] - segment.positions[k - 1][i])
            speed = step / segment.period
            if speed > joint.max_velocity * 1.05:
                raise ControlError(
                    "invalid",
                    f"segment {segment.label!r} sample {k}: {joint.name} moves at {speed:.2f} "
                    f"rad/s, above its limit {joint.max_velocity:.2f} rad/s",
                )


def _hermite(q0: float, v0: float, q1: float, v1: float, h: float, s: float) -> float:
    s2, s3 = s * s, s * s * s
    return (
        (2 * s3 - 3 * s2 + 1) * q0
        + (s3 - 2 * s2 + s) * h * v0
        + (-2 * s3 + 3 * s2) * q1
        + (s3 - s2) * h * v1
    )


def resample(segment: JointSegment, period: float, cubic: bool = True) -> tuple[Sample, ...]:
    """The segment at the bus period: cubic Hermite through positions and velocities.

    The first and last samples are kept exactly.

    >>> s = JointSegment(("j1",), 0.02, ((0.0,), (0.02,), (0.04,)), ((1.0,), (1.0,), (1.0,)), "d")
    >>> [round(q[0], 6) for q in resample(s, 0.01)]
    [0.0, 0.01, 0.02, 0.03, 0.04]
    """
    n = len(segment.positions)
    steps = max(1, round(segment.duration / period))
    out: list[Sample] = []
    for m in range(steps + 1):
        t = min(m * period, segment.duration) if m < steps else segment.duration
        k = min(int(t / segment.period), n - 2)
        s = min(max((t - k * segment.period) / segment.period, 0.0), 1.0)
        q0, q1 = segment.positions[k], segment.positions[k + 1]
        if cubic:
            v0, v1 = segment.velocities[k], segment.velocities[k + 1]
            out.append(
                tuple(
                    _hermite(a, va, b, vb, segment.period, s)
                    for a, va, b, vb in zip(q0, v0, q1, v1, strict=True)
                )
            )
        else:
            out.append(tuple(a + (b - a) * s for a, b in zip(q0, q1, strict=True)))
    out[0], out[-1] = segment.start, segment.goal
    return tuple(out)


def ramp(start: float, goal: float, speed: float, period: float) -> tuple[float, ...]:
    """Positions from ``start`` to ``goal`` in equal steps of at most ``speed * period``.

    >>> ramp(0.0, 0.04, 1.0, 0.02)
    (0.02, 0.04)
    """
    distance = goal - start
    steps = max(1, math.ceil(abs(distance) / (speed * period) - 1e-9))
    return tuple(start + distance * min(k / steps, 1.0) for k in range(1, steps + 1))
