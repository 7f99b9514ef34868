"""Prints a scene: objects, inside, per-name orders, distances, landmark relations.
   python tools/scene.py NAME        python tools/scene.py --dup"""
import sys, math, glob, os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from geo import *


def show(name):
    objs = load(name)
    print('==', name)
    for o in objs.values():
        ins = (' IN %d' % o.inside) if o.inside else ''
        print('%3d %-10s %-7s x=%.3f y=% .3f size=%.3f d=%.3f%s%s' % (
            o.id, o.name, o.color, o.x, o.y, o.size, dist(o), ' CONT' if o.cont else '', ins))
    L = loose(objs)
    names = sorted(set(o.name for o in L))
    for n in names:
        g = [o for o in L if o.name == n]
        print('  %s left->right: %s ; near->far: %s' % (n,
              [o.id for o in sorted(g, key=lambda o: -o.y)],
              ['%d(%.3f)' % (o.id, dist(o)) for o in sorted(g, key=dist)]))
    print(' landmark relations (loose, non-container; clean = target <=35deg, rest >=55deg):')
    for lm in L:
        for d in DIRS:
            inn = [o for o in L if o is not lm and angle(lm, o, d) < 45]
            near = [o for o in L if o is not lm and angle(lm, o, d) < 55]
            core = [o for o in L if o is not lm and angle(lm, o, d) <= 35]
            conts = [c for c in objs.values() if c.cont and angle(lm, c, d) < 55]
            if len(inn) == 1 and len(near) == 1 and len(core) == 1:
                print('   CLEAN %s %s -> %s (conts in 55deg: %s)' % (d, lm, inn[0], conts))
        nx = sorted([(gap(lm, o), o) for o in L if o is not lm], key=lambda t: t[0])
        nxt = [o for g, o in nx if g <= 0.12]
        if len(nxt) == 1 and (len(nx) < 2 or nx[1][0] > 0.16):
            print('   CLEAN next-to %s -> %s (gap %.3f, next %.3f)' % (lm, nxt[0], nx[0][0], nx[1][0]))
        print('   %s next(gap): %s' % (lm, ', '.join('%d:%.3f' % (o.id, g) for g, o in nx[:5])))


def dup():
    mine = {}
    for f in glob.glob(os.path.join(SCN, '*.xml')):
        mine[os.path.basename(f)] = load(f)
    old = glob.glob('/work/main/data/*/scenes/*.xml') + glob.glob('/work/main/data/scenes/*.xml')
    bad = 0
    for f in old:
        try:
            oo = load(f)
        except Exception as e:
            print('skip', f, e); continue
        for m, objs in mine.items():
            for a in objs.values():
                for b in oo.values():
                    if a.name == b.name and abs(a.x - b.x) <= .005 and abs(a.y - b.y) <= .005:
                        print('DUP', m, a, f, b); bad += 1
    print('dup check over %d old scenes: %d duplicates' % (len(old), bad))


if __name__ == '__main__':
    if sys.argv[1] == '--menu':
        pass
    elif sys.argv[1] == '--dup':
        dup()
    else:
        for n in sys.argv[1:]:
            show(n)


def menu(name):
    objs = load(name)
    G = groups(objs)
    print('== landmark menu', name)
    for lm in objs.values():
        if lm.inside: continue
        for gk, gv in G.items():
            if len(gv) < 2: continue
            for d in DIRS:
                t = rel_dir(gv, lm, d)
                if t: print('  [%s] %s of %s -> %s' % (gk, d, lm, t))
            t = rel_next(gv, lm)
            if t: print('  [%s] next-to %s -> %s' % (gk, lm, t))


if __name__ == '__main__' and len(sys.argv) > 2 and sys.argv[1] == '--menu':
    for n in sys.argv[2:]:
        menu(n)
