"""Shared shorthand for the hand-written tables in en.py and zh.py.

E(scene, dataset, kind, say, expect, o=..., des=..., q=..., chk=..., tchk=...)
  o    object answer: given under Obj_location, Obj_color, Obj_size, Obj_name
       (and `location` for questions)
  des  destination answer: given under Des_name and Des_location
  q    quantity answer: given under Obj_qty
  chk  a small expression that tools/build.py re-derives the ids / count from
  tchk the same for the destination container
S(n, from, to) sort; C(n) how-many; W(ids) what/where.
"""

SCENES = {
    "hub": "hub_bench",
    "wheel": "wheel_bench",
    "kids": "kids_bench",
    "dan": "zh_danche",
    "ling": "zh_lingjian",
}


def S(n, frm, to):
    return {"act": "sort", "count": n, "from": list(frm), "to": to}


def C(n):
    return {"act": "inform", "count": n}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def E(scene, dataset, kind, say, expect, o=None, des=None, q=None, chk=None, tchk=None,
      extra=None):
    return {"scene": scene, "dataset": dataset, "kind": kind, "say": say, "expect": expect,
            "o": o, "des": des, "q": q, "chk": chk, "tchk": tchk, "extra": extra or {}}


def F(**kw):
    """A filter for chk/tchk: name=, color=, size='big'|'small'."""
    return kw
