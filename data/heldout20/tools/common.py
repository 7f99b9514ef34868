def S(n, frm, to): return {"act": "sort", "count": n, "from": list(frm), "to": to}
def N(c): return {"act": "inform", "count": c}
def W(ids): return {"act": "inform", "objects": list(ids)}
def D(name, loc=None):
    return {"Des_name": name, "Des_location": loc or name}
def OB(text, **kw):
    d = {"Obj_name": text, "Obj_color": text, "Obj_size": text, "Obj_location": text}
    d.update(kw); return d
