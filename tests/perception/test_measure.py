"""Colour names, sizes and positions from a cluster's own points; eqs. 6-8; eqs. 9-11."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import cast

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from sortbot import data_dir
from sortbot.perception.cluster import color_split
from sortbot.perception.color import ColorTable, cluster_color, hsv_cone
from sortbot.perception.config import PerceptionConfig
from sortbot.perception.context import Context
from sortbot.perception.errors import PerceptionError
from sortbot.perception.geometry import (
    extent_on_table,
    fit_sphere,
    sphere_extent,
    sphere_segments,
    standing_poses,
)
from sortbot.perception.grid import LISTED_GAP, radius_neighbors, search_grid
from sortbot.perception.matching import (
    l1,
    nearest_descriptors,
    set_distance,
    set_stats,
    support,
)
from sortbot.perception.models import ObjectModel, class_ranges, smooth_cloud
from sortbot.perception.neighbourhood import (
    ABOUT_MEAN,
    ABOUT_POINT,
    block_buffers,
    block_covariance,
    block_within,
    cell_at,
    found_covariance,
    gather_block,
    workspace,
)
from sortbot.perception.plane import Plane, above_table, ransac_plane
from sortbot.perception.pose import (
    FLOOR_PERCENTILE,
    SINK,
    Pose,
    _best_triple,
    _nearest,
    best_start,
    icp,
    model_grid,
    ransac_pose,
    residual,
    rigid_fit,
    scaled_icp,
)
from sortbot.perception.preprocess import pass_through, voxel_grid
from sortbot.perception.recognise import _clearest, set_distances
from sortbot.perception.shot import DESCRIPTOR_LEN
from sortbot.perception.verify import (
    Hypothesis,
    VerifyParams,
    color_match,
    plausible,
    size_outside,
)
from sortbot.sensor.pcd import read_pcd
from tests.perception.synth import object_cloud, on_table_box, on_table_sphere

TABLE = ColorTable.load()


@pytest.mark.parametrize(
    ("rgb", "name"),
    [
        ((200, 30, 35), "red"),
        ((120, 190, 50), "green"),
        ((245, 230, 60), "yellow"),
        ((250, 140, 20), "orange"),
        ((140, 90, 45), "brown"),
        ((40, 80, 200), "blue"),
        ((235, 235, 235), "white"),
        ((40, 40, 40), "black"),
        ((120, 18, 21), "red"),  # a shaded red stays red
    ],
)
def test_colour_names(rgb: tuple[int, int, int], name: str) -> None:
    assert TABLE.name_of(rgb) == name


def test_colour_of_a_cluster_ignores_highlights_and_edges() -> None:
    rgb = np.tile(np.array([[120, 190, 50]], np.uint8), (100, 1))
    rgb[:20] = 255  # specular highlight
    rgb[20:30] = 20  # dark silhouette
    assert cluster_color(rgb, TABLE) == "green"


def test_colour_names_are_lexicon_colours() -> None:
    lexicon = json.loads((data_dir() / "lexicon" / "concepts.json").read_text("utf-8"))
    assert set(TABLE.names) - set(lexicon["colors"]) <= {"silver"}


def test_hsv_cone_puts_greys_on_the_axis() -> None:
    cone = hsv_cone(np.array([[128, 128, 128], [255, 0, 0]]))
    np.testing.assert_allclose(cone[0], [0, 0, 128 / 255], atol=1e-9)
    np.testing.assert_allclose(cone[1], [1, 0, 1], atol=1e-9)


def _cap(center: np.ndarray, r: float, n: int = 800, seed: int = 0) -> np.ndarray:
    """The upper-front cap of a sphere (what a tilted camera sees)."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n * 3, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    v = v[(v[:, 2] > -0.2) & (v[:, 0] > -0.3)][:n]
    return center + r * v


