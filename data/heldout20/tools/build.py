# throwaway: tables -> JSONL, with checks written from contracts §1/§3 and the conventions
import sys, os, json, math
HERE = os.path.dirname(os.path.abspath(__file__)); ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE); sys.path.insert(0, os.path.join(ROOT, "src"))
from scene import load, loose, conts, inside
import en, zh
SC = {k: load(os.path.join(ROOT, "scenes", k + ".xml")) for k in ["office_desk","pet_aisle","veg_counter","zh_bangong","zh_huapeng"]}
def L(sc, **f):
    objs = SC[sc]; r = []
    for i, o in loose(objs).items():
        if all(o[k] == v for k, v in f.items()): r.append(i)
    return r
def by(sc, ids, key):  # key: left,right,front,back,near
    o = SC[sc]
    fn = {"left": lambda i: -o[i]["y"], "right": lambda i: o[i]["y"], "front": lambda i: o[i]["x"],
          "back": lambda i: -o[i]["x"], "near": lambda i: math.hypot(o[i]["x"], o[i]["y"])}[key]
    s = sorted(ids, key=fn)
    return s
def pick(sc, ids, key, k=0):
    s = by(sc, ids, key); o = SC[sc]
    f = {"left": "y", "right": "y", "front": "x", "back": "x"}.get(key)
    val = (lambda i: o[i][f]) if f else (lambda i: math.hypot(o[i]["x"], o[i]["y"]))
    for j in (k - 1, k + 1):
        if 0 <= j < len(s): assert abs(val(s[j]) - val(s[k])) >= 0.011, ("tie", sc, ids, key, k)
    return s[k]
