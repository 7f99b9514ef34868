"""Shorthands for the hand-typed tables of blind set 47."""
OBJ = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES = ("Des_name", "Des_location")

def O(s):
    """an answer about the objects, given under every object slot"""
    return {k: s for k in OBJ}

def D(s):
    """an answer about the destination, under both destination slots"""
    return {k: s for k in DES}

def Q(s):
    return {"Obj_qty": s}

def L(s):
    """an answer about the place asked about in a question"""
    return {"location": s, "Des_location": s, "Des_name": s, "Obj_location": s}

def A(*ds):
    r = {}
    for d in ds:
        r.update(d)
    return r

def S(n, frm, to):
    return {"act": "sort", "count": n, "from": list(frm), "to": to}

def N(n):
    return {"act": "inform", "count": n}

def W(ids):
    return {"act": "inform", "objects": list(ids)}
