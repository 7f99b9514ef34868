"""Writes scenes/*.xml from src/common.py (contracts §1)."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))
from common import SCENES, objects

out = os.path.join(os.path.dirname(__file__), "..", "scenes")
for name, sc in SCENES.items():
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             f'<!-- blind set 41: {sc["note"]} -->',
             '<semantic_map frame="robot">']
    for o in objects(name).values():
        lines.append(f'  <object id="{o["id"]}" name="{o["name"]}" color="{o["color"]}" shape="{o["shape"]}" '
                     f'x="{o["x"]:.3f}" y="{o["y"]:.3f}" z="{o["z"]:.4f}" size="{o["size"]:.3f}"/>')
    lines.append('</semantic_map>')
    with open(os.path.join(out, name + ".xml"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", name)
