"""What a robot keeps on disk: every camera frame and map (``--record``), and the executed
intentions with the final world (contracts §4)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from sortbot.robot.look import Look
from sortbot.scene.xml_io import write_map, write_text_atomic
from sortbot.sensor.frame import save_npz
from sortbot.sim.world import World


def record_look(look: Look, folder: Path) -> None:
    """``frame-NNN.npz``, ``frame-NNN.png`` and ``map-NNN.xml`` of one look."""
    folder.mkdir(parents=True, exist_ok=True)
    save_npz(look.frame, folder / f"frame-{look.index:03d}.npz")
    write_map(look.perceived, folder / f"map-{look.index:03d}.xml")
    _save_png(look.frame.rgb, folder / f"frame-{look.index:03d}.png")


def final_state(world: World) -> list[dict[str, Any]]:
    """Contracts §4: every object of the world, where it is and the container it is in."""
    return [
        {
            "id": o.id,
            "name": o.name,
            "xyz": [round(v, 4) for v in o.xyz],
            "in": world.container_of(o.id),
        }
        for o in world.truth()
    ]


def write_report(path: Path, executed: list[dict[str, Any]], world: World | None) -> None:
    """Contracts §4's JSON: the executed intentions and the final world, written atomically
    (``world`` None: the world failed, the intentions are kept and the objects list is empty)."""
    doc = {"intentions": executed, "objects": final_state(world) if world is not None else []}
    write_text_atomic(path, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")


def _save_png(rgb: Any, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.imsave(path, rgb)
