"""Helpers shared by the hand-written tables: answer spreading, expects, and a tiny scene model
written only from contracts §1 and the README's conventions (for the re-derivation checks)."""
import math, os, xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE_DIR = os.path.join(HERE, '..', 'scenes')
CONTAINERS = {'bucket', 'tray', 'bowl', 'box', 'basket', 'bin', '桶', '托盘', '碗', '盒子', '篮子', '垃圾桶'}
OBJ_SLOTS = ('Obj_location', 'Obj_color', 'Obj_size', 'Obj_name')
DES_SLOTS = ('Des_name', 'Des_location')

EPISODES = []


def A(o=None, d=None, q=None, loc=None, **extra):
    """Answers: `o` is said under every object slot, `d` under both destination slots,
    `q` under Obj_qty, `loc` under location; keyword overrides win."""
    a = {}
    if o is not None:
        for s in OBJ_SLOTS:
            a[s] = o
    if d is not None:
        for s in DES_SLOTS:
            a[s] = d
    if q is not None:
        a['Obj_qty'] = q
    if loc is not None:
        a['location'] = loc
    a.update(extra)
    return a


def sort(count, frm, to):
    return {'act': 'sort', 'count': count, 'from': list(frm), 'to': to}


def cnt(n):
    return {'act': 'inform', 'count': n}


def objs(ids):
    return {'act': 'inform', 'objects': list(ids)}


def E(ds, scene, say, answers, expect, kind, chk=None):
    EPISODES.append(dict(ds=ds, scene=scene, say=say, answers=answers, expect=expect, kind=kind, chk=chk))


class Obj:
    def __init__(self, e):
        self.id = int(e.get('id'))
        self.name = e.get('name')
        self.color = e.get('color')
        self.x = float(e.get('x'))
        self.y = float(e.get('y'))
        self.size = float(e.get('size'))
        self.cont = self.name in CONTAINERS
        self.inside = None


class Scene:
    def __init__(self, name):
        self.name = name
        root = ET.parse(os.path.join(SCENE_DIR, name + '.xml')).getroot()
        self.objs = [Obj(e) for e in root.iter('object')]
        self.by = {o.id: o for o in self.objs}
        for o in self.objs:
            if o.cont:
                continue
            for c in self.objs:
                if c.cont and math.hypot(o.x - c.x, o.y - c.y) < c.size / 2:
                    o.inside = c.id

    def loose(self, name=None, color=None, size=None, row=None):
        out = [o for o in self.objs if not o.cont and o.inside is None]
        if name:
            out = [o for o in out if o.name == name]
        if color:
            out = [o for o in out if o.color == color]
        if row is not None:
            out = [o for o in out if abs(o.x - row) < 0.005]
        if size:
            ss = [o.size for o in self.objs if not o.cont and o.name == name]
            mid = (max(ss) + min(ss)) / 2
            assert max(ss) - min(ss) > 0.02, 'one size only: ' + name
            out = [o for o in out if (o.size > mid) == (size == 'big')]
        return out

    def conts(self, name=None, color=None):
        out = [o for o in self.objs if o.cont]
        if name:
            out = [o for o in out if o.name == name]
        if color:
            out = [o for o in out if o.color == color]
        return out


KEYS = {
    'left': lambda o: -o.y, 'right': lambda o: o.y,
    'front': lambda o: o.x, 'back': lambda o: -o.x,
    'near': lambda o: math.hypot(o.x, o.y), 'far': lambda o: -math.hypot(o.x, o.y),
}


def rank(cands, how, k=1):
    """k-th (1-based) candidate by `how`; refuses ties (< 11 mm) with a neighbour."""
    key = KEYS[how]
    s = sorted(cands, key=key)
    assert len(s) >= k, 'too few candidates'
    v = key(s[k - 1])
    for j in (k - 2, k):
        if 0 <= j < len(s):
            assert abs(key(s[j]) - v) >= 0.011, 'tie %s %d: %.4f vs %.4f' % (how, k, v, key(s[j]))
    return s[k - 1].id


def middle(cands):
    """median by y of an odd group; refuses even groups and near-ties."""
    assert len(cands) % 2 == 1, 'even middle (%d)' % len(cands)
    s = sorted(cands, key=lambda o: -o.y)
    m = len(s) // 2
    for j in (m - 1, m + 1):
        assert abs(s[j].y - s[m].y) >= 0.011
    return s[m].id


def ids(objs_):
    return sorted(o.id for o in objs_)
