"""Throwaway helper from contracts §1 + conventions: load a map, containment, orderings, dup check."""
import sys, glob, math, os, xml.etree.ElementTree as ET
CONT = {"box", "basket", "bowl", "bucket", "tray", "bin", "盒子", "篮子", "碗", "桶", "托盘"}
HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

class Scene:
    def __init__(self, path):
        self.objs = {}
        for e in ET.parse(path).getroot().iter("object"):
            a = e.attrib
            self.objs[int(a["id"])] = dict(id=int(a["id"]), name=a["name"], color=a["color"], x=float(a["x"]), y=float(a["y"]), size=float(a["size"]))
        self.conts = [o for o in self.objs.values() if o["name"] in CONT]
        for o in self.objs.values():
            o["cont"] = o["name"] in CONT
            o["in"] = None
            if not o["cont"]:
                for c in self.conts:
                    if math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                        o["in"] = c["id"]
            o["d"] = math.hypot(o["x"], o["y"])
        # size classes per name
        for n in {o["name"] for o in self.objs.values()}:
            g = [o for o in self.objs.values() if o["name"] == n]
            lo, hi = min(o["size"] for o in g), max(o["size"] for o in g)
            for o in g:
                o["big"] = None if hi - lo < 1e-9 else (o["size"] > (lo + hi) / 2)

    def sel(self, name=None, color=None, big=None, loose=True, inside=None, ids=None):
        r = []
        for o in self.objs.values():
            if o["cont"]: continue
            if loose and o["in"] is not None: continue
            if inside is not None and o["in"] != inside: continue
            if name and o["name"] != name: continue
            if color and o["color"] != color: continue
            if big is not None and o["big"] != big: continue
            if ids and o["id"] not in ids: continue
            r.append(o)
        return r

def _win(g, key, rev):
    g = sorted(g, key=key, reverse=rev)
    if len(g) > 1 and abs(key(g[0]) - key(g[1])) < 0.011:
        raise ValueError("tie %s %s" % (g[0]["id"], g[1]["id"]))
    return g[0]["id"]
left = lambda g: _win(g, lambda o: o["y"], True)
right = lambda g: _win(g, lambda o: o["y"], False)
front = lambda g: _win(g, lambda o: o["x"], False)
back = lambda g: _win(g, lambda o: o["x"], True)
near = lambda g: _win(g, lambda o: o["d"], False)
far = lambda g: _win(g, lambda o: o["d"], True)
biggest = lambda g: _win(g, lambda o: o["size"], True)
smallest = lambda g: _win(g, lambda o: o["size"], False)
def middle(g):
    if len(g) % 2 == 0: raise ValueError("even middle")
    return sorted(g, key=lambda o: o["y"])[len(g) // 2]["id"]
def nth_left(g, n):
    g = sorted(g, key=lambda o: -o["y"]); return g[n - 1]["id"]
def nth_right(g, n):
    g = sorted(g, key=lambda o: o["y"]); return g[n - 1]["id"]
def row(g, k):
    xs = sorted({round(o["x"], 3) for o in g}); return [o for o in g if round(o["x"], 3) == xs[k]]
ids = lambda g: sorted(o["id"] for o in g)

def show(path):
    s = Scene(path)
    print("==", os.path.basename(path))
    for o in sorted(s.objs.values(), key=lambda o: (o["cont"], o["x"], -o["y"])):
        print(f'{o["id"]:3} {o["name"]:12} {o["color"]:7} x{o["x"]:.3f} y{o["y"]:+.3f} s{o["size"]:.3f} d{o["d"]:.3f} big={o["big"]} in={o["in"]}' + (" CONT" if o["cont"] else ""))

def dup():
    old = []
    for p in glob.glob("/work/main/data/*/scenes/*.xml"):
        for e in ET.parse(p).getroot().iter("object"):
            a = e.attrib; old.append((p, a["name"], float(a["x"]), float(a["y"])))
    bad = 0
    for p in sorted(glob.glob(os.path.join(HERE, "scenes", "*.xml"))):
        for o in Scene(p).objs.values():
            for q, n, x, y in old:
                if n == o["name"] and abs(x - o["x"]) <= .005 and abs(y - o["y"]) <= .005:
                    print("DUP", os.path.basename(p), o["id"], o["name"], q); bad += 1
    print("dups:", bad)

if __name__ == "__main__":
    if "--dup" in sys.argv: dup()
    else:
        for p in sorted(glob.glob(os.path.join(HERE, "scenes", "*.xml"))): show(p)
