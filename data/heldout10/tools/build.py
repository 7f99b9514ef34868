# throwaway: tables -> JSONL, with sanity checks written from contracts §1-§3 and the conventions
import sys, os, json, math
R = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, R + "/src"); sys.path.insert(0, R + "/tools")
from scene import load
import en, zh
def loose(O, name=None, color=None):
    return [o for o in O.values() if not o["cont"] and o["in"] is None and (name is None or o["name"] == name) and (color is None or o["color"] == color)]
def by(lst, key, rev=False, tie=0.011):
    l = sorted(lst, key=key, reverse=rev)
    assert len(l) < 2 or abs(key(l[0]) - key(l[1])) >= tie, ("tie", [o["id"] for o in l[:2]])
    return l[0]["id"]
left = lambda l: by(l, lambda o: o["y"], True); right = lambda l: by(l, lambda o: o["y"])
near = lambda l: by(l, lambda o: math.hypot(o["x"], o["y"])); far = lambda l: by(l, lambda o: math.hypot(o["x"], o["y"]), True)
back = lambda l: by(l, lambda o: o["x"], True); front = lambda l: by(l, lambda o: o["x"])
def mid(l):
    assert len(l) % 2 == 1; return sorted(l, key=lambda o: o["y"])[len(l)//2]["id"]
def nth_left(l, k): return sorted(l, key=lambda o: -o["y"])[k-1]["id"]
def nth_right(l, k): return sorted(l, key=lambda o: o["y"])[k-1]["id"]
CHK = {  # say -> (scene, computed expected ids of a single target)
 "The button in the middle of the front row goes on the tray.": lambda O: mid([o for o in loose(O) if o["x"] == 0.3]),
 "leftmost button into the basket pls": lambda O: left(loose(O, "button")),
 "Put the second button from the right in the box.": lambda O: nth_right(loose(O, "button"), 2),
 "The radish at the very back goes into the bucket.": lambda O: back(loose(O, "radish")),
 "Put the second radish from the left in the box.": lambda O: nth_left(loose(O, "radish"), 2),
 "Put the battery closest to you in the tray.": lambda O: near(loose(O, "battery")),
 "Put the middle battery into the bin.": lambda O: mid(loose(O, "battery")),
 "Put the rightmost marker in the box.": lambda O: right(loose(O, "marker")),
 "The marker on the far left, into the blue box please.": lambda O: left(loose(O, "marker")),
 "the one in the middle of the front row": lambda O: mid([o for o in loose(O) if o["x"] == 0.28]),
 "the marker at the far right": lambda O: right(loose(O, "marker")),
 "the left-most button, please": lambda O: left(loose(O, "button")),
 "最左边的那个山竹放到黄篮子里。": lambda O: left(loose(O, "山竹")),
 "把最左边的那个山竹放到黄篮子里。": lambda O: left(loose(O, "山竹")),
 "前面一排中间那个放托盘里。": lambda O: mid([o for o in loose(O) if o["x"] == 0.3]),
 "右数第二个山竹放托盘上。": lambda O: nth_right(loose(O, "山竹"), 2),
 "靠右边的那个石榴放到黄篮子里吧。": lambda O: right(loose(O, "石榴")),
 "前面一排最右边那个放盒子里。": lambda O: right([o for o in loose(O) if o["x"] == 0.32]),
 "把中间那个碟子放到桶里。": lambda O: mid(loose(O, "碟子")),
 "左边那双筷子放桶里。": lambda O: left(loose(O, "筷子")),
 "最右边那个山竹拿一下。": lambda O: right(loose(O, "山竹")),
 "左数第二个山竹。": lambda O: nth_left(loose(O, "山竹"), 2),
 "中间那把勺子，嗯……": lambda O: mid(loose(O, "勺子")),
 "前排左边那个。": lambda O: left([o for o in loose(O) if o["x"] == 0.32]),
 "离你最远的碟子。": lambda O: far(loose(O, "碟子")),
 "左边那双筷子。": lambda O: left(loose(O, "筷子")),
}
ALL = {  # say -> function giving the full 'from' set
 "Put all the red buttons on the table onto the tray.": lambda O: [o["id"] for o in loose(O, "button", "red")],
 "Put all the red radishes into the brown box.": lambda O: [o["id"] for o in loose(O, "radish", "red")],
 "How many mushrooms are on the table?": lambda O: [o["id"] for o in loose(O, "mushroom")],
 "把紫色的山竹都放到黄色的篮子里。": lambda O: [o["id"] for o in loose(O, "山竹", "紫色")],
}
def build(lang, E):
    out, n, seen = [], {1: 0, 2: 0, 3: 0, 4: 0}, set()
    for (ds, sc, say, ans, exp, kind) in E:
        assert say not in seen, say; seen.add(say)
        O = load(f"{R}/scenes/{sc}.xml")
        n[ds] += 1
        if ds in (3, 4): assert ans, say
        if exp["act"] == "sort":
            for i in exp["from"]: assert not O[i]["cont"] and O[i]["in"] is None, (say, i)
            assert O[exp["to"]]["cont"], say
            assert 1 <= exp["count"] <= len(exp["from"]), say
            assert len(set(exp["from"])) == len(exp["from"])
        elif "objects" in exp:
            for i in exp["objects"]: assert not O[i]["cont"], say
        if say in CHK:
            got = CHK[say](O); assert exp["from"] == [got], (say, got, exp)
        if say in ALL:
            got = ALL[say](O); key = exp.get("from") or []
            assert (sorted(got) == sorted(key)) if key else (len(got) == exp["count"]), (say, got)
        ep = {"id": f"h10-{lang}-{ds}-{n[ds]:03d}", "lang": lang, "dataset": ds, "scene": f"scenes/{sc}.xml",
              "say": say, "answers": ans, "expect": exp, "kind": kind}
        out.append(ep)
    out.sort(key=lambda e: (e["dataset"], e["id"]))
    with open(f"{R}/{lang}.jsonl", "w", encoding="utf-8") as f:
        for e in out: f.write(json.dumps(e, ensure_ascii=False) + "\n")
    print(lang, len(out), n, "chk", sum(1 for e in E if e[2] in CHK or e[2] in ALL))
build("en", en.E); build("zh", zh.E)
