#!/usr/bin/env python3
"""Throwaway helper for blind set 24, written only from contracts §1 and the conventions of
README.md.  Prints each map: objects with distance from the base, what is inside what, per-name
left→right and near→far orders, clearances.  `--dup` checks that no object of the new maps has
the name and position (±5 mm) of an object in any older scene under /work/main/data.

    python tools/scene.py [--dup]
"""
import glob
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket",
              "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}


class Obj:
    def __init__(self, e):
        self.id = int(e.get("id"))
        self.name = e.get("name")
        self.color = e.get("color")
        self.shape = e.get("shape")
        self.x, self.y, self.z = (float(e.get(k)) for k in "xyz")
        self.size = float(e.get("size"))
        self.container = self.name in CONTAINERS
        self.inside = None

    @property
    def dist(self):
        return math.hypot(self.x, self.y)

    def __repr__(self):
        return f"{self.id}:{self.color}{self.name}"


def load(path):
    objs = [Obj(e) for e in ET.parse(path).getroot().iter("object")]
    conts = [o for o in objs if o.container]
    for o in objs:
        if o.container:
            continue
        for c in conts:
            if math.hypot(o.x - c.x, o.y - c.y) < c.size / 2:
                o.inside = c.id
    return {o.id: o for o in objs}


def loose(scene):
    return [o for o in scene.values() if not o.container and o.inside is None]


def show(path):
    sc = load(path)
    print(f"== {Path(path).name}")
    for o in sc.values():
        tag = "CONTAINER" if o.container else (f"in {o.inside}" if o.inside else "loose")
        print(f"  {o.id:>2} {o.name:10} {o.color:7} x={o.x:.3f} y={o.y:+.3f} size={o.size:.3f} "
              f"d={o.dist:.4f} {tag}")
    names = sorted({o.name for o in loose(sc)})
    for n in names:
        g = [o for o in loose(sc) if o.name == n]
        lr = sorted(g, key=lambda o: -o.y)
        nf = sorted(g, key=lambda o: o.dist)
        print(f"  {n}: L→R {[o.id for o in lr]}  near→far {[(o.id, round(o.dist, 3)) for o in nf]}"
              f"  sizes {sorted({o.size for o in g})}")
    # clearance of each loose object to each container rim
    worst = min((math.hypot(o.x - c.x, o.y - c.y) - c.size / 2, o.id, c.id)
                for o in loose(sc) for c in sc.values() if c.container)
    print(f"  min clearance loose→container rim: {worst[0]:.3f} m (obj {worst[1]}, cont {worst[2]})")
    for o in sc.values():
        want = 0.650 if o.container else 0.625 + o.size / 2
        assert abs(o.z - want) < 1e-6, (o, o.z, want)
        assert 0.25 <= o.x <= 0.88 and -0.64 <= o.y <= 0.62, o


def dup():
    mine = {p: load(p) for p in sorted(glob.glob(str(HERE / "scenes" / "*.xml")))}
    older = [p for p in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")]
    bad = 0
    for p, sc in mine.items():
        for q in older:
            for e in ET.parse(q).getroot().iter("object"):
                for o in sc.values():
                    if (e.get("name") == o.name and abs(float(e.get("x")) - o.x) <= 0.005
                            and abs(float(e.get("y")) - o.y) <= 0.005):
                        print(f"DUP {Path(p).name} {o} ~ {q} id {e.get('id')}")
                        bad += 1
    print(f"dup check: {bad} duplicates against {len(older)} older scenes")
    return bad


if __name__ == "__main__":
    if "--dup" in sys.argv:
        sys.exit(1 if dup() else 0)
    for p in sorted(glob.glob(str(HERE / "scenes" / "*.xml"))):
        show(p)
