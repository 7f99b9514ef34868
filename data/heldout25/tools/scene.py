"""Print each scene: objects with distance from the base, size class, what is inside what,
per-name left->right and near->far orders (throwaway helper). --review also prints every
episode with its expected ids resolved to names."""
import json, math, os, sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
from common import Scene, SCENE_FILE


def show(sc):
    print("==", sc.name)
    for o in sc.objs.values():
        print("  %2d %-10s %-7s x=%.3f y=%+.3f r=%.3f size=%.3f %s%s" % (
            o["id"], o["name"], o["color"], o["x"], o["y"], math.hypot(o["x"], o["y"]), o["size"],
            "CONTAINER" if o["container"] else (sc.size_class(o) or "-"),
            (" in %d" % o["inside"]) if o["inside"] else ""))
    names = sorted({o["name"] for o in sc.loose})
    for n in names:
        c = [o for o in sc.loose if o["name"] == n]
        if len(c) > 1:
            lr = sorted(c, key=lambda o: -o["y"])
            nf = sorted(c, key=lambda o: math.hypot(o["x"], o["y"]))
            print("   %s L->R %s | near->far %s" % (n, [o["id"] for o in lr],
                  ["%d:%.3f" % (o["id"], math.hypot(o["x"], o["y"])) for o in nf]))


def label(sc, i):
    o = sc.objs[i]
    return "%d(%s %s%s)" % (i, o["color"], o["name"], " in%d" % o["inside"] if o["inside"] else "")


if __name__ == "__main__":
    scenes = {Scene(k).name: Scene(k) for k in SCENE_FILE}
    if "--review" in sys.argv:
        for lang in ("en", "zh"):
            for line in open(os.path.join(HERE, "..", lang + ".jsonl"), encoding="utf-8"):
                r = json.loads(line)
                sc = scenes[r["scene"].split("/")[1][:-4]]
                ex = r["expect"]
                if ex["act"] == "sort":
                    e = "SORT %d of %s -> %s" % (ex["count"], ", ".join(label(sc, i) for i in ex["from"]),
                                                 label(sc, ex["to"]))
                elif "count" in ex:
                    e = "COUNT %d" % ex["count"]
                else:
                    e = "OBJS " + ", ".join(label(sc, i) for i in ex["objects"])
                a = {k: v for k, v in r["answers"].items()}
                print("%s [%s] %s\n    %s\n    %s\n    %s" % (r["id"], sc.name, r["say"], e, a, r["kind"]))
    else:
        for s in scenes.values():
            show(s)
