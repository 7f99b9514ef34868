"""Turns the hand-written tables (src/en.py, src/zh.py) into en.jsonl / zh.jsonl and checks them.

Written only from contracts sections 1-3 and the conventions in README.md.
    python tools/build.py            build and check
    python tools/build.py --print    also print every episode with its scene objects
"""
import collections
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(HERE, "src"))
sys.path.insert(0, os.path.join(HERE, "tools"))

import common  # noqa: E402
import scene as scenemod  # noqa: E402

PREFIX = "h43"
SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
OBJ_SLOTS = ["Obj_location", "Obj_color", "Obj_size", "Obj_name"]
DES_SLOTS = ["Des_name", "Des_location"]
TIE = 0.011
DIALECT = ["哪样", "没得", "好多个", "哪点", "要得", "得行", "等哈", "一哈", "拿起走", "头去",
           "盒子头", "桶头", "托盘头", "篮子头", "碗头", "些在", "莫放", "搞快"]
KNOWN_TAGS = {
    "plain", "echo-replace", "correction", "fragment:des", "fragment:obj", "choice",
    "location:row", "location:ordinal", "location:middle", "location:superlative",
    "location:comparative", "size", "quantity", "quantity:all", "quantity:both", "exclusion",
    "conjunction", "negation", "question:count", "question:what", "question:where", "inside",
    "polite", "en-values", "counting", "repetition", "thingy", "left-right", "dialect"}

COLOR_EQ = {"红": "红色", "黑": "黑色", "白": "白色", "蓝": "蓝色", "绿": "绿色", "黄": "黄色",
            "银": "银色", "金": "金色", "橙": "橙色", "灰": "灰色", "粉": "粉色", "紫": "紫色"}


def canon_color(c):
    return COLOR_EQ.get(c, c)


SCENES = {k: scenemod.load(scenemod.scene_path(v)) for k, v in common.SCENES.items()}


def size_class(sc, o):
    same = [p.size for p in sc.values() if p.name == o.name and not p.container]
    lo, hi = min(same), max(same)
    if hi - lo < 1e-9:
        return None
    return "big" if o.size > (lo + hi) / 2 else "small"


def match(sc, o, f):
    if o.container:
        return False
    if "name" in f and o.name != f["name"]:
        return False
    if "color" in f and canon_color(o.color) != canon_color(f["color"]):
        return False
    if "size" in f:
        cl = size_class(sc, o)
        if cl is None:
            raise ValueError(f"size word on one-size name {o.name}")
        if cl != f["size"]:
            return False
    return True


def loose(sc, f):
    return [o for o in sc.values() if not o.container and not o.inside and match(sc, o, f)]


def containers(sc, f):
    out = []
    for o in sc.values():
        if not o.container:
            continue
        if "name" in f and o.name != f["name"]:
            continue
        if "color" in f and canon_color(o.color) != canon_color(f["color"]):
            continue
        out.append(o)
    return out


def extreme(cands, key, what):
    if not cands:
        raise ValueError(f"{what}: no candidates")
    s = sorted(cands, key=key)
    if len(s) > 1 and abs(key(s[1]) - key(s[0])) < TIE:
        raise ValueError(f"{what}: tie {s[0]} {s[1]}")
    return s[0]


