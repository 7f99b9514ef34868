"""Builds en.jsonl / zh.jsonl of blind set 37 from the hand-written tables and checks them.
Checks: ids, counts per language (150-170), dataset spread, every `from` loose, every `to` a container,
1 <= count <= |from|, no container among what/where answers, d2-d4 sort episodes have answers, slot names,
no duplicate `say`, known kind tags, and for episodes with a `chk` expression re-derives the id (refusing
ties < 11 mm and even middles)."""
import json, math, os, sys, collections
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, os.path.join(ROOT, 'src'))
sys.path.insert(0, HERE)
import scene as SC

SCENES = {'bakery': 'bakery_counter', 'jewel': 'jewellery_bench', 'potting': 'potting_bench',
          'peiyao': 'zh_peiyao', 'shoushi': 'zh_shoushi'}
SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color', 'Obj_size',
         'Des_name', 'Des_location'}
TAGS = {'plain', 'verbose', 'self-repair', 'correction', 'echo-replace', 'fragment:des', 'fragment:obj', 'choice',
        'location:row', 'location:ordinal', 'location:middle', 'location:superlative', 'location:compound',
        'comparative', 'size', 'quantity', 'quantity:all', 'quantity:both', 'exclusion', 'conjunction', 'negation',
        'question:count', 'question:what', 'question:where', 'inside', 'pluralia', 'ramble-answer', 'dialect',
        'en-values', 'polysemy:orange'}
TIE = 0.011
COLOR = {'白': 'white', '棕': 'brown', '黄': 'yellow', '绿': 'green', '蓝': 'blue', '粉': 'pink', '灰': 'grey',
         '黑': 'black', '红': 'red', '金': 'gold', '银': 'silver'}


class Ctx:
    def __init__(self, objs):
        self.objs = objs
        self.ins = SC.inside(objs)
        self.byid = {o['id']: o for o in objs}

    def col(self, o):
        c = o['color']
        return COLOR.get(c[0], c) if c and c[0] in COLOR else c

    def sel(self, name=None, color=None, size=None):
        L = [o for o in self.objs if o['name'] not in SC.CONT and o['id'] not in self.ins
             and (name is None or o['name'] == name) and (color is None or self.col(o) == color or o['color'] == color)]
        if size:
            L = self._size(L, size)
        assert L, ('empty selection', name, color, size)
        return L

    def _size(self, L, which):
        out = []
        for o in L:
            same = [p for p in self.objs if p['name'] == o['name']]
            lo, hi = min(p['size'] for p in same), max(p['size'] for p in same)
            assert hi - lo > 0.015, ('one size only, never big/small', o['name'])
            big = o['size'] > (lo + hi) / 2
            if (which == 'big') == big:
                out.append(o)
        return out

    def cont(self, name=None, color=None):
        L = [o for o in self.objs if o['name'] in SC.CONT and (name is None or o['name'] == name)
             and (color is None or self.col(o) == color)]
        assert L
        return L


def pick(L, key, k=1):
    """k-th by key (ascending); refuse a tie with either neighbour."""
    s = sorted(L, key=key)
    assert len(s) >= k, 'not enough'
    v = key(s[k - 1])
    for j in (k - 2, k):
        if 0 <= j < len(s):
            assert abs(key(s[j]) - v) >= TIE, ('tie', [o['id'] for o in s])
    return s[k - 1]['id']


def env(ctx):
    return dict(
        sel=ctx.sel, cont=ctx.cont,
        left=lambda L, k=1: pick(L, lambda o: -o['y'], k),
        right=lambda L, k=1: pick(L, lambda o: o['y'], k),
        front=lambda L, k=1: pick(L, lambda o: o['x'], k),
        back=lambda L, k=1: pick(L, lambda o: -o['x'], k),
        near=lambda L: pick(L, lambda o: math.hypot(o['x'], o['y'])),
        far=lambda L: pick(L, lambda o: -math.hypot(o['x'], o['y'])),
        big=lambda L: pick(L, lambda o: -o['size']),
        small=lambda L: pick(L, lambda o: o['size']),
        mid=lambda L: _mid(L),
    )


