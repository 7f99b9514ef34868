"""Turn src/en.py and src/zh.py into en.jsonl / zh.jsonl and check them (throwaway helper).

Checks: ids and counts; every `from` id a loose object and every `to` a container;
1 <= count <= |from|; no container among what/where answers; d3/d4 have answers; slot names
of contracts §2 only; no duplicate `say`; kind tags from the list below; `chk` re-derivations
(ordinal / middle / nearest / side / sets) with ties (< 11 mm) and even middles refused.
"""
import json, math, os, re, sys
from collections import Counter
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
from common import Scene, SCENE_FILE
from en import EN
from zh import ZH

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
TAGS = {"plain", "polite", "interruption", "child", "correction", "echo-replace", "fragment:des",
        "fragment:obj", "choice", "location:superlative", "location:middle", "location:ordinal",
        "size", "quantity", "quantity:all", "quantity:both", "exclusion", "conjunction", "negation",
        "question:count", "question:what", "question:where", "inside", "look-alike", "en-values",
        "dialect"}
TIE = 0.011
# south-western forms: X头 for X里 (篮子头), 嗦/噻 particles, 莫 (= 别), 莫得, 哪点, 啥子, 好多个
# (= 多少), 拿起走, 拿切 (= 拿去), 要得, 一哈, 幺儿, 娃儿, 盒盒/篮篮, 边边, 除开, 搞快点
DIALECT = re.compile(r"(篮子|盒子|托盘|桶|盒盒|篮篮|垃圾桶)头|嗦|莫|噻|哪点|啥子|好多个|拿起走|拿切|"
                     r"要得|一哈|幺儿|娃儿|盒盒|篮篮|边边|除开|搞快点")
SC = {k: Scene(k) for k in SCENE_FILE}
errors = []


def err(eid, msg):
    errors.append("%s: %s" % (eid, msg))


def order(sc, op, filt, pool=None):
    c = sc.cands(filt, pool)
    key = {"left": lambda o: -o["y"], "right": lambda o: o["y"], "front": lambda o: o["x"],
           "back": lambda o: -o["x"], "near": lambda o: math.hypot(o["x"], o["y"]),
           "far": lambda o: -math.hypot(o["x"], o["y"])}[op]
    return sorted(c, key=key), key


def derive(sc, chk, eid):
    """Return a set of ids (or one container id for 'to')."""
    op = chk[0]
    if op == "set":
        return {o["id"] for o in sc.cands(chk[1])}
    if op == "all_but":
        base = {o["id"] for o in sc.cands(chk[1])}
        return base - derive(sc, chk[2], eid)
    if op == "to":
        s, key = order(sc, chk[1], chk[2], sc.containers)
        if len(s) > 1 and abs(key(s[0]) - key(s[1])) < TIE:
            err(eid, "tie in %s" % (chk,))
        return s[0]["id"]
    if op in ("left", "right", "front", "back", "near", "far"):
        s, key = order(sc, op, chk[1])
        if len(s) > 1 and abs(key(s[0]) - key(s[1])) < TIE:
            err(eid, "tie in %s" % (chk,))
        return {s[0]["id"]}
    if op == "middle":
        s, key = order(sc, "left", chk[1])
        if len(s) % 2 == 0:
            err(eid, "even middle %s" % (chk,))
            return set()
        m = len(s) // 2
        for a, b in ((m - 1, m), (m, m + 1)):
            if 0 <= a and b < len(s) and abs(key(s[a]) - key(s[b])) < TIE:
                err(eid, "tie in middle %s" % (chk,))
        return {s[m]["id"]}
    if op in ("nth_left", "nth_right"):
        k = chk[1]
        s, key = order(sc, "left" if op == "nth_left" else "right", chk[2])
        for a, b in ((k - 2, k - 1), (k - 1, k)):
            if 0 <= a and b < len(s) and abs(key(s[a]) - key(s[b])) < TIE:
                err(eid, "tie in ordinal %s" % (chk,))
        return {s[k - 1]["id"]}
    raise ValueError(op)


