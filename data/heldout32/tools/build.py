#!/usr/bin/env python3
"""Turn the hand-written tables (src/en.py, src/zh.py) into en.jsonl / zh.jsonl and check them.

    python tools/build.py          # check and write
    python tools/build.py --check  # check only
"""
import collections, json, math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, os.path.join(ROOT, 'src'))
sys.path.insert(0, HERE)
from scene import load  # noqa: E402

SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color', 'Obj_size',
         'Des_name', 'Des_location'}
KINDS = set('''plain echo-replace correction fragment:des fragment:obj choice location:row location:ordinal
location:middle location:superlative location:comparative location:compound size polysemy:orange polysemy:unripe
quantity quantity:all quantity:both conjunction negation exclusion question:count question:what question:where inside
polite reason pronoun same-as-before other-way-round miscount question-answer look-alike en-values'''.split())
TIE = 0.011
SCENES = {}
errors = []


def scene(name):
    if name not in SCENES:
        SCENES[name] = load(os.path.join(ROOT, 'scenes', name + '.xml'))
    return SCENES[name]


def size_class(objs, o):
    same = [p['size'] for p in objs.values() if p['name'] == o['name']]
    lo, hi = min(same), max(same)
    if hi - lo < 1e-9:
        return None
    return 'big' if o['size'] > (lo + hi) / 2 else 'small'


def fits(objs, o, f):
    if o['container']:
        return False
    for k, v in f.items():
        if k == 'row':
            if abs(o['x'] - v) > 0.005:
                return False
        elif k == 'size':
            if size_class(objs, o) != v:
                return False
        elif o[k] != v:
            return False
    return True


KEYS = {'left': lambda o: -o['y'], 'right': lambda o: o['y'], 'front': lambda o: o['x'], 'back': lambda o: -o['x'],
        'near': lambda o: math.hypot(o['x'], o['y']), 'far': lambda o: -math.hypot(o['x'], o['y']),
        'big': lambda o: -o['size'], 'small': lambda o: o['size']}


