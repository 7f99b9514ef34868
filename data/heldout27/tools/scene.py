"""Print a scene: every object, distance from the base, what it is inside; per-name orders.
--dup: check no object has the name and position (+-5 mm) of an object in an older scene."""
import sys, glob, math, os, xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
CONT = {"tray", "basket", "box", "bowl", "bin", "bucket", "托盘", "篮子", "盒子", "碗", "桶"}

def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter("object"):
        objs[int(o.get("id"))] = dict(id=int(o.get("id")), name=o.get("name"), color=o.get("color"),
                                     x=float(o.get("x")), y=float(o.get("y")), z=float(o.get("z")),
                                     size=float(o.get("size")))
    for o in objs.values():
        o["cont"] = o["name"] in CONT
        o["inside"] = None
        if not o["cont"]:
            for c in objs.values():
                if c["name"] in CONT and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                    o["inside"] = c["id"]
        o["d"] = math.hypot(o["x"], o["y"])
    return objs

def show(path):
    objs = load(path)
    print("==", os.path.basename(path))
    for o in objs.values():
        print("%3d %-10s %-7s x=%.3f y=%+.3f size=%.3f d=%.3f %s" % (o["id"], o["name"], o["color"], o["x"], o["y"],
              o["size"], o["d"], "CONT" if o["cont"] else ("in %d" % o["inside"] if o["inside"] else "")))
    names = sorted({o["name"] for o in objs.values() if not o["cont"]})
    for n in names:
        g = [o for o in objs.values() if o["name"] == n and not o["cont"] and not o["inside"]]
        lr = sorted(g, key=lambda o: -o["y"])
        nf = sorted(g, key=lambda o: o["d"])
        print("  %s L->R %s   near->far %s" % (n, [o["id"] for o in lr], ["%d:%.3f" % (o["id"], o["d"]) for o in nf]))

def dup(paths):
    mine = {os.path.abspath(p) for p in paths}
    old = [p for p in glob.glob("/work/main/data/*/scenes/*.xml")]
    bad = 0
    for p in paths:
        for o in load(p).values():
            for q in old:
                for r in load(q).values():
                    if r["name"] == o["name"] and abs(r["x"] - o["x"]) <= 0.005 and abs(r["y"] - o["y"]) <= 0.005:
                        print("DUP", os.path.basename(p), o["id"], o["name"], "~", q, r["id"]); bad += 1
    print("dup check:", bad, "duplicates")
    # within-table and z rules
    for p in paths:
        for o in load(p).values():
            assert 0.25 <= o["x"] <= 0.85 and -0.60 <= o["y"] <= 0.60, (p, o)
            zz = 0.650 if o["cont"] else round(0.625 + o["size"] / 2, 4)
            assert abs(o["z"] - zz) < 1e-6, (p, o)

if __name__ == "__main__":
    ps = sorted(glob.glob(os.path.join(HERE, "..", "scenes", "*.xml")))
    if "--dup" in sys.argv:
        dup(ps)
    else:
        for p in ps:
            show(p)
