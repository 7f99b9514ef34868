"""Helpers for the hand-written tables of blind set 35 (nothing here is from the project)."""
OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
SCENES = {"desk": "scenes/desk_tidy.xml", "kids": "scenes/kids_art.xml", "dog": "scenes/dog_groom.xml",
          "yushi": "scenes/zh_yushi.xml", "meirong": "scenes/zh_meirong.xml"}


def O(text, name=None):
    """The same object answer under every object slot (Obj_name may differ)."""
    d = {s: text for s in OBJ_SLOTS}
    if name is not None:
        d["Obj_name"] = name
    return d


def D(text):
    """A destination answer under Des_name and Des_location."""
    return {"Des_name": text, "Des_location": text}


def Q(text):
    return {"Obj_qty": text}


def L(text):
    """Answer for a question's location (and the container it names)."""
    return {"location": text, "Des_name": text, "Des_location": text}


def A(*parts):
    out = {}
    for p in parts:
        for k, v in p.items():
            out.setdefault(k, v)
    return out


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def E(ds, scene, say, answers, expect, kind, chk=None):
    return {"dataset": ds, "scene": scene, "say": say, "answers": answers, "expect": expect,
            "kind": kind, "chk": chk or []}
