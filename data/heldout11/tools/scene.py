# throwaway helper from contracts §1 + conventions: dup check, inside, orderings
import sys,glob,math,xml.etree.ElementTree as ET,collections
CONT={'basket','box','bin','bucket','tray','bowl','盒子','碗','托盘','篮子','桶','垃圾桶'}
def load(f):
    return [dict(id=int(o.get('id')),name=o.get('name'),color=o.get('color'),x=float(o.get('x')),y=float(o.get('y')),size=float(o.get('size'))) for o in ET.parse(f).getroot().iter('object')]
def inside(objs,o):
    for c in objs:
        if c['name'] in CONT and c is not o and o['name'] not in CONT and math.hypot(o['x']-c['x'],o['y']-c['y'])<c['size']/2: return c['id']
def loose(objs): return [o for o in objs if o['name'] not in CONT and inside(objs,o) is None]
def dup(mine):
    old=[f for f in glob.glob('/work/main/data/*/scenes/*.xml')+glob.glob('/work/main/data/scenes/*.xml')]
    n=0
    for f in mine:
        for o in load(f):
            for g in old:
                for p in load(g):
                    if p['name']==o['name'] and abs(p['x']-o['x'])<=.005 and abs(p['y']-o['y'])<=.005:
                        print('DUP',f,o,g); n+=1
    print('dups:',n)
if __name__=='__main__':
    fs=sys.argv[1:]
    if fs[0]=='--dup': dup(fs[1:]); sys.exit()
    for f in fs:
        objs=load(f); print('==',f)
        for o in objs:
            print(' %2d %-12s %-9s x%.3f y%+.3f s%.3f d%.3f %s'%(o['id'],o['name'],o['color'],o['x'],o['y'],o['size'],math.hypot(o['x'],o['y']),('IN %d'%inside(objs,o)) if inside(objs,o) else ('CONT' if o['name'] in CONT else '')))
        by=collections.defaultdict(list)
        for o in loose(objs): by[o['name']].append(o)
        for n,l in by.items(): print('  %s L->R:'%n,[o['id'] for o in sorted(l,key=lambda o:-o['y'])])
