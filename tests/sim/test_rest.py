"""Resting poses: how each class can lie on the table, and scenes that put objects so."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("pybullet", reason="resting poses are found in the simulator (the 'sim' extra)")

from sortbot.scene import SceneObject, SemanticMap
from sortbot.sim import SimError, World
from sortbot.sim.rest import euler_matrix, resting_poses
from sortbot.workcell import TABLE


def test_a_pear_stands_or_lies_on_its_side_and_a_cube_only_one_way() -> None:
    pear = resting_poses("pear")
    assert pear[0].upright and len(pear) == 2
    side = pear[1]
    assert not side.upright
    assert side.height < 0.4  # its centre lower than standing (0.5 of its height)
    assert len(resting_poses("cube")) == 1  # every face is the same rest
    can = resting_poses("can")
    assert [r.upright for r in can] == [True, False]  # on either end is one rest
    assert can[1].height == pytest.approx(0.55 / 2, abs=0.01)  # on its side: its radius up


def test_unstable_balances_are_not_rests() -> None:
    """A lemon (lying along x) balanced on its tip falls: no rest has its long axis up."""
    for rest in resting_poses("lemon"):
        assert abs(rest.rotation[2, 0]) < 0.5


def test_a_scene_puts_an_object_in_a_rest_and_it_stays() -> None:
    side = resting_poses("pear")[1]
    obj = SceneObject(
        1,
        "pear",
        "green",
        "pear",
        0.45,
        0.0,
        0.0,
        0.084,
        extra={"roll": str(side.roll), "pitch": str(side.pitch), "yaw": "0.7"},
    )
    with World(SemanticMap(objects=(obj,))) as world:
        world.settle()
        truth = world.truth().by_id(1)
        (_, _, z), quat = world.pose(1)
        rot = np.asarray(world.pybullet.getMatrixFromQuaternion(quat)).reshape(3, 3)
    want = euler_matrix(side.roll, side.pitch, 0.7)
    assert float(rot[:, 2] @ want[:, 2]) > math.cos(math.radians(5))  # its axis where put
    assert z - TABLE.top == pytest.approx(side.height * 0.084, abs=0.002)
    assert set(truth.extra) == {"roll", "pitch", "yaw"}
    assert float(truth.extra["yaw"]) == pytest.approx(0.7, abs=0.05)


def test_a_bad_angle_fails_before_the_simulator_starts() -> None:
    obj = SceneObject(1, "pear", "green", "pear", 0.45, 0.0, 0.7, 0.084, extra={"roll": "up"})
    with pytest.raises(SimError, match="'roll'"):
        World(SemanticMap(objects=(obj,)))
