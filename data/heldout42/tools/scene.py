#!/usr/bin/env python3
"""Throwaway helper written only from contracts §1 and the conventions of README.md.

    python tools/scene.py            # prints every scene
    python tools/scene.py --dup      # same name and position (±5 mm) as an object of any older scene?
"""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
CONTAINERS = {"box", "basket", "tray", "bin", "bowl", "bucket",
              "盒子", "篮子", "托盘", "垃圾桶", "碗", "桶"}
TIE = 0.011


class Scene:
    def __init__(self, path):
        self.path = path
        self.objs = {}
        for o in ET.parse(path).getroot().iter("object"):
            d = {k: o.get(k) for k in ("name", "color", "shape")}
            for k in ("x", "y", "z", "size"):
                d[k] = float(o.get(k))
            d["id"] = int(o.get("id"))
            self.objs[d["id"]] = d
        self.inside = {}
        for i, o in self.objs.items():
            if o["name"] in CONTAINERS:
                continue
            for j, c in self.objs.items():
                if c["name"] in CONTAINERS and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                    self.inside[i] = j

    def containers(self):
        return [i for i, o in self.objs.items() if o["name"] in CONTAINERS]

    def loose(self):
        return [i for i, o in self.objs.items() if o["name"] not in CONTAINERS and i not in self.inside]

    def sizeclass(self, i):
        o = self.objs[i]
        sizes = [p["size"] for p in self.objs.values() if p["name"] == o["name"]]
        lo, hi = min(sizes), max(sizes)
        if hi - lo < 1e-9:
            return None
        return "big" if o["size"] > (lo + hi) / 2 else "small"

    def select(self, name=None, color=None, size=None, loose=True, cont=False, ids=None):
        pool = self.containers() if cont else (self.loose() if loose else
                                               [i for i in self.objs if i not in self.containers()])
        out = []
        for i in pool:
            o = self.objs[i]
            if ids is not None and i not in ids:
                continue
            if name and o["name"] != name:
                continue
            if color and o["color"] != color:
                continue
            if size and self.sizeclass(i) != size:
                continue
            out.append(i)
        return sorted(out)

    def pick(self, sel, rank=1, **kw):
        """sel: left right front back near far middle; rank for ordinals (left/right). Refuses ties."""
        c = self.select(**kw)
        o = self.objs
        if not c:
            raise ValueError(f"nothing fits {kw}")
        if sel == "middle":
            if len(c) % 2 == 0:
                raise ValueError(f"even middle {kw}: {c}")
            s = sorted(c, key=lambda i: -o[i]["y"])
            ys = [o[i]["y"] for i in s]
            if any(abs(a - b) < TIE for a, b in zip(ys, ys[1:])):
                raise ValueError(f"middle tie {kw}")
            return s[len(s) // 2]
        key = {"left": lambda i: -o[i]["y"], "right": lambda i: o[i]["y"],
               "front": lambda i: o[i]["x"], "back": lambda i: -o[i]["x"],
               "near": lambda i: math.hypot(o[i]["x"], o[i]["y"]),
               "far": lambda i: -math.hypot(o[i]["x"], o[i]["y"]),
               "big": lambda i: -o[i]["size"], "smallest": lambda i: o[i]["size"]}[sel]
        s = sorted(c, key=key)
        if len(s) < rank:
            raise ValueError(f"rank {rank} > {len(s)} {kw}")
        k = [key(i) for i in s]
        w = rank - 1
        for j in (w - 1, w + 1):
            if 0 <= j < len(s) and abs(k[j] - k[w]) < TIE:
                raise ValueError(f"tie {sel} {rank} {kw}: {s[w]} vs {s[j]} ({abs(k[j]-k[w])*1000:.1f} mm)")
        return s[w]


def load(name):
    return Scene(os.path.join(HERE, "scenes", name + ".xml"))


def show(sc):
    print("==", os.path.basename(sc.path))
    for i, o in sc.objs.items():
        tag = "CONTAINER" if i in sc.containers() else (f"in {sc.inside[i]}" if i in sc.inside else "loose")
        print(f"  {i:2d} {o['name']:10s} {o['color']:7s} x={o['x']:.3f} y={o['y']:+.3f} size={o['size']:.3f} "
              f"d={math.hypot(o['x'], o['y']):.3f} {sc.sizeclass(i) or '':5s} {tag}")
    names = sorted({sc.objs[i]["name"] for i in sc.loose()})
    for n in names:
        c = sc.select(name=n)
        lr = sorted(c, key=lambda i: -sc.objs[i]["y"])
        nf = sorted(c, key=lambda i: math.hypot(sc.objs[i]["x"], sc.objs[i]["y"]))
        print(f"  {n}: left->right {lr}  near->far {nf}")


def dup():
    mine = {os.path.realpath(p) for p in glob.glob(os.path.join(HERE, "scenes", "*.xml"))}
    old = [p for p in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")
           if os.path.realpath(p) not in mine]
    olds = []
    for p in old:
        try:
            olds.append(Scene(p))
        except Exception as e:
            print("skip", p, e)
    bad = 0
    for p in sorted(mine):
        sc = Scene(p)
        for i, o in sc.objs.items():
            for s in olds:
                for q in s.objs.values():
                    if q["name"] == o["name"] and abs(q["x"] - o["x"]) <= 0.005 and abs(q["y"] - o["y"]) <= 0.005:
                        print("DUP", os.path.basename(p), i, o["name"], "~", s.path, q["id"])
                        bad += 1
    names_old = {q["name"] for s in olds for q in s.objs.values()}
    for p in sorted(mine):
        sc = Scene(p)
        reused = sorted({o["name"] for o in sc.objs.values() if o["name"] not in CONTAINERS} & names_old)
        print(os.path.basename(p), "loose names also in older scenes:", reused)
    print(f"{len(olds)} older scenes, {bad} duplicates")
    return bad


if __name__ == "__main__":
    if "--dup" in sys.argv:
        sys.exit(1 if dup() else 0)
    for p in sorted(glob.glob(os.path.join(HERE, "scenes", "*.xml"))):
        show(Scene(p))
