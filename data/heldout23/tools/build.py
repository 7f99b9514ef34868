"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them (throwaway helper, written from
contracts sections 1-3 and the README conventions only)."""
import collections, json, math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, os.path.join(ROOT, 'src'))
sys.path.insert(0, HERE)
import scene as sc  # noqa: E402
from common import SCENES, OBJ_SLOTS, DES_SLOTS  # noqa: E402

SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color', 'Obj_size', 'Des_name',
         'Des_location'}
TAGS = {'plain', 'polite', 'verbose', 'hedge', 'echo-replace', 'correction', 'fragment:des', 'fragment:obj', 'choice',
        'location:row', 'location:ordinal', 'location:middle', 'location:superlative', 'location:comparative',
        'location:compound', 'size', 'quantity', 'quantity:all', 'quantity:both', 'quantity:words', 'exclusion',
        'conjunction', 'question:count', 'question:what', 'question:where', 'inside', 'compound-name',
        'polysemy:right', 'polysemy:left', 'en-values'}
TIE = 0.011
MAPS = {k: sc.scene(v) for k, v in SCENES.items()}
errors = []


def err(ep, msg):
    errors.append(f"{ep.get('id', '?')}: {msg}  [{ep['say']}]")


def sizeclass(objs, d):
    sizes = [o['size'] for o in objs.values() if o['name'] == d['name']]
    lo, hi = min(sizes), max(sizes)
    if hi - lo < 1e-9:
        return None
    return 'big' if d['size'] > (lo + hi) / 2 else 'small'


def select(objs, spec, containers=False):
    x = None
    if '@' in spec:
        spec, xs = spec.split('@')
        x = float(xs)
    parts = spec.split('/')
    name, attrs = parts[0], parts[1:]
    out = []
    for d in objs.values():
        if d['container'] != containers or (not containers and d['in']):
            continue
        if name != '*' and d['name'] != name:
            continue
        if x is not None and abs(d['x'] - x) > 1e-6:
            continue
        ok = True
        for a in attrs:
            if a in ('big', 'small'):
                c = sizeclass(objs, d)
                if c is None:
                    raise ValueError(f'size word on one-size name {name}')
                ok &= c == a
            else:
                ok &= d['color'] == a
        if ok:
            out.append(d)
    return out


KEYS = {'left': lambda d: -d['y'], 'right': lambda d: d['y'], 'front': lambda d: d['x'], 'back': lambda d: -d['x'],
        'near': lambda d: math.hypot(d['x'], d['y']), 'far': lambda d: -math.hypot(d['x'], d['y'])}


def ordered(ep, group, side, k):
    key = KEYS[side]
    g = sorted(group, key=key)
    if len(g) < k:
        err(ep, f'chk: only {len(g)} candidates')
        return None
    for j in (k - 2, k):
        if 0 <= j < len(g) and j != k - 1 and abs(key(g[j]) - key(g[k - 1])) < TIE:
            err(ep, f'chk: tie ({side}) between {g[j]["id"]} and {g[k-1]["id"]}')
    return g[k - 1]['id']


def check_chk(ep, objs):
    n = 0
    for item in filter(None, (s.strip() for s in ep['chk'].split(';'))):
        n += 1
        want = None
        if '=' in item:
            item, w = item.split('=')
            want = int(w)
        toks = item.split()
        op = toks[0]
        cont = op.startswith('c') and op not in ('cnt', 'contents')
        if cont:
            op = op[1:]
        got = None
        if op == 'mid':
            g = sorted(select(objs, toks[1], cont), key=lambda d: -d['y'])
            if len(g) % 2 == 0:
                err(ep, f'chk: even group {[d["id"] for d in g]} has no middle')
                continue
            m = len(g) // 2
            for j in (m - 1, m + 1):
                if abs(g[j]['y'] - g[m]['y']) < TIE:
                    err(ep, 'chk: middle tie')
            got = g[m]['id']
        elif op == 'even':
            g = select(objs, toks[1], cont)
            if len(g) % 2:
                err(ep, f'chk: group {[d["id"] for d in g]} is odd, it has a middle')
            continue
        elif op == 'ext':
            got = ordered(ep, select(objs, toks[2], cont), toks[1], 1)
        elif op == 'near':
            got = ordered(ep, select(objs, toks[1], cont), 'near', 1)
        elif op == 'ord':
            got = ordered(ep, select(objs, toks[3], cont), toks[1], int(toks[2]))
        elif op == 'tie':  # a place word that must NOT single one out
            g = sorted(select(objs, toks[2], cont), key=KEYS[toks[1]])
            if len(g) > 1 and abs(KEYS[toks[1]](g[0]) - KEYS[toks[1]](g[1])) >= TIE:
                err(ep, f'chk: {toks[1]} is not a tie')
            continue
        elif op == 'fit':
            ids = sorted(d['id'] for d in select(objs, toks[1]))
            if ep['expect'].get('from') != ids:
                err(ep, f'chk: fitting {ids} != from {ep["expect"].get("from")}')
            continue
        elif op == 'cnt':
            c = len(select(objs, toks[1]))
            if ep['expect'].get('count') != c:
                err(ep, f'chk: count {c} != expect')
            continue
        elif op == 'all':
            spec = toks[1]
            name, attrs = spec.split('/')[0], spec.split('/')[1:]
            ids = sorted(d['id'] for d in objs.values() if not d['container'] and d['name'] == name
                         and all(d['color'] == a for a in attrs))
            if ep['expect'].get('objects') != ids:
                err(ep, f'chk: all {ids} != objects {ep["expect"].get("objects")}')
            continue
        elif op == 'contents':
            ids = sorted(d['id'] for d in objs.values() if d['in'] == int(toks[1]))
            if ep['expect'].get('objects') != ids:
                err(ep, f'chk: contents {ids} != objects')
            continue
        else:
            err(ep, f'chk: unknown op {op}')
            continue
        if want is not None and got != want:
            err(ep, f'chk: {item} gives {got}, table says {want}')
    return n


def build(lang):
    mod = __import__(lang)
    eps = mod.EPISODES
    out, seen, per = [], set(), collections.Counter()
    nchk = 0
    for ep in eps:
        ds = ep['dataset']
        per[ds] += 1
        ep['id'] = f'h23-{lang}-{ds}-{per[ds]:03d}'
        objs = MAPS[ep['sc']]
        if ep['say'] in seen:
            err(ep, 'duplicate say')
        seen.add(ep['say'])
        tags = ep['kind'].split()
        for t in tags:
            if t not in TAGS:
                err(ep, f'unknown tag {t}')
        if lang == 'zh' and ep['sc'] in ('B', 'SR', 'SB') and 'en-values' not in tags:
            err(ep, 'zh episode on an English map without en-values')
        ans = ep['answers']
        for s in ans:
            if s not in SLOTS:
                err(ep, f'bad slot {s}')
        if any(s in ans for s in OBJ_SLOTS) and not all(s in ans for s in OBJ_SLOTS):
            err(ep, 'object answer not under every object slot')
        if any(s in ans for s in DES_SLOTS) and not all(s in ans for s in DES_SLOTS):
            err(ep, 'destination answer not under both slots')
        if ds in (3, 4) and not ans:
            err(ep, 'd3/d4 without answers')
        ex = ep['expect']
        if ex['act'] == 'sort':
            for i in ex['from']:
                d = objs.get(i)
                if d is None or d['container'] or d['in']:
                    err(ep, f'from {i} is not a loose object')
            t = objs.get(ex['to'])
            if t is None or not t['container']:
                err(ep, f'to {ex["to"]} is not a container')
            if not 1 <= ex['count'] <= len(ex['from']) or len(set(ex['from'])) != len(ex['from']):
                err(ep, 'bad count/from')
        elif 'objects' in ex:
            for i in ex['objects']:
                if i not in objs or objs[i]['container']:
                    err(ep, f'object {i} missing or a container')
            if not any(t.startswith('question:') for t in tags):
                err(ep, 'inform without question tag')
        else:
            if not any(t.startswith('question:count') for t in tags):
                err(ep, 'count inform without question:count tag')
        try:
            nchk += check_chk(ep, objs)
        except Exception as e:  # noqa: BLE001
            err(ep, f'chk crashed: {e}')
        rec = {'id': ep['id'], 'lang': lang, 'dataset': ds, 'scene': f'scenes/{SCENES[ep["sc"]]}.xml',
               'say': ep['say'], 'answers': ans, 'expect': ex, 'kind': ep['kind']}
        out.append(rec)
    with open(os.path.join(ROOT, f'{lang}.jsonl'), 'w', encoding='utf-8') as f:
        for r in out:
            f.write(json.dumps(r, ensure_ascii=False) + '\n')
    return out, per, nchk


def report(lang, out, per, nchk):
    print(f'== {lang}: {len(out)} episodes, per dataset', dict(sorted(per.items())), f'{nchk} derived checks')
    by = collections.Counter((r['scene'].split('/')[1][:-4], r['dataset']) for r in out)
    for s in sorted({k[0] for k in by}):
        print('  ', s, '/'.join(str(by[(s, d)]) for d in (1, 2, 3, 4)))
    acts = collections.Counter('sort' if r['expect']['act'] == 'sort' else
                               ('how-many' if 'count' in r['expect'] else 'what/where') for r in out)
    print('   acts', dict(acts))
    tags = collections.Counter(t for r in out for t in r['kind'].split())
    print('   tags', dict(sorted(tags.items())))


if __name__ == '__main__':
    for lang in ('en', 'zh'):
        try:
            res = build(lang)
        except ModuleNotFoundError as e:
            print('skip', lang, e)
            continue
        report(lang, *res)
        if not 150 <= len(res[0]) <= 170:
            errors.append(f'{lang}: {len(res[0])} episodes, outside 150-170')
    for e in errors:
        print('ERROR', e)
    print('errors:', len(errors))
    sys.exit(1 if errors else 0)