def test_sphere_fit_from_a_visible_cap() -> None:
    c = np.array([0.4, 0.1, 0.04])
    pts = _cap(c, 0.04) + np.random.default_rng(1).normal(0, 0.0008, (800, 3))
    centre, r = fit_sphere(pts)
    assert np.linalg.norm(centre - c) < 0.002 and abs(r - 0.04) < 0.002
    ext = sphere_extent(pts, Plane((0.0, 0.0, 1.0), 0.0))
    assert abs(ext.size - 0.08) < 0.004


def test_box_extent_and_standing_poses() -> None:
    rng = np.random.default_rng(0)
    yaw = 0.5
    rot = Rotation.from_euler("z", yaw).as_matrix()
    top = np.c_[rng.uniform(-0.1, 0.1, 2000), rng.uniform(-0.05, 0.05, 2000), np.full(2000, 0.06)]
    side = np.c_[rng.uniform(-0.1, 0.1, 800), np.full(800, -0.05), rng.uniform(0.01, 0.06, 800)]
    pts = np.vstack([top, side]) @ rot.T + [0.4, 0.0, 0.0]
    ext = extent_on_table(pts, Plane((0.0, 0.0, 1.0), 0.0))
    assert abs(ext.length - 0.2) < 0.005 and abs(ext.width - 0.1) < 0.005
    assert abs(ext.height - 0.06) < 0.002 and abs(ext.size - 0.2) < 0.005
    np.testing.assert_allclose(ext.center, [0.4, 0.0, 0.03], atol=0.003)
    axes = [r[:, 0] for r, _ in standing_poses(ext)]
    assert min(np.linalg.norm(a - rot[:, 0]) for a in axes) < 0.02
    with pytest.raises(PerceptionError):
        extent_on_table(np.zeros((2, 3)), Plane((0.0, 0.0, 1.0), 0.0))


def test_set_distance_eqs_6_to_8() -> None:
    rng = np.random.default_rng(0)
    a = rng.random((30, DESCRIPTOR_LEN))
    b = rng.random((40, DESCRIPTOR_LEN))
    sa, sb = set_stats(a), set_stats(b)
    expect = l1(a.mean(0), b.mean(0)) + l1(a.std(0), b.std(0))  # numpy std: eq. 7's 1/|A|
    assert set_distance(sa, sb) == pytest.approx(expect)
    assert set_distance(sa, sa) == 0.0
    with pytest.raises(PerceptionError):
        set_stats(np.zeros((0, DESCRIPTOR_LEN)))


def test_set_distances_at_once_are_eq_6_pair_by_pair_to_the_bit() -> None:
    """A cluster's distance to every model that may be it, in one call (``_candidates``), is
    the number eq. 6 gives each pair alone: the shortlist's order cannot change. Sets of mixed
    float32 and float64 descriptors, as a cluster's and the models' are."""
    rng = np.random.default_rng(3)
    scene = set_stats(rng.random((25, DESCRIPTOR_LEN)).astype(np.float32))
    others = [set_stats(rng.random((int(k), DESCRIPTOR_LEN))) for k in rng.integers(2, 90, 17)]
    others.append(set_stats(rng.random((9, DESCRIPTOR_LEN)).astype(np.float32) ** 3))
    got = set_distances(scene, others)
    assert got == [set_distance(scene, o) for o in others]
    assert all(isinstance(d, float) for d in got)
    assert set_distances(scene, []) == []


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_set_stats_are_numpys_mean_and_deviation_to_the_bit(dtype: type) -> None:
    """eq. 7 in one pass over a set (a kernel): the same numbers as numpy's column means of
    the set in float64 and of its squared deviations, to the last bit (the model statistics
    the cache keeps were computed so)."""
    rng = np.random.default_rng(1)
    for k in (1, 2, 7, 9, 160, 333):
        d: np.ndarray = (
            rng.random((k, DESCRIPTOR_LEN)) * (rng.random(DESCRIPTOR_LEN) < 0.3)
        ).astype(dtype)
        x = d.astype(np.float64)
        dev = x - x.mean(axis=0)
        stats = set_stats(d)
        assert stats.centroid.tobytes() == x.mean(axis=0).tobytes()
        assert stats.std.tobytes() == np.sqrt((dev * dev).mean(axis=0)).tobytes()
        assert stats.count == k


