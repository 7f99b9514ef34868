#!/usr/bin/env python3
"""Throwaway scene helper, written only from contracts §1 and the conventions of README.md.

    python tools/scene.py            # print every scene
    python tools/scene.py --dup      # same name and position (±5 mm) as any older scene?

Also imported by build.py for the small re-derivation expressions (sel, left, mid, ...)."""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
CONTAINERS = {"tray", "box", "bucket", "bowl", "basket", "bin",
              "托盘", "盒子", "桶", "碗", "篮子", "垃圾桶"}
TIE = 0.011


class Scene:
    def __init__(self, path):
        self.path = path
        self.obj = {}
        for o in ET.parse(path).getroot():
            d = dict(o.attrib)
            i = int(d["id"])
            for k in ("x", "y", "z", "size"):
                d[k] = float(d[k])
            d["id"] = i
            self.obj[i] = d
        self.cont = {i for i, d in self.obj.items() if d["name"] in CONTAINERS}
        self.inside = {}
        for i, d in self.obj.items():
            if i in self.cont:
                continue
            for c in self.cont:
                cd = self.obj[c]
                if math.hypot(d["x"] - cd["x"], d["y"] - cd["y"]) < cd["size"] / 2:
                    self.inside[i] = c
        self.loose = {i for i in self.obj if i not in self.cont and i not in self.inside}
        # size classes per name: larger half vs smaller half of the name's size range
        self.sizecls = {}
        byname = {}
        for i, d in self.obj.items():
            if i not in self.cont:
                byname.setdefault(d["name"], []).append(i)
        for n, ids in byname.items():
            sz = [self.obj[i]["size"] for i in ids]
            lo, hi = min(sz), max(sz)
            for i in ids:
                if hi - lo < 1e-9:
                    self.sizecls[i] = None
                else:
                    self.sizecls[i] = "big" if self.obj[i]["size"] > (lo + hi) / 2 else "small"

    # --- selection -------------------------------------------------------------------------
    def sel(self, name=None, color=None, size=None, loose=True, x=None, ids=None):
        out = []
        for i, d in sorted(self.obj.items()):
            if i in self.cont:
                continue
            if loose and i not in self.loose:
                continue
            if name and d["name"] != name:
                continue
            if color and d["color"] != color:
                continue
            if size and self.sizecls.get(i) != size:
                continue
            if x is not None and abs(d["x"] - x) > 0.005:
                continue
            if ids is not None and i not in ids:
                continue
            out.append(i)
        return out

    def cons(self, name=None, color=None):
        return [i for i in sorted(self.cont)
                if (not name or self.obj[i]["name"] == name) and (not color or self.obj[i]["color"] == color)]

    def _pick(self, ids, key, what):
        if not ids:
            raise ValueError("empty group for " + what)
        s = sorted(ids, key=key)
        if len(s) > 1 and abs(key(s[0]) - key(s[1])) < TIE:
            raise ValueError("tie (< 11 mm) for %s: %s" % (what, s[:2]))
        return s[0]

    def left(self, ids):
        return self._pick(ids, lambda i: -self.obj[i]["y"], "left")

    def right(self, ids):
        return self._pick(ids, lambda i: self.obj[i]["y"], "right")

    def front(self, ids):
        return self._pick(ids, lambda i: self.obj[i]["x"], "front")

    def back(self, ids):
        return self._pick(ids, lambda i: -self.obj[i]["x"], "back")

    def near(self, ids):
        return self._pick(ids, lambda i: math.hypot(self.obj[i]["x"], self.obj[i]["y"]), "near")

    def far(self, ids):
        return self._pick(ids, lambda i: -math.hypot(self.obj[i]["x"], self.obj[i]["y"]), "far")

    def biggest(self, ids):
        return self._pick(ids, lambda i: -self.obj[i]["size"], "biggest")

    def smallest(self, ids):
        return self._pick(ids, lambda i: self.obj[i]["size"], "smallest")

    def mid(self, ids):
        if len(ids) % 2 == 0:
            raise ValueError("even middle: %s" % ids)
        s = sorted(ids, key=lambda i: -self.obj[i]["y"])
        for a, b in zip(s, s[1:]):
            if abs(self.obj[a]["y"] - self.obj[b]["y"]) < TIE:
                raise ValueError("tie in middle ordering")
        return s[len(s) // 2]

    def fromleft(self, ids, k):
        s = sorted(ids, key=lambda i: -self.obj[i]["y"])
        for a, b in zip(s, s[1:]):
            if abs(self.obj[a]["y"] - self.obj[b]["y"]) < TIE:
                raise ValueError("tie in ordinal ordering")
        return s[k - 1]

    def fromright(self, ids, k):
        s = sorted(ids, key=lambda i: self.obj[i]["y"])
        for a, b in zip(s, s[1:]):
            if abs(self.obj[a]["y"] - self.obj[b]["y"]) < TIE:
                raise ValueError("tie in ordinal ordering")
        return s[k - 1]

    def contents(self, c):
        return sorted(i for i, cc in self.inside.items() if cc == c)

    # --- printout --------------------------------------------------------------------------
    def show(self):
        print("==", os.path.basename(self.path))
        for i, d in sorted(self.obj.items()):
            tag = "CONTAINER" if i in self.cont else ("in %d" % self.inside[i] if i in self.inside else "loose")
            print("  %2d %-11s %-7s x=%.3f y=%+.3f size=%.3f r=%.3f %-6s %s" % (
                i, d["name"], d["color"], d["x"], d["y"], d["size"],
                math.hypot(d["x"], d["y"]), self.sizecls.get(i) or "", tag))
        names = sorted({self.obj[i]["name"] for i in self.loose})
        for n in names:
            ids = self.sel(n)
            lr = sorted(ids, key=lambda i: -self.obj[i]["y"])
            nf = sorted(ids, key=lambda i: math.hypot(self.obj[i]["x"], self.obj[i]["y"]))
            print("  %-11s left->right %s   near->far %s" % (n, lr, nf))


def load(name):
    return Scene(os.path.join(ROOT, "scenes", name + ".xml"))


def dup():
    mine = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.xml")))
    older = sorted(glob.glob("/work/main/data/*/scenes/*.xml")) + sorted(glob.glob("/work/main/data/scenes/*.xml"))
    bad = 0
    for m in mine:
        sm = Scene(m)
        for o in older:
            so = Scene(o)
            for d in sm.obj.values():
                for e in so.obj.values():
                    if d["name"] == e["name"] and abs(d["x"] - e["x"]) <= 0.005 and abs(d["y"] - e["y"]) <= 0.005:
                        print("DUP", os.path.basename(m), d["id"], d["name"], "~", o, e["id"])
                        bad += 1
    print("older scenes:", len(older), "duplicates:", bad)
    return bad


if __name__ == "__main__":
    if "--dup" in sys.argv:
        sys.exit(1 if dup() else 0)
    for p in sorted(glob.glob(os.path.join(ROOT, "scenes", "*.xml"))):
        Scene(p).show()
