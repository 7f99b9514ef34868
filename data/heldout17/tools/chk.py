# throwaway: re-derive the spatial facts the expectations use (ties < 11 mm refused)
import os, sys, math
H = os.path.dirname(os.path.abspath(__file__)); sys.path.insert(0, H)
from scene import load, loose
R = os.path.dirname(H)
def sc(n): return load(os.path.join(R, "scenes", n + ".xml"))
def best(objs, key, rev=False):
    s = sorted(objs, key=key, reverse=rev)
    if len(s) > 1: assert abs(key(s[0]) - key(s[1])) >= 0.011, ("tie", [o["id"] for o in s[:2]])
    return s[0]["id"]
Y = lambda o: o["y"]; X = lambda o: o["x"]; D = lambda o: math.hypot(o["x"], o["y"])
def mid(objs):
    assert len(objs) % 2 == 1, "even"; return sorted(objs, key=Y)[len(objs)//2]["id"]
def nth_left(objs, n): return sorted(objs, key=Y, reverse=True)[n-1]["id"]
def nth_right(objs, n): return sorted(objs, key=Y)[n-1]["id"]
def row(objs, x): return [o for o in objs if abs(o["x"] - x) < 0.005]
def conts(m, name): return [o for o in m.values() if o["cont"] and o["name"] == name]
C = []
g = sc("greengrocer"); ch = loose(g, name="chili")
C += [(best(ch, D), 3), (mid([o for o in ch if o["color"] == "red"]), 3), (nth_left(ch, 2), 2), (best(ch, Y), 5),
      (nth_right(ch, 2), 4), (mid(row(loose(g), 0.30)), 3), (best(ch, Y, True), 1), (mid(loose(g, name="nectarine")), 7),
      (best(loose(g, name="guava"), Y, True), 9), (best(loose(g, name="guava"), Y), 10), (len(ch), 5),
      (best(conts(g, "basket"), Y, True), 17), (best(loose(g, name="nectarine"), Y, True), 6)]
p = sc("picnic_blanket"); nap = loose(p, name="napkin"); tr = conts(p, "tray")
C += [(best(tr, X), 13), (best(tr, X, True), 14), (best(tr, Y, True), 13), (best(tr, Y), 14), (nth_left(nap, 2), 2),
      (nth_right(nap, 2), 3), (best([o for o in nap if o["color"] == "red"], Y, True), 1), (best([o for o in nap if o["color"] == "red"], Y), 3),
      (best([o for o in loose(p, name="sandwich") if o["size"] < 0.1], Y, True), 7), (best(loose(p, name="sandwich"), Y, True), 6), (len(nap), 4)]
t = sc("tackle_box"); bo = loose(t, name="bobber"); bx = conts(t, "box")
C += [(mid(bo), 3), (best(bo, D), 3), (nth_right(bo, 2), 4), (best([o for o in bo if o["color"] == "white"], Y, True), 2),
      (best([o for o in bo if o["color"] == "white"], Y), 4), (best([o for o in bo if o["color"] == "red"], Y), 5), (best([o for o in bo if o["color"] == "red"], Y, True), 1),
      (best(loose(t, name="reel"), D), 12), (best(bx, X), 14), (best(bx, X, True), 15),
      (best([o for o in loose(t, name="sinker") if o["size"] < 0.04], Y, True), 7), (len(loose(t, name="lure")), 3)]
try: best(bx, Y, True); C.append(("no tie", "tie"))
except AssertionError: pass
try: best(loose(t, name="lure"), Y, True); C.append(("no tie lure", "tie"))
except AssertionError: pass
z = sc("zh_caishichang"); lw = loose(z, name="莲雾")
C += [(best(lw, D), 3), (mid(lw), 2), (nth_left(row(loose(z), 0.30), 2), 2), (best(row(loose(z), 0.30), Y), 5),
      (nth_right(lw, 2), 2), (best(loose(z, name="芭乐"), D), 4), (best(loose(z, name="芭乐"), Y), 5), (best(row(loose(z), 0.46), Y, True), 6), (best(lw, Y, True), 1)]
try: best(conts(z, "篮子"), X, True); C.append(("no tie basket", "tie"))
except AssertionError: pass
y = sc("zh_yecandian"); ft = loose(y, name="饭团")
C += [(mid([o for o in ft if o["color"] == "白色"]), 2), (best(ft, D), 3), (best(row(loose(y), 0.32), Y, True), 1), (best(row(loose(y), 0.32), Y), 4),
      (best(loose(y, name="纸杯"), Y), 11), (best(loose(y, name="纸杯"), D), 10), (nth_left(ft, 2), 2), (best(conts(y, "盒子"), Y, True), 12)]
try: best(conts(y, "盒子"), X); C.append(("no tie box", "tie"))
except AssertionError: pass
bad = [(i, a, b) for i, (a, b) in enumerate(C) if a != b]
print(len(C), "facts checked, bad:", bad)
