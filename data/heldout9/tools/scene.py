"""Throwaway helper (contracts §1 + conventions only): loads a map, prints orderings, size classes,
inside; --dup checks name+position (±5 mm) against all older scenes."""
import sys, os, glob, math
import xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
CONT = {'box', 'bowl', 'bucket', 'basket', 'tray', 'bin', '盒子', '桶', '托盘', '篮子', '碗'}

class Scene:
    def __init__(self, path):
        self.objs = {}
        for o in ET.parse(path).getroot().iter('object'):
            d = dict(o.attrib)
            for k in 'xyz':
                d[k] = float(d[k])
            d['size'] = float(d['size']); d['id'] = int(d['id'])
            self.objs[d['id']] = d
        self.cont = [i for i, o in self.objs.items() if o['name'] in CONT]
        self.inside = {}
        for i, o in self.objs.items():
            if i in self.cont: continue
            for c in self.cont:
                co = self.objs[c]
                if math.hypot(o['x'] - co['x'], o['y'] - co['y']) < co['size'] / 2:
                    self.inside[i] = c
        self.loose = [i for i in self.objs if i not in self.cont and i not in self.inside]
    def big_small(self, i):
        o = self.objs[i]
        sizes = sorted({p['size'] for p in self.objs.values() if p['name'] == o['name']})
        if len(sizes) < 2: return None
        mid = (sizes[0] + sizes[-1]) / 2
        return 'big' if o['size'] > mid else 'small'
    def dist(self, i):
        o = self.objs[i]; return math.hypot(o['x'], o['y'])

def show(path):
    s = Scene(path)
    print('==', os.path.basename(path))
    names = sorted({s.objs[i]['name'] for i in s.objs})
    for n in names:
        ids = [i for i in s.objs if s.objs[i]['name'] == n]
        for i in sorted(ids, key=lambda i: -s.objs[i]['y']):
            o = s.objs[i]
            tag = 'CONT' if i in s.cont else ('in %d' % s.inside[i] if i in s.inside else 'loose')
            print('  %-12s id%-3d %-7s x%.3f y%+.3f size%.3f d%.3f %-5s %s' % (n, i, o['color'], o['x'], o['y'],
                  o['size'], s.dist(i), s.big_small(i) or '-', tag))
    print('  loose left->right:', sorted(s.loose, key=lambda i: -s.objs[i]['y']))
    print('  loose by nearest:', [(i, round(s.dist(i), 3)) for i in sorted(s.loose, key=s.dist)])
    for c in s.cont:
        co = s.objs[c]
        near = min(math.hypot(s.objs[i]['x'] - co['x'], s.objs[i]['y'] - co['y']) for i in s.loose)
        print('  container %d %s %s: contains %s, nearest loose %.3f (radius %.3f)' % (
            c, co['color'], co['name'], [i for i in s.inside if s.inside[i] == c], near, co['size'] / 2))

def dup():
    mine = glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml'))
    old = glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')
    olds = [(p, Scene(p)) for p in old]
    for p in mine:
        s = Scene(p); n = 0
        for o in s.objs.values():
            for q, t in olds:
                for u in t.objs.values():
                    if u['name'] == o['name'] and abs(u['x'] - o['x']) <= 0.005 and abs(u['y'] - o['y']) <= 0.005:
                        n += 1; print('  DUP', os.path.basename(p), o['id'], o['name'], q)
        print(os.path.basename(p), 'duplicates:', n)

if __name__ == '__main__':
    if sys.argv[1:] == ['--dup']:
        dup()
    else:
        for p in sys.argv[1:] or sorted(glob.glob(os.path.join(HERE, '..', 'scenes', '*.xml'))):
            show(p)
