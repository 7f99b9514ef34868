"""The whole pipeline on synthetic frames: recognition, position, size, colour; bad input."""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

from sortbot.cli.main import main
from sortbot.perception.bands import class_bands
from sortbot.perception.errors import PerceptionError
from sortbot.perception.models import ObjectModel, build_model, load_models, save_models
from sortbot.perception.pipeline import _pool, perceive
from sortbot.scene import SceneObject, SemanticMap, kinect_to_robot, read_map
from sortbot.sensor import Mount, RGBDFrame, save_npz
from sortbot.sensor.pcd import read_pcd, write_pcd
from sortbot.workcell.objects import object_class
from tests.perception.synth import (
    MOUNT,
    TABLE_Z,
    Box,
    Sphere,
    on_table_box,
    on_table_sphere,
    render,
)

APPLE = 0.08
CUBE = 0.05


def _views(obj: Sphere | Box) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    out = []
    for l_off in (-0.25, 0.0, 0.25):  # three camera positions: three sides of the object
        mount = Mount(MOUNT.theta, MOUNT.d, l_off, MOUNT.h)
        frame = render([obj], table=None, mount=mount)
        xyz = frame.points().reshape(-1, 3).astype(np.float64)
        ok = np.isfinite(xyz).all(1)
        to_obj = mount.robot_from_camera()
        to_obj[:3, 3] -= obj.center  # robot frame -> object frame (axis-aligned objects)
        out.append((xyz[ok], frame.rgb.reshape(-1, 3)[ok], to_obj))
    return out


@pytest.fixture(scope="module")
def models(tmp_path_factory: pytest.TempPathFactory) -> tuple[ObjectModel, ...]:
    apple = on_table_sphere(0.4, 0.0, APPLE, (200, 30, 35))
    cube = on_table_box(0.4, 0.0, (CUBE,) * 3, (40, 80, 200))
    built = [
        build_model("apple", "sphere", APPLE, ("red", "green"), _views(apple)),
        build_model("cube", "box", CUBE, ("blue",), _views(cube)),
    ]
    folder = save_models(built, tmp_path_factory.mktemp("models"))
    return load_models(folder)


def _scene() -> tuple[RGBDFrame, list[tuple[str, str, np.ndarray, float]]]:
    objs: list[Sphere | Box] = [
        on_table_sphere(0.45, 0.08, APPLE, (200, 30, 35)),
        on_table_sphere(0.35, -0.10, APPLE, (120, 190, 50)),
        on_table_box(0.5, -0.02, (CUBE,) * 3, (40, 80, 200)),
    ]
    truth = [
        ("apple", "red", np.array(objs[0].center), APPLE),
        ("apple", "green", np.array(objs[1].center), APPLE),
        ("cube", "blue", np.array(objs[2].center), CUBE),
    ]
    return render(objs, noise=0.001, seed=3), truth


def test_synthetic_scene_to_the_right_map(models: tuple[ObjectModel, ...]) -> None:
    frame, truth = _scene()
    result = perceive(frame, models)
    assert result.map.frame == "robot"
    assert len(result.map) == len(truth)
    for name, color, centre, size in truth:
        obj = min(result.map, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - centre)))
        assert (obj.name, obj.color) == (name, color)
        assert np.linalg.norm(np.array(obj.xyz) - centre) < 0.005
        assert abs(obj.size - size) / size < 0.1
    assert set(result.timings) >= {"plane", "cluster", "features", "pose", "total"}


def test_camera_frame_map_is_eq_12_away_from_the_robot_map(
    models: tuple[ObjectModel, ...],
) -> None:
    frame, _ = _scene()
    cam = perceive(frame, models, frame="camera").map
    rob = perceive(frame, models, frame="robot").map
    assert cam.frame == "camera" and len(cam) == len(rob)
    for a, b in zip(cam, rob, strict=True):
        moved = kinect_to_robot(a.xyz, MOUNT.theta, MOUNT.d, MOUNT.l, MOUNT.h)
        np.testing.assert_allclose(moved, b.xyz, atol=2e-4)


