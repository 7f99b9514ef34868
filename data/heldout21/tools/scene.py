# throwaway: reads contracts §1 maps; prints per-name orderings, inside, distances; --dup checks older scenes
import sys, glob, math, xml.etree.ElementTree as ET
CONT = {'basket','box','bin','tray','bowl','bucket','篮子','盒子','垃圾桶','托盘','碗','桶'}
def load(p):
    r = ET.parse(p).getroot(); out = {}
    for e in r.iter('object'):
        a = e.attrib; out[int(a['id'])] = dict(id=int(a['id']), name=a['name'], color=a['color'], x=float(a['x']), y=float(a['y']), z=float(a['z']), size=float(a['size']))
    return out
def container_of(objs, o):
    for c in objs.values():
        if c['name'] in CONT and c['id'] != o['id'] and math.hypot(c['x']-o['x'], c['y']-o['y']) < c['size']/2:
            return c['id']
    return None
def loose(objs):
    return {i: o for i, o in objs.items() if o['name'] not in CONT and container_of(objs, o) is None}
def show(p):
    objs = load(p); L = loose(objs)
    print('==', p)
    for o in objs.values():
        if o['name'] in CONT: continue
        c = container_of(objs, o)
        print(f"  {o['id']:2} {o['name']:14} {o['color']:7} x{o['x']:.3f} y{o['y']:+.3f} s{o['size']:.3f} d{math.hypot(o['x'],o['y']):.3f}" + (f"  IN {c}" if c else ''))
    for o in objs.values():
        if o['name'] in CONT: print(f"  C{o['id']:2} {o['name']} {o['color']} x{o['x']} y{o['y']} s{o['size']}")
    names = sorted({o['name'] for o in L.values()})
    for n in names:
        g = [o for o in L.values() if o['name'] == n]
        print('  ', n, 'L->R', [o['id'] for o in sorted(g, key=lambda o: -o['y'])], 'near->far', [o['id'] for o in sorted(g, key=lambda o: math.hypot(o['x'], o['y']))])
if __name__ == '__main__':
    if '--dup' in sys.argv:
        old = [f for f in glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')]
        olds = [(f, o) for f in old for o in load(f).values()]
        bad = 0
        for p in sorted(glob.glob('scenes/*.xml')):
            for o in load(p).values():
                for f, q in olds:
                    if q['name'] == o['name'] and abs(q['x']-o['x']) <= 0.005 and abs(q['y']-o['y']) <= 0.005 and abs(q['z']-o['z']) <= 0.005:
                        print('DUP', p, o['id'], o['name'], f, q['id']); bad += 1
        print('dups:', bad)
    else:
        for p in sys.argv[1:]: show(p)
