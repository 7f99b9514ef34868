"""Forward kinematics against PyBullet, the Jacobian against finite differences."""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np
import pybullet as p

from sortbot.planning.arm import ArmModel, arm_from_urdf, write_urdf
from sortbot.planning.errors import PlanningError
from sortbot.planning.kinematics import jacobian, joint_frames, pose_error, tcp_pose, top_down


def test_forward_kinematics_matches_pybullet(model: ArmModel) -> None:
    cid = p.connect(p.DIRECT)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            body = p.loadURDF(
                str(write_urdf(model, Path(tmp))),
                (0, 0, model.mount),
                useFixedBase=True,
                globalScaling=model.scale,
                physicsClientId=cid,
            )
        rng = np.random.default_rng(1)
        for _ in range(5):
            q = rng.uniform(model.lower, model.upper)
            for j in range(6):
                p.resetJointState(body, j + 1, q[j], physicsClientId=cid)
            link = p.getLinkState(body, 6, computeForwardKinematics=1, physicsClientId=cid)
            frame = joint_frames(model, q)[-1]
            rot = np.asarray(p.getMatrixFromQuaternion(link[5])).reshape(3, 3)
            assert np.allclose(frame[:3, 3], link[4], atol=1e-6)
            assert np.allclose(frame[:3, :3], rot, atol=1e-6)
    finally:
        p.disconnect(cid)


def test_jacobian_matches_finite_differences(model: ArmModel) -> None:
    q = np.asarray(model.home) + 0.1
    pose, jac = jacobian(model, q)
    eps = 1e-6
    for i in range(model.dof):
        dq = q.copy()
        dq[i] += eps
        moved = tcp_pose(model, dq)
        numeric = pose_error(pose, moved) / eps
        assert np.allclose(numeric, jac[:, i], atol=1e-4)


def test_top_down_is_a_rotation_pointing_down() -> None:
    for yaw in (0.0, 0.7, -2.0):
        r = top_down(0.3, 0.1, 0.7, yaw)[:3, :3]
        assert np.allclose(r.T @ r, np.eye(3))
        assert math.isclose(float(np.linalg.det(r)), 1.0)
        assert np.allclose(r[:, 1], (math.cos(yaw), math.sin(yaw), 0.0))


def test_the_arm_reaches_over_both_baskets_and_home_is_clear_of_the_table(model: ArmModel) -> None:
    home = tcp_pose(model, model.home)[:3, 3]
    assert home[2] > 0.9  # well above the table top (0.625)
    assert model.shoulder[2] > 0.625  # the shoulder above the table: the upper arm clears it
    assert model.gap_open >= 0.12  # the big apples (9.5 cm) fit


def test_urdf_without_the_joint_is_invalid() -> None:
    try:
        arm_from_urdf("<robot name='x'/>")
    except PlanningError as err:
        assert err.kind == "invalid"
    else:  # pragma: no cover
        raise AssertionError("expected a PlanningError")
