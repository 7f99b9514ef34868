"""Shared helpers for the hand-written tables of blind set 23."""

OBJ_SLOTS = ('Obj_location', 'Obj_color', 'Obj_size', 'Obj_name')
DES_SLOTS = ('Des_name', 'Des_location')

SCENES = {'B': 'bolt_counter', 'SR': 'spice_rack', 'SB': 'sushi_bar', 'X': 'zh_xiyifang', 'W': 'zh_wujinpu'}


def O(text):
    """An object answer, given under every object slot a robot might ask."""
    return {s: text for s in OBJ_SLOTS}


def D(text):
    """A destination answer, given under both destination slots."""
    return {s: text for s in DES_SLOTS}


def Q(text):
    return {'Obj_qty': text}


def A(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


def S(n, frm, to):
    return {'act': 'sort', 'count': n, 'from': sorted(frm), 'to': to}


def N(n):
    return {'act': 'inform', 'count': n}


def W(*ids):
    return {'act': 'inform', 'objects': sorted(ids)}


def R(a, b):
    return list(range(a, b + 1))


def E(ds, sc, say, ans, exp, kind, chk=''):
    return {'dataset': ds, 'sc': sc, 'say': say, 'answers': ans, 'expect': exp, 'kind': kind, 'chk': chk}
