# throwaway: scene printout + dup check + helpers, from contracts §1 only
import sys, glob, math, os, xml.etree.ElementTree as ET
CONT = {"basket","box","bin","tray","bowl","bucket","篮子","盒子","桶","托盘","碗","垃圾桶"}
ZH = {"勺子":"spoon","叉子":"fork","碟子":"plate","盒子":"box","桶":"bucket","托盘":"tray","篮子":"basket","山竹":"mangosteen","菠萝":"pineapple","石榴":"pomegranate","火龙果":"pitaya","西瓜":"watermelon","筷子":"chopsticks","茶壶":"teapot"}
def load(p):
    r = ET.parse(p).getroot(); O = {}
    for e in r.findall("object"):
        a = e.attrib
        O[int(a["id"])] = dict(id=int(a["id"]), name=a["name"], color=a["color"], x=float(a["x"]), y=float(a["y"]), size=float(a["size"]))
    for o in O.values():
        o["cont"] = o["name"] in CONT; o["in"] = None
    for o in O.values():
        if o["cont"]: continue
        for c in O.values():
            if c["cont"] and math.hypot(o["x"]-c["x"], o["y"]-c["y"]) < c["size"]/2: o["in"] = c["id"]
    return O
def show(p):
    O = load(p); print("==", os.path.basename(p))
    names = sorted({o["name"] for o in O.values()})
    for n in names:
        g = [o for o in O.values() if o["name"] == n]
        g.sort(key=lambda o: -o["y"])
        print(f" {n}: L->R " + ", ".join(f'{o["id"]}{o["color"][:3]}/{o["size"]}' + (f'[in {o["in"]}]' if o["in"] else '') + f' x{o["x"]} d{math.hypot(o["x"],o["y"]):.3f}' for o in g))
if __name__ == "__main__":
    if sys.argv[1] == "--dup":
        old = [f for f in glob.glob("/work/main/data/*/scenes/*.xml")]
        bad = 0
        for p in glob.glob(os.path.join(os.path.dirname(__file__), "../scenes/*.xml")):
            for o in load(p).values():
                for f in old:
                    for q in load(f).values():
                        if ZH.get(o["name"], o["name"]) == ZH.get(q["name"], q["name"]) and abs(o["x"]-q["x"]) <= .005 and abs(o["y"]-q["y"]) <= .005:
                            print("DUP", p, o["id"], o["name"], f, q["id"]); bad += 1
        print("dups:", bad)
    else:
        for p in sys.argv[1:]: show(p)
