"""Throwaway scene helper for blind set 26, written only from contracts section 1 and the
conventions in README.md. `python tools/scene.py` prints every map; `--dup` compares with all
older maps under /work/main/data/*/scenes/ (same name, position within 5 mm)."""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket",
              "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}
TIE = 0.011


class Tie(Exception):
    pass


class Scene:
    def __init__(self, path):
        self.path = path
        self.obj = {}
        for o in ET.parse(path).getroot().iter("object"):
            d = dict(o.attrib)
            for k in ("x", "y", "z", "size"):
                d[k] = float(d[k])
            d["id"] = int(d["id"])
            self.obj[d["id"]] = d
        self.cont = [i for i, o in self.obj.items() if o["name"] in CONTAINERS]

    def is_container(self, i):
        return i in self.cont

    def inside(self, i):
        o = self.obj[i]
        if i in self.cont:
            return None
        for c in self.cont:
            co = self.obj[c]
            if math.hypot(o["x"] - co["x"], o["y"] - co["y"]) < co["size"] / 2:
                return c
        return None

    def loose_ids(self):
        return [i for i in self.obj if i not in self.cont and self.inside(i) is None]

    def size_class(self, i):
        o = self.obj[i]
        sizes = [p["size"] for p in self.obj.values() if p["name"] == o["name"]]
        lo, hi = min(sizes), max(sizes)
        if hi - lo < 1e-9:
            return None
        return "big" if o["size"] > (lo + hi) / 2 else "small"

    def rows(self):
        xs = sorted({round(self.obj[i]["x"], 3) for i in self.loose_ids()})
        out = []
        for x in xs:
            if out and x - out[-1][0] < 0.02:
                out[-1][1].append(x)
            else:
                out.append((x, [x]))
        return [set(v) for _, v in out]

    def g(self, name=None, color=None, size=None, row=None, rowb=None, loose=True):
        ids = self.loose_ids() if loose else [i for i in self.obj if i not in self.cont]
        rs = self.rows()
        res = []
        for i in ids:
            o = self.obj[i]
            if name and o["name"] != name:
                continue
            if color and o["color"] != color:
                continue
            if size and self.size_class(i) != size:
                continue
            if row and round(o["x"], 3) not in rs[row - 1]:
                continue
            if rowb and round(o["x"], 3) not in rs[-rowb]:
                continue
            res.append(i)
        return sorted(res)

    # ordering helpers, each refusing ties (< 11 mm)
    def _kth(self, ids, key, k, reverse):
        ids = sorted(ids, key=key, reverse=reverse)
        if k > len(ids):
            raise Tie("only %d candidates" % len(ids))
        v = key(ids[k - 1])
        for j in (k - 2, k):
            if 0 <= j < len(ids) and abs(key(ids[j]) - v) < TIE:
                raise Tie("tie between %s and %s" % (ids[k - 1], ids[j]))
        return ids[k - 1]

    def L(self, k, ids):
        return self._kth(ids, lambda i: self.obj[i]["y"], k, True)

    def R(self, k, ids):
        return self._kth(ids, lambda i: self.obj[i]["y"], k, False)

    def F(self, k, ids):
        return self._kth(ids, lambda i: self.obj[i]["x"], k, False)

    def B(self, k, ids):
        return self._kth(ids, lambda i: self.obj[i]["x"], k, True)

    def dist(self, i):
        o = self.obj[i]
        return math.hypot(o["x"], o["y"])

    def N(self, ids):
        return self._kth(ids, self.dist, 1, False)

    def FAR(self, ids):
        return self._kth(ids, self.dist, 1, True)

    def BIG(self, ids):
        return self._kth(ids, lambda i: self.obj[i]["size"], 1, True)

    def M(self, ids):
        if len(ids) % 2 == 0:
            raise Tie("even middle (%d)" % len(ids))
        return self._kth(ids, lambda i: self.obj[i]["y"], (len(ids) + 1) // 2, True)

    def Ls(self, n, ids):  # the n leftmost
        ids = sorted(ids, key=lambda i: -self.obj[i]["y"])
        if n < len(ids) and abs(self.obj[ids[n - 1]]["y"] - self.obj[ids[n]]["y"]) < TIE:
            raise Tie("tie")
        return ids[:n]

    def Rs(self, n, ids):
        ids = sorted(ids, key=lambda i: self.obj[i]["y"])
        if n < len(ids) and abs(self.obj[ids[n - 1]]["y"] - self.obj[ids[n]]["y"]) < TIE:
            raise Tie("tie")
        return ids[:n]

    def cg(self, name=None, color=None):
        return sorted(c for c in self.cont if (not name or self.obj[c]["name"] == name)
                      and (not color or self.obj[c]["color"] == color))

    def ins(self, c):
        return sorted(i for i in self.obj if self.inside(i) == c)

    def print(self):
        print("==", os.path.basename(self.path))
        for i, o in sorted(self.obj.items()):
            tag = "CONTAINER" if i in self.cont else (
                "in %d" % self.inside(i) if self.inside(i) else "loose")
            print("%3d %-10s %-7s x=%.3f y=%+.3f s=%.3f d=%.4f %-6s %s" % (
                i, o["name"], o["color"], o["x"], o["y"], o["size"], self.dist(i),
                self.size_class(i) or "-", tag))
        for k, r in enumerate(self.rows(), 1):
            ids = [i for i in self.loose_ids() if round(self.obj[i]["x"], 3) in r]
            ids.sort(key=lambda i: -self.obj[i]["y"])
            print("  row %d (left->right):" % k,
                  ", ".join("%d %s %s" % (i, self.obj[i]["color"], self.obj[i]["name"]) for i in ids))
        names = sorted({self.obj[i]["name"] for i in self.loose_ids()})
        for n in names:
            ids = self.g(name=n)
            print("  %s L->R %s  near->far %s" % (n, sorted(ids, key=lambda i: -self.obj[i]["y"]),
                                                sorted(ids, key=self.dist)))
        for c in self.cont:
            o = self.obj[c]
            # clearance: nearest loose object edge-of-footprint distance
            cl = min(math.hypot(self.obj[i]["x"] - o["x"], self.obj[i]["y"] - o["y"]) - o["size"] / 2
                     for i in self.loose_ids())
            print("  container %d %s %s holds %s, clearance %.3f" % (c, o["color"], o["name"], self.ins(c), cl))


def load(name):
    return Scene(os.path.join(SCENES, name + ".xml"))


def dup():
    mine = sorted(glob.glob(os.path.join(SCENES, "*.xml")))
    old = glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")
    bad = 0
    olds = []
    for f in old:
        try:
            olds.append((f, Scene(f)))
        except Exception as e:
            print("cannot read", f, e)
    for f in mine:
        s = Scene(f)
        for o in s.obj.values():
            for of, os_ in olds:
                for p in os_.obj.values():
                    if p["name"] == o["name"] and abs(p["x"] - o["x"]) <= 0.005 and abs(p["y"] - o["y"]) <= 0.005:
                        print("DUP", os.path.basename(f), o["id"], o["name"], "~", of, p["id"])
                        bad += 1
    print("dup check:", bad, "duplicates against", len(olds), "older maps")
    return bad


def table_check():
    ok = True
    for f in sorted(glob.glob(os.path.join(SCENES, "*.xml"))):
        s = Scene(f)
        for i, o in s.obj.items():
            want = 0.650 if i in s.cont else 0.625 + o["size"] / 2
            if abs(o["z"] - want) > 1e-6:
                print("z wrong", f, i); ok = False
            if not (0.25 <= o["x"] <= 0.88 and -0.64 <= o["y"] <= 0.64):
                print("off table", f, i); ok = False
    print("z/table check:", "ok" if ok else "FAILED")
    return ok


if __name__ == "__main__":
    if "--dup" in sys.argv:
        sys.exit(1 if dup() or not table_check() else 0)
    for f in sorted(glob.glob(os.path.join(SCENES, "*.xml"))):
        Scene(f).print()
