"""Throwaway helper written from contracts §1 and the README conventions only.
Loads a scene, tells containers from loose objects, prints orders and distances.
`python tools/scene.py --dup` checks no object repeats the name and position (±5 mm) of an older scene."""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
CONTAINERS = {"basket", "tray", "bin", "box", "bucket", "bowl",
              "篮子", "托盘", "垃圾桶", "盒子", "桶", "碗"}


class Obj:
    def __init__(self, e):
        self.id = int(e.get("id")); self.name = e.get("name"); self.color = e.get("color")
        self.x = float(e.get("x")); self.y = float(e.get("y")); self.z = float(e.get("z"))
        self.size = float(e.get("size")); self.inside = None
        self.container = self.name in CONTAINERS

    @property
    def dist(self):
        return math.hypot(self.x, self.y)


def load(name):
    path = name if name.endswith(".xml") else os.path.join(ROOT, "scenes", name + ".xml")
    objs = [Obj(e) for e in ET.parse(path).getroot().iter("object")]
    cons = [o for o in objs if o.container]
    for o in objs:
        if o.container:
            continue
        for c in cons:
            if math.hypot(o.x - c.x, o.y - c.y) < c.size / 2:
                o.inside = c.id
    # size classes per name (larger half vs smaller half of the name's size range)
    byname = {}
    for o in objs:
        if not o.container:
            byname.setdefault(o.name, []).append(o.size)
    for o in objs:
        if o.container:
            o.sizecls = None; continue
        lo, hi = min(byname[o.name]), max(byname[o.name])
        o.sizecls = None if hi - lo < 1e-9 else ("big" if o.size > (lo + hi) / 2 else "small")
    return {o.id: o for o in objs}


def loose(scene):
    return [o for o in scene.values() if not o.container and o.inside is None]


def show(name):
    sc = load(name)
    print("==", name)
    for o in sorted(sc.values(), key=lambda o: o.id):
        tag = "CONTAINER" if o.container else ("in %d" % o.inside if o.inside else "loose")
        print("  %2d %-11s %-7s x=%.3f y=%+.3f size=%.3f d=%.4f %-5s %s" % (
            o.id, o.name, o.color, o.x, o.y, o.size, o.dist, o.sizecls or "-", tag))
    rows = {}
    for o in loose(sc):
        rows.setdefault(round(o.x, 3), []).append(o)
    for i, x in enumerate(sorted(rows)):
        r = sorted(rows[x], key=lambda o: -o.y)
        print("  row %d (x=%.3f) left->right: %s" % (i + 1, x, " ".join("%d:%s/%s" % (o.id, o.name, o.color) for o in r)))
    names = sorted({o.name for o in loose(sc)})
    for n in names:
        g = sorted([o for o in loose(sc) if o.name == n], key=lambda o: -o.y)
        print("  %s left->right %s | near->far %s" % (n, [o.id for o in g],
              [(o.id, round(o.dist, 4)) for o in sorted(g, key=lambda o: o.dist)]))


def dup():
    mine = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.xml")))
    old = [f for f in glob.glob("/work/main/data/*/scenes/*.xml")]
    olds = []
    for f in old:
        for e in ET.parse(f).getroot().iter("object"):
            olds.append((e.get("name"), float(e.get("x")), float(e.get("y")), f))
    bad = 0
    for f in mine:
        for o in load(f).values():
            for (n, x, y, g) in olds:
                if n == o.name and abs(x - o.x) <= 0.005 and abs(y - o.y) <= 0.005:
                    print("DUP", os.path.basename(f), o.id, o.name, g); bad += 1
    names_old = {n for (n, _, _, _) in olds}
    new = sorted({o.name for f in mine for o in load(f).values() if not o.container} - names_old)
    reused = sorted({o.name for f in mine for o in load(f).values() if not o.container} & names_old)
    print("dup check: %d older scenes, %d duplicates" % (len(old), bad))
    print("new loose names:", " ".join(new))
    print("loose names also in older scenes:", " ".join(reused) or "-")
    return bad


if __name__ == "__main__":
    if "--dup" in sys.argv:
        sys.exit(1 if dup() else 0)
    for f in sys.argv[1:] or sorted(glob.glob(os.path.join(ROOT, "scenes", "*.xml"))):
        show(f)
