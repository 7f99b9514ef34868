"""Joint-space trajectories within velocity, acceleration and jerk limits (quintic time scaling),
and straight-line Cartesian segments for the final approach and the lift.

A rest-to-rest quintic ``s(τ) = 10τ³ − 15τ⁴ + 6τ⁵`` has peaks ``s' = 1.875``, ``s'' = 5.7735``
and ``|s'''| = 60`` (per unit of τ); a move of Δ in T seconds therefore peaks at 1.875 Δ/T,
5.7735 Δ/T² and 60 Δ/T³, which gives the shortest T meeting all three limits.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PlanningError
from sortbot.planning.ik import refine
from sortbot.planning.segment import JointSegment

FloatArray = npt.NDArray[np.float64]

PERIOD = 0.01  # s between streamed samples (100 Hz)
CARTESIAN_SPEED = 0.20  # m/s, the final approach and the lift
CARTESIAN_ACCELERATION = 1.0  # m/s^2
CARTESIAN_JERK = 10.0  # m/s^3
CARTESIAN_STEP = 0.01  # m between IK knots on a straight line (a C2 spline between)

_PEAK_V, _PEAK_A, _PEAK_J = 1.875, 10.0 / math.sqrt(3.0), 60.0


def quintic(tau: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The rest-to-rest quintic and its first two derivatives at ``tau`` in [0, 1].

    >>> [round(float(v), 3) for v in quintic(np.array([0.0, 0.5, 1.0]))[0]]
    [0.0, 0.5, 1.0]
    """
    t = np.clip(tau, 0.0, 1.0)
    s = t**3 * (10.0 + t * (-15.0 + 6.0 * t))
    ds = 30.0 * t**2 * (1.0 - t) ** 2
    dds = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t)
    return s, ds, dds


def quintic_duration(
    delta: FloatArray | float,
    max_velocity: FloatArray | float,
    max_acceleration: FloatArray | float,
    max_jerk: FloatArray | float,
) -> float:
    """The shortest duration of a rest-to-rest quintic over ``delta`` within the limits.

    >>> round(quintic_duration(1.0, 1.875, 100.0, 1000.0), 6)
    1.0
    """
    d = np.abs(np.atleast_1d(np.asarray(delta, dtype=np.float64)))
    t_v = _PEAK_V * d / max_velocity
    t_a = np.sqrt(_PEAK_A * d / max_acceleration)
    t_j = np.cbrt(_PEAK_J * d / max_jerk)
    return float(max(np.max(t_v), np.max(t_a), np.max(t_j), 0.0))


def _segment(
    model: ArmModel,
    positions: FloatArray,
    period: float,
    label: str,
    object_id: int | None,
    cartesian: bool,
) -> JointSegment:
    velocities = np.gradient(positions, period, axis=0)
    velocities[0] = 0.0
    velocities[-1] = 0.0
    return JointSegment(
        joint_names=model.joint_names,
        period=period,
        positions=tuple(map(tuple, positions.tolist())),
        velocities=tuple(map(tuple, velocities.tolist())),
        label=label,
        object_id=object_id,
        cartesian=cartesian,
    )


def joint_move(
    model: ArmModel,
    start: Sequence[float] | FloatArray,
    goal: Sequence[float] | FloatArray,
    label: str,
    *,
    object_id: int | None = None,
    period: float = PERIOD,
) -> JointSegment:
    """A synchronised rest-to-rest quintic from ``start`` to ``goal`` (all joints end together)."""
    q0, q1 = np.asarray(start, dtype=np.float64), np.asarray(goal, dtype=np.float64)
    if np.any(q1 < model.lower - 1e-9) or np.any(q1 > model.upper + 1e-9):
        raise PlanningError("invalid", f"{label}: the goal is outside the joint limits", object_id)
    delta = q1 - q0
    duration = quintic_duration(delta, model.max_velocity, model.max_acceleration, model.max_jerk)
    steps = max(2, math.ceil(duration / period))
    s, _, _ = quintic(np.linspace(0.0, 1.0, steps + 1))
    return _segment(model, q0 + s[:, None] * delta, period, label, object_id, cartesian=False)


