"""Rendering the world: exact geometry and colours with noise off, noise driven by the seed."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet", reason="the simulator tests need the 'sim' extra (PyBullet)")

from sortbot.scene import SceneObject, SemanticMap, read_map
from sortbot.sim import KinectCamera, Render, World
from sortbot.sim.camera import CameraConfig, project
from sortbot.workcell import OBJECT_CLASSES

PLATFORM = Path(__file__).resolve().parents[2] / "data" / "scenes" / "platform.xml"
CUBE = SceneObject(8, "cube", "blue", "box", 0.60, 0.05, 0.654, 0.058)


@pytest.fixture(scope="module")
def world() -> Iterator[World]:
    scene = read_map(PLATFORM)
    with World(SemanticMap(objects=(*scene.objects, CUBE))) as w:
        yield w


@pytest.fixture(scope="module")
def clean(world: World) -> Render:
    return KinectCamera(noise=None).render(world)


def robot_points(render: Render) -> np.ndarray:
    frame = render.frame
    assert frame.mount is not None
    cam = frame.points().reshape(-1, 3).astype(np.float64)
    T = frame.mount.robot_from_camera()
    return (cam @ T[:3, :3].T + T[:3, 3]).reshape((*frame.depth.shape, 3))


def test_frame_shape_intrinsics_and_every_object_seen(clean: Render, world: World) -> None:
    frame = clean.frame
    assert frame.rgb.shape == (480, 640, 3) and frame.depth.shape == (480, 640)
    assert frame.K[0, 0] == 525.0 and frame.K[1, 2] == 239.5
    assert set(np.unique(clean.mask)) == {0, *world.body_ids}


def test_apple_pixels_back_project_onto_its_sphere(clean: Render, world: World) -> None:
    pts = robot_points(clean)
    for obj in world.truth():
        if obj.name != "apple":
            continue
        surface = pts[clean.mask == obj.id]
        dist = np.linalg.norm(surface - np.array(obj.xyz), axis=1)
        r = obj.size / 2
        assert np.median(dist) == pytest.approx(r, abs=0.002), obj
        assert dist.max() < r + 0.003


def test_centre_pixels_and_cube_top(clean: Render, world: World) -> None:
    assert clean.frame.mount is not None
    pts = robot_points(clean)
    for obj in world.truth():
        u, v, _ = project([obj.xyz], clean.frame.mount, CameraConfig())[0]
        if OBJECT_CLASSES[obj.name].container is None:
            assert clean.mask[round(v), round(u)] == obj.id
    cube = world.truth().by_id(CUBE.id)
    top = pts[clean.mask == CUBE.id]
    top = top[top[:, 2] > cube.z + CUBE.size / 2 - 0.004]
    assert len(top) > 30
    assert np.median(top[:, 2]) == pytest.approx(cube.z + CUBE.size / 2, abs=0.002)


def test_colours_are_exact(clean: Render, world: World) -> None:
    for obj in world.truth():
        expected = np.round(np.array(OBJECT_CLASSES[obj.name].rgba(obj.color)[:3]) * 255)
        seen = clean.frame.rgb[clean.mask == obj.id].astype(np.float64)
        assert np.all(np.abs(np.median(seen, axis=0) - expected) <= 1), obj


def test_seed_changes_noise_and_nothing_else(world: World, clean: Render) -> None:
    camera = KinectCamera()
    a, b, c = (
        camera.render(world, seed=1),
        camera.render(world, seed=1),
        camera.render(world, seed=2),
    )
    assert np.array_equal(a.frame.depth, b.frame.depth)
    assert not np.array_equal(a.frame.depth, c.frame.depth)
    assert np.array_equal(a.frame.rgb, c.frame.rgb) and np.array_equal(a.mask, c.mask)
    assert np.array_equal(a.frame.rgb, clean.frame.rgb)
    on = (a.frame.depth > 0) & (clean.frame.depth > 0) & (clean.mask == 1)
    err = a.frame.depth[on] - clean.frame.depth[on]
    assert 0.0005 < np.median(np.abs(err)) < 0.005  # a few mm at ~1 m
    assert 0.9 < np.mean(a.frame.depth > 0) < 1.0  # some dropouts, mostly valid
