# compact-table helpers (throwaway)
def S(c, f, t): return {"act": "sort", "count": c, "from": list(f), "to": t}
def N(n): return {"act": "inform", "count": n}
def W(l): return {"act": "inform", "objects": list(l)}
def O(t, *keys):  # object-side answer for every object slot a robot might ask
    ks = keys or ("Obj_name", "Obj_color", "Obj_location", "Obj_size")
    return {k: t for k in ks}
def D(t): return {"Des_name": t, "Des_location": t}
def Q(t): return {"Obj_qty": t}
def L(t): return {"location": t}
def A(*ds):
    r = {}
    for d in ds: r.update(d)
    return r
