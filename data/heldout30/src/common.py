"""Small helpers for the hand-written tables (src/en.py, src/zh.py)."""

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def O(text, **over):
    """The same object answer under every object slot (overrides per slot allowed)."""
    d = {k: text for k in OBJ_SLOTS}
    d.update(over)
    return d


def D(text, **over):
    """The same destination answer under Des_name and Des_location."""
    d = {k: text for k in DES_SLOTS}
    d.update(over)
    return d


def N(text):
    return {"Obj_qty": text}


def L(text):
    """Answer for a question's `location` slot."""
    return {"location": text}


def A(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


def S(frm, to, n=None):
    return {"act": "sort", "count": n if n is not None else len(frm), "from": list(frm), "to": to}


def Q(n):
    return {"act": "inform", "count": n}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def E(ds, scene, say, ans, exp, kind, chk=None, chkto=None):
    """One episode row. chk(scene) -> ids the expectation must equal; chkto(scene) -> container."""
    return {"dataset": ds, "scene": scene, "say": say, "answers": ans or {}, "expect": exp,
            "kind": kind, "chk": chk, "chkto": chkto}
