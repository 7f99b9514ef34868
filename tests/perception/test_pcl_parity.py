"""Parity with PCL 1.13: normals, ISS keypoints and CSHOT descriptors on the same clouds.

Compiles ``bench/pcl_ref/pcl_ref.cpp`` against the installed PCL (Debian ``libpcl-dev``);
skipped when PCL or g++ is absent (CI does not install PCL).
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sortbot.perception.iss import ISSParams, iss_keypoints, uniform_keypoints
from sortbot.perception.normals import estimate_normals
from sortbot.perception.plane import above_table, ransac_plane
from sortbot.perception.preprocess import pass_through, voxel_grid
from sortbot.perception.shot import DESCRIPTOR_LEN, cshot
from sortbot.sensor.pcd import read_pcd, write_pcd
from tests.perception.synth import Box, Sphere, object_cloud

ROOT = Path(__file__).parents[2]
SOURCE = ROOT / "bench/pcl_ref/pcl_ref.cpp"
MUG = ROOT / "../shared/data/pcl/table_scene_mug_stereo_textured.pcd"
PCL_LIBS = "pcl_common pcl_io pcl_features pcl_search pcl_kdtree pcl_keypoints pcl_filters"
PCL_LIBS += " pcl_segmentation pcl_sample_consensus pcl_surface"


def _pkg_config() -> list[str] | None:
    if shutil.which("g++") is None or shutil.which("pkg-config") is None:
        return None
    res = subprocess.run(
        ["pkg-config", "--cflags", "--libs", *PCL_LIBS.split()], capture_output=True, text=True
    )
    return res.stdout.split() if res.returncode == 0 else None


def build_reference(cache: Path) -> Path:
    """The compiled reference program (rebuilt when its source changes)."""
    flags = _pkg_config()
    if flags is None:
        pytest.skip("PCL (libpcl-dev) is not installed")
    digest = hashlib.sha256(SOURCE.read_bytes()).hexdigest()[:12]
    exe = cache / f"pcl_ref-{digest}"
    if not exe.exists():
        cache.mkdir(parents=True, exist_ok=True)
        cmd = ["g++", "-O2", "-fopenmp", "-std=c++17", str(SOURCE), "-o", str(exe), *flags]
        subprocess.run(cmd, check=True, capture_output=True)
    return exe


@pytest.fixture(scope="module")
def pcl_ref() -> Path:
    return build_reference(Path(tempfile.gettempdir()) / "sortbot-pcl-ref")


def _clouds() -> list[Any]:
    out = []
    pts, col = object_cloud(
        [
            Sphere((0.4, 0.05, 0.665), 0.04, (200, 30, 35)),
            Box((0.35, -0.12, 0.65), (0.05, 0.05, 0.05), (40, 80, 200)),
            Sphere((0.5, -0.05, 0.66), 0.035, (120, 190, 50)),
        ]
    )
    out.append(pytest.param(("synthetic", pts, col), id="synthetic"))
    if MUG.exists():
        cloud = read_pcd(MUG)
        assert cloud.rgb is not None
        xyz = cloud.xyz.reshape(-1, 3).astype(np.float64)
        rgb = cloud.rgb.reshape(-1, 3)
        keep = pass_through(xyz)
        xyz, rgb = xyz[keep], rgb[keep]
        plane, inl = ransac_plane(xyz, 0.01)
        above = above_table(xyz, plane, xyz[inl])
        p, c = voxel_grid(xyz[above], rgb[above], 0.003)
        assert c is not None
        out.append(pytest.param(("kinect-mug", p, c), id="kinect-mug"))
    else:
        reason = "needs the PCL sample clouds in ../shared/data/pcl (next to the repository), absent here"
        out.append(pytest.param(None, id="kinect-mug", marks=pytest.mark.skip(reason=reason)))
    return out


@pytest.mark.parametrize("case", _clouds())
def test_normals_iss_and_cshot_agree_with_pcl(
    case: tuple[str, np.ndarray, np.ndarray], pcl_ref: Path, tmp_path: Path
) -> None:
    _, pts, col = case
    pts = pts.astype(np.float32).astype(np.float64)  # exactly what PCL reads
    cloud = tmp_path / "cloud.pcd"
    write_pcd(cloud, pts, col)

    subprocess.run([pcl_ref, "normals", cloud, "0.01", tmp_path / "n.f32"], check=True)
    ref_n = np.fromfile(tmp_path / "n.f32", np.float32).reshape(-1, 3)
    ours_n = estimate_normals(pts, 0.01)
    both = np.isfinite(ref_n).all(1) & np.isfinite(ours_n).all(1)
    assert np.median((ref_n[both] * ours_n[both]).sum(1)) > 0.9999

    subprocess.run([pcl_ref, "iss", cloud, "0.003", tmp_path / "kp.txt"], check=True)
    ref_kp = np.loadtxt(tmp_path / "kp.txt", dtype=np.int64, ndmin=1)
    ours_kp = iss_keypoints(pts, ISSParams.for_resolution(0.003))
    common = len(np.intersect1d(ref_kp, ours_kp))
    assert len(ref_kp) > 0 and common >= 0.9 * max(len(ref_kp), len(ours_kp))

    kp = np.union1d(ours_kp, uniform_keypoints(pts, 0.01))
    np.savetxt(tmp_path / "kps.txt", kp, fmt="%d")
    ours_n.astype(np.float32).tofile(tmp_path / "nours.f32")
    subprocess.run(
        [
            pcl_ref,
            "cshot",
            cloud,
            tmp_path / "nours.f32",
            tmp_path / "kps.txt",
            "0.03",
            tmp_path / "d.f32",
        ],
        check=True,
    )
    ref = np.fromfile(tmp_path / "d.f32", np.float32).reshape(-1, DESCRIPTOR_LEN + 9)
    desc, frames = cshot(pts, col, ours_n, kp, 0.03)
    ref_frames = ref[:, DESCRIPTOR_LEN:].reshape(-1, 3, 3)
    same = np.abs(np.einsum("kij,kij->ki", ref_frames, frames) - 1).max(1) < 1e-3
    assert same.mean() > 0.95  # the reference frames agree almost everywhere
    a, b = ref[same, :DESCRIPTOR_LEN], desc[same]
    ok = np.isfinite(a).all(1) & np.isfinite(b).all(1)
    cos = (a[ok] * b[ok]).sum(1) / np.linalg.norm(a[ok], axis=1) / np.linalg.norm(b[ok], axis=1)
    assert np.median(cos) >= 0.99
    assert np.percentile(cos, 5) >= 0.99
