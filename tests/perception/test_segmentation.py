"""Preprocessing, table removal and clustering on synthetic and real frames."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sortbot.perception.cluster import euclidean_clusters, merge_stacked
from sortbot.perception.errors import PerceptionError
from sortbot.perception.plane import (
    HULL_FILTER_FROM,
    _monotone_chain,
    above_table,
    fit_plane_lsq,
    hull_2d,
    inside_hull,
    ransac_plane,
)
from sortbot.perception.preprocess import (
    pass_through,
    radius_outliers,
    statistical_outliers,
    voxel_grid,
)
from sortbot.sensor.pcd import read_pcd
from tests.perception.synth import on_table_box, on_table_sphere, render

MUG = Path(__file__).parents[2] / "../shared/data/pcl/table_scene_mug_stereo_textured.pcd"


def test_pass_through_drops_nan_and_out_of_range() -> None:
    pts = np.array([[0, 0, 1.0], [np.nan, 0, 1], [0, 0, 5.0], [0, 0, 0.1]])
    assert pass_through(pts, 2, 0.3, 3.0).tolist() == [True, False, False, False]
    with pytest.raises(PerceptionError, match="shape"):
        pass_through(np.zeros((3, 2)))


def test_voxel_grid_keeps_centroids_and_mean_colours() -> None:
    pts = np.array([[0.001, 0.001, 0.001], [0.003, 0.003, 0.003], [0.011, 0, 0]])
    col = np.array([[0, 0, 0], [100, 50, 200], [9, 9, 9]], dtype=np.uint8)
    out, c = voxel_grid(pts, col, 0.005)
    assert len(out) == 2 and c is not None
    i = int(np.argmin(out[:, 0]))
    np.testing.assert_allclose(out[i], [0.002] * 3)
    assert c[i].tolist() == [50, 25, 100]


def test_outlier_filters_drop_isolated_points() -> None:
    rng = np.random.default_rng(1)
    blob = rng.normal(0, 0.01, (500, 3))
    pts = np.vstack([blob, [[1.0, 1.0, 1.0]]])
    assert not statistical_outliers(pts, k=10)[-1]
    keep = radius_outliers(pts, 0.02, 3)
    assert not keep[-1] and keep[:-1].mean() > 0.95


def test_table_found_and_objects_above_it_clustered() -> None:
    frame = render(
        [
            on_table_sphere(0.4, 0.1, 0.08, (200, 30, 35)),
            on_table_box(0.3, -0.2, (0.05,) * 3, (40, 80, 200)),
        ],
        width=320,
        height=240,
    )
    pts = frame.points().reshape(-1, 3).astype(np.float64)
    pts = pts[pass_through(pts)]
    plane, inliers = ransac_plane(pts, 0.005)
    up = frame.mount.robot_from_camera()[:3, :3].T @ [0, 0, 1]  # type: ignore[union-attr]
    assert abs(abs(np.dot(plane.normal, up)) - 1) < 1e-6
    assert np.dot(plane.normal, up) > 0  # normal points to the camera side, i.e. up
    objects = pts[above_table(pts, plane, pts[inliers])]
    clusters = euclidean_clusters(objects, 0.01, min_size=20)
    assert len(clusters) == 2
    heights = sorted(plane.heights(objects[c]).max() for c in clusters)
    np.testing.assert_allclose(heights, [0.05, 0.08], atol=0.003)


def test_no_plane_in_too_few_points() -> None:
    with pytest.raises(PerceptionError, match="no plane"):
        ransac_plane(np.zeros((2, 3)))


def test_least_squares_plane_and_hull() -> None:
    rng = np.random.default_rng(0)
    xy = rng.uniform(-1, 1, (200, 2))
    pts = np.c_[xy, 0.5 + 0.001 * rng.normal(size=200)]
    plane = fit_plane_lsq(pts)
    assert abs(plane.normal[2]) > 0.999 and abs(abs(plane.d) - 0.5) < 0.01
    hull = hull_2d(xy)
    assert inside_hull(np.array([[0.0, 0.0], [5.0, 5.0]]), hull).tolist() == [True, False]


@pytest.mark.parametrize("seed", range(4))
def test_hull_sorts_only_points_that_may_be_vertices_and_finds_the_same_hull(seed: int) -> None:
    """Above ``HULL_FILTER_FROM`` points the hull sorts only those not well inside the extreme
    points' quadrilateral: the vertices are those of every point sorted, in the same order
    (round footprints, boxes with points on their edges, a 1 mm lattice: ties and collinear
    runs, a line: no hull)."""
    rng = np.random.default_rng(seed)
    angle = rng.uniform(0, 2 * np.pi, 3000)
    clouds = [
        rng.normal(0.3, 0.05, (int(rng.integers(HULL_FILTER_FROM + 1, 4000)), 2)),
        np.c_[np.cos(angle), np.sin(angle)] * rng.uniform(0, 0.04, (3000, 1)),
        np.round(rng.uniform(-0.05, 0.05, (2000, 2)), 3),
        np.r_[rng.uniform(0, 1, (500, 2)), [[0, 0], [1, 0], [1, 1], [0, 1]], [[0.5, 0]] * 3],
        np.c_[np.linspace(0, 1, 100), np.linspace(0, 2, 100)],
    ]
    for xy in clouds:
        every = np.ascontiguousarray(xy[np.lexsort((xy[:, 1], xy[:, 0]))])
        want = every[_monotone_chain(every)] if len(_monotone_chain(every)) >= 3 else xy[:0]
        assert len(xy) > HULL_FILTER_FROM
        assert hull_2d(xy).tolist() == want.tolist()


def test_clusters_respect_size_limits() -> None:
    a = np.random.default_rng(0).normal(0, 0.003, (100, 3))
    pts = np.vstack([a, a[:10] + 1.0])
    assert [len(c) for c in euclidean_clusters(pts, 0.01)] == [100, 10]
    assert [len(c) for c in euclidean_clusters(pts, 0.01, min_size=20)] == [100]
    assert [len(c) for c in euclidean_clusters(pts, 0.01, max_size=50)] == [10]
    assert euclidean_clusters(np.zeros((0, 3)), 0.01) == []


@pytest.mark.skipif(
    not MUG.exists(),
    reason="needs the PCL sample clouds in ../shared/data/pcl (next to the repository), absent here",
)
def test_real_kinect_table_scene_gives_the_mug() -> None:
    cloud = read_pcd(MUG)
    pts = cloud.xyz.reshape(-1, 3).astype(np.float64)
    pts = pts[pass_through(pts)]
    plane, inliers = ransac_plane(pts, 0.01)
    objects, _ = voxel_grid(pts[above_table(pts, plane, pts[inliers])], None, 0.003)
    clusters = euclidean_clusters(objects, 0.01, min_size=100)
    assert len(clusters) == 1  # the mug
    extent = np.ptp(objects[clusters[0]], axis=0).max()
    assert 0.08 < extent < 0.16


def test_stacked_parts_of_one_object_are_joined_side_by_side_ones_are_not() -> None:
    rng = np.random.default_rng(0)
    bulb = rng.normal(0, 0.015, (300, 3)) * [1, 1, 0.5] + [0.0, 0.0, 0.03]
    top = rng.normal(0, 0.008, (100, 3)) + np.array([0.005, 0.0, 0.09])
    beside = rng.normal(0, 0.015, (300, 3)) + np.array([0.07, 0.0, 0.03])
    pts = np.vstack([bulb, top, beside])
    clusters = [np.arange(300), np.arange(300, 400), np.arange(400, 700)]
    basis = np.array([[1.0, 0, 0], [0, 1.0, 0]])
    merged = merge_stacked(pts, clusters, basis)
    assert sorted(len(c) for c in merged) == [300, 400]
