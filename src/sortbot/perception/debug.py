"""Images of each pipeline stage for a person to look at (``sortbot perceive --debug DIR``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import numpy.typing as npt

from sortbot.perception.pipeline import Perception
from sortbot.sensor import KINECT_V1
from sortbot.sensor.pinhole import intrinsic_matrix, project


def _project(
    points: npt.NDArray[np.float64], K: npt.NDArray[np.float64] | None, width: int
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    return project(points, intrinsic_matrix(KINECT_V1, width / 640) if K is None else K)


def write_debug_images(result: Perception, folder: str | Path) -> list[Path]:
    """PNG images: the input, the clusters, the keypoints, the labels. Returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    h, w = (result.image.shape[:2]) if result.image is not None else (480, 640)
    u, v = _project(result.points, result.K, w)
    paths = []
    cmap = plt.get_cmap("tab20")

    def figure(title: str):  # type: ignore[no-untyped-def]
        fig, ax = plt.subplots(figsize=(w / 80, h / 80), dpi=80)
        if result.image is not None:
            ax.imshow(result.image, alpha=0.35)
        ax.set_xlim(0, w)
        ax.set_ylim(h, 0)
        ax.set_title(title)
        ax.axis("off")
        return fig, ax

    def save(fig, name: str) -> None:  # type: ignore[no-untyped-def]
        p = out / name
        fig.savefig(p, bbox_inches="tight")
        plt.close(fig)
        paths.append(p)

    if result.image is not None:
        fig, ax = figure("input")
        ax.imshow(result.image)
        save(fig, "0_input.png")
    fig, ax = figure(f"above the table: {len(result.points)} points")
    ax.scatter(u, v, s=0.5, c=result.colors / 255.0)
    save(fig, "1_objects.png")
    fig, ax = figure(f"clusters: {len(result.clusters)}")
    for i, idx in enumerate(result.clusters):
        ax.scatter(u[idx], v[idx], s=0.5, color=cmap(i % 20))
    save(fig, "2_clusters.png")
    fig, ax = figure("keypoints (ISS + uniform)")
    for i, det in enumerate(result.detections):
        idx = result.clusters[det.clusters[0]]
        ax.scatter(u[idx], v[idx], s=0.3, color="0.6")
        ku, kv = _project(det.keypoints, result.K, w)
        ax.scatter(ku, kv, s=6, color=cmap(i % 20))
    save(fig, "3_keypoints.png")
    fig, ax = figure(f"objects: {len(result.map)}")
    for det in result.detections:
        idx = np.concatenate([result.clusters[c] for c in det.clusters])
        ax.scatter(u[idx], v[idx], s=0.5, color="tab:green" if det.label else "tab:red")
        cu, cv = _project(np.array([det.center]), result.K, w)
        text = f"{det.color} {det.label} {det.size * 100:.1f} cm" if det.label else "rejected"
        ax.text(
            float(cu[0]),
            float(cv[0]),
            text,
            fontsize=8,
            ha="center",
            bbox={"facecolor": "white", "alpha": 0.7, "pad": 1},
        )
    save(fig, "4_labels.png")
    return paths
