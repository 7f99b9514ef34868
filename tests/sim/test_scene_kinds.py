"""The benchmark's scene kinds: deterministic, valid, and each of the kind it says."""

from __future__ import annotations

import numpy as np
import pytest

from sortbot.sensor import KINECT_V1
from sortbot.sim.errors import SimError
from sortbot.sim.scene_kinds import LOOKALIKE, SCENE_KINDS, scene_of_kind
from sortbot.workcell.layout import KINECT_MOUNT as DEFAULT_MOUNT
from sortbot.workcell.objects import OBJECT_CLASSES


@pytest.mark.parametrize("kind", SCENE_KINDS)
def test_each_kind_is_deterministic_with_two_containers(kind: str) -> None:
    if kind == "lying":
        pytest.importorskip("pybullet", reason="rests are found in the simulator")
    a, b = scene_of_kind(kind, 5), scene_of_kind(kind, 5)  # type: ignore[arg-type]
    assert a == b
    containers = [o for o in a if OBJECT_CLASSES[o.name].container is not None]
    assert len(containers) == 2 and len(a) > 2
    assert sorted(o.id for o in a) == list(range(1, len(a) + 1))


def test_kinds_hold_what_they_name() -> None:
    crowded = [len(scene_of_kind("crowded", s)) - 2 for s in range(3)]
    assert min(crowded) >= 12 and max(crowded) <= 16
    inside = scene_of_kind("containers", 3)
    boxes = [o for o in inside if OBJECT_CLASSES[o.name].container is not None]
    held = [
        o
        for o in inside
        if o not in boxes
        and any(abs(o.x - b.x) < b.size / 2 and abs(o.y - b.y) < b.size / 2 for b in boxes)
    ]
    assert held
    sizes = scene_of_kind("sizes", 4)
    for o in sizes:
        bands = OBJECT_CLASSES[o.name].sizes.values()
        if OBJECT_CLASSES[o.name].container is None:
            assert o.size in (min(r[0] for r in bands), max(r[1] for r in bands))
    pairs = {frozenset(p) for p in LOOKALIKE}
    names = {o.name for o in scene_of_kind("lookalike", 2)}
    assert any(p <= names for p in pairs)


def test_lying_scenes_hold_objects_off_their_upright_pose() -> None:
    pytest.importorskip("pybullet", reason="rests are found in the simulator")
    from sortbot.sim.rest import euler_matrix

    tilted = 0
    for seed in range(3):
        for o in scene_of_kind("lying", seed):
            if "roll" in o.extra:
                r = euler_matrix(float(o.extra["roll"]), float(o.extra["pitch"]), 0.0)
                tilted += r[2, 2] < 0.9
    assert tilted >= 6


def test_edge_objects_straddle_the_image_border() -> None:
    fx, fy, cx, cy = KINECT_V1
    T = np.linalg.inv(DEFAULT_MOUNT.robot_from_camera())
    cut = 0
    for seed in range(4):
        for o in scene_of_kind("edge", seed):
            p = T @ np.array([o.x, o.y, o.z, 1.0])
            u, v = fx * p[0] / p[2] + cx, fy * p[1] / p[2] + cy
            r = fx * o.size / 2 / p[2]
            cut += min(u, 639 - u, v, 479 - v) < r
    assert cut >= 8


def test_an_unknown_kind_is_refused() -> None:
    with pytest.raises(SimError, match="unknown scene kind"):
        scene_of_kind("upside-down", 1)  # type: ignore[arg-type]
