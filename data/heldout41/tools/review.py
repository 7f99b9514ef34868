"""Prints every episode with its expected objects spelled out, for a by-hand re-read."""
import os, sys
HERE = os.path.dirname(os.path.abspath(__file__)); sys.path.insert(0, os.path.join(HERE, "..", "src")); sys.path.insert(0, HERE)
from build import build
from common import objects, inside
lang = sys.argv[1]
out, errs, _ = build(lang)
for e in out:
    sc = e["scene"][7:-4]; obs = objects(sc)
    d = lambda i: f"{i}:{obs[i]['color']}-{obs[i]['name']}"
    x = e["expect"]
    if x["act"] == "sort":
        ex = f"{x['count']} of [{', '.join(d(i) for i in x['from'])}] -> {d(x['to'])}"
    elif "count" in x:
        ex = f"COUNT {x['count']}"
    else:
        ex = "OBJS " + ", ".join(d(i) for i in x["objects"])
    ans = {}
    for k, v in e["answers"].items():
        ans.setdefault(v, []).append(k.replace("Obj_", "O.").replace("Des_", "D."))
    a = " | ".join(f"{'/'.join(ks)}: {v}" for v, ks in ans.items())
    print(f"{e['id']} [{sc[:8]}] {e['say']}\n      {a}\n      => {ex}   ({e['kind']})")
