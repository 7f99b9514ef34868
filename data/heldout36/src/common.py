"""Scene reading shared by tools/scene.py and tools/build.py (written from contracts §1 only)."""
import glob, math, os
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket",
              "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}


def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter("object"):
        d = {k: o.get(k) for k in ("name", "color", "shape")}
        for k in ("x", "y", "z", "size"):
            d[k] = float(o.get(k))
        d["id"] = int(o.get("id"))
        objs[d["id"]] = d
    for d in objs.values():
        d["container"] = d["name"] in CONTAINERS
        d["in"] = None
        if not d["container"]:
            for c in objs.values():
                if c["name"] in CONTAINERS and math.hypot(d["x"] - c["x"], d["y"] - c["y"]) < c["size"] / 2:
                    d["in"] = c["id"]
        d["dist"] = math.hypot(d["x"], d["y"])
    # big / small: relative within one name (larger half vs smaller half of the size range)
    for d in objs.values():
        sizes = [o["size"] for o in objs.values() if o["name"] == d["name"]]
        lo, hi = min(sizes), max(sizes)
        d["sizeclass"] = None if hi - lo < 0.015 else ("big" if d["size"] > (lo + hi) / 2 else "small")
    return objs


def scene(name):
    return load(os.path.join(ROOT, "scenes", name + ".xml"))


def loose(objs):
    return [o for o in objs.values() if not o["container"] and o["in"] is None]
