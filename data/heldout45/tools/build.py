"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them (ids, counts, from/to, slots, duplicates,
and the re-derived ids of the location episodes)."""
import json, math, os, sys, collections
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, os.path.join(ROOT, 'src'))
sys.path.insert(0, HERE)
from scene import load

SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color', 'Obj_size', 'Des_name', 'Des_location'}
TAGS = {'plain', 'story', 'aside:number', 'aside:mention', 'anaphora', 'echo-replace', 'correction', 'fragment:des', 'fragment:obj',
        'choice', 'location:row', 'location:ordinal', 'location:middle', 'location:superlative', 'location:comparative',
        'size', 'quantity', 'quantity:all', 'quantity:both', 'exclusion', 'conjunction', 'negation', 'question:count',
        'question:what', 'question:where', 'inside', 'name-less', 'variant:name', 'en-values', 'polite'}
TIE = 0.011

class Refused(Exception):
    pass

def helpers(objs):
    loose = [o for o in objs.values() if not o['cont'] and not o['in']]
    COLORS = {}
    def L(name=None, c=None, size=None, row_=None):
        out = [o for o in loose if (name is None or o['name'] == name) and (c is None or o['color'] == c)]
        if size:
            allsz = sorted({o['size'] for o in objs.values() if o['name'] == name and not o['cont']})
            if len(allsz) < 2:
                raise Refused(f'{name} has one size only')
            mid = (allsz[0] + allsz[-1]) / 2
            out = [o for o in out if (o['size'] > mid) == (size == 'big')]
        if row_:
            ids = {o['id'] for o in row(row_)}
            out = [o for o in out if o['id'] in ids]
        return out
    def C(name=None, c=None):
        return [o for o in objs.values() if o['cont'] and (name is None or o['name'] == name) and (c is None or o['color'] == c)]
    def rows():
        xs = sorted({round(o['x'], 3) for o in loose})
        groups = []
        for x in xs:
            if groups and abs(groups[-1][-1] - x) <= 0.005:
                groups[-1].append(x)
            else:
                groups.append([x])
        return [[o for o in loose if any(abs(o['x'] - g) <= 0.005 for g in grp)] for grp in groups]
    def row(k):
        return rows()[k - 1]
    def pick(os_, key, rev=False):
        s = sorted(os_, key=key, reverse=rev)
        if len(s) < 1:
            raise Refused('empty')
        if len(s) > 1 and abs(key(s[0]) - key(s[1])) < TIE:
            raise Refused(f'tie {s[0]["id"]}/{s[1]["id"]}')
        return s[0]['id']
    left = lambda os_: pick(os_, lambda o: o['y'], True)
    right = lambda os_: pick(os_, lambda o: o['y'])
    front = lambda os_: pick(os_, lambda o: o['x'])
    back = lambda os_: pick(os_, lambda o: o['x'], True)
    near = lambda os_: pick(os_, lambda o: math.hypot(o['x'], o['y']))
    far = lambda os_: pick(os_, lambda o: math.hypot(o['x'], o['y']), True)
    bigger = lambda os_: pick(os_, lambda o: o['size'], True)
    smaller = lambda os_: pick(os_, lambda o: o['size'])
    def ordl(os_, k):
        s = sorted(os_, key=lambda o: -o['y'])
        for a, b in zip(s, s[1:]):
            if abs(a['y'] - b['y']) < TIE:
                raise Refused('ordinal tie')
        return s[k - 1]['id']
    def ordr(os_, k):
        s = sorted(os_, key=lambda o: o['y'])
        for a, b in zip(s, s[1:]):
            if abs(a['y'] - b['y']) < TIE:
                raise Refused('ordinal tie')
        return s[k - 1]['id']
    def mid(os_):
        if len(os_) % 2 == 0:
            raise Refused(f'even middle ({len(os_)})')
        return ordl(os_, len(os_) // 2 + 1)
    def inside(cid):
        return [o for o in objs.values() if o['in'] == cid]
    def ids(os_):
        return sorted(o['id'] for o in os_)
    def but(os_, *ex):
        return [o for o in os_ if o['id'] not in ex]
    return dict(L=L, C=C, row=row, left=left, right=right, front=front, back=back, near=near, far=far, ordl=ordl,
                ordr=ordr, mid=mid, inside=inside, ids=ids, but=but, bigger=bigger, smaller=smaller, loose=loose)

def build(lang):
    mod = __import__(lang)
    out, problems, seen_say = [], [], {}
    counter = collections.Counter()
    nchk = 0
    stats = collections.Counter()
    for scene, rows_ in mod.EPISODES:
        objs = load(os.path.join(ROOT, 'scenes', scene + '.xml'))
        H = helpers(objs)
        loose_ids = {o['id'] for o in H['loose']}
        cont_ids = {o['id'] for o in objs.values() if o['cont']}
        for r in rows_:
            ds, kind, say, answers, expect = r[:5]
            chks = r[5] if len(r) > 5 else None
            counter[ds] += 1
            eid = f'h45-{lang}-{ds}-{counter[ds]:03d}'
            tag = f'{eid} [{scene}] {say[:40]}'
            tags = kind.split()
            for t in tags:
                if t not in TAGS:
                    problems.append(f'{tag}: unknown tag {t}')
            if lang == 'zh' and not scene.startswith('zh_') and 'en-values' not in tags:
                problems.append(f'{tag}: en-values tag missing')
            if say in seen_say:
                problems.append(f'{tag}: duplicate say (also {seen_say[say]})')
            seen_say[say] = eid
            for s in answers:
                if s not in SLOTS:
                    problems.append(f'{tag}: bad slot {s}')
            if ds in (3, 4) and not answers:
                problems.append(f'{tag}: d3/d4 without answers')
            if expect['act'] == 'sort':
                f, to, n = expect['from'], expect['to'], expect['count']
                if not set(f) <= loose_ids:
                    problems.append(f'{tag}: from not loose {set(f) - loose_ids}')
                if to not in cont_ids:
                    problems.append(f'{tag}: to not a container')
                if not 1 <= n <= len(f) or len(set(f)) != len(f):
                    problems.append(f'{tag}: bad count')
                stats['sort'] += 1
            elif 'objects' in expect:
                if set(expect['objects']) & cont_ids or not expect['objects']:
                    problems.append(f'{tag}: container in what/where answer')
                stats['what/where'] += 1
            else:
                stats['how-many'] += 1
            if chks:
                for c in chks.split(';'):
                    c = c.strip()
                    target = 'from'
                    if c.startswith('to:'):
                        target, c = 'to', c[3:]
                    elif c.startswith('objs:'):
                        target, c = 'objs', c[5:]
                    elif c.startswith('count:'):
                        target, c = 'count', c[6:]
                    try:
                        v = eval(c, {}, H)
                    except Refused as e:
                        problems.append(f'{tag}: check refused {c}: {e}'); continue
                    if isinstance(v, list) and v and isinstance(v[0], dict):
                        v = H['ids'](v)
                    if target == 'to':
                        ok = v == expect['to']
                    elif target == 'objs':
                        ok = sorted(v) == sorted(expect['objects'])
                    elif target == 'count':
                        ok = (len(v) if isinstance(v, list) else v) == expect['count']
                    elif isinstance(v, list):
                        ok = sorted(v) == sorted(expect['from'])
                    else:
                        ok = expect['from'] == [v]
                    nchk += 1
                    if not ok:
                        problems.append(f'{tag}: check {c} gives {v}, expect {expect}')
            ep = {'id': eid, 'lang': lang, 'dataset': ds, 'scene': f'scenes/{scene}.xml', 'say': say,
                  'answers': answers, 'expect': expect, 'kind': kind}
            out.append(ep)
    out.sort(key=lambda e: e['id'])
    with open(os.path.join(ROOT, f'{lang}.jsonl'), 'w', encoding='utf-8') as fh:
        for e in out:
            fh.write(json.dumps(e, ensure_ascii=False) + '\n')
    print(lang, 'episodes', len(out), 'per dataset', dict(sorted(counter.items())), 'checks', nchk, dict(stats))
    per_scene = collections.defaultdict(collections.Counter)
    tagc = collections.Counter()
    for e in out:
        per_scene[e['scene']][e['dataset']] += 1
        tagc.update(e['kind'].split())
    for s, c in per_scene.items():
        print('  ', s, '/'.join(str(c[i]) for i in (1, 2, 3, 4)))
    print('   tags', dict(sorted(tagc.items())))
    for p in problems:
        print('PROBLEM', p)
    return not problems

if __name__ == '__main__':
    ok = all([build(l) for l in (sys.argv[1:] or ['en', 'zh'])])
    sys.exit(0 if ok else 1)
