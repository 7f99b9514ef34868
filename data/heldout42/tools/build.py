#!/usr/bin/env python3
"""Turns src/en.py and src/zh.py into en.jsonl and zh.jsonl and checks them (throwaway helper)."""
import collections, json, os, sys

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
sys.path[:0] = [os.path.join(HERE, "src"), os.path.join(HERE, "tools")]
import scene as sc  # noqa: E402
import en, zh  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}
PREFIX = "h42"


def build(lang, eps):
    errs = []
    scenes = {}
    out = []
    n = collections.Counter()
    says = set()
    nchk = 0
    for e in eps:
        ds = e["dataset"]
        n[ds] += 1
        eid = f"{PREFIX}-{lang}-{ds}-{n[ds]:03d}"
        s = scenes.setdefault(e["scene"], sc.load(e["scene"]))
        x = e["expect"]
        where = f"{eid} [{e['say']}]"
        if e["say"] in says:
            errs.append(f"{where}: duplicate say")
        says.add(e["say"])
        for k in e["answers"]:
            if k not in SLOTS:
                errs.append(f"{where}: slot {k}")
        if ds in (3, 4) and not e["answers"]:
            errs.append(f"{where}: d3/d4 without answers")
        if not e["kind"].strip():
            errs.append(f"{where}: no kind")
        loose, conts = set(s.loose()), set(s.containers())
        if x["act"] == "sort":
            if not set(x["from"]) <= loose:
                errs.append(f"{where}: from not loose {set(x['from']) - loose}")
            if x["to"] not in conts:
                errs.append(f"{where}: to not a container")
            if not (1 <= x["count"] <= len(x["from"])) or len(set(x["from"])) != len(x["from"]):
                errs.append(f"{where}: count/from")
        elif "objects" in x:
            if set(x["objects"]) & conts or not set(x["objects"]) <= set(s.objs):
                errs.append(f"{where}: objects")
        for kind, sel, rank, kw in e["chk"]:
            nchk += 1
            try:
                got = s.pick(sel, rank, **dict(kw))
            except ValueError as ex:
                errs.append(f"{where}: chk refused: {ex}")
                continue
            want = x["to"] if kind == "to" else (x["from"][0] if len(x["from"]) == 1 else None)
            if got != want:
                errs.append(f"{where}: chk {kind} {sel} {rank} {kw} -> {got}, expect {want}")
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": f"scenes/{e['scene']}.xml", "say": e["say"],
               "answers": e["answers"], "expect": x, "kind": e["kind"]}
        out.append(rec)
    total = sum(n.values())
    if not 150 <= total <= 170:
        errs.append(f"{lang}: {total} episodes")
    with open(os.path.join(HERE, f"{lang}.jsonl"), "w", encoding="utf-8") as f:
        for r in out:
            f.write(json.dumps(r, ensure_ascii=False) + "\n")
    per = collections.Counter((r["scene"], r["dataset"]) for r in out)
    print(f"{lang}: {total} episodes, d1-d4 {[n[d] for d in (1, 2, 3, 4)]}, {nchk} re-derived")
    for scn in sorted({r['scene'] for r in out}):
        print(f"   {scn}: {[per[(scn, d)] for d in (1, 2, 3, 4)]}")
    acts = collections.Counter("sort" if r["expect"]["act"] == "sort" else
                               ("count" if "count" in r["expect"] else "objects") for r in out)
    print("   expect:", dict(acts))
    kinds = collections.Counter(t for r in out for t in r["kind"].split())
    print("   kinds:", dict(sorted(kinds.items())))
    return errs


if __name__ == "__main__":
    errs = build("en", en.EPISODES) + build("zh", zh.EPISODES)
    for e in errs:
        print("ERROR", e)
    sys.exit(1 if errs else 0)