def build(table, lang):
    out, seen, per = [], set(), Counter()
    for e in table:
        per[e.ds] += 1
        eid = "h25-%s-%d-%03d" % (lang, e.ds, per[e.ds])
        sc = SC[e.sc]
        ans = dict(e.ans)
        ex = e.exp
        if ex["act"] == "sort" and ex["count"] == 1 and "Obj_qty" not in ans:
            ans["Obj_qty"] = "just one" if lang == "en" else "就一个"
        tags = e.kind.split()
        if lang == "zh" and DIALECT.search(e.say + " ".join(ans.values())) and "dialect" not in tags:
            tags.append("dialect")
        if lang == "zh" and e.sc in "PBT" and "en-values" not in tags:
            err(eid, "missing en-values tag")
        if (lang == "en" or e.sc in "ZG") and "en-values" in tags:
            err(eid, "en-values tag on a native map")
        for t in tags:
            if t not in TAGS:
                err(eid, "unknown tag %s" % t)
        for s in ans:
            if s not in SLOTS:
                err(eid, "bad slot %s" % s)
        if e.ds in (3, 4) and not ans:
            err(eid, "d3/d4 without answers")
        if e.say in seen:
            err(eid, "duplicate say")
        seen.add(e.say)
        loose = {o["id"] for o in sc.loose}
        conts = {o["id"] for o in sc.containers}
        if ex["act"] == "sort":
            if not set(ex["from"]) <= loose:
                err(eid, "from not loose: %s" % (set(ex["from"]) - loose))
            if ex["to"] not in conts:
                err(eid, "to not a container")
            if len(set(ex["from"])) != len(ex["from"]):
                err(eid, "repeated from id")
            if not 1 <= ex["count"] <= len(ex["from"]):
                err(eid, "count out of range")
        elif ex["act"] == "inform":
            if "objects" in ex:
                if set(ex["objects"]) & conts:
                    err(eid, "container in what/where answer")
                if not set(ex["objects"]) <= set(sc.objs):
                    err(eid, "unknown id")
            elif not isinstance(ex.get("count"), int):
                err(eid, "bad inform")
        else:
            err(eid, "bad act")
        if e.chk:
            got = derive(sc, e.chk, eid)
            if e.chk[0] == "to":
                if got != ex["to"]:
                    err(eid, "chk to %s != %s" % (got, ex["to"]))
            else:
                want = set(ex["from"] if ex["act"] == "sort" else ex["objects"])
                if got != want:
                    err(eid, "chk %s -> %s != %s" % (e.chk, sorted(got), sorted(want)))
        out.append(dict(id=eid, lang=lang, dataset=e.ds, scene="scenes/%s.xml" % sc.name,
                        say=e.say, answers=ans, expect=ex, kind=" ".join(tags)))
    n = len(out)
    if not 150 <= n <= 170:
        err(lang, "count %d outside 150-170" % n)
    with open(os.path.join(ROOT, "%s.jsonl" % lang), "w", encoding="utf-8") as f:
        for r in out:
            f.write(json.dumps(r, ensure_ascii=False) + "\n")
    return out


def report(rows, lang):
    c = Counter((r["scene"].split("/")[1][:-4], r["dataset"]) for r in rows)
    d = Counter(r["dataset"] for r in rows)
    print(lang, len(rows), "per dataset", [d[i] for i in (1, 2, 3, 4)])
    for s in sorted({k[0] for k in c}):
        print("  ", s, "/".join(str(c[(s, i)]) for i in (1, 2, 3, 4)))
    acts = Counter("sort" if r["expect"]["act"] == "sort" else
                   ("count" if "count" in r["expect"] else "objects") for r in rows)
    print("   acts", dict(acts))
    t = Counter(x for r in rows for x in r["kind"].split())
    print("   tags", dict(sorted(t.items())))
    print("   chk'd", sum(1 for e in (EN if lang == "en" else ZH) if e.chk))


if __name__ == "__main__":
    en = build(EN, "en")
    zh = build(ZH, "zh")
    report(en, "en")
    report(zh, "zh")
    for m in errors:
        print("ERROR", m)
    sys.exit(1 if errors else 0)