def test_nearest_descriptors() -> None:
    rng = np.random.default_rng(0)
    model = rng.random((50, DESCRIPTOR_LEN)).astype(np.float32)
    scene = model[[3, 7, 11]] + 0.001
    i, j, d = nearest_descriptors(scene, model)
    assert j.tolist() == [3, 7, 11] and i.tolist() == [0, 1, 2] and (d < 0.1).all()


def test_nearest_descriptors_on_the_models_support() -> None:
    """Compared on the dimensions the model's descriptors use, as on all of them: the same
    nearest descriptors and distances, the scene's values elsewhere counted in full."""
    rng = np.random.default_rng(1)
    model = rng.random((60, DESCRIPTOR_LEN)).astype(np.float32)
    model[:, rng.random(DESCRIPTOR_LEN) < 0.7] = 0.0  # most bins empty, as CSHOT's colour part
    scene = (model[rng.integers(0, 60, 25)] + rng.normal(0, 0.05, (25, DESCRIPTOR_LEN))).astype(
        np.float32
    )
    cols = support(model)
    assert (
        0 < len(cols) < DESCRIPTOR_LEN
        and (model[:, np.setdiff1d(range(DESCRIPTOR_LEN), cols)] == 0).all()
    )
    full = nearest_descriptors(scene, model)
    on = nearest_descriptors(
        scene, np.ascontiguousarray(model[:, cols]), columns=cols, norms2=(model * model).sum(1)
    )
    assert full[1].tolist() == on[1].tolist() and full[0].tolist() == on[0].tolist()
    np.testing.assert_allclose(full[2], on[2], rtol=1e-4)
    ratio = nearest_descriptors(scene, model, max_ratio=0.9)
    assert set(ratio[0].tolist()) <= set(full[0].tolist())


def test_arun_fit_ransac_and_icp_recover_a_pose() -> None:
    rng = np.random.default_rng(0)
    r = Rotation.random(random_state=4).as_matrix()
    t = np.array([0.3, -0.1, 1.0])
    p = rng.uniform(-0.05, 0.05, (200, 3))
    q = p @ r.T + t
    pose = rigid_fit(p, q)  # eqs. 9-10
    np.testing.assert_allclose(pose.R, r, atol=1e-9)
    np.testing.assert_allclose(pose.t, t, atol=1e-9)
    noisy = q.copy()
    noisy[:120] = rng.uniform(-0.05, 0.05, (120, 3)) + t  # 60% wrong correspondences
    pose2, inl = ransac_pose(p, noisy, 0.004)
    assert inl[120:].all() and np.abs(pose2.R - r).max() < 1e-6
    start = Pose(Rotation.from_rotvec([0.05, 0, 0]).as_matrix() @ r, t + 0.003)
    _, fitness, rmse = icp(p, q, start, 0.02, 30)
    assert fitness == 1.0 and rmse < 1e-4
    composed = Pose(np.eye(3), np.array([1.0, 0, 0])).compose(pose)  # eq. 11
    np.testing.assert_allclose(composed.t, t + np.array([1.0, 0, 0]))
    with pytest.raises(PerceptionError):
        rigid_fit(p[:2], q[:2])


