"""The front stages on the depth image give what they give on the whole cloud."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from sortbot.perception.cluster import euclidean_clusters
from sortbot.perception.errors import PerceptionError
from sortbot.perception.front import (
    FrontParams,
    back_project,
    height_band_pixels,
    pass_through_pixels,
    table_scene,
)
from sortbot.perception.plane import (
    above_table,
    height_band,
    hull_2d,
    inside_hull,
    over_hull,
    plane_basis,
    ransac_plane,
)
from sortbot.perception.preprocess import voxel_grid
from sortbot.perception.shot import rgb_to_lab
from sortbot.sensor import RGBDFrame
from sortbot.sensor.pcd import PointCloud
from tests.perception.synth import on_table_box, on_table_sphere, render


def _frame() -> RGBDFrame:
    frame = render(
        [
            on_table_sphere(0.4, 0.1, 0.08, (200, 30, 35)),
            on_table_sphere(0.45, -0.05, 0.07, (120, 190, 50)),
            on_table_box(0.3, -0.2, (0.05,) * 3, (40, 80, 200)),
        ],
        noise=0.001,
        seed=1,
    )
    depth = frame.depth.copy()
    depth[::7, ::5] = np.nan  # invalid pixels of both kinds
    depth[3::11, ::3] = 0.0
    return RGBDFrame(frame.rgb, depth, frame.K, frame.mount)


def _up(frame: RGBDFrame) -> np.ndarray:
    assert frame.mount is not None
    up: np.ndarray = frame.mount.robot_from_camera()[:3, :3].T @ np.array([0.0, 0.0, 1.0])
    return up


def test_pass_through_pixels_is_the_depth_mask() -> None:
    d = _frame().depth
    with np.errstate(invalid="ignore"):
        expected = np.flatnonzero(np.isfinite(d) & (d >= 0.3) & (d <= 3.0))
    np.testing.assert_array_equal(pass_through_pixels(d, 0.3, 3.0), expected)


def test_back_project_is_the_frame_cloud() -> None:
    frame = _frame()
    valid = pass_through_pixels(frame.depth, 0.3, 3.0)
    pts = back_project(frame.depth, frame.K, valid)
    assert pts.dtype == np.float64
    np.testing.assert_allclose(pts, frame.points().reshape(-1, 3)[valid], atol=1e-6)
    with pytest.raises(PerceptionError, match="outside"):
        back_project(frame.depth, frame.K, np.array([frame.depth.size]))


def test_height_band_on_the_image_is_the_band_of_the_points() -> None:
    frame = _frame()
    valid = pass_through_pixels(frame.depth, 0.3, 3.0)
    pts = back_project(frame.depth, frame.K, valid)
    plane, _ = ransac_plane(pts[::4], 0.012, up=_up(frame))
    on_image = height_band_pixels(frame.depth, frame.K, (0.3, 3.0), plane, 0.008, 0.5)
    of_points = valid[height_band(pts, plane, 0.008, 0.5)]
    assert len(of_points) > 2000
    np.testing.assert_array_equal(on_image, of_points)


def test_over_hull_is_inside_hull_of_the_projections() -> None:
    rng = np.random.default_rng(0)
    pts = rng.uniform(-1, 1, (2000, 3))
    plane, _ = ransac_plane(np.c_[rng.uniform(-1, 1, (500, 2)), np.full(500, 0.5)])
    hull = hull_2d(rng.normal(0, 0.4, (300, 2)))
    expected = inside_hull(pts @ plane_basis(plane).T, hull)
    assert 0 < expected.sum() < len(pts)
    np.testing.assert_array_equal(over_hull(pts, plane, hull), expected)
    assert not over_hull(pts, plane, hull[:2]).any()  # no polygon, nothing inside


def _whole_cloud_front(frame: RGBDFrame) -> tuple[np.ndarray, np.ndarray]:
    """The front stages as they were: on all valid points of the frame."""
    valid = pass_through_pixels(frame.depth, 0.3, 3.0)
    pts = back_project(frame.depth, frame.K, valid)
    coarse = pts[:: max(1, len(pts) // 60000)]
    plane, inliers = ransac_plane(coarse, 0.012, up=_up(frame))
    above = above_table(pts, plane, coarse[inliers], 0.008, 0.5)
    obj, col = voxel_grid(pts[above], frame.rgb.reshape(-1, 3)[valid[above]], 0.003)
    assert col is not None
    return obj, col


def test_table_scene_of_a_frame_is_that_of_its_whole_cloud() -> None:
    frame = _frame()
    scene = table_scene(frame, _up(frame))
    obj, col = _whole_cloud_front(frame)
    np.testing.assert_array_equal(scene.points, obj)
    np.testing.assert_array_equal(scene.colors, col)
    p = FrontParams()
    found = euclidean_clusters(
        obj, p.cluster_tolerance, p.min_cluster, p.max_cluster, col, p.color_tolerance
    )
    assert len(scene.clusters) == len(found) == 3  # the three objects, none stacked
    for a, b in zip(scene.clusters, found, strict=True):
        np.testing.assert_array_equal(a, b)


def test_organized_and_unorganized_clouds_take_the_same_path() -> None:
    frame = _frame()
    scene = table_scene(frame, _up(frame))
    h, w = frame.depth.shape
    xyz = np.full((h * w, 3), np.nan)
    valid = pass_through_pixels(frame.depth, 0.0, np.inf)
    xyz[valid] = back_project(frame.depth, frame.K, valid)
    organized = PointCloud(xyz.reshape(h, w, 3), frame.rgb)
    loose = PointCloud(xyz[valid], frame.rgb.reshape(-1, 3)[valid])
    for cloud in (organized, loose):
        other = table_scene(cloud, _up(frame))
        np.testing.assert_array_equal(other.points, scene.points)
        assert [len(c) for c in other.clusters] == [len(c) for c in scene.clusters]
    as_float32 = table_scene(PointCloud(frame.points(), frame.rgb), _up(frame))
    assert [len(c) for c in as_float32.clusters] == pytest.approx(
        [len(c) for c in scene.clusters], abs=3
    )


def test_table_scene_refuses_what_it_cannot_use() -> None:
    frame = _frame()
    with pytest.raises(PerceptionError, match="colour"):
        table_scene(PointCloud(frame.points()))
    with pytest.raises(PerceptionError, match="RGBDFrame or a PointCloud"):
        table_scene(frame.depth)  # type: ignore[arg-type]
    blank = RGBDFrame(frame.rgb, np.zeros_like(frame.depth), frame.K, frame.mount)
    with pytest.raises(PerceptionError, match="no table"):
        table_scene(blank)


def _voxel_reference(pts: np.ndarray, col: np.ndarray, leaf: float) -> tuple[np.ndarray, ...]:
    """The voxel grid by np.unique (as it was written first)."""
    ijk = np.floor(pts / leaf).astype(np.int64)
    ijk -= ijk.min(axis=0)
    dims = ijk.max(axis=0) + 1
    key = (ijk[:, 0] * dims[1] + ijk[:, 1]) * dims[2] + ijk[:, 2]
    _, inv, counts = np.unique(key, return_inverse=True, return_counts=True)
    out = np.stack([np.bincount(inv, pts[:, k]) for k in range(3)], axis=1) / counts[:, None]
    c = col.astype(np.float64)
    mean = np.stack([np.bincount(inv, c[:, k]) for k in range(3)], axis=1) / counts[:, None]
    return out, np.clip(np.rint(mean), 0, 255).astype(np.uint8)


@pytest.mark.parametrize("spread", [0.3, 300.0])  # the second: too many cells for the fast key
def test_voxel_grid_is_the_unique_reference(spread: float) -> None:
    rng = np.random.default_rng(2)
    pts = np.vstack([rng.uniform(0, 0.05, (3000, 3)), rng.uniform(-spread, spread, (200, 3))])
    col = rng.integers(0, 256, (len(pts), 3)).astype(np.uint8)
    out, c = voxel_grid(pts, col, 0.003)
    ref_out, ref_c = _voxel_reference(pts, col, 0.003)
    np.testing.assert_array_equal(out, ref_out)
    np.testing.assert_array_equal(c, ref_c)
    with pytest.raises(PerceptionError, match="too small"):
        voxel_grid(np.array([[0.0, 0, 0], [1e9, 1e9, 1e9]]), None, 1e-3)


def _brute_force_clusters(
    pts: np.ndarray, col: np.ndarray, tol: float, color_tol: float
) -> set[frozenset[int]]:
    pairs = cKDTree(pts).query_pairs(tol, output_type="ndarray")
    lab = rgb_to_lab(col).astype(np.float64)
    dl = np.abs(lab[pairs[:, 0], 0] - lab[pairs[:, 1], 0])
    dab = np.abs(lab[pairs[:, 0], 1:] - lab[pairs[:, 1], 1:]).sum(axis=1)
    pairs = pairs[(dl + dab / 2) / 3 <= color_tol]
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), (len(pts),) * 2)
    _, labels = connected_components(graph, directed=False)
    return {frozenset(np.flatnonzero(labels == k).tolist()) for k in np.unique(labels)}


def test_euclidean_clusters_are_the_brute_force_components() -> None:
    rng = np.random.default_rng(3)
    centres = rng.uniform(-0.2, 0.2, (12, 3))
    pts = np.vstack([c + rng.normal(0, 0.01, (150, 3)) for c in centres])
    palette = np.array([[200, 30, 35], [120, 190, 50], [40, 80, 200]])
    col = (palette[rng.integers(0, 3, len(pts))] + rng.integers(-3, 4, (len(pts), 3))).astype(
        np.uint8
    )
    for color_tol in (0.0, 0.12):
        found = euclidean_clusters(pts, 0.006, 1, 10**9, col, color_tol)
        ref = _brute_force_clusters(pts, col, 0.006, color_tol if color_tol > 0 else np.inf)
        assert {frozenset(c.tolist()) for c in found} == ref
        sizes = [len(c) for c in found]
        assert sizes == sorted(sizes, reverse=True)
        ties = [c[0] for c in found if len(c) == 1]
        assert ties == sorted(ties)  # equal sizes: the one with the first point first


def test_clusters_far_apart_need_bigger_cells() -> None:
    rng = np.random.default_rng(4)
    blob = rng.normal(0, 0.002, (50, 3))
    pts = np.vstack([blob, blob + 1e6])  # 1e9 cells of 1 mm per axis would overflow the keys
    ref = _brute_force_clusters(pts, np.zeros((len(pts), 3), np.uint8), 0.001, np.inf)
    assert {frozenset(c.tolist()) for c in euclidean_clusters(pts, 0.001)} == ref