def mid(sc, ids):
    assert len(ids) % 2 == 1, "even middle"; return by(sc, ids, "left")[len(ids) // 2]
def row(sc, x): return [i for i, o in loose(SC[sc]).items() if abs(o["x"] - x) < 1e-6]
def inc(sc, c): return [i for i, o in SC[sc].items() if inside(SC[sc], o) == c]
CHK = {
 ("en","take the second stapler from the left and drop it in the right tray"): lambda: [pick("office_desk", L("office_desk",name="stapler"),"left",1)],
 ("en","put the red stapler thats closest to you in the right hand tray"): lambda: [pick("office_desk", L("office_desk",name="stapler",color="red"),"near")],
 ("en","the stapler on the far left goes in the bin"): lambda: [pick("office_desk", L("office_desk",name="stapler"),"left")],
 ("en","whats in the left tray"): lambda: inc("office_desk", 13),
 ("en","all the staplers except the grey one go in the right tray"): lambda: [i for i in L("office_desk",name="stapler") if SC["office_desk"][i]["color"]!="grey"],
 ("en","the tin closest to you put it in the basket please"): lambda: [pick("pet_aisle", L("pet_aisle",name="tin"),"near")],
 ("en","move the second tin from the left into the blue bowl"): lambda: [pick("pet_aisle", L("pet_aisle",name="tin"),"left",1)],
 ("en","the thing in the middle of the back row goes in the basket"): lambda: [mid("pet_aisle", row("pet_aisle",0.600))],
 ("en","every tin on the shelf except the red one into the basket"): lambda: [i for i in L("pet_aisle",name="tin") if SC["pet_aisle"][i]["color"]!="red"],
 ("en","put a small tin in the red bowl"): lambda: [i for i in L("pet_aisle",name="tin") if SC["pet_aisle"][i]["size"]<0.08],
 ("en","um take the carrot closest to you and put it in the orange basket"): lambda: [pick("veg_counter", L("veg_counter",name="carrot"),"near")],
 ("en","the shallot on the far right goes in the bowl"): lambda: [pick("veg_counter", L("veg_counter",name="shallot"),"right")],
 ("en","grab the green pepper on the left and put it in the orange basket"): lambda: [pick("veg_counter", L("veg_counter",name="pepper",color="green"),"left")],
 ("en","where are the carrots"): lambda: [i for i,o in SC["veg_counter"].items() if o["name"]=="carrot"],
 ("en","all the carrots on the counter into the green bin"): lambda: L("veg_counter",name="carrot"),
 ("en","so like the thing in the middle of the second row can you put that in the white bowl"): lambda: [mid("veg_counter", row("veg_counter",0.430))],
 ("en","put the middle carrot in the bowl"): lambda: [mid("veg_counter", L("veg_counter",name="carrot"))],
 ("en","grab the stapler second from the right"): lambda: [pick("office_desk", L("office_desk",name="stapler"),"right",1)],
 ("en","the notepad in the middle"): lambda: [mid("office_desk", L("office_desk",name="notepad"))],
 ("en","the leftmost tin"): lambda: [pick("pet_aisle", L("pet_aisle",name="tin"),"left")],
 ("en","um the net on the left"): lambda: [pick("pet_aisle", L("pet_aisle",name="net"),"left")],
 ("en","the pepper on the far left"): lambda: [pick("veg_counter", L("veg_counter",name="pepper"),"left")],
 ("en","the shallot at the back"): lambda: [pick("veg_counter", L("veg_counter",name="shallot"),"back")],
 ("en","how many on the shelf"): lambda: L("pet_aisle",name="tin"),
 ("en","tins to the basket"): lambda: L("pet_aisle",name="tin"),
 ("zh","把左边第二个订书机拿到左边那个拖盘里"): lambda: [pick("zh_bangong", L("zh_bangong",name="订书机"),"left",1)],
 ("zh","离你最近的那个红色订书机 放到盒子里"): lambda: [pick("zh_bangong", L("zh_bangong",name="订书机",color="红色"),"near")],
 ("zh","中间那支笔放到盒子里 要得"): lambda: [mid("zh_bangong", L("zh_bangong",name="笔"))],
 ("zh","把最右边那个黄色的便利帖放到盒子里"): lambda: [pick("zh_bangong", L("zh_bangong",name="便利贴",color="黄色"),"right")],
 ("zh","第二排中间那个放到右边托盘里"): lambda: [mid("zh_bangong", row("zh_bangong",0.440))],
 ("zh","盒子里头有啥子"): lambda: inc("zh_bangong", 16),
 ("zh","把最左边那个订书机放到篮子里"): lambda: [pick("zh_bangong", L("zh_bangong",name="订书机"),"left")],
 ("zh","第三排最右边那个"): lambda: [pick("zh_bangong", row("zh_bangong",0.580),"right")],
 ("zh","离你最近的那个红色订书机"): lambda: [pick("zh_bangong", L("zh_bangong",name="订书机",color="红色"),"near")],
 ("zh","离你最近的那个种子包放到桶里"): lambda: [pick("zh_huapeng", L("zh_huapeng",name="种子包"),"near")],
 ("zh","左边第二个种子包放到桶里"): lambda: [pick("zh_huapeng", L("zh_huapeng",name="种子包"),"left",1)],
 ("zh","铲子中间那把 放到绿色篮子里"): lambda: [mid("zh_huapeng", L("zh_huapeng",name="铲子"))],
 ("zh","除了那个黄的 种子包都放到后面篮子里"): lambda: [i for i in L("zh_huapeng",name="种子包") if SC["zh_huapeng"][i]["color"]!="黄色"],
 ("zh","第三排最左边那个放到前面的篮子里"): lambda: [pick("zh_huapeng", row("zh_huapeng",0.600),"left")],
 ("zh","把右边那个红色的种子包放到绿色篮子里"): lambda: [pick("zh_huapeng", L("zh_huapeng",name="种子包",color="红色"),"right")],
 ("zh","第二排最右边那个"): lambda: [pick("zh_huapeng", row("zh_huapeng",0.450),"right")],
 ("zh","中间那把铲子"): lambda: [mid("zh_huapeng", L("zh_huapeng",name="铲子"))],
 ("zh","左边第一个种子包"): lambda: [pick("zh_huapeng", L("zh_huapeng",name="种子包"),"left")],
 ("zh","种子包随便拿一个"): lambda: L("zh_huapeng",name="种子包"),
 ("zh","离你最近的那个罐子放到篮子里"): lambda: [pick("pet_aisle", L("pet_aisle",name="tin"),"near")],
 ("zh","绿色的篮子里头有啥子嘛"): lambda: inc("zh_huapeng", 15),
}
def build(mod, lang):
    out, seen, per, used = [], set(), {}, set()
    for (ds, sc, say, exp, kind, ans) in mod.E:
        per[ds] = per.get(ds, 0) + 1
        assert say not in seen, say; seen.add(say)
        objs = SC[sc]; lo = loose(objs); co = conts(objs)
        if exp["act"] == "sort":
            assert exp["to"] in co, (say, "to")
            assert all(i in lo for i in exp["from"]), (say, "from not loose")
            assert 1 <= exp["count"] <= len(exp["from"]), say
            assert len(set(exp["from"])) == len(exp["from"])
        elif "objects" in exp:
            assert all(i in objs and i not in co for i in exp["objects"]), say
        if ds in (3, 4): assert ans, ("no answers", say)
        k = (lang, say)
        if k in CHK:
            used.add(k); got = sorted(CHK[k]())
            tgt = sorted(exp.get("from") or exp.get("objects") or [])
            if "count" in exp and exp["act"] == "inform": tgt = None; assert len(got) == exp["count"], say
            if tgt is not None: assert got == tgt, (say, got, tgt)
        e = {"id": f"h20-{lang}-{ds}-{per[ds]:03d}", "lang": lang, "dataset": ds, "scene": f"scenes/{sc}.xml",
             "say": say, "answers": ans, "expect": exp, "kind": kind}
        out.append(e)
    assert used == {k for k in CHK if k[0] == lang}, ({k for k in CHK if k[0] == lang} - used)
    out.sort(key=lambda e: (e["dataset"], e["id"]))
    with open(os.path.join(ROOT, f"{lang}.jsonl"), "w", encoding="utf-8") as f:
        for e in out: f.write(json.dumps(e, ensure_ascii=False) + "\n")
    print(lang, per, len(out), "checked", len(used))
build(en, "en"); build(zh, "zh")