def test_empty_table_gives_an_empty_map(models: tuple[ObjectModel, ...]) -> None:
    assert len(perceive(render([]), models).map) == 0


def test_unknown_object_is_not_invented(models: tuple[ObjectModel, ...]) -> None:
    tall = on_table_box(0.45, 0.0, (0.04, 0.04, 0.2), (240, 150, 180))  # a pink post
    assert len(perceive(render([tall]), models).map) == 0


def test_no_table_is_a_clear_error(models: tuple[ObjectModel, ...]) -> None:
    frame = render([Sphere((0.45, 0.0, TABLE_Z + 0.04), 0.04, (200, 30, 35))], table=None)
    with pytest.raises(PerceptionError, match="table"):
        perceive(frame, models)


def test_all_invalid_depth_is_a_clear_error(models: tuple[ObjectModel, ...]) -> None:
    frame = render([])
    blank = RGBDFrame(frame.rgb, np.full_like(frame.depth, np.nan), frame.K, frame.mount)
    with pytest.raises(PerceptionError, match="no table"):
        perceive(blank, models)


def test_no_mount_needs_camera_frame(models: tuple[ObjectModel, ...], tmp_path: Path) -> None:
    frame, _ = _scene()
    write_pcd(tmp_path / "f.pcd", frame.points(), frame.rgb)
    cloud = read_pcd(tmp_path / "f.pcd")
    with pytest.raises(PerceptionError, match="frame 'camera'"):
        perceive(cloud, models)
    assert len(perceive(cloud, models, frame="camera").map) == 3
    with pytest.raises(PerceptionError, match="no object models"):
        perceive(cloud, (), frame="camera")


def test_models_round_trip(models: tuple[ObjectModel, ...], tmp_path: Path) -> None:
    save_models(models, tmp_path)
    again = load_models(tmp_path)
    assert [m.label for m in again] == [m.label for m in models]
    np.testing.assert_allclose(again[0].descriptors, models[0].descriptors, atol=1e-3)
    (tmp_path / "index.json").write_text("{nope", encoding="utf-8")
    with pytest.raises(PerceptionError, match="cannot read the model index"):
        load_models(tmp_path)
    with pytest.raises(PerceptionError, match="no model database"):
        load_models(tmp_path / "none")


