#!/usr/bin/env python3
"""Turn the hand-written tables (src/en.py, src/zh.py) into en.jsonl / zh.jsonl and check them.

Throwaway helper written only from contracts §1–§3 and the conventions in README.md.

Checks: ids (h24-<lang>-<dataset>-NNN, table order per dataset), counts per language (150–170),
every `from` id a loose object (not a container, not inside one), every `to` a container,
1 ≤ count ≤ |from|, no container among what/where answers, only slot names of contracts §2,
non-empty answers in every d2 sort episode and every d3/d4 episode, no duplicate `say`, kind
tags from a fixed list, and the `chk` expressions re-derived from the coordinates (ordinals,
middle, left/right/nearest, big/small, rows): ties (< 11 mm) and even middles are refused.

    python tools/build.py          # writes en.jsonl, zh.jsonl
"""
import json
import sys
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(HERE / "src"), str(HERE / "tools")]

import common  # noqa: E402
import scene as sc  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
KINDS = {
    "plain", "nonnative", "terse", "polite", "casual", "codeswitch", "echo-replace",
    "correction", "fragment:des", "fragment:obj", "choice", "location:row", "location:ordinal",
    "location:middle", "location:superlative", "location:comparative", "size", "quantity",
    "quantity:all", "quantity:both", "exclusion", "conjunction", "question:count",
    "question:what", "question:where", "inside", "not-container", "en-values",
}
TIE = 0.011
MAPS = {k: sc.load(HERE / v) for k, v in common.SCENES.items()}
errors = []


def err(eid, msg):
    errors.append(f"{eid}: {msg}")


def group(scene, name, attrs):
    g = [o for o in sc.loose(scene) if name is None or o.name == name]
    if "color" in attrs:
        g = [o for o in g if o.color == attrs["color"]]
    if "size" in attrs:
        sizes = [o.size for o in sc.loose(scene) if o.name == name]
        lo, hi = min(sizes), max(sizes)
        assert hi - lo > 0.02, f"{name} has one size"
        mid = (lo + hi) / 2
        g = [o for o in g if (o.size > mid) == (attrs["size"] == "big")]
    return g


def pick(order, key, k, eid, what):
    """k-th (1-based) of an ordered list; refuse a tie with either neighbour."""
    if len(order) < k:
        err(eid, f"{what}: only {len(order)} candidates")
        return None
    for j in (k - 2, k):
        if 0 <= j < len(order) and j != k - 1 and abs(key(order[j]) - key(order[k - 1])) < TIE:
            err(eid, f"{what}: tie between {order[j]} and {order[k - 1]}")
    return order[k - 1].id