def run_check(eid, sc, exp, chk):
    objs = scene(sc)
    kind = chk[0]
    if kind in KEYS:
        n, f = chk[1], chk[2]
        g = sorted([o for o in objs.values() if fits(objs, o, f) and not o['in']], key=KEYS[kind])
        if len(g) < n:
            errors.append('%s: check %s: only %d in group' % (eid, chk, len(g)))
            return 1
        k = KEYS[kind]
        v = k(g[n - 1])
        for j in (n - 2, n):
            if 0 <= j < len(g) and abs(k(g[j]) - v) < TIE:
                errors.append('%s: check %s: tie between %d and %d' % (eid, chk, g[n - 1]['id'], g[j]['id']))
        got = [g[n - 1]['id']]
    elif kind == 'mid':
        f = chk[1]
        g = sorted([o for o in objs.values() if fits(objs, o, f) and not o['in']], key=lambda o: -o['y'])
        if len(g) % 2 == 0:
            errors.append('%s: check %s: even group (%d), no middle' % (eid, chk, len(g)))
            return 1
        got = [g[len(g) // 2]['id']]
    elif kind == 'set':
        got = sorted(o['id'] for o in objs.values() if fits(objs, o, chk[1]) and not o['in'])
    elif kind == 'count':
        f, where = chk[1], chk[2]
        g = [o for o in objs.values() if fits(objs, o, f)]
        if where == 'loose':
            g = [o for o in g if not o['in']]
        elif where != 'all':
            g = [o for o in g if o['in'] == where]
        if exp.get('count') != len(g):
            errors.append('%s: check %s: count %d, expect %s' % (eid, chk, len(g), exp.get('count')))
        return 1
    elif kind == 'where':
        got = sorted(o['id'] for o in objs.values() if fits(objs, o, chk[1]))
        if sorted(exp['objects']) != got:
            errors.append('%s: check %s: %s vs expect %s' % (eid, chk, got, exp['objects']))
        return 1
    else:
        errors.append('%s: unknown check %s' % (eid, chk))
        return 1
    if kind == 'set' or len(exp['from']) == 1:
        ok = sorted(exp['from']) == sorted(got)
    else:  # one part of a conjunction
        ok = set(got) <= set(exp['from'])
    if not ok:
        errors.append('%s: check %s gives %s, expect from %s' % (eid, chk, got, exp['from']))
    return 1


def build(lang):
    mod = __import__(lang)
    out, seen, per = [], {}, collections.Counter()
    nchk = 0
    stats = collections.Counter()
    kinds = collections.Counter()
    acts = collections.Counter()
    for row in mod.ROWS:
        ds, sc, kind, say, answers, exp = row[:6]
        chk = row[6] if len(row) > 6 else None
        per[ds] += 1
        eid = 'h32-%s-%d-%03d' % (lang, ds, per[ds])
        objs = scene(sc)
        stats[(sc, ds)] += 1
        if ds not in (1, 2, 3, 4):
            errors.append('%s: dataset %r' % (eid, ds))
        if say in seen:
            errors.append('%s: duplicate say (also %s): %s' % (eid, seen[say], say))
        seen[say] = eid
        for t in kind.split():
            kinds[t] += 1
            if t not in KINDS:
                errors.append('%s: unknown kind %s' % (eid, t))
        for s in answers:
            if s not in SLOTS:
                errors.append('%s: bad slot %s' % (eid, s))
        if ds in (3, 4) and not answers:
            errors.append('%s: d%d without answers' % (eid, ds))
        if exp['act'] == 'sort':
            acts['sort'] += 1
            frm = exp['from']
            if len(set(frm)) != len(frm) or not frm:
                errors.append('%s: from %s' % (eid, frm))
            for i in frm:
                o = objs.get(i)
                if o is None or o['container'] or o['in']:
                    errors.append('%s: from id %s is not a loose object' % (eid, i))
            t = objs.get(exp['to'])
            if t is None or not t['container']:
                errors.append('%s: to %s is not a container' % (eid, exp['to']))
            if not 1 <= exp['count'] <= len(frm):
                errors.append('%s: count %d vs from %s' % (eid, exp['count'], frm))
        elif 'objects' in exp:
            acts['what/where'] += 1
            for i in exp['objects']:
                o = objs.get(i)
                if o is None or o['container']:
                    errors.append('%s: answer id %s is a container or missing' % (eid, i))
            if not exp['objects']:
                errors.append('%s: empty objects' % eid)
        else:
            acts['how-many'] += 1
        if chk:
            nchk += run_check(eid, sc, exp, chk)
        rec = {'id': eid, 'lang': lang, 'dataset': ds, 'scene': 'scenes/%s.xml' % sc, 'say': say,
               'answers': answers, 'expect': exp, 'kind': kind}
        out.append(rec)
    return out, per, stats, kinds, acts, nchk


def main():
    check_only = '--check' in sys.argv
    for lang in ('en', 'zh'):
        if not os.path.exists(os.path.join(ROOT, 'src', lang + '.py')):
            continue
        out, per, stats, kinds, acts, nchk = build(lang)
        print('%s: %d episodes, per dataset %s, checks %d' % (lang, len(out), dict(sorted(per.items())), nchk))
        scs = sorted({s for s, _ in stats})
        for s in scs:
            print('   %-14s %s' % (s, '/'.join(str(stats[(s, d)]) for d in (1, 2, 3, 4))))
        print('   acts', dict(acts))
        print('   kinds', ' '.join('%s=%d' % kv for kv in sorted(kinds.items())))
        if not check_only and not errors:
            with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
                for r in out:
                    f.write(json.dumps(r, ensure_ascii=False) + '\n')
    for e in errors:
        print('ERROR', e)
    sys.exit(1 if errors else 0)


if __name__ == '__main__':
    main()
