"""The PyBullet world: built from a map, objects settle, truth() keeps ids and positions."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet", reason="the simulator tests need the 'sim' extra (PyBullet)")

from sortbot.scene import SceneObject, SemanticMap, read_map
from sortbot.sim import SimError, World, random_scene
from sortbot.workcell import OBJECT_CLASSES, TABLE

TABLE_TOP = TABLE.top

PLATFORM = Path(__file__).resolve().parents[2] / "data" / "scenes" / "platform.xml"


@pytest.fixture(scope="module")
def platform() -> Iterator[World]:
    with World(read_map(PLATFORM)) as world:
        yield world


def test_platform_builds_with_every_object(platform: World) -> None:
    scene = read_map(PLATFORM)
    assert set(platform.body_ids) == {o.id for o in scene}
    assert len(set(platform.body_ids.values())) == len(scene)
    assert platform.at_rest()


def test_truth_keeps_ids_words_and_resting_positions(platform: World) -> None:
    given = read_map(PLATFORM)
    truth = platform.truth()
    assert [o.id for o in truth] == [o.id for o in given]
    for g in given:
        t = truth.by_id(g.id)
        assert (t.name, t.color, t.shape, t.size) == (g.name, g.color, g.shape, g.size)
        assert abs(t.x - g.x) < 0.002 and abs(t.y - g.y) < 0.002
        if g.name == "apple":  # placed at rest on the table: stays within a few mm
            assert abs(t.z - g.z) < 0.003
        else:  # the baskets' 0.10 m rim stands on the table
            assert t.z == pytest.approx(TABLE_TOP + 0.05, abs=0.002)


def test_objects_rest_on_the_table(platform: World) -> None:
    for obj in platform.truth():
        geom = OBJECT_CLASSES[obj.name].geometry(obj.size)
        bottom = obj.z - geom.extents[2] / 2
        assert bottom == pytest.approx(TABLE_TOP, abs=0.003), obj
        assert platform.container_of(obj.id) is None


def test_dropped_fruit_settles_inside_the_basket() -> None:
    scene = SemanticMap(
        objects=(
            SceneObject(1, "basket", "brown", "box", 0.42, 0.40, 0.675, 0.30),
            SceneObject(2, "apple", "red", "sphere", 0.42, 0.40, 0.80, 0.09),
            SceneObject(3, "banana", "yellow", "cylinder", 0.47, 0.35, 0.85, 0.18),
            SceneObject(4, "lemon", "yellow", "ellipsoid", 0.45, 0.0, 0.60, 0.08),  # in the table
        )
    )
    with World(scene) as world:
        assert world.at_rest()
        assert world.container_of(2) == 1 and world.container_of(3) == 1
        assert world.container_of(4) is None
        apple = world.truth().by_id(2)
        floor = TABLE_TOP + 0.008  # the basket's floor
        assert apple.z == pytest.approx(floor + 0.0437, abs=0.004)
        lemon = world.truth().by_id(4)  # lifted out of the table top, resting on it
        assert lemon.z == pytest.approx(TABLE_TOP + 0.8 * 0.08 * 0.9 / 2, abs=0.004)


@pytest.mark.parametrize("seed", [0, 5, 9])
def test_random_scenes_settle_without_interpenetration(seed: int) -> None:
    scene = random_scene(seed)
    with World(scene) as world:
        p, cid = world.pybullet, world.client
        for contact in p.getContactPoints(physicsClientId=cid):
            assert contact[8] > -0.002, f"bodies {contact[1]} and {contact[2]} interpenetrate"
        truth = world.truth()
        for given in scene:
            t = truth.by_id(given.id)
            drift = np.linalg.norm(np.subtract(t.xyz, given.xyz))
            assert drift < 0.01, (given, t)


def test_two_worlds_are_independent() -> None:
    one = SemanticMap(objects=(SceneObject(1, "apple", "red", "sphere", 0.4, 0.0, 0.67, 0.09),))
    two = SemanticMap(objects=(SceneObject(1, "pear", "green", "pear", 0.5, 0.1, 0.68, 0.1),))
    with World(one) as a, World(two) as b:
        assert a.client != b.client
        assert a.truth().by_id(1).name == "apple" and b.truth().by_id(1).name == "pear"
        assert a.truth().by_id(1).x == pytest.approx(0.4, abs=0.002)
        assert b.truth().by_id(1).x == pytest.approx(0.5, abs=0.002)


def test_bad_maps_fail_before_the_simulator_starts() -> None:
    kiwi = SemanticMap(objects=(SceneObject(1, "kiwi", "green", "sphere", 0.4, 0, 0.66, 0.06),))
    with pytest.raises(SimError, match="unknown object class 'kiwi'"):
        World(kiwi)
    blue = SemanticMap(objects=(SceneObject(1, "apple", "blue", "sphere", 0.4, 0, 0.66, 0.06),))
    with pytest.raises(SimError, match="no 'blue' apple"):
        World(blue)
    bad_yaw = SceneObject(1, "banana", "yellow", "cylinder", 0.4, 0, 0.66, 0.18, {"yaw": "x"})
    with pytest.raises(SimError, match="yaw"):
        World(SemanticMap(objects=(bad_yaw,)))


def test_lifecycle() -> None:
    world = World(SemanticMap())
    with pytest.raises(SimError, match="not set up"):
        world.step()
    world.setup()
    world.setup()  # idempotent
    assert len(world.truth()) == 0
    world.step(10)
    world.shutdown()
    world.shutdown()  # idempotent
