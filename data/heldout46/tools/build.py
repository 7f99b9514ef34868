"""Builds en.jsonl / zh.jsonl of blind set 46 from the hand-typed tables in src/ and checks them.
Row: `d S | say | expect | answers | kind | check` (check optional).
S: P photo_desk, D darkroom_bench, T studio_shelf, Z zh_zhaoxiangguan, C zh_chongyindian.
expect: `s N ids TO` (sort), `c N` (how many), `o ids` (what/where).
answers: `k=v; k=v`, k in q (Obj_qty), O (all four object slots), D (Des_name + Des_location),
loc (location), or a full slot name. check: python expressions over `s` (tools/scene.S),
`from=` / `to=` / `count=` / `objs=`, separated by `&&`."""
import json, os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE); sys.path.insert(0, os.path.join(HERE, "..", "src"))
import scene
ROOT = os.path.join(HERE, "..")
SC = {"P": "photo_desk", "D": "darkroom_bench", "T": "studio_shelf", "Z": "zh_zhaoxiangguan", "C": "zh_chongyindian"}
SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size", "Des_name", "Des_location"}
OBJ = ["Obj_location", "Obj_color", "Obj_size", "Obj_name"]
TAGS = {"plain", "typo", "abbrev", "run-on", "ime-slip", "regional", "size", "choice", "name-less", "echo-replace", "correction",
        "location:row", "location:ordinal", "location:middle", "location:superlative", "location:side",
        "quantity", "quantity:all", "quantity:both", "conjunction", "question:count", "question:what", "question:where",
        "inside", "en-values", "colour", "destination", "fragment"}

def ids(t): return [int(v) for v in t.split(",")] if t else []

def build(lang, table):
    out, errs, n = [], [], {1: 0, 2: 0, 3: 0, 4: 0}
    says, checks = set(), 0
    for ln, raw in enumerate(table.strip("\n").split("\n"), 1):
        raw = raw.strip()
        if not raw or raw.startswith("#"): continue
        f = [x.strip() for x in raw.split("|")]
        while len(f) < 6: f.append("")
        head, say, exp, ans, kind, chk = f[:6]
        d, S = int(head.split()[0]), head.split()[1]
        sname = SC[S]; s = scene.S(sname)
        e = exp.split()
        if e[0] == "s": expect = {"act": "sort", "count": int(e[1]), "from": ids(e[2]), "to": int(e[3])}
        elif e[0] == "c": expect = {"act": "inform", "count": int(e[1])}
        else: expect = {"act": "inform", "objects": ids(e[1])}
        answers = {}
        for part in [a.strip() for a in ans.split(";") if a.strip()]:
            k, v = [x.strip() for x in part.split("=", 1)]
            if k == "O": answers.update({x: v for x in OBJ})
            elif k == "D": answers.update({"Des_name": v, "Des_location": v})
            elif k == "q": answers["Obj_qty"] = v
            elif k == "loc": answers["location"] = v
            else: answers[k] = v
        if expect["act"] == "sort" and expect["count"] == len(expect["from"]) > 1 and "Obj_qty" not in answers:
            answers["Obj_qty"] = "all of them" if lang == "en" else "全部"
        if expect["act"] == "sort" and expect["count"] < len(expect["from"]) and "Obj_location" not in answers:
            answers.update({x: ("any of them" if lang == "en" else "随便哪个都行") for x in OBJ})
        n[d] += 1
        eid = f"h46-{lang}-{d}-{n[d]:03d}"
        where = f"{lang}:{ln} {eid} {say!r}"
        # checks
        for k in answers:
            if k not in SLOTS: errs.append(f"{where}: bad slot {k}")
        if d in (2, 3, 4) and not answers and not (d == 2 and expect["act"] == "inform" and "count" in expect):
            errs.append(f"{where}: d{d} without answers")
        if say in says: errs.append(f"{where}: duplicate say")
        says.add(say)
        tags = kind.split()
        for t in tags:
            if t not in TAGS: errs.append(f"{where}: unknown tag {t}")
        if lang == "zh" and S in "PDT" and "en-values" not in tags: tags.append("en-values")
        if expect["act"] == "sort":
            for i in expect["from"]:
                o = s.o.get(i)
                if not o or o["cont"] or o["in"] is not None: errs.append(f"{where}: from {i} not loose")
            t = s.o.get(expect["to"])
            if not t or not t["cont"]: errs.append(f"{where}: to {expect['to']} not a container")
            if not 1 <= expect["count"] <= len(expect["from"]): errs.append(f"{where}: bad count")
        if "objects" in expect:
            for i in expect["objects"]:
                if s.o[i]["cont"]: errs.append(f"{where}: container in answer")
        if chk:
            for c in chk.split("&&"):
                k, x = [y.strip() for y in c.split("=", 1)]
                try:
                    v = eval(x, {"s": s})
                except scene.Tie as ex:
                    errs.append(f"{where}: refused {ex}"); continue
                if isinstance(v, int): v = [v] if k in ("from", "objs") else v
                want = {"from": expect.get("from"), "to": expect.get("to"), "count": expect.get("count"), "objs": expect.get("objects")}[k]
                if k in ("from", "objs"): ok = sorted(v) == sorted(want)
                else: ok = v == want
                checks += 1
                if not ok: errs.append(f"{where}: check {c} gave {v}, expect {want}")
        ep = {"id": eid, "lang": lang, "dataset": d, "scene": f"scenes/{sname}.xml", "say": say}
        ep["answers"] = answers
        ep["expect"] = expect
        ep["kind"] = " ".join(tags)
        out.append(ep)
    return out, errs, n, checks

def main():
    import en, zh
    bad = False
    for lang, mod in (("en", en), ("zh", zh)):
        eps, errs, n, checks = build(lang, mod.TABLE)
        for e in errs: print("ERR", e)
        bad |= bool(errs)
        print(lang, len(eps), n, "checks", checks)
        if "--write" in sys.argv and not errs:
            with open(os.path.join(ROOT, f"{lang}.jsonl"), "w", encoding="utf-8") as fh:
                for ep in eps: fh.write(json.dumps(ep, ensure_ascii=False) + "\n")
    sys.exit(1 if bad else 0)

if __name__ == "__main__":
    main()
