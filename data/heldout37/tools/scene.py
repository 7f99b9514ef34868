"""Prints each map of set 37: objects, distance from the base, what is inside what, per-name orders,
overlaps between objects, and (--dup) objects with the name and position (+-5 mm) of an older scene."""
import glob, math, os, sys
import xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
CONT = {'tray', 'box', 'basket', 'bowl', 'bucket', 'bin', '托盘', '盒子', '篮子', '碗', '桶', '垃圾桶'}

def load(path):
    objs = []
    for o in ET.parse(path).getroot().iter('object'):
        objs.append(dict(id=int(o.get('id')), name=o.get('name'), color=o.get('color'), x=float(o.get('x')),
                         y=float(o.get('y')), z=float(o.get('z')), size=float(o.get('size'))))
    return objs

def inside(objs):
    res = {}
    for o in objs:
        if o['name'] in CONT:
            continue
        for c in objs:
            if c['name'] in CONT and math.hypot(o['x'] - c['x'], o['y'] - c['y']) < c['size'] / 2:
                res[o['id']] = c['id']
    return res

def show(path):
    objs = load(path); ins = inside(objs)
    print('==', os.path.basename(path))
    for o in objs:
        d = math.hypot(o['x'], o['y'])
        tag = 'CONTAINER' if o['name'] in CONT else ('in %d' % ins[o['id']] if o['id'] in ins else 'loose')
        print('%3d %-10s %-7s x=%.3f y=%+.3f size=%.3f d=%.3f %s' % (o['id'], o['name'], o['color'], o['x'], o['y'], o['size'], d, tag))
        if o['name'] not in CONT:
            assert abs(o['z'] - (0.625 + o['size'] / 2)) < 1e-6, o
        else:
            assert abs(o['z'] - 0.650) < 1e-6, o
    names = sorted({o['name'] for o in objs if o['name'] not in CONT})
    for n in names:
        L = [o for o in objs if o['name'] == n and o['id'] not in ins]
        print('  %s left->right: %s' % (n, ' '.join('%d%s' % (o['id'], o['color'][0]) for o in sorted(L, key=lambda o: -o['y']))))
    # physical overlaps between loose objects / containers (footprint circles)
    for i, a in enumerate(objs):
        for b in objs[i + 1:]:
            if a['id'] in ins or b['id'] in ins:
                continue
            dd = math.hypot(a['x'] - b['x'], a['y'] - b['y'])
            if dd < (a['size'] + b['size']) / 2:
                print('  OVERLAP', a['id'], b['id'], round(dd, 3))
    for o in objs:
        r = o['size'] / 2
        if not (0.24 <= o['x'] <= 0.86 and -0.62 <= o['y'] <= 0.62):
            print('  OUTSIDE', o['id'])

def dup(paths):
    mine = {os.path.abspath(p) for p in paths}
    older = [p for p in glob.glob('/work/main/data/*/scenes/*.xml')]
    n = 0
    for p in paths:
        for o in load(p):
            for q in older:
                for r in load(q):
                    if r['name'] == o['name'] and abs(r['x'] - o['x']) <= 0.005 and abs(r['y'] - o['y']) <= 0.005:
                        print('DUP', os.path.basename(p), o['id'], o['name'], '=', q, r['id']); n += 1
    print('dup check:', n, 'duplicates against', len(older), 'older scenes')

if __name__ == '__main__':
    paths = sorted(glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml')))
    if '--dup' in sys.argv:
        dup(paths)
    else:
        for p in paths:
            show(p)
