"""Helpers for the hand-written tables: E(dataset, scene, kinds, say, expect, **answers)."""
ROWS = []
SLOT = {"qty": "Obj_qty", "name": "Obj_name", "loc": "Obj_location", "col": "Obj_color",
        "size": "Obj_size", "dn": "Des_name", "dl": "Des_location", "L": "location",
        "Q": "interrogative"}


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(n):
    return {"act": "inform", "count": n}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def E(d, scene, kinds, say, expect, chk=None, obj=None, des=None, **kw):
    ans = {}
    if obj is not None:
        for k in ("loc", "col", "size", "name"):
            kw.setdefault(k, obj)
    if des is not None:
        for k in ("dn", "dl"):
            kw.setdefault(k, des)
    for k in ("qty", "name", "loc", "col", "size", "dn", "dl", "L", "Q"):
        if k in kw:
            ans[SLOT[k]] = kw.pop(k)
    if kw:
        raise ValueError(f"unknown answer keys {kw} in {say!r}")
    ROWS.append({"dataset": d, "scene": scene, "kind": kinds, "say": say, "answers": ans,
                 "expect": expect, "chk": chk})
