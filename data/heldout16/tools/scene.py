"""Throwaway helper written from contracts §1 and the conventions: loads a map, marks containers,
what is inside (horizontal distance < container size/2), prints orderings; --dup checks older scenes."""
import sys, glob, math, os
import xml.etree.ElementTree as ET
CONT = {'basket','box','bin','tray','bowl','bucket','篮子','盒子','桶','托盘','碗','垃圾桶','箱子'}
HERE = os.path.dirname(os.path.abspath(__file__))
def load(path):
    objs = {}
    for e in ET.parse(path).getroot().iter('object'):
        a = e.attrib
        objs[int(a['id'])] = dict(id=int(a['id']), name=a['name'], color=a['color'], x=float(a['x']), y=float(a['y']), z=float(a['z']), size=float(a['size']))
    for o in objs.values():
        o['cont'] = o['name'] in CONT
        o['in'] = None
    for o in objs.values():
        if o['cont']: continue
        for c in objs.values():
            if c['cont'] and math.hypot(o['x']-c['x'], o['y']-c['y']) < c['size']/2:
                o['in'] = c['id']
    return objs
def show(path):
    objs = load(path)
    print('==', os.path.basename(path))
    for o in objs.values():
        d = math.hypot(o['x'], o['y'])
        print(f"{o['id']:3} {o['name']:10} {o['color']:6} x={o['x']:.3f} y={o['y']:+.3f} s={o['size']:.3f} d={d:.3f} {'CONT' if o['cont'] else ''} {'in %d'%o['in'] if o['in'] else ''}")
    names = sorted({o['name'] for o in objs.values() if not o['cont']})
    for n in names:
        g = [o for o in objs.values() if o['name']==n and not o['cont'] and not o['in']]
        print(' ', n, 'L->R', [o['id'] for o in sorted(g, key=lambda o:-o['y'])], 'F->B', [o['id'] for o in sorted(g, key=lambda o:o['x'])], 'near', [o['id'] for o in sorted(g, key=lambda o:math.hypot(o['x'],o['y']))], 'sizes', sorted({o['size'] for o in g}))
    # clearance
    for c in objs.values():
        if not c['cont']: continue
        for o in objs.values():
            if o is c or o['in']==c['id']: continue
            d = math.hypot(o['x']-c['x'], o['y']-c['y'])
            if d < c['size']/2 + 0.03: print('  CLOSE', c['id'], o['id'], round(d,3))
def dup():
    mine = glob.glob(os.path.join(HERE,'..','scenes','*.xml'))
    old = glob.glob('/work/main/data/*/scenes/*.xml')
    bad = 0
    for m in mine:
        for o in load(m).values():
            for f in old:
                for p in load(f).values():
                    if p['name']==o['name'] and abs(p['x']-o['x'])<=0.005 and abs(p['y']-o['y'])<=0.005 and abs(p['z']-o['z'])<=0.005:
                        print('DUP', os.path.basename(m), o['id'], o['name'], f, p['id']); bad += 1
    print('dup check:', bad, 'duplicates')
if __name__ == '__main__':
    if sys.argv[1:] == ['--dup']: dup()
    else:
        for p in sys.argv[1:] or sorted(glob.glob(os.path.join(HERE,'..','scenes','*.xml'))): show(p)