def derive(scene, expr, eid):
    op = expr[0]
    if op in ("L", "R"):
        _, k, name, attrs, _ = expr
        g = group(scene, name, attrs)
        order = sorted(g, key=lambda o: -o.y if op == "L" else o.y)
        return pick(order, lambda o: o.y, k, eid, str(expr))
    if op in ("rowL", "rowR", "rowmid"):
        _, row, _, _, _ = expr
        xs = sorted({round(o.x, 3) for o in sc.loose(scene)})
        members = [o for o in sc.loose(scene) if round(o.x, 3) == xs[row - 1]]
        order = sorted(members, key=lambda o: -o.y)
        if op == "rowmid":
            if len(order) % 2 == 0:
                err(eid, f"{expr}: even row")
                return None
            return pick(order, lambda o: o.y, len(order) // 2 + 1, eid, str(expr))
        if op == "rowR":
            order = order[::-1]
        return pick(order, lambda o: o.y, 1, eid, str(expr))
    _, name, attrs, _ = expr
    g = group(scene, name, attrs)
    if op == "even":
        if len(g) % 2:
            err(eid, f"{expr}: group {g} is odd, has a middle")
        return None
    if op == "mid":
        if len(g) % 2 == 0:
            err(eid, f"{expr}: even group {g}")
            return None
        order = sorted(g, key=lambda o: -o.y)
        return pick(order, lambda o: o.y, len(g) // 2 + 1, eid, str(expr))
    keys = {"left": lambda o: -o.y, "right": lambda o: o.y, "front": lambda o: o.x,
            "back": lambda o: -o.x, "near": lambda o: o.dist, "far": lambda o: -o.dist,
            "big": lambda o: -o.size, "small": lambda o: o.size}
    order = sorted(g, key=keys[op])
    return pick(order, keys[op], 1, eid, str(expr))


def build(lang, table):
    out, seen, per = [], set(), Counter()
    for row in table:
        ds, skey, say, answers, expect, kind = row[:6]
        chk = row[6] if len(row) > 6 else []
        per[ds] += 1
        eid = f"h24-{lang}-{ds}-{per[ds]:03d}"
        scene = MAPS[skey]
        if say in seen:
            err(eid, f"duplicate say {say!r}")
        seen.add(say)
        for s, v in answers.items():
            if s not in SLOTS:
                err(eid, f"unknown slot {s}")
            if not isinstance(v, str) or not v.strip():
                err(eid, f"empty answer under {s}")
        if ds in (3, 4) and not answers:
            err(eid, "d3/d4 episode without answers")
        if ds == 2 and expect["act"] == "sort" and not answers:
            err(eid, "d2 sort episode without answers")
        tags = kind.split()
        for t in tags:
            if t not in KINDS:
                err(eid, f"unknown kind {t}")
        if lang == "zh" and skey in "FSC" and "en-values" not in tags:
            err(eid, "Chinese episode on an English-valued map without en-values")
        loose = {o.id for o in sc.loose(scene)}
        if expect["act"] == "sort":
            frm, to, n = expect["from"], expect["to"], expect["count"]
            for i in frm:
                if i not in loose:
                    err(eid, f"from id {i} is not a loose object")
            if to not in scene or not scene[to].container:
                err(eid, f"to id {to} is not a container")
            if not 1 <= n <= len(frm) or len(set(frm)) != len(frm):
                err(eid, f"count {n} vs from {frm}")
            targets = set(frm)
        elif "objects" in expect:
            for i in expect["objects"]:
                if i not in scene or scene[i].container:
                    err(eid, f"object {i} missing or a container")
            targets = set(expect["objects"])
        else:
            targets = None
        for expr in chk:
            got = derive(scene, expr, eid)
            want = expr[-1]
            if want is not None and got != want:
                err(eid, f"{expr}: derived {got}")
            if want is not None and expr is chk[-1] and targets is not None:
                if want not in targets:
                    err(eid, f"{expr}: {want} not in expected {sorted(targets)}")
                if len(targets) == 1 and targets != {want} and "conjunction" not in tags:
                    err(eid, f"{expr}: expected {sorted(targets)} is not {want}")
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": common.SCENES[skey],
               "say": say, "answers": answers, "expect": expect, "kind": kind}
        out.append(rec)
    total = len(out)
    if not 150 <= total <= 170:
        err(lang, f"{total} episodes, want 150–170")
    return out, per


def main():
    import en
    import zh
    stats = {}
    for lang, mod in (("en", en), ("zh", zh)):
        recs, per = build(lang, mod.EPISODES)
        stats[lang] = (recs, per)
    if errors:
        print("\n".join(errors))
        sys.exit(1)
    for lang, (recs, per) in stats.items():
        with open(HERE / f"{lang}.jsonl", "w", encoding="utf-8") as f:
            for r in recs:
                f.write(json.dumps(r, ensure_ascii=False) + "\n")
        scenes = Counter((r["scene"].split("/")[-1][:-4], r["dataset"]) for r in recs)
        acts = Counter("sort" if r["expect"]["act"] == "sort" else
                       ("count" if "count" in r["expect"] else "objects") for r in recs)
        tags = Counter(t for r in recs for t in r["kind"].split())
        print(f"{lang}: {len(recs)} episodes, per dataset {dict(sorted(per.items()))}, {dict(acts)}")
        for s in sorted({k[0] for k in scenes}):
            print(f"   {s}: " + "/".join(str(scenes[(s, d)]) for d in (1, 2, 3, 4)))
        print("   kinds:", dict(sorted(tags.items())))


if __name__ == "__main__":
    main()
