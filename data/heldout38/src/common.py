"""Shorthands for the hand-written tables (src/en.py, src/zh.py)."""
OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def O(text, loc=None, color=None, size=None, name=None):
    """Object answer under every object slot a robot might ask (one may be worded for its slot)."""
    d = {s: text for s in OBJ_SLOTS}
    for s, v in (("Obj_location", loc), ("Obj_color", color), ("Obj_size", size), ("Obj_name", name)):
        if v is not None:
            d[s] = v
    return d


def D(text, name=None, loc=None):
    """Destination answer under Des_name and Des_location."""
    d = {s: text for s in DES_SLOTS}
    if name is not None:
        d["Des_name"] = name
    if loc is not None:
        d["Des_location"] = loc
    return d


def Q(text):
    return {"Obj_qty": text}


def L(text):
    return {"location": text}


def A(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


def sort(n, frm, to):
    return {"act": "sort", "count": n, "from": list(frm), "to": to}


def cnt(n):
    return {"act": "inform", "count": n}


def objs(ids):
    return {"act": "inform", "objects": list(ids)}


EPISODES = []


def ep(scene, ds, kind, say, answers, expect, chk=None):
    EPISODES.append({"scene": scene, "dataset": ds, "kind": kind, "say": say,
                     "answers": answers or {}, "expect": expect, "chk": chk or []})
