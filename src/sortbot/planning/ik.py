"""Inverse kinematics: damped least squares iterated to convergence within the joint limits.

Pure functions over an :class:`~sortbot.planning.arm.ArmModel`. A solution is accepted only
when the residual (position and orientation) is below the tolerances; otherwise the caller gets
a :class:`PlanningError` of kind ``unreachable`` (the point is beyond the arm's stretch, checked
geometrically first) or ``no_ik`` (within stretch, but no solution within the limits).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.planning.arm import ArmModel
from sortbot.planning.errors import PlanningError
from sortbot.planning.kinematics import jacobian, pose_error

FloatArray = npt.NDArray[np.float64]

POSITION_TOLERANCE = 2e-4  # m
ROTATION_TOLERANCE = 2e-3  # rad
_ROT_WEIGHT = 0.3  # m per rad: how much an orientation error counts against a position error
_MAX_STEP = 0.4  # rad per iteration


@dataclass(frozen=True)
class IKSolution:
    """Joint positions reaching a pose, with the iterations used and the final residuals."""

    q: tuple[float, ...]
    iterations: int
    position_error: float
    rotation_error: float


def _wrist_distance(model: ArmModel, target: FloatArray) -> tuple[float, float]:
    # The wrist (joint 5's axis) sits behind the tool along its z axis; the upper arm and the
    # forearm (with the wrist's side offset) must span shoulder → wrist.
    o = model.origins
    wrist = target[:3, 3] - target[:3, 2] * (model.tcp_offset + float(np.linalg.norm(o[5][:3, 3])))
    span = float(np.linalg.norm(o[2][:3, 3]) + np.linalg.norm(o[3][:3, 3]))
    return float(np.linalg.norm(wrist - model.shoulder)), span + float(np.linalg.norm(o[5][:3, 3]))


def within_reach(model: ArmModel, target: FloatArray) -> bool:
    """False when the pose is certainly out of reach (a necessary condition only)."""
    dist, span = _wrist_distance(model, target)
    return dist <= span


def refine(
    model: ArmModel,
    target: FloatArray,
    seed: Sequence[float] | FloatArray,
    *,
    max_iterations: int = 60,
    damping: float = 0.02,
) -> IKSolution | None:
    """Damped least squares from ``seed``, clamped to the joint limits; None if it stalls."""
    q = np.clip(np.asarray(seed, dtype=np.float64), model.lower, model.upper)
    weights = np.array([1.0, 1.0, 1.0, _ROT_WEIGHT, _ROT_WEIGHT, _ROT_WEIGHT])
    lam2 = damping * damping
    for it in range(max_iterations + 1):
        pose, jac = jacobian(model, q)
        err = pose_error(pose, target)
        pe, re = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
        if pe < POSITION_TOLERANCE and re < ROTATION_TOLERANCE:
            return IKSolution(tuple(float(v) for v in q), it, pe, re)
        if it == max_iterations:
            break
        jw = jac * weights[:, None]
        ew = err * weights
        dq = jw.T @ np.linalg.solve(jw @ jw.T + lam2 * np.eye(6), ew)
        norm = float(np.linalg.norm(dq))
        if norm > _MAX_STEP:
            dq *= _MAX_STEP / norm
        q = np.clip(q + dq, model.lower, model.upper)
    return None


def solve(
    model: ArmModel,
    target: FloatArray,
    seeds: Sequence[Sequence[float] | FloatArray],
    *,
    what: str = "the pose",
    object_id: int | None = None,
) -> IKSolution:
    """The first converged solution from ``seeds`` (in order); a PlanningError if none.

    ``what`` names the pose in the error message ("the grasp of object 3").
    """
    if target.shape != (4, 4):
        raise PlanningError("invalid", f"IK target must be a 4x4 pose, got shape {target.shape}")
    dist, span = _wrist_distance(model, target)
    x, y, z = (float(v) for v in target[:3, 3])
    if dist > span:
        raise PlanningError(
            "unreachable",
            f"{what} at ({x:.2f}, {y:.2f}, {z:.2f}) is out of reach: the wrist would be "
            f"{dist:.2f} m from the shoulder, the arm spans {span:.2f} m",
            object_id,
        )
    for seed in seeds:
        sol = refine(model, target, seed)
        if sol is not None:
            return sol
    raise PlanningError(
        "no_ik",
        f"no joint solution within the limits for {what} at ({x:.2f}, {y:.2f}, {z:.2f})",
        object_id,
    )
