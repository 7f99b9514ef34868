import json, sys
import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sem import load, sel
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SC = {k: load(f"{ROOT}/scenes/{k}.xml") for k in ("orchard", "breakfast", "market_cn", "workshop")}
EPS = []
def s(scene, **kw): return sel(SC[scene], **kw)
def sort(n, ids, to):
    assert 1 <= n <= len(ids), (n, ids)
    return {"act": "sort", "count": n, "from": list(ids), "to": to}
def cnt(n): return {"act": "inform", "count": n}
def objs(ids): return {"act": "inform", "objects": list(ids)}
def E(ds, scene, say, answers, expect):
    EPS.append((ds, scene, say, answers, expect))
def SA(obj, qty, des, dloc, oloc=None, **over):
    """answers for a sort: obj phrase answers the object slots."""
    a = {"Obj_qty": qty, "Obj_name": obj, "Obj_color": obj, "Obj_size": obj,
         "Obj_location": oloc or obj, "Des_name": des, "Des_location": dloc}
    a.update(over); return a
def QA(loc=None, obj=None, interr=None, **over):
    a = {}
    if loc: a["location"] = loc
    if obj: a.update({"Obj_name": obj, "Obj_color": obj, "Obj_size": obj, "Obj_location": obj})
    if interr: a["interrogative"] = interr
    a.update(over); return a
def write(lang, path):
    per = {}
    with open(path, "w", encoding="utf-8") as f:
        for ds, scene, say, answers, expect in sorted(EPS, key=lambda e: e[0]):
            per[ds] = per.get(ds, 0) + 1
            ep = {"id": f"ho-{lang}-{ds}-{per[ds]:03d}", "lang": lang, "dataset": ds,
                  "scene": f"scenes/{scene}.xml", "say": say, "answers": answers, "expect": expect}
            f.write(json.dumps(ep, ensure_ascii=False) + "\n")
    print(lang, per)
def show():
    for ds, scene, say, answers, expect in EPS:
        objs_ = SC[scene]
        def nm(i): o = objs_[i]; return f"{i}:{o['color']} {o['name']}"
        e = dict(expect)
        if "from" in e: e["from"] = [nm(i) for i in e["from"]]; e["to"] = nm(e["to"])
        if "objects" in e: e["objects"] = [nm(i) for i in e["objects"]]
        print(ds, scene[:4], "|", say, "=>", e)
