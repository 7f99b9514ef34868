# turns src/en.py, src/zh.py into JSONL; structural checks from contracts §1/§3 and the conventions
import sys,os,json,collections
H=os.path.dirname(os.path.abspath(__file__)); R=os.path.dirname(H)
sys.path[:0]=[os.path.join(R,'src'),H]
import scene
def build(lang):
    mod=__import__(lang); out=[]; n=collections.Counter(); says=set(); bad=0
    for ds,sc,say,ans,exp,kind in mod.EP:
        f=os.path.join(R,'scenes',sc+'.xml'); objs=scene.load(f); byid={o['id']:o for o in objs}
        loose={o['id'] for o in scene.loose(objs)}
        def err(m):
            nonlocal bad; bad+=1; print('ERR',lang,ds,say,m)
        if say in says: err('dup say')
        says.add(say)
        if ds in (3,4) and not ans: err('no answers')
        if exp['act']=='sort':
            if not set(exp['from'])<=loose: err('from not loose %s'%exp['from'])
            if byid[exp['to']]['name'] not in scene.CONT: err('to not container')
            if not 1<=exp['count']<=len(exp['from']): err('count')
            if len(set(byid[i]['name'] for i in exp['from']))>1 and 'conjunction' not in kind and 'exclusion' not in kind and 'fragment:obj' not in kind: pass
        elif 'objects' in exp:
            if any(byid[i]['name'] in scene.CONT for i in exp['objects']): err('container listed')
        n[ds]+=1
        e={"id":"h11-%s-%d-%03d"%(lang,ds,n[ds]),"lang":lang,"dataset":ds,"scene":"scenes/%s.xml"%sc,"say":say,"answers":ans,"expect":exp,"kind":kind}
        out.append(e)
    with open(os.path.join(R,lang+'.jsonl'),'w',encoding='utf-8') as fo:
        for e in out: fo.write(json.dumps(e,ensure_ascii=False)+'\n')
    per=collections.Counter((e['scene'][7:-4],e['dataset']) for e in out)
    print(lang,dict(sorted(n.items())),len(out),'errors',bad)
    for sc in sorted({k[0] for k in per}): print('  ',sc,'/'.join(str(per[(sc,d)]) for d in (1,2,3,4)))
    kinds=collections.Counter(t for e in out for t in e['kind'].split())
    print('  kinds',dict(sorted(kinds.items())))
for l in ('en','zh'): build(l)
