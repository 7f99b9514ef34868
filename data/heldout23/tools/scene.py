"""Throwaway helper written from contracts section 1 and the README conventions only.
python tools/scene.py [--dup]  prints every scene (distance, inside, per-name orders); --dup compares with older scenes."""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCN = os.path.join(HERE, '..', 'scenes')
CONTAINERS = {'bin', 'box', 'tray', 'basket', 'bowl', 'bucket', '桶', '篮子', '盒子', '托盘', '碗', '垃圾桶'}


def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter('object'):
        d = dict(o.attrib)
        for k in ('x', 'y', 'z', 'size'):
            d[k] = float(d[k])
        d['id'] = int(d['id'])
        objs[d['id']] = d
    for d in objs.values():
        d['container'] = d['name'] in CONTAINERS
        d['in'] = None
        if not d['container']:
            for c in objs.values():
                if c['name'] in CONTAINERS and math.hypot(d['x'] - c['x'], d['y'] - c['y']) < c['size'] / 2:
                    d['in'] = c['id']
    return objs


def scene(name):
    return load(os.path.join(SCN, name + '.xml'))


def show(name):
    objs = scene(name)
    print('==', name)
    for d in objs.values():
        print(f"  {d['id']:>2} {d['name']:<10} {d['color']:<7} x={d['x']:.3f} y={d['y']:+.3f} s={d['size']:.3f} "
              f"r={math.hypot(d['x'], d['y']):.3f} z={d['z']:.4f}" + (' CONTAINER' if d['container'] else '')
              + (f" in {d['in']}" if d['in'] else ''))
    names = sorted({d['name'] for d in objs.values() if not d['container']})
    for n in names:
        loose = [d for d in objs.values() if d['name'] == n and not d['container'] and not d['in']]
        lr = sorted(loose, key=lambda d: -d['y'])
        nf = sorted(loose, key=lambda d: d['x'])
        print(f"  {n}: left->right {[d['id'] for d in lr]}  near->far {[d['id'] for d in nf]}")
    # overlaps between footprints of loose objects, containers
    L = list(objs.values())
    for i, a in enumerate(L):
        for b in L[i + 1:]:
            if a['in'] == b['id'] or b['in'] == a['id'] or (a['in'] and a['in'] == b['in']):
                continue
            if abs(a['x'] - b['x']) < (a['size'] + b['size']) / 2 and abs(a['y'] - b['y']) < (a['size'] + b['size']) / 2:
                print('  OVERLAP', a['id'], b['id'])
        if not (0.16 <= a['x'] - a['size'] / 2 and a['x'] + a['size'] / 2 <= 1.0 and -0.76 <= a['y'] - a['size'] / 2
                and a['y'] + a['size'] / 2 <= 0.74):
            print('  OFF TABLE', a['id'])
        want = 0.650 if a['container'] else round(0.625 + a['size'] / 2, 4)
        if abs(a['z'] - want) > 1e-6:
            print('  BAD Z', a['id'])


def dup():
    old = []
    for f in glob.glob('/work/main/data/*/scenes/*.xml'):
        if '/heldout23/' in f:
            continue
        for d in load(f).values():
            old.append((f, d))
    bad = 0
    for p in sorted(glob.glob(os.path.join(SCN, '*.xml'))):
        for d in load(p).values():
            for f, o in old:
                if o['name'] == d['name'] and abs(o['x'] - d['x']) <= 0.005 and abs(o['y'] - d['y']) <= 0.005:
                    print('DUP', os.path.basename(p), d['id'], d['name'], f, o['id'])
                    bad += 1
    print('dup check:', bad, 'duplicates against', len(old), 'older objects')


if __name__ == '__main__':
    for p in sorted(glob.glob(os.path.join(SCN, '*.xml'))):
        show(os.path.basename(p)[:-4])
    if '--dup' in sys.argv:
        dup()
