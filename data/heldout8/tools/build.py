"""Throwaway helper: turns the hand-written tables (src/en.py, src/zh.py) into en.jsonl / zh.jsonl,
checks ids against the scenes and re-derives expectations from `chk` expressions.
Written only from contracts §1/§3 and the conventions in README.md."""
import sys, os, json, importlib.util, collections
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, HERE)
from scene import load

SLOT = {'q': 'Obj_qty', 'n': 'Obj_name', 'c': 'Obj_color', 's': 'Obj_size', 'l': 'Obj_location',
        'D': 'Des_name', 'L': 'Des_location', 'loc': 'location', 'i': 'interrogative'}

class Tie(Exception):
    pass

def helpers(objs):
    def g(name=None, color=None, cls=None, inside=False, where=None):
        out = [o for o in objs if not o['cont'] and (inside or not o['in'])]
        if name: out = [o for o in out if o['name'] in (name if isinstance(name, tuple) else (name,))]
        if color: out = [o for o in out if o['color'] in (color if isinstance(color, tuple) else (color,))]
        if cls: out = [o for o in out if o.get('cls') == cls]
        if where is not None: out = [o for o in out if o['in'] == where]
        return out
    def cont(name=None, color=None):
        return [o for o in objs if o['cont'] and (not name or o['name'] == name) and (not color or o['color'] == color)]
    def ext(os_, key, rev):
        s = sorted(os_, key=key, reverse=rev)
        if len(s) > 1 and abs(key(s[0]) - key(s[1])) < 0.011:
            raise Tie([o['id'] for o in s[:2]])
        return s[0]
    L = lambda os_: ext(os_, lambda o: o['y'], True)
    R = lambda os_: ext(os_, lambda o: o['y'], False)
    F = lambda os_: ext(os_, lambda o: o['x'], False)
    B = lambda os_: ext(os_, lambda o: o['x'], True)
    N = lambda os_: ext(os_, lambda o: o['d'], False)
    FAR = lambda os_: ext(os_, lambda o: o['d'], True)
    BIG = lambda os_: ext(os_, lambda o: o['size'], True)
    SMALL = lambda os_: ext(os_, lambda o: o['size'], False)
    def M(os_):
        if len(os_) % 2 == 0:
            raise Tie('even middle')
        return sorted(os_, key=lambda o: -o['y'])[len(os_) // 2]
    def nth(os_, k, side='l'):
        s = sorted(os_, key=lambda o: -o['y'] if side == 'l' else o['y'])
        return s[k - 1]
    def row(os_, k):  # k-th line of objects at the same x, from the front
        xs = sorted({round(o['x'], 3) for o in os_})
        return [o for o in os_ if round(o['x'], 3) == xs[k - 1]]
    def ids(*a):
        out = []
        for x in a:
            out += [o['id'] for o in (x if isinstance(x, list) else [x])]
        return sorted(out)
    def minus(a, b):
        b = b if isinstance(b, list) else [b]
        return [o for o in a if o not in b]
    return dict(g=g, cont=cont, L=L, R=R, F=F, B=B, N=N, FAR=FAR, BIG=BIG, SMALL=SMALL, M=M,
                nth=nth, row=row, ids=ids, minus=minus, len=len)

def parse_expect(s):
    t = s.split()
    if t[0] == 'S':
        return {'act': 'sort', 'count': int(t[1]), 'from': [int(v) for v in t[2].split(',')], 'to': int(t[3])}
    if t[0] == 'C':
        return {'act': 'inform', 'count': int(t[1])}
    if t[0] == 'O':
        return {'act': 'inform', 'objects': [int(v) for v in t[1].split(',')]}
    raise ValueError(s)

def build(lang):
    spec = importlib.util.spec_from_file_location('tab', os.path.join(ROOT, 'src', lang + '.py'))
    tab = importlib.util.module_from_spec(spec); spec.loader.exec_module(tab)
    scenes = {}
    out, errs, nchk = [], [], 0
    counter = collections.Counter()
    says = set()
    for ep in tab.EPS:
        d, sc, say, ans, exp, kind = ep[:6]
        opt = ep[6] if len(ep) > 6 else {}
        counter[d] += 1
        eid = f'h8-{lang}-{d}-{counter[d]:03d}'
        path = f'scenes/{sc}.xml'
        if sc not in scenes:
            scenes[sc] = load(os.path.join(ROOT, path))
        objs = scenes[sc]
        byid = {o['id']: o for o in objs}
        e = parse_expect(exp)
        rec = {'id': eid, 'lang': lang, 'dataset': d, 'scene': path, 'say': say,
               'answers': {SLOT[k]: v for k, v in ans.items()}, 'expect': e, 'kind': kind}
        if opt.get('note'):
            rec['note'] = opt['note']
        if say in says:
            errs.append((eid, 'duplicate say'))
        says.add(say)
        if e['act'] == 'sort':
            for i in e['from']:
                if i not in byid or byid[i]['cont'] or byid[i]['in']:
                    errs.append((eid, f'from {i} not a loose object'))
            if e['to'] not in byid or not byid[e['to']]['cont']:
                errs.append((eid, 'to not a container'))
            if not 1 <= e['count'] <= len(e['from']):
                errs.append((eid, 'count'))
        if e['act'] == 'inform' and 'objects' in e:
            for i in e['objects']:
                if i not in byid or byid[i]['cont']:
                    errs.append((eid, f'object {i} is a container / unknown'))
        if d in (3, 4) and not ans:
            errs.append((eid, 'incomplete dataset without answers'))
        H = helpers(objs)
        for key in ('chk', 'to'):
            if key in opt:
                nchk += key == 'chk'
                try:
                    v = eval(opt[key], H)
                except Tie as t:
                    errs.append((eid, f'{key} tie {t}')); continue
                if isinstance(v, dict):
                    v = [v['id']]
                if key == 'to':
                    if v != [e['to']]:
                        errs.append((eid, f'to: derived {v} vs {e["to"]}'))
                elif isinstance(v, int):
                    if v != e['count']:
                        errs.append((eid, f'count derived {v} vs {e["count"]}'))
                else:
                    want = sorted(e['from'] if e['act'] == 'sort' else e['objects'])
                    if sorted(v) != want:
                        errs.append((eid, f'derived {sorted(v)} vs {want}'))
        out.append(rec)
    with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
        for r in out:
            f.write(json.dumps(r, ensure_ascii=False) + '\n')
    per = collections.Counter((r['scene'], r['dataset']) for r in out)
    print(lang, dict(sorted(counter.items())), 'total', len(out), 'chk', nchk)
    for s in sorted({r['scene'] for r in out}):
        print('  ', s, [per[(s, k)] for k in (1, 2, 3, 4)])
    tags = collections.Counter(t for r in out for t in r['kind'].split())
    print('   kinds', dict(sorted(tags.items())))
    for e in errs:
        print('ERR', *e)
    return not errs

if __name__ == '__main__':
    ok = all([build(l) for l in (sys.argv[1:] or ['en', 'zh'])])
    sys.exit(0 if ok else 1)