def test_cli_perceive(
    models: tuple[ObjectModel, ...], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    db = save_models(models, tmp_path / "db")
    frame, truth = _scene()
    save_npz(frame, tmp_path / "f.npz")
    out = tmp_path / "map.xml"
    dbg = tmp_path / "debug"
    code = main(
        [
            "perceive",
            str(tmp_path / "f.npz"),
            "--models",
            str(db),
            "--out",
            str(out),
            "--debug",
            str(dbg),
        ]
    )
    assert code == 0 and len(read_map(out)) == len(truth)
    assert len(list(dbg.glob("*.png"))) == 5
    write_pcd(tmp_path / "f.pcd", frame.points(), frame.rgb)
    code = main(["perceive", str(tmp_path / "f.pcd"), "--models", str(db), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "--frame camera" in err and err.count("\n") == 1  # a usage error
    (tmp_path / "bad.pcd").write_bytes((tmp_path / "f.pcd").read_bytes()[:5000])
    code = main(
        [
            "perceive",
            str(tmp_path / "bad.pcd"),
            "--frame",
            "camera",
            "--models",
            str(db),
            "--out",
            str(out),
        ]
    )
    assert code == 2 and "truncated" in capsys.readouterr().err  # a malformed file
    code = main(
        ["perceive", str(tmp_path / "f.npz"), "--models", str(tmp_path / "none"), "--out", str(out)]
    )
    assert code == 2 and "no model database" in capsys.readouterr().err


def test_cli_models_add(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    frame = render([on_table_sphere(0.45, 0.0, 0.07, (250, 140, 20))], table=None)
    write_pcd(tmp_path / "orange.pcd", frame.points(), frame.rgb)
    db = tmp_path / "db"
    assert main(["models", "add", "orange", str(tmp_path / "orange.pcd"), "--models", str(db)]) == 0
    (m,) = load_models(db)
    assert m.label == "orange" and m.colors == ("orange",) and abs(m.size - 0.07) < 0.01
    assert main(["models", "add", "x", str(tmp_path / "none.pcd"), "--models", str(db)]) == 2
    assert "no such file" in capsys.readouterr().err
    # A second scan of one name, a name that only differs in punctuation, an empty name: refused.
    orange = str(tmp_path / "orange.pcd")
    assert main(["models", "add", "orange", orange, "--models", str(db)]) == 2
    assert "--replace" in capsys.readouterr().err
    assert main(["models", "add", "orange", orange, "--models", str(db), "--replace"]) == 0
    assert main(["models", "add", " ", orange, "--models", str(db)]) == 2
    assert "name is empty" in capsys.readouterr().err
    # Names that differ only in non-ASCII letters are two models, not one file.
    assert main(["models", "add", "橙子", orange, "--models", str(db)]) == 0
    assert main(["models", "add", "柚子", orange, "--models", str(db)]) == 0
    assert sorted(m.label for m in load_models(db)) == ["orange", "柚子", "橙子"]


PCL_DATA = Path(__file__).parents[2] / "../shared/data/pcl"
REAL = sorted(PCL_DATA.glob("*.pcd")) if PCL_DATA.exists() else []


@pytest.mark.skipif(
    not REAL,
    reason="needs the PCL sample clouds in ../shared/data/pcl (next to the repository), absent here",
)
@pytest.mark.parametrize("path", REAL, ids=lambda p: p.stem[:20])
def test_real_kinect_frames_give_clusters_and_invent_nothing(path: Path) -> None:
    result = perceive(read_pcd(path), load_models(), frame="camera")  # the simulated classes
    assert result.plane is not None and len(result.clusters) >= 1
    assert len(result.map) == 0  # none of the simulated classes is in these real scenes


@pytest.mark.skipif(
    not REAL,
    reason="needs the PCL sample clouds in ../shared/data/pcl (next to the repository), absent here",
)
def test_a_model_added_from_a_real_scan_is_found(tmp_path: Path) -> None:
    mug_scene = read_pcd(PCL_DATA / "table_scene_mug_stereo_textured.pcd")
    first = perceive(mug_scene, load_models(), frame="camera")
    mug = first.clusters[0]
    write_pcd(tmp_path / "mug.pcd", first.points[mug], first.colors[mug])
    db = tmp_path / "db"
    assert main(["models", "add", "mug", str(tmp_path / "mug.pcd"), "--models", str(db)]) == 0
    found = perceive(mug_scene, load_models(db), frame="camera").map
    assert [o.name for o in found] == ["mug"]
    np.testing.assert_allclose(found.objects[0].xyz, first.points[mug].mean(0), atol=0.03)


def test_models_build_from_the_simulator(tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    db = tmp_path / "db"
    assert main(["models", "build", "--only", "cube", "--views", "2", "--models", str(db)]) == 0
    built = load_models(db)
    cube = object_class("cube")  # its own two bands and those beyond them, to its supported
    bands = class_bands(cube.sizes, cube.supported)
    assert len(bands) > 2
    assert sorted(m.label for m in built) == ["cube"] * len(bands)
    assert sorted(m.usual for m in built) == sorted(usual for _, usual in bands)
    assert all(m.rgb and m.size_range[1] > 0 and m.height > 0 for m in built)
    assert main(["models", "build", "--only", "unicorn", "--models", str(db)]) == 2  # bad input


def test_simulated_platform_scene_is_perceived_right() -> None:
    pytest.importorskip("pybullet")
    from sortbot import data_dir
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.world import World

    with World(read_map(data_dir() / "scenes" / "platform.xml")) as world:
        world.settle()
        truth = world.truth()
        frame = KinectCamera().render(world, seed=1).frame
    seen = perceive(frame, load_models()).map
    assert len(seen) == len(truth)
    for t in truth:
        s = min(seen, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - np.array(t.xyz))))
        assert (s.name, s.color) == (t.name, t.color)
        assert np.linalg.norm(np.array(s.xyz) - np.array(t.xyz)) < 0.01
        assert abs(s.size - t.size) <= 0.1 * t.size


def test_one_object_per_place_on_the_table() -> None:
    from sortbot.perception.verify import same_place

    up = (0.0, -0.5, -0.8)  # a tilted camera's table normal: heights do not separate them
    c = np.array([0.1, 0.2, 1.2])
    above = c + 0.03 * np.array(up) / np.linalg.norm(up)
    assert same_place([c, above], [0.07, 0.06], up) == [(0, 1)]
    beside = c + np.array([0.05, 0.0, 0.0])
    assert same_place([c, beside], [0.07, 0.06], up) == []  # side by side, touching
    assert same_place([c, beside], [0.12, 0.12], up) == [(0, 1)]  # wide ones overlap there


def _random_scene_seen(seed: int, noise: int | None = None) -> tuple[SemanticMap, SemanticMap]:
    pytest.importorskip("pybullet")
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.random_scene import random_scene
    from sortbot.sim.world import World

    with World(random_scene(seed)) as world:
        world.settle()
        truth = world.truth()
        frame = KinectCamera().render(world, seed=seed if noise is None else noise).frame
    return truth, perceive(frame, load_models()).map


@pytest.mark.parametrize(
    ("seed", "noise"),
    [
        (1070, None),  # a pear's bulb, cut from its top, touches an apple of the same green
        (1094, None),  # a red can touching a red cube: what the can explains leaves the cube
        (1045, None),  # a banana half hidden behind a can: posed with its hidden end behind it
        (1077, None),  # a green and a yellow banana side by side: two bananas, not one long one
        # a yellow apple touching a green pear, one cluster with the pear's bulb under this
        # noise (the bench's since it fuses frames): posed as one big apple the camera sees
        # through, which must send the cluster on to be split, not drop the apple
        (1005, 1005 * 7),
        (1005, 1005),
    ],
)
def test_touching_and_partly_hidden_objects_are_all_found(seed: int, noise: int | None) -> None:
    truth, seen = _random_scene_seen(seed, noise)
    assert len(seen) == len(truth)
    for t in truth:
        s = min(seen, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - np.array(t.xyz))))
        assert (s.name, s.color) == (t.name, t.color)
        assert np.linalg.norm(np.array(s.xyz) - np.array(t.xyz)) < 0.02


def test_a_pear_is_not_also_an_apple_in_its_place() -> None:
    """Random scene 1020: a pear's bulb once became a second object (an apple) under it."""
    truth, seen = _random_scene_seen(1020)
    pear = next(t for t in truth if t.name == "pear")
    near = [s for s in seen if np.linalg.norm(np.array(s.xyz[:2]) - np.array(pear.xyz[:2])) < 0.05]
    assert [s.name for s in near] == ["pear"]
    assert len(seen) == len(truth)


def test_a_cluster_next_to_something_nearer_is_partly_hidden() -> None:
    from sortbot.perception.verify import occluded

    K = np.array([[500.0, 0.0, 50.0], [0.0, 500.0, 50.0], [0.0, 0.0, 1.0]])
    depth = np.full((100, 100), 1.2)
    v, u = np.mgrid[40:60, 40:60]
    z = np.full(u.size, 1.0)  # a 20 x 20 pixel object 20 cm in front of the table
    pts = np.stack([(u.ravel() - 50) * z / 500, (v.ravel() - 50) * z / 500, z], axis=1)
    depth[40:60, 40:60] = 1.0
    assert not occluded(pts, depth, K)
    depth[40:60, 60:70] = 0.8  # something nearer right beside it
    assert occluded(pts, depth, K)
    depth[40:60, 60:70] = np.nan  # no depth there: nothing known to hide it
    assert not occluded(pts, depth, K)
    up = pts + np.array([0.0, -0.1, 0.0])  # 50 pixels up: past the top of the image
    assert occluded(up, np.full((100, 100), 1.2), K)


def test_a_pear_lying_on_its_side_is_seen_as_a_pear_lying_so() -> None:
    """Pose hypotheses cover each model's resting poses: a pear that fell over is a pear of
    its size, posed with its axis along the table where it lies."""
    pytest.importorskip("pybullet")
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.rest import resting_poses
    from sortbot.sim.world import World

    side = resting_poses("pear")[1]
    turn = {"roll": str(side.roll), "pitch": str(side.pitch), "yaw": "2.2"}
    pear = SceneObject(1, "pear", "yellow", "pear", 0.5, 0.05, 0.0, 0.104, extra=turn)
    with World(SemanticMap(objects=(pear,))) as world:
        world.settle()
        truth = world.truth().by_id(1)
        quat = world.pose(1)[1]
        axis = np.asarray(world.pybullet.getMatrixFromQuaternion(quat)).reshape(3, 3)[:, 2]
        render = KinectCamera().render(world, seed=3)
    result = perceive(render.frame, load_models())
    (seen,) = result.map
    assert (seen.name, seen.color) == ("pear", "yellow")
    assert seen.size == pytest.approx(0.104, rel=0.1)
    assert np.linalg.norm(np.array(seen.xyz) - np.array(truth.xyz)) < 0.01
    (det,) = [d for d in result.detections if d.label == "pear"]
    assert det.pose is not None
    assert render.frame.mount is not None
    robot_from_camera = render.frame.mount.robot_from_camera()[:3, :3]
    posed = robot_from_camera @ det.pose.R[:, 2]  # the pear's axis (bottom to stalk)
    assert float(posed @ axis) > np.cos(np.radians(20))


def test_a_views_table_not_its_lowest_stray_point_is_what_heights_are_measured_from() -> None:
    cube = on_table_box(0.4, 0.0, (CUBE,) * 3, (40, 80, 200))
    views = _views(cube)
    pts, col, to_obj = views[0]
    stray = np.linalg.inv(to_obj) @ np.array([0.0, 0.0, -CUBE / 2 - 0.004, 1.0])  # 4 mm under
    noisy = [(np.vstack([pts, stray[:3]]), np.vstack([col, col[:1]]), to_obj), *views[1:]]
    table = (np.array([0.0, 0.0, 1.0]), CUBE / 2)  # the origin (box centre) 25 mm above it
    lowest = build_model("cube", "box", CUBE, ("blue",), noisy)
    given = build_model("cube", "box", CUBE, ("blue",), [(*v, table) for v in noisy])
    assert lowest.height > CUBE + 0.003  # measured from the stray point
    assert abs(given.height - CUBE) < 0.002


def _one_seen(obj: SceneObject, seed: int = 3) -> tuple[SceneObject, SemanticMap]:
    pytest.importorskip("pybullet")
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.world import World

    with World(SemanticMap(objects=(obj,))) as world:
        world.settle()
        truth = world.truth().by_id(1)
        frame = KinectCamera().render(world, seed=seed).frame
    return truth, perceive(frame, load_models()).map


def test_a_carrot_standing_on_its_cut_end_is_a_carrot_of_its_length() -> None:
    """Every resting pose of a model is a hypothesis, the elongated classes' too: a carrot on
    its cut end was posed lying only, a pose the camera sees through, and missed."""
    pytest.importorskip("pybullet")
    from sortbot.sim.rest import resting_poses

    end = resting_poses("carrot")[1]
    assert abs(end.pitch) == pytest.approx(np.pi / 2, abs=0.05)  # on its end
    turn = {"roll": str(end.roll), "pitch": str(end.pitch), "yaw": "0.8"}
    carrot = SceneObject(1, "carrot", "orange", "cylinder", 0.5, -0.05, 0.0, 0.126, extra=turn)
    truth, seen = _one_seen(carrot)
    (s,) = seen
    assert (s.name, s.color) == ("carrot", "orange")
    assert s.size == pytest.approx(0.126, rel=0.1)
    assert np.linalg.norm(np.array(s.xyz) - np.array(truth.xyz)) < 0.01


def test_an_apple_the_image_border_cuts_is_still_an_apple() -> None:
    """What is in view of an object the border cuts tells what it is when it is distinctive (a
    posed model is verified by its points inside the image): named, not 'unidentified'."""
    from sortbot.perception.pipeline import UNIDENTIFIED

    # the image's lower border crosses the table at x ~ 0.896: a third of the apple is out
    apple = SceneObject(1, "apple", "green", "sphere", 0.88, 0.1, 0.0, 0.09)
    truth, seen = _one_seen(apple)
    (s,) = seen
    assert UNIDENTIFIED not in s.extra
    assert (s.name, s.color) == ("apple", "green")
    assert s.size == pytest.approx(0.09, rel=0.1)
    assert np.linalg.norm(np.array(s.xyz) - np.array(truth.xyz)) < 0.01


def test_a_pear_the_camera_sees_in_two_pieces_is_one_pear() -> None:
    """A pear lying on its side hides part of itself: its neck and bulb are two clusters 16
    mm apart, each posed as a pear the camera sees through. Recognised together they are one
    pear of its size (lying scene 1000)."""
    turn = {"roll": "-1.9245", "pitch": "0.8202", "yaw": "1.0754"}
    pear = SceneObject(1, "pear", "green", "pear", 0.6943, -0.1527, 0.0, 0.103, extra=turn)
    truth, seen = _one_seen(pear)
    (s,) = seen
    assert (s.name, s.color) == ("pear", "green")
    assert s.size == pytest.approx(0.103, rel=0.1)
    assert np.linalg.norm(np.array(s.xyz) - np.array(truth.xyz)) < 0.01


def _most_at_once(workers: int, tasks: int) -> int:
    """How many of ``tasks`` tasks the recognition pool of ``workers`` threads runs at once."""
    lock, running, most = threading.Lock(), [0], [0]
    release = threading.Event()

    def task() -> None:
        with lock:
            running[0] += 1
            most[0] = max(most[0], running[0])
        release.wait(0.3)  # long enough for every free thread to take a task
        with lock:
            running[0] -= 1

    futures = [_pool(workers).submit(task) for _ in range(tasks)]
    for f in futures:
        f.result(timeout=10)
    return most[0]


def test_the_recognition_pool_has_the_threads_asked_each_time() -> None:
    # the first call's number of threads is not the pool of every later call
    assert _most_at_once(2, 4) == 2
    assert _most_at_once(3, 4) == 3
    assert _most_at_once(2, 4) == 2
    assert _pool(3) is _pool(3) and _pool(2) is not _pool(3)


@pytest.mark.parametrize(
    ("container", "content"),
    [
        # a silver can standing in a gray bin (held-out desk): one cluster with the bin
        (("bin", "gray", 0.35, -0.55, 0.28), ("can", "silver", 0.36, -0.55, 0.12)),
        # a banana in a brown box (held-out market): one cluster with the box
        (("box", "brown", 0.78, 0.05, 0.24), ("banana", "yellow", 0.79, 0.08, 0.18)),
        # a carrot in a tray, its own cluster: on the table it showed the floor's height too
        (("tray", "gray", 0.42, -0.40, 0.27), ("carrot", "orange", 0.384, -0.452, 0.12)),
    ],
)
def test_what_lies_in_a_container_is_found_on_its_floor(
    container: tuple[str, str, float, float, float], content: tuple[str, str, float, float, float]
) -> None:
    """Where an object meets a container of a near colour the voxels blend the two, and the
    clustering joined them: the container was accepted and its contents lost. The points its
    posed model does not cover are recognised, on its floor; and so is what lies in one as a
    cluster of its own."""
    pytest.importorskip("pybullet")
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.world import World

    objs = tuple(
        SceneObject(k + 1, name, color, "box", x, y, 0.7, size)
        for k, (name, color, x, y, size) in enumerate((container, content))
    )
    with World(SemanticMap(objects=objs)) as world:
        world.settle()
        truth = world.truth()
        assert world.container_of(2) == 1
        frame = KinectCamera().render(world, seed=5).frame
    seen = perceive(frame, load_models()).map
    assert len(seen) == 2
    for t in truth:
        s = min(seen, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - np.array(t.xyz))))
        assert (s.name, s.color) == (t.name, t.color)
        assert s.size == pytest.approx(t.size, rel=0.1)
        assert np.linalg.norm(np.array(s.xyz) - np.array(t.xyz)) < 0.015


