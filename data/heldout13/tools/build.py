# throwaway: checks the hand tables against the maps and writes en.jsonl / zh.jsonl
import json, os, sys, importlib
HERE = os.path.dirname(os.path.abspath(__file__)); ROOT = os.path.join(HERE, '..')
sys.path.insert(0, HERE); sys.path.insert(0, os.path.join(ROOT, 'src'))
from scene import scene
PREFIX = 'h13'
def build(lang):
    mod = importlib.import_module(lang)
    out, seen, n, errs = [], set(), {1:0,2:0,3:0,4:0}, 0
    for e in mod.E:
        d, sc, say, ans, exp, kind = e
        objs = scene(sc)
        def err(m):
            nonlocal errs; errs += 1; print('ERR', lang, d, say, '--', m)
        if say in seen: err('dup say')
        seen.add(say)
        if d in (3,4) and not ans: err('d3/d4 without answers')
        if exp[0] == 's':
            _, c, fr, to = exp
            for i in fr:
                if i not in objs or objs[i]['cont'] or objs[i]['in']: err(f'from {i} not loose')
            if to not in objs or not objs[to]['cont']: err(f'to {to} not container')
            if not (1 <= c <= len(fr)) or len(set(fr)) != len(fr): err('count')
            x = {'act':'sort','count':c,'from':sorted(fr),'to':to}
        elif exp[0] == 'n':
            x = {'act':'inform','count':exp[1]}
        else:
            for i in exp[1]:
                if objs[i]['cont']: err('container listed')
            x = {'act':'inform','objects':sorted(exp[1])}
        if lang == 'zh' and d in (3,4) and exp[0] == 's' and 'Obj_qty' not in ans: err('zh d3/d4 without Obj_qty')
        n[d] += 1
        out.append({'id': f'{PREFIX}-{lang}-{d}-{n[d]:03d}', 'lang': lang, 'dataset': d,
                    'scene': f'scenes/{sc}.xml', 'say': say, 'answers': ans, 'expect': x,
                    'kind': kind})
    out.sort(key=lambda r: (r['dataset'], r['id']))
    with open(os.path.join(ROOT, f'{lang}.jsonl'), 'w', encoding='utf-8') as f:
        for r in out: f.write(json.dumps(r, ensure_ascii=False) + '\n')
    print(lang, n, sum(n.values()), 'errors', errs)
for lang in sys.argv[1:] or ['en', 'zh']: build(lang)
