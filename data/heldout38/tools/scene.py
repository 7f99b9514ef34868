"""Throwaway helper written from contracts §1 and the README conventions only.
Loads a map, says what is inside what, prints per-name orders; --dup compares with older scenes."""
import glob, math, os, sys
import xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"tray", "box", "bin", "basket", "bowl", "bucket", "托盘", "盒子", "桶", "篮子", "碗"}

def load(name):
    path = name if name.endswith(".xml") else os.path.join(SCENES, name + ".xml")
    objs = {}
    for o in ET.parse(path).getroot().iter("object"):
        d = dict(o.attrib)
        for k in ("x", "y", "z", "size"):
            d[k] = float(d[k])
        d["id"] = int(d["id"])
        objs[d["id"]] = d
    for d in objs.values():
        d["container"] = d["name"] in CONTAINERS
        d["in"] = None
    for d in objs.values():
        if d["container"]:
            continue
        for c in objs.values():
            if c["container"] and math.hypot(d["x"] - c["x"], d["y"] - c["y"]) < c["size"] / 2:
                d["in"] = c["id"]
    # size classes per name (loose and inside alike)
    byname = {}
    for d in objs.values():
        byname.setdefault(d["name"], []).append(d["size"])
    for d in objs.values():
        lo, hi = min(byname[d["name"]]), max(byname[d["name"]])
        d["cls"] = None if hi - lo < 1e-9 else ("big" if d["size"] > (lo + hi) / 2 else "small")
    return objs

def dist(d):
    return math.hypot(d["x"], d["y"])

def show(name):
    objs = load(name)
    print(f"== {name}")
    for d in objs.values():
        print(f"  {d['id']:>2} {d['name']:<13} {d['color']:<7} x={d['x']:.3f} y={d['y']:+.3f} s={d['size']:.3f} "
              f"r={dist(d):.3f} {d['cls'] or '':<5} {'CONTAINER' if d['container'] else ''}"
              f"{'in ' + str(d['in']) if d['in'] else ''}")
    names = sorted({d["name"] for d in objs.values() if not d["container"]})
    for n in names:
        loose = [d for d in objs.values() if d["name"] == n and not d["container"] and not d["in"]]
        lr = sorted(loose, key=lambda d: -d["y"])
        nf = sorted(loose, key=lambda d: dist(d))
        print(f"  {n}: left->right {[d['id'] for d in lr]}  near->far {[(d['id'], round(dist(d), 3)) for d in nf]}")
    # overlaps of footprints (loose objects), extent
    L = [d for d in objs.values() if not d["in"]]
    for i, a in enumerate(L):
        for b in L[i + 1:]:
            if math.hypot(a["x"] - b["x"], a["y"] - b["y"]) < (a["size"] + b["size"]) / 2:
                print("  OVERLAP", a["id"], b["id"])
        if not (0.20 <= a["x"] - a["size"] / 2 and a["x"] + a["size"] / 2 <= 0.95
                and -0.70 <= a["y"] - a["size"] / 2 and a["y"] + a["size"] / 2 <= 0.70):
            print("  OUTSIDE", a["id"])
        z = 0.650 if a["container"] else 0.625 + a["size"] / 2
        if abs(a["z"] - z) > 1e-6:
            print("  Z", a["id"])

def dup():
    mine = {os.path.abspath(p) for p in glob.glob(os.path.join(SCENES, "*.xml"))}
    old = [p for p in glob.glob("/work/main/data/**/scenes/*.xml", recursive=True)]
    older = []
    for p in old:
        for o in ET.parse(p).getroot().iter("object"):
            older.append((o.get("name"), float(o.get("x")), float(o.get("y")), p))
    bad = 0
    for p in sorted(mine):
        for d in load(p).values():
            for (n, x, y, q) in older:
                if n == d["name"] and abs(x - d["x"]) <= 0.005 and abs(y - d["y"]) <= 0.005:
                    print("DUP", os.path.basename(p), d["id"], d["name"], q)
                    bad += 1
    print("dup check:", bad, "collisions against", len(older), "older objects in", len(old), "files")

if __name__ == "__main__":
    if sys.argv[1:] == ["--dup"]:
        dup()
    else:
        for p in sorted(glob.glob(os.path.join(SCENES, "*.xml"))):
            show(os.path.splitext(os.path.basename(p))[0])
