"""Shorthands for the hand-written episode tables (src/en.py, src/zh.py).

A row is (dataset, scene, kind, say, answers, expect[, chk]).
"""

OBJ_SLOTS = ('Obj_location', 'Obj_color', 'Obj_size', 'Obj_name')
DES_SLOTS = ('Des_name', 'Des_location')


def O(text):
    """An object answer, given under every object slot a robot might ask."""
    return {s: text for s in OBJ_SLOTS}


def D(text):
    """A destination answer, under Des_name and Des_location."""
    return {s: text for s in DES_SLOTS}


def Q(text):
    return {'Obj_qty': text}


def A(*parts, **extra):
    out = {}
    for p in parts:
        out.update(p)
    out.update(extra)
    return out


def sort(n, frm, to):
    return {'act': 'sort', 'count': n, 'from': list(frm), 'to': to}


def count(n):
    return {'act': 'inform', 'count': n}


def objs(*ids):
    return {'act': 'inform', 'objects': list(ids)}


NO = {}
