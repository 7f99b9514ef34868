import sys, glob, math, xml.etree.ElementTree as ET
CONT = {"basket","box","bin","bucket","tray","bowl","篮子","盒子","桶","托盘","碗","垃圾桶"}
def load(p):
    return [dict(id=int(o.get("id")),name=o.get("name"),color=o.get("color"),x=float(o.get("x")),y=float(o.get("y")),size=float(o.get("size"))) for o in ET.parse(p).getroot().iter("object")]
def inside(objs):
    cs=[o for o in objs if o["name"] in CONT]; r={}
    for o in objs:
        if o["name"] in CONT: continue
        for c in cs:
            if math.hypot(o["x"]-c["x"],o["y"]-c["y"])<c["size"]/2: r[o["id"]]=c["id"]
    return r
if __name__=="__main__":
    if sys.argv[1]=="--dup":
        old=[(p,o) for p in glob.glob("/work/main/data/*/scenes/*.xml") for o in load(p)]
        for p in glob.glob("scenes/*.xml"):
            for o in load(p):
                for q,u in old:
                    if u["name"]==o["name"] and abs(u["x"]-o["x"])<=.005 and abs(u["y"]-o["y"])<=.005: print("DUP",p,o,q)
        print("dup check done"); sys.exit()
    for p in sys.argv[1:]:
        objs=load(p); ins=inside(objs); print("==",p)
        for o in objs: print(o["id"],o["name"],o["color"],o["x"],o["y"],o["size"],"dist=%.3f"%math.hypot(o["x"],o["y"]),"IN %d"%ins[o["id"]] if o["id"] in ins else "")
