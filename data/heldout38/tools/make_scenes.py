"""Writes the five blind-38 maps. Objects: z = 0.625 + size/2; containers: z = 0.650."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"tray", "box", "bin", "basket", "bowl", "bucket", "托盘", "盒子", "桶", "篮子", "碗"}

# (id, name, color, shape, x, y, size)
SCENES = {
 "parts_bench": ("blind set 38: car mechanic's parts bench, crowded (16 loose). Front row 5 gaskets "
   "black/black/red/black/red; row 2 bearings big silver 6 / small silver 7 / small black 8, red caliper 9; "
   "row 3 silver pistons 10, 11, black pulley 12, yellow dipstick 13; back row black hose 14, red hose 15, "
   "black belt 16. TWO GREY TRAYS front left (17) and front right (18); red box back left (19) holding a "
   "black gasket 20 and a silver piston 21; yellow bin back right (22).", [
  (1, "gasket", "black", "cylinder", 0.300, 0.260, 0.080),
  (2, "gasket", "black", "cylinder", 0.300, 0.130, 0.080),
  (3, "gasket", "red", "cylinder", 0.300, 0.000, 0.080),
  (4, "gasket", "black", "cylinder", 0.300, -0.130, 0.080),
  (5, "gasket", "red", "cylinder", 0.300, -0.260, 0.080),
  (6, "bearing", "silver", "cylinder", 0.450, 0.250, 0.120),
  (7, "bearing", "silver", "cylinder", 0.450, 0.110, 0.070),
  (8, "bearing", "black", "cylinder", 0.450, -0.030, 0.070),
  (9, "caliper", "red", "box", 0.450, -0.210, 0.150),
  (10, "piston", "silver", "cylinder", 0.620, 0.250, 0.100),
  (11, "piston", "silver", "cylinder", 0.620, 0.130, 0.100),
  (12, "pulley", "black", "cylinder", 0.620, 0.000, 0.140),
  (13, "dipstick", "yellow", "box", 0.620, -0.230, 0.160),
  (14, "hose", "black", "cylinder", 0.770, 0.180, 0.140),
  (15, "hose", "red", "cylinder", 0.770, 0.030, 0.140),
  (16, "belt", "black", "box", 0.770, -0.130, 0.160),
  (17, "tray", "grey", "box", 0.330, 0.530, 0.260),
  (18, "tray", "grey", "box", 0.330, -0.530, 0.260),
  (19, "box", "red", "box", 0.790, 0.460, 0.300),
  (20, "gasket", "black", "cylinder", 0.760, 0.420, 0.080),
  (21, "piston", "silver", "cylinder", 0.820, 0.500, 0.100),
  (22, "bin", "yellow", "cylinder", 0.800, -0.460, 0.260),
 ]),
 "craft_table": ("blind set 38: sewing and craft table. Front row 4 toggles blue/brown/blue/blue (even); "
   "row 2 yarn big red 5 / small red 6 / small green 7, silver awl 8; row 3 felt green 9 / pink 10, white lace 11. "
   "TWO BROWN BASKETS at the back, left (12, holding a small green yarn 16 and a blue toggle 17) and right (13); "
   "pink box front left (14); green bowl front right (15) holding a brown toggle 18.", [
  (1, "toggle", "blue", "cylinder", 0.320, 0.210, 0.050),
  (2, "toggle", "brown", "cylinder", 0.320, 0.070, 0.050),
  (3, "toggle", "blue", "cylinder", 0.320, -0.070, 0.050),
  (4, "toggle", "blue", "cylinder", 0.320, -0.210, 0.050),
  (5, "yarn", "red", "sphere", 0.470, 0.240, 0.130),
  (6, "yarn", "red", "sphere", 0.470, 0.090, 0.080),
  (7, "yarn", "green", "sphere", 0.470, -0.040, 0.080),
  (8, "awl", "silver", "cylinder", 0.470, -0.190, 0.120),
  (9, "felt", "green", "box", 0.620, 0.230, 0.150),
  (10, "felt", "pink", "box", 0.620, 0.060, 0.150),
  (11, "lace", "white", "cylinder", 0.620, -0.100, 0.120),
  (12, "basket", "brown", "box", 0.790, 0.420, 0.280),
  (13, "basket", "brown", "box", 0.790, -0.420, 0.280),
  (14, "box", "pink", "box", 0.330, 0.470, 0.220),
  (15, "bowl", "green", "cylinder", 0.330, -0.470, 0.200),
  (16, "yarn", "green", "sphere", 0.770, 0.400, 0.080),
  (17, "toggle", "blue", "cylinder", 0.820, 0.460, 0.050),
  (18, "toggle", "brown", "cylinder", 0.320, -0.460, 0.050),
 ]),
 "toy_restock": ("blind set 38: toy-shop restocking table. Front row 5 kazoos red/red/yellow/blue/red; "
   "row 2 slinkies big silver 6 / small silver 7 / small pink 8, orange boomerang 9; row 3 kaleidoscopes "
   "blue 10 / yellow 11, harmonicas silver 12 / red 13. TWO BLUE BINS on the left at the same y, front (14, "
   "holding a blue kazoo 20) and back (15); orange tray front right (16); white box back right (17) holding "
   "a red kazoo 18 and a small pink slinky 19.", [
  (1, "kazoo", "red", "cylinder", 0.290, 0.280, 0.100),
  (2, "kazoo", "red", "cylinder", 0.290, 0.140, 0.100),
  (3, "kazoo", "yellow", "cylinder", 0.290, 0.000, 0.100),
  (4, "kazoo", "blue", "cylinder", 0.290, -0.140, 0.100),
  (5, "kazoo", "red", "cylinder", 0.290, -0.280, 0.100),
  (6, "slinky", "silver", "cylinder", 0.450, 0.220, 0.110),
  (7, "slinky", "silver", "cylinder", 0.450, 0.080, 0.070),
  (8, "slinky", "pink", "cylinder", 0.450, -0.050, 0.070),
  (9, "boomerang", "orange", "box", 0.450, -0.230, 0.200),
  (10, "kaleidoscope", "blue", "cylinder", 0.620, 0.230, 0.150),
  (11, "kaleidoscope", "yellow", "cylinder", 0.620, 0.060, 0.150),
  (12, "harmonica", "silver", "box", 0.620, -0.100, 0.120),
  (13, "harmonica", "red", "box", 0.620, -0.260, 0.120),
  (14, "bin", "blue", "cylinder", 0.330, 0.480, 0.240),
  (15, "bin", "blue", "cylinder", 0.770, 0.480, 0.260),
  (16, "tray", "orange", "box", 0.340, -0.505, 0.260),
  (17, "box", "white", "box", 0.780, -0.470, 0.280),
  (18, "kazoo", "red", "cylinder", 0.760, -0.440, 0.100),
  (19, "slinky", "pink", "cylinder", 0.810, -0.510, 0.070),
  (20, "kazoo", "blue", "cylinder", 0.340, 0.470, 0.100),
 ]),
 "zh_shousitai": ("blind set 38: sushi preparation counter (Chinese values). Front row 5 寿司 橙/红/白/红/红; "
   "row 2 三文鱼 大 6 / 小 7 (橙), 红金枪鱼 8, 黄玉子烧 9; row 3 手卷 大 10 / 小 11 (绿), 绿芥末 12, 白饭勺 13; "
   "back row 粉姜片 14, 15. 两个黑托盘，左前 (16)、右前 (17); 棕色桶 back left (18) holding a 红寿司 20 and a "
   "小三文鱼 21; 绿碗 back right (19).", [
  (1, "寿司", "橙色", "box", 0.300, 0.260, 0.060),
  (2, "寿司", "红色", "box", 0.300, 0.130, 0.060),
  (3, "寿司", "白色", "box", 0.300, 0.000, 0.060),
  (4, "寿司", "红色", "box", 0.300, -0.130, 0.060),
  (5, "寿司", "红色", "box", 0.300, -0.260, 0.060),
  (6, "三文鱼", "橙色", "box", 0.450, 0.240, 0.140),
  (7, "三文鱼", "橙色", "box", 0.450, 0.090, 0.090),
  (8, "金枪鱼", "红色", "box", 0.450, -0.050, 0.090),
  (9, "玉子烧", "黄色", "box", 0.450, -0.200, 0.100),
  (10, "手卷", "绿色", "cylinder", 0.610, 0.230, 0.130),
  (11, "手卷", "绿色", "cylinder", 0.610, 0.080, 0.080),
  (12, "芥末", "绿色", "sphere", 0.610, -0.050, 0.060),
  (13, "饭勺", "白色", "box", 0.610, -0.200, 0.180),
  (14, "姜片", "粉色", "box", 0.760, 0.100, 0.060),
  (15, "姜片", "粉色", "box", 0.760, -0.040, 0.060),
  (16, "托盘", "黑色", "box", 0.330, 0.520, 0.240),
  (17, "托盘", "黑色", "box", 0.330, -0.520, 0.240),
  (18, "桶", "棕色", "cylinder", 0.780, 0.440, 0.300),
  (19, "碗", "绿色", "cylinder", 0.780, -0.440, 0.200),
  (20, "寿司", "红色", "box", 0.760, 0.420, 0.060),
  (21, "三文鱼", "橙色", "box", 0.810, 0.480, 0.090),
 ]),
 "zh_wanjudian": ("blind set 38: toy-shop restocking table (Chinese values). Front row 4 悠悠球 蓝/红/蓝/黄 "
   "(even); row 2 恐龙 大绿 5 / 小绿 6 / 小红 7, 蓝水枪 8; row 3 拼图 大黄 9 / 小黄 10, 风车 红 11 / 黄 12. "
   "两个红盒子 on the right at the same y, front (13, holding a 蓝悠悠球 19) and back (14); 黄桶 front left (15); "
   "绿篮子 back left (16) holding a 小绿恐龙 17 and a 红悠悠球 18.", [
  (1, "悠悠球", "蓝色", "sphere", 0.310, 0.210, 0.060),
  (2, "悠悠球", "红色", "sphere", 0.310, 0.070, 0.060),
  (3, "悠悠球", "蓝色", "sphere", 0.310, -0.070, 0.060),
  (4, "悠悠球", "黄色", "sphere", 0.310, -0.210, 0.060),
  (5, "恐龙", "绿色", "box", 0.460, 0.250, 0.160),
  (6, "恐龙", "绿色", "box", 0.460, 0.080, 0.090),
  (7, "恐龙", "红色", "box", 0.460, -0.050, 0.090),
  (8, "水枪", "蓝色", "box", 0.460, -0.210, 0.150),
  (9, "拼图", "黄色", "box", 0.640, 0.230, 0.180),
  (10, "拼图", "黄色", "box", 0.640, 0.050, 0.110),
  (11, "风车", "红色", "cylinder", 0.640, -0.100, 0.140),
  (12, "风车", "黄色", "cylinder", 0.640, -0.250, 0.140),
  (13, "盒子", "红色", "box", 0.330, -0.480, 0.240),
  (14, "盒子", "红色", "box", 0.790, -0.470, 0.260),
  (15, "桶", "黄色", "cylinder", 0.330, 0.470, 0.220),
  (16, "篮子", "绿色", "box", 0.800, 0.440, 0.280),
  (17, "恐龙", "绿色", "box", 0.780, 0.420, 0.090),
  (18, "悠悠球", "红色", "sphere", 0.830, 0.480, 0.060),
  (19, "悠悠球", "蓝色", "sphere", 0.320, -0.470, 0.060),
 ]),
}

def z_of(name, size):
    return 0.650 if name in CONTAINERS else 0.625 + size / 2

def write():
    os.makedirs(OUT, exist_ok=True)
    for sc, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {comment} -->", '<semantic_map frame="robot">']
        for (i, n, c, sh, x, y, s) in objs:
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" '
                         f'z="{z_of(n, s):.4f}" size="{s:.3f}"/>')
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, sc + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")

if __name__ == "__main__":
    write()
