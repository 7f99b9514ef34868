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
    beyond = [o for o in scene_of_kind("beyond", 4) if OBJECT_CLASSES[o.name].container is None]
    assert len(beyond) >= 5
    for o in beyond:
        cls = OBJECT_CLASSES[o.name]
        lo, hi = cls.supported
        in_band = any(a < o.size < b for a, b in cls.sizes.values())
        assert lo <= o.size <= hi and not in_band, o
    pairs = {frozenset(p) for p in LOOKALIKE}
    names = {o.name for o in scene_of_kind("lookalike", 2)}
    assert any(p <= names for p in pairs)


def test_container_scenes_hold_what_tables_hold() -> None:
    """Every container class, objects of other shapes than fruit in them, against walls."""
    classes: set[str] = set()
    shapes: set[str] = set()
    against = 0
    for seed in range(12):
        scene = scene_of_kind("containers", seed)
        boxes = [o for o in scene if OBJECT_CLASSES[o.name].container is not None]
        classes |= {b.name for b in boxes}
        for b in boxes:
            spec = OBJECT_CLASSES[b.name].container
            assert spec is not None
            ex, ey, _ = OBJECT_CLASSES[b.name].geometry(b.size).extents
            for o in scene:
                if o in boxes or abs(o.x - b.x) > ex / 2 or abs(o.y - b.y) > ey / 2:
                    continue
                shapes.add(o.shape)
                r = OBJECT_CLASSES[o.name].geometry(o.size).extents[0] / 2
                room = (ex / 2 - spec.wall - abs(o.x - b.x), ey / 2 - spec.wall - abs(o.y - b.y))
                assert min(room) > 0.0  # inside its walls
                against += min(room) < r + 0.01 and not OBJECT_CLASSES[o.name].elongated
    assert classes == {"basket", "bin", "box", "tray"}
    assert {"sphere", "cylinder"} <= shapes and len(shapes) >= 3
    assert against >= 5


def test_containers_beyond_their_bands_are_in_view() -> None:
    """Each container at a size beyond its bands (the ends of its supported sizes among them),
    its outer wall where the camera sees it whole, some holding things."""
    fx, fy, cx, cy = KINECT_V1
    T = np.linalg.inv(DEFAULT_MOUNT.robot_from_camera())
    ends = 0
    held = 0
    for seed in range(8):
        scene = scene_of_kind("containers_beyond", seed)
        boxes = [o for o in scene if OBJECT_CLASSES[o.name].container is not None]
        assert len(boxes) == 2
        for b in boxes:
            cls = OBJECT_CLASSES[b.name]
            lo, hi = cls.supported
            assert lo <= b.size <= hi
            assert not any(a < b.size < c for a, c in cls.sizes.values()), b
            ends += b.size in (lo, hi)
            ex, ey, ez = cls.geometry(b.size).extents
            for sx in (-1, 1):
                for sy in (-1, 1):
                    corner = (b.x + sx * ex / 2, b.y + sy * ey / 2, b.z + ez / 2, 1.0)
                    p = T @ np.array(corner)
                    u, v = fx * p[0] / p[2] + cx, fy * p[1] / p[2] + cy
                    assert 0 <= u <= 639 and 0 <= v <= 479, (b, corner)
            held += any(
                abs(o.x - b.x) < ex / 2 and abs(o.y - b.y) < ey / 2 for o in scene if o != b
            )
    assert ends >= 4 and held >= 4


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
