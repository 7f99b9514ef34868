"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them. Throwaway helper.

Checks: every `from` id is a loose object and every `to` a container; 1 <= count <= |from|;
no container among what/where answers; d3/d4 episodes have answers; only contracts §2 slot
names; no duplicate `say`; and for rows with `chk`/`chkto`, the ids re-derived by a small
expression (tools/scene.py, which refuses ties < 11 mm and even middles) equal the expectation.
"""
import collections
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "src"))

import scene as scn  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}


def build(lang, episodes, scenes):
    errors = []
    out = []
    counters = collections.Counter()
    says = collections.Counter(e["say"] for e in episodes)
    for s, n in says.items():
        if n > 1:
            errors.append("duplicate say: %r" % s)
    n_chk = 0
    for e in episodes:
        ds = e["dataset"]
        counters[ds] += 1
        eid = "h30-%s-%d-%03d" % (lang, ds, counters[ds])
        sc = scenes[e["scene"]]
        ex = e["expect"]
        where = "%s %r" % (eid, e["say"])
        for k in e["answers"]:
            if k not in SLOTS:
                errors.append("%s: bad slot %s" % (where, k))
        if ds in (3, 4) and not e["answers"]:
            errors.append("%s: d%d without answers" % (where, ds))
        if ex["act"] == "sort":
            for i in ex["from"]:
                o = sc.objs.get(i)
                if o is None or o.container or o.inside is not None:
                    errors.append("%s: from %d is not a loose object" % (where, i))
            to = sc.objs.get(ex["to"])
            if to is None or not to.container:
                errors.append("%s: to %s is not a container" % (where, ex["to"]))
            if not 1 <= ex["count"] <= len(ex["from"]) or len(set(ex["from"])) != len(ex["from"]):
                errors.append("%s: bad count/from" % where)
        elif "objects" in ex:
            for i in ex["objects"]:
                o = sc.objs.get(i)
                if o is None or o.container:
                    errors.append("%s: answer %d is not an object" % (where, i))
        try:
            if e["chk"]:
                n_chk += 1
                got = sorted(e["chk"](sc))
                want = sorted(ex["from"] if ex["act"] == "sort" else ex["objects"])
                if got != want:
                    errors.append("%s: chk gives %s, expect %s" % (where, got, want))
            if e["chkto"]:
                n_chk += 1
                got = e["chkto"](sc)
                if got != ex["to"]:
                    errors.append("%s: chkto gives %s, expect %s" % (where, got, ex["to"]))
        except ValueError as err:
            errors.append("%s: chk refused: %s" % (where, err))
        out.append({"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % e["scene"],
                    "say": e["say"], "answers": e["answers"], "expect": ex, "kind": e["kind"]})
    return out, errors, n_chk


def main():
    scenes = scn.load_all()
    import en
    import zh
    total_err = 0
    for lang, mod in (("en", en), ("zh", zh)):
        eps, errors, n_chk = build(lang, mod.EPISODES, scenes)
        for er in errors:
            print("ERROR", er)
        total_err += len(errors)
        per = collections.Counter(e["dataset"] for e in eps)
        per_scene = collections.defaultdict(collections.Counter)
        kinds = collections.Counter()
        acts = collections.Counter()
        for e in eps:
            per_scene[e["scene"]][e["dataset"]] += 1
            kinds.update(e["kind"].split())
            acts["sort" if e["expect"]["act"] == "sort" else
                 ("count" if "count" in e["expect"] else "what/where")] += 1
        print("%s: %d episodes, per dataset %s, re-derived %d" % (
            lang, len(eps), [per[d] for d in (1, 2, 3, 4)], n_chk))
        for s, c in sorted(per_scene.items()):
            print("   %-26s %s" % (s, "/".join(str(c[d]) for d in (1, 2, 3, 4))))
        print("   acts", dict(acts))
        print("   kinds", dict(sorted(kinds.items())))
        if "--write" in sys.argv and not errors:
            with open(os.path.join(ROOT, "%s.jsonl" % lang), "w", encoding="utf-8") as f:
                for e in sorted(eps, key=lambda e: (e["dataset"], e["id"])):
                    f.write(json.dumps(e, ensure_ascii=False) + "\n")
    sys.exit(1 if total_err else 0)


if __name__ == "__main__":
    main()
