"""Shorthands for the hand-written tables (src/en.py, src/zh.py)."""
OBJ_SLOTS = ('Obj_location', 'Obj_color', 'Obj_size', 'Obj_name')
DES_SLOTS = ('Des_name', 'Des_location')

def obj(text, **over):
    """An object answer, given under every object slot a robot might ask (overrides per slot)."""
    d = {s: text for s in OBJ_SLOTS}
    d.update(over)
    return d

def des(text, **over):
    d = {s: text for s in DES_SLOTS}
    d.update(over)
    return d

def qty(text):
    return {'Obj_qty': text}

def A(*parts):
    out = {}
    for p in parts:
        for k, v in p.items():
            assert k not in out, k
            out[k] = v
    return out

def S(n, frm, to):
    return {'act': 'sort', 'count': n, 'from': list(frm), 'to': to}

def N(n):
    return {'act': 'inform', 'count': n}

def O(ids):
    return {'act': 'inform', 'objects': list(ids)}
