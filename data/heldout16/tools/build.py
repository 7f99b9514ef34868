"""Throwaway: turns the hand-written tables (src/en.py, src/zh.py) into JSONL and checks them
against the scenes (written only from contracts §1–§3 and the conventions in README.md)."""
import sys, os, json, math, runpy
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene import load
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..')
SLOT = dict(q='Obj_qty', n='Obj_name', c='Obj_color', s='Obj_size', l='Obj_location',
            dn='Des_name', dl='Des_location', loc='location', i='interrogative')
TIE = 0.011

class G:
    def __init__(self, name):
        self.o = load(os.path.join(ROOT, 'scenes', name + '.xml'))
    def sel(self, name=None, c=None, size=None, loose=True, ids=None):
        r = []
        for o in self.o.values():
            if o['cont'] or (loose and o['in']): continue
            if name and o['name'] != name: continue
            if c and o['color'] != c: continue
            if ids is not None and o['id'] not in ids: continue
            r.append(o['id'])
        if size:
            sizes = sorted({self.o[i]['size'] for i in self.sel(name)})
            assert len(sizes) >= 2, ('one size', name)
            lo, hi = sizes[0], sizes[-1]; midv = (lo + hi) / 2
            r = [i for i in r if (self.o[i]['size'] > midv) == (size == 'big')]
        return sorted(r)
    def inside(self, cid):
        return sorted(o['id'] for o in self.o.values() if o['in'] == cid)
    def _best(self, ids, key):
        s = sorted(ids, key=key)
        assert s, 'empty'
        if len(s) > 1: assert abs(key(s[0]) - key(s[1])) >= TIE, ('tie', s[:2])
        return s[0]
    def left(self, ids): return self._best(ids, lambda i: -self.o[i]['y'])
    def right(self, ids): return self._best(ids, lambda i: self.o[i]['y'])
    def front(self, ids): return self._best(ids, lambda i: self.o[i]['x'])
    def back(self, ids): return self._best(ids, lambda i: -self.o[i]['x'])
    def near(self, ids): return self._best(ids, lambda i: math.hypot(self.o[i]['x'], self.o[i]['y']))
    def far(self, ids): return self._best(ids, lambda i: -math.hypot(self.o[i]['x'], self.o[i]['y']))
    def big(self, ids): return self._best(ids, lambda i: -self.o[i]['size'])
    def small(self, ids): return self._best(ids, lambda i: self.o[i]['size'])
    def mid(self, ids):
        assert len(ids) % 2 == 1, ('even middle', ids)
        s = sorted(ids, key=lambda i: -self.o[i]['y']); return s[len(s) // 2]
    def nth(self, ids, k, frm='left'):
        s = sorted(ids, key=lambda i: -self.o[i]['y'])
        if frm == 'right': s = s[::-1]
        ys = [self.o[i]['y'] for i in s]
        for a, b in zip(ys, ys[1:]): assert abs(a - b) >= TIE
        return s[k - 1]
    def row(self, name, k):
        ids = self.sel(name); xs = sorted({round(self.o[i]['x'], 2) for i in ids})
        return sorted(i for i in ids if round(self.o[i]['x'], 2) == xs[k - 1])
    def con(self, name=None, c=None, side=None):
        r = [o['id'] for o in self.o.values() if o['cont'] and (not name or o['name'] == name) and (not c or o['color'] == c)]
        if side: return {'left': self.left, 'right': self.right, 'front': self.front, 'back': self.back}[side](r)
        assert len(r) == 1, ('containers', name, c, r); return r[0]
    def conts(self): return sorted(o['id'] for o in self.o.values() if o['cont'])

def S(n, frm, to): return {'act': 'sort', 'count': n, 'from': sorted(frm), 'to': to}
def C(n): return {'act': 'inform', 'count': n}
def W(ids): return {'act': 'inform', 'objects': sorted(ids)}

EPS = []
def ep(ds, sc, say, exp, kind, chk=None, note=None, o=None, d=None, **ans):
    a = {}
    if o is not None:
        for k in ('n', 'c', 's', 'l'): a[SLOT[k]] = o
    if d is not None:
        for k in ('dn', 'dl'): a[SLOT[k]] = d
    for k, v in ans.items(): a[SLOT[k]] = v
    EPS.append(dict(ds=ds, sc=sc, say=say, exp=exp, kind=kind, chk=chk, ans=a, note=note))

def build(lang):
    EPS.clear()
    runpy.run_path(os.path.join(ROOT, 'src', lang + '.py'), init_globals=dict(ep=ep, S=S, C=C, W=W))
    out, seen, nchk, cnt = [], set(), 0, {}
    for e in EPS:
        g = G(e['sc']); x = e['exp']
        assert e['say'] not in seen, ('dup say', e['say']); seen.add(e['say'])
        assert e['ds'] in (1, 2, 3, 4)
        if e['ds'] in (3, 4): assert e['ans'], ('no answers', e['say'])
        if x['act'] == 'sort':
            for i in x['from']: assert i in g.o and not g.o[i]['cont'] and not g.o[i]['in'], ('bad from', e['say'], i)
            assert g.o[x['to']]['cont'], ('bad to', e['say'])
            assert 1 <= x['count'] <= len(x['from']), e['say']
        elif 'objects' in x:
            for i in x['objects']: assert i in g.o and not g.o[i]['cont'], ('bad obj', e['say'])
        if e['chk']:
            r = e['chk'](g); nchk += 1
            if x['act'] == 'sort':
                frm, to = r
                frm = [frm] if isinstance(frm, int) else frm
                assert sorted(frm) == x['from'] and to == x['to'], ('chk', e['say'], r, x)
            elif 'count' in x: assert r == x['count'], ('chk', e['say'], r, x)
            else: assert sorted([r] if isinstance(r, int) else r) == x['objects'], ('chk', e['say'], r, x)
        cnt[e['ds']] = cnt.get(e['ds'], 0) + 1
        rec = {'id': f"h16-{lang}-{e['ds']}-{cnt[e['ds']]:03d}", 'lang': lang, 'dataset': e['ds'],
               'scene': f"scenes/{e['sc']}.xml", 'say': e['say'], 'answers': e['ans'], 'expect': x, 'kind': e['kind']}
        if e['note']: rec['note'] = e['note']
        out.append(rec)
    out.sort(key=lambda r: (r['dataset'], r['id']))
    with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
        for r in out: f.write(json.dumps(r, ensure_ascii=False) + '\n')
    per = {}
    for e in EPS: per.setdefault(e['sc'], [0, 0, 0, 0])[e['ds'] - 1] += 1
    print(lang, 'counts', dict(sorted(cnt.items())), 'total', len(out), 'checked', nchk, per)
    tags = {}
    for e in EPS:
        for t in e['kind'].split(): tags[t] = tags.get(t, 0) + 1
    print(' kinds', dict(sorted(tags.items())))
    acts = {}
    for r in out:
        k = r['expect']['act'] + ('' if r['expect']['act'] == 'sort' else ':' + ('count' if 'count' in r['expect'] else 'objects'))
        acts[k] = acts.get(k, 0) + 1
    print(' acts', acts)

if __name__ == '__main__':
    for lang in sys.argv[1:] or ['en', 'zh']: build(lang)
