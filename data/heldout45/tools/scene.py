"""Prints each h45 scene: objects, distance from the base, container it is in, per-name orders. --dup: compare with older scenes."""
import glob, math, os, sys, xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
CONT = {'basket', 'box', 'tray', 'bowl', 'bucket', 'bin', '篮子', '盒子', '托盘', '碗', '桶'}

def load(path):
    objs = {}
    for o in ET.parse(path).getroot().iter('object'):
        d = dict(o.attrib)
        for k in ('x', 'y', 'z', 'size'):
            d[k] = float(d[k])
        d['id'] = int(d['id'])
        objs[d['id']] = d
    for o in objs.values():
        o['cont'] = o['name'] in CONT
        o['in'] = None
    for o in objs.values():
        if o['cont']:
            continue
        for c in objs.values():
            if c['cont'] and math.hypot(o['x'] - c['x'], o['y'] - c['y']) < c['size'] / 2:
                o['in'] = c['id']
    return objs

def show(path):
    objs = load(path)
    print('==', os.path.basename(path))
    for o in objs.values():
        print(f"{o['id']:3d} {o['name']:10s} {o['color']:6s} x={o['x']:.3f} y={o['y']:+.3f} size={o['size']:.3f} "
              f"r={math.hypot(o['x'], o['y']):.4f} {'CONTAINER' if o['cont'] else ('in %d' % o['in'] if o['in'] else 'loose')}")
    names = sorted({o['name'] for o in objs.values() if not o['cont']})
    for n in names:
        L = [o for o in objs.values() if o['name'] == n and not o['cont'] and not o['in']]
        print(f"  {n}: L->R {[o['id'] for o in sorted(L, key=lambda o: -o['y'])]}  near->far "
              f"{[(o['id'], round(math.hypot(o['x'], o['y']), 3)) for o in sorted(L, key=lambda o: math.hypot(o['x'], o['y']))]}")
    for c in objs.values():
        if c['cont']:
            inside = [o['id'] for o in objs.values() if o['in'] == c['id']]
            clear = min([math.hypot(o['x'] - c['x'], o['y'] - c['y']) - c['size'] / 2 for o in objs.values()
                         if not o['cont'] and o['in'] != c['id']])
            print(f"  container {c['id']} {c['color']} {c['name']}: holds {inside}, nearest loose outside is {clear*1000:.0f} mm beyond its edge")

def dup():
    mine = glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml'))
    old = glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')
    olds = []
    for p in old:
        try:
            olds.append((p, load(p)))
        except Exception as e:
            print('skip', p, e)
    n = 0
    for p in mine:
        for o in load(p).values():
            for q, objs in olds:
                for u in objs.values():
                    if u['name'] == o['name'] and abs(u['x'] - o['x']) <= 0.005 and abs(u['y'] - o['y']) <= 0.005:
                        print('DUP', os.path.basename(p), o['id'], o['name'], q, u['id']); n += 1
    print(len(olds), 'older scenes compared;', n, 'duplicates')

if __name__ == '__main__':
    if '--dup' in sys.argv:
        dup()
    else:
        for p in sorted(glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml'))):
            show(p)
