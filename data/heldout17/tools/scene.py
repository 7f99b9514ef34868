# throwaway helper from contracts §1 + conventions: containment, orderings, dup check
import sys, glob, math, xml.etree.ElementTree as ET, os
CONT = {"basket", "box", "bin", "tray", "bowl", "bucket", "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}
def load(p):
    objs = {}
    for e in ET.parse(p).getroot().iter("object"):
        a = e.attrib
        objs[int(a["id"])] = dict(id=int(a["id"]), name=a["name"], color=a["color"], x=float(a["x"]), y=float(a["y"]), size=float(a["size"]))
    for o in objs.values():
        o["cont"] = o["name"] in CONT
    for o in objs.values():
        o["in"] = None
        if not o["cont"]:
            for c in objs.values():
                if c["cont"] and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                    o["in"] = c["id"]
    return objs
def loose(objs, **f):
    r = [o for o in objs.values() if not o["cont"] and o["in"] is None]
    for k, v in f.items():
        r = [o for o in r if o[k] == v]
    return r
def show(p):
    objs = load(p)
    print("==", p)
    for o in objs.values():
        print(f'{o["id"]:3} {o["name"]:12} {o["color"]:7} x={o["x"]:.3f} y={o["y"]:+.3f} s={o["size"]:.3f} d={math.hypot(o["x"],o["y"]):.3f}', "CONTAINER" if o["cont"] else "", f'in {o["in"]}' if o["in"] else "")
    # overlap check
    L = [o for o in objs.values()]
    for i, a in enumerate(L):
        for b in L[i+1:]:
            if a["cont"] or b["cont"]: continue
            if a["in"] or b["in"]: continue
            dd = math.hypot(a["x"]-b["x"], a["y"]-b["y"])
            if dd < (a["size"]+b["size"])/2: print("  OVERLAP", a["id"], b["id"], round(dd,3))
    for c in [o for o in L if o["cont"]]:
        for o in L:
            if o["cont"] or o["in"]: continue
            dd = math.hypot(o["x"]-c["x"], o["y"]-c["y"])
            if dd < c["size"]/2 + o["size"]/2 + 0.01: print("  NEAR CONTAINER", o["id"], c["id"], round(dd,3))
def dup(mine):
    old = [p for p in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")]
    O = []
    for p in old:
        for o in load(p).values(): O.append((p, o))
    n = 0
    for p in mine:
        for o in load(p).values():
            for q, u in O:
                if u["name"] == o["name"] and abs(u["x"]-o["x"]) <= 0.005 and abs(u["y"]-o["y"]) <= 0.005:
                    print("DUP", p, o["id"], o["name"], q, u["id"]); n += 1
    print("dups:", n)
if __name__ == "__main__":
    mine = sorted(glob.glob(os.path.join(os.path.dirname(__file__), "..", "scenes", "*.xml")))
    if "--dup" in sys.argv: dup(mine)
    else:
        for p in mine: show(p)
