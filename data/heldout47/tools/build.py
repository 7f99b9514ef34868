"""Turn src/en.py and src/zh.py into en.jsonl / zh.jsonl and check them (blind set 47)."""
import json, math, os, sys
H = os.path.dirname(os.path.abspath(__file__)) + "/../"
sys.path[:0] = [H + "src", H + "tools"]
import scene
SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size", "Des_name", "Des_location"}
TIE = 0.011

class Tie(Exception):
    pass

def helpers(M):
    loose = {i for i, o in M.items() if not o["cont"] and not o["in"]}
    def sel(name=None, color=None, ids=None):
        c = [i for i in (ids or loose) if (name is None or M[i]["name"] == name) and (color is None or M[i]["color"] == color)]
        return c
    def ext(ids, key, sign):
        s = sorted(ids, key=lambda i: sign * key(M[i]))
        if len(s) > 1 and abs(key(M[s[0]]) - key(M[s[1]])) < TIE:
            raise Tie("tie %s" % s[:2])
        return s[0]
    f = {
        "sel": sel,
        "left": lambda ids: ext(ids, lambda o: o["y"], -1),
        "right": lambda ids: ext(ids, lambda o: o["y"], 1),
        "front": lambda ids: ext(ids, lambda o: o["x"], 1),
        "back": lambda ids: ext(ids, lambda o: o["x"], -1),
        "near": lambda ids: ext(ids, lambda o: o["d"], 1),
        "far": lambda ids: ext(ids, lambda o: o["d"], -1),
        "conts": lambda name=None, color=None: [i for i, o in M.items() if o["cont"] and (name is None or o["name"] == name) and (color is None or o["color"] == color)],
        "inside": lambda c: sorted(i for i, o in M.items() if o["in"] == c),
    }
    def middle(ids):
        if len(ids) % 2 == 0:
            raise Tie("even middle %s" % ids)
        s = sorted(ids, key=lambda i: -M[i]["y"])
        return s[len(s) // 2]
    def nth_left(ids, n):
        s = sorted(ids, key=lambda i: -M[i]["y"])
        return s[n - 1]
    def nth_right(ids, n):
        s = sorted(ids, key=lambda i: M[i]["y"])
        return s[n - 1]
    def row(k):
        xs = sorted({round(M[i]["x"], 3) for i in loose})
        return [i for i in loose if round(M[i]["x"], 3) == xs[k]]
    f.update(middle=middle, nth_left=nth_left, nth_right=nth_right, row=row, loose=sorted(loose))
    return f

def build(lang):
    mod = __import__(lang)
    out, seen, n, bad, nchk = [], set(), {1: 0, 2: 0, 3: 0, 4: 0}, 0, 0
    for ep in mod.EPS:
        sc, ds, say, ans, exp, kind = ep[:6]
        chk = ep[6] if len(ep) > 6 else None
        M = scene.load(H + "scenes/%s.xml" % sc)
        n[ds] += 1
        eid = "h47-%s-%d-%03d" % (lang, ds, n[ds])
        err = []
        if say in seen:
            err.append("duplicate say")
        seen.add(say)
        for k in ans:
            if k not in SLOTS:
                err.append("slot " + k)
        if ds in (2, 3, 4) and not ans:
            err.append("no answers")
        if exp["act"] == "sort":
            for i in exp["from"]:
                if i not in M or M[i]["cont"] or M[i]["in"]:
                    err.append("from %s not loose" % i)
            if not M[exp["to"]]["cont"]:
                err.append("to not container")
            if not 1 <= exp["count"] <= len(exp["from"]):
                err.append("count")
        elif "objects" in exp:
            for i in exp["objects"]:
                if M[i]["cont"]:
                    err.append("container in answer")
        if lang == "zh" and not sc.startswith("zh_") and "en-values" not in kind.split():
            err.append("en-values tag missing")
        if chk:
            nchk += 1
            try:
                v = eval(chk, helpers(M))
            except Tie as e:
                err.append(str(e))
                v = None
            want = exp.get("from") if exp["act"] == "sort" else exp.get("objects", exp.get("count"))
            if isinstance(v, tuple):  # (objects, to) or (objects, count, to)
                got = (sorted(v[0]) if isinstance(v[0], list) else [v[0]], v[-1])
                if got != (sorted(exp["from"]), exp["to"]):
                    err.append("check %s gives %s" % (chk, got))
            elif isinstance(v, list):
                if sorted(v) != sorted(want if isinstance(want, list) else []):
                    err.append("check %s gives %s" % (chk, v))
            elif v is not None:
                if (isinstance(want, list) and want != [v]) or (isinstance(want, int) and want != v):
                    err.append("check %s gives %s" % (chk, v))
        if err:
            bad += 1
            print(eid, say, err)
        d = {"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % sc, "say": say, "answers": ans,
             "expect": exp, "kind": kind}
        out.append(json.dumps(d, ensure_ascii=False))
    open(H + lang + ".jsonl", "w", encoding="utf-8").write("\n".join(out) + "\n")
    print(lang, n, "total", sum(n.values()), "checked", nchk, "bad", bad)

if __name__ == "__main__":
    for lang in sys.argv[1:] or ["en", "zh"]:
        build(lang)
