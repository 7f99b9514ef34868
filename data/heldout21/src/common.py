# helpers for the hand-written tables
OBJ = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
def O(p, **kw):
    d = {k: p for k in OBJ}; d.update(kw); return d
def D(p):
    return {"Des_name": p, "Des_location": p}
def Q(p):
    return {"Obj_qty": p}
def M(*ds):
    out = {}
    for d in ds: out.update(d)
    return out
def S(n, frm, to):
    return {"act": "sort", "count": n, "from": list(frm), "to": to}
def C(n):
    return {"act": "inform", "count": n}
def W(ids):
    return {"act": "inform", "objects": list(ids)}
