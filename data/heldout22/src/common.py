"""Shared helpers for the hand-written tables of blind set 22 (src/en.py, src/zh.py).

An episode row is  E(dataset, scene, kinds, say, answers, expect, chk=None)
  scene   short name: art, fish, bath (English values), yushi, haixian (Chinese values)
  answers built with A(...): obj= goes under every object slot, des= under both destination
          slots, qty= under Obj_qty; a keyword named like a slot sets that slot alone
  expect  S(count, from, to) | N(count) | W(objects)
  chk     optional expression re-deriving the ids (evaluated by tools/build.py with s = scene)
"""

SCENES = {"art": "art_table", "fish": "fish_counter", "bath": "bath_cabinet",
          "yushi": "zh_yushi", "haixian": "zh_haixian"}

OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def A(obj=None, des=None, qty=None, **slots):
    d = {}
    if obj:
        for s in OBJ_SLOTS:
            d[s] = obj
    if des:
        for s in DES_SLOTS:
            d[s] = des
    if qty:
        d["Obj_qty"] = qty
    d.update(slots)
    return d


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": sorted(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(objs):
    return {"act": "inform", "objects": sorted(objs)}


def E(ds, scene, kinds, say, answers, expect, chk=None):
    return {"dataset": ds, "scene": scene, "kind": kinds, "say": say,
            "answers": answers, "expect": expect, "chk": chk}


NONE = {}
