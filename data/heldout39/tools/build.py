"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them."""
import sys, os, json, collections, math
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, HERE); sys.path.insert(0, os.path.join(ROOT, 'src'))
from geo import *
SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color',
         'Obj_size', 'Des_name', 'Des_location'}
TIE = 0.011


def group(objs, spec):
    if spec.startswith('K:'):
        return [o for o in objs.values() if o.cont and o.name == spec[2:]]
    L = loose(objs)
    if spec == '*': return L
    if spec.startswith('c:'): return [o for o in L if o.color == spec[2:]]
    if ' ' in spec:
        c, n = spec.split(' ', 1)
        return [o for o in L if o.color == c and o.name == n]
    return [o for o in L if o.name == spec]


def ordinal(g, key, k):
    s = sorted(g, key=key)
    v = [key(o) for o in s]
    i = k - 1
    if i >= len(s): raise ValueError('ordinal beyond group')
    for j in (i - 1, i + 1):
        if 0 <= j < len(s) and abs(v[j] - v[i]) < TIE:
            raise ValueError('tie %s vs %s' % (s[i], s[j]))
    return s[i]


def evaluate(objs, spec):
    kind, gs = spec[0], spec[1]
    g = group(objs, gs)
    if kind == 'left': return ordinal(g, lambda o: -o.y, spec[2])
    if kind == 'right': return ordinal(g, lambda o: o.y, spec[2])
    if kind == 'front': return ordinal(g, lambda o: o.x, spec[2])
    if kind == 'back': return ordinal(g, lambda o: -o.x, spec[2])
    if kind == 'near': return ordinal(g, dist, 1)
    if kind == 'far': return ordinal(g, lambda o: -dist(o), 1)
    if kind == 'mid':
        if len(g) % 2 == 0: raise ValueError('even middle %s' % gs)
        return ordinal(g, lambda o: -o.y, len(g) // 2 + 1)
    if kind == 'dir':
        lm = objs[spec[2]]; t = rel_dir(g, lm, spec[3])
        if t is None: raise ValueError('no clean %s of %s in %s' % (spec[3], lm, gs))
        return t
    if kind == 'next':
        lm = objs[spec[2]]; t = rel_next(g, lm)
        if t is None: raise ValueError('no clean next-to %s in %s' % (lm, gs))
        return t
    raise ValueError(kind)


def build(lang, rows, lo=150, hi=170):
    errs = []
    cache = {}
    seen = collections.Counter()
    n = collections.Counter()
    out = []
    for r in rows:
        ds = r['dataset']; n[ds] += 1
        eid = 'h39-%s-%d-%03d' % (lang, ds, n[ds])
        sc = r['scene']
        if sc not in cache: cache[sc] = load(os.path.join(ROOT, sc))
        objs = cache[sc]
        ex = r['expect']
        def bad(m): errs.append('%s [%s] %s' % (eid, r['say'], m))
        if ex['act'] == 'sort':
            for i in ex['from']:
                if i not in objs or objs[i].cont or objs[i].inside: bad('from %s not loose' % i)
            if ex['to'] not in objs or not objs[ex['to']].cont: bad('to not a container')
            if not 1 <= ex['count'] <= len(ex['from']): bad('count')
            if len(set(ex['from'])) != len(ex['from']): bad('dup from')
        elif 'objects' in ex:
            for i in ex['objects']:
                if i not in objs or objs[i].cont: bad('objects %s' % i)
        if ds in (3, 4) and not r['answers']: bad('d3/d4 without answers')
        for s in r['answers']:
            if s not in SLOTS: bad('slot %s' % s)
        seen[r['say']] += 1
        for spec, want in r['chk']:
            try:
                got = evaluate(objs, spec).id
                if got != want: bad('chk %s -> %d, table says %d' % (spec, got, want))
            except ValueError as e:
                bad('chk %s: %s' % (spec, e))
        e = {'id': eid, 'lang': lang, 'dataset': ds, 'scene': sc, 'say': r['say'],
             'answers': r['answers'], 'expect': ex, 'kind': r['kind']}
        out.append(e)
    for s, c in seen.items():
        if c > 1: errs.append('duplicate say: %s' % s)
    if not lo <= len(out) <= hi: errs.append('%s: %d episodes' % (lang, len(out)))
    return out, errs, n


def main():
    import en, zh
    allerr = []
    for lang, mod in (('en', en), ('zh', zh)):
        out, errs, n = build(lang, mod.ROWS)
        allerr += errs
        with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
            for e in out:
                f.write(json.dumps(e, ensure_ascii=False) + '\n')
        per = collections.Counter((e['scene'].split('/')[-1][:-4], e['dataset']) for e in out)
        print(lang, len(out), dict(sorted(n.items())))
        for sc in sorted(set(k[0] for k in per)):
            print('   ', sc, '/'.join(str(per[(sc, d)]) for d in (1, 2, 3, 4)))
        acts = collections.Counter(('sort' if e['expect']['act'] == 'sort' else
                                    ('count' if 'count' in e['expect'] else 'objects')) for e in out)
        print('   acts', dict(acts))
        kinds = collections.Counter(k for e in out for k in e['kind'].split())
        print('   kinds', dict(sorted(kinds.items())))
        nchk = sum(1 for r in mod.ROWS if r['chk'])
        print('   episodes with a re-derived expression:', nchk)
    for e in allerr: print('ERR', e)
    print('errors:', len(allerr))


if __name__ == '__main__':
    main()
