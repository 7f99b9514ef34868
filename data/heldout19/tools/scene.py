# throwaway helper, written from contracts §1 and the conventions only
import sys, glob, math, os, xml.etree.ElementTree as ET
CONT = {"basket","box","bowl","bucket","tray","bin","篮子","盒子","碗","桶","托盘"}
def load(path):
    objs = {}
    for e in ET.parse(path).getroot().iter("object"):
        a = e.attrib
        objs[int(a["id"])] = dict(id=int(a["id"]), name=a["name"], color=a["color"], x=float(a["x"]), y=float(a["y"]), z=float(a["z"]), size=float(a["size"]))
    for o in objs.values():
        o["cont"] = o["name"] in CONT
        o["inside"] = None
        if not o["cont"]:
            for c in objs.values():
                if c["name"] in CONT and math.hypot(o["x"]-c["x"], o["y"]-c["y"]) < c["size"]/2:
                    o["inside"] = c["id"]
        o["d"] = math.hypot(o["x"], o["y"])
    # size class within name
    for o in objs.values():
        same = [p["size"] for p in objs.values() if p["name"] == o["name"]]
        lo, hi = min(same), max(same)
        o["big"] = None if lo == hi else (o["size"] > (lo+hi)/2)
    return objs
def show(path):
    objs = load(path)
    print("==", path)
    for o in objs.values():
        tag = "CONT" if o["cont"] else (f"in {o['inside']}" if o["inside"] else "")
        bs = "" if o["big"] is None else ("big" if o["big"] else "small")
        print(f"{o['id']:3} {o['name']:10} {o['color']:7} {bs:5} x={o['x']:.3f} y={o['y']:+.3f} d={o['d']:.3f} s={o['size']:.3f} {tag}")
    names = sorted({o["name"] for o in objs.values() if not o["cont"]})
    for n in names:
        g = [o for o in objs.values() if o["name"] == n and not o["cont"] and not o["inside"]]
        print(f"  {n}: L->R {[o['id'] for o in sorted(g, key=lambda o:-o['y'])]} near->far {[ (o['id'], round(o['d'],3)) for o in sorted(g, key=lambda o:o['d'])]}")
def dup(path):
    mine = load(path); bad = 0
    for f in glob.glob("/work/main/data/*/scenes/*.xml"):
        for o in load(f).values():
            for m in mine.values():
                if m["name"] == o["name"] and abs(m["x"]-o["x"]) <= 0.005 and abs(m["y"]-o["y"]) <= 0.005 and abs(m["z"]-o["z"]) <= 0.005:
                    print("DUP", path, m["id"], m["name"], f, o["id"]); bad += 1
    return bad
if __name__ == "__main__":
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes")
    fs = sorted(glob.glob(os.path.join(here, "*.xml")))
    if "--dup" in sys.argv:
        print("dups:", sum(dup(f) for f in fs))
    else:
        for f in fs: show(f)