@pytest.mark.parametrize("noise", [7119, 5])
def test_a_pear_touching_an_apple_and_an_orange_is_kept_where_it_is(noise: int) -> None:
    """Crowded scene 1017's corner: the pear is a cluster of its own, and its side is in the
    cluster of the yellow apple and the orange it touches; split, that side alone is posed as
    a pear the camera sees through. The two are one pear, posed as its own cluster's pose
    explains both (posed as the side's, the camera saw through it and neither was kept), and
    centred at that pose's origin (the footprint of both put it 9 mm off)."""
    pytest.importorskip("pybullet")
    objs = (
        SceneObject(1, "orange", "orange", "sphere", 0.6742, 0.1832, 0.6566, 0.066),
        SceneObject(2, "apple", "yellow", "sphere", 0.5934, 0.1743, 0.6714, 0.094),
        SceneObject(3, "pear", "green", "pear", 0.6557, 0.1247, 0.6685, 0.085),
    )
    truth, seen = _settled_and_seen(objs, noise)
    assert sorted(s.name for s in seen) == ["apple", "orange", "pear"]
    for t in truth:
        s = min(seen, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - np.array(t.xyz))))
        assert (s.name, s.color) == (t.name, t.color)
        assert s.size == pytest.approx(t.size, rel=0.1)
        assert np.linalg.norm(np.array(s.xyz) - np.array(t.xyz)) < 0.006


