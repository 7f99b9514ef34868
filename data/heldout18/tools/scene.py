# throwaway: load maps, containment, dup check vs older scenes, printout
import sys, glob, math, os, xml.etree.ElementTree as ET
HERE=os.path.dirname(os.path.abspath(__file__))
CONT={"bin","basket","tray","box","bucket","bowl","篮子","桶","盒子","托盘","碗"}
def load(p):
    objs={}
    for e in ET.parse(p).getroot().iter('object'):
        d=dict(e.attrib); 
        for k in 'xyz': d[k]=float(d[k])
        d['size']=float(d['size']); d['id']=int(d['id']); objs[d['id']]=d
    for o in objs.values():
        o['cont']=o['name'] in CONT; o['in']=None
    for o in objs.values():
        if o['cont']: continue
        for c in objs.values():
            if c['cont'] and math.hypot(o['x']-c['x'],o['y']-c['y'])<c['size']/2: o['in']=c['id']
    return objs
def scene(name): return load(os.path.join(HERE,'..','scenes',name+'.xml'))
if __name__=='__main__':
    if '--dup' in sys.argv:
        old=[(p,o) for p in glob.glob('/work/main/data/*/scenes/*.xml') for o in load(p).values()]
        bad=0
        for p in glob.glob(os.path.join(HERE,'..','scenes','*.xml')):
            for o in load(p).values():
                for q,u in old:
                    if u['name']==o['name'] and abs(u['x']-o['x'])<=0.005 and abs(u['y']-o['y'])<=0.005 and abs(u['z']-o['z'])<=0.005:
                        print('DUP',os.path.basename(p),o['id'],o['name'],q,u['id']); bad+=1
        print('dups:',bad); sys.exit()
    for p in sorted(glob.glob(os.path.join(HERE,'..','scenes','*.xml'))):
        s=load(p); print('==',os.path.basename(p))
        for o in s.values():
            print(f"{o['id']:3} {o['name']:12} {o['color']:7} x={o['x']:.3f} y={o['y']:+.3f} s={o['size']:.3f} d={math.hypot(o['x'],o['y']):.4f}", 'CONT' if o['cont'] else '', f"in {o['in']}" if o['in'] else '')
