"""The front stages of Fig. 9: pass-through, table plane, the points above the table (PCL's
``ExtractPolygonalPrismData``), voxel grid, colour-conditional Euclidean clusters.

An RGB-D frame is worked on as a depth image: the plane is fitted on every k-th valid pixel,
heights are taken on the image, and only the pixels in the height band are back-projected and
tested against the table's hull. A point cloud (organized or not) goes through the same stages
on its points. Either way the result is what the stages give on the whole cloud of
``((u - cx) z / fx, (v - cy) z / fy, z)``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.perception.arrays import Colors, Index, Points
from sortbot.perception.cluster import euclidean_clusters, merge_stacked
from sortbot.perception.errors import PerceptionError, given
from sortbot.perception.kernels import kernel
from sortbot.perception.plane import Plane, over_hull, plane_basis, ransac_plane, table_hull
from sortbot.perception.preprocess import voxel_grid
from sortbot.sensor import RGBDFrame
from sortbot.sensor.pcd import PointCloud

COARSE_POINTS = 60_000  # the plane is fitted on about this many points


@dataclass(frozen=True)
class FrontParams:
    z_range: tuple[float, float] = (0.3, 3.0)
    plane_threshold: float = 0.012
    min_table_points: int = 2000  # fewer inliers than this: there is no table
    min_height: float = 0.008
    max_height: float = 0.5
    leaf: float = 0.003  # voxel grid
    cluster_tolerance: float = 0.008
    color_tolerance: float = 0.12  # 0 turns colour-conditional clustering off
    min_cluster: int = 100
    max_cluster: int = 200_000


@dataclass(frozen=True, eq=False)
class TableScene:
    """The table and what stands on it: voxelised points (camera frame), colours, clusters."""

    plane: Plane
    points: Points
    colors: Colors
    clusters: list[Index]


Cloud = npt.NDArray[np.floating]  # (N, 3) float32 or float64, NaN where invalid


@kernel
def _valid_pixels(depth: npt.NDArray[np.floating], lo: float, hi: float) -> Index:
    h, w = depth.shape
    out = np.empty(h * w, dtype=np.int64)
    m = 0
    for v in range(h):
        for u in range(w):
            z = depth[v, u]
            if z >= lo and z <= hi:  # NaN is neither
                out[m] = v * w + u
                m += 1
    return out[:m]


@kernel
def _valid_points(xyz: Cloud, lo: float, hi: float) -> Index:
    out = np.empty(xyz.shape[0], dtype=np.int64)
    m = 0
    for p in range(xyz.shape[0]):
        x, y, z = xyz[p, 0], xyz[p, 1], xyz[p, 2]
        if np.isfinite(x) and np.isfinite(y) and z >= lo and z <= hi:
            out[m] = p
            m += 1
    return out[:m]


def pass_through_pixels(depth: npt.NDArray[np.floating], low: float, high: float) -> Index:
    """Flat (row-major) indices of the pixels whose depth lies in [low, high] (NaN: none)."""
    if depth.ndim != 2:
        raise PerceptionError(f"depth must be an (H, W) image, got {depth.shape}")
    return _valid_pixels(np.ascontiguousarray(depth), low, high)


@kernel
def _back_project(
    depth: npt.NDArray[np.floating], k: npt.NDArray[np.float64], pixels: Index
) -> Points:
    cols = depth.shape[1]
    fx, fy, cx, cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
    out = np.empty((pixels.shape[0], 3))
    for t in range(pixels.shape[0]):
        v, u = pixels[t] // cols, pixels[t] % cols
        z = np.float64(depth[v, u])
        out[t, 0] = (u - cx) * z / fx
        out[t, 1] = (v - cy) * z / fy
        out[t, 2] = z
    return out


def back_project(depth: npt.NDArray[np.floating], K: npt.ArrayLike, pixels: Index) -> Points:
    """Camera-frame points of the pixels (flat indices) of a depth image with intrinsics K:
    ``((u - cx) z / fx, (v - cy) z / fy, z)``, as :meth:`RGBDFrame.points` but in float64."""
    if depth.ndim != 2:
        raise PerceptionError(f"depth must be an (H, W) image, got {depth.shape}")
    idx = np.asarray(pixels, dtype=np.int64)
    if len(idx) and (idx.min() < 0 or idx.max() >= depth.size):
        raise PerceptionError(f"pixel indices outside the {depth.shape} image")
    return _back_project(np.ascontiguousarray(depth), np.asarray(K, dtype=np.float64), idx)


@kernel
def _band_pixels(
    depth: npt.NDArray[np.floating],
    k: npt.NDArray[np.float64],
    lo: float,
    hi: float,
    normal: npt.NDArray[np.float64],
    d: float,
    min_height: float,
    max_height: float,
) -> Index:
    rows, cols = depth.shape
    fx, fy, cx, cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
    n0, n1, n2 = normal[0], normal[1], normal[2]
    out = np.empty(rows * cols, dtype=np.int64)
    m = 0
    for v in range(rows):
        for u in range(cols):
            z = np.float64(depth[v, u])
            if not (z >= lo and z <= hi):
                continue
            # the point back_project gives, and its height n . p + d
            h = ((u - cx) * z / fx) * n0 + ((v - cy) * z / fy) * n1 + z * n2 + d
            if h > min_height and h < max_height:
                out[m] = v * cols + u
                m += 1
    return out[:m]


@kernel
def _band_points(
    xyz: Cloud,
    valid: Index,
    normal: npt.NDArray[np.float64],
    d: float,
    min_height: float,
    max_height: float,
) -> Index:
    out = np.empty(valid.shape[0], dtype=np.int64)
    m = 0
    for p in valid:
        x, y, z = np.float64(xyz[p, 0]), np.float64(xyz[p, 1]), np.float64(xyz[p, 2])
        h = x * normal[0] + y * normal[1] + z * normal[2] + d
        if h > min_height and h < max_height:
            out[m] = p
            m += 1
    return out[:m]


def height_band_pixels(
    depth: npt.NDArray[np.floating],
    K: npt.ArrayLike,
    z_range: tuple[float, float],
    plane: Plane,
    min_height: float,
    max_height: float,
) -> Index:
    """Flat indices of the pixels (depth in ``z_range``) whose points lie strictly between
    ``min_height`` and ``max_height`` above ``plane``: :func:`plane.height_band` on the image,
    without back-projecting it."""
    return _band_pixels(
        np.ascontiguousarray(depth),
        np.asarray(K, dtype=np.float64),
        z_range[0],
        z_range[1],
        np.array(plane.normal),
        plane.d,
        min_height,
        max_height,
    )


def table_scene(
    source: RGBDFrame | PointCloud,
    up: npt.ArrayLike | None = None,
    params: FrontParams | None = None,
    lap: Callable[[str], None] | None = None,
) -> TableScene:
    """The front stages on a frame or a cloud; ``up`` (camera frame) keeps the table level.

    ``lap`` is called after each stage: ``pass_through``, ``plane``, ``above_table``,
    ``cluster``.
    """
    p = params or FrontParams()
    tick = lap or (lambda _: None)
    lo, hi = p.z_range
    if isinstance(source, RGBDFrame):
        depth = np.ascontiguousarray(source.depth)
        valid = pass_through_pixels(depth, lo, hi)
        rgb = source.rgb.reshape(-1, 3)

        def points(idx: Index) -> Points:
            return back_project(depth, source.K, idx)

        def band(plane: Plane) -> Index:
            return height_band_pixels(depth, source.K, p.z_range, plane, p.min_height, p.max_height)

    elif isinstance(source, PointCloud):
        if source.rgb is None:
            raise PerceptionError("the cloud has no colour (rgb/rgba field): colour is needed")
        xyz = np.ascontiguousarray(source.xyz.reshape(-1, 3))
        if xyz.dtype not in (np.float32, np.float64):
            xyz = xyz.astype(np.float64)
        valid = _valid_points(xyz, lo, hi)
        rgb = source.rgb.reshape(-1, 3)

        def points(idx: Index) -> Points:
            return xyz[idx].astype(np.float64)

        def band(plane: Plane) -> Index:
            normal = np.array(plane.normal)
            return _band_points(xyz, valid, normal, plane.d, p.min_height, p.max_height)

    else:
        raise PerceptionError(f"perceive needs an RGBDFrame or a PointCloud, got {type(source)}")
    if len(valid) < p.min_table_points:
        raise PerceptionError(f"only {len(valid)} valid points in range: no table in view")
    stride = max(1, len(valid) // COARSE_POINTS)
    coarse = points(valid[::stride])
    tick("pass_through")

    try:
        plane, inliers = ransac_plane(coarse, p.plane_threshold, up=up)
    except PerceptionError as err:
        raise PerceptionError(f"no table plane found ({err})") from None
    if inliers.sum() * stride < p.min_table_points:
        raise PerceptionError(f"no table plane found (best plane has {inliers.sum()} points)")
    tick("plane")

    # PCL's ExtractPolygonalPrismData: the height band, then over the table's convex hull
    idx = band(plane)
    pts = points(idx)
    inside = over_hull(pts, plane, table_hull(plane, coarse, inliers))
    obj_pts, obj_col = voxel_grid(pts[inside], rgb[idx[inside]], p.leaf)
    obj_col = given(obj_col, "the colours of the points above the table")
    tick("above_table")

    clusters = euclidean_clusters(
        obj_pts, p.cluster_tolerance, p.min_cluster, p.max_cluster, obj_col, p.color_tolerance
    )
    clusters = merge_stacked(obj_pts, clusters, plane_basis(plane))
    tick("cluster")
    return TableScene(plane, obj_pts, obj_col, clusters)
