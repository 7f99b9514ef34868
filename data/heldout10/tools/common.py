K = dict(q="Obj_qty", n="Obj_name", c="Obj_color", s="Obj_size", l="Obj_location", dn="Des_name", dl="Des_location", loc="location", i="interrogative")
def S(n, f, to): return {"act": "sort", "count": n, "from": list(f), "to": to}
def C(n): return {"act": "inform", "count": n}
def O(*ids): return {"act": "inform", "objects": list(ids)}
def A(**kw): return {K[k]: v for k, v in kw.items()}
