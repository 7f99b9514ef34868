"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them (blind set 36)."""
import collections, importlib, json, math, os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "src"))
from common import scene, loose
import tab

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
TIE = 0.011
PREFIX = "h36"


def rows_of(x):
    xs = sorted({round(o["x"], 3) for o in x})
    return {o["id"]: xs.index(round(o["x"], 3)) + 1 for o in x}


def group(objs, name, filt):
    g = loose(objs)
    rows = rows_of(g)
    if name is not None:
        g = [o for o in g if o["name"] == name]
    for k, v in filt.items():
        if k == "row":
            g = [o for o in g if rows[o["id"]] == v]
        elif k == "size":
            g = [o for o in g if o["sizeclass"] == v]
        else:
            g = [o for o in g if o[k] == v]
    return g


def derive(objs, chk):
    kind, name, filt = chk[0], chk[1], chk[2]
    g = group(objs, name, filt)
    if not g:
        raise ValueError("empty group")
    if kind in ("lr", "fb"):
        key = (lambda o: -o["y"]) if kind == "lr" else (lambda o: o["x"])
        g = sorted(g, key=key)
        k = chk[3]
        i = k - 1 if k > 0 else len(g) + k
        if not 0 <= i < len(g):
            raise ValueError("ordinal out of range")
        for j in (i - 1, i + 1):
            if 0 <= j < len(g) and abs(key(g[j]) - key(g[i])) < TIE:
                raise ValueError(f"tie between {g[i]['id']} and {g[j]['id']}")
        return g[i]["id"]
    if kind == "mid":
        if len(g) % 2 == 0:
            raise ValueError("even middle")
        g = sorted(g, key=lambda o: -o["y"])
        i = len(g) // 2
        for j in (i - 1, i + 1):
            if abs(g[j]["y"] - g[i]["y"]) < TIE:
                raise ValueError("middle tie")
        return g[i]["id"]
    if kind in ("near", "far"):
        g = sorted(g, key=lambda o: o["dist"], reverse=(kind == "far"))
        if len(g) > 1 and abs(g[0]["dist"] - g[1]["dist"]) < TIE:
            raise ValueError(f"distance tie {g[0]['id']}/{g[1]['id']}")
        return g[0]["id"]
    raise ValueError("unknown chk " + kind)


def build(lang):
    tab.ROWS.clear()
    mod = importlib.import_module(lang)
    rows = list(tab.ROWS)
    errs, out, seen = [], [], set()
    num = collections.Counter()
    for r in rows:
        objs = scene(r["scene"])
        ex, say = r["expect"], r["say"]
        d = r["dataset"]
        num[d] += 1
        eid = f"{PREFIX}-{lang}-{d}-{num[d]:03d}"
        def err(m):
            errs.append(f"{eid} {say!r}: {m}")
        if say in seen:
            err("duplicate say")
        seen.add(say)
        if d not in (1, 2, 3, 4):
            err("dataset")
        for s in r["answers"]:
            if s not in SLOTS:
                err("slot " + s)
        if d in (3, 4) and not r["answers"]:
            err("d3/d4 without answers")
        lo = {o["id"] for o in loose(objs)}
        if ex["act"] == "sort":
            if not ex["from"] or any(i not in lo for i in ex["from"]):
                err(f"from not loose: {ex['from']}")
            if len(set(ex["from"])) != len(ex["from"]):
                err("from dup")
            if ex["to"] not in objs or not objs[ex["to"]]["container"]:
                err(f"to not container: {ex['to']}")
            if not 1 <= ex["count"] <= len(ex["from"]):
                err("count")
        elif "objects" in ex:
            for i in ex["objects"]:
                if i not in objs or objs[i]["container"]:
                    err(f"what/where lists {i}")
        if r["chk"] is not None:
            try:
                got = derive(objs, r["chk"])
            except ValueError as e:
                err(f"chk refused: {e}")
            else:
                want = ex["from"] if ex["act"] == "sort" else ex.get("objects")
                if want != [got]:
                    err(f"chk gives {got}, expect {want}")
        out.append({"id": eid, "lang": lang, "dataset": d, "scene": f"scenes/{r['scene']}.xml",
                    "say": say, "answers": r["answers"], "expect": ex, "kind": r["kind"]})
    out.sort(key=lambda e: (e["dataset"], e["id"]))
    return out, errs, rows


def main():
    stats = {}
    bad = False
    for lang in ("en", "zh"):
        out, errs, rows = build(lang)
        for e in errs:
            print("ERROR", e); bad = True
        with open(os.path.join(ROOT, f"{lang}.jsonl"), "w", encoding="utf-8") as f:
            for e in out:
                f.write(json.dumps(e, ensure_ascii=False) + "\n")
        per = collections.Counter(e["dataset"] for e in out)
        sc = collections.Counter((e["scene"].split("/")[1][:-4], e["dataset"]) for e in out)
        kinds = collections.Counter(t for e in out for t in e["kind"].split())
        acts = collections.Counter("sort" if e["expect"]["act"] == "sort" else
                                   ("count" if "count" in e["expect"] else "what") for e in out)
        nchk = sum(1 for r in rows if r["chk"])
        print(lang, len(out), dict(sorted(per.items())), dict(acts), "chk:", nchk)
        for s in sorted({k[0] for k in sc}):
            print("  ", s, "/".join(str(sc[(s, d)]) for d in (1, 2, 3, 4)))
        print("  kinds:", " ".join(f"{k}={v}" for k, v in sorted(kinds.items())))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
