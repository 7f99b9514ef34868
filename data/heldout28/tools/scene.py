"""Scene printout and checks for blind set 28 (throwaway helper, written from contracts section 1).

python tools/scene.py            print every scene
python tools/scene.py --dup      look for an object with the same name and position (+-5 mm) in
                                 any older scene under /work/main/data/*/scenes/
"""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCN = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"bin", "tray", "box", "basket", "bowl", "bucket",
              "垃圾桶", "托盘", "盒子", "篮子", "碗", "桶"}


def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter("object"):
        objs[int(o.get("id"))] = dict(
            id=int(o.get("id")), name=o.get("name"), color=o.get("color"),
            x=float(o.get("x")), y=float(o.get("y")), z=float(o.get("z")),
            size=float(o.get("size")))
    for o in objs.values():
        o["container"] = o["name"] in CONTAINERS
        o["inside"] = None
    for o in objs.values():
        if o["container"]:
            continue
        for c in objs.values():
            if c["container"] and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                o["inside"] = c["id"]
    return objs


def show(name):
    objs = load(os.path.join(SCN, name + ".xml"))
    print(f"== {name}")
    for o in objs.values():
        d = math.hypot(o["x"], o["y"])
        tag = "CONTAINER" if o["container"] else (f"in {o['inside']}" if o["inside"] else "loose")
        zok = abs(o["z"] - (0.650 if o["container"] else 0.625 + o["size"] / 2)) < 1e-6
        print(f"  {o['id']:>2} {o['name']:<10} {o['color']:<7} x={o['x']:.3f} y={o['y']:+.3f} "
              f"size={o['size']:.3f} d={d:.3f} {tag}{'' if zok else '  Z-WRONG'}")
    names = sorted({o["name"] for o in objs.values()})
    for n in names:
        group = [o for o in objs.values() if o["name"] == n and not o["container"] and not o["inside"]]
        if not group:
            continue
        lr = sorted(group, key=lambda o: -o["y"])
        nf = sorted(group, key=lambda o: math.hypot(o["x"], o["y"]))
        print(f"  {n}: left->right {[o['id'] for o in lr]}  near->far "
              f"{[(o['id'], round(math.hypot(o['x'], o['y']), 3)) for o in nf]}")


def dup():
    mine = {os.path.splitext(os.path.basename(p))[0]: load(p) for p in glob.glob(os.path.join(SCN, "*.xml"))}
    found = 0
    for p in glob.glob("/work/main/data/*/scenes/*.xml"):
        old = load(p)
        for sn, objs in mine.items():
            for o in objs.values():
                for q in old.values():
                    if (q["name"] == o["name"] and abs(q["x"] - o["x"]) <= 0.005
                            and abs(q["y"] - o["y"]) <= 0.005):
                        found += 1
                        print(f"DUP {sn}:{o['id']} {o['name']} ~ {p}:{q['id']}")
    print("duplicates:", found)


if __name__ == "__main__":
    if "--dup" in sys.argv:
        dup()
    else:
        for p in sorted(glob.glob(os.path.join(SCN, "*.xml"))):
            show(os.path.splitext(os.path.basename(p))[0])