@pytest.mark.parametrize("noise", [7014, 7007])
def test_a_cup_beyond_its_usual_sizes_is_no_cube(noise: int) -> None:
    """Beyond scene 1002's cup: a 6 cm red cup (cups usually come in 8-10.5 cm) was taken for
    a 4.9 cm cube, whose shape fits it far worse (scores 18 against 33; the cup's size 35 %
    off its usual ones counted in full). Beside it an egg and a cube at sizes beyond and
    within their usual ones stay what they are."""
    pytest.importorskip("pybullet")
    objs = (
        SceneObject(1, "cup", "red", "cylinder", 0.668, 0.13, 0.655, 0.060),
        SceneObject(2, "egg", "white", "ellipsoid", 0.276, 0.0, 0.646, 0.042),
        SceneObject(3, "cube", "green", "box", 0.428, 0.112, 0.6445, 0.039),
    )
    truth, seen = _settled_and_seen(objs, noise)
    assert len(seen) == len(truth)
    wrong = []
    for t in truth:
        s = min(seen, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - np.array(t.xyz))))
        if (s.name, s.color) != (t.name, t.color) or abs(s.size - t.size) > 0.1 * t.size:
            wrong.append(f"{t.color} {t.name} {t.size:.3f} seen as {s.color} {s.name} {s.size:.3f}")
    assert wrong == []


