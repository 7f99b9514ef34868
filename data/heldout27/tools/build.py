"""Turn the hand-written tables src/en.py, src/zh.py into en.jsonl, zh.jsonl and check them."""
import sys, os, json, math, importlib.util, collections
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, HERE)
from scene import load

SCENES = {"B": "buffet_line", "L": "bio_bench", "T": "toy_shop", "Z": "zh_zaocha", "C": "zh_chongwu"}
KEYS = {"q": ["Obj_qty"], "n": ["Obj_name"], "c": ["Obj_color"], "s": ["Obj_size"], "l": ["Obj_location"],
        "o": ["Obj_location", "Obj_color", "Obj_size", "Obj_name"], "dn": ["Des_name"], "dl": ["Des_location"],
        "d": ["Des_name", "Des_location"], "loc": ["location"], "i": ["interrogative"]}
SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color", "Obj_size",
         "Des_name", "Des_location"}
TAGS = {"plain", "echo-replace", "correction", "fragment:des", "fragment:obj", "choice", "location:row",
        "location:ordinal", "location:middle", "location:superlative", "location:comparative",
        "location:compound", "size", "polysemy:orange", "quantity", "quantity:all", "quantity:both",
        "exclusion", "conjunction", "negation", "question:count", "question:what", "question:where",
        "inside", "polite", "en-values", "typo", "question+request", "off-table", "look-alike",
        "cantonese", "terse"}
TIE = 0.011

class Tie(Exception):
    pass

