"""Prints every object of a map with distance from the base, what it is inside, and per-name
left->right and near->far orders.  --dup: objects with the name and position (±5 mm) of an
object in an older scene under /work/main/data (scene XML only)."""
import sys, os, glob, math, xml.etree.ElementTree as ET
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
from common import Scene

def show(name):
    s = Scene(name)
    print('==', name)
    for o in s.objs:
        print('%3d %-10s %-7s x%.3f y%+.3f size%.3f d%.4f %s%s' % (o.id, o.name, o.color, o.x, o.y, o.size,
              math.hypot(o.x, o.y), 'CONTAINER' if o.cont else '', ('in %d' % o.inside) if o.inside else ''))
    names = sorted({o.name for o in s.objs if not o.cont})
    for n in names:
        l = s.loose(n)
        print('  %s L->R %s  near->far %s' % (n, [o.id for o in sorted(l, key=lambda o: -o.y)],
              [(o.id, round(math.hypot(o.x, o.y), 4)) for o in sorted(l, key=lambda o: math.hypot(o.x, o.y))]))

def dup():
    mine = {}
    for f in glob.glob(os.path.join(os.path.dirname(__file__), '..', 'scenes', '*.xml')):
        mine[os.path.basename(f)] = [e for e in ET.parse(f).getroot().iter('object')]
    old = glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')
    n = 0
    for f in old:
        for e in ET.parse(f).getroot().iter('object'):
            for k, es in mine.items():
                for m in es:
                    if m.get('name') == e.get('name') and abs(float(m.get('x')) - float(e.get('x'))) <= 0.005 \
                            and abs(float(m.get('y')) - float(e.get('y'))) <= 0.005:
                        print('DUP', k, m.get('id'), m.get('name'), f); n += 1
    print('old scenes:', len(old), 'duplicates:', n)

if __name__ == '__main__':
    if '--dup' in sys.argv:
        dup()
    else:
        for n in (sys.argv[1:] or ['bar_counter', 'parcel_counter', 'bike_stand', 'zh_jiuba', 'zh_zhuoyou']):
            show(n)
