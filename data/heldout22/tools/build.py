#!/usr/bin/env python3
"""Turn the hand-written tables (src/en.py, src/zh.py) into en.jsonl / zh.jsonl and check them.

Checks: every `from` id is a loose object of the scene and every `to` a container;
1 <= count <= |from|; no container among what/where answers (and those ids exist); d3/d4
episodes have answers; only slot names of contracts §2; no duplicate `say`; the optional `chk`
expression re-derives the ids / count (it refuses ties < 11 mm and even middles)."""
import collections
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)

import scene as scn  # noqa: E402
from common import SCENES  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}


def build(lang, rows, prefix="h22"):
    errs = []
    seen = {}
    num = collections.Counter()
    out = []
    loaded = {k: scn.load(v) for k, v in SCENES.items()}
    for r in rows:
        s = loaded[r["scene"]]
        ds = r["dataset"]
        num[ds] += 1
        eid = "%s-%s-%d-%03d" % (prefix, lang, ds, num[ds])
        ex = r["expect"]
        where = "%s (%s)" % (eid, r["say"])
        if r["say"] in seen:
            errs.append("duplicate say: %s = %s" % (where, seen[r["say"]]))
        seen[r["say"]] = eid
        for k in r["answers"]:
            if k not in SLOTS:
                errs.append("bad slot %s in %s" % (k, where))
        if ds in (3, 4) and not r["answers"]:
            errs.append("d3/d4 without answers: " + where)
        if ex["act"] == "sort":
            for i in ex["from"]:
                if i not in s.loose:
                    errs.append("from %d not loose: %s" % (i, where))
            if ex["to"] not in s.cont:
                errs.append("to %d not a container: %s" % (ex["to"], where))
            if not 1 <= ex["count"] <= len(ex["from"]):
                errs.append("bad count: " + where)
            if len(set(ex["from"])) != len(ex["from"]):
                errs.append("repeated from: " + where)
        elif "objects" in ex:
            for i in ex["objects"]:
                if i not in s.obj or i in s.cont:
                    errs.append("bad answer object %d: %s" % (i, where))
            if not ex["objects"]:
                errs.append("empty objects: " + where)
        if r["chk"]:
            expr, to_chk = r["chk"], False
            if expr.startswith("to:"):
                expr, to_chk = expr[3:], True
            try:
                got = eval(expr, {"s": s})
            except ValueError as e:
                errs.append("chk refused (%s): %s" % (e, where))
                got = None
            if got is not None:
                if to_chk:
                    ok = ex["act"] == "sort" and got == ex["to"]
                elif isinstance(got, int) and ex["act"] == "inform" and "count" in ex:
                    ok = got == ex["count"]
                else:
                    g = sorted([got] if isinstance(got, int) else got)
                    want = ex["from"] if ex["act"] == "sort" else ex.get("objects")
                    ok = g == sorted(want)
                if not ok:
                    errs.append("chk mismatch: got %s: %s" % (got, where))
        ep = {"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % SCENES[r["scene"]],
              "say": r["say"], "answers": r["answers"], "expect": ex, "kind": r["kind"]}
        out.append(ep)
    return out, errs


def stats(lang, eps):
    by = collections.Counter(e["dataset"] for e in eps)
    sc = collections.defaultdict(collections.Counter)
    kinds = collections.Counter()
    acts = collections.Counter()
    for e in eps:
        sc[e["scene"]][e["dataset"]] += 1
        for k in e["kind"].split():
            kinds[k] += 1
        ex = e["expect"]
        acts["sort" if ex["act"] == "sort" else ("count" if "count" in ex else "objects")] += 1
    print("%s: total %d  d1..d4 %s" % (lang, len(eps), [by[d] for d in (1, 2, 3, 4)]))
    for k, c in sorted(sc.items()):
        print("   %-26s %s" % (k, "/".join(str(c[d]) for d in (1, 2, 3, 4))))
    print("   acts", dict(acts))
    print("   kinds", dict(sorted(kinds.items())))


def main():
    import en
    import zh
    bad = 0
    for lang, mod in (("en", en), ("zh", zh)):
        eps, errs = build(lang, mod.ROWS)
        for e in errs:
            print("ERROR", e)
        bad += len(errs)
        stats(lang, eps)
        nchk = sum(1 for r in mod.ROWS if r["chk"])
        print("   re-derived by chk:", nchk)
        if "--write" in sys.argv and not errs:
            with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
                for ep in eps:
                    f.write(json.dumps(ep, ensure_ascii=False) + "\n")
    # a say must not appear in both files either
    common_say = {r["say"] for r in en.ROWS} & {r["say"] for r in zh.ROWS}
    if common_say:
        print("ERROR say in both files:", common_say)
        bad += 1
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
