"""Prints every object of the new maps (distance from the base, what it is inside, per-name orders).
--dup: lists any object with the same name and position (+-5 mm) as an object in an older scene."""
import glob, math, os, sys
import xml.etree.ElementTree as ET
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from common import SCENES, load  # noqa

if "--dup" in sys.argv:
    old = []
    for f in glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml"):
        for o in ET.parse(f).getroot().iter("object"):
            old.append((o.get("name"), float(o.get("x")), float(o.get("y")), f))
    n = 0
    for key in SCENES:
        for o in load(key).values():
            for (nm, x, y, f) in old:
                if nm == o["name"] and abs(x - o["x"]) <= 0.005 and abs(y - o["y"]) <= 0.005:
                    print("DUP", SCENES[key], o["id"], nm, f); n += 1
    print(n, "duplicates against", len(old), "older objects")
    sys.exit(1 if n else 0)

for key in (sys.argv[1:] or SCENES):
    objs = load(key)
    print("==", SCENES[key])
    for o in objs.values():
        print("  %2d %-10s %-7s x=%.3f y=%+.3f size=%.3f dist=%.4f %s" % (
            o["id"], o["name"], o["color"], o["x"], o["y"], o["size"], math.hypot(o["x"], o["y"]),
            "CONTAINER" if o["container"] else ("in %d" % o["in"] if o["in"] else "loose")))
    names = sorted({o["name"] for o in objs.values() if not o["container"]})
    for nm in names:
        ls = [o for o in objs.values() if o["name"] == nm and not o["container"] and o["in"] is None]
        lr = sorted(ls, key=lambda o: -o["y"])
        print("   %-8s left->right %s | near->far %s" % (nm, [(o["id"], o["color"]) for o in lr],
              [o["id"] for o in sorted(ls, key=lambda o: math.hypot(o["x"], o["y"]))]))
