"""Prints each scene: objects, distance from base, what is inside what, per-name orders.
--dup: objects with the same name and position (±5 mm) as in any older scene."""
import os, sys, glob, math
import xml.etree.ElementTree as ET
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))
from common import SCENES, objects, inside, loose

def show(name):
    obs = objects(name); ins = inside(name); lo = loose(name)
    print(f"== {name} ({SCENES[name]['values']})")
    for o in obs.values():
        tag = "CONT" if o["container"] else ("in %d" % ins[o["id"]] if o["id"] in ins else "loose")
        print(f"  {o['id']:2d} {o['name']:12s} {o['color']:7s} x={o['x']:.3f} y={o['y']:+.3f} "
              f"size={o['size']:.3f} d={math.hypot(o['x'], o['y']):.3f} {tag}")
    names = sorted({obs[i]["name"] for i in lo})
    for n in names:
        ids = sorted([i for i in lo if obs[i]["name"] == n], key=lambda i: -obs[i]["y"])
        print(f"  {n}: left->right {ids}; near->far {sorted(ids, key=lambda i: math.hypot(obs[i]['x'], obs[i]['y']))}")
    # table extent
    for o in obs.values():
        r = o["size"] / 2
        if not (0.15 <= o["x"] - r and o["x"] + r <= 0.95 and abs(o["y"]) + r <= 0.72):
            print("  !! near/over table edge:", o["id"])

def dup():
    mine = {n: objects(n) for n in SCENES}
    bad = 0
    for f in glob.glob("/work/main/data/*/scenes/*.xml"):
        for e in ET.parse(f).getroot().iter("object"):
            x, y = float(e.get("x")), float(e.get("y"))
            for n, obs in mine.items():
                for o in obs.values():
                    if o["name"] == e.get("name") and abs(o["x"] - x) <= 0.005 and abs(o["y"] - y) <= 0.005:
                        print("DUP", n, o["id"], o["name"], "~", f, e.get("id")); bad += 1
    print("dup check:", bad, "duplicates")

if __name__ == "__main__":
    if "--dup" in sys.argv:
        dup()
    else:
        for n in SCENES:
            show(n)
