"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them (written from contracts §1–§3
and the README conventions only)."""
import importlib, json, math, os, re, sys
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)
import scene as SC

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}
TAGS = {"plain", "echo-replace", "correction", "fragment:des", "fragment:obj", "choice", "location:row",
        "location:ordinal", "location:middle", "location:superlative", "size", "quantity", "quantity:all",
        "quantity:both", "quantity:all-but", "exclusion", "conjunction", "question:count", "question:what",
        "question:where", "inside", "en-values", "dialect", "digits"}
DIALECT = re.compile("克|头。|头？|头，|一哈|哪点|哪样|没得|莫|左手边|右手边|前头|后头|喃|得了|嘛")
TIE = 0.011


class Bad(Exception):
    pass


def pick(objs, target, name, filt, how):
    """Re-derive an id from a small expression; refuse ties and even middles."""
    if target == "to":
        cand = [d for d in objs.values() if d["container"] and d["name"] == name]
    else:
        cand = [d for d in objs.values() if not d["container"] and not d["in"] and (name is None or d["name"] == name)]
    for k, v in filt.items():
        if k == "x":
            cand = [d for d in cand if abs(d["x"] - v) < 0.02]
        elif k == "cls":
            cand = [d for d in cand if d["cls"] == v]
        else:
            cand = [d for d in cand if d[k] == v]
    if not cand:
        raise Bad(f"no candidate for {name} {filt}")
    if how == "nomid":
        if len(cand) % 2:
            raise Bad(f"'nomid' but odd group {[d['id'] for d in cand]}")
        return None
    keys = {"left": lambda d: -d["y"], "right": lambda d: d["y"], "front": lambda d: d["x"],
            "back": lambda d: -d["x"], "near": SC.dist, "far": lambda d: -SC.dist(d)}
    if how == "mid":
        if len(cand) % 2 == 0:
            raise Bad(f"even middle {[d['id'] for d in cand]}")
        s = sorted(cand, key=lambda d: d["y"])
        i = len(s) // 2
        if abs(s[i]["y"] - s[i - 1]["y"]) < TIE or abs(s[i + 1]["y"] - s[i]["y"]) < TIE:
            raise Bad("middle tie")
        return s[i]["id"]
    if isinstance(how, tuple):
        side, k = how
        s = sorted(cand, key=keys["left" if side == "l" else "right"])
        if k > len(s):
            raise Bad("ordinal beyond group")
        f = keys["left" if side == "l" else "right"]
        for j in (k - 2, k):
            if 0 <= j < len(s) and abs(f(s[j]) - f(s[k - 1])) < TIE:
                raise Bad(f"ordinal tie {s[j]['id']} / {s[k - 1]['id']}")
        return s[k - 1]["id"]
    s = sorted(cand, key=keys[how])
    if len(s) > 1 and abs(keys[how](s[0]) - keys[how](s[1])) < TIE:
        raise Bad(f"tie {how}: {s[0]['id']} / {s[1]['id']}")
    return s[0]["id"]


def build(lang):
    for m in ("common", lang):
        sys.modules.pop(m, None)
    common = importlib.import_module("common")
    common.EPISODES.clear()
    importlib.import_module(lang)
    eps = common.EPISODES
    scenes = {}
    out, errors, seen, nchk = [], [], set(), 0
    per = {}
    for e in eps:
        sc = e["scene"]
        objs = scenes.setdefault(sc, SC.load(sc))
        ds = e["dataset"]
        per[ds] = per.get(ds, 0) + 1
        eid = f"h38-{lang}-{ds}-{per[ds]:03d}"
        x, ans = e["expect"], e["answers"]
        tags = e["kind"].split()
        if lang == "zh" and (DIALECT.search(e["say"]) or any(DIALECT.search(v) for v in ans.values())):
            tags.append("dialect")
        if re.search(r"\d", e["say"] + " ".join(ans.values())):
            tags.append("digits")
        try:
            for t in tags:
                if t not in TAGS:
                    raise Bad(f"unknown tag {t}")
            if e["say"] in seen:
                raise Bad("duplicate say")
            seen.add(e["say"])
            for s in ans:
                if s not in SLOTS:
                    raise Bad(f"slot {s}")
            if ds in (3, 4) and not ans:
                raise Bad("d3/d4 without answers")
            if x["act"] == "sort":
                for i in x["from"]:
                    if i not in objs or objs[i]["container"] or objs[i]["in"]:
                        raise Bad(f"from {i} not loose")
                if x["to"] not in objs or not objs[x["to"]]["container"]:
                    raise Bad(f"to {x['to']} not a container")
                if not 1 <= x["count"] <= len(x["from"]) or len(set(x["from"])) != len(x["from"]):
                    raise Bad("count/from")
            elif "objects" in x:
                for i in x["objects"]:
                    if i not in objs or objs[i]["container"]:
                        raise Bad(f"answer lists {i}")
            for (target, name, filt, how) in e["chk"]:
                got = pick(objs, target, name, filt, how)
                nchk += 1
                if got is None:
                    continue
                if target == "to" and got != x["to"]:
                    raise Bad(f"to: derived {got}")
                if target == "from" and x["from"] != [got]:
                    raise Bad(f"from: derived {got}")
                if target == "in" and got not in x["from"]:
                    raise Bad(f"in: derived {got}")
        except Bad as b:
            errors.append(f"{eid} {e['say']}: {b}")
        rec = {"id": eid, "lang": lang, "dataset": ds, "scene": f"scenes/{sc}.xml", "say": e["say"],
               "answers": ans, "expect": x, "kind": " ".join(tags)}
        out.append(rec)
    n = len(out)
    if not 150 <= n <= 170:
        errors.append(f"{lang}: {n} episodes")
    out.sort(key=lambda r: r["id"])
    return out, errors, nchk


def main():
    bad = False
    for lang in ("en", "zh"):
        out, errors, nchk = build(lang)
        for er in errors:
            print("ERROR", er)
        bad |= bool(errors)
        with open(os.path.join(ROOT, f"{lang}.jsonl"), "w", encoding="utf-8") as f:
            for r in out:
                f.write(json.dumps(r, ensure_ascii=False) + "\n")
        from collections import Counter
        c = Counter((r["dataset"]) for r in out)
        cs = Counter((r["scene"], r["dataset"]) for r in out)
        tags = Counter(t for r in out for t in r["kind"].split())
        acts = Counter("sort" if r["expect"]["act"] == "sort" else
                       ("count" if "count" in r["expect"] else "objects") for r in out)
        print(lang, len(out), dict(sorted(c.items())), "re-derived:", nchk, dict(acts))
        for sc in sorted({r["scene"] for r in out}):
            print("   ", sc, [cs.get((sc, d), 0) for d in (1, 2, 3, 4)])
        print("   tags:", dict(sorted(tags.items())))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
