#!/usr/bin/env python3
"""Throwaway helper written from contracts §1 and the README conventions only.

    python tools/scene.py [--dup] [scene ...]
Prints every object with its distance from the base and what it is inside, per-name
left->right orders, rows, size classes; --dup looks for an object with the same name and
position (±5 mm) in any older scene under /work/main/data/*/scenes/.
"""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCN = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"tray", "box", "bin", "bucket", "basket", "bowl", "托盘", "盒子", "垃圾桶", "桶", "篮子", "碗"}


class Scene:
    def __init__(self, path):
        self.path = path
        self.objs = {}
        for o in ET.parse(path).getroot().iter("object"):
            d = dict(o.attrib)
            for k in ("x", "y", "z", "size"):
                d[k] = float(d[k])
            d["id"] = int(d["id"])
            self.objs[d["id"]] = d
        self.containers = {i for i, o in self.objs.items() if o["name"] in CONTAINERS}
        self.inside = {}
        for i, o in self.objs.items():
            if i in self.containers:
                continue
            for c in self.containers:
                k = self.objs[c]
                if math.hypot(o["x"] - k["x"], o["y"] - k["y"]) < k["size"] / 2:
                    self.inside[i] = c
        self.loose = [i for i in self.objs if i not in self.containers and i not in self.inside]

    def dist(self, i):
        o = self.objs[i]
        return math.hypot(o["x"], o["y"])

    def sizeclass(self, i):
        o = self.objs[i]
        sizes = [p["size"] for p in self.objs.values() if p["name"] == o["name"]]
        lo, hi = min(sizes), max(sizes)
        if hi - lo < 1e-9:
            return "-"
        return "big" if o["size"] > (lo + hi) / 2 else "small"

    def rows(self):
        xs = sorted({round(self.objs[i]["x"], 3) for i in self.loose})
        return [(x, sorted([i for i in self.loose if round(self.objs[i]["x"], 3) == x],
                           key=lambda i: -self.objs[i]["y"])) for x in xs]


def show(path):
    s = Scene(path)
    print("==", os.path.basename(path))
    for i, o in sorted(s.objs.items()):
        tag = "CONTAINER" if i in s.containers else ("in %d" % s.inside[i] if i in s.inside else "loose")
        print("%3d %-12s %-7s %-9s x=%.3f y=%+.3f s=%.3f d=%.3f %-5s %s" % (
            i, o["name"], o["color"], o["shape"], o["x"], o["y"], o["size"], s.dist(i), s.sizeclass(i), tag))
    for x, r in s.rows():
        print(" row x=%.3f L->R:" % x, " ".join("%d(%s %s)" % (i, s.objs[i]["color"], s.objs[i]["name"]) for i in r))
    names = sorted({s.objs[i]["name"] for i in s.loose})
    for n in names:
        ids = sorted([i for i in s.loose if s.objs[i]["name"] == n], key=lambda i: -s.objs[i]["y"])
        print(" %s L->R: %s ; near->far: %s" % (n, ids, sorted(ids, key=s.dist)))
    # overlaps (footprints as squares of side size) and table bounds
    ids = sorted(s.objs)
    for a in ids:
        o = s.objs[a]
        if not (0.22 <= o["x"] - o["size"] / 2 and o["x"] + o["size"] / 2 <= 0.89 and abs(o["y"]) + o["size"] / 2 <= 0.63):
            print(" !! off table:", a)
        for b in ids:
            if b <= a or s.inside.get(a) == b or s.inside.get(b) == a:
                continue
            p = s.objs[b]
            if s.inside.get(a) and s.inside.get(a) == s.inside.get(b):
                pass
            if abs(o["x"] - p["x"]) < (o["size"] + p["size"]) / 2 and abs(o["y"] - p["y"]) < (o["size"] + p["size"]) / 2:
                print(" !! footprints touch:", a, b)
    return s


def dup(paths):
    old = []
    for f in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml"):
        for o in ET.parse(f).getroot().iter("object"):
            old.append((o.get("name"), float(o.get("x")), float(o.get("y")), f))
    bad = 0
    for p in paths:
        for o in Scene(p).objs.values():
            for (n, x, y, f) in old:
                if n == o["name"] and abs(x - o["x"]) <= 0.005 and abs(y - o["y"]) <= 0.005:
                    print("DUP", os.path.basename(p), o["id"], n, f)
                    bad += 1
    print("dup check: %d duplicates against %d older objects" % (bad, len(old)))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    paths = args or sorted(glob.glob(os.path.join(SCN, "*.xml")))
    if "--dup" in sys.argv:
        dup(paths)
    else:
        for p in paths:
            show(p)
