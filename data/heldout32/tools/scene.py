#!/usr/bin/env python3
"""Print blind-set-32 scenes (per name, left->right, distance, inside) and check them.

    python tools/scene.py            # printout of every scene
    python tools/scene.py --dup      # no object with the same name and position (±5 mm) as in an older scene
"""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SC = os.path.join(HERE, '..', 'scenes')
CONTAINERS = {'tray', 'box', 'bucket', 'basket', 'bin', 'bowl', '托盘', '盒子', '桶', '篮子', '碗', '垃圾桶'}


def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter('object'):
        d = dict(o.attrib)
        for k in 'xyz':
            d[k] = float(d[k])
        d['size'] = float(d['size'])
        d['id'] = int(d['id'])
        objs[d['id']] = d
    for o in objs.values():
        o['container'] = o['name'] in CONTAINERS
        o['in'] = None
    for o in objs.values():
        if o['container']:
            continue
        for c in objs.values():
            if c['container'] and math.hypot(o['x'] - c['x'], o['y'] - c['y']) < c['size'] / 2:
                o['in'] = c['id']
    return objs


def printout(name, objs):
    print('==', name)
    for o in sorted(objs.values(), key=lambda o: o['id']):
        r = math.hypot(o['x'], o['y'])
        print('  %2d %-10s %-7s x=%.3f y=%+.3f size=%.3f r=%.3f %s' % (
            o['id'], o['name'], o['color'], o['x'], o['y'], o['size'], r,
            'CONTAINER' if o['container'] else ('in %d' % o['in'] if o['in'] else 'loose')))
    names = sorted({o['name'] for o in objs.values()})
    for n in names:
        g = [o for o in objs.values() if o['name'] == n and not o['container'] and not o['in']]
        if g:
            print('  %s left->right: %s' % (n, ' '.join('%d%s' % (o['id'], o['color'][0]) for o in sorted(g, key=lambda o: -o['y']))))
    # overlaps of footprints between loose objects, extent
    vals = list(objs.values())
    for i, a in enumerate(vals):
        for b in vals[i + 1:]:
            if a['container'] or b['container'] or a['in'] or b['in']:
                continue
            d = math.hypot(a['x'] - b['x'], a['y'] - b['y'])
            if d < (a['size'] + b['size']) / 2 - 0.02:
                print('  ! overlap %d %d (%.3f)' % (a['id'], b['id'], d))
        if a['x'] - a['size'] / 2 < 0.15 or a['x'] + a['size'] / 2 > 0.95 or abs(a['y']) + a['size'] / 2 > 0.72:
            print('  ! extent', a['id'])
        zexp = 0.650 if a['container'] else 0.625 + a['size'] / 2
        if abs(a['z'] - zexp) > 1e-6:
            print('  ! z', a['id'])


def dup():
    mine = {os.path.basename(p): load(p) for p in glob.glob(os.path.join(SC, '*.xml'))}
    older = glob.glob('/work/main/data/*/scenes/*.xml')
    bad = 0
    for p in older:
        for o in load(p).values():
            for sn, objs in mine.items():
                for m in objs.values():
                    if m['name'] == o['name'] and abs(m['x'] - o['x']) <= 0.005 and abs(m['y'] - o['y']) <= 0.005:
                        print('DUP', sn, m['id'], m['name'], 'vs', p, o['id'])
                        bad += 1
    print('older scenes:', len(older), 'duplicates:', bad)
    return bad


if __name__ == '__main__':
    if '--dup' in sys.argv:
        sys.exit(1 if dup() else 0)
    for p in sorted(glob.glob(os.path.join(SC, '*.xml'))):
        printout(os.path.basename(p), load(p))
