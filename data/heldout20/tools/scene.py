# throwaway: scene printout and duplicate check (contracts §1 + conventions only)
import sys, glob, math, os
import xml.etree.ElementTree as ET
CONT = {"tray","bin","bowl","basket","box","bucket","托盘","盒子","桶","篮子","碗","箱子","crate"}
def load(p):
    r = ET.parse(p).getroot()
    out = {}
    for o in r.iter("object"):
        a = o.attrib
        out[int(a["id"])] = dict(id=int(a["id"]), name=a["name"], color=a["color"], x=float(a["x"]), y=float(a["y"]), z=float(a["z"]), size=float(a["size"]))
    return out
def inside(objs, o):
    for c in objs.values():
        if c["name"] in CONT and c is not o and o["name"] not in CONT:
            if math.hypot(o["x"]-c["x"], o["y"]-c["y"]) < c["size"]/2: return c["id"]
    return None
def loose(objs): return {i:o for i,o in objs.items() if o["name"] not in CONT and inside(objs,o) is None}
def conts(objs): return {i:o for i,o in objs.items() if o["name"] in CONT}
if __name__ == "__main__":
    if sys.argv[1] == "--dup":
        mine = glob.glob(os.path.join(os.path.dirname(__file__), "..", "scenes", "*.xml"))
        old = glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")
        n = 0
        for m in mine:
            for o in load(m).values():
                for p in old:
                    for q in load(p).values():
                        if q["name"] == o["name"] and abs(q["x"]-o["x"]) <= 0.005 and abs(q["y"]-o["y"]) <= 0.005:
                            print("DUP", m, o, p, q); n += 1
        print("dups:", n); sys.exit()
    for p in sys.argv[1:]:
        objs = load(p); print("==", p)
        for o in objs.values():
            i = inside(objs, o)
            print(f'{o["id"]:3} {o["name"]:9} {o["color"]:7} x={o["x"]:.3f} y={o["y"]:+.3f} s={o["size"]:.3f} d={math.hypot(o["x"],o["y"]):.4f}' + (f' IN {i}' if i else '') + (' [C]' if o["name"] in CONT else ''))
        # clearance
        for c in conts(objs).values():
            m = min((math.hypot(o["x"]-c["x"],o["y"]-c["y"]) - c["size"]/2, o["id"]) for o in objs.values() if o["name"] not in CONT and inside(objs,o) != c["id"])
            print("  clearance", c["id"], round(m[0],3), "nearest", m[1])