def _mid(L):
    assert len(L) % 2 == 1, ('even middle', [o['id'] for o in L])
    s = sorted(L, key=lambda o: -o['y'])
    m = len(s) // 2
    for j in (m - 1, m + 1):
        if 0 <= j < len(s):
            assert abs(s[j]['y'] - s[m]['y']) >= TIE
    return s[m]['id']


def check_ep(ep, ctx, where):
    e = ep['expect']
    ids = ctx.byid
    if e['act'] == 'sort':
        for i in e['from']:
            assert i in ids and ids[i]['name'] not in SC.CONT and i not in ctx.ins, (where, 'from not loose', i)
        assert ids[e['to']]['name'] in SC.CONT, (where, 'to not a container')
        assert 1 <= e['count'] <= len(e['from']), where
        assert len(set(e['from'])) == len(e['from']), where
        if ep['ds'] in (2, 3, 4):
            assert ep['answers'], (where, 'no answers')
    elif 'objects' in e:
        for i in e['objects']:
            assert ids[i]['name'] not in SC.CONT, (where, 'container listed')
    for s in ep['answers']:
        assert s in SLOTS, (where, s)
    for t in ep['kind'].split():
        assert t in TAGS, (where, t)
    n = 0
    if ep['chk']:
        E = env(ctx)
        for part in ep['chk'].split(';'):
            lhs, rhs = part.strip().split('=', 1)
            v = eval(rhs, E)
            if lhs == 'from':
                got = sorted(o['id'] for o in v[0]) if isinstance(v, list) else [v]
                assert sorted(e['from']) == got, (where, 'chk from', got, e['from'])
            elif lhs == 'to':
                assert e['to'] == v, (where, 'chk to', v, e['to'])
            elif lhs == 'objects':
                got = sorted(o['id'] for o in v[0]) if isinstance(v, list) else [v]
                assert sorted(e['objects']) == got, (where, 'chk objects')
            n += 1
    return n


def build(lang, episodes):
    ctxs = {k: Ctx(SC.load(os.path.join(ROOT, 'scenes', v + '.xml'))) for k, v in SCENES.items()}
    per = collections.Counter(); out = []; says = set(); nchk = 0; neps = 0
    kinds = collections.Counter(); acts = collections.Counter(); scn = collections.Counter()
    for ep in episodes:
        per[ep['ds']] += 1
        eid = 'h37-%s-%d-%03d' % (lang, ep['ds'], per[ep['ds']])
        assert ep['say'] not in says, ('duplicate say', eid)
        says.add(ep['say'])
        c = check_ep(ep, ctxs[ep['scene']], eid)
        nchk += c; neps += bool(c)
        for t in ep['kind'].split():
            kinds[t] += 1
        e = ep['expect']
        acts['sort' if e['act'] == 'sort' else ('count' if 'count' in e and e['act'] == 'inform' else 'objects')] += 1
        scn[(ep['scene'], ep['ds'])] += 1
        out.append({'id': eid, 'lang': lang, 'dataset': ep['ds'], 'scene': 'scenes/%s.xml' % SCENES[ep['scene']],
                    'say': ep['say'], 'answers': ep['answers'], 'expect': ep['expect'], 'kind': ep['kind']})
    total = sum(per.values())
    assert 150 <= total <= 170, (lang, total)
    with open(os.path.join(ROOT, '%s.jsonl' % lang), 'w', encoding='utf-8') as f:
        for r in out:
            f.write(json.dumps(r, ensure_ascii=False) + '\n')
    print(lang, 'total', total, 'per dataset', dict(sorted(per.items())), 'acts', dict(acts))
    print('  chk expressions', nchk, 'in', neps, 'episodes')
    for s in SCENES:
        row = [scn[(s, d)] for d in (1, 2, 3, 4)]
        if sum(row):
            print('  %-8s %s' % (s, '/'.join(map(str, row))))
    print('  kinds', dict(sorted(kinds.items())))


if __name__ == '__main__':
    import en, zh
    build('en', en.EPISODES)
    build('zh', zh.EPISODES)