@pytest.mark.parametrize("n", [12, 40, 64, 150])
def test_ransac_picks_and_counts_as_scoring_every_triple_in_full(n: int) -> None:
    """RANSAC's hypotheses: three distinct correspondences a row (the first three of a row's
    random ranks, as a full sort of the row gives them, up to 64 correspondences), and of the
    triples the first with most inliers, with its inliers: as counting every correspondence of
    every triple (the count gives a triple up once it cannot beat the best)."""
    rng = np.random.default_rng(n)
    r = Rotation.random(random_state=n).as_matrix()
    p = rng.uniform(-0.05, 0.05, (n, 3))
    q = p @ r.T + np.array([0.2, 0.0, 0.9]) + rng.normal(0, 0.002, (n, 3))
    q[: n // 2] = rng.uniform(-0.05, 0.05, (n // 2, 3)) + np.array([0.2, 0.0, 0.9])
    draws = np.random.default_rng(0).random((500, n))
    pick = np.argsort(draws, axis=1)[:, :3] if n <= 64 else rng.integers(0, n, (500, 3))
    best, best_in = -1, np.zeros(n, dtype=bool)
    for a, b, c in pick:  # every triple a rigid motion can map, scored on every pair
        tri = [a, b, c]
        dp = np.linalg.norm(p[tri][:, None] - p[tri][None], axis=2)
        dq = np.linalg.norm(q[tri][:, None] - q[tri][None], axis=2)
        area = np.linalg.norm(np.cross(p[b] - p[a], p[c] - p[a]))
        off = dp[np.triu_indices(3, 1)]
        if np.abs(dp - dq).max() > 0.008 or area <= 1e-6 or off.min() <= 0:
            continue
        fit = rigid_fit(p[tri], q[tri])
        here = np.linalg.norm(fit.apply(p) - q, axis=1) < 0.004
        if here.sum() > best:
            best, best_in = int(here.sum()), here
    inliers = np.zeros(n, dtype=np.bool_)
    assert _best_triple(p, q, pick.astype(np.int64), 0.004, inliers) == best
    assert inliers.tolist() == best_in.tolist()
    if n <= 64:  # ransac_pose draws the same triples
        refit = rigid_fit(p[best_in], q[best_in])
        keep = np.linalg.norm(refit.apply(p) - q, axis=1) < 0.004
        pose, found = ransac_pose(p, q, 0.004)
        assert found.tolist() == keep.tolist()
        np.testing.assert_allclose(pose.R, rigid_fit(p[keep], q[keep]).R, atol=1e-12)


def test_nearest_model_point_is_the_brute_force_one() -> None:
    """The ring search with its distance bounds finds what comparing every point finds: the
    nearest model point within the radius (none beyond it), for queries on, near, inside and
    far from a model, and outside its grid."""
    rng = np.random.default_rng(5)
    model = rng.normal(0.0, 0.03, (2000, 3))
    model[:700] = model[:700] / np.linalg.norm(model[:700], axis=1)[:, None] * 0.05  # a shell
    grid = model_grid(model)
    queries = np.concatenate(
        [
            model[::7] + rng.normal(0.0, 0.002, (286, 3)),
            rng.uniform(-0.12, 0.12, (600, 3)),  # in and beyond the grid
            model[:50],  # on model points
        ]
    )
    for radius in (0.004, 0.01, 0.02, 0.05):
        got = np.empty(len(queries), dtype=np.int64)
        d2 = np.empty(len(queries))
        _nearest(
            grid.ordered,
            grid.cells,
            grid.gaps,
            *grid.listed,
            queries,
            np.eye(3),
            np.zeros(3),
            1.0,
            radius,
            got,
            d2,
        )
        # the indices are rows of the points in cell order, each the model point it names
        np.testing.assert_array_equal(grid.ordered, grid.points[grid.order])
        table = ((queries[:, None, :] - grid.ordered[None, :, :]) ** 2).sum(axis=2)
        want = np.argmin(table, axis=1)
        within = table[np.arange(len(queries)), want] <= radius * radius
        np.testing.assert_array_equal(got, np.where(within, want, -1))
        np.testing.assert_array_equal(d2[within], table[np.arange(len(queries)), want][within])
        assert np.isinf(d2[~within]).all()


def test_a_cells_list_holds_the_point_nearest_anywhere_in_it() -> None:
    """Each cell near the model lists every point that is nearest somewhere in it (queries
    all over the cell, its corners included), and lists few: the points another is nearer
    than all over the cell are left off. A cell far from every point lists none."""
    rng = np.random.default_rng(8)
    model = rng.normal(0.0, 0.03, (1500, 3))
    model[:600] = model[:600] / np.linalg.norm(model[:600], axis=1)[:, None] * 0.04
    grid = model_grid(model)
    heads, rows = grid.listed
    origin, cell, dims, _, _ = grid.cells
    listed = np.flatnonzero(np.diff(heads) > 0)
    assert set(listed.tolist()) == set(np.flatnonzero(grid.gaps <= LISTED_GAP).tolist())
    assert len(rows) < 20 * len(listed)  # not every point near the cell
    corners = np.array([[a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)], float)
    for c in rng.choice(listed, 300, replace=False):
        ijk = np.array(np.unravel_index(c, tuple(dims)), dtype=np.float64)
        inside = origin + (ijk + np.vstack([rng.random((40, 3)), corners * (1 - 1e-12)])) * cell
        table = ((inside[:, None, :] - grid.ordered[None, :, :]) ** 2).sum(axis=2)
        assert set(np.argmin(table, axis=1).tolist()) <= set(rows[heads[c] : heads[c + 1]].tolist())


def test_the_floor_holds_the_posed_model_out_of_the_table() -> None:
    """The scaled ICP lifts a model its fit sinks into the table until its floor percentile
    point is ``SINK`` under it, and a model that stays above the table is posed as without
    a floor (the lift is skipped when too few of its points lie under that level)."""
    rng = np.random.default_rng(11)
    shell = rng.normal(0.0, 1.0, (3000, 3))
    shell = shell / np.linalg.norm(shell, axis=1)[:, None] * 0.04  # a ball, origin at its centre
    table = Plane((0.0, 0.0, 1.0), 0.0)
    scene = shell[shell[:, 2] > 0.0][::4] + np.array([0.0, 0.0, 0.03])  # its top, sunk 1 cm
    start = Pose(np.eye(3), np.array([0.0, 0.0, 0.025]))
    pose, scale, _, _ = scaled_icp(shell, scene, start, 0.01, 10, floor=table)
    heights = table.heights(pose.apply(shell * scale))
    assert np.percentile(heights, FLOOR_PERCENTILE) >= -SINK - 1e-9
    above = shell[shell[:, 2] > 0.0][::4] + np.array([0.0, 0.0, 0.05])  # resting on the table
    start = Pose(np.eye(3), np.array([0.002, 0.0, 0.052]))
    lifted = scaled_icp(shell, above, start, 0.01, 10, floor=table)
    free = scaled_icp(shell, above, start, 0.01, 10)
    np.testing.assert_array_equal(lifted[0].t, free[0].t)
    assert lifted[1:] == free[1:]


def test_radius_neighbours_are_the_brute_force_ones() -> None:
    """Scanning only the cells the ball reaches finds every point within the radius, each
    once, with its squared distance (queries inside, at the edge of and outside the grid), in
    the grid's cell order (the order the descriptors' sums take: skipping cells must not
    reorder them)."""
    rng = np.random.default_rng(8)
    pts = rng.uniform(-0.05, 0.05, (3000, 3))
    queries = np.concatenate([pts[::30], rng.uniform(-0.08, 0.08, (200, 3))])
    idx = np.empty(len(pts), dtype=np.int64)
    d2 = np.empty(len(pts))
    for radius in (0.003, 0.01, 0.03):
        grid = search_grid(pts, radius)
        rank = np.empty(len(pts), dtype=np.int64)
        rank[grid.order] = np.arange(len(pts))
        for q in queries:
            n = radius_neighbors(q, grid.points, grid.cells, radius, idx, d2)
            want = np.flatnonzero(((pts - q) ** 2).sum(axis=1) <= radius * radius)
            assert sorted(idx[:n].tolist()) == want.tolist()
            assert (np.diff(rank[idx[:n]]) > 0).all()
            np.testing.assert_array_equal(d2[:n], ((pts[idx[:n]] - q) ** 2).sum(axis=1))


def _kinect_above_table() -> np.ndarray | None:
    """The points above the table of PCL's real Kinect sample frame on a 3 mm grid (None when
    the PCL sample clouds are not next to the repository)."""
    root = Path(__file__).parents[2]  # the repository, or a worktree one folder further in
    found = [
        up / "shared/data/pcl/table_scene_mug_stereo_textured.pcd"
        for up in (root.parent, root.parent.parent)
    ]
    mug = next((f for f in found if f.exists()), None)
    if mug is None:
        return None
    xyz = read_pcd(mug).xyz.reshape(-1, 3).astype(np.float64)
    xyz = xyz[pass_through(xyz)]
    plane, inl = ransac_plane(xyz, 0.01)
    pts, _ = voxel_grid(xyz[above_table(xyz, plane, xyz[inl])], None, 0.003)
    return pts


def _search_cloud(cloud: str) -> np.ndarray:
    """The points the neighbour-search tests run on: a real Kinect frame's objects above the
    table (skipped without PCL's sample clouds) or a simulated scene's, voxelised at 3 mm."""
    if cloud == "kinect":
        found = _kinect_above_table()
        if found is None:
            pytest.skip("needs the PCL sample clouds in ../shared/data/pcl next to the repository")
        return found
    xyz, _ = object_cloud(
        [
            on_table_sphere(0.45, 0.0, 0.08, (200, 30, 35)),
            on_table_box(0.4, -0.12, (0.05, 0.05, 0.05), (40, 80, 200)),
        ]
    )
    pts, _ = voxel_grid(xyz, None, 0.003)
    return pts


@pytest.mark.parametrize("cloud", ["simulated", "kinect"])
def test_radius_neighbours_with_room_for_all_are_those_of_a_short_buffer(cloud: str) -> None:
    """With room for every point the search writes each candidate and counts only those
    within the radius (no branch on the distance); with less it tests each one. Both give the
    same neighbours, distances and order (the normals', ISS's and CSHOT's sums, to the last
    bit), and a short buffer keeps the first it has room for, on a real Kinect frame's
    objects and on a simulated table scene's."""
    pts = _search_cloud(cloud)
    assert len(pts) > 500
    for radius in (0.01, 0.018, 0.03):  # the normals', ISS's and CSHOT's
        grid = search_grid(pts, radius)
        roomy = (np.empty(len(pts), dtype=np.int64), np.empty(len(pts)))
        short = (np.empty(len(pts) - 1, dtype=np.int64), np.empty(len(pts) - 1))
        few = (np.empty(7, dtype=np.int64), np.empty(7))
        for q in pts[:: max(1, len(pts) // 300)]:
            n = radius_neighbors(q, pts, grid.cells, radius, *roomy)
            m = radius_neighbors(q, pts, grid.cells, radius, *short)
            k = radius_neighbors(q, pts, grid.cells, radius, *few)
            assert m == n and k == min(n, 7)
            np.testing.assert_array_equal(roomy[0][:n], short[0][:n])
            np.testing.assert_array_equal(roomy[1][:n], short[1][:n])
            np.testing.assert_array_equal(roomy[0][:k], few[0][:k])
            want = ((pts - q) ** 2).sum(axis=1) <= radius * radius
            assert sorted(roomy[0][:n].tolist()) == np.flatnonzero(want).tolist()


@pytest.mark.parametrize("cloud", ["simulated", "kinect"])
def test_a_cells_block_gives_each_point_its_radius_neighbours_in_their_order(cloud: str) -> None:
    """Normals and ISS go through a cloud cell by cell: each point keeps those of its cell's
    candidates within the radius, which must be the neighbours the point's own search finds,
    in its order (the sums of the scatter, to the last bit), and the scatter the same to the
    bit, on a real Kinect frame's objects and on a simulated table scene's."""
    pts = _search_cloud(cloud)
    blk = block_buffers(len(pts))
    ws = workspace(len(pts))
    cov = np.empty((3, 3))
    for radius, cell_radius in ((0.01, 0.01), (0.018, 0.018), (0.012, 0.018)):  # ISS's grid
        grid = search_grid(pts, cell_radius)
        checked = 0
        for s in range(0, len(pts), max(1, len(pts) // 400)):
            c = cell_at(grid.starts, s)
            assert grid.starts[c] <= s < grid.starts[c + 1]
            nc = gather_block(pts, grid.cells, c, radius, blk)
            q = pts[grid.order[s]]
            m = block_within(blk, nc, q, radius)
            n = radius_neighbors(q, pts, grid.cells, radius, ws[0], ws[1])
            assert m == n
            np.testing.assert_array_equal(blk[0][blk[2][:m]], ws[0][:n])
            for centre in (ABOUT_MEAN, ABOUT_POINT):
                scale = block_covariance(q, blk, m, centre, cov)
                assert scale == found_covariance(q, pts, n, radius, centre, ws)
                np.testing.assert_array_equal(cov, ws[4])
            checked += 1
        assert checked > 300


def test_best_start_is_the_best_of_scoring_each_start() -> None:
    """One kernel call ranks the starts as scoring each with ``residual`` does (most points
    within reach, then the smallest RMS; the first of equals), though it gives up on a
    start as soon as it cannot win."""
    rng = np.random.default_rng(3)
    model = rng.uniform(-0.04, 0.04, (1500, 3))
    grid = model_grid(model)
    r = Rotation.random(random_state=7).as_matrix()
    t = np.array([0.1, 0.0, 0.9])
    scene = (model[::6] + rng.normal(0.0, 0.001, (250, 3))) @ r.T + t
    for seed in range(6):
        turns = Rotation.random(12, random_state=seed).as_matrix()
        poses = [Pose(r, t + 0.002 * seed)] + [
            Pose(x @ r, t + 0.01 * k) for k, x in enumerate(turns)
        ]
        poses = poses[seed:] + poses[:seed] + [poses[seed]]  # the winner anywhere, and twice
        scored = [residual(grid, scene, p, 0.02) for p in poses]
        want = max(range(len(poses)), key=lambda k: (scored[k][0], -scored[k][1]))
        k, fitness, rmse = best_start(grid, scene, poses, 0.02)
        assert k == want and fitness == scored[want][0]
        assert rmse == pytest.approx(scored[want][1], rel=1e-12)
    far = [Pose(np.eye(3), t + 1.0), Pose(np.eye(3), t + 2.0)]  # nothing within reach
    assert best_start(grid, scene, far, 0.02) == (0, 0.0, np.inf)


def _model(colors: tuple[str, ...], rgb: tuple[tuple[int, int, int], ...]) -> ObjectModel:
    k = np.zeros((3, 3))
    return ObjectModel(
        "apple",
        "sphere",
        0.09,
        colors,
        k,
        np.zeros((3, DESCRIPTOR_LEN), np.float32),
        np.zeros((3, 9), np.float32),
        k,
        size_range=(0.085, 0.095),
        rgb=rgb,
    )


def test_colour_and_size_consistency_with_a_model() -> None:
    m = _model(("red", "green"), ((200, 30, 35), (120, 190, 50)))
    de, name = color_match(m, np.array([198, 32, 36]), "red")
    assert name == "red" and de < 2
    de_t, _ = color_match(m, np.array([215, 40, 30]), "red")  # a tomato's red is further
    assert de_t > de
    assert color_match(m, np.array([40, 80, 200]), "blue")[0] > 15
    assert size_outside(m, 0.09) == 0.0 and size_outside(m, 0.1) == pytest.approx(5.0)
    params = VerifyParams()
    assert plausible(m, de, 0.11, params) and not plausible(m, de, 0.14, params)
    assert not plausible(m, 30.0, 0.09, params)
    unnamed = _model(("red",), ())
    assert color_match(unnamed, np.array([0, 0, 0]), "red") == (0.0, "red")
    assert color_match(unnamed, np.array([0, 0, 0]), "blue")[0] == np.inf


def test_a_size_between_a_class_s_bands_is_the_class_s() -> None:
    # the models are built at a class's two bands; a 7 cm tomato between them is a tomato,
    # but a basket's walls keep their height, so a container keeps to its own bands
    entries = [
        {"label": "tomato", "size": 0.0585, "size_range": [0.055, 0.062]},
        {"label": "tomato", "size": 0.084, "size_range": [0.080, 0.088]},
        {"label": "basket", "size": 0.27, "size_range": [0.26, 0.28]},
        {"label": "basket", "size": 0.31, "size_range": [0.30, 0.32]},
        {"label": "scan", "size": 0.05},
    ]
    assert class_ranges(entries) == {"tomato": (0.055, 0.088)}
    small = replace(_model(("red",), ()), size_range=(0.055, 0.062))
    assert size_outside(small, 0.07) > 10.0  # its own band only: as before
    whole = replace(small, class_range=(0.055, 0.088))
    assert size_outside(whole, 0.07) == 0.0
    assert size_outside(whole, 0.1) == pytest.approx(12.0)


def test_touching_spheres_come_apart() -> None:
    a = _cap(np.array([0.0, 0.0, 0.04]), 0.04, 600, seed=1)
    b = _cap(np.array([0.075, 0.0, 0.03]), 0.03, 500, seed=2)
    pts = np.vstack([a, b])
    parts = sphere_segments(pts, min_inliers=100)
    assert len(parts) == 2
    sizes = sorted(len(p) for p in parts)
    assert abs(sizes[0] - 500) < 60 and abs(sizes[1] - 600) < 60


def test_colour_split_of_two_colours_and_not_of_one() -> None:
    rgb = np.array([[250, 140, 20]] * 50 + [[230, 200, 60]] * 40, np.uint8)
    labels = color_split(rgb)
    assert labels is not None and len(set(labels[:50])) == 1 and labels[0] != labels[-1]
    assert color_split(np.array([[200, 30, 35]] * 30, np.uint8)) is None


def test_a_model_cloud_is_smoothed_onto_its_surface() -> None:
    # a 6 cm ball seen with ~1.5 mm of depth noise, as the union of a model's views is
    rng = np.random.default_rng(3)
    d = rng.normal(size=(3000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    noisy = d * (0.03 + rng.normal(0.0, 0.0015, (3000, 1)))
    lone = np.array([[0.2, 0.0, 0.0]])  # too few neighbours to fit a plane to: it stays
    out = smooth_cloud(np.vstack((noisy, lone)), 0.009)
    before = np.abs(np.linalg.norm(noisy, axis=1) - 0.03)
    after = np.abs(np.linalg.norm(out[:-1], axis=1) - 0.03)
    assert np.median(after) < 0.5 * np.median(before)
    assert np.median(np.linalg.norm(out[:-1], axis=1)) == pytest.approx(0.03, abs=0.001)
    assert np.array_equal(out[-1], lone[0])


def test_the_clearest_hypothesis_is_checked_for_free_space_only_as_far_as_needed() -> None:
    """``_clearest`` chooses what taking the best of (passes free space, rank) over every
    hypothesis chooses, the first of equals, checking free space from the best rank down
    only until one passes."""
    m = _model(("red",), ((200, 30, 35),))
    seen: list[int] = []

    class Stub:
        config = PerceptionConfig()

        def __init__(self, through: list[float]) -> None:
            self.through = through

        def sees_posed(self, model: ObjectModel, pose: Pose, scale: float) -> float:
            k = int(pose.t[0])
            seen.append(k)
            return self.through[k]

    rng = np.random.default_rng(2)
    for trial in range(40):
        n = int(rng.integers(1, 6))
        ranks = [(float(rng.integers(0, 2)), float(rng.integers(0, 3))) for _ in range(n)]
        through = [float(x) for x in rng.choice([0.0, 0.5], n)]
        hyps = [
            Hypothesis((0,), m, Pose(np.eye(3), np.array([k, 0.0, 0.0])), 1.0, 1.0, 0.001)
            for k in range(n)
        ]
        limit = Stub.config.max_free_space
        want = max(range(n), key=lambda k: ((through[k] <= limit), ranks[k], -k))
        seen.clear()
        ctx = cast(Context, Stub(through))
        got = _clearest(list(zip(ranks, hyps, strict=True)), ctx)
        assert got is hyps[want], trial
        passed = [k for k in seen if through[k] <= limit]
        assert len(passed) <= 1 and (not passed or seen[-1] == passed[0])
    assert _clearest([], cast(Context, Stub([]))) is None
