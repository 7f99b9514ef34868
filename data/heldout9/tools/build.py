"""Throwaway helper: turns the hand-written tables src/en.py, src/zh.py into en.jsonl / zh.jsonl and
checks them against the scenes (contracts §1/§3 and the README conventions only)."""
import sys, os, json, importlib.util
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, HERE)
from scene import Scene

SLOT = {'q': 'Obj_qty', 'n': 'Obj_name', 'c': 'Obj_color', 's': 'Obj_size', 'l': 'Obj_location',
        'D': 'Des_name', 'DL': 'Des_location', 'loc': 'location', 'i': 'interrogative'}
TIE = 0.011

class Chk:
    """Expressions over one scene for re-deriving expectations."""
    def __init__(self, s): self.s = s
    def _m(self, ids, name, color, size):
        o = self.s.objs
        return [i for i in ids if (name is None or o[i]['name'] == name) and (color is None or o[i]['color'] == color)
                and (size is None or self.s.big_small(i) == size)]
    def L(self, name=None, color=None, size=None): return self._m(self.s.loose, name, color, size)
    def A(self, name=None, color=None, size=None):
        return self._m([i for i in self.s.objs if i not in self.s.cont], name, color, size)
    def K(self, name=None, color=None): return self._m(self.s.cont, name, color, None)
    def _ext(self, ids, key, sign):
        v = sorted(ids, key=lambda i: sign * key(i))
        if len(v) > 1 and abs(key(v[0]) - key(v[1])) < TIE:
            raise ValueError('tie %s' % v[:2])
        return v[0]
    def lm(self, ids): return self._ext(ids, lambda i: self.s.objs[i]['y'], -1)
    def rm(self, ids): return self._ext(ids, lambda i: self.s.objs[i]['y'], 1)
    def fm(self, ids): return self._ext(ids, lambda i: self.s.objs[i]['x'], 1)
    def bm(self, ids): return self._ext(ids, lambda i: self.s.objs[i]['x'], -1)
    def nr(self, ids): return self._ext(ids, self.s.dist, 1)
    def far(self, ids): return self._ext(ids, self.s.dist, -1)
    def biggest(self, ids): return self._ext(ids, lambda i: self.s.objs[i]['size'], -1)
    def smallest(self, ids): return self._ext(ids, lambda i: self.s.objs[i]['size'], 1)
    def mid(self, ids):
        if len(ids) % 2 == 0: raise ValueError('even middle')
        return sorted(ids, key=lambda i: -self.s.objs[i]['y'])[len(ids) // 2]
    def nth(self, ids, k, frm='left'):
        key = {'left': lambda i: -self.s.objs[i]['y'], 'right': lambda i: self.s.objs[i]['y']}[frm]
        return sorted(ids, key=key)[k - 1]
    def row(self, ids, k):
        xs = sorted({round(self.s.objs[i]['x'], 2) for i in self.s.loose})
        return [i for i in ids if round(self.s.objs[i]['x'], 2) == xs[k - 1]]
    def ex(self, a, b): return [i for i in a if i not in (b if isinstance(b, list) else [b])]
    def inn(self, c): return [i for i in self.s.inside if self.s.inside[i] == c]

def load(lang):
    spec = importlib.util.spec_from_file_location('t', os.path.join(ROOT, 'src', lang + '.py'))
    m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m)
    return m.EPISODES

def build(lang):
    eps = load(lang); out = []; seen = set(); nchk = 0; num = {1: 0, 2: 0, 3: 0, 4: 0}; errs = []
    for e in eps:
        d, scene, kind, say, ans, exp = e[:6]
        extra = e[6] if len(e) > 6 else {}
        num[d] += 1
        eid = 'h9-%s-%d-%03d' % (lang, d, num[d])
        s = Scene(os.path.join(ROOT, 'scenes', scene + '.xml'))
        C = Chk(s)
        def err(m): errs.append('%s (%s): %s' % (eid, say, m))
        if say in seen: err('duplicate say')
        seen.add(say)
        answers = {SLOT.get(k, k): v for k, v in ans.items()}
        for k in answers:
            if k not in SLOT.values(): err('bad slot ' + k)
        if d in (3, 4) and not answers: err('d3/d4 without answers')
        if exp[0] == 'S':
            _, n, frm, to = exp
            expect = {'act': 'sort', 'count': n, 'from': sorted(frm), 'to': to}
            for i in frm:
                if i not in s.loose: err('from %d not loose' % i)
            if to not in s.cont: err('to %d not container' % to)
            if not 1 <= n <= len(frm): err('bad count')
            if len(set(frm)) != len(frm): err('dup from')
        elif exp[0] == 'C':
            expect = {'act': 'inform', 'count': exp[1]}
        else:
            expect = {'act': 'inform', 'objects': sorted(exp[1])}
            for i in exp[1]:
                if i in s.cont: err('container in objects')
        for key in ('chk', 'to'):
            if key in extra:
                nchk += 1
                try:
                    v = eval(extra[key], {}, {a: getattr(C, a) for a in dir(C) if not a.startswith('_')})
                except Exception as x:
                    err('chk failed: %s' % x); continue
                if key == 'to':
                    if v != expect.get('to'): err('to chk %r != %r' % (v, expect.get('to')))
                elif isinstance(v, int):
                    got = expect.get('count') if exp[0] == 'C' else (expect['from'] if exp[0] == 'S' else expect['objects'])
                    if got not in (v, [v]): err('chk %r != %r' % (v, got))
                else:
                    got = expect['from'] if exp[0] == 'S' else expect.get('objects')
                    if sorted(v) != got: err('chk %r != %r' % (sorted(v), got))
        rec = {'id': eid, 'lang': lang, 'dataset': d, 'scene': 'scenes/%s.xml' % scene, 'say': say,
               'answers': answers, 'expect': expect, 'kind': kind}
        if 'note' in extra: rec['note'] = extra['note']
        out.append(rec)
    for x in errs: print('ERROR', x)
    with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
        for r in out: f.write(json.dumps(r, ensure_ascii=False) + '\n')
    from collections import Counter
    print(lang, dict(sorted(Counter(r['dataset'] for r in out).items())), 'total', len(out), 'chk', nchk)
    print('  per scene', sorted(Counter((r['scene'][7:-4], r['dataset']) for r in out).items()))
    tags = Counter(t for r in out for t in r['kind'].split())
    print('  kinds', dict(sorted(tags.items())))
    return errs

if __name__ == '__main__':
    bad = []
    for lang in sys.argv[1:] or ['en', 'zh']:
        bad += build(lang)
    sys.exit(1 if bad else 0)
