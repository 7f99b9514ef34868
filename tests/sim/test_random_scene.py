"""Random scenes: deterministic per seed, objects apart, containers left and right."""

from __future__ import annotations

import pytest

from sortbot.sim import SimError, random_scene
from sortbot.sim.footprint import gap
from sortbot.sim.random_scene import AREA_X, AREA_Y, MIN_GAP, _footprint
from sortbot.workcell import OBJECT_CLASSES, WorkcellError


def test_deterministic_per_seed() -> None:
    assert random_scene(11) == random_scene(11)
    assert random_scene(11) != random_scene(12)


@pytest.mark.parametrize("seed", range(40))
def test_objects_never_overlap_and_containers_flank_the_table(seed: int) -> None:
    scene = random_scene(seed)
    loose = [o for o in scene if OBJECT_CLASSES[o.name].container is None]
    containers = [o for o in scene if OBJECT_CLASSES[o.name].container is not None]
    assert len(containers) == 2
    assert containers[0].y > 0.3 and containers[1].y < -0.3  # left, right
    assert len({o.id for o in scene}) == len(scene)
    prints = [
        _footprint(OBJECT_CLASSES[o.name], o.size, float(o.extra.get("yaw", 0))).moved(o.x, o.y)
        for o in loose
    ]
    for i, a in enumerate(prints):
        assert AREA_X[0] <= a.x <= AREA_X[1] and AREA_Y[0] <= a.y <= AREA_Y[1]
        for b in prints[i + 1 :]:
            assert gap(a, b) >= MIN_GAP - 1e-9
    for o in scene:
        assert o.color in OBJECT_CLASSES[o.name].colors


def test_scenes_have_touching_objects_and_variety() -> None:
    scenes = [random_scene(s) for s in range(30)]
    names = {o.name for sc in scenes for o in sc}
    assert {"apple", "banana", "lemon", "orange", "pear"} <= names
    touching = 0
    for sc in scenes:
        loose = [o for o in sc if OBJECT_CLASSES[o.name].container is None]
        prints = [
            _footprint(OBJECT_CLASSES[o.name], o.size, float(o.extra.get("yaw", 0))).moved(o.x, o.y)
            for o in loose
        ]
        touching += sum(gap(a, b) < 0.003 for i, a in enumerate(prints) for b in prints[i + 1 :])
    assert touching >= 10


def test_count_and_bad_arguments() -> None:
    scene = random_scene(1, n_objects=6)
    assert len(scene) == 8
    with pytest.raises(WorkcellError, match="unknown object class"):
        random_scene(1, weights={"kiwi": 1.0})
    with pytest.raises(SimError, match="n_objects"):
        random_scene(1, n_objects=-1)