def cartesian_line(
    model: ArmModel,
    start_q: Sequence[float] | FloatArray,
    start: FloatArray,
    goal: FloatArray,
    label: str,
    *,
    object_id: int | None = None,
    period: float = PERIOD,
) -> JointSegment:
    """A straight tool path from pose ``start`` to ``goal`` (same orientation), IK at every knot.

    The path is timed by a quintic along its length within the Cartesian limits, then stretched
    uniformly until the joints, too, stay within their limits.
    """
    p0, p1 = start[:3, 3], goal[:3, 3]
    length = float(np.linalg.norm(p1 - p0))
    knots = max(2, math.ceil(length / CARTESIAN_STEP) + 1)
    qs = np.empty((knots, model.dof))
    q = np.asarray(start_q, dtype=np.float64)
    step = np.zeros(model.dof)
    target = goal.copy()
    for k, u in enumerate(np.linspace(0.0, 1.0, knots)):
        target[:3, 3] = p0 + u * (p1 - p0)
        # From the last knot's solution moved on by the last step: the knots are evenly
        # spaced along a line, so this is usually within a single iteration of the solution.
        sol = refine(model, target, q + step, max_iterations=30)
        if sol is None and k > 0:
            sol = refine(model, target, q, max_iterations=30)
        if sol is None:
            x, y, z = target[:3, 3]
            raise PlanningError(
                "no_ik",
                f"{label}: the straight path leaves the arm's joint limits at "
                f"({x:.2f}, {y:.2f}, {z:.2f})",
                object_id,
            )
        step = np.asarray(sol.q) - q if k > 0 else step
        q = np.asarray(sol.q)
        qs[k] = q
    # Joint travel per unit of path: the "delta" a quintic in s has to cover per joint.
    dq_ds = np.max(np.abs(np.diff(qs, axis=0)), axis=0) * (knots - 1)
    duration = max(
        quintic_duration(length, CARTESIAN_SPEED, CARTESIAN_ACCELERATION, CARTESIAN_JERK),
        quintic_duration(dq_ds, model.max_velocity, model.max_acceleration, model.max_jerk),
    )
    grid = np.linspace(0.0, 1.0, knots)
    for _ in range(4):
        steps = max(2, math.ceil(duration / period))
        s, _, _ = quintic(np.linspace(0.0, 1.0, steps + 1))
        positions = natural_spline(grid, qs, s)
        stretch = limit_ratio(model, positions, period)
        if stretch <= 1.0 + 1e-6:
            break
        duration *= stretch * 1.02
    return _segment(model, positions, period, label, object_id, cartesian=True)


def natural_spline(grid: FloatArray, values: FloatArray, at: FloatArray) -> FloatArray:
    """The natural cubic spline through ``values`` (k, n) at ``grid`` (k,), evaluated ``at``.

    C2-continuous, so joint jerk stays bounded along a path through IK knots.

    >>> g = np.linspace(0.0, 1.0, 5)
    >>> natural_spline(g, np.stack([g, 2 * g], axis=1), np.array([0.25, 0.6])).round(6).tolist()
    [[0.25, 0.5], [0.6, 1.2]]
    """
    k = len(grid)
    h = np.diff(grid)
    if k < 3:
        return np.stack([np.interp(at, grid, values[:, j]) for j in range(values.shape[1])], 1)
    # Second derivatives m solve a tridiagonal system with m[0] = m[-1] = 0.
    a = np.zeros((k, k))
    rhs = np.zeros((k, values.shape[1]))
    a[0, 0] = a[-1, -1] = 1.0
    for i in range(1, k - 1):
        a[i, i - 1], a[i, i], a[i, i + 1] = h[i - 1], 2.0 * (h[i - 1] + h[i]), h[i]
        rhs[i] = 6.0 * ((values[i + 1] - values[i]) / h[i] - (values[i] - values[i - 1]) / h[i - 1])
    m = np.linalg.solve(a, rhs)
    idx = np.clip(np.searchsorted(grid, at, side="right") - 1, 0, k - 2)
    x0, hi = grid[idx], h[idx]
    t1 = (grid[idx + 1] - at)[:, None]
    t0 = (at - x0)[:, None]
    hh = hi[:, None]
    return (
        m[idx] * t1**3 / (6 * hh)
        + m[idx + 1] * t0**3 / (6 * hh)
        + (values[idx] / hh - m[idx] * hh / 6) * t1
        + (values[idx + 1] / hh - m[idx + 1] * hh / 6) * t0
    )


def derivatives(positions: FloatArray, period: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Finite-difference velocity, acceleration and jerk of sampled joint positions."""
    v = np.diff(positions, axis=0) / period
    a = np.diff(v, axis=0) / period
    j = np.diff(a, axis=0) / period
    return v, a, j


def limit_ratio(model: ArmModel, positions: FloatArray, period: float) -> float:
    """How much longer the samples must take (uniform time stretch) to meet every limit (≤ 1: ok)."""
    v, a, j = derivatives(positions, period)
    rv = float(np.max(np.abs(v) / model.max_velocity)) if len(v) else 0.0
    ra = float(np.max(np.abs(a) / model.max_acceleration)) if len(a) else 0.0
    rj = float(np.max(np.abs(j) / model.max_jerk)) if len(j) else 0.0
    return max(rv, math.sqrt(ra), math.cbrt(rj))
