# throwaway helper from contracts §1 + conventions: load maps, containment, orderings, dup check
import glob, math, os, sys, xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
CONT = {'bucket','basket','box','tray','bin','bowl','桶','盒子','篮子','托盘','碗'}
def load(path):
    objs = {}
    for e in ET.parse(path).getroot().iter('object'):
        o = {k: e.get(k) for k in ('name','color','shape')}
        for k in ('x','y','z','size'): o[k] = float(e.get(k))
        o['id'] = int(e.get('id')); objs[o['id']] = o
    for o in objs.values():
        o['cont'] = o['name'] in CONT; o['in'] = None
    for o in objs.values():
        if o['cont']: continue
        for c in objs.values():
            if c['cont'] and math.hypot(o['x']-c['x'], o['y']-c['y']) < c['size']/2: o['in'] = c['id']
    return objs
def scene(name): return load(os.path.join(HERE, '..', 'scenes', name + '.xml'))
def dist(o): return math.hypot(o['x'], o['y'])
if __name__ == '__main__':
    if '--dup' in sys.argv:
        old = [p for p in glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')]
        bad = 0
        for p in glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml')):
            mine = load(p)
            for q in old:
                for a in load(q).values():
                    for b in mine.values():
                        if a['name']==b['name'] and abs(a['x']-b['x'])<=0.005 and abs(a['y']-b['y'])<=0.005:
                            print('DUP', os.path.basename(p), b['id'], b['name'], q); bad += 1
        print('dups:', bad); sys.exit()
    for p in sorted(glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml'))):
        objs = load(p); print('==', os.path.basename(p))
        for o in objs.values():
            print(f"  {o['id']:2} {o['name']:8} {o['color']:7} x{o['x']:.3f} y{o['y']:+.3f} s{o['size']:.3f} d{dist(o):.3f}", 'CONT' if o['cont'] else '', f"in {o['in']}" if o['in'] else '')
