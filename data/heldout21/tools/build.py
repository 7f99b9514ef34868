# throwaway: hand-written tables (src/en.py, src/zh.py) -> en.jsonl / zh.jsonl, with checks
import sys, json, math, importlib, collections
sys.path[:0] = ['src', 'tools']
from scene import load, loose, CONT, container_of
FILES = {k: f'scenes/{k}.xml' for k in ['supply_room','solder_bench','fruit_baskets','zh_zhiliaoshi','zh_qipai']}
TIE = 0.011
def helpers(objs):
    L = loose(objs)
    def grp(name, color=None):
        return [o for o in L.values() if o['name'] == name and (color is None or o['color'] == color)]
    def uniq(g, key, what):
        g = sorted(g, key=key)
        assert len(g) == 1 or abs(key(g[0]) - key(g[1])) >= TIE, ('tie', what, [o['id'] for o in g])
        return g[0]['id']
    def left(n, c=None): return uniq(grp(n, c), lambda o: -o['y'], 'left')
    def right(n, c=None): return uniq(grp(n, c), lambda o: o['y'], 'right')
    def near(n, c=None): return uniq(grp(n, c), lambda o: math.hypot(o['x'], o['y']), 'near')
    def far(n, c=None): return uniq(grp(n, c), lambda o: -math.hypot(o['x'], o['y']), 'far')
    def mid(n, c=None):
        g = sorted(grp(n, c), key=lambda o: -o['y']); assert len(g) % 2 == 1, 'even middle'
        return g[len(g)//2]['id']
    def ordL(n, k, c=None): return sorted(grp(n, c), key=lambda o: -o['y'])[k-1]['id']
    def ordR(n, k, c=None): return sorted(grp(n, c), key=lambda o: o['y'])[k-1]['id']
    return dict(left=left, right=right, near=near, far=far, mid=mid, ordL=ordL, ordR=ordR)
def build(lang):
    mod = importlib.import_module(lang)
    cnt = collections.Counter(); out = []; says = set(); nchk = 0
    for t in mod.E:
        ds, sc, say, ans, exp, kind = t[:6]
        cnt[ds] += 1
        eid = f'h21-{lang}-{ds}-{cnt[ds]:03d}'
        objs = load(FILES[sc]); L = loose(objs)
        assert say not in says, ('dup say', say); says.add(say)
        if ds in (3, 4): assert ans, ('d3/d4 without answers', eid)
        if exp['act'] == 'sort':
            assert exp['to'] in objs and objs[exp['to']]['name'] in CONT, eid
            assert all(i in L for i in exp['from']), (eid, 'from not loose')
            assert 1 <= exp['count'] <= len(exp['from']), eid
            assert len(set(exp['from'])) == len(exp['from'])
        elif 'objects' in exp:
            assert all(i in objs and objs[i]['name'] not in CONT for i in exp['objects']), eid
        if len(t) > 6:
            got = eval(t[6], helpers(objs)); nchk += 1
            assert exp['act'] == 'sort' and exp['from'] == [got], (eid, say, got, exp)
        for k in ans: assert k in ("location","interrogative","Obj_qty","Obj_name","Obj_location","Obj_color","Obj_size","Des_name","Des_location"), k
        out.append(dict(id=eid, lang=lang, dataset=ds, scene=f'scenes/{sc}.xml', say=say, answers=ans, expect=exp, kind=kind))
    with open(f'{lang}.jsonl', 'w', encoding='utf-8') as f:
        for e in out: f.write(json.dumps(e, ensure_ascii=False) + '\n')
    per = collections.Counter((e['scene'].split('/')[1][:-4], e['dataset']) for e in out)
    print(lang, dict(sorted(cnt.items())), 'total', len(out), 'checked', nchk)
    for s in FILES:
        r = [per[(s, d)] for d in (1,2,3,4)]
        if any(r): print('  ', s, r)
    tags = collections.Counter(k for e in out for k in e['kind'].split())
    print('  ', dict(sorted(tags.items())))
for lang in sys.argv[1:]: build(lang)
