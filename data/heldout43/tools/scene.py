"""Throwaway helper written from contracts section 1 and the conventions of README.md.

    python tools/scene.py            print every scene (distance, inside, orders)
    python tools/scene.py --dup      also compare with every older scene under /work/main/data
"""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTAINERS = {"bin", "tray", "box", "basket", "bowl", "bucket",
              "垃圾桶", "托盘", "盒子", "篮子", "碗", "桶"}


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
        return f"{self.id}:{self.color}-{self.name}"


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


def scene_path(name):
    return os.path.join(HERE, "scenes", name + ".xml")


def problems(scene):
    out = []
    objs = list(scene.values())
    for o in objs:
        want = 0.650 if o.container else 0.625 + o.size / 2
        if abs(o.z - want) > 1e-6:
            out.append(f"{o}: z {o.z} != {want}")
        if not (0.25 <= o.x <= 0.88 and -0.64 <= o.y <= 0.64):
            out.append(f"{o}: outside the table")
    # physical overlap between loose objects, and between loose objects and containers
    for i, a in enumerate(objs):
        for b in objs[i + 1:]:
            if a.inside or b.inside:
                continue
            d = math.hypot(a.x - b.x, a.y - b.y)
            if d < (a.size + b.size) / 2 - 1e-9:
                out.append(f"overlap {a} {b}: {d:.3f} < {(a.size + b.size) / 2:.3f}")
    return out


def show(name):
    sc = load(scene_path(name))
    print(f"== {name}")
    for o in sc.values():
        tag = "CONTAINER" if o.container else (f"in {o.inside}" if o.inside else "loose")
        print(f"  {o.id:>2} {o.name:<10} {o.color:<7} x={o.x:.3f} y={o.y:+.3f} "
              f"size={o.size:.3f} d={o.dist:.4f} {tag}")
    names = sorted({o.name for o in sc.values() if not o.container})
    for n in names:
        ls = [o for o in sc.values() if o.name == n and not o.inside and not o.container]
        lr = sorted(ls, key=lambda o: -o.y)
        nf = sorted(ls, key=lambda o: o.dist)
        print(f"  {n}: left->right {[o.id for o in lr]}  near->far "
              f"{[(o.id, round(o.dist, 3)) for o in nf]}")
    for p in problems(sc):
        print("  PROBLEM", p)


def dup():
    old = []
    for f in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml"):
        try:
            old += [(f, o) for o in load(f).values()]
        except ET.ParseError:
            pass
    n = 0
    for path in sorted(glob.glob(os.path.join(HERE, "scenes", "*.xml"))):
        for o in load(path).values():
            for f, p in old:
                if p.name == o.name and abs(p.x - o.x) <= 0.005 and abs(p.y - o.y) <= 0.005:
                    print(f"DUP {os.path.basename(path)} {o} ~ {f} {p}")
                    n += 1
    print(f"{n} duplicates against {len(old)} older objects")
    return n


if __name__ == "__main__":
    for p in sorted(glob.glob(os.path.join(HERE, "scenes", "*.xml"))):
        show(os.path.basename(p)[:-4])
    if "--dup" in sys.argv:
        sys.exit(1 if dup() else 0)
