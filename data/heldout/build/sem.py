# Semantics helper (data/eval/README.md conventions) used to compute the expected ids from the scene files.
import math, xml.etree.ElementTree as ET
CONT = {"bowl","bucket","tray","box","basket","bin"}
ZH = {"桃子":"peach","芒果":"mango","草莓":"strawberry","李子":"plum","碗":"bowl","篮子":"basket","盒子":"box","猕猴桃":"kiwi",
      "粉色":"pink","黄色":"yellow","绿色":"green","红色":"red","紫色":"purple","白色":"white","棕色":"brown"}
def load(path):
    objs = {}
    for e in ET.parse(path).getroot().findall("object"):
        o = dict(id=int(e.get("id")), name=ZH.get(e.get("name"), e.get("name")), color=ZH.get(e.get("color"), e.get("color")),
                 x=float(e.get("x")), y=float(e.get("y")), size=float(e.get("size")))
        objs[o["id"]] = o
    for o in objs.values():
        o["in"] = None
        if o["name"] in CONT: continue
        for k in objs.values():
            if k["name"] in CONT and math.hypot(o["x"]-k["x"], o["y"]-k["y"]) < k["size"]/2:
                o["in"] = k["id"]
    return objs
def big(objs, o):
    ss = [k["size"] for k in objs.values() if k["name"] == o["name"]]
    lo, hi = min(ss), max(ss)
    assert hi - lo > 0.01, f"{o['name']} has one size"
    return o["size"] > (lo+hi)/2
PICK = {"left": lambda o: -o["y"], "right": lambda o: o["y"], "front": lambda o: o["x"], "back": lambda o: -o["x"],
        "nearest": lambda o: math.hypot(o["x"], o["y"]), "farthest": lambda o: -math.hypot(o["x"], o["y"])}
def sel(objs, name=None, color=None, size=None, place="table", pick=None):
    c = [o for o in objs.values() if o["name"] not in CONT or name in CONT]
    if name in CONT: c = [o for o in objs.values() if o["name"] == name]
    elif place == "table": c = [o for o in c if o["in"] is None]
    elif place is not None: c = [o for o in c if o["in"] == place]
    if name: c = [o for o in c if o["name"] == name]
    if color: c = [o for o in c if o["color"] == color]
    if size: c = [o for o in c if big(objs, o) == (size == "big")]
    if pick == "middle":
        assert len(c) % 2 == 1 and len(c) > 1, "no middle"
        c = sorted(c, key=lambda o: o["y"]); return [c[len(c)//2]["id"]]
    if pick:
        c = sorted(c, key=PICK[pick])
        assert len(c) >= 1
        if len(c) > 1:
            gap = abs(PICK[pick](c[1]) - PICK[pick](c[0]))
            assert gap >= 0.02, f"tie {pick} {c[0]['id']} {c[1]['id']} {gap}"
        return [c[0]["id"]]
    return sorted(o["id"] for o in c)
