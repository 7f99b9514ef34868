"""Helpers for the hand-written episode tables of blind set 31.

A row is (dataset, scene, kind, say, answers, expect) or the same with a seventh element
`chk`: a dict {"from"|"to"|"objects"|"count": expression} that tools/build.py evaluates on the
scene (loose objects only for L(), containers for C()) and compares with `expect`.
"""

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def O(text):
    """An object answer, given under every object slot a robot might ask."""
    return {s: text for s in OBJ_SLOTS}


def D(text):
    """A destination answer, given under both destination slots."""
    return {s: text for s in DES_SLOTS}


def Q(text):
    return {"Obj_qty": text}


def LOC(text):
    return {"location": text}


def A(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}
