"""Synthetic RGB-D frames for tests: a pinhole Kinect ray-casting a table, spheres and boxes.

Independent of the simulator: the perception tests run without PyBullet. Scene coordinates are
in the robot frame (z up, table top at ``TABLE_Z``); the camera is mounted as eq. 12 says.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sortbot.sensor import KINECT_V1, Mount, RGBDFrame

TABLE_Z = 0.625
MOUNT = Mount(theta=0.57, d=1.30, l=0.0, h=1.20)


@dataclass(frozen=True)
class Sphere:
    center: tuple[float, float, float]
    radius: float
    rgb: tuple[int, int, int]


@dataclass(frozen=True)
class Box:
    center: tuple[float, float, float]
    size: tuple[float, float, float]
    rgb: tuple[int, int, int]


def on_table_sphere(x: float, y: float, diameter: float, rgb: tuple[int, int, int]) -> Sphere:
    return Sphere((x, y, TABLE_Z + diameter / 2), diameter / 2, rgb)


def on_table_box(
    x: float, y: float, size: tuple[float, float, float], rgb: tuple[int, int, int]
) -> Box:
    return Box((x, y, TABLE_Z + size[2] / 2), size, rgb)


def render(
    objects: list[Sphere | Box],
    width: int = 640,
    height: int = 480,
    table: tuple[float, float, float, float] | None = (-0.2, 0.9, -0.6, 0.6),
    noise: float = 0.0,
    seed: int = 0,
    mount: Mount = MOUNT,
) -> RGBDFrame:
    """Ray-cast the scene; ``table`` = (xmin, xmax, ymin, ymax) of the table top or None."""
    fx, fy, cx, cy = KINECT_V1
    sx, sy = width / 640, height / 480
    fx, fy, cx, cy = fx * sx, fy * sy, (cx + 0.5) * sx - 0.5, (cy + 0.5) * sy - 0.5
    u, v = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    d_cam = np.stack(((u - cx) / fx, (v - cy) / fy, np.ones_like(u)), axis=-1).reshape(-1, 3)
    T = mount.robot_from_camera()
    d_rob = d_cam @ T[:3, :3].T
    o = T[:3, 3]
    t_best = np.full(len(d_rob), np.inf)
    rgb = np.zeros((len(d_rob), 3), dtype=np.uint8)
    if table is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (TABLE_Z - o[2]) / d_rob[:, 2]
        p = o + t[:, None] * d_rob
        x0, x1, y0, y1 = table
        hit = (t > 0) & (p[:, 0] >= x0) & (p[:, 0] <= x1) & (p[:, 1] >= y0) & (p[:, 1] <= y1)
        t_best[hit] = t[hit]
        checker = ((np.floor(p[:, 0] / 0.05) + np.floor(p[:, 1] / 0.05)) % 2).astype(int)
        rgb[hit] = np.where(checker[hit, None] == 1, [200, 200, 190], [185, 180, 175])
    for obj in objects:
        if isinstance(obj, Sphere):
            oc = o - np.array(obj.center)
            b = d_rob @ oc
            a = (d_rob**2).sum(1)
            disc = b**2 - a * (oc @ oc - obj.radius**2)
            with np.errstate(invalid="ignore"):
                t = (-b - np.sqrt(disc)) / a
            hit = (disc > 0) & (t > 0)
        else:
            lo = np.array(obj.center) - np.array(obj.size) / 2
            hi = np.array(obj.center) + np.array(obj.size) / 2
            with np.errstate(divide="ignore", invalid="ignore"):
                t1 = (lo - o) / d_rob
                t2 = (hi - o) / d_rob
            tn = np.nanmax(np.minimum(t1, t2), axis=1)
            tf = np.nanmin(np.maximum(t1, t2), axis=1)
            t = tn
            hit = (tn <= tf) & (tn > 0)
        closer = hit & (t < t_best)
        t_best[closer] = t[closer]
        rgb[closer] = obj.rgb
    depth = np.where(np.isfinite(t_best), t_best, 0.0)  # d_cam has z = 1: t is the depth
    if noise > 0:
        rng = np.random.default_rng(seed)
        depth = np.where(depth > 0, depth + rng.normal(0, noise, depth.shape), 0.0)
    K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1.0]])
    return RGBDFrame(
        rgb=rgb.reshape(height, width, 3),
        depth=depth.reshape(height, width).astype(np.float32),
        K=K,
        mount=mount,
    )


def object_cloud(
    objects: list[Sphere | Box], width: int = 320, height: int = 240
) -> tuple[np.ndarray, np.ndarray]:
    """Points and colours of the objects alone (no table), camera frame."""
    frame = render(objects, width, height, table=None)
    xyz = frame.points().reshape(-1, 3).astype(np.float64)
    ok = np.isfinite(xyz).all(1)
    return xyz[ok], frame.rgb.reshape(-1, 3)[ok]
