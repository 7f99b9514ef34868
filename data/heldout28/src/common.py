"""Helpers shared by the hand-written tables src/en.py and src/zh.py (blind set 28).

Each episode is one call E(dataset, scene, kind, say, expect, answers, chk=..., cto=...).
- expect: S(count, from_ids, to_id), N(count) for how-many, W(ids) for what/where.
- answers: built from O(...) (object slots), D(...) (destination slots), Q(...) (Obj_qty),
  merged with `|`.
- chk: optional expression re-deriving the single object id (ordinal, middle, nearest ...);
  cto: optional expression re-deriving the destination id. See tools/build.py.
"""

EPISODES = []


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def O(loc, color=None, size=None, name=None):
    """Object answers under every object slot a robot might ask."""
    return {"Obj_location": loc, "Obj_color": color or loc,
            "Obj_size": size or loc, "Obj_name": name or loc}


def D(name, loc=None):
    """Destination answers under Des_name and Des_location."""
    return {"Des_name": name, "Des_location": loc or name}


def Q(text):
    return {"Obj_qty": text}


def E(ds, scene, kind, say, expect, answers=None, chk=None, cto=None):
    EPISODES.append(dict(dataset=ds, scene=scene, kind=kind, say=say, expect=expect,
                         answers=answers or {}, chk=chk, cto=cto))
