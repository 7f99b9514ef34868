"""IK: converges within the limits, says unreachable / no_ik when it cannot."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PlanningError
from sortbot.planning.ik import POSITION_TOLERANCE, ROTATION_TOLERANCE, solve
from sortbot.planning.kinematics import pose_error, tcp_pose, top_down


def test_solutions_converge_and_respect_limits(model: ArmModel) -> None:
    rng = np.random.default_rng(0)
    for _ in range(20):
        x, y, z = rng.uniform(0.28, 0.68), rng.uniform(-0.4, 0.4), rng.uniform(0.65, 0.9)
        target = top_down(x, y, z, rng.uniform(-1.5, 1.5))
        seed = np.asarray(model.home).copy()
        seed[0] = np.arctan2(y, x)
        sol = solve(model, target, [seed, model.home])
        q = np.asarray(sol.q)
        assert np.all(q >= model.lower) and np.all(q <= model.upper)
        err = pose_error(tcp_pose(model, q), target)
        assert np.linalg.norm(err[:3]) < POSITION_TOLERANCE
        assert np.linalg.norm(err[3:]) < ROTATION_TOLERANCE


def test_far_point_is_unreachable(model: ArmModel) -> None:
    with pytest.raises(PlanningError, match="out of reach") as err:
        solve(model, top_down(1.6, 0.0, 0.7, 0.0), [model.home], what="the grasp", object_id=3)
    assert err.value.kind == "unreachable"
    assert err.value.object_id == 3


def test_no_solution_within_tight_limits_is_no_ik(model: ArmModel) -> None:
    # Within stretch, but joint 1 may not turn towards the left side.
    tight = replace(model, lower=np.maximum(model.lower, -0.1), upper=np.minimum(model.upper, 0.1))
    with pytest.raises(PlanningError) as err:
        solve(tight, top_down(0.3, 0.4, 0.75, 0.0), [tight.home])
    assert err.value.kind == "no_ik"


def test_bad_target_shape_is_invalid(model: ArmModel) -> None:
    with pytest.raises(PlanningError) as err:
        solve(model, np.eye(3), [model.home])
    assert err.value.kind == "invalid"
