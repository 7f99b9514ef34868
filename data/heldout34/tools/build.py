"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them (throwaway helper).
Checks: every `from` loose, every `to` a container, 1 <= count <= |from|, no container among
what/where answers, d3/d4 have answers, only contracts-§2 slot names, known kind tags, no
duplicate `say`; and, for episodes with a `chk`, re-derives the id from a small expression,
refusing ties (< 11 mm) and even middles."""
import json, math, os, sys
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
from common import SCENES, load  # noqa

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}
KINDS = {"plain", "echo-replace", "correction", "correction:mind", "contrast", "ask-then-do", "fragment:des",
         "fragment:obj", "choice", "location:row", "location:ordinal", "location:middle", "location:superlative",
         "location:comparative", "size", "polysemy:orange", "polysemy:unripe", "quantity", "quantity:all",
         "quantity:both", "exclusion", "only", "instead", "neither", "negation", "conjunction", "question:count",
         "question:what", "question:where", "inside", "en-values", "substring"}
TIE = 0.011


def cands(objs, f):
    out = []
    for o in objs.values():
        if o["container"] != f.get("container", False) or (not o["container"] and o["in"] is not None):
            continue
        if "name" in f and o["name"] != f["name"]:
            continue
        if "color" in f and o["color"] != f["color"]:
            continue
        if "x" in f and abs(o["x"] - f["x"]) > 0.005:
            continue
        if "size" in f:
            same = [p["size"] for p in objs.values() if p["name"] == o["name"]]
            mid = (max(same) + min(same)) / 2
            if max(same) - min(same) < 0.02 or (f["size"] == "big") != (o["size"] > mid):
                continue
        out.append(o)
    return out


def derive(objs, op, f):
    cs = cands(objs, f)
    if not cs:
        raise ValueError("no candidates for %r" % (f,))
    keys = {"left": lambda o: -o["y"], "right": lambda o: o["y"], "front": lambda o: o["x"],
            "back": lambda o: -o["x"], "near": lambda o: math.hypot(o["x"], o["y"]),
            "far": lambda o: -math.hypot(o["x"], o["y"])}
    if op in keys:
        s = sorted(cs, key=keys[op])
        if len(s) > 1 and abs(keys[op](s[1]) - keys[op](s[0])) < TIE:
            raise ValueError("tie for %s among %r" % (op, [o["id"] for o in s]))
        return s[0]["id"]
    s = sorted(cs, key=lambda o: -o["y"])
    for a, b in zip(s, s[1:]):
        if abs(a["y"] - b["y"]) < TIE:
            raise ValueError("y tie %d/%d" % (a["id"], b["id"]))
    if op == "middle":
        if len(s) % 2 == 0:
            raise ValueError("even middle among %r" % [o["id"] for o in s])
        return s[len(s) // 2]["id"]
    if op[0] in "LR":
        n = int(op[1:])
        seq = s if op[0] == "L" else s[::-1]
        if n > len(seq):
            raise ValueError("ordinal beyond group")
        return seq[n - 1]["id"]
    raise ValueError(op)


def build(lang):
    mod = __import__(lang)
    rows, seen, counters, problems, nchk = [], set(), {1: 0, 2: 0, 3: 0, 4: 0}, [], 0
    for ep in mod.EPISODES:
        ds, sk, kind, say, ans, exp = ep[:6]
        chks = ep[6] if len(ep) > 6 else []
        objs = load(sk)
        counters[ds] += 1
        eid = "h34-%s-%d-%03d" % (lang, ds, counters[ds])
        def bad(m):
            problems.append("%s (%s): %s" % (eid, say, m))
        if say in seen:
            bad("duplicate say")
        seen.add(say)
        for t in kind.split():
            if t not in KINDS:
                bad("unknown kind " + t)
        if lang == "zh" and objs[1]["name"].isascii() and "en-values" not in kind.split():
            bad("missing en-values tag")
        for s in ans:
            if s not in SLOTS:
                bad("slot " + s)
        if ds in (3, 4) and not ans:
            bad("d3/d4 without answers")
        if exp["act"] == "sort":
            for i in exp["from"]:
                if i not in objs or objs[i]["container"] or objs[i]["in"] is not None:
                    bad("from %d not loose" % i)
            if exp["to"] not in objs or not objs[exp["to"]]["container"]:
                bad("to %s not a container" % exp["to"])
            if not 1 <= exp["count"] <= len(exp["from"]) or len(set(exp["from"])) != len(exp["from"]):
                bad("count")
        elif "objects" in exp:
            for i in exp["objects"]:
                if i not in objs or objs[i]["container"]:
                    bad("object %d" % i)
        for (op, f, want) in chks:
            nchk += 1
            try:
                got = derive(objs, op, f)
            except ValueError as e:
                bad("chk: %s" % e); continue
            if got != want:
                bad("chk %s %r -> %d, table says %d" % (op, f, got, want))
        row = {"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % SCENES[sk], "say": say,
               "answers": ans, "expect": exp, "kind": kind}
        rows.append(row)
    return rows, problems, nchk


if __name__ == "__main__":
    allbad = []
    for lang in ("en", "zh"):
        rows, problems, nchk = build(lang)
        allbad += problems
        if "--write" in sys.argv and not problems:
            with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
                for r in rows:
                    f.write(json.dumps(r, ensure_ascii=False) + "\n")
        per = {}
        for r in rows:
            k = (r["scene"].split("/")[1][:-4], r["dataset"])
            per[k] = per.get(k, 0) + 1
        print(lang, len(rows), "episodes; per dataset",
              [sum(1 for r in rows if r["dataset"] == d) for d in (1, 2, 3, 4)], "; chk", nchk)
        for sc in sorted({k[0] for k in per}):
            print("   %-16s" % sc, "/".join(str(per.get((sc, d), 0)) for d in (1, 2, 3, 4)))
        acts = {}
        for r in rows:
            a = r["expect"]["act"] + ("" if r["expect"]["act"] == "sort" else (":count" if "count" in r["expect"] else ":objects"))
            acts[a] = acts.get(a, 0) + 1
        print("   acts", acts)
        tags = {}
        for r in rows:
            for t in r["kind"].split():
                tags[t] = tags.get(t, 0) + 1
        print("   kinds", dict(sorted(tags.items())))
    for p in allbad:
        print("PROBLEM", p)
    sys.exit(1 if allbad else 0)
