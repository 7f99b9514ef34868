"""Turn src/en.py and src/zh.py into en.jsonl / zh.jsonl and check them.

Checks: ids, counts per dataset, every `from` loose and every `to` a container, 1 <= count <= |from|,
no container in what/where answers, d3/d4 have answers, slot names, no duplicate `say`, and for rows
with a `chk` the single `from` id is re-derived from the coordinates (ties < 11 mm and even middles
refused).
"""
import json, math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..')
sys.path.insert(0, os.path.join(ROOT, 'src'))
sys.path.insert(0, HERE)
import scene as SC  # noqa: E402

SLOTS = {'location', 'interrogative', 'Obj_qty', 'Obj_name', 'Obj_location', 'Obj_color', 'Obj_size',
         'Des_name', 'Des_location'}
TIE = 0.011


def cands(objs, f):
    out = []
    for d in objs.values():
        if d['container'] or d['in']:
            continue
        if 'name' in f and d['name'] != f['name']:
            continue
        if 'color' in f and d['color'] != f['color']:
            continue
        if 'row' in f and abs(d['x'] - f['row']) > 0.005:
            continue
        if 'size' in f:
            same = [e['size'] for e in objs.values() if e['name'] == d['name'] and not e['container']]
            lo, hi = min(same), max(same)
            assert hi > lo, ('size word on a one-size name', d)
            mid = (lo + hi) / 2
            if (f['size'] == 'big') != (d['size'] > mid):
                continue
        out.append(d)
    return out


def derive(objs, chk):
    op, f = chk[0], chk[1]
    c = cands(objs, f)
    assert c, ('no candidates', chk)
    keys = {'L': lambda d: -d['y'], 'R': lambda d: d['y'], 'F': lambda d: d['x'], 'B': lambda d: -d['x'],
            'near': lambda d: math.hypot(d['x'], d['y']), 'far': lambda d: -math.hypot(d['x'], d['y'])}
    if op in keys:
        s = sorted(c, key=keys[op])
        if len(s) > 1:
            assert keys[op](s[1]) - keys[op](s[0]) >= TIE, ('tie', chk, s[0]['id'], s[1]['id'])
        return s[0]['id']
    if op in ('ordL', 'ordR'):
        k = chk[2]
        s = sorted(c, key=keys[op[-1]])
        assert len(s) >= k, ('ordinal past the end', chk)
        for a, b in zip(s, s[1:]):
            assert keys[op[-1]](b) - keys[op[-1]](a) >= TIE, ('ordinal tie', chk)
        return s[k - 1]['id']
    if op == 'mid':
        s = sorted(c, key=lambda d: -d['y'])
        assert len(s) % 2 == 1 and len(s) >= 3, ('even middle', chk, [d['id'] for d in s])
        m = len(s) // 2
        assert s[m - 1]['y'] - s[m]['y'] >= TIE and s[m]['y'] - s[m + 1]['y'] >= TIE, ('middle tie', chk)
        return s[m]['id']
    raise ValueError(op)


def build(lang, rows, scene_names):
    scenes = {n: SC.scene(n) for n in scene_names}
    per = {1: 0, 2: 0, 3: 0, 4: 0}
    says = set()
    out = []
    nchk = 0
    for r in rows:
        ds, sc, kind, say, answers, expect = r[:6]
        chk = r[6] if len(r) > 6 else None
        assert ds in per, r
        objs = scenes[sc]
        per[ds] += 1
        eid = 'h29-%s-%d-%03d' % (lang, ds, per[ds])
        assert say not in says, ('duplicate say', say)
        says.add(say)
        assert isinstance(kind, str) and kind.strip(), r
        for s in answers:
            assert s in SLOTS, ('slot', s, r)
            assert answers[s].strip(), r
        if ds in (3, 4):
            assert answers, ('d3/d4 without answers', r)
        if expect['act'] == 'sort':
            for i in expect['from']:
                assert i in objs and not objs[i]['container'] and not objs[i]['in'], ('from not loose', i, r)
            assert len(set(expect['from'])) == len(expect['from']), r
            assert objs[expect['to']]['container'], ('to not a container', r)
            assert 1 <= expect['count'] <= len(expect['from']), r
        elif 'objects' in expect:
            for i in expect['objects']:
                assert not objs[i]['container'], ('container in answer', r)
        else:
            assert expect['act'] == 'inform' and isinstance(expect['count'], int), r
        if chk:
            got = derive(objs, chk)
            assert expect['act'] == 'sort' and expect['from'] == [got], ('chk', got, r)
            nchk += 1
        ep = {'id': eid, 'lang': lang, 'dataset': ds, 'scene': 'scenes/%s.xml' % sc, 'say': say,
              'answers': answers, 'expect': expect, 'kind': kind}
        out.append(ep)
    return out, per, nchk


def main():
    import en, zh
    names = ['dental_tray', 'market_stall', 'play_mat', 'zh_shoushi', 'zh_dizhan']
    for lang, mod in (('en', en), ('zh', zh)):
        eps, per, nchk = build(lang, mod.ROWS, names)
        assert 150 <= len(eps) <= 170, (lang, len(eps))
        with open(os.path.join(ROOT, lang + '.jsonl'), 'w', encoding='utf-8') as f:
            for e in eps:
                f.write(json.dumps(e, ensure_ascii=False) + '\n')
        print(lang, len(eps), per, 'chk', nchk)


if __name__ == '__main__':
    main()
