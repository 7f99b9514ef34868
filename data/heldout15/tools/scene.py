# throwaway: prints orderings, containment, duplicates vs older scenes (from contracts §1 only)
import sys,glob,math,xml.etree.ElementTree as ET,os
CONT={'basket','box','bin','tray','bowl','bucket','篮子','盒子','箱子','桶','托盘','碗'}
def load(p):
  return [dict(id=int(o.get('id')),name=o.get('name'),color=o.get('color'),x=float(o.get('x')),y=float(o.get('y')),size=float(o.get('size'))) for o in ET.parse(p).getroot().iter('object')]
def inside(objs):
  cs=[o for o in objs if o['name'] in CONT]; r={}
  for o in objs:
    if o['name'] in CONT: continue
    for c in cs:
      if math.hypot(o['x']-c['x'],o['y']-c['y'])<c['size']/2: r[o['id']]=c['id']
  return r
if __name__=='__main__':
  if sys.argv[1]=='--dup':
    old=[(p,o) for p in glob.glob('/work/main/data/*/scenes/*.xml') for o in load(p)]
    for p in sorted(glob.glob(os.path.join(os.path.dirname(__file__),'..','scenes','*.xml'))):
      for o in load(p):
        for q,u in old:
          if u['name']==o['name'] and abs(u['x']-o['x'])<=0.005 and abs(u['y']-o['y'])<=0.005: print('DUP',p,o,q)
    print('dup check done'); sys.exit()
  for p in sys.argv[1:]:
    objs=load(p); ins=inside(objs); print('==',p)
    for o in objs:
      print(f"{o['id']:3} {o['name']:8} {o['color']:7} x{o['x']:.2f} y{o['y']:+.2f} s{o['size']:.3f} d{math.hypot(o['x'],o['y']):.3f}", 'in %d'%ins[o['id']] if o['id'] in ins else ('CONT' if o['name'] in CONT else ''))
    names={o['name'] for o in objs}
    for n in sorted(names):
      g=[o for o in objs if o['name']==n and o['id'] not in ins]
      print(n,'L->R',[o['id'] for o in sorted(g,key=lambda o:-o['y'])],'near',[o['id'] for o in sorted(g,key=lambda o:math.hypot(o['x'],o['y']))])