def pick(cands, how, what, n=None):
    if how == "left":
        return extreme(cands, lambda o: -o.y, what)
    if how == "right":
        return extreme(cands, lambda o: o.y, what)
    if how == "front":
        return extreme(cands, lambda o: o.x, what)
    if how == "back":
        return extreme(cands, lambda o: -o.x, what)
    if how == "near":
        return extreme(cands, lambda o: o.dist, what)
    if how == "far":
        return extreme(cands, lambda o: -o.dist, what)
    if how == "biggest":
        return extreme(cands, lambda o: -o.size, what)
    if how == "mid":
        if len(cands) % 2 == 0:
            raise ValueError(f"{what}: even middle ({len(cands)})")
        s = sorted(cands, key=lambda o: -o.y)
        for a, b in zip(s, s[1:]):
            if abs(a.y - b.y) < TIE:
                raise ValueError(f"{what}: tie in middle {a} {b}")
        return s[len(s) // 2]
    if how in ("ordL", "ordR"):
        s = sorted(cands, key=(lambda o: -o.y) if how == "ordL" else (lambda o: o.y))
        for a, b in zip(s, s[1:]):
            if abs(a.y - b.y) < TIE:
                raise ValueError(f"{what}: tie in ordinal {a} {b}")
        return s[n - 1]
    raise ValueError(f"unknown how {how}")


def check_chk(sc, ep, errs, what):
    exp = ep["expect"]
    chk = ep["chk"]
    if chk:
        kind = chk[0]
        if kind == "sel":
            got = sorted(o.id for o in loose(sc, chk[1]))
            if got != sorted(exp["from"]):
                errs.append(f"{what}: sel {got} != from {exp['from']}")
        elif kind == "cnt":
            got = len(loose(sc, chk[1]))
            if got != exp["count"]:
                errs.append(f"{what}: cnt {got} != {exp['count']}")
        elif kind == "cntin":
            got = len([o for o in sc.values() if o.inside == chk[1] and match(sc, o, chk[2])])
            if got != exp["count"]:
                errs.append(f"{what}: cntin {got} != {exp['count']}")
        elif kind == "all":
            got = sorted(o.id for o in sc.values() if match(sc, o, chk[1]))
            if got != sorted(exp["objects"]):
                errs.append(f"{what}: all {got} != {exp['objects']}")
        elif kind == "in":
            got = sorted(o.id for o in sc.values() if o.inside == chk[1])
            if got != sorted(exp["objects"]):
                errs.append(f"{what}: in {got} != {exp['objects']}")
        else:
            n = chk[1] if kind in ("ordL", "ordR") else None
            f = chk[2] if n is not None else chk[1]
            try:
                got = pick(loose(sc, f), kind, what, n).id
            except ValueError as e:
                errs.append(str(e))
                got = None
            ids = exp.get("from") or exp.get("objects")
            if got is not None and ids != [got]:
                errs.append(f"{what}: {kind} -> {got} != {ids}")
    if ep["tchk"]:
        how, f = ep["tchk"]
        try:
            got = pick(containers(sc, f), how, what).id
        except ValueError as e:
            errs.append(str(e))
            got = None
        if got is not None and exp.get("to") != got:
            errs.append(f"{what}: tchk {how} -> {got} != to {exp.get('to')}")


def answers_of(ep):
    a = {}
    question = ep["expect"]["act"] == "inform"
    if ep["o"]:
        for s in OBJ_SLOTS:
            a[s] = ep["o"]
        if question:
            a["location"] = ep["o"]
    if ep["des"]:
        for s in DES_SLOTS:
            a[s] = ep["des"]
    if ep["q"]:
        a["Obj_qty"] = ep["q"]
    a.update(ep["extra"])
    return a


def build(lang, table, errs):
    out = []
    per = collections.Counter()
    says = set()
    for ep in table:
        ds = ep["dataset"]
        per[ds] += 1
        eid = f"{PREFIX}-{lang}-{ds}-{per[ds]:03d}"
        sc = SCENES[ep["scene"]]
        what = f"{eid} [{ep['say']}]"
        exp = ep["expect"]
        tags = ep["kind"].split()
        text = ep["say"] + " ".join(v for v in (ep["o"], ep["des"], ep["q"]) if v)
        if lang == "zh" and any(w in text for w in DIALECT):
            tags.append("dialect")
        if any(t in ("correction",) for t in tags) is False and "left-right" in tags:
            errs.append(f"{what}: left-right without correction")
        for t in tags:
            if t not in KNOWN_TAGS:
                errs.append(f"{what}: unknown tag {t}")
        if ep["say"] in says:
            errs.append(f"{what}: duplicate say")
        says.add(ep["say"])
        if exp["act"] == "sort":
            for i in exp["from"]:
                o = sc.get(i)
                if o is None or o.container or o.inside:
                    errs.append(f"{what}: from {i} is not a loose object")
            t = sc.get(exp["to"])
            if t is None or not t.container:
                errs.append(f"{what}: to {exp['to']} is not a container")
            if not (1 <= exp["count"] <= len(exp["from"])):
                errs.append(f"{what}: bad count")
            if len(set(exp["from"])) != len(exp["from"]):
                errs.append(f"{what}: repeated from id")
        elif "objects" in exp:
            for i in exp["objects"]:
                o = sc.get(i)
                if o is None or o.container:
                    errs.append(f"{what}: object {i} is a container or absent")
        answers = answers_of(ep)
        for s in answers:
            if s not in SLOTS:
                errs.append(f"{what}: bad slot {s}")
        if ds in (3, 4) and not answers:
            errs.append(f"{what}: d{ds} without answers")
        if ds in (2, 4) and exp["act"] == "sort" and not answers:
            errs.append(f"{what}: mismatch episode without answers")
        check_chk(sc, ep, errs, what)
        rec = {"id": eid, "lang": lang, "dataset": ds,
               "scene": f"scenes/{common.SCENES[ep['scene']]}.xml",
               "say": ep["say"], "answers": answers, "expect": exp,
               "kind": " ".join(dict.fromkeys(tags))}
        out.append(rec)
    return out


def stats(lang, recs):
    by = collections.Counter((r["dataset"]) for r in recs)
    print(f"{lang}: total {len(recs)}  " + "  ".join(f"d{d}={by[d]}" for d in (1, 2, 3, 4)))
    sc = collections.Counter((r["scene"], r["dataset"]) for r in recs)
    for s in sorted({r["scene"] for r in recs}):
        print(f"   {s}: " + "/".join(str(sc[(s, d)]) for d in (1, 2, 3, 4)))
    acts = collections.Counter(
        "sort" if r["expect"]["act"] == "sort" else
        ("count" if "count" in r["expect"] else "objects") for r in recs)
    print("   acts", dict(acts))
    tags = collections.Counter(t for r in recs for t in r["kind"].split())
    print("   tags", dict(sorted(tags.items())))
    nchk = sum(1 for r in recs if r.get("_chk"))
    return nchk


def main():
    import en
    import zh
    errs = []
    res = {}
    for lang, mod in (("en", en), ("zh", zh)):
        recs = build(lang, mod.EPISODES, errs)
        res[lang] = recs
        n = len(recs)
        if not 150 <= n <= 170:
            errs.append(f"{lang}: {n} episodes, not 150-170")
    for e in errs:
        print("ERROR", e)
    if errs:
        sys.exit(1)
    for lang, recs in res.items():
        with open(os.path.join(HERE, f"{lang}.jsonl"), "w", encoding="utf-8") as f:
            for r in recs:
                f.write(json.dumps(r, ensure_ascii=False) + "\n")
        stats(lang, recs)
    for lang, mod in (("en", en), ("zh", zh)):
        n = sum(1 for ep in mod.EPISODES if ep["chk"])
        t = sum(1 for ep in mod.EPISODES if ep["tchk"])
        print(f"{lang}: {n} episodes with a re-derived object expression, {t} with a re-derived "
              f"destination")
    if "--print" in sys.argv:
        for lang, recs in res.items():
            for r in recs:
                print(r["id"], r["kind"], "|", r["say"], "|", json.dumps(r["answers"],
                      ensure_ascii=False), "|", r["expect"])


if __name__ == "__main__":
    main()
