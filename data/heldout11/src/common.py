def S(n, ids, to): return {"act": "sort", "count": n, "from": list(ids), "to": to}
def C(n): return {"act": "inform", "count": n}
def O(ids): return {"act": "inform", "objects": list(ids)}
def D(t): return {"Des_name": t, "Des_location": t}
def Q(t): return {"Obj_qty": t}
def OB(t, qty=None):
    a = {"Obj_location": t, "Obj_color": t, "Obj_size": t, "Obj_name": t}
    if qty: a["Obj_qty"] = qty
    return a
def M(*ds):
    r = {}
    for d in ds: r.update(d)
    return r
