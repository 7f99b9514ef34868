import sys, json, collections
sys.path.insert(0,"src"); sys.path.insert(0,"tools")
import scene as SC
def build(lang):
    mod=__import__(lang); out=[]; num=collections.Counter(); seen=set(); bad=0
    for ds,sc,say,ans,exp,kind in mod.E:
        objs=SC.load(f"scenes/{sc}.xml"); byid={o["id"]:o for o in objs}; ins=SC.inside(objs)
        def err(m):
            nonlocal bad; bad+=1; print("ERR",lang,ds,say,m)
        if say in seen: err("dup say")
        seen.add(say)
        if ds in (3,4) and not ans: err("no answers")
        if exp["act"]=="sort":
            for i in exp["from"]:
                if i not in byid or byid[i]["name"] in SC.CONT or i in ins: err(f"bad from {i}")
            if byid.get(exp["to"],{}).get("name") not in SC.CONT: err("to not container")
            if not 1<=exp["count"]<=len(exp["from"]): err("count")
            if len(set(byid[i]["name"] for i in exp["from"]))>1 and "exclusion" not in kind and "conjunction" not in kind: err("mixed names")
        elif "objects" in exp:
            for i in exp["objects"]:
                if byid[i]["name"] in SC.CONT: err("container listed")
        num[ds]+=1
        out.append({"id":f"h12-{lang}-{ds}-{num[ds]:03d}","lang":lang,"dataset":ds,"scene":f"scenes/{sc}.xml","say":say,"answers":ans,"expect":exp,"kind":kind})
    out.sort(key=lambda e:(e["dataset"],e["id"]))
    with open(f"{lang}.jsonl","w",encoding="utf-8") as fh:
        for e in out: fh.write(json.dumps(e,ensure_ascii=False)+"\n")
    print(lang,len(out),dict(sorted(num.items())),"errors",bad)
    return out
if __name__=="__main__":
    for l in ("en","zh"): build(l)
