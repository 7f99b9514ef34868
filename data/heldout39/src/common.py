"""Shared helpers for the hand-written tables (src/en.py, src/zh.py)."""

SCENE = {'spice': 'scenes/spice_cupboard.xml', 'recyc': 'scenes/recycling_station.xml',
         'angler': 'scenes/angler_bench.xml', 'wenju': 'scenes/zh_wenjudian.xml',
         'huishou': 'scenes/zh_huishouzhan.xml'}

SLOT = {'q': 'Obj_qty', 'ol': 'Obj_location', 'oc': 'Obj_color', 'os': 'Obj_size',
        'on': 'Obj_name', 'dn': 'Des_name', 'dl': 'Des_location', 'l': 'location'}


def S(count, frm, to):
    return {'act': 'sort', 'count': count, 'from': sorted(frm), 'to': to}


def C(n):
    return {'act': 'inform', 'count': n}


def W(*ids):
    return {'act': 'inform', 'objects': sorted(ids)}


def E(ds, scene, say, expect, kind, chk=(), **a):
    """one episode. Answer keys: q, ol, oc, os, on, dn, dl, l; shorthands
    o = every object slot (ol/oc/os/on) not given, d = dn and dl not given,
    lq = location + Des_location + Des_name (a question about a container)."""
    ans = {}
    o = a.pop('o', None); d = a.pop('d', None); lq = a.pop('lq', None)
    for k, v in a.items():
        ans[SLOT[k]] = v
    if o is not None:
        for k in ('ol', 'oc', 'os', 'on'):
            ans.setdefault(SLOT[k], o)
    if d is not None:
        for k in ('dn', 'dl'):
            ans.setdefault(SLOT[k], d)
    if lq is not None:
        for k in ('l', 'dl', 'dn'):
            ans.setdefault(SLOT[k], lq)
    return {'dataset': ds, 'scene': SCENE[scene], 'say': say, 'answers': ans,
            'expect': expect, 'kind': kind, 'chk': list(chk)}
