"""Turns src/en.py and src/zh.py into en.jsonl / zh.jsonl and checks them:
ids numbered per dataset in table order; every `from` a loose object and every `to` a container;
1 <= count <= |from|; no container among what/where answers; d3/d4 episodes have answers;
only contracts §2 slot names; no duplicate `say`; re-derivations (`chk`) agree with the expect;
counts per dataset within the brief's range."""
import sys, os, json, importlib, collections
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, os.path.join(ROOT, 'src'))
import common

SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color', 'Obj_size',
         'Des_name', 'Des_location'}


def build(lang):
    common.EPISODES.clear()
    importlib.import_module(lang)
    eps = list(common.EPISODES)
    scenes = {}
    num = collections.Counter()
    out, errs, says, nchk = [], [], set(), 0
    for e in eps:
        sc = scenes.setdefault(e['scene'], common.Scene(e['scene']))
        num[e['ds']] += 1
        eid = 'h40-%s-%d-%03d' % (lang, e['ds'], num[e['ds']])
        x = e['expect']
        def bad(m):
            errs.append('%s [%s]: %s' % (eid, e['say'], m))
        if e['say'] in says:
            bad('duplicate say')
        says.add(e['say'])
        for s in e['answers']:
            if s not in SLOTS:
                bad('slot ' + s)
        if e['ds'] in (3, 4) and not e['answers']:
            bad('no answers')
        if x['act'] == 'sort':
            for i in x['from']:
                o = sc.by.get(i)
                if o is None or o.cont or o.inside is not None:
                    bad('from %d not loose' % i)
            t = sc.by.get(x['to'])
            if t is None or not t.cont:
                bad('to %s not a container' % x['to'])
            if not (1 <= x['count'] <= len(x['from'])) or len(set(x['from'])) != len(x['from']):
                bad('count/from')
        elif 'objects' in x:
            for i in x['objects']:
                if i not in sc.by or sc.by[i].cont:
                    bad('object %d' % i)
        if e['chk']:
            nchk += 1
            try:
                r = e['chk'](sc)
            except AssertionError as ex:
                bad('chk refused: %s' % ex)
                r = None
            if r is not None:
                if isinstance(r, int):
                    r = {'from': [r]}
                if 'from' in r and sorted(r['from']) != sorted(x.get('from', x.get('objects', []))):
                    bad('chk from %s' % r['from'])
                if 'to' in r and r['to'] != x.get('to'):
                    bad('chk to %s' % r['to'])
        if lang == 'zh' and not e['scene'].startswith('zh_') and 'en-values' not in e['kind'].split():
            bad('missing en-values tag')
        out.append({'id': eid, 'lang': lang, 'dataset': e['ds'], 'scene': 'scenes/%s.xml' % e['scene'],
                    'say': e['say'], 'answers': e['answers'], 'expect': x, 'kind': e['kind']})
    return out, errs, num, nchk


def main():
    ok = True
    for lang in ('en', 'zh'):
        out, errs, num, nchk = build(lang)
        for m in errs:
            print('ERROR', m)
        ok = ok and not errs
        tot = sum(num.values())
        if not 150 <= tot <= 170:
            print('ERROR %s total %d outside 150-170' % (lang, tot)); ok = False
        print(lang, dict(sorted(num.items())), 'total', tot, 'chk', nchk)
        per = collections.Counter((o['scene'], o['dataset']) for o in out)
        for sc in sorted({o['scene'] for o in out}):
            print('   ', sc, '/'.join(str(per[(sc, d)]) for d in (1, 2, 3, 4)))
        acts = collections.Counter('sort' if o['expect']['act'] == 'sort' else
                                   ('count' if 'count' in o['expect'] else 'objects') for o in out)
        print('    expect', dict(acts))
        tags = collections.Counter(t for o in out for t in o['kind'].split())
        print('    kinds', dict(sorted(tags.items())))
        if '--write' in sys.argv and not errs:
            with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
                for o in out:
                    f.write(json.dumps(o, ensure_ascii=False) + '\n')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
