"""Throwaway scene helper, written only from contracts §1 and the conventions of README.md.

python tools/scene.py            print every scene (ids, inside, per-name orders, distances)
python tools/scene.py --dup      compare with every older scene under /work/main/data/*/scenes/
"""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE_DIR = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"bin", "tray", "box", "basket", "bowl", "bucket",
              "垃圾桶", "托盘", "盒子", "篮子", "碗", "桶"}
TIE = 0.011


class Obj:
    def __init__(self, e):
        self.id = int(e.get("id"))
        self.name = e.get("name")
        self.color = e.get("color")
        self.x = float(e.get("x"))
        self.y = float(e.get("y"))
        self.z = float(e.get("z"))
        self.size = float(e.get("size"))
        self.container = self.name in CONTAINERS
        self.inside = None

    @property
    def dist(self):
        return math.hypot(self.x, self.y)


class Scene:
    def __init__(self, path):
        self.path = path
        self.objs = {o.id: o for o in (Obj(e) for e in ET.parse(path).getroot().iter("object"))}
        conts = [o for o in self.objs.values() if o.container]
        for o in self.objs.values():
            if o.container:
                continue
            for c in conts:
                if math.hypot(o.x - c.x, o.y - c.y) < c.size / 2:
                    o.inside = c.id

    def loose(self):
        return [o for o in self.objs.values() if not o.container and o.inside is None]

    def containers(self):
        return [o for o in self.objs.values() if o.container]

    def size_class(self, o):
        same = [p.size for p in self.objs.values() if p.name == o.name]
        lo, hi = min(same), max(same)
        if hi - lo < 1e-9:
            return None
        return "big" if o.size > (lo + hi) / 2 else "small"

    # --- selection -------------------------------------------------------------------------
    def sel(self, name=None, color=None, size=None, loose=True, containers=False, row=None,
            exclude=()):
        pool = self.containers() if containers else (self.loose() if loose else
                                                      [o for o in self.objs.values() if not o.container])
        out = []
        for o in pool:
            if name and o.name != name:
                continue
            if color and o.color != color:
                continue
            if size and self.size_class(o) != size:
                continue
            if row is not None and abs(o.x - self.rows()[row - 1]) > 0.005:
                continue
            if o.id in exclude:
                continue
            out.append(o)
        return out

    def rows(self):
        xs = sorted({round(o.x, 3) for o in self.loose()})
        return xs


def _extreme(objs, key, biggest):
    objs = sorted(objs, key=key, reverse=biggest)
    if not objs:
        raise ValueError("empty group")
    if len(objs) > 1 and abs(key(objs[0]) - key(objs[1])) < TIE:
        raise ValueError("tie: %d vs %d" % (objs[0].id, objs[1].id))
    return objs[0].id


def left(objs):
    return _extreme(objs, lambda o: o.y, True)


def right(objs):
    return _extreme(objs, lambda o: o.y, False)


def front(objs):
    return _extreme(objs, lambda o: o.x, False)


def back(objs):
    return _extreme(objs, lambda o: o.x, True)


def nearest(objs):
    return _extreme(objs, lambda o: o.dist, False)


def farthest(objs):
    return _extreme(objs, lambda o: o.dist, True)


def biggest(objs):
    return _extreme(objs, lambda o: o.size, True)


def smallest(objs):
    return _extreme(objs, lambda o: o.size, False)


def nth(objs, k, side):
    """k-th (1-based) from 'left'/'right'/'front'/'back'."""
    key = {"left": lambda o: -o.y, "right": lambda o: o.y,
           "front": lambda o: o.x, "back": lambda o: -o.x}[side]
    objs = sorted(objs, key=key)
    for a, b in zip(objs, objs[1:]):
        if abs(key(a) - key(b)) < TIE:
            raise ValueError("tie in ordering: %d vs %d" % (a.id, b.id))
    return objs[k - 1].id


def middle(objs):
    if len(objs) % 2 == 0:
        raise ValueError("even group (%d): no middle" % len(objs))
    objs = sorted(objs, key=lambda o: o.y)
    for a, b in zip(objs, objs[1:]):
        if abs(a.y - b.y) < TIE:
            raise ValueError("tie in y: %d vs %d" % (a.id, b.id))
    return objs[len(objs) // 2].id


def load_all():
    return {os.path.basename(p)[:-4]: Scene(p) for p in sorted(glob.glob(os.path.join(SCENE_DIR, "*.xml")))}


def show(sc):
    print("==", os.path.basename(sc.path))
    for o in sorted(sc.objs.values(), key=lambda o: o.id):
        tag = "CONTAINER" if o.container else ("in %d" % o.inside if o.inside else "loose")
        print("  %2d %-10s %-7s x=%.3f y=%+.3f size=%.3f d=%.3f %s %s" % (
            o.id, o.name, o.color, o.x, o.y, o.size, o.dist, tag, sc.size_class(o) or ""))
    names = sorted({o.name for o in sc.loose()})
    for n in names:
        g = sc.sel(name=n)
        print("  %s L->R: %s   front->back: %s   near->far: %s" % (
            n, [o.id for o in sorted(g, key=lambda o: -o.y)], [o.id for o in sorted(g, key=lambda o: o.x)],
            ["%d(%.3f)" % (o.id, o.dist) for o in sorted(g, key=lambda o: o.dist)]))
    print("  rows (x):", sc.rows())
    for c in sc.containers():
        inside = [o.id for o in sc.objs.values() if o.inside == c.id]
        clear = min((math.hypot(o.x - c.x, o.y - c.y) - c.size / 2 for o in sc.loose()), default=9)
        print("  container %d %s %s holds %s, loose clearance %.3f" % (c.id, c.color, c.name, inside, clear))


def dup():
    mine = load_all()
    bad = 0
    for p in sorted(glob.glob("/work/main/data/*/scenes/*.xml")):
        for e in ET.parse(p).getroot().iter("object"):
            o = Obj(e)
            for sn, sc in mine.items():
                for m in sc.objs.values():
                    if m.name == o.name and abs(m.x - o.x) <= 0.005 and abs(m.y - o.y) <= 0.005:
                        bad += 1
                        print("DUP %s %d %s  ~ %s %d" % (sn, m.id, m.name, p, o.id))
    print("duplicates:", bad)
    return bad


if __name__ == "__main__":
    if "--dup" in sys.argv:
        sys.exit(1 if dup() else 0)
    for sc in load_all().values():
        show(sc)
