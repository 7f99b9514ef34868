# Scene definitions -> scenes/*.xml, and a table of geometry facts (containment, distances).
import os
import math
TABLE = 0.625
SCENES = {
 "orchard": ("Peaches, plums, a kiwi; bowl (left), bucket (right), tray (back). Mango in the bowl, strawberry on the tray.", [
  (1, "peach", "pink", "sphere", 0.400, 0.120, 0.085),
  (2, "peach", "pink", "sphere", 0.480, 0.020, 0.060),
  (3, "peach", "pink", "sphere", 0.340, -0.050, 0.060),
  (4, "plum", "purple", "sphere", 0.550, 0.150, 0.045),
  (5, "plum", "purple", "sphere", 0.450, -0.140, 0.045),
  (6, "plum", "red", "sphere", 0.300, 0.200, 0.045),
  (7, "kiwi", "brown", "sphere", 0.580, -0.060, 0.060),
  (8, "bowl", "white", "cylinder", 0.400, 0.380, 0.200),
  (9, "bucket", "blue", "cylinder", 0.440, -0.380, 0.250),
  (10, "tray", "grey", "box", 0.760, 0.000, 0.260),
  (11, "mango", "yellow", "sphere", 0.410, 0.365, 0.100),
  (12, "strawberry", "red", "sphere", 0.770, 0.030, 0.035),
 ]),
 "breakfast": ("Eggs (white/brown, big/small), tomatoes, a cup and a can; boxes left and right, basket at the back. Lemon in the right box, banana in the basket.", [
  (1, "egg", "white", "ellipsoid", 0.350, 0.100, 0.065),
  (2, "egg", "brown", "ellipsoid", 0.450, 0.160, 0.065),
  (3, "egg", "brown", "ellipsoid", 0.520, 0.050, 0.048),
  (4, "egg", "white", "ellipsoid", 0.300, -0.080, 0.048),
  (5, "tomato", "red", "sphere", 0.420, -0.050, 0.080),
  (6, "tomato", "red", "sphere", 0.550, -0.120, 0.055),
  (7, "tomato", "green", "sphere", 0.330, -0.200, 0.056),
  (8, "cup", "blue", "cylinder", 0.600, 0.220, 0.090),
  (9, "can", "red", "cylinder", 0.600, -0.020, 0.120),
  (10, "box", "brown", "box", 0.400, 0.420, 0.280),
  (11, "box", "brown", "box", 0.430, -0.440, 0.280),
  (12, "basket", "brown", "box", 0.800, 0.000, 0.260),
  (13, "lemon", "yellow", "ellipsoid", 0.440, -0.430, 0.070),
  (14, "banana", "yellow", "cylinder", 0.810, -0.020, 0.180),
 ]),
 "market_cn": ("Chinese attribute values: peaches, mangoes, strawberries, a plum; bowl (left), basket (right), box (back). Kiwi in the bowl, plum in the basket.", [
  (1, "桃子", "粉色", "sphere", 0.380, 0.150, 0.085),
  (2, "桃子", "粉色", "sphere", 0.500, 0.080, 0.060),
  (3, "芒果", "黄色", "ellipsoid", 0.450, -0.100, 0.100),
  (4, "芒果", "绿色", "ellipsoid", 0.320, -0.020, 0.100),
  (5, "草莓", "红色", "sphere", 0.550, -0.050, 0.035),
  (6, "草莓", "红色", "sphere", 0.300, 0.250, 0.035),
  (7, "草莓", "红色", "sphere", 0.600, 0.180, 0.035),
  (8, "李子", "紫色", "sphere", 0.400, -0.220, 0.045),
  (9, "碗", "白色", "cylinder", 0.400, 0.420, 0.200),
  (10, "篮子", "棕色", "box", 0.400, -0.450, 0.300),
  (11, "盒子", "黄色", "box", 0.760, 0.050, 0.240),
  (12, "猕猴桃", "棕色", "sphere", 0.410, 0.400, 0.060),
  (13, "李子", "紫色", "sphere", 0.420, -0.440, 0.045),
 ]),
 "workshop": ("Non-fruit things and two apples: cups, cans, balls; three bins (left, middle at the back, right). Blue block in the middle bin; right bin empty.", [
  (1, "cup", "red", "cylinder", 0.380, 0.150, 0.100),
  (2, "cup", "white", "cylinder", 0.480, 0.050, 0.070),
  (3, "cup", "white", "cylinder", 0.330, -0.120, 0.070),
  (4, "can", "green", "cylinder", 0.560, -0.080, 0.120),
  (5, "can", "silver", "cylinder", 0.470, 0.250, 0.120),
  (6, "ball", "yellow", "sphere", 0.300, 0.020, 0.065),
  (7, "ball", "orange", "sphere", 0.520, -0.200, 0.065),
  (8, "apple", "red", "sphere", 0.600, 0.120, 0.090),
  (9, "apple", "red", "sphere", 0.340, 0.280, 0.065),
  (10, "bin", "grey", "box", 0.400, 0.450, 0.240),
  (11, "bin", "grey", "box", 0.780, 0.020, 0.240),
  (12, "bin", "grey", "box", 0.400, -0.420, 0.240),
  (13, "block", "blue", "box", 0.790, 0.040, 0.050),
 ]),
}
CONT = {"bowl","bucket","tray","box","basket","bin","碗","篮子","盒子"}
def xml(name):
    desc, objs = SCENES[name]
    out = ['<?xml version="1.0" encoding="utf-8"?>', f'<!-- Held-out scene "{name}": {desc} Robot frame (REP 103): x forward, y left, z up. -->', '<semantic_map frame="robot">']
    for (i,n,c,s,x,y,sz) in objs:
        z = TABLE + (0.025 if n in CONT else sz/2)
        out.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{s}" x="{x:.3f}" y="{y:.3f}" z="{z:.3f}" size="{sz:.3f}"/>')
    out.append('</semantic_map>')
    return "\n".join(out)+"\n"
def facts(name):
    desc, objs = SCENES[name]
    conts = [o for o in objs if o[1] in CONT]
    print("==", name)
    for o in objs:
        i,n,c,s,x,y,sz = o
        ins = [k[0] for k in conts if k is not o and math.hypot(x-k[4], y-k[5]) < k[6]/2]
        print(f"{i:3} {n:10} {c:7} {sz:.3f} x={x:.3f} y={y:+.3f} d={math.hypot(x,y):.3f} in={ins}")
if __name__ == "__main__":
    for k in SCENES:
        open(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scenes", f"{k}.xml"),"w",encoding="utf-8").write(xml(k))
        facts(k)