@pytest.mark.parametrize(
    "objs",
    [
        # containers_beyond 1002: a 0.42 m bin (12 cm walls) was a 0.415 basket (10 cm walls)
        (SceneObject(1, "bin", "black", "box", 0.3972, -0.31, 0.685, 0.42),),
        # containers_beyond 1003: a 0.42 m gray bin holding a ball and a banana was missed
        (
            SceneObject(1, "ball", "blue", "sphere", 0.5991, 0.2309, 0.664, 0.061),
            SceneObject(2, "banana", "yellow", "cylinder", 0.4003, 0.3113, 0.6462, 0.154),
            SceneObject(3, "bin", "gray", "box", 0.4296, 0.31, 0.685, 0.42),
        ),
    ],
    ids=["bin", "bin-holding-two"],
)
def test_containers_at_the_ends_of_their_sizes_are_what_they_are(
    objs: tuple[SceneObject, ...],
) -> None:
    """Containers are supported up to 1.4x their largest size; modelled at their own bands
    only, a 0.42 m bin was missed or taken for a basket (a bin's walls keep their height
    whatever its size: the basket's lower walls fitted the bin's model scaled up). What lies
    in one is found too."""
    pytest.importorskip("pybullet")
    truth, seen = _settled_and_seen(objs, 5)
    wrong = []
    for t in truth:
        s = min(seen, key=lambda o: float(np.linalg.norm(np.array(o.xyz) - np.array(t.xyz))))
        if (s.name, s.color) != (t.name, t.color) or abs(s.size - t.size) > 0.1 * t.size:
            wrong.append(f"{t.color} {t.name} {t.size:.3f} seen as {s.color} {s.name} {s.size:.3f}")
    assert wrong == [] and len(seen) == len(truth)


