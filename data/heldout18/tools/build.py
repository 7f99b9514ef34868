# throwaway: turns src/en.py, src/zh.py tables into JSONL and checks them against the scenes
import sys, os, json, math, importlib.util
HERE=os.path.dirname(os.path.abspath(__file__)); ROOT=os.path.join(HERE,'..')
sys.path.insert(0,HERE)
from scene import scene
SC={'SR':'sports_room','BS':'bath_shelf','CL':'chem_lab','ZT':'zh_tiyu','ZH':'zh_huaxue'}
class Tie(Exception): pass
def mk(s):
    loose=lambda: [o for o in s.values() if not o['cont'] and o['in'] is None]
    def L(name=None,color=None,size=None,row=None):
        r=[o for o in loose() if (name is None or o['name']==name) and (color is None or o['color']==color) and (row is None or abs(o['x']-row)<0.005)]
        if size:
            names={o['name'] for o in r}
            out=[]
            for o in r:
                ss=[u['size'] for u in loose()+[u for u in s.values() if u['in']] if u['name']==o['name']]
                mid=(max(ss)+min(ss))/2
                assert max(ss)-min(ss)>0.02, 'one-size name called big/small'
                if (size=='big')==(o['size']>mid): out.append(o)
            r=out
        return [o['id'] for o in r]
    def ext(ids,key,rev):
        v=sorted(ids,key=lambda i:key(s[i]),reverse=rev)
        if len(v)>1 and abs(key(s[v[0]])-key(s[v[1]]))<0.011: raise Tie(ids)
        return [v[0]]
    env=dict(L=L,s=s,
      left=lambda ids:ext(ids,lambda o:o['y'],True), right=lambda ids:ext(ids,lambda o:o['y'],False),
      front=lambda ids:ext(ids,lambda o:o['x'],False), back=lambda ids:ext(ids,lambda o:o['x'],True),
      near=lambda ids:ext(ids,lambda o:math.hypot(o['x'],o['y']),False),
      nthl=lambda ids,k:[sorted(ids,key=lambda i:-s[i]['y'])[k-1]], nthr=lambda ids,k:[sorted(ids,key=lambda i:s[i]['y'])[k-1]],
      mid=lambda ids:(_ for _ in ()).throw(Tie(ids)) if len(ids)%2==0 else [sorted(ids,key=lambda i:s[i]['y'])[len(ids)//2]],
      minus=lambda a,b:[i for i in a if i not in b], inside=lambda c:[o['id'] for o in s.values() if o['in']==c])
    return env
def build(lang):
    spec=importlib.util.spec_from_file_location(lang,os.path.join(ROOT,'src',lang+'.py')); m=importlib.util.module_from_spec(spec); spec.loader.exec_module(m)
    out=[]; num={1:0,2:0,3:0,4:0}; says=set(); nchk=0; errs=0
    for e in m.EP:
        ds,sc,say,ans,exp,kind=e[:6]; chk=e[6] if len(e)>6 else None
        num[ds]+=1; eid=f"h18-{lang}-{ds}-{num[ds]:03d}"
        s=scene(SC[sc]); env=mk(s)
        def bad(msg):
            nonlocal errs; errs+=1; print('ERR',eid,say,msg)
        if say in says: bad('dup say')
        says.add(say)
        if ds in (3,4) and not ans: bad('no answers')
        if exp['act']=='sort':
            for i in exp['from']:
                if i not in s or s[i]['cont'] or s[i]['in']: bad(f'from {i} not loose')
            if exp['to'] not in s or not s[exp['to']]['cont']: bad('to not container')
            if not 1<=exp['count']<=len(exp['from']): bad('count')
        if exp['act']=='inform' and 'objects' in exp:
            for i in exp['objects']:
                if s[i]['cont']: bad('container listed')
        if chk:
            nchk+=1
            try: r=eval(chk,env)
            except Tie as t: bad(f'tie {t}'); r=None
            except AssertionError as a: bad(str(a)); r=None
            if r is not None:
                if isinstance(r,tuple): ids,to=r
                else: ids,to=r,None
                got=set(exp.get('from',exp.get('objects',[])))
                if set(ids)!=got: bad(f'chk {sorted(ids)} != {sorted(got)}')
                if to is not None and to!=exp.get('to'): bad(f'to {to} != {exp.get("to")}')
        d={"id":eid,"lang":lang,"dataset":ds,"scene":f"scenes/{SC[sc]}.xml","say":say,"answers":ans,"expect":exp,"kind":kind}
        out.append(d)
    with open(os.path.join(ROOT,lang+'.jsonl'),'w',encoding='utf-8') as f:
        for d in out: f.write(json.dumps(d,ensure_ascii=False)+'\n')
    print(lang,'counts',num,'total',len(out),'chk',nchk,'errors',errs)
    from collections import Counter
    print(' per scene', Counter((d['scene'][7:-4],d['dataset']) for d in out))
    kc=Counter(k for d in out for k in d['kind'].split()); print(' kinds',dict(kc))
for lang in sys.argv[1:] or ['en','zh']: build(lang)
