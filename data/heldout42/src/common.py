"""Shorthands for the hand-written tables (src/en.py, src/zh.py).

Each answer text is typed by hand; O() files one object answer under every object slot a robot
might ask, D() one destination answer under both destination slots, L() a container answer
for a question (location and Des_location), Q() the quantity answer."""

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")


def A(O=None, Q=None, D=None, L=None, **extra):
    a = {}
    if O is not None:
        for s in OBJ_SLOTS:
            a[s] = O
    if Q is not None:
        a["Obj_qty"] = Q
    if D is not None:
        a["Des_name"] = D
        a["Des_location"] = D
    if L is not None:
        a["location"] = L
        a["Des_location"] = L
    a.update(extra)
    return a


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def P(sel, rank=1, **kw):
    """re-derive the single `from` id: P('middle', name='tablet', color='pink')"""
    return ("from", sel, rank, kw)


def T(sel, rank=1, **kw):
    """re-derive the `to` id among containers: T('back', name='box')"""
    kw["cont"] = True
    return ("to", sel, rank, kw)


def E(ds, scene, kind, say, ans, exp, *chk):
    return {"dataset": ds, "scene": scene, "kind": kind, "say": say, "answers": ans, "expect": exp,
            "chk": list(chk)}
