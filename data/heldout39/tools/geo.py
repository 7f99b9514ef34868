"""Throwaway geometry helpers, written only from contracts section 1 and the conventions of
heldout21/eval README (robot frame: left = larger y, front = smaller x)."""
import math, os, glob
import xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
SCN = os.path.join(HERE, '..', 'scenes')
CONT = {'basket', 'box', 'bin', 'tray', 'bowl', 'bucket',
        '篮子', '盒子', '垃圾桶', '托盘', '碗', '桶'}


class O:
    def __init__(s, e):
        s.id = int(e.get('id')); s.name = e.get('name'); s.color = e.get('color')
        s.x = float(e.get('x')); s.y = float(e.get('y')); s.z = float(e.get('z'))
        s.size = float(e.get('size')); s.cont = s.name in CONT; s.inside = None

    def __repr__(s):
        return '%d:%s/%s' % (s.id, s.color, s.name)


def load(name):
    path = name if name.endswith('.xml') else os.path.join(SCN, name + '.xml')
    objs = {}
    for e in ET.parse(path).getroot().iter('object'):
        o = O(e); objs[o.id] = o
    for o in objs.values():
        if o.cont: continue
        for c in objs.values():
            if c.cont and math.hypot(o.x - c.x, o.y - c.y) < c.size / 2:
                o.inside = c.id
    return objs


def loose(objs):
    return [o for o in objs.values() if not o.cont and o.inside is None]


def dist(o): return math.hypot(o.x, o.y)


def gap(a, b): return math.hypot(a.x - b.x, a.y - b.y) - a.size / 2 - b.size / 2


DIRS = {'behind': (1, 0), 'front': (-1, 0), 'left': (0, 1), 'right': (0, -1)}


def angle(lm, o, d):
    """angle (deg) between direction d from landmark lm and the vector lm->o"""
    dx, dy = o.x - lm.x, o.y - lm.y
    ux, uy = DIRS[d]
    c = (dx * ux + dy * uy) / math.hypot(dx, dy)
    return math.degrees(math.acos(max(-1, min(1, c))))


def rel_dir(cands, lm, d):
    """the one candidate in the 90-degree cone d of landmark lm; clean = it is within 25 deg and
    at most 0.15 m away (surface gap), every other candidate at least 55 deg off; else None"""
    cs = [o for o in cands if o is not lm]
    core = [o for o in cs if angle(lm, o, d) <= 25 and gap(lm, o) <= 0.15]
    near = [o for o in cs if angle(lm, o, d) < 55]
    if len(core) == 1 and len(near) == 1:
        return core[0]
    return None


def rel_next(cands, lm):
    """the one candidate next to lm: gap <= 0.10 m, every other candidate gap >= 0.15 m"""
    cs = [o for o in cands if o is not lm]
    a = [o for o in cs if gap(lm, o) <= 0.10]
    b = [o for o in cs if gap(lm, o) < 0.15]
    if len(a) == 1 and len(b) == 1:
        return a[0]
    return None


def groups(objs):
    L = loose(objs)
    g = {'*': L}
    for o in L:
        g.setdefault(o.name, []).append(o)
        g.setdefault('c:' + o.color, []).append(o)
        g.setdefault(o.color + ' ' + o.name, []).append(o)
    return g
