"""Print a blind-31 map (distances, inside, per-name orders); --dup compares with older scenes."""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket",
              "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}


def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter("object"):
        d = dict(o.attrib)
        for k in ("x", "y", "z", "size"):
            d[k] = float(d[k])
        d["id"] = int(d["id"])
        objs[d["id"]] = d
    for o in objs.values():
        o["container"] = o["name"] in CONTAINERS
        o["in"] = None
        if not o["container"]:
            for c in objs.values():
                if c["name"] in CONTAINERS and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                    o["in"] = c["id"]
    return objs


def show(path):
    objs = load(path)
    print("==", os.path.basename(path))
    for o in objs.values():
        print("%3d %-8s %-7s x=%.3f y=%+.3f size=%.3f r=%.3f %s" % (
            o["id"], o["name"], o["color"], o["x"], o["y"], o["size"], math.hypot(o["x"], o["y"]),
            "CONTAINER" if o["container"] else ("in %d" % o["in"] if o["in"] else "loose")))
    names = sorted({o["name"] for o in objs.values() if not o["container"]})
    for n in names:
        g = [o for o in objs.values() if o["name"] == n and o["in"] is None]
        print("  %s left->right: %s  near->far: %s" % (
            n, [o["id"] for o in sorted(g, key=lambda o: -o["y"])],
            [o["id"] for o in sorted(g, key=lambda o: math.hypot(o["x"], o["y"]))]))
    # clearance between loose objects and containers
    for o in objs.values():
        if o["container"] or o["in"]:
            continue
        for c in objs.values():
            if c["container"]:
                d = math.hypot(o["x"] - c["x"], o["y"] - c["y"])
                if d < c["size"] / 2 + o["size"] / 2:
                    print("  WARNING overlap", o["id"], c["id"], round(d, 3))


def dup():
    mine = glob.glob(os.path.join(ROOT, "scenes", "*.xml"))
    older = [p for p in glob.glob("/work/main/data/**/scenes/*.xml", recursive=True)]
    older += glob.glob("/work/main/data/scenes/*.xml")
    older = sorted(set(older))
    print("older scene files:", len(older))
    bad = 0
    for p in mine:
        for o in load(p).values():
            for q in older:
                for r in load(q).values():
                    if r["name"] == o["name"] and abs(r["x"] - o["x"]) <= 0.005 and abs(r["y"] - o["y"]) <= 0.005:
                        print("DUP", os.path.basename(p), o["id"], o["name"], "~", q, r["id"])
                        bad += 1
    print("duplicates:", bad)


if __name__ == "__main__":
    if "--dup" in sys.argv:
        dup()
    else:
        for p in sorted(glob.glob(os.path.join(ROOT, "scenes", "*.xml"))):
            show(p)
