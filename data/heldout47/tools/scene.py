"""Scene helper for blind set 47: load a map, inside-test, printout, --dup check against older maps."""
import glob, math, os, re, sys
import xml.etree.ElementTree as ET
H = os.path.dirname(os.path.abspath(__file__)) + "/../"
CONT = {"bucket", "box", "tray", "bowl", "basket", "bin", "桶", "盒子", "托盘", "碗", "篮子"}

def load(path):
    objs = {}
    for e in ET.parse(path).getroot().iter("object"):
        a = e.attrib
        objs[int(a["id"])] = dict(id=int(a["id"]), name=a["name"], color=a["color"], x=float(a["x"]), y=float(a["y"]),
                                 size=float(a["size"]), cont=a["name"] in CONT)
    for o in objs.values():
        o["in"] = None
        if not o["cont"]:
            for c in objs.values():
                if c["cont"] and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                    o["in"] = c["id"]
        o["d"] = math.hypot(o["x"], o["y"])
    return objs

def show(name):
    S = load(H + "scenes/%s.xml" % name)
    print("==", name)
    for o in S.values():
        print("%3d %-8s %-7s x%.3f y%+.3f s%.3f d%.4f %s" % (o["id"], o["name"], o["color"], o["x"], o["y"], o["size"], o["d"],
              "in %d" % o["in"] if o["in"] else ("CONTAINER" if o["cont"] else "")))
    names = sorted({o["name"] for o in S.values() if not o["cont"]})
    for n in names:
        L = [o for o in S.values() if o["name"] == n and not o["cont"] and not o["in"]]
        print("  %s L->R %s near->far %s" % (n, [o["id"] for o in sorted(L, key=lambda o: -o["y"])],
              ["%d:%.4f" % (o["id"], o["d"]) for o in sorted(L, key=lambda o: o["d"])]))

def dup(name):
    S = load(H + "scenes/%s.xml" % name)
    hits = 0
    files = glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")
    for f in files:
        for m in re.finditer(r'name="([^"]+)"[^>]*x="([-\d.]+)" y="([-\d.]+)"', open(f, encoding="utf-8").read()):
            n, x, y = m.group(1), float(m.group(2)), float(m.group(3))
            for o in S.values():
                if o["name"] == n and abs(o["x"] - x) <= 0.005 and abs(o["y"] - y) <= 0.005:
                    hits += 1
                    print("DUP", name, o["id"], n, f)
    print(name, "compared with", len(files), "older maps:", hits, "dups")

if __name__ == "__main__":
    names = [os.path.basename(f)[:-4] for f in sorted(glob.glob(H + "scenes/*.xml"))]
    for n in names:
        dup(n) if "--dup" in sys.argv else show(n)
