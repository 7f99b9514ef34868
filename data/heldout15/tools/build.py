# throwaway: tables -> JSONL, with sanity checks written from contracts §1/§3 and the conventions
import sys,os,json,collections
H=os.path.dirname(os.path.abspath(__file__)); R=os.path.join(H,'..')
sys.path.insert(0,os.path.join(R,'src')); sys.path.insert(0,H)
import scene
def build(lang):
  mod=__import__(lang); seen=set(); out=[]; cnt=collections.Counter(); bad=0
  for ds,sc,say,ans,exp,kind in sorted(mod.E,key=lambda e:e[0]) :
    objs={o['id']:o for o in scene.load(os.path.join(R,'scenes',sc+'.xml'))}; ins=scene.inside(list(objs.values()))
    isC=lambda i: objs[i]['name'] in scene.CONT
    def err(m):
      nonlocal bad; bad+=1; print('ERR',lang,ds,say,m)
    if say in seen: err('dup say')
    seen.add(say)
    if ds in (3,4) and not ans: err('no answers')
    if ds==1 and exp['act']=='sort' and ans and 'after-no' not in kind: err('d1 answers')
    if exp['act']=='sort':
      if not isC(exp['to']): err('to not container')
      for i in exp['from']:
        if isC(i) or i in ins: err(f'from {i} not loose')
      if not 1<=exp['count']<=len(exp['from']): err('count')
    elif 'objects' in exp:
      for i in exp['objects']:
        if isC(i): err('container listed')
    cnt[ds]+=1
    out.append(dict(id=f'h15-{lang}-{ds}-{cnt[ds]:03d}',lang=lang,dataset=ds,scene=f'scenes/{sc}.xml',say=say,answers=ans,expect=exp,kind=kind))
  with open(os.path.join(R,lang+'.jsonl'),'w',encoding='utf-8') as f:
    for e in out: f.write(json.dumps(e,ensure_ascii=False)+'\n')
  print(lang,dict(sorted(cnt.items())),len(out),'errors',bad)
  print(' per scene',sorted(collections.Counter((e['scene'][7:-4],e['dataset']) for e in out).items()))
for l in ('en','zh'): build(l)
