"""Shared helpers for the hand-written tables (blind set 25).

E(dataset, scene, say, expect, kind, ans, chk) is one episode.
expect: S(count, from_ids, to_id) | N(count) | W(ids)
ans shorthand: O -> the four object slots, D -> Des_name + Des_location, Q -> Obj_qty,
L -> location; any other key is a slot name used as is.
chk (optional): re-derivation of the ids from the coordinates, see tools/build.py.
"""
import math

from scenes import SCENES

SCENE_FILE = {
    "P": "pharmacy_counter", "B": "bakery_case", "T": "potting_bench",
    "Z": "zh_zhenxian", "G": "zh_gaodian",
}

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def expand(ans):
    out = {}
    for k, v in (ans or {}).items():
        if k == "O":
            for s in OBJ_SLOTS:
                out.setdefault(s, v)
        elif k == "D":
            for s in DES_SLOTS:
                out.setdefault(s, v)
        elif k == "Q":
            out["Obj_qty"] = v
        elif k == "L":
            out["location"] = v
        else:
            out[k] = v
    return out


class E:
    def __init__(self, ds, sc, say, exp, kind, ans=None, chk=None):
        self.ds, self.sc, self.say, self.exp, self.kind = ds, sc, say, exp, kind
        self.ans, self.chk = expand(ans), chk


# ------------------------------------------------------------------ scene geometry
class Scene:
    def __init__(self, key):
        self.key = key
        self.name = SCENE_FILE[key]
        rows = SCENES[self.name]["rows"]
        self.objs = {}
        for r in rows:
            i, n, c, s, x, y, size = r[:7]
            self.objs[i] = dict(id=i, name=n, color=c, shape=s, x=x, y=y, size=size,
                                container=len(r) > 7)
        self.containers = [o for o in self.objs.values() if o["container"]]
        for o in self.objs.values():
            o["inside"] = None
            if not o["container"]:
                for c in self.containers:
                    if math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                        o["inside"] = c["id"]
        self.loose = [o for o in self.objs.values() if not o["container"] and o["inside"] is None]

    def size_class(self, o):
        sizes = [p["size"] for p in self.objs.values() if p["name"] == o["name"]]
        lo, hi = min(sizes), max(sizes)
        if hi - lo < 1e-9:
            return None
        mid = (lo + hi) / 2
        return "big" if o["size"] > mid else "small"

    def cands(self, filt, pool=None):
        pool = self.loose if pool is None else pool
        out = []
        for o in pool:
            if "name" in filt and o["name"] != filt["name"]:
                continue
            if "color" in filt and o["color"] != filt["color"]:
                continue
            if "size" in filt:
                sc = self.size_class(o)
                if sc is None:
                    raise ValueError("size word on a one-size name: %s" % o["name"])
                if sc != filt["size"]:
                    continue
            out.append(o)
        return out
