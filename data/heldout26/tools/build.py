"""Turns src/en.py and src/zh.py into en.jsonl and zh.jsonl, checking as it goes.
Throwaway helper of blind set 26; written only from contracts sections 1-3 and README.md."""
import collections
import importlib
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)
import scene as sc  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
KINDS = {"plain", "echo-replace", "correction", "fragment:des", "fragment:obj", "choice",
         "location:row", "location:ordinal", "location:middle", "location:superlative",
         "location:comparative", "location:compound", "size", "polysemy:orange", "quantity",
         "quantity:all", "quantity:both", "exclusion", "conjunction", "question:count",
         "question:what", "question:where", "inside", "polite", "en-values", "dialect:dongbei"}
OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")


def build(lang):
    import common
    common.EPISODES.clear()
    if lang in sys.modules:
        del sys.modules[lang]
    importlib.import_module(lang)
    eps = list(common.EPISODES)
    errors = []
    scenes = {}
    per_ds = collections.Counter()
    says = set()
    out = []
    nchk = ntchk = 0
    for e in eps:
        ds = e["dataset"]
        per_ds[ds] += 1
        eid = "h26-%s-%d-%03d" % (lang, ds, per_ds[ds])
        s = scenes.setdefault(e["scene"], sc.load(e["scene"]))
        x = e["expect"]
        a = e["answers"]
        where = "%s (%s)" % (eid, e["say"])
        if e["say"] in says:
            errors.append("duplicate say " + where)
        says.add(e["say"])
        for k in e["kind"].split():
            if k not in KINDS:
                errors.append("unknown kind %s %s" % (k, where))
        if lang == "en" and "en-values" in e["kind"]:
            errors.append("en-values on an English episode " + where)
        for k in a:
            if k not in SLOTS:
                errors.append("bad slot %s %s" % (k, where))
            if not a[k].strip():
                errors.append("empty answer %s %s" % (k, where))
        if ds in (3, 4) and not a:
            errors.append("d3/d4 without answers " + where)
        # an object answer is given under every object slot, a destination answer under both
        if any(k in a for k in OBJ_SLOTS) and not all(k in a for k in OBJ_SLOTS):
            errors.append("object answer not under every object slot " + where)
        if any(k in a for k in ("Des_name", "Des_location")) and not all(
                k in a for k in ("Des_name", "Des_location")):
            errors.append("destination answer not under both slots " + where)
        if x["act"] == "sort":
            if x["to"] not in s.cont:
                errors.append("to is not a container " + where)
            for i in x["from"]:
                if i not in s.obj or s.is_container(i) or s.inside(i) is not None:
                    errors.append("from %s is not a loose object %s" % (i, where))
            if len(set(x["from"])) != len(x["from"]):
                errors.append("duplicate from " + where)
            if not 1 <= x["count"] <= len(x["from"]):
                errors.append("count out of range " + where)
            if ds in (3, 4) and not any(k in a for k in ("Des_name", "Des_location")) and not any(
                    k in a for k in OBJ_SLOTS + ("Obj_qty",)):
                errors.append("incomplete episode answers nothing " + where)
        elif x["act"] == "inform":
            if "objects" in x:
                for i in x["objects"]:
                    if i not in s.obj or s.is_container(i):
                        errors.append("answer lists a non-object %s %s" % (i, where))
        else:
            errors.append("bad act " + where)
        if e["chk"]:
            nchk += 1
            try:
                got = eval(e["chk"], {"s": s})
            except sc.Tie as t:
                errors.append("chk refused (%s) %s" % (t, where))
                got = None
            if got is not None:
                got = set(got) if isinstance(got, (list, tuple, set)) else {got}
                if x["act"] == "sort":
                    want = set(x["from"])
                elif "objects" in x:
                    want = set(x["objects"])
                else:
                    want = None
                    if len(got) != x["count"]:
                        errors.append("chk count %d != %d %s" % (len(got), x["count"], where))
                if want is not None and got != want:
                    errors.append("chk %s != %s %s" % (sorted(got), sorted(want), where))
        if e["tchk"]:
            ntchk += 1
            try:
                got = eval(e["tchk"], {"s": s})
                if got != x["to"]:
                    errors.append("tchk %s != %s %s" % (got, x["to"], where))
            except sc.Tie as t:
                errors.append("tchk refused (%s) %s" % (t, where))
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % e["scene"],
               "say": e["say"], "answers": a, "expect": x, "kind": e["kind"]}
        out.append(rec)
    # order by dataset then number, as ids are numbered per dataset in table order
    out.sort(key=lambda r: (r["dataset"], r["id"]))
    return out, errors, nchk, ntchk


def summary(lang, out):
    ds = collections.Counter(r["dataset"] for r in out)
    print("%s: %d episodes; d1..d4 = %s" % (lang, len(out), [ds[i] for i in (1, 2, 3, 4)]))
    per = collections.defaultdict(collections.Counter)
    for r in out:
        per[r["scene"]][r["dataset"]] += 1
    for sn, c in sorted(per.items()):
        print("   %-28s %s" % (sn, "/".join(str(c[i]) for i in (1, 2, 3, 4))))
    acts = collections.Counter()
    for r in out:
        x = r["expect"]
        acts["sort" if x["act"] == "sort" else ("how-many" if "count" in x else "what/where")] += 1
    print("   acts", dict(acts))
    kinds = collections.Counter(k for r in out for k in r["kind"].split())
    print("   kinds", dict(sorted(kinds.items())))
    if lang == "en":
        w = [len(r["say"].split()) for r in out]
    else:
        w = [len(r["say"]) for r in out]
    print("   say length: mean %.1f, max %d, >= %d: %d" % (
        sum(w) / len(w), max(w), 12 if lang == "en" else 15,
        sum(1 for v in w if v >= (12 if lang == "en" else 15))))


if __name__ == "__main__":
    bad = 0
    for lang in ("en", "zh"):
        out, errors, nchk, ntchk = build(lang)
        for er in errors:
            print("ERROR", er)
        bad += len(errors)
        if not 150 <= len(out) <= 170:
            print("ERROR count", lang, len(out))
            bad += 1
        summary(lang, out)
        print("   re-derived by expression: %d from/objects, %d destinations" % (nchk, ntchk))
        if "--write" in sys.argv and not errors:
            with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
                for r in out:
                    f.write(json.dumps(r, ensure_ascii=False) + "\n")
    print("errors:", bad)
    sys.exit(1 if bad else 0)
