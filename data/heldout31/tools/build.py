"""Turn src/en.py and src/zh.py into en.jsonl / zh.jsonl and check them.

Checks: ids, counts, every `from` loose and every `to` a container, 1 <= count <= |from|, no
container among what/where answers, slot names, d3/d4 have answers, no duplicate `say`, known
kind tags, and every `chk` expression (re-derived from the scene; ties < 11 mm and even middles
are refused).
"""
import collections, json, math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "src"))
sys.path.insert(0, HERE)
from scene import load  # noqa: E402

SCENES = {"gb": "greenhouse_bench", "bc": "bakery_counter", "st": "sewing_table",
          "sy": "zh_shiyantai", "sb": "zh_shaobing"}
SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
KINDS = {"plain", "echo-replace", "correction", "fragment:des", "fragment:obj", "choice",
         "location:row", "location:ordinal", "location:middle", "location:superlative",
         "location:comparative", "location:compound", "size", "polysemy:orange", "polysemy:unripe",
         "quantity", "quantity:all", "quantity:both", "exclusion", "conjunction", "question:count",
         "question:what", "question:where", "inside", "polite", "false-start", "number-distractor",
         "en-values"}
TIE = 0.011
ERR = []


def err(msg):
    ERR.append(msg)


class Env:
    def __init__(self, objs):
        self.objs = objs

    def _sized(self, name, size, g):
        allsz = [o["size"] for o in self.objs.values() if o["name"] == name]
        lo, hi = min(allsz), max(allsz)
        if hi - lo < 1e-9:
            raise ValueError("%s has one size; never big/small" % name)
        thr = (lo + hi) / 2
        return [o for o in g if (o["size"] > thr) == (size == "big")]

    def L(self, name=None, color=None, size=None):
        g = [o for o in self.objs.values() if not o["container"] and o["in"] is None
             and (name is None or o["name"] == name) and (color is None or o["color"] == color)]
        if size:
            g = self._sized(name, size, g)
        return g

    def C(self, name=None, color=None):
        return [o for o in self.objs.values() if o["container"]
                and (name is None or o["name"] == name) and (color is None or o["color"] == color)]

    def inside(self, cid):
        return [o for o in self.objs.values() if o["in"] == cid]

    @staticmethod
    def _ext(g, key):
        s = sorted(g, key=key)
        if len(s) > 1 and abs(key(s[1]) - key(s[0])) < TIE:
            raise ValueError("tie: %s vs %s" % (s[0]["id"], s[1]["id"]))
        return [s[0]]

    def left(self, g): return self._ext(g, lambda o: -o["y"])
    def right(self, g): return self._ext(g, lambda o: o["y"])
    def front(self, g): return self._ext(g, lambda o: o["x"])
    def back(self, g): return self._ext(g, lambda o: -o["x"])
    def near(self, g): return self._ext(g, lambda o: math.hypot(o["x"], o["y"]))
    def far(self, g): return self._ext(g, lambda o: -math.hypot(o["x"], o["y"]))

    def nth(self, g, side, k):
        key = {"left": lambda o: -o["y"], "right": lambda o: o["y"]}[side]
        s = sorted(g, key=key)
        i = k - 1
        for j in (i - 1, i + 1):
            if 0 <= j < len(s) and abs(key(s[j]) - key(s[i])) < TIE:
                raise ValueError("ordinal tie")
        return [s[i]]

    def mid(self, g):
        if len(g) % 2 == 0:
            raise ValueError("even group has no middle")
        s = sorted(g, key=lambda o: -o["y"])
        i = len(s) // 2
        for j in (i - 1, i + 1):
            if abs(s[j]["y"] - s[i]["y"]) < TIE:
                raise ValueError("middle tie")
        return [s[i]]

    def row(self, k):
        loose = sorted(self.L(), key=lambda o: o["x"])
        rows = []
        for o in loose:
            if rows and abs(rows[-1][-1]["x"] - o["x"]) < 0.02:
                rows[-1].append(o)
            else:
                rows.append([o])
        return rows[k - 1]

    def ev(self, expr):
        ns = {k: getattr(self, k) for k in ("L", "C", "inside", "left", "right", "front", "back",
                                            "near", "far", "nth", "mid", "row")}
        ns["len"] = len
        return eval(expr, {"__builtins__": {}}, ns)


def ids(v):
    return sorted(o["id"] for o in v)


