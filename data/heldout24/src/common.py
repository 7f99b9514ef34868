"""Shorthand for the hand-written tables of blind set 24 (src/en.py, src/zh.py).

Each episode is a tuple  (dataset, scene, say, answers, expect, kind[, chk])

- scene: F flower_bench, S stationery_shop, C camp_table, B zh_bingqilin, H zh_huadian
- answers: built with O() (one object answer under every object slot a robot might ask),
  D() (one destination answer under Des_name and Des_location), Q() (Obj_qty), joined with |
- expect: S(count, from, to) sort; N(count) how-many; W(ids) what/where
- chk: optional list of expressions re-derived by tools/build.py from the coordinates:
    ("left"|"right"|"front"|"back"|"near"|"far", name, attrs, expected_id)
    ("mid", name, attrs, expected_id)            median by y, group must be odd
    ("even", name, attrs, None)                  the group must be even (no middle)
    ("L", k, name, attrs, expected_id)           k-th from the left (largest y first)
    ("R", k, name, attrs, expected_id)           k-th from the right
    ("rowR"|"rowL"|"rowmid", row, None, {}, id)  row counted from the front (1 = front)
  attrs: {"color": ..., "size": "big"|"small"} over loose objects only.
"""

SCENES = {
    "F": "scenes/flower_bench.xml",
    "S": "scenes/stationery_shop.xml",
    "C": "scenes/camp_table.xml",
    "B": "scenes/zh_bingqilin.xml",
    "H": "scenes/zh_huadian.xml",
}

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def O(text):
    return {s: text for s in OBJ_SLOTS}


def D(text):
    return {s: text for s in DES_SLOTS}


def Q(text):
    return {"Obj_qty": text}


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


NONE = {}
