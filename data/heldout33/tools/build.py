"""Turn the hand-written tables into en.jsonl / zh.jsonl and check them (throwaway helper,
written from contracts §1-§3 and the conventions in README.md only)."""
import collections, json, math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)
import scene as scn  # noqa: E402

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}
OBJ = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES = ("Des_name", "Des_location")
TIE = 0.011
PREFIX = "h33"


def match(o, f, rows):
    for k, v in f.items():
        if k == "name" and o.name != v: return False
        if k == "color" and o.color != v: return False
        if k == "size" and o.sizecls != v: return False
        if k == "row" and rows.get(round(o.x, 3)) != v: return False
    return True


def derive(sc, spec):
    kind, mode, n, f = spec
    if kind == "obj":
        pool = scn.loose(sc)
        xs = sorted({round(o.x, 3) for o in pool})
        rows = {x: i + 1 for i, x in enumerate(xs)}
    else:
        pool = [o for o in sc.values() if o.container]
        rows = {}
    c = [o for o in pool if match(o, f, rows)]
    if not c:
        raise ValueError("no candidates for %r" % (spec,))
    if mode == "middle":
        if len(c) % 2 == 0:
            raise ValueError("even middle %r" % (spec,))
        c.sort(key=lambda o: -o.y); m = len(c) // 2
        for j in (m - 1, m + 1):
            if 0 <= j < len(c) and abs(c[j].y - c[m].y) < TIE:
                raise ValueError("middle tie %r" % (spec,))
        return c[m].id
    key = {"left": lambda o: -o.y, "right": lambda o: o.y, "near": lambda o: o.dist,
           "far": lambda o: -o.dist, "front": lambda o: o.x, "back": lambda o: -o.x,
           "smallest": lambda o: o.size, "biggest": lambda o: -o.size}[mode]
    c.sort(key=key)
    if n > len(c):
        raise ValueError("ordinal beyond group %r" % (spec,))
    i = n - 1
    for j in (i - 1, i + 1):
        if 0 <= j < len(c) and abs(key(c[j]) - key(c[i])) < TIE:
            raise ValueError("tie (%d vs %d) %r" % (c[i].id, c[j].id, spec))
    return c[i].id


def build(lang, rows):
    errs = []
    out = []
    seq = collections.Counter()
    says = set()
    nchk = 0
    for r in rows:
        ds = r["dataset"]; seq[ds] += 1
        eid = "%s-%s-%d-%03d" % (PREFIX, lang, ds, seq[ds])
        sc = scn.load(r["scene"])
        a, ex = r["answers"], r["expect"]
        def err(m): errs.append("%s %s: %s" % (eid, r["say"], m))
        if r["say"] in says: err("duplicate say")
        says.add(r["say"])
        if r["say"] != r["say"].strip(): err("say has outer spaces")
        if lang == "en" and r["say"] != r["say"].lower(): err("not lower case")
        for k in a:
            if k not in SLOTS: err("bad slot %s" % k)
        if any(k in a for k in OBJ) and not all(k in a for k in OBJ): err("object answer not under all 4 slots")
        if any(k in a for k in DES) and not all(k in a for k in DES): err("destination answer not under both")
        if ds in (3, 4) and not a: err("d3/d4 without answers")
        if ex["act"] == "sort":
            frm = ex["from"]
            if len(set(frm)) != len(frm): err("duplicate from")
            for i in frm:
                if i not in sc: err("from %d unknown" % i); continue
                o = sc[i]
                if o.container or o.inside is not None: err("from %d not loose" % i)
            if ex["to"] not in sc or not sc[ex["to"]].container: err("to %s not a container" % ex["to"])
            if not 1 <= ex["count"] <= len(frm): err("count out of range")
        elif ex["act"] == "inform":
            if "objects" in ex:
                for i in ex["objects"]:
                    if i not in sc or sc[i].container: err("inform lists %s (container/unknown)" % i)
            elif not isinstance(ex.get("count"), int):
                err("bad inform")
        else:
            err("bad act")
        for spec in r["chk"] or []:
            nchk += 1
            try:
                if spec[0] == "set":
                    xs = sorted({round(o.x, 3) for o in scn.loose(sc)})
                    rw = {x: i + 1 for i, x in enumerate(xs)}
                    got = sorted(o.id for o in scn.loose(sc) if match(o, spec[1], rw))
                    if got != sorted(ex["from"]): err("set %r gives %s" % (spec, got))
                elif spec[0] == "all":
                    got = sorted(o.id for o in sc.values() if not o.container and match(o, spec[1], {}))
                    if got != sorted(ex["objects"]): err("all %r gives %s" % (spec, got))
                elif spec[0] == "obj":
                    got = derive(sc, spec)
                    if ex["act"] != "sort" or ex["from"] != [got]:
                        err("derived obj %s vs %s" % (got, ex.get("from")))
                elif spec[0] == "des":
                    got = derive(sc, spec)
                    if ex.get("to") != got: err("derived des %s vs %s" % (got, ex.get("to")))
            except ValueError as e:
                err(str(e))
        ep = {"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % r["scene"], "say": r["say"],
              "answers": a, "expect": ex, "kind": r["kind"]}
        out.append(ep)
    return out, errs, nchk


def report(lang, eps):
    c = collections.Counter(e["dataset"] for e in eps)
    print("%s: %d episodes, d1..d4 = %s" % (lang, len(eps), [c[i] for i in (1, 2, 3, 4)]))
    per = collections.defaultdict(collections.Counter)
    for e in eps:
        per[e["scene"]][e["dataset"]] += 1
    for s in sorted(per):
        print("   %-28s %s" % (s, "/".join(str(per[s][i]) for i in (1, 2, 3, 4))))
    acts = collections.Counter("sort" if e["expect"]["act"] == "sort" else
                               ("count" if "count" in e["expect"] else "objects") for e in eps)
    print("   acts:", dict(acts))
    k = collections.Counter(t for e in eps for t in e["kind"].split())
    print("   kinds:", " ".join("%s=%d" % kv for kv in sorted(k.items())))


def main():
    import en, zh
    bad = 0
    for lang, mod in (("en", en), ("zh", zh)):
        eps, errs, nchk = build(lang, mod.ROWS)
        for e in errs:
            print("ERROR", e)
        bad += len(errs)
        if not 150 <= len(eps) <= 170:
            print("ERROR %s count %d outside 150-170" % (lang, len(eps))); bad += 1
        report(lang, eps)
        print("   derived/set checks:", nchk)
        if "--write" in sys.argv and not errs:
            with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
                for e in eps:
                    f.write(json.dumps(e, ensure_ascii=False) + "\n")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