def helpers(objs):
    def G(name=None, color=None, size=None, loose=True, x=None):
        g = [o for o in objs.values() if not o["cont"]]
        if loose:
            g = [o for o in g if not o["inside"]]
        if name: g = [o for o in g if o["name"] == name]
        if color: g = [o for o in g if o["color"] == color]
        if x is not None: g = [o for o in g if abs(o["x"] - x) < 0.02]
        if size:
            same = [o for o in objs.values() if o["name"] == (name or o["name"]) and not o["cont"]]
            lo = min(o["size"] for o in same); hi = max(o["size"] for o in same)
            assert hi - lo > 0.02, "name has one size"
            mid = (lo + hi) / 2
            g = [o for o in g if (o["size"] > mid) == (size == "big")]
        return g
    def C(name=None, color=None):
        return [o for o in objs.values() if o["cont"] and (not name or o["name"] == name)
                and (not color or o["color"] == color)]
    def best(g, key):
        s = sorted(g, key=key)
        if len(s) > 1 and abs(key(s[1]) - key(s[0])) < TIE:
            raise Tie("tie %s %s" % (s[0]["id"], s[1]["id"]))
        return [s[0]["id"]]
    def nth(g, k, key):
        s = sorted(g, key=key)
        for a, b in zip(s, s[1:]):
            if abs(key(a) - key(b)) < TIE: raise Tie("ordinal tie")
        return [s[k - 1]["id"]]
    H = dict(G=G, C=C,
             left=lambda g: best(g, lambda o: -o["y"]), right=lambda g: best(g, lambda o: o["y"]),
             front=lambda g: best(g, lambda o: o["x"]), back=lambda g: best(g, lambda o: -o["x"]),
             near=lambda g: best(g, lambda o: o["d"]), far=lambda g: best(g, lambda o: -o["d"]),
             nl=lambda g, k: nth(g, k, lambda o: -o["y"]), nr=lambda g, k: nth(g, k, lambda o: o["y"]),
             big=lambda g: best(g, lambda o: -o["size"]), small=lambda g: best(g, lambda o: o["size"]),
             ids=lambda g: sorted(o["id"] for o in g))
    def mid(g):
        if len(g) % 2 == 0: raise Tie("even middle")
        return nth(g, len(g) // 2 + 1, lambda o: -o["y"])
    H["mid"] = mid
    def minus(a, b): return sorted(set(a) - set(b))
    H["minus"] = minus
    return H

def parse_answers(s):
    out = {}
    if not s: return out
    for part in s.split("|"):
        k, v = part.split(":", 1)
        k = k.strip()
        for slot in KEYS[k]:
            out[slot] = v.strip()
    return out

def parse_expect(s):
    s = s.strip()
    if s.startswith("#"): return {"act": "inform", "count": int(s[1:])}
    if s.startswith("@"): return {"act": "inform", "objects": [int(v) for v in s[1:].split(",")]}
    n, f, t = s.split("/")
    return {"act": "sort", "count": int(n), "from": [int(v) for v in f.split(",")], "to": int(t)}

def build(lang):
    spec = importlib.util.spec_from_file_location(lang, os.path.join(ROOT, "src", lang + ".py"))
    mod = importlib.util.module_from_spec(spec); spec.loader.exec_module(mod)
    rows = mod.EPISODES
    maps = {k: load(os.path.join(ROOT, "scenes", v + ".xml")) for k, v in SCENES.items()}
    seq = collections.Counter(); out = []; says = set(); errs = []; nchk = 0
    tags = collections.Counter(); per = collections.Counter(); acts = collections.Counter()
    for r in rows:
        ds, sc, say, ans, exp, kind = r[:6]
        chk = r[6] if len(r) > 6 else None
        seq[ds] += 1
        eid = "h27-%s-%d-%03d" % (lang, ds, seq[ds])
        objs = maps[sc]
        a = parse_answers(ans); e = parse_expect(exp)
        if e["act"] == "sort" and e["count"] == 1 and "Obj_qty" not in a:
            a["Obj_qty"] = mod.DEFAULT_Q
        def err(m): errs.append("%s %r: %s" % (eid, say, m))
        if say in says: err("duplicate say")
        says.add(say)
        for t in kind.split():
            if t not in TAGS: err("unknown tag " + t)
            tags[t] += 1
        for k in a:
            if k not in SLOTS: err("bad slot " + k)
        if ds in (3, 4) and not parse_answers(ans): err("d3/d4 without answers")
        if e["act"] == "sort":
            acts["sort"] += 1
            for i in e["from"]:
                if i not in objs or objs[i]["cont"] or objs[i]["inside"]: err("from %d not loose" % i)
            if e["to"] not in objs or not objs[e["to"]]["cont"]: err("to not container")
            if not 1 <= e["count"] <= len(e["from"]): err("count")
            if len(set(e["from"])) != len(e["from"]): err("dup from")
        elif "objects" in e:
            acts["what/where"] += 1
            for i in e["objects"]:
                if i not in objs or objs[i]["cont"]: err("container/unknown in objects")
        else:
            acts["how-many"] += 1
        if chk:
            H = helpers(objs)
            for c in chk.split(";"):
                c = c.strip(); nchk += 1
                try:
                    if c.startswith("to="):
                        v = eval(c[3:], H)
                        if v != [e["to"]]: err("chk to %s -> %s" % (c, v))
                    elif c.startswith("even:"):
                        v = eval(c[5:], H)
                        if len(v) % 2: err("chk not even %s" % c)
                    elif c.startswith("n="):
                        v = eval(c[2:], H)
                        if len(v) != e["count"]: err("chk count %s -> %s" % (c, v))
                    else:
                        v = eval(c, H)
                        want = e["from"] if e["act"] == "sort" else e["objects"]
                        if sorted(v) != sorted(want): err("chk %s -> %s" % (c, v))
                except Tie as t:
                    err("chk refused: %s (%s)" % (c, t))
        per[(SCENES[sc], ds)] += 1
        d = {"id": eid, "lang": lang, "dataset": ds, "scene": "scenes/%s.xml" % SCENES[sc], "say": say}
        d["answers"] = a
        d["expect"] = e; d["kind"] = kind
        out.append(d)
    with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
        for d in out:
            f.write(json.dumps(d, ensure_ascii=False) + "\n")
    print("==", lang, len(out), "episodes; per dataset", dict(sorted(seq.items())), "; chk", nchk)
    for s in SCENES.values():
        v = [per[(s, k)] for k in (1, 2, 3, 4)]
        if sum(v): print("  %-12s %s" % (s, "/".join(map(str, v))))
    print("  acts", dict(acts))
    print("  tags", " ".join("%s=%d" % kv for kv in sorted(tags.items())))
    for m in errs: print("ERR", m)
    return not errs

if __name__ == "__main__":
    ok = all([build(l) for l in (sys.argv[1:] or ["en", "zh"])])
    sys.exit(0 if ok else 1)
