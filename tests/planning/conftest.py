"""Shared fixtures of the planning tests: the arm model and one planner per module."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

pytest.importorskip("pybullet", reason="planning tests need the 'sim' extra (PyBullet)")

from sortbot.planning.arm import ArmModel, xarm6
from sortbot.planning.planner import Planner
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.intention import Intention, reuse_solution
from sortbot.scene import SemanticMap

STEPS = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
HOME_XYZ = (0.0, 0.0, 0.789)


def sort_intention(scene: SemanticMap, objects: tuple[int, ...], to: int) -> Intention:
    """The paper's pick-and-place intention for ``objects`` of ``scene`` into ``to``."""
    objs = tuple((i, scene.by_id(i).xyz) for i in objects)
    return reuse_solution(STEPS, objs, (to, scene.by_id(to).xyz), HOME_XYZ)


@pytest.fixture(scope="session")
def model() -> ArmModel:
    return xarm6()


@pytest.fixture(scope="module")
def planner(model: ArmModel) -> Iterator[Planner]:
    with Planner(model) as p:
        yield p
