"""Trajectories stay within velocity, acceleration and jerk limits; straight lines are straight."""

from __future__ import annotations

import numpy as np
import pytest

from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PlanningError
from sortbot.planning.ik import solve
from sortbot.planning.kinematics import tcp_pose, top_down
from sortbot.planning.trajectory import (
    cartesian_line,
    derivatives,
    joint_move,
    limit_ratio,
    quintic,
    quintic_duration,
)


def test_quintic_is_rest_to_rest() -> None:
    s, ds, dds = quintic(np.array([0.0, 1.0]))
    assert s.tolist() == [0.0, 1.0]
    assert ds.tolist() == [0.0, 0.0] and dds.tolist() == [0.0, 0.0]


@pytest.mark.parametrize(("v", "a", "j"), [(1.0, 100.0, 1e4), (100.0, 1.0, 1e4), (100, 100, 1.0)])
def test_quintic_duration_is_set_by_the_binding_limit(v: float, a: float, j: float) -> None:
    t = quintic_duration(1.0, v, a, j)
    tau = np.linspace(0.0, 1.0, 20001)
    _s, ds, dds = quintic(tau)
    dt = t / (len(tau) - 1)
    jerk = np.diff(dds / t**2) / dt
    assert np.max(ds / t) <= v * 1.001
    assert np.max(np.abs(dds / t**2)) <= a * 1.001
    assert np.max(np.abs(jerk)) <= j * 1.01
    ratios = [np.max(ds / t) / v, np.max(np.abs(dds)) / t**2 / a, np.max(np.abs(jerk)) / j]
    assert max(ratios) > 0.98  # and it is the shortest: one limit is reached


def test_joint_move_within_limits_and_ends_at_goal(model: ArmModel) -> None:
    goal = np.asarray(model.home) + np.array([0.8, 0.2, -0.3, 0.5, -0.4, 1.0])
    seg = joint_move(model, model.home, goal, "test")
    q = np.asarray(seg.positions)
    assert np.allclose(q[0], model.home) and np.allclose(q[-1], goal)
    assert limit_ratio(model, q, seg.period) <= 1.0 + 1e-6
    v, _, _ = derivatives(q, seg.period)
    assert np.allclose(v[0], 0.0, atol=0.05) and np.allclose(v[-1], 0.0, atol=0.05)


def test_joint_move_outside_limits_is_invalid(model: ArmModel) -> None:
    goal = np.asarray(model.upper) + 0.1
    with pytest.raises(PlanningError) as err:
        joint_move(model, model.home, goal, "bad")
    assert err.value.kind == "invalid"


def test_cartesian_line_is_straight_and_within_limits(model: ArmModel) -> None:
    start, goal = top_down(0.45, 0.1, 0.80, 0.3), top_down(0.45, 0.1, 0.66, 0.3)
    sol = solve(model, start, [model.home])
    seg = cartesian_line(model, sol.q, start, goal, "descend")
    assert seg.cartesian
    q = np.asarray(seg.positions)
    assert limit_ratio(model, q, seg.period) <= 1.0 + 1e-6
    for row in q[:: max(1, len(q) // 15)]:
        p = tcp_pose(model, row)[:3, 3]
        assert abs(p[0] - 0.45) < 1e-3 and abs(p[1] - 0.1) < 1e-3
    assert abs(tcp_pose(model, q[-1])[2, 3] - 0.66) < 1e-3
