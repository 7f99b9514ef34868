"""Prints each map of blind set 36; --dup compares with every older scene under /work/main/data."""
import glob, math, os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from common import ROOT, load, loose

def show(path):
    objs = load(path)
    print("==", os.path.basename(path))
    for o in objs.values():
        print(f"  {o['id']:>2} {o['name']:<10} {o['color']:<7} x={o['x']:.3f} y={o['y']:+.3f} "
              f"size={o['size']:.3f} d={o['dist']:.3f} {o['sizeclass'] or '':<5} "
              f"{'CONTAINER' if o['container'] else ('in ' + str(o['in']) if o['in'] else 'loose')}")
    names = sorted({o["name"] for o in loose(objs)})
    for n in names:
        g = [o for o in loose(objs) if o["name"] == n]
        lr = sorted(g, key=lambda o: -o["y"])
        print(f"  {n}: left->right {[o['id'] for o in lr]}  near->far "
              f"{[o['id'] for o in sorted(g, key=lambda o: o['dist'])]}")

def dup(paths):
    old = [p for p in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")]
    bad = 0
    for p in paths:
        new = load(p)
        for q in old:
            try:
                o2 = load(q)
            except Exception:
                continue
            for a in new.values():
                for b in o2.values():
                    if a["name"] == b["name"] and abs(a["x"] - b["x"]) <= 0.005 and abs(a["y"] - b["y"]) <= 0.005:
                        print("DUP", os.path.basename(p), a["id"], a["name"], q, b["id"]); bad += 1
    print("dup check:", bad, "clashes against", len(old), "older scenes")

if __name__ == "__main__":
    paths = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.xml")))
    if "--dup" in sys.argv:
        dup(paths)
    else:
        for p in paths:
            show(p)
