"""Scene helper for blind set 46: load maps, print them, check duplicates, and small selection
functions for re-deriving expectations (ties < 11 mm and even middles are refused)."""
import glob, math, os, sys
import xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
SCN = os.path.join(HERE, "..", "scenes")
CONT = {"box", "basket", "tray", "bin", "bowl", "bucket", "盒子", "篮子", "托盘", "碗", "桶"}
TIE = 0.011

class Tie(Exception):
    pass

def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter("object"):
        objs[int(o.get("id"))] = dict(id=int(o.get("id")), name=o.get("name"), color=o.get("color"),
                                     x=float(o.get("x")), y=float(o.get("y")), size=float(o.get("size")))
    for o in objs.values():
        o["cont"] = o["name"] in CONT
        o["in"] = None
        if not o["cont"]:
            for c in objs.values():
                if c["name"] in CONT and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                    o["in"] = c["id"]
    return objs

class S:
    def __init__(self, name):
        self.o = load(os.path.join(SCN, name + ".xml"))
    def sel(self, name=None, color=None, size=None, loose=True, cont=False):
        r = []
        for o in self.o.values():
            if o["cont"] != cont: continue
            if name and o["name"] != name: continue
            if color and o["color"] != color: continue
            if loose and not cont and o["in"] is not None: continue
            if size:
                sizes = [p["size"] for p in self.o.values() if p["name"] == o["name"]]
                mid = (max(sizes) + min(sizes)) / 2
                if max(sizes) == min(sizes): raise Tie("one size: " + o["name"])
                if (size == "big") != (o["size"] > mid): continue
            r.append(o["id"])
        return sorted(r)
    def _ext(self, ids, key, rev):
        v = sorted(ids, key=key, reverse=rev)
        if len(v) > 1 and abs(key(v[0]) - key(v[1])) < TIE: raise Tie(f"tie {v[0]}/{v[1]}")
        return v[0]
    def left(self, ids): return self._ext(ids, lambda i: self.o[i]["y"], True)
    def right(self, ids): return self._ext(ids, lambda i: self.o[i]["y"], False)
    def front(self, ids): return self._ext(ids, lambda i: self.o[i]["x"], False)
    def back(self, ids): return self._ext(ids, lambda i: self.o[i]["x"], True)
    def near(self, ids): return self._ext(ids, lambda i: math.hypot(self.o[i]["x"], self.o[i]["y"]), False)
    def far(self, ids): return self._ext(ids, lambda i: math.hypot(self.o[i]["x"], self.o[i]["y"]), True)
    def mid(self, ids):
        if len(ids) % 2 == 0: raise Tie("even middle %s" % ids)
        v = sorted(ids, key=lambda i: -self.o[i]["y"])
        return v[len(v) // 2]
    def nth_left(self, ids, n):
        v = sorted(ids, key=lambda i: -self.o[i]["y"]); return v[n - 1]
    def nth_right(self, ids, n):
        v = sorted(ids, key=lambda i: self.o[i]["y"]); return v[n - 1]
    def row(self, k):
        xs = sorted({round(o["x"], 3) for o in self.o.values() if not o["cont"] and o["in"] is None})
        return sorted(o["id"] for o in self.o.values() if not o["cont"] and o["in"] is None and round(o["x"], 3) == xs[k - 1])
    def rows(self):
        xs = sorted({round(o["x"], 3) for o in self.o.values() if not o["cont"] and o["in"] is None})
        return len(xs)
    def inside(self, c): return sorted(o["id"] for o in self.o.values() if o["in"] == c)
    def all(self, name=None, color=None):
        return sorted(o["id"] for o in self.o.values() if not o["cont"] and (not name or o["name"] == name) and (not color or o["color"] == color))

def show(name):
    s = S(name)
    print("==", name)
    for o in s.o.values():
        print(f"  {o['id']:2d} {o['name']:12s} {o['color']:7s} x={o['x']:.3f} y={o['y']:+.3f} s={o['size']:.3f} d={math.hypot(o['x'], o['y']):.4f}"
              + (" CONT" if o["cont"] else "") + (f" in {o['in']}" if o["in"] else ""))
    names = sorted({o["name"] for o in s.o.values()})
    for n in names:
        ids = [o["id"] for o in s.o.values() if o["name"] == n and not o["cont"] and o["in"] is None]
        if len(ids) > 1:
            print(f"  {n}: L->R {sorted(ids, key=lambda i: -s.o[i]['y'])}  near->far {sorted(ids, key=lambda i: math.hypot(s.o[i]['x'], s.o[i]['y']))}")
    for c in s.sel(cont=True):
        print(f"  container {c} holds {s.inside(c)}")

def dup():
    mine = {os.path.basename(p): load(p) for p in glob.glob(os.path.join(SCN, "*.xml"))}
    older = glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")
    n = 0
    for p in older:
        try:
            ob = load(p)
        except Exception as e:
            print("skip", p, e); continue
        for mn, m in mine.items():
            for a in m.values():
                for b in ob.values():
                    if a["name"] == b["name"] and abs(a["x"] - b["x"]) <= 0.005 and abs(a["y"] - b["y"]) <= 0.005:
                        n += 1; print("DUP", mn, a["id"], a["name"], p, b["id"])
    print(len(older), "older maps compared,", n, "matches")

if __name__ == "__main__":
    if "--dup" in sys.argv: dup()
    else:
        for p in sorted(glob.glob(os.path.join(SCN, "*.xml"))):
            show(os.path.basename(p)[:-4])
