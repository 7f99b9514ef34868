"""Turns src/en.py and src/zh.py into en.jsonl and zh.jsonl (throwaway helper, blind set 28).

Checks: ids and counts, scene files exist, every `from` id is a loose object, every `to` a
container, 1 <= count <= |from|, no container in what/where answers, d3/d4 have answers, only
the slot names of contracts section 2, no duplicate `say`, and for the episodes with `chk`/`cto`
re-derives the object / destination id from a small expression (refusing ties < 11 mm and an even
middle).
"""
import collections
import importlib
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)
from scene import load  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
TIE = 0.011


class Tie(Exception):
    pass


def ctx(objs):
    def size_class(o):
        same = [q["size"] for q in objs.values() if q["name"] == o["name"]]
        lo, hi = min(same), max(same)
        if hi - lo < 1e-9:
            return None
        return "big" if o["size"] > (lo + hi) / 2 else "small"

    def L(name=None, color=None, size=None):
        return [o for o in objs.values() if not o["container"] and not o["inside"]
                and (name is None or o["name"] == name) and (color is None or o["color"] == color)
                and (size is None or size_class(o) == size)]

    def C(name=None, color=None):
        return [o for o in objs.values() if o["container"]
                and (name is None or o["name"] == name) and (color is None or o["color"] == color)]

    def pick(g, key, k=1):
        s = sorted(g, key=key)
        if len(s) < k:
            raise Tie(f"only {len(s)} candidates")
        v = key(s[k - 1])
        for j in (k - 2, k):
            if 0 <= j < len(s) and abs(key(s[j]) - v) < TIE:
                raise Tie(f"tie {s[k - 1]['id']} / {s[j]['id']}")
        return s[k - 1]["id"]

    def left(g, k=1):
        return pick(g, lambda o: -o["y"], k)

    def right(g, k=1):
        return pick(g, lambda o: o["y"], k)

    def front(g, k=1):
        return pick(g, lambda o: o["x"], k)

    def back(g, k=1):
        return pick(g, lambda o: -o["x"], k)

    def near(g, k=1):
        return pick(g, lambda o: math.hypot(o["x"], o["y"]), k)

    def far(g, k=1):
        return pick(g, lambda o: -math.hypot(o["x"], o["y"]), k)

    def mid(g):
        if len(g) % 2 == 0:
            raise Tie(f"even group of {len(g)}: no middle")
        return pick(g, lambda o: -o["y"], len(g) // 2 + 1)

    return dict(L=L, C=C, left=left, right=right, front=front, back=back, near=near, far=far,
                mid=mid)


def build(lang):
    common = importlib.import_module("common")
    common.EPISODES.clear()
    if lang in sys.modules:
        del sys.modules[lang]
    importlib.import_module(lang)
    eps = list(common.EPISODES)
    scenes = {}
    errors = []
    out = []
    num = collections.Counter()
    says = set()
    checked = 0
    for ep in eps:
        ds = ep["dataset"]
        num[ds] += 1
        eid = f"h28-{lang}-{ds}-{num[ds]:03d}"
        sc = ep["scene"]
        if sc not in scenes:
            scenes[sc] = load(os.path.join(ROOT, "scenes", sc + ".xml"))
        objs = scenes[sc]
        ex = ep["expect"]

        def err(msg):
            errors.append(f"{eid} ({ep['say'][:40]}): {msg}")

        if ep["say"] in says:
            err("duplicate say")
        says.add(ep["say"])
        for s in ep["answers"]:
            if s not in SLOTS:
                err(f"bad slot {s}")
        if ds in (3, 4) and not ep["answers"]:
            err("d3/d4 without answers")
        if ds not in (1, 2, 3, 4):
            err("bad dataset")
        if ex["act"] == "sort":
            for i in ex["from"]:
                if i not in objs or objs[i]["container"] or objs[i]["inside"]:
                    err(f"from {i} not a loose object")
            if len(set(ex["from"])) != len(ex["from"]):
                err("duplicate from")
            if ex["to"] not in objs or not objs[ex["to"]]["container"]:
                err(f"to {ex['to']} not a container")
            if not 1 <= ex["count"] <= len(ex["from"]):
                err("count out of range")
        elif ex["act"] == "inform":
            if "objects" in ex:
                for i in ex["objects"]:
                    if i not in objs or objs[i]["container"]:
                        err(f"answer object {i} missing or a container")
            elif "count" not in ex:
                err("inform without count/objects")
        else:
            err("bad act")
        c = ctx(objs)
        if ep["chk"]:
            checked += 1
            try:
                got = eval(ep["chk"], {}, c)
            except Tie as t:
                err(f"chk refused: {t}")
                got = None
            ids = ex.get("from") or ex.get("objects")
            if got is not None and ids != [got]:
                err(f"chk {ep['chk']} = {got}, expect {ids}")
        if ep["cto"]:
            checked += 1
            try:
                got = eval(ep["cto"], {}, c)
            except Tie as t:
                err(f"cto refused: {t}")
                got = None
            if got is not None and ex.get("to") != got:
                err(f"cto {ep['cto']} = {got}, expect {ex.get('to')}")
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": f"scenes/{sc}.xml",
               "say": ep["say"], "answers": ep["answers"], "expect": ex, "kind": ep["kind"]}
        out.append(rec)
    return out, errors, checked


def summary(lang, out, checked):
    per = collections.Counter(r["dataset"] for r in out)
    print(f"{lang}: {len(out)} episodes; per dataset {dict(sorted(per.items()))}; "
          f"{checked} expressions re-derived")
    ps = collections.defaultdict(collections.Counter)
    for r in out:
        ps[r["scene"]][r["dataset"]] += 1
    for s, c in sorted(ps.items()):
        print(f"   {s}: " + "/".join(str(c[d]) for d in (1, 2, 3, 4)))
    acts = collections.Counter(
        "sort" if r["expect"]["act"] == "sort" else
        ("how-many" if "count" in r["expect"] else "what/where") for r in out)
    print("   expect acts:", dict(acts))
    tags = collections.Counter(t for r in out for t in r["kind"].split())
    print("   kinds:", dict(sorted(tags.items())))


if __name__ == "__main__":
    bad = False
    for lang in ("en", "zh"):
        if not os.path.exists(os.path.join(ROOT, "src", lang + ".py")):
            continue
        out, errors, checked = build(lang)
        for e in errors:
            print("ERROR", e)
        bad |= bool(errors)
        summary(lang, out, checked)
        if not errors and "--write" in sys.argv:
            with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
                for r in out:
                    f.write(json.dumps(r, ensure_ascii=False) + "\n")
            print("   wrote", lang + ".jsonl")
    sys.exit(1 if bad else 0)
