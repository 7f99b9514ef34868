# throwaway: tables -> JSONL, with sanity checks (contracts §3 + conventions)
import sys, os, json, math
H = os.path.dirname(os.path.abspath(__file__)); R = os.path.dirname(H)
sys.path[:0] = [os.path.join(R, "src"), H]
from scene import load
import en, zh
DEF_Q = {"en": "Just the one, please.", "zh": "就一个。"}
def build(lang, E):
    out, seen, per = [], set(), {1: 0, 2: 0, 3: 0, 4: 0}
    errs = 0
    for (ds, sc, say, ans, exp, kind, *note) in E:
        objs = load(os.path.join(R, sc))
        ans = dict(ans)
        if exp["act"] == "sort":
            for i in exp["from"]:
                o = objs[i]
                if o["cont"] or o["in"]: print("BAD from", say, i); errs += 1
            if not objs[exp["to"]]["cont"]: print("BAD to", say); errs += 1
            if not 1 <= exp["count"] <= len(exp["from"]): print("BAD count", say); errs += 1
            if ds in (3, 4) and exp["count"] == 1 and "Obj_qty" not in ans: ans["Obj_qty"] = DEF_Q[lang]
        elif "objects" in exp:
            for i in exp["objects"]:
                if objs[i]["cont"]: print("BAD container listed", say); errs += 1
        if ds in (2, 3, 4) and not ans and not (exp["act"] == "inform" and "count" in exp and ds == 2):
            print("NO answers", ds, say); errs += 1
        if say in seen: print("DUP say", say); errs += 1
        seen.add(say)
        per[ds] += 1
        e = {"id": f"h17-{lang}-{ds}-{per[ds]:03d}", "lang": lang, "dataset": ds, "scene": sc, "say": say,
             "answers": ans, "expect": exp, "kind": kind}
        if note: e["note"] = note[0]
        out.append(e)
    with open(os.path.join(R, lang + ".jsonl"), "w", encoding="utf-8") as f:
        for e in out: f.write(json.dumps(e, ensure_ascii=False) + "\n")
    sc = {}
    for e in out: sc.setdefault(e["scene"], [0,0,0,0])[e["dataset"]-1] += 1
    print(lang, per, len(out), "errors", errs, sc)
if __name__ == "__main__":
    build("en", en.E)
    build("zh", zh.E)
