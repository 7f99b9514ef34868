"""Helpers for the hand-written tables of blind set 32.

A row is (dataset, scene, kinds, say, answers, expect[, check]).
  answers: A(o=..., d=..., q=..., L=..., **per-slot overrides)
    o -> Obj_location, Obj_color, Obj_size, Obj_name   (object answers, all the same text)
    d -> Des_name, Des_location                        (destination answers)
    q -> Obj_qty, L -> location (asking topic)
  expect: S(count, from, to) | N(count) | W(ids)
  check (re-derived by tools/build.py from the scene):
    ('left'|'right'|'front'|'back'|'near'|'far'|'big'|'small', n, {filters})  n-th in that order among loose objects
    ('mid', {filters})        median by y of an odd loose group
    ('set', {filters})        `from` = every loose object that fits
    ('count', {filters}, where)  N equals the number fitting ('loose', 'all' or a container id)
    ('where', {filters})      W = every object that fits, loose or inside
"""
OBJ = ('Obj_location', 'Obj_color', 'Obj_size', 'Obj_name')
DES = ('Des_name', 'Des_location')


def A(o=None, d=None, q=None, L=None, **kw):
    r = {}
    if q is not None:
        r['Obj_qty'] = q
    if o is not None:
        for s in OBJ:
            r[s] = o
    if d is not None:
        for s in DES:
            r[s] = d
    if L is not None:
        r['location'] = L
    r.update(kw)
    return r


def S(n, frm, to):
    return {'act': 'sort', 'count': n, 'from': list(frm), 'to': to}


def N(n):
    return {'act': 'inform', 'count': n}


def W(ids):
    return {'act': 'inform', 'objects': list(ids)}


NONE = {}
