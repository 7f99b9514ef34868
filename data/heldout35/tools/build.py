#!/usr/bin/env python3
"""Throwaway helper: tables (src/en.py, src/zh.py) -> en.jsonl, zh.jsonl, with checks.

Written only from contracts §1-§3 and the conventions of the README.
"""
import collections, json, math, os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)
from scene import Scene  # noqa
from common import SCENES  # noqa

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}
TIE = 0.011


def pick(sc, filt, op):
    cands = list(sc.loose) if filt.get("kind", "obj") == "obj" else list(sc.containers)
    o = sc.objs
    if "name" in filt:
        cands = [i for i in cands if o[i]["name"] == filt["name"]]
    if "color" in filt:
        cands = [i for i in cands if o[i]["color"] == filt["color"]]
    if "size" in filt:
        cands = [i for i in cands if sc.sizeclass(i) == filt["size"]]
    if "row" in filt:
        rows = sc.rows()
        xs = [x for x, _ in rows]
        cands = [i for i in cands if round(o[i]["x"], 3) == xs[filt["row"] - 1 if filt["row"] > 0 else filt["row"]]]
    if not cands:
        raise ValueError("no candidate for %r" % (filt,))
    key = {"L": lambda i: -o[i]["y"], "R": lambda i: o[i]["y"], "F": lambda i: o[i]["x"],
           "B": lambda i: -o[i]["x"], "near": sc.dist, "far": lambda i: -sc.dist(i)}
    if op == "mid":
        if len(cands) % 2 == 0:
            raise ValueError("even middle %r" % (cands,))
        s = sorted(cands, key=key["L"])
        return s[len(s) // 2]
    if isinstance(op, tuple):
        side, k = op
        s = sorted(cands, key=key[side])
        vals = [key[side](i) for i in s]
        if k - 1 >= len(s):
            raise ValueError("ordinal beyond %r" % (cands,))
        for j in (k - 2, k):
            if 0 <= j < len(s) and abs(vals[j] - vals[k - 1]) < TIE:
                raise ValueError("ordinal tie %r" % (cands,))
        return s[k - 1]
    s = sorted(cands, key=key[op])
    if len(s) > 1 and abs(key[op](s[0]) - key[op](s[1])) < TIE:
        raise ValueError("tie for %s among %r" % (op, cands))
    return s[0]


def build(lang):
    mod = __import__(lang)
    eps = mod.EPISODES
    scenes = {k: Scene(os.path.join(ROOT, v)) for k, v in SCENES.items()}
    out, errs, seen = [], [], set()
    per = collections.Counter()
    nchk = 0
    for e in eps:
        per[e["dataset"]] += 1
        eid = "h35-%s-%d-%03d" % (lang, e["dataset"], per[e["dataset"]])
        sc = scenes[e["scene"]]
        x = e["expect"]

        def err(m):
            errs.append("%s (%s): %s" % (eid, e["say"], m))
        if e["say"] in seen:
            err("duplicate say")
        seen.add(e["say"])
        for s in e["answers"]:
            if s not in SLOTS:
                err("bad slot " + s)
        if e["dataset"] in (3, 4) and not e["answers"]:
            err("d3/d4 without answers")
        if e["dataset"] in (2, 4) and not e["answers"]:
            err("d2/d4 without answers")
        if x["act"] == "sort":
            for i in x["from"]:
                if i not in sc.loose:
                    err("from %d not loose" % i)
            if x["to"] not in sc.containers:
                err("to %d not a container" % x["to"])
            if not 1 <= x["count"] <= len(x["from"]):
                err("bad count")
            if len(set(x["from"])) != len(x["from"]):
                err("dup in from")
        elif "objects" in x:
            for i in x["objects"]:
                if i in sc.containers or i not in sc.objs:
                    err("what/where lists %d" % i)
            if not x["objects"]:
                err("empty objects")
        for (what, filt, op) in e["chk"]:
            nchk += 1
            try:
                got = pick(sc, dict(filt, kind=what), op)
            except ValueError as ex:
                err(str(ex))
                continue
            if what == "obj":
                want = x["from"] if x["act"] == "sort" else x["objects"]
                if want != [got]:
                    err("chk obj gives %d, expect %r" % (got, want))
            else:
                if x.get("to") != got:
                    err("chk des gives %d, expect %r" % (got, x.get("to")))
        rec = {"id": eid, "lang": lang, "dataset": e["dataset"], "scene": SCENES[e["scene"]],
               "say": e["say"], "answers": e["answers"], "expect": x, "kind": e["kind"]}
        out.append(rec)
    with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
        for r in out:
            f.write(json.dumps(r, ensure_ascii=False) + "\n")
    # summary
    cells = collections.Counter((r["scene"], r["dataset"]) for r in out)
    kinds = collections.Counter(t for r in out for t in r["kind"].split())
    acts = collections.Counter(("sort" if r["expect"]["act"] == "sort" else
                                ("count" if "count" in r["expect"] else "objects")) for r in out)
    print("%s: %d episodes, per dataset %s, %d chk" % (lang, len(out), dict(sorted(per.items())), nchk))
    for s in sorted({r["scene"] for r in out}):
        print("   %-24s %s" % (s, "/".join(str(cells[(s, d)]) for d in (1, 2, 3, 4))))
    print("   acts", dict(acts))
    print("   kinds", dict(sorted(kinds.items())))
    for m in errs:
        print("ERR", m)
    return not errs


if __name__ == "__main__":
    ok = all([build(l) for l in (sys.argv[1:] or ["en", "zh"])])
    sys.exit(0 if ok else 1)
