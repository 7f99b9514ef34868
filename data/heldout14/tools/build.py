"""Throwaway: turns src/en.py, src/zh.py tables into en.jsonl / zh.jsonl and checks them."""
import sys, os, json, importlib.util
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene as SC
HERE = SC.HERE
def load(lang):
    spec = importlib.util.spec_from_file_location(lang, os.path.join(HERE, "src", lang + ".py"))
    m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m); return m.EPS
def build(lang):
    eps = load(lang); out = []; seen = set(); n = {1: 0, 2: 0, 3: 0, 4: 0}; bad = 0; nchk = 0
    scenes = {}
    for e in eps:
        ds, sc, say, ans, exp, kind = e[:6]; chk = e[6] if len(e) > 6 else None
        path = os.path.join(HERE, "scenes", sc + ".xml")
        s = scenes.setdefault(sc, SC.Scene(path))
        n[ds] += 1; eid = f"h14-{lang}-{ds}-{n[ds]:03d}"
        err = []
        if say in seen: err.append("dup say")
        seen.add(say)
        if ds in (3, 4) and not ans: err.append("d3/d4 without answers")
        if exp[0] == "s":
            _, cnt, frm, to = exp
            for i in frm:
                o = s.objs.get(i)
                if not o or o["cont"] or o["in"] is not None: err.append(f"from {i} not loose")
            if not s.objs.get(to) or not s.objs[to]["cont"]: err.append(f"to {to} not container")
            if not 1 <= cnt <= len(frm): err.append("count")
            expect = {"act": "sort", "count": cnt, "from": sorted(frm), "to": to}
        elif exp[0] == "c":
            expect = {"act": "inform", "count": exp[1]}
        else:
            for i in exp[1]:
                if s.objs[i]["cont"]: err.append("container in objects")
            expect = {"act": "inform", "objects": sorted(exp[1])}
        if chk:
            nchk += 1
            g = dict(vars(SC)); g["s"] = s; g["sel"] = s.sel
            try:
                v = eval(chk, g)
            except Exception as x:
                err.append(f"chk raised {x}"); v = None
            if v is not None:
                want = expect.get("from", expect.get("objects"))
                if isinstance(v, tuple):  # (from, to)
                    vf, vt = v
                    if vt != expect.get("to"): err.append(f"chk to {vt} != {expect.get('to')}")
                    v = vf
                if isinstance(v, int): v = [v]
                if isinstance(v, list) and v and isinstance(v[0], dict): v = SC.ids(v)
                if exp[0] == "c":
                    if len(v) != exp[1]: err.append(f"chk count {len(v)}")
                elif sorted(v) != sorted(want): err.append(f"chk {sorted(v)} != {want}")
        if err:
            bad += 1; print(eid, say, err)
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": f"scenes/{sc}.xml", "say": say,
               "answers": ans, "expect": expect, "kind": kind}
        out.append(rec)
    with open(os.path.join(HERE, lang + ".jsonl"), "w", encoding="utf-8") as f:
        for r in out: f.write(json.dumps(r, ensure_ascii=False) + "\n")
    per = {}
    for e in eps: per.setdefault(e[1], [0, 0, 0, 0])[e[0] - 1] += 1
    print(lang, "counts", n, "total", len(out), "checked", nchk, "bad", bad, per)
for lang in sys.argv[1:] or ["en", "zh"]: build(lang)