def build(lang):
    mod = __import__(lang)
    out, says, seq = [], set(), collections.Counter()
    nchk = 0
    used = set()
    for n, row in enumerate(mod.ROWS):
        d, sk, kind, say, answers, expect = row[:6]
        chk = dict(row[6]) if len(row) > 6 else {}
        chk.update(getattr(mod, "EXTRA_CHK", {}).get(say, {}))
        used.add(say) if say in getattr(mod, "EXTRA_CHK", {}) else None
        seq[d] += 1
        eid = "h31-%s-%d-%03d" % (lang, d, seq[d])
        where = "%s (%s row %d) %r" % (eid, lang, n, say)
        scene = SCENES[sk]
        objs = load(os.path.join(ROOT, "scenes", scene + ".xml"))
        if say in says:
            err("duplicate say " + where)
        says.add(say)
        for t in kind.split():
            if t not in KINDS:
                err("unknown kind %s %s" % (t, where))
        if lang == "zh" and sk in ("gb", "bc", "st") and "en-values" not in kind.split():
            err("missing en-values " + where)
        for s in answers:
            if s not in SLOTS:
                err("bad slot %s %s" % (s, where))
        if d in (3, 4) and not answers:
            err("d3/d4 without answers " + where)
        if expect["act"] == "sort":
            for i in expect["from"]:
                o = objs.get(i)
                if o is None or o["container"] or o["in"] is not None:
                    err("from %s not loose %s" % (i, where))
            c = objs.get(expect["to"])
            if c is None or not c["container"]:
                err("to not container " + where)
            if not 1 <= expect["count"] <= len(set(expect["from"])):
                err("bad count " + where)
        elif "objects" in expect:
            for i in expect["objects"]:
                if i not in objs or objs[i]["container"]:
                    err("answer object %s bad %s" % (i, where))
        if chk:
            env = Env(objs)
            for key, expr in chk.items():
                if key in ("nomid", "tie"):
                    try:
                        env.ev(expr)
                    except ValueError:
                        nchk += 1
                        continue
                    err("chk %s %s was not refused %s" % (key, expr, where))
                    continue
                try:
                    v = env.ev(expr)
                except Exception as e:  # noqa: BLE001
                    err("chk %s failed (%s) %s" % (expr, e, where))
                    continue
                nchk += 1
                if key == "from" and ids(v) != sorted(expect["from"]):
                    err("chk from %s gives %s %s" % (expr, ids(v), where))
                if key == "to" and (len(v) != 1 or v[0]["id"] != expect["to"]):
                    err("chk to %s gives %s %s" % (expr, ids(v), where))
                if key == "objects" and ids(v) != sorted(expect["objects"]):
                    err("chk objects %s gives %s %s" % (expr, ids(v), where))
                if key == "count" and v != expect["count"]:
                    err("chk count %s gives %s %s" % (expr, v, where))
        ep = {"id": eid, "lang": lang, "dataset": d, "scene": "scenes/%s.xml" % scene,
              "say": say, "answers": answers, "expect": expect, "kind": kind}
        out.append(ep)
    for k in set(getattr(mod, "EXTRA_CHK", {})) - used:
        err("EXTRA_CHK say not found: %r" % k)
    return out, nchk


def main():
    langs = sys.argv[1:] or ["en", "zh"]
    for lang in langs:
        eps, nchk = build(lang)
        if ERR:
            print("\n".join(ERR))
            sys.exit("%d errors in %s" % (len(ERR), lang))
        with open(os.path.join(ROOT, lang + ".jsonl"), "w", encoding="utf-8") as f:
            for e in eps:
                f.write(json.dumps(e, ensure_ascii=False) + "\n")
        per = collections.Counter(e["dataset"] for e in eps)
        scn = collections.Counter((e["scene"].split("/")[1][:-4], e["dataset"]) for e in eps)
        acts = collections.Counter("sort" if e["expect"]["act"] == "sort" else
                                   ("count" if "count" in e["expect"] else "objects") for e in eps)
        tags = collections.Counter(t for e in eps for t in e["kind"].split())
        print(lang, len(eps), dict(sorted(per.items())), "chk:", nchk, dict(acts))
        for s in sorted({k[0] for k in scn}):
            print("  ", s, "/".join(str(scn[(s, d)]) for d in (1, 2, 3, 4)))
        print("  tags:", dict(sorted(tags.items())))


if __name__ == "__main__":
    main()
