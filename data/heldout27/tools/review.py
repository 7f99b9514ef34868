"""Print every episode with the names of its ids, for re-reading against the scene printout."""
import sys, json, os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene import load
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
def nm(o): return "%d:%s/%s%s" % (o["id"], o["color"], o["name"], "(in%d)" % o["inside"] if o["inside"] else "")
for lang in sys.argv[1:]:
    for line in open(os.path.join(ROOT, lang + ".jsonl"), encoding="utf-8"):
        d = json.loads(line); objs = load(os.path.join(ROOT, d["scene"])); e = d["expect"]
        if e["act"] == "sort":
            ex = "SORT %d of [%s] -> %s" % (e["count"], " ".join(nm(objs[i]) for i in e["from"]), nm(objs[e["to"]]))
            if e["count"] > 1 and "Obj_qty" not in d.get("answers", {}): ex += "   !! no Obj_qty"
        elif "count" in e: ex = "COUNT %d" % e["count"]
        else: ex = "OBJS [%s]" % " ".join(nm(objs[i]) for i in e["objects"])
        print("%s %-11s %s\n      %s\n      %s" % (d["id"], d["scene"][7:-4], d["say"], json.dumps(d.get("answers", {}), ensure_ascii=False), ex))
