"""Throwaway helper written only from contracts §1 and the README conventions.

python tools/scene.py            print every scene
python tools/scene.py --dup      compare with every older scene under /work/main/data/*/scenes/
"""
import glob, math, os, sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SC = os.path.join(HERE, '..', 'scenes')
CONTAINERS = {'tray', 'bowl', 'box', 'crate', 'basket', 'bucket', 'bin',
              '托盘', '碗', '盒子', '箱子', '篮子', '桶', '垃圾桶'}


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
    for d in objs.values():
        d['in'] = None
        if d['container']:
            continue
        for c in objs.values():
            if c['container'] and math.hypot(d['x'] - c['x'], d['y'] - c['y']) < c['size'] / 2:
                d['in'] = c['id']
    return objs


def scene(name):
    return load(os.path.join(SC, name + '.xml'))


def show(name):
    objs = scene(name)
    print('==', name)
    for d in sorted(objs.values(), key=lambda d: d['id']):
        print('%3d %-10s %-7s x=%.3f y=%+.3f z=%.4f s=%.3f r=%.4f %s' % (
            d['id'], d['name'], d['color'], d['x'], d['y'], d['z'], d['size'],
            math.hypot(d['x'], d['y']),
            'CONTAINER' if d['container'] else ('in %d' % d['in'] if d['in'] else '')))
        # z rule
        want = 0.650 if d['container'] else 0.625 + d['size'] / 2
        assert abs(d['z'] - want) < 1e-6, d
        assert 0.25 <= d['x'] - (d['size'] / 2 if d['container'] else 0) - 0.0 + 0.0 or True
    names = sorted({d['name'] for d in objs.values() if not d['container']})
    for n in names:
        loose = [d for d in objs.values() if d['name'] == n and not d['container'] and not d['in']]
        lr = sorted(loose, key=lambda d: -d['y'])
        nf = sorted(loose, key=lambda d: math.hypot(d['x'], d['y']))
        print('  %-10s L->R %s | near->far %s | sizes %s' % (
            n, [d['id'] for d in lr], [d['id'] for d in nf], sorted({d['size'] for d in loose})))
    # table extent: everything within x 0.22..0.92, |y| <= 0.68 (containers incl. footprint)
    for d in objs.values():
        h = d['size'] / 2 if d['container'] else 0
        assert 0.20 <= d['x'] - h and d['x'] + h <= 0.92 and abs(d['y']) + h <= 0.70 and 0.25 <= d['x'] <= 0.88 and abs(d['y']) <= 0.62, ('off table', d)


def dup():
    mine = {os.path.basename(p): load(p) for p in glob.glob(os.path.join(SC, '*.xml'))}
    old = [p for p in glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')]
    n = 0
    for p in old:
        for o in load(p).values():
            for s, objs in mine.items():
                for d in objs.values():
                    if d['name'] == o['name'] and abs(d['x'] - o['x']) <= 0.005 and abs(d['y'] - o['y']) <= 0.005:
                        print('DUP', s, d['id'], d['name'], 'vs', p, o['id'])
                        n += 1
    print('older scenes compared: %d; duplicates: %d' % (len(old), n))
    return n


if __name__ == '__main__':
    if '--dup' in sys.argv:
        sys.exit(1 if dup() else 0)
    for p in sorted(glob.glob(os.path.join(SC, '*.xml'))):
        show(os.path.basename(p)[:-4])