@pytest.mark.parametrize("noise", [1, 2, 7014])
def test_a_container_at_its_smallest_size_is_seen(noise: int) -> None:
    """containers_beyond 1002: a 0.22 m tray holding an orange was missed: its lowest band's
    0.27 m model, the scaled ICP started at the model's own size, stopped at 0.256 and
    explained a fifth of the tray loosely; started at the tray's measured size it fits."""
    pytest.importorskip("pybullet")
    objs = (
        SceneObject(1, "tray", "gray", "box", 0.413, 0.38, 0.645, 0.22),
        SceneObject(2, "orange", "orange", "sphere", 0.358, 0.368, 0.671, 0.08),
    )
    _, seen = _settled_and_seen(objs, noise)
    trays = [o for o in seen if o.name == "tray"]
    assert len(trays) == 1 and abs(trays[0].size - 0.22) < 0.022


def _settled_and_seen(
    objs: tuple[SceneObject, ...], noise: int
) -> tuple[tuple[SceneObject, ...], tuple[SceneObject, ...]]:
    """The simulator's truth for ``objs`` once they have settled, and what perception sees in
    one Kinect frame of them (camera noise seed ``noise``)."""
    from sortbot.sim.camera import KinectCamera
    from sortbot.sim.world import World

    with World(SemanticMap(objects=objs)) as world:
        world.settle()
        truth = world.truth()
        frame = KinectCamera().render(world, seed=noise).frame
    return tuple(truth), tuple(perceive(frame, load_models()).map)


@pytest.mark.parametrize("noise", [7021, 5])
def test_a_ball_behind_a_bins_wall_is_its_size(noise: int) -> None:
    """containers_beyond 1003: a 6.1 cm ball against the far wall of a 0.42 m bin shows the
    camera its top over the front wall; the sphere fitted to that cap came out 0.054 (11 %
    under), floating 12 mm above the bin's floor. Resting on the floor it is its size."""
    pytest.importorskip("pybullet")
    objs = (
        SceneObject(1, "bin", "gray", "box", 0.43, 0.31, 0.685, 0.42),
        SceneObject(2, "ball", "blue", "sphere", 0.599, 0.231, 0.664, 0.061),
    )
    _, seen = _settled_and_seen(objs, noise)
    balls = [o for o in seen if o.name == "ball"]
    assert len(balls) == 1 and abs(balls[0].size - 0.061) < 0.0061
