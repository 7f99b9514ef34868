"""Helpers for the hand-written tables of blind set 37."""
OBJ_SLOTS = ('Obj_location', 'Obj_color', 'Obj_size', 'Obj_name')
DES_SLOTS = ('Des_name', 'Des_location')


def O(text, **per_slot):
    """An object answer under every object slot (per_slot overrides one slot with its own wording)."""
    d = {s: text for s in OBJ_SLOTS}
    for k, v in per_slot.items():
        d['Obj_' + k] = v
    return d


def D(text, **per_slot):
    """A destination answer under both destination slots."""
    d = {s: text for s in DES_SLOTS}
    for k, v in per_slot.items():
        d['Des_' + k] = v
    return d


def Q(text):
    return {'Obj_qty': text}


def L(text):
    return {'location': text}


def A(*parts):
    out = {}
    for p in parts:
        out.update(p)
    return out


def S(count, frm, to):
    return {'act': 'sort', 'count': count, 'from': list(frm), 'to': to}


def N(count):
    return {'act': 'inform', 'count': count}


def W(objs):
    return {'act': 'inform', 'objects': list(objs)}


def E(ds, scene, kind, say, answers, expect, chk=None):
    return dict(ds=ds, scene=scene, kind=kind, say=say, answers=answers, expect=expect, chk=chk)
