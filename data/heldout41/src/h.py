"""Shorthands for the hand-written tables."""
OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")

def O(t):  # an object answer, under every object slot a robot might ask
    return {s: t for s in OBJ_SLOTS}

def D(t):  # a destination answer, under both destination slots
    return {s: t for s in DES_SLOTS}

def Q(t):  # a quantity answer
    return {"Obj_qty": t}

def L(t):  # a location answer to a question
    return {"location": t}

def ALL(t):  # the same answer under every slot (after a "no" at confirm)
    return {**O(t), **D(t), **Q(t)}

def S(n, frm, to):
    return {"act": "sort", "count": n, "from": list(frm), "to": to}

def N(n):
    return {"act": "inform", "count": n}

def W(ids):
    return {"act": "inform", "objects": list(ids)}
