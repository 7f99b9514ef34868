"""Shorthand for the hand-written tables (src/en.py, src/zh.py)."""

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def O(text):
    """An object answer, given under every object slot a robot might ask."""
    return {s: text for s in OBJ_SLOTS}


def D(text):
    """A destination answer, under both destination slots."""
    return {s: text for s in DES_SLOTS}


def Q(text):
    return {"Obj_qty": text}


def L(text):
    return {"location": text}


def A(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


def sort(n, frm, to):
    return {"act": "sort", "count": n, "from": list(frm), "to": to}


def cnt(n):
    return {"act": "inform", "count": n}


def objs(ids):
    return {"act": "inform", "objects": list(ids)}


P, R, S = "pharmacy_counter", "railway_layout", "seed_bench"
W, Y = "zh_wucan", "zh_yaodian"


class Table:
    def __init__(self, lang):
        self.lang = lang
        self.rows = []

    def __call__(self, ds, scene, say, answers, expect, kind, chk=None):
        self.rows.append(dict(dataset=ds, scene=scene, say=say, answers=answers or {},
                              expect=expect, kind=kind, chk=chk))
