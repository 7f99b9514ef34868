# throwaway: turns the hand-written tables (src/en.py, src/zh.py) into JSONL and checks them
import sys, os, json, math, importlib.util
here = os.path.dirname(os.path.abspath(__file__)); root = os.path.join(here, "..")
sys.path.insert(0, here)
from scene import load
ZH = {"红":"红色","绿":"绿色","蓝":"蓝色","黄":"黄色","白":"白色","黑":"黑色","紫":"紫色","橙":"橙色","棕":"棕色","银":"银色","粉":"粉色"}
def mk(objs):
    def q(name=None, color=None, big=None, loose=True, x=None):
        r = [o for o in objs.values() if not o["cont"] and (not loose or not o["inside"])
             and (name is None or o["name"] == name) and (color is None or o["color"] in (color, ZH.get(color)))
             and (big is None or o["big"] == big) and (x is None or abs(o["x"]-x) < 0.01)]
        return sorted(r, key=lambda o: -o["y"])  # left -> right
    def ids(g): return sorted(o["id"] for o in g)
    def gap(a, b, key, why):
        if abs(key(a) - key(b)) < 0.011: raise SystemExit(f"tie {why}: {a['id']} {b['id']}")
    def left(g):
        if len(g) > 1: gap(g[0], g[1], lambda o: o["y"], "left")
        return [g[0]]
    def right(g):
        if len(g) > 1: gap(g[-1], g[-2], lambda o: o["y"], "right")
        return [g[-1]]
    def front(g):
        s = sorted(g, key=lambda o: o["x"])
        if len(s) > 1: gap(s[0], s[1], lambda o: o["x"], "front")
        return [s[0]]
    def back(g):
        s = sorted(g, key=lambda o: -o["x"])
        if len(s) > 1: gap(s[0], s[1], lambda o: o["x"], "back")
        return [s[0]]
    def near(g):
        s = sorted(g, key=lambda o: o["d"])
        if len(s) > 1: gap(s[0], s[1], lambda o: o["d"], "near")
        return [s[0]]
    def far(g):
        s = sorted(g, key=lambda o: -o["d"])
        if len(s) > 1: gap(s[0], s[1], lambda o: o["d"], "far")
        return [s[0]]
    def big(g):
        s = sorted(g, key=lambda o: -o["size"])
        if len(s) > 1 and s[0]["size"] - s[1]["size"] < 0.011: raise SystemExit("tie big")
        return [s[0]]
    def mid(g):
        if len(g) % 2 == 0: raise SystemExit("even middle")
        return [g[len(g)//2]]
    def nth(g, k, fromright=False):
        return [(g[::-1] if fromright else g)[k-1]]
    def cont(name=None, color=None):
        return [o for o in objs.values() if o["cont"] and (name is None or o["name"] == name) and (color is None or o["color"] in (color, ZH.get(color)))]
    def inside(cid): return [o for o in objs.values() if o["inside"] == cid]
    def minus(a, b): return [o for o in a if o["id"] not in {p["id"] for p in b}]
    return dict(q=q, ids=ids, left=left, right=right, front=front, back=back, near=near, far=far, big=big, mid=mid, nth=nth, cont=cont, inside=inside, minus=minus)
def build(lang):
    spec = importlib.util.spec_from_file_location(lang, os.path.join(root, "src", lang + ".py"))
    m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m)
    out, seen, n, chk = [], set(), {1:0,2:0,3:0,4:0}, 0
    for e in m.EPISODES:
        ds, scene, say, answers, expect, kind = e[:6]
        extra = e[6] if len(e) > 6 else {}
        objs = load(os.path.join(root, "scenes", scene + ".xml"))
        n[ds] += 1
        eid = f"h19-{lang}-{ds}-{n[ds]:03d}"
        if say in seen: raise SystemExit(f"dup say {eid}: {say}")
        seen.add(say)
        if ds in (2, 3, 4) and not answers and expect[0] != "count": raise SystemExit(f"{eid}: no answers")
        if expect[0] == "sort":
            _, cnt, frm, to = expect
            for i in frm:
                if objs[i]["cont"] or objs[i]["inside"]: raise SystemExit(f"{eid}: from {i} not loose")
            if not objs[to]["cont"]: raise SystemExit(f"{eid}: to {to} not container")
            if not 1 <= cnt <= len(frm) or len(set(frm)) != len(frm): raise SystemExit(f"{eid}: count")
            ex = {"act": "sort", "count": cnt, "from": sorted(frm), "to": to}
        elif expect[0] == "count":
            ex = {"act": "inform", "count": expect[1]}
        else:
            for i in expect[1]:
                if objs[i]["cont"]: raise SystemExit(f"{eid}: container in objects")
            ex = {"act": "inform", "objects": sorted(expect[1])}
        if "chk" in extra:
            env = mk(objs); got = env["ids"](eval(extra["chk"], env))
            want = ex.get("from", ex.get("objects"))
            if expect[0] == "count": got, want = len(got), ex["count"]
            if got != want: raise SystemExit(f"{eid}: chk {extra['chk']} -> {got} != {want}")
            chk += 1
        if "to" in extra:
            env = mk(objs); t = eval(extra["to"], env)
            if len(t) != 1 or t[0]["id"] != ex["to"]: raise SystemExit(f"{eid}: to-chk {[o['id'] for o in t]}")
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": f"scenes/{scene}.xml", "say": say,
               "answers": answers, "expect": ex, "kind": kind}
        if "note" in extra: rec["note"] = extra["note"]
        out.append(rec)
    with open(os.path.join(root, lang + ".jsonl"), "w", encoding="utf-8") as f:
        for r in sorted(out, key=lambda r: (r["dataset"], r["id"])):
            f.write(json.dumps(r, ensure_ascii=False) + "\n")
    per = {}
    for r in out: per.setdefault(r["scene"], [0,0,0,0])[r["dataset"]-1] += 1
    print(lang, len(out), n, "chk", chk, per)
if __name__ == "__main__":
    for l in sys.argv[1:] or ["en", "zh"]: build(l)
