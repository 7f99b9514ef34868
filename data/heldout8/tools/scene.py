"""Throwaway helper (written from contracts §1 and the conventions only): loads a map and
prints orderings, size classes, what is inside a container; --dup compares with older scenes."""
import sys, os, glob, math, xml.etree.ElementTree as ET
CONT = {'box', 'basket', 'bin', 'tray', 'bowl', 'bucket', '盒子', '篮子', '托盘', '碗', '桶', '垃圾桶'}

def load(path):
    objs = []
    for e in ET.parse(path).getroot().iter('object'):
        d = dict(e.attrib)
        for k in ('x', 'y', 'z', 'size'):
            d[k] = float(d[k])
        d['id'] = int(d['id'])
        objs.append(d)
    conts = [o for o in objs if o['name'] in CONT]
    for o in objs:
        o['cont'] = o['name'] in CONT
        o['in'] = None
        if not o['cont']:
            for c in conts:
                if math.hypot(o['x'] - c['x'], o['y'] - c['y']) < c['size'] / 2:
                    o['in'] = c['id']
        o['d'] = math.hypot(o['x'], o['y'])
    # size classes, relative within a name (larger half vs smaller half of the range)
    for n in {o['name'] for o in objs if not o['cont']}:
        g = [o for o in objs if o['name'] == n and not o['cont']]
        lo, hi = min(o['size'] for o in g), max(o['size'] for o in g)
        for o in g:
            o['cls'] = None if hi == lo else ('big' if o['size'] > (lo + hi) / 2 else 'small')
    return objs

def show(path):
    objs = load(path)
    print('==', os.path.basename(path))
    for o in sorted(objs, key=lambda o: o['id']):
        print(f"{o['id']:3} {o['name']:10} {o['color']:7} x{o['x']:.3f} y{o['y']:+.3f} s{o['size']:.3f} "
              f"d{o['d']:.3f} {o.get('cls') or '':5} {'CONT' if o['cont'] else ''}{'in ' + str(o['in']) if o['in'] else ''}")
    loose = [o for o in objs if not o['cont'] and not o['in']]
    print('left->right:', [o['id'] for o in sorted(loose, key=lambda o: -o['y'])])
    print('front->back:', [o['id'] for o in sorted(loose, key=lambda o: o['x'])])
    print('nearest:', [(o['id'], round(o['d'], 3)) for o in sorted(loose, key=lambda o: o['d'])])
    cs = [o for o in objs if o['cont']]
    print('containers L->R:', [(c['id'], c['name'], c['color']) for c in sorted(cs, key=lambda o: -o['y'])])
    print('containers F->B:', [(c['id'], c['name'], c['color']) for c in sorted(cs, key=lambda o: o['x'])])
    for c in cs:
        clear = min((math.hypot(o['x'] - c['x'], o['y'] - c['y']) - c['size'] / 2 for o in objs
                     if not o['cont'] and o['in'] != c['id']), default=None)
        print(f"  {c['id']} {c['name']} holds {[o['id'] for o in objs if o['in'] == c['id']]} clearance {clear:.3f}")

def dup(path):
    new = load(path)
    hits = []
    for old in glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml'):
        for o in load(old):
            for n in new:
                if n['name'] == o['name'] and abs(n['x'] - o['x']) < 0.005 and abs(n['y'] - o['y']) < 0.005:
                    hits.append((n['id'], n['name'], old))
    print(os.path.basename(path), 'same name+position as an older scene:', hits)

if __name__ == '__main__':
    for p in sys.argv[1:]:
        if p == '--dup':
            continue
        (dup if '--dup' in sys.argv else show)(p)
