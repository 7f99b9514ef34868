"""Write scenes/*.xml from src/scenes.py and check them (throwaway helper).

--dup: compare with every older scene under /work/main/data/*/scenes and /work/main/data/scenes
(no object with the same name and position within 5 mm)."""
import glob, math, os, sys
import xml.etree.ElementTree as ET
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
from scenes import SCENES

OUT = os.path.join(HERE, "..", "scenes")


def z_of(r):
    return 0.650 if len(r) > 7 and r[7] == "C" else 0.625 + r[6] / 2


def write():
    os.makedirs(OUT, exist_ok=True)
    for name, sc in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 "<!-- blind set 25: %s -->" % sc["note"].replace("--", "-"),
                 '<semantic_map frame="robot">']
        for r in sc["rows"]:
            i, n, c, s, x, y, size = r[:7]
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" '
                         'z="%.4f" size="%.3f"/>' % (i, n, c, s, x, y, z_of(r), size))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


def sanity():
    bad = 0
    for name, sc in SCENES.items():
        ids = [r[0] for r in sc["rows"]]
        assert len(ids) == len(set(ids)), name
        conts = [r for r in sc["rows"] if len(r) > 7]
        loose = [r for r in sc["rows"] if len(r) == 7]
        for r in sc["rows"]:
            if not (0.26 <= r[4] <= 0.80 and -0.56 <= r[5] <= 0.56):
                print("out of table", name, r); bad += 1
        # loose objects: inside exactly those meant to be (ids beyond the last container)
        last_c = max(r[0] for r in conts)
        for o in loose:
            ins = [c[0] for c in conts if math.hypot(o[4] - c[4], o[5] - c[5]) < c[6] / 2]
            want_inside = o[0] > last_c
            if bool(ins) != want_inside or len(ins) > 1:
                print("inside?", name, o, ins); bad += 1
            # clearance from every container edge for loose ones
            if not want_inside:
                for c in conts:
                    d = math.hypot(o[4] - c[4], o[5] - c[5]) - c[6] / 2
                    if d < 0.05:
                        print("close to container", name, o[0], c[0], round(d, 3)); bad += 1
        # loose objects not overlapping each other
        for a in loose:
            for b in loose:
                if a[0] < b[0] and math.hypot(a[4] - b[4], a[5] - b[5]) < (a[6] + b[6]) / 2 - 1e-9:
                    print("overlap", name, a[0], b[0]); bad += 1
    return bad


def dup():
    old = []
    files = glob.glob("/work/main/data/*/scenes/*.xml") + glob.glob("/work/main/data/scenes/*.xml")
    for f in files:
        for o in ET.parse(f).getroot().iter("object"):
            old.append((f, o.get("name"), float(o.get("x")), float(o.get("y"))))
    hits = 0
    for name, sc in SCENES.items():
        for r in sc["rows"]:
            for f, n, x, y in old:
                if n == r[1] and abs(x - r[4]) <= 0.005 and abs(y - r[5]) <= 0.005:
                    print("DUP", name, r[0], r[1], "~", f, x, y); hits += 1
    print("older scene files:", len(files), "dups:", hits)
    return hits


if __name__ == "__main__":
    write()
    b = sanity()
    d = dup() if "--dup" in sys.argv else 0
    print("sanity problems:", b)
    sys.exit(1 if b or d else 0)
