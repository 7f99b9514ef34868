"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them.

Each table row: (dataset, scene, say, answers, expect, kind[, chk]).
chk is an expression over the scene (functions below) whose value must equal
the expectation: "from=EXPR" (the single id or the set of `from`), "to=EXPR",
"count=EXPR". The helpers refuse ties (< 11 mm) and an even middle.
"""
import os, sys, json, math, collections
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
from common import SCENES, objects, inside, loose

SLOTS = {"location", "interrogative", "Obj_qty", "Obj_name", "Obj_location", "Obj_color",
         "Obj_size", "Des_name", "Des_location"}
TIE = 0.011


class Tie(Exception):
    pass


def ctx(scene):
    obs = objects(scene); lo = loose(scene); ins = inside(scene)

    def sizecls(i):
        n = obs[i]["name"]
        ss = [o["size"] for o in obs.values() if o["name"] == n]
        lo_, hi = min(ss), max(ss)
        if hi - lo_ < 0.011:
            return "one"
        return "big" if obs[i]["size"] > (lo_ + hi) / 2 else "small"

    def q(name=None, color=None, size=None, where="loose"):
        res = []
        for i, o in obs.items():
            if o["container"]:
                continue
            if where == "loose" and i not in lo:
                continue
            if name and o["name"] != name:
                continue
            if color and o["color"] != color:
                continue
            if size and sizecls(i) != size:
                continue
            res.append(i)
        return sorted(res)

    def c(name=None, color=None):
        return sorted(i for i, o in obs.items() if o["container"] and (not name or o["name"] == name)
                      and (not color or o["color"] == color))

    def ext(ids, key, rev):
        ids = sorted(ids, key=key, reverse=rev)
        if len(ids) > 1 and abs(key(ids[0]) - key(ids[1])) < TIE:
            raise Tie(f"tie {ids[0]}/{ids[1]}")
        return ids[0]

    def order(ids, key):
        ids = sorted(ids, key=key)
        for a, b in zip(ids, ids[1:]):
            if abs(key(a) - key(b)) < TIE:
                raise Tie(f"tie {a}/{b}")
        return ids

    Y = lambda i: obs[i]["y"]; X = lambda i: obs[i]["x"]
    Dd = lambda i: math.hypot(obs[i]["x"], obs[i]["y"]); Sz = lambda i: obs[i]["size"]
    f = dict(q=q, c=c, obs=obs, ins=ins,
             left=lambda ids: ext(ids, Y, True), right=lambda ids: ext(ids, Y, False),
             front=lambda ids: ext(ids, X, False), back=lambda ids: ext(ids, X, True),
             near=lambda ids: ext(ids, Dd, False), far=lambda ids: ext(ids, Dd, True),
             biggest=lambda ids: ext(ids, Sz, True), smallest=lambda ids: ext(ids, Sz, False),
             nl=lambda ids, n: order(ids, lambda i: -Y(i))[n - 1],
             nr=lambda ids, n: order(ids, Y)[n - 1])

    def mid(ids):
        ids = order(ids, Y)
        if len(ids) % 2 == 0:
            raise Tie(f"even middle {ids}")
        return ids[len(ids) // 2]

    def row(k):
        xs = sorted({round(obs[i]["x"], 2) for i in lo})
        return sorted(i for i in lo if round(obs[i]["x"], 2) == xs[k - 1])

    def lastrow():
        xs = sorted({round(obs[i]["x"], 2) for i in lo})
        return row(len(xs))

    def within(i, cid):  # contents of a container
        return ins.get(i) == cid

    f.update(mid=mid, row=row, lastrow=lastrow,
             contents=lambda cid: sorted(i for i, k in ins.items() if k == cid),
             minus=lambda a, b: sorted(set(a) - set(b)))
    return f


def build(lang):
    mod = __import__(lang)
    rows = mod.EPISODES
    errs = []
    out = []
    seq = collections.Counter()
    says = set()
    nchk = 0
    for r in rows:
        ds, scene, say, answers, expect, kind = r[:6]
        chk = r[6] if len(r) > 6 else None
        seq[ds] += 1
        eid = f"h41-{lang}-{ds}-{seq[ds]:03d}"
        obs = objects(scene); lo = loose(scene)
        where = f"{eid} {say!r}"
        if scene not in SCENES:
            errs.append(f"{where}: unknown scene")
        if say in says:
            errs.append(f"{where}: duplicate say")
        says.add(say)
        for s, v in answers.items():
            if s not in SLOTS:
                errs.append(f"{where}: bad slot {s}")
            if not isinstance(v, str) or not v.strip():
                errs.append(f"{where}: bad answer under {s}")
        if ds in (3, 4) and not answers:
            errs.append(f"{where}: d{ds} without answers")
        if expect["act"] == "sort":
            frm = expect["from"]
            for i in frm:
                if i not in lo:
                    errs.append(f"{where}: from id {i} not loose")
            if expect["to"] not in obs or not obs[expect["to"]]["container"]:
                errs.append(f"{where}: to {expect['to']} not a container")
            if not (1 <= expect["count"] <= len(set(frm))):
                errs.append(f"{where}: bad count")
            if len(set(frm)) != len(frm):
                errs.append(f"{where}: duplicate from")
        elif "objects" in expect:
            for i in expect["objects"]:
                if obs[i]["container"]:
                    errs.append(f"{where}: container in answer")
        for t in kind.split():
            if not t.replace(":", "").replace("-", "").isalpha():
                errs.append(f"{where}: odd kind {t}")
        if chk:
            nchk += 1
            key, expr = chk.split("=", 1)
            try:
                val = eval(expr, ctx(scene))
            except Tie as e:
                errs.append(f"{where}: chk refused: {e}")
                val = None
            if val is not None:
                if key == "from":
                    got = sorted(val) if isinstance(val, list) else [val]
                    want = sorted(expect["from"]) if expect["act"] == "sort" else sorted(expect["objects"])
                    if got != want:
                        errs.append(f"{where}: chk from {got} != {want}")
                elif key == "to":
                    if val != expect["to"]:
                        errs.append(f"{where}: chk to {val} != {expect['to']}")
                elif key == "count":
                    if val != expect["count"]:
                        errs.append(f"{where}: chk count {val} != {expect['count']}")
                else:
                    errs.append(f"{where}: bad chk key")
        ep = {"id": eid, "lang": lang, "dataset": ds, "scene": f"scenes/{scene}.xml", "say": say,
              "answers": answers, "expect": expect, "kind": kind}
        out.append(ep)
    return out, errs, nchk


def main():
    total_err = 0
    for lang in ("en", "zh"):
        try:
            out, errs, nchk = build(lang)
        except ImportError:
            print(lang, "no table yet"); continue
        for e in errs:
            print("ERR", e)
        total_err += len(errs)
        # stats
        byds = collections.Counter(e["dataset"] for e in out)
        bysc = collections.defaultdict(collections.Counter)
        kinds = collections.Counter()
        acts = collections.Counter()
        for e in out:
            bysc[e["scene"]][e["dataset"]] += 1
            for t in e["kind"].split():
                kinds[t] += 1
            x = e["expect"]
            acts["sort" if x["act"] == "sort" else ("count" if "count" in x else "objects")] += 1
        print(f"{lang}: {len(out)} episodes, d1-4 {[byds[d] for d in (1, 2, 3, 4)]}, chk {nchk}, acts {dict(acts)}")
        for s, cn in sorted(bysc.items()):
            print(f"   {s}: {[cn[d] for d in (1, 2, 3, 4)]}")
        print("   kinds:", dict(sorted(kinds.items())))
        if not errs and "--write" in sys.argv:
            with open(os.path.join(HERE, "..", f"{lang}.jsonl"), "w", encoding="utf-8") as f:
                for e in out:
                    f.write(json.dumps(e, ensure_ascii=False) + "\n")
            print("   wrote", f"{lang}.jsonl")
    sys.exit(1 if total_err else 0)


if __name__ == "__main__":
    main()
